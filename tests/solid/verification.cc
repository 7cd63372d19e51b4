// Verification of the solid discretization:
// 1. patch test: a uniform finite deformation F0 on a distorted mesh,
//    Dirichlet on the left edge and the exact traction P(F0) N on the
//    others, is reproduced to round-off at every node (Q1 and Q2, 2d; 3d
//    Q1 with Dirichlet on all faces);
// 2. a manufactured solution of the nonlinear (neo-Hookean) problem with
//    the body force b = -Div P(u_exact) (by central differences of the exact
//    P), Dirichlet data from u_exact: Q1 errors in L2 and H1 over 4 meshes,
//    with asserted orders 2 and 1 (Q2: 3 and 2).
#include <ifem/solid/materials.h>

#include <deal.II/base/function.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "solid_test_util.h"

using namespace dealii;

template <int dim>
std::string
affine_expression(const Tensor<2, dim> &F0)
{
  // u = (F0 - I) X as muparser text
  const char        *var[3] = {"x", "y", "z"};
  std::ostringstream os;
  os << std::setprecision(17);
  for (unsigned int i = 0; i < dim; ++i)
    {
      if (i)
        os << "; ";
      for (unsigned int j = 0; j < dim; ++j)
        os << (j ? " + " : "") << "(" << F0[i][j] - (i == j ? 1. : 0.) << ")*"
           << var[j];
    }
  return os.str();
}

template <int dim>
void
patch_test(const unsigned int degree)
{
  Tensor<2, dim> F0;
  for (unsigned int i = 0; i < dim; ++i)
    for (unsigned int j = 0; j < dim; ++j)
      F0[i][j] = (i == j ? 1.1 : 0.) + 0.07 * (i + 1) - 0.05 * j;
  ifem::solid::MaterialParameters mp;
  mp.name                       = "neo-Hookean";
  mp.shear_modulus              = 1.;
  mp.poisson_ratio              = 0.3;
  const auto           material = ifem::solid::create_material<dim>(mp);
  const Tensor<2, dim> P0
    = F0 * Tensor<2, dim>(material->stress(symmetrize(transpose(F0) * F0)));

  std::ostringstream prm_text;
  prm_text << std::setprecision(17);
  prm_text
    << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
    << " set Grid arguments = "
    << (dim == 2 ? "4, 3 : 0, 0 : 1, 1" : "3, 2, 2 : 0, 0, 0 : 1, 1, 1")
    << " : true\nend\n"
    << "subsection Solid\n set Material = neo-Hookean\n"
    << " set Shear modulus = 1\n set Poisson ratio = 0.3\n"
    << " set Finite element degree = " << degree
    << "\n"
    // distorts the interior: cells are no parallelograms
    << " set Mesh transformation = "
    << (dim == 2 ? "x + 0.1*sin(pi*x)*sin(pi*y); y + 0.08*sin(2*pi*x)*sin(pi*y)"
                 : "x + 0.1*sin(pi*x)*sin(pi*y)*sin(pi*z); y; z")
    << "\n";
  if (dim == 2)
    {
      // Dirichlet on the left, the exact traction P0 N on the others
      prm_text << " set Dirichlet boundaries = 0 : " << affine_expression(F0)
               << "\n set Traction boundaries = ";
      const int    ids[3]        = {1, 2, 3};
      const double normals[3][2] = {{1, 0}, {0, -1}, {0, 1}};
      for (unsigned int k = 0; k < 3; ++k)
        {
          Tensor<1, dim> N;
          N[0]                   = normals[k][0];
          N[1]                   = normals[k][1];
          const Tensor<1, dim> t = P0 * N;
          prm_text << (k ? " | " : "") << ids[k] << " : " << t[0] << "; "
                   << t[1];
        }
      prm_text << "\n";
    }
  else
    {
      prm_text << " set Dirichlet boundaries = ";
      for (unsigned int id = 0; id < 6; ++id)
        prm_text << (id ? " | " : "") << id << " : " << affine_expression(F0);
      prm_text << "\n";
    }
  prm_text
    << " set Gravity = 0; 0; 0\n"
    << " subsection Time integration\n  set Load steps = 2\n end\n"
    << " subsection Solver\n  set Newton relative tolerance = 1e-12\n end\n"
    << "end\n";
  ParameterHandler prm;
  auto             solid = make_solid<dim>(prm, prm_text.str());
  solid->solve_static();
  double     err = 0;
  const auto X   = solid->reference_positions();
  const auto x   = solid->current_positions();
  for (unsigned int n = 0; n < X.size(); ++n)
    err = std::max(err, (x[n] - Point<dim>(F0 * X[n])).norm());
  std::cout << "patch test " << dim << "d Q" << degree << ": " << X.size()
            << " nodes, max |x - F0 X| " << (err < 1e-10 ? "< 1e-10" : "LARGE")
            << std::endl;
  ifem_tests::check_close("patch test " + std::to_string(dim) + "d Q"
                            + std::to_string(degree),
                          err,
                          0.,
                          1e-10);
}

// The manufactured solution and its body force b = -Div P / rho.
const double amp = 0.1;
Tensor<1, 2>
u_exact(const Point<2> &p)
{
  return Tensor<1, 2>(
    {amp * std::sin(p[0] + 2 * p[1]), amp * (std::cos(2 * p[0] - p[1]) - 1)});
}
Tensor<2, 2>
grad_u_exact(const Point<2> &p)
{
  Tensor<2, 2> g;
  g[0][0] = amp * std::cos(p[0] + 2 * p[1]);
  g[0][1] = 2 * amp * std::cos(p[0] + 2 * p[1]);
  g[1][0] = -2 * amp * std::sin(2 * p[0] - p[1]);
  g[1][1] = amp * std::sin(2 * p[0] - p[1]);
  return g;
}

class ExactU : public Function<2>
{
public:
  ExactU()
      : Function<2>(2)
  {}
  double
  value(const Point<2> &p, const unsigned int c) const override
  {
    return u_exact(p)[c];
  }
  Tensor<1, 2>
  gradient(const Point<2> &p, const unsigned int c) const override
  {
    return grad_u_exact(p)[c];
  }
};

class BodyForce : public Function<2>
{
public:
  BodyForce(const ifem::solid::Material<2> &m)
      : Function<2>(2)
      , material(m)
  {}
  Tensor<2, 2>
  P(const Point<2> &p) const
  {
    Tensor<2, 2> F = grad_u_exact(p);
    F[0][0] += 1;
    F[1][1] += 1;
    return F * Tensor<2, 2>(material.stress(symmetrize(transpose(F) * F)));
  }
  double
  value(const Point<2> &p, const unsigned int c) const override
  {
    const double h   = 1e-4;
    double       div = 0;
    for (unsigned int d = 0; d < 2; ++d)
      {
        Tensor<1, 2> e;
        e[d] = h;
        div += (P(p + e)[c][d] - P(Point<2>(p - e))[c][d]) / (2 * h);
      }
    return -div; // rho = 1
  }
  const ifem::solid::Material<2> &material;
};

void
convergence(const unsigned int degree)
{
  ifem::solid::MaterialParameters mp;
  mp.name                        = "neo-Hookean";
  mp.shear_modulus               = 1.;
  mp.poisson_ratio               = 0.3;
  const auto          material   = ifem::solid::create_material<2>(mp);
  const std::string   exact_text = "0.1*sin(x + 2*y); 0.1*(cos(2*x - y) - 1)";
  std::vector<double> l2, h1;
  std::cout << "manufactured solution, Q" << degree
            << ":\n  n     L2 error    rate   H1 error    rate\n";
  for (unsigned int n = 4; n <= 32; n *= 2)
    {
      std::ostringstream t;
      t << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
        << " set Grid arguments = " << n << ", " << n
        << " : 0, 0 : 1, 1 : true\nend\n"
        << "subsection Solid\n set Material = neo-Hookean\n"
        << " set Shear modulus = 1\n set Poisson ratio = 0.3\n"
        << " set Finite element degree = " << degree << "\n"
        << " set Dirichlet boundaries = 0 : " << exact_text
        << " | 1 : " << exact_text << " | 2 : " << exact_text
        << " | 3 : " << exact_text
        << "\n subsection Time integration\n  set Load steps = 2\n end\n"
        << " subsection Solver\n  set Newton relative tolerance = 1e-11\n end\n"
        << "end\n";
      ParameterHandler prm;
      auto             solid = make_solid<2>(prm, t.str());
      solid->set_gravity(std::make_unique<BodyForce>(*material));
      solid->solve_static();
      const auto e = solid->displacement_errors(ExactU());
      l2.push_back(e.first);
      h1.push_back(e.second);
      std::cout << std::setw(3) << n << std::scientific << std::setprecision(3)
                << "  " << e.first << "  "
                << (l2.size() > 1 ? std::log2(l2[l2.size() - 2] / e.first) : 0.)
                << "  " << e.second << "  "
                << (h1.size() > 1 ? std::log2(h1[h1.size() - 2] / e.second)
                                  : 0.)
                << std::defaultfloat << std::endl;
    }
  const double r_l2 = std::log2(l2[l2.size() - 2] / l2.back());
  const double r_h1 = std::log2(h1[h1.size() - 2] / h1.back());
  ifem_tests::check_close("L2 order Q" + std::to_string(degree),
                          r_l2,
                          degree + 1.,
                          0.15);
  ifem_tests::check_close("H1 order Q" + std::to_string(degree),
                          r_h1,
                          degree,
                          0.1);
}

// A square under a follower pressure p on its right and top edges, with
// symmetry conditions on the left and bottom: the exact solution is a
// uniform stretch x = s X with Cauchy stress -p I. For the compressible
// neo-Hookean law in plane strain, sigma_xx = (mu (s^2 - 1) + 2 lambda ln s)
// / s^2 = -p gives s. A dead load P N = -p N would give a different s.
void
pressure_test()
{
  const double mu = 1., lambda = 1.5, p = 0.3; // nu = 0.3
  double       s = 1.;
  for (unsigned int it = 0; it < 50; ++it)
    {
      const double f
        = (mu * (s * s - 1.) + 2. * lambda * std::log(s)) / (s * s) + p;
      const double df
        = (2. * mu * s + 2. * lambda / s) / (s * s)
          - 2. * (mu * (s * s - 1.) + 2. * lambda * std::log(s)) / (s * s * s);
      s -= f / df;
    }
  std::ostringstream t;
  t << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
    << " set Grid arguments = 3, 3 : 0, 0 : 1, 1 : true\nend\n"
    << "subsection Solid\n set Material = neo-Hookean\n"
    << " set Shear modulus = 1\n set Poisson ratio = 0.3\n"
    << " set Mesh transformation = x + 0.05*sin(pi*x)*sin(pi*y); y\n"
    << " set Dirichlet boundaries = 0 : 0; 0 : x | 2 : 0; 0 : y\n"
    << " set Pressure boundaries = 1 : " << p << " | 3 : " << p << "\n"
    << " subsection Time integration\n  set Load steps = 2\n end\n"
    << " subsection Solver\n  set Newton relative tolerance = 1e-12\n"
    << "  set Linear solver = gmres\n  set Linear tolerance = 1e-13\n end\n"
    << "end\n";
  ParameterHandler prm;
  auto             solid = make_solid<2>(prm, t.str());
  solid->solve_static();
  double     err = 0;
  const auto X   = solid->reference_positions();
  const auto x   = solid->current_positions();
  for (unsigned int n = 0; n < X.size(); ++n)
    err = std::max(err, (x[n] - s * X[n]).norm());
  std::cout << "follower pressure: stretch s = " << s << ", max |x - s X| "
            << (err < 1e-9 ? "< 1e-9" : "LARGE")
            << ", Newton iterations of the last step "
            << (solid->last_newton_iterations <= 6 ? "<= 6" : "> 6")
            << std::endl;
  ifem_tests::check_close("follower pressure: x = s X", err, 0., 1e-9);
  // the consistent load stiffness: Newton converges quadratically
  ifem_tests::check("follower pressure: Newton iterations <= 6",
                    solid->last_newton_iterations <= 6);
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  patch_test<2>(1);
  patch_test<2>(2);
  patch_test<3>(1);
  pressure_test();
  convergence(1);
  convergence(2);
  return ifem_tests::exit_code();
}
