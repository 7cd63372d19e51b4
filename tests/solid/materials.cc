// Every material law: S against central finite differences of the strain
// energy W(E), and the tangent dS/dE against finite differences of S, at a
// few finite (non-symmetric, rotated, compressed and stretched) F, in 2d
// (plane strain) and 3d. Also the exact identities W(I) = 0, S(I) = 0 and
// the small-strain limit of the tangent (lambda I x I + 2 mu II).
#include <ifem/solid/materials.h>

#include <deal.II/base/tensor.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dealii;
using namespace ifem::solid;

template <int dim>
SymmetricTensor<2, dim>
sym_unit(const unsigned int k, const unsigned int l)
{
  // a symmetric perturbation with dE:X = X_kl for symmetric X
  SymmetricTensor<2, dim> d;
  d[k][l] = (k == l) ? 1. : 0.5;
  return d;
}

template <int dim>
void
check_material(const MaterialParameters &p)
{
  const auto        material = create_material<dim>(p);
  const double      mu       = p.shear_modulus;
  const auto        I        = unit_symmetric_tensor<dim>();
  const std::string tag = material->name() + " " + std::to_string(dim) + "d";

  ifem_tests::check_close(tag + ": W(I)", material->energy(I), 0., 1e-14);
  ifem_tests::check_close(tag + ": |S(I)|",
                          material->stress(I).norm(),
                          0.,
                          1e-12 * mu);
  // small-strain limit: the tangent at C = I is the linear elastic one
  {
    const double lambda
      = (p.name == "St Venant-Kirchhoff" || p.name == "neo-Hookean")
          ? p.lambda()
          : p.kappa() - 2. / 3. * mu;
    const SymmetricTensor<4, dim> lin
      = lambda * outer_product(I, I) + 2. * mu * identity_tensor<dim>();
    ifem_tests::check_close(
      tag + ": |C(I) - linear|",
      (material->stress_and_tangent(I).tangent - lin).norm(),
      0.,
      1e-10 * mu);
  }

  for (unsigned int sample = 0; sample < 3; ++sample)
    {
      Tensor<2, dim> F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = (i == j ? 1. : 0.)
                    + 0.15 * std::sin(1.3 * (i + 1) + 2.1 * (j + 1) + sample);
      F[0][0] += 0.2 * sample;             // stretched
      F[dim - 1][dim - 1] -= 0.1 * sample; // and compressed
      const SymmetricTensor<2, dim> C  = symmetrize(transpose(F) * F);
      const auto                    st = material->stress_and_tangent(C);
      ifem_tests::check_close(tag + ": stress() = stress_and_tangent().S",
                              (st.S - material->stress(C)).norm(),
                              0.,
                              1e-12 * mu);
      const double h         = 1e-6;
      double       max_err_S = 0, max_err_T = 0;
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int l = k; l < dim; ++l)
          {
            // C = I + 2E: a perturbation dE of E is 2 dE of C
            const SymmetricTensor<2, dim> dC = 2. * h * sym_unit<dim>(k, l);
            const double                  dW
              = (material->energy(C + dC) - material->energy(C - dC))
                / (2. * h);
            max_err_S = std::max(max_err_S, std::abs(dW - st.S[k][l]));
            const SymmetricTensor<2, dim> dS
              = (material->stress(C + dC) - material->stress(C - dC))
                / (2. * h);
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i; j < dim; ++j)
                max_err_T
                  = std::max(max_err_T,
                             std::abs(dS[i][j] - st.tangent[i][j][k][l]));
          }
      std::cout << tag << " sample " << sample << ": max |S - dW/dE| / mu = "
                << (max_err_S / mu < 1e-7 ? "< 1e-7" : "LARGE")
                << ", max |dS/dE - FD| / mu = "
                << (max_err_T / mu < 1e-6 ? "< 1e-6" : "LARGE") << std::endl;
      ifem_tests::check_close(tag + ": S vs FD of W", max_err_S, 0., 1e-7 * mu);
      ifem_tests::check_close(tag + ": tangent vs FD of S",
                              max_err_T,
                              0.,
                              1e-6 * mu);
      // major symmetry of a hyperelastic tangent
      double asym = 0;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              asym = std::max(asym,
                              std::abs(st.tangent[i][j][k][l]
                                       - st.tangent[k][l][i][j]));
      ifem_tests::check_close(tag + ": major symmetry", asym, 0., 1e-10 * mu);
    }
}

int
main()
{
  for (const std::string name : {"St Venant-Kirchhoff",
                                 "neo-Hookean",
                                 "Mooney-Rivlin",
                                 "nearly incompressible neo-Hookean"})
    {
      MaterialParameters p;
      p.name          = name;
      p.shear_modulus = 2.5;
      p.poisson_ratio = 0.35;
      check_material<2>(p);
      check_material<3>(p);
    }
  // a given bulk modulus, nearly incompressible
  MaterialParameters p;
  p.name          = "nearly incompressible neo-Hookean";
  p.shear_modulus = 1.;
  p.poisson_ratio = 0.3;
  p.bulk_modulus  = 100.;
  check_material<3>(p);
  ifem_tests::check_close("kappa given", p.kappa(), 100., 0.);
  p.bulk_modulus = 0.;
  ifem_tests::check_close("kappa from mu, nu",
                          p.kappa(),
                          2. * 1.3 / 1.2,
                          1e-14);
  return ifem_tests::exit_code();
}
