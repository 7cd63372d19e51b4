/**
 * @file
 * `volume`: a penalty on the change of a hollow cell's enclosed volume,
 * the global volume constraint of membrane models of the red blood cell
 * (doc/physics.md).
 */
#ifndef ifem_physics_volume_constraint_h
#define ifem_physics_volume_constraint_h

#include <ifem/physics/interaction_term.h>

#include <string>
#include <vector>

namespace ifem
{
  namespace physics
  {
    /**
     * Phi_h = sum over the solids of `Solids` of k (V - V_0)^2 / (2 V_0):
     * V the volume the solid's `Solid/Enclosed volume boundaries` enclose
     * at the current configuration (solid::Solid::enclosed_volume()), V_0
     * the reference one, k the `Stiffness` (a pressure: the cavity's
     * pressure rises by k per unit relative volume loss). The nodal force
     * f_a = -k (V - V_0) / V_0 dV/dx_a is exactly -dPhi_h/dx_a, a uniform
     * pressure on the cavity's faces (solid::Solid::enclosed_volume_
     * gradient()); it sums to zero force and torque on each solid.
     *
     * The form is that of the global volume constraint of Fedosov,
     * Caswell & Karniadakis, Biophys. J. 98 (2010) 2215, which keeps the
     * cytoplasm's volume of a membrane model; here it holds the volume the
     * IFEM interpolation lets the fluid inside a hollow cell lose. The
     * force is explicit (at the positions the driver evaluates the terms
     * at), except in the implicit coupling scheme, which takes it at the
     * end of the step with its rank-one Jacobian (fsi::ImplicitElasticity):
     * there a stiffness far above the explicit limit is stable.
     */
    template <int dim>
    class VolumeConstraint : public InteractionTerm<dim>
    {
    public:
      /** `Solids` and `Stiffness`. */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads the subsection (entered); InputError naming the entry at
       * fault (an unknown solid, a stiffness not positive).
       */
      VolumeConstraint(ParameterHandler               &prm,
                       const std::vector<std::string> &solid_names);

      std::string
      name() const override
      {
        return "volume";
      }

      /**
       * Adds the forces; InputError naming the solid if it has no
       * `Solid/Enclosed volume boundaries`.
       */
      double
      add_nodal_forces(
        const std::vector<SolidView<dim>>        &solids,
        const double                              time,
        std::vector<std::vector<Tensor<1, dim>>> &forces) const override;

      bool
      has_energy() const override
      {
        return true;
      }

      /** `Stiffness` for the solids of `Solids`, 0 for the others. */
      double
      enclosed_volume_stiffness(const unsigned int s) const override;

    private:
      /** Indices into FSI/Solids of the solids constrained. */
      std::vector<unsigned int> solids;
      double                    stiffness = 0;
    };
  } // namespace physics
} // namespace ifem

#endif
