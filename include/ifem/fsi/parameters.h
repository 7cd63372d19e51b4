/**
 * @file
 * The parameters of `Problem type = fsi` that are the driver's own: the
 * subsection `FSI` and the checkpoint entries of `Output`. The components'
 * subsections (the fluid's, `Coupling`, `Monitors`, one per solid) are
 * declared and parsed by the components themselves.
 */
#ifndef ifem_fsi_parameters_h
#define ifem_fsi_parameters_h

#include <ifem/base/checkpoint_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>
#include <vector>

namespace ifem
{
  namespace fsi
  {
    using namespace dealii;

    /** How fluid and solid are coupled within one time step. */
    enum class CouplingScheme
    {
      /**
       * The paper's semi-explicit step (Section 2.2): the FSI force of
       * Eq. 13a from the state at t^n (inertia from the last two solid
       * velocities), one implicit fluid solve, interpolation, position
       * update.
       */
      explicit_step,
      /**
       * The same step repeated inside the time step with the force
       * evaluated at the new configuration and the new acceleration, the
       * solid velocity relaxed by Aitken's rule, until the interpolated
       * velocity changes by less than `Sub-iteration tolerance`.
       */
      subiterated,
      /**
       * The explicit step with the solid's excess inertia implicit: the
       * lumped nodal mass (rho_s - rho_f) M_a of every solid is spread to
       * the fluid velocity DoFs and enters the fluid's BDF mass term
       * (NavierStokes::set_extra_mass), and the inertial part of Eq. 13a
       * is left out of the spread force. One fluid solve per step.
       */
      semi_implicit,
      /**
       * The semi-implicit step with the solid's elastic force at the end
       * of the step inside the fluid's Newton solve: the force
       * S^T (-f_int(d^{n+1}(u))) with the BDF position rule
       * d^{n+1} = d_base + c I u of the fluid's time scheme, kernels at
       * x^n, and its Jacobian (ImplicitElasticity, a
       * fluid::CouplingTerm). The other parts of Eq. 13a (fluid stress,
       * gravity, physics terms) stay explicit; the excess mass is spread
       * as for semi_implicit. The position update after the solve is the
       * same rule.
       */
      implicit
    };

    /** The scheme called @p name; InputError naming `FSI/Coupling scheme`. */
    CouplingScheme
    coupling_scheme_from_name(const std::string &name);

    /** The name of @p scheme in `FSI/Coupling scheme`. */
    std::string
    coupling_scheme_name(const CouplingScheme scheme);

    /**
     * The subsection `FSI` and `Output/Checkpoint interval`, `Output/
     * Restart`, parsed once (step-44's Parameters style).
     */
    struct FSIParameters
    {
      /** `FSI/Solids`: the names of the solids, in order. */
      std::vector<std::string> solids;
      /** `FSI/Force solids`: names among #solids. */
      std::vector<std::string> force_solids;
      CouplingScheme           scheme = CouplingScheme::explicit_step;
      /** `FSI/Position update = heun` (explicit and semi-implicit). */
      bool heun_update = false;
      /** `FSI/Excess convection` (semi-implicit and implicit). */
      bool excess_convection = true;
      /** `FSI/Gravity`, three components (z = 0 in 2d). */
      std::array<double, 3> gravity      = {{0., 0., 0.}};
      double                max_velocity = 1e3;
      /** The sub-iterated scheme's controls. */
      double       subiteration_tolerance          = 1e-6;
      double       subiteration_absolute_tolerance = 1e-10;
      unsigned int max_subiterations               = 50;
      double       initial_relaxation              = 0.5;
      /** `FSI/Refinement levels near solids`, `interval`, `band`. */
      unsigned int refinement_levels   = 0;
      unsigned int refinement_interval = 1;
      double       refinement_band     = 2;
      /**
       * `FSI/Rigid solids`: names among #solids whose velocity is
       * constrained to rigid-body motion (doc/fsi.md, "Rigid solids"), and
       * `FSI/Rigid penalty`, the factor beta of the constraint's penalty.
       */
      std::vector<std::string> rigid_solids;
      double                   rigid_penalty = 100;
      /** `Output/Checkpoint interval` and `Output/Restart`. */
      CheckpointParameters checkpoint;

      /** Declares `FSI` and the two checkpoint entries of `Output`. */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads them; InputError names the entry at fault (a name given
       * twice, a gravity with too few or a z component in 2d).
       */
      void
      parse_parameters(ParameterHandler &prm, const unsigned int dim);

      /** Whether the solids' excess mass goes to the fluid's mass term. */
      bool
      spreads_mass() const;
    };

    /**
     * The solid names of `FSI/Solids` in the text of a parameter file
     * (everything else in the text is skipped): the FSI driver declares a
     * subsection for each before the strict parse.
     */
    std::vector<std::string>
    solid_names_in_text(const std::string &prm_text);

    /**
     * Whether the text of a parameter file opens the top-level subsection
     * @p name (an optional component such as `Electric field` is declared
     * only then, so that its entries are refused where it is not used).
     */
    bool
    has_top_level_subsection(const std::string &prm_text,
                             const std::string &name);
  } // namespace fsi
} // namespace ifem

#endif
