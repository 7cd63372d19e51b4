#include <ifem/base/exceptions.h>
#include <ifem/solid/materials.h>

#include <deal.II/base/tensor.h>

#include <cmath>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      /**
       * The 3d invariants I1, I2, J of C (plane strain in 2d: C_33 = 1) and
       * their first and second derivatives with respect to C. All isotropic
       * laws below are W(I1, I2, J), so S and dS/dE follow by the chain
       * rule from the partial derivatives of W alone; that keeps each law
       * to a few lines that can be checked by hand.
       */
      template <int dim>
      struct Invariants
      {
        double                  I1, I2, J;
        SymmetricTensor<2, dim> dI1, dI2, dJ;
        SymmetricTensor<4, dim> d2I2, d2J;

        Invariants(const SymmetricTensor<2, dim> &C, const bool second)
        {
          const double extra              = 3 - dim; // C_33 = 1 in plane strain
          I1                              = trace(C) + extra;
          const double trC2               = scalar_product(C, C) + extra;
          I2                              = 0.5 * (I1 * I1 - trC2);
          J                               = std::sqrt(determinant(C));
          const SymmetricTensor<2, dim> I = unit_symmetric_tensor<dim>();
          const SymmetricTensor<2, dim> Cinv = invert(C);
          dI1                                = I;
          dI2                                = I1 * I - C;
          dJ                                 = 0.5 * J * Cinv;
          if (second)
            {
              d2I2 = outer_product(I, I) - identity_tensor<dim>();
              // -d(C^-1)/dC, symmetrised
              SymmetricTensor<4, dim> IIinv;
              for (unsigned int i = 0; i < dim; ++i)
                for (unsigned int j = i; j < dim; ++j)
                  for (unsigned int k = 0; k < dim; ++k)
                    for (unsigned int l = k; l < dim; ++l)
                      IIinv[i][j][k][l]
                        = 0.5
                          * (Cinv[i][k] * Cinv[j][l] + Cinv[i][l] * Cinv[j][k]);
              d2J = 0.25 * J * outer_product(Cinv, Cinv) - 0.5 * J * IIinv;
            }
        }
      };

      /** A law W(I1, I2, J) given by its value, gradient and Hessian. */
      template <int dim>
      class InvariantMaterial : public Material<dim>
      {
      public:
        double
        energy(const SymmetricTensor<2, dim> &C) const override
        {
          const Invariants<dim> inv(C, false);
          double                W;
          Tensor<1, 3>          g;
          Tensor<2, 3>          H;
          psi(inv.I1, inv.I2, inv.J, W, g, H);
          return W;
        }

        SymmetricTensor<2, dim>
        stress(const SymmetricTensor<2, dim> &C) const override
        {
          const Invariants<dim> inv(C, false);
          double                W;
          Tensor<1, 3>          g;
          Tensor<2, 3>          H;
          psi(inv.I1, inv.I2, inv.J, W, g, H);
          return 2. * (g[0] * inv.dI1 + g[1] * inv.dI2 + g[2] * inv.dJ);
        }

        StressAndTangent<dim>
        stress_and_tangent(const SymmetricTensor<2, dim> &C) const override
        {
          const Invariants<dim> inv(C, true);
          double                W;
          Tensor<1, 3>          g;
          Tensor<2, 3>          H;
          psi(inv.I1, inv.I2, inv.J, W, g, H);
          StressAndTangent<dim> r;
          r.S = 2. * (g[0] * inv.dI1 + g[1] * inv.dI2 + g[2] * inv.dJ);
          const SymmetricTensor<2, dim> *d[3] = {&inv.dI1, &inv.dI2, &inv.dJ};
          SymmetricTensor<4, dim>        T = g[1] * inv.d2I2 + g[2] * inv.d2J;
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              if (H[a][b] != 0.)
                T += H[a][b] * outer_product(*d[a], *d[b]);
          r.tangent = 4. * T;
          return r;
        }

      protected:
        /** W and its first and second partial derivatives in (I1, I2, J). */
        virtual void
        psi(const double  I1,
            const double  I2,
            const double  J,
            double       &W,
            Tensor<1, 3> &g,
            Tensor<2, 3> &H) const = 0;
      };

      /** W = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2 */
      template <int dim>
      class NeoHookean : public InvariantMaterial<dim>
      {
      public:
        NeoHookean(const double mu, const double lambda)
            : mu(mu)
            , lambda(lambda)
        {}
        std::string
        name() const override
        {
          return "neo-Hookean";
        }

      protected:
        void
        psi(const double I1,
            const double,
            const double  J,
            double       &W,
            Tensor<1, 3> &g,
            Tensor<2, 3> &H) const override
        {
          const double lnJ = std::log(J);
          W       = 0.5 * mu * (I1 - 3.) - mu * lnJ + 0.5 * lambda * lnJ * lnJ;
          g[0]    = 0.5 * mu;
          g[2]    = (-mu + lambda * lnJ) / J;
          H[2][2] = (mu + lambda - lambda * lnJ) / (J * J);
        }
        const double mu, lambda;
      };

      /**
       * The volumetric energy U(J) = kappa/4 (J^2 - 1 - 2 ln J) of the
       * split laws (Simo-Taylor; convex, and infinite as J -> 0).
       */
      inline void
      volumetric(const double kappa,
                 const double J,
                 double      &U,
                 double      &dU,
                 double      &d2U)
      {
        U   = 0.25 * kappa * (J * J - 1. - 2. * std::log(J));
        dU  = 0.5 * kappa * (J - 1. / J);
        d2U = 0.5 * kappa * (1. + 1. / (J * J));
      }

      /**
       * W = c1 (J^-2/3 I1 - 3) + c2 (J^-4/3 I2 - 3) + U(J); c2 = 0 is the
       * nearly incompressible neo-Hookean law with c1 = mu/2.
       */
      template <int dim>
      class MooneyRivlin : public InvariantMaterial<dim>
      {
      public:
        MooneyRivlin(const double       c1,
                     const double       c2,
                     const double       kappa,
                     const std::string &name)
            : c1(c1)
            , c2(c2)
            , kappa(kappa)
            , law_name(name)
        {}
        std::string
        name() const override
        {
          return law_name;
        }

      protected:
        void
        psi(const double  I1,
            const double  I2,
            const double  J,
            double       &W,
            Tensor<1, 3> &g,
            Tensor<2, 3> &H) const override
        {
          double U, dU, d2U;
          volumetric(kappa, J, U, dU, d2U);
          const double Jm23 = std::pow(J, -2. / 3.);
          const double Jm43 = Jm23 * Jm23;
          W                 = c1 * (Jm23 * I1 - 3.) + c2 * (Jm43 * I2 - 3.) + U;
          g[0]              = c1 * Jm23;
          g[1]              = c2 * Jm43;
          g[2]
            = -2. / 3. * c1 * I1 * Jm23 / J - 4. / 3. * c2 * I2 * Jm43 / J + dU;
          H[0][2] = H[2][0] = -2. / 3. * c1 * Jm23 / J;
          H[1][2] = H[2][1] = -4. / 3. * c2 * Jm43 / J;
          H[2][2]           = 10. / 9. * c1 * I1 * Jm23 / (J * J)
                    + 28. / 9. * c2 * I2 * Jm43 / (J * J) + d2U;
        }
        const double      c1, c2, kappa;
        const std::string law_name;
      };

      /** W = lambda/2 (tr E)^2 + mu E:E */
      template <int dim>
      class StVenantKirchhoff : public Material<dim>
      {
      public:
        StVenantKirchhoff(const double mu, const double lambda)
            : mu(mu)
            , lambda(lambda)
        {}
        std::string
        name() const override
        {
          return "St Venant-Kirchhoff";
        }
        double
        energy(const SymmetricTensor<2, dim> &C) const override
        {
          const SymmetricTensor<2, dim> E
            = 0.5 * (C - unit_symmetric_tensor<dim>());
          return 0.5 * lambda * trace(E) * trace(E) + mu * scalar_product(E, E);
        }
        SymmetricTensor<2, dim>
        stress(const SymmetricTensor<2, dim> &C) const override
        {
          const SymmetricTensor<2, dim> E
            = 0.5 * (C - unit_symmetric_tensor<dim>());
          return lambda * trace(E) * unit_symmetric_tensor<dim>() + 2. * mu * E;
        }
        StressAndTangent<dim>
        stress_and_tangent(const SymmetricTensor<2, dim> &C) const override
        {
          StressAndTangent<dim> r;
          r.S       = stress(C);
          r.tangent = lambda
                        * outer_product(unit_symmetric_tensor<dim>(),
                                        unit_symmetric_tensor<dim>())
                      + 2. * mu * identity_tensor<dim>();
          return r;
        }

      private:
        const double mu, lambda;
      };
    } // namespace

    std::string
    material_names()
    {
      return "St Venant-Kirchhoff|neo-Hookean|Mooney-Rivlin|"
             "nearly incompressible neo-Hookean";
    }

    void
    MaterialParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Material",
                        "neo-Hookean",
                        Patterns::Selection(material_names()),
                        "The hyperelastic law. neo-Hookean: W = mu/2 (I1-3) "
                        "- mu ln J + lambda/2 (ln J)^2; nearly incompressible "
                        "neo-Hookean: mu/2 (Ibar1-3) + kappa/4 (J^2-1-2 ln J); "
                        "Mooney-Rivlin: c1 (Ibar1-3) + c2 (Ibar2-3) + the "
                        "same volumetric part.");
      prm.declare_entry("Shear modulus",
                        "1",
                        Patterns::Double(0.),
                        "mu (small-strain shear modulus).");
      prm.declare_entry("Poisson ratio",
                        "0.3",
                        Patterns::Double(-1., 0.5),
                        "nu; lambda = 2 mu nu / (1 - 2 nu).");
      prm.declare_entry("Bulk modulus",
                        "0",
                        Patterns::Double(0.),
                        "kappa of the split laws; 0: 2 mu (1 + nu) / (3 (1 - "
                        "2 nu)).");
      prm.declare_entry("Mooney-Rivlin c2 fraction",
                        "0.3",
                        Patterns::Double(0., 1.),
                        "c2 = fraction * mu / 2, c1 = (1 - fraction) mu / 2.");
    }

    void
    MaterialParameters::parse_parameters(ParameterHandler  &prm,
                                         const std::string &section)
    {
      name                      = prm.get("Material");
      shear_modulus             = prm.get_double("Shear modulus");
      poisson_ratio             = prm.get_double("Poisson ratio");
      bulk_modulus              = prm.get_double("Bulk modulus");
      mooney_rivlin_c2_fraction = prm.get_double("Mooney-Rivlin c2 fraction");
      if (!(shear_modulus > 0))
        throw InputError(section + "/Shear modulus must be positive");
      const bool split = name == "Mooney-Rivlin"
                         || name == "nearly incompressible neo-Hookean";
      if (!(poisson_ratio < 0.5) && !(split && bulk_modulus > 0))
        throw InputError(section + "/Poisson ratio = 0.5 needs a positive "
                         + section + "/Bulk modulus (and a split material)");
    }

    double
    MaterialParameters::lambda() const
    {
      return 2. * shear_modulus * poisson_ratio / (1. - 2. * poisson_ratio);
    }

    double
    MaterialParameters::kappa() const
    {
      if (bulk_modulus > 0)
        return bulk_modulus;
      return 2. * shear_modulus * (1. + poisson_ratio)
             / (3. * (1. - 2. * poisson_ratio));
    }

    template <int dim>
    std::unique_ptr<Material<dim>>
    create_material(const MaterialParameters &p)
    {
      const double mu = p.shear_modulus;
      if (p.name == "St Venant-Kirchhoff")
        return std::make_unique<StVenantKirchhoff<dim>>(mu, p.lambda());
      if (p.name == "neo-Hookean")
        return std::make_unique<NeoHookean<dim>>(mu, p.lambda());
      if (p.name == "nearly incompressible neo-Hookean")
        return std::make_unique<MooneyRivlin<dim>>(0.5 * mu,
                                                   0.,
                                                   p.kappa(),
                                                   p.name);
      if (p.name == "Mooney-Rivlin")
        {
          const double f = p.mooney_rivlin_c2_fraction;
          return std::make_unique<MooneyRivlin<dim>>((1. - f) * 0.5 * mu,
                                                     f * 0.5 * mu,
                                                     p.kappa(),
                                                     p.name);
        }
      throw InputError("Material = '" + p.name + "' is not known; known are "
                       + material_names());
    }

    template std::unique_ptr<Material<2>>
    create_material<2>(const MaterialParameters &);
    template std::unique_ptr<Material<3>>
    create_material<3>(const MaterialParameters &);
  } // namespace solid
} // namespace ifem
