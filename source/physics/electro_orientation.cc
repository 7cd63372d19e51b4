// The electro-orientation torque on rods (term `electro-orientation`):
// the torque of the rod's induced dipole, consistent with the
// dielectrophoresis of Eq. 16 (doc/electrokinetics.md, "The nanotube
// assembly").
//
// Eq. 16 for a rod is -grad U of the dipole energy U = -Gamma eps_m
// Re{K_f} n . M n of a rod along n, with M = <E E^T> the period average
// (AC phasor amplitudes: (E_re E_re^T + E_im E_im^T) / 2; DC: E E^T) and
// the transverse polarizability neglected as K_f does (slender rod); for a
// rod along the field n . M n = |E_rms|^2. Its dependence on n is the
// torque T = -n x dU/dn = 2 Gamma eps_m Re{K_f} n x (M n) (Jones,
// Electromechanics of Particles, 1995, Ch. 5), which turns a rod of
// positive Re{K_f} into the field. Eq. 16 alone has no torque in a
// uniform field.
#include <ifem/base/exceptions.h>
#include <ifem/physics/dielectric.h>
#include <ifem/physics/electric_field.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/physics/rod_monitors.h>

#include <deal.II/base/symmetric_tensor.h>

namespace ifem
{
  namespace physics
  {
    namespace
    {
      const std::string term = "electro-orientation";

      std::string
      entry_name(const std::string &entry)
      {
        return "Interactions/" + term + "/" + entry;
      }

      double
      non_negative(ParameterHandler &prm, const std::string &entry)
      {
        const double x = prm.get_double(entry);
        if (!(x >= 0))
          throw InputError(entry_name(entry) + " = " + std::to_string(x)
                           + ": must not be negative");
        return x;
      }

      /**
       * Nodal forces with zero sum whose moment about the nodes' mean c is
       * @p torque: f_a = w x (x_a - c), w = A^{-1} T, A = sum (|r|^2 1 -
       * r r^T) (2d: T / sum |r|^2 times the normal of r).
       */
      void
      add_torque(const std::vector<Point<3>> &x,
                 const Tensor<1, 3>          &torque,
                 std::vector<Tensor<1, 3>>   &forces)
      {
        Point<3> c;
        for (const auto &p : x)
          c += p / static_cast<double>(x.size());
        SymmetricTensor<2, 3> A;
        for (const auto &p : x)
          {
            const Tensor<1, 3> r = p - c;
            A += (r * r) * unit_symmetric_tensor<3>()
                 - symmetrize(outer_product(r, r));
          }
        // A rod's A is nearly singular about its axis, where T . n = 0:
        // solve in the eigenbasis and drop that direction.
        const auto   eigen = eigenvectors(A);
        Tensor<1, 3> w;
        const double largest = eigen[0].first;
        for (const auto &[lambda, v] : eigen)
          if (lambda > 1e-12 * largest)
            w += ((torque * v) / lambda) * v;
        for (unsigned int a = 0; a < x.size(); ++a)
          forces[a] += cross_product_3d(w, x[a] - c);
      }

      void
      add_torque(const std::vector<Point<2>> &x,
                 const double                 torque,
                 std::vector<Tensor<1, 2>>   &forces)
      {
        Point<2> c;
        for (const auto &p : x)
          c += p / static_cast<double>(x.size());
        double J = 0;
        for (const auto &p : x)
          J += (p - c) * (p - c);
        for (unsigned int a = 0; a < x.size(); ++a)
          {
            const Tensor<1, 2> r = x[a] - c;
            forces[a] += torque / J * Tensor<1, 2>({-r[1], r[0]});
          }
      }
    } // namespace

    /**
     * T = 2 Gamma eps_m Re{K_f} n x (M n) at the rod's node mean, n the
     * principal axis of its current nodes, applied as nodal forces of zero
     * sum (add_torque()). Entries as the `dielectrophoresis` rod's:
     * `Solids`, `Rod diameter`, `Rod length`, `Particle permittivity`,
     * `Particle conductivity`, `Surface conductance`.
     */
    template <int dim>
    class ElectroOrientation : public InteractionTerm<dim>
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm)
      {
        prm.declare_entry("Solids",
                          "all",
                          Patterns::Anything(),
                          "The rods: names of FSI/Solids, comma-separated, "
                          "or all.");
        prm.declare_entry("Rod diameter", "0", Patterns::Double(), "r.");
        prm.declare_entry("Rod length", "0", Patterns::Double(), "l.");
        prm.declare_entry("Particle permittivity",
                          "0",
                          Patterns::Double(),
                          "eps_p.");
        prm.declare_entry("Particle conductivity",
                          "0",
                          Patterns::Double(),
                          "sigma_bulk.");
        prm.declare_entry("Surface conductance",
                          "0",
                          Patterns::Double(),
                          "K_s: sigma_p = sigma_bulk + 4 K_s / r.");
      }

      ElectroOrientation(ParameterHandler               &prm,
                         const std::vector<std::string> &solid_names)
          : solids(parse_solid_list(prm.get("Solids"),
                                    solid_names,
                                    entry_name("Solids")))
      {
        diameter          = non_negative(prm, "Rod diameter");
        length            = non_negative(prm, "Rod length");
        permittivity      = non_negative(prm, "Particle permittivity");
        const double bulk = non_negative(prm, "Particle conductivity");
        const double K_s  = non_negative(prm, "Surface conductance");
        if (!(diameter > 0) || !(length > 0))
          throw InputError(entry_name("Rod diameter") + " and "
                           + entry_name("Rod length") + " must be positive");
        conductivity
          = dielectric::effective_conductivity(bulk, K_s, diameter / 2.);
      }

      std::string
      name() const override
      {
        return term;
      }

      bool
      uses_electric_field() const override
      {
        return true;
      }

      void
      set_electric_field(const ElectricField<dim> &f) override
      {
        field                        = &f;
        const auto          &p       = f.get_parameters();
        const double         omega   = p.angular_frequency();
        const double         sigma_m = p.conductivity;
        std::complex<double> K;
        if (omega > 0)
          K = dielectric::clausius_mossotti_rod(
            dielectric::complex_permittivity(permittivity, conductivity, omega),
            dielectric::complex_permittivity(p.permittivity, sigma_m, omega));
        else
          K = (conductivity - sigma_m) / sigma_m;
        // <E E^T>: phasor amplitudes carry 1/2 in AC
        coefficient = 2. * dielectric::gamma_rod(diameter, length)
                      * p.permittivity * K.real() * (omega > 0 ? 0.5 : 1.);
      }

      double
      add_nodal_forces(
        const std::vector<SolidView<dim>>        &views,
        const double                              time,
        std::vector<std::vector<Tensor<1, dim>>> &forces) const override
      {
        (void)time;
        if (field == nullptr)
          throw InputError("Interactions/" + term
                           + " needs the subsection Electric field");
        std::vector<Point<dim>> centres;
        for (const unsigned int s : solids)
          {
            Point<dim> c;
            for (const auto &x : views[s].positions)
              c += x / static_cast<double>(views[s].positions.size());
            centres.push_back(c);
          }
        const auto values = field->evaluate(centres);
        for (unsigned int i = 0; i < solids.size(); ++i)
          {
            const auto          &x = views[solids[i]].positions;
            const Tensor<1, dim> n = principal_axis(x);
            const auto          &E = values[i];
            // M n with M = E_re E_re^T + E_im E_im^T (the 1/2 is in the
            // coefficient)
            const Tensor<1, dim> Mn = (E.E_star_re * n) * E.E_star_re
                                      + (E.E_star_im * n) * E.E_star_im;
            if constexpr (dim == 3)
              add_torque(x,
                         coefficient * cross_product_3d(n, Mn),
                         forces[solids[i]]);
            else
              add_torque(x,
                         coefficient * (n[0] * Mn[1] - n[1] * Mn[0]),
                         forces[solids[i]]);
          }
        return 0;
      }

    private:
      std::vector<unsigned int> solids;
      double                    diameter = 0, length = 0;
      double                    permittivity = 0, conductivity = 0;
      double                    coefficient = 0;
      const ElectricField<dim> *field       = nullptr;
    };

    IFEM_REGISTER_FORCE_TERM("electro-orientation",
                             "T = 2 Gamma eps_m Re{K_f} n x (<E E^T> n) on "
                             "rods (the dipole torque of Eq. 16)",
                             ElectroOrientation)
  } // namespace physics
} // namespace ifem
