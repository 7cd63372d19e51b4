/**
 * @file
 * The IFEM driver, `Problem type = fsi` (design.md, section 3, "The IFEM
 * step"; Section 2.2 of the paper): one Eulerian fluid (fluid::NavierStokes)
 * and any number of Lagrangian solids (solid::Solid) coupled by the discrete
 * delta functions of coupling::Transfer.
 */
#ifndef ifem_fsi_fsi_problem_h
#define ifem_fsi_fsi_problem_h

#include <ifem/base/parameters.h>
#include <ifem/base/time_stepping.h>
#include <ifem/fluid/parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  class Statistics;
  class PVDRecord;

  namespace fluid
  {
    template <int dim>
    class NavierStokes;
    template <int dim>
    class Monitors;
  } // namespace fluid
  namespace solid
  {
    template <int dim>
    class Solid;
  }
  namespace coupling
  {
    template <int dim>
    class Transfer;
  }
  namespace physics
  {
    template <int dim>
    class ForceTerm;
  }

  namespace fsi
  {
    using namespace dealii;

    template <int dim>
    class ImplicitElasticity;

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
       * is left out of the spread force (issue 5, "semi-implicit
       * inertia"). One fluid solve per step.
       */
      semi_implicit,
      /**
       * The semi-implicit step with the solid's elastic force at the end
       * of the step inside the fluid's Newton solve (issue 5): the force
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

    /**
     * Runs one IFEM scene.
     *
     * Parameters: the fluid's subsections (as for `Problem type = fluid`),
     * `Coupling` (the kernel), `Output`, `Monitors` (fluid monitors) and
     * `FSI`:
     * - `Solids`: a comma-separated list of names; for each NAME a
     *   subsection `NAME` holds a complete solid description (its own
     *   `Mesh`, `Solid` material, density, `Dirichlet boundaries` for fixed
     *   nodes, `Monitor points`) as for `Problem type = solid`. The solid's
     *   `Time integration`, `Gravity` and `Output` entries are not used;
     *   its field files go to `Output directory/NAME/`.
     * - `Coupling scheme` (explicit | subiterated | semi-implicit),
     *   `Gravity` (acts on
     *   rho_s - rho_f, i.e. buoyancy; the fluid pressure is the one without
     *   the hydrostatic part), `Maximum velocity` (blow-up guard), and the
     *   sub-iteration controls.
     *
     * statistics.csv: time, step, newton_iterations, linear_iterations,
     * coupling_iterations, wall_time, the fluid monitors, momentum_x/y(/z)
     * (fluid momentum plus the solids' excess momentum), and per solid NAME:
     * NAME_x, NAME_y, (NAME_z) (centre of mass), NAME_vx, ... (mean
     * velocity), NAME_volume, NAME_volume_change ((V - V0) / V0),
     * NAME_force_x, ... (the force the solid exerts on the fluid, summed over
     * the fluid DoFs after spreading), NAME_force_balance (|sum_J F_J -
     * sum_I f_I|: nonzero only where force lands on Dirichlet DoFs),
     * NAME_power (sum_I f_I . v_I), NAME_power_mismatch (|F . v - sum_I f_I .
     * v_I|), NAME_kinetic_energy, NAME_strain_energy, and the displacements
     * P_ux, P_uy, (P_uz) of the solid's monitor points P.
     *
     * Failures (a solid leaving the fluid domain, a NaN, a velocity above
     * `Maximum velocity`, an inverted solid element, a fluid Newton
     * failure): the fields of the last good step are written and
     * SolverFailure says what happened, at which step, and what to try.
     */
    template <int dim>
    class FSIProblem : public Problem
    {
    public:
      /**
       * Declares every entry; the solid subsections are those named in
       * `FSI/Solids` of @p prm_text (the parameter file).
       */
      static void
      declare_parameters(ParameterHandler &prm, const std::string &prm_text);

      /** Parses and checks all parameters; creates the solids' meshes. */
      explicit FSIProblem(ParameterHandler &prm);
      ~FSIProblem() override;

      /** setup(), then all time steps with output. */
      void
      run() override;

      /**
       * Creates the fluid mesh and DoFs, the transfers, the initial state,
       * the output directory, parameters.prm and the statistics row of
       * step 0. run() calls it; a custom program may call it and then
       * do_time_step() itself.
       */
      void
      setup();

      /** One IFEM time step (with its statistics row and field output). */
      void
      do_time_step();

      /** Writes the fluid and solid field files of the current state. */
      void
      write_output();

      /** @name Access for tests and custom programs */
      /** @{ */
      fluid::NavierStokes<dim> &
      get_fluid();
      unsigned int
      n_solids() const;
      solid::Solid<dim> &
      get_solid(const unsigned int i);
      const std::string &
      solid_name(const unsigned int i) const;
      /** The solid's nodal velocities v_s^n (node order of the solid). */
      const std::vector<Tensor<1, dim>> &
      solid_velocities(const unsigned int i) const;
      Statistics &
      get_statistics();
      double
      time() const;
      unsigned int
      step_number() const;
      /**
       * int rho_f v dx over the fluid plus sum_s (rho_s - rho_f) int v_s
       * dOmega_0 over the solids: the total momentum of the IFEM continuum.
       */
      Tensor<1, dim>
      total_momentum() const;
      /** The fluid part int rho_f v dx of total_momentum(). */
      Tensor<1, dim>
      fluid_momentum() const;
      /** (rho_s - rho_f) int v_s dOmega_0 of solid @p i. */
      Tensor<1, dim>
      solid_excess_momentum(const unsigned int i) const;
      /** Adds a physics term to solid @p i (see physics::ForceTerm). */
      void
      add_force_term(const unsigned int                       i,
                     std::unique_ptr<physics::ForceTerm<dim>> term);
      /** @} */

    private:
      struct SolidData;

      /** Positions of solid @p s's quadrature points, cell by cell. */
      std::vector<Point<dim>>
      quadrature_positions(const SolidData &s) const;
      /** Eq. 13a at the solid's current configuration. */
      std::vector<Tensor<1, dim>>
      compute_fsi_force(SolidData &s, const std::vector<Tensor<1, dim>> &acc);
      /** Spreads all solids' forces at their current positions. */
      void
      spread_forces(TrilinosWrappers::MPI::Vector &total);
      /**
       * Spreads all solids' lumped excess masses (rho_s - rho_f) M_a at
       * their current positions (semi-implicit scheme).
       */
      void
      spread_masses(TrilinosWrappers::MPI::Vector &total);
      /** Interpolates the fluid velocity to every solid's nodes. */
      void
      interpolate_velocities(std::vector<std::vector<Tensor<1, dim>>> &v);
      /** Sets the transfers of every solid to its current positions. */
      void
      locate_solids();
      /** Solid displacement = u0 + dt v (node order), fixed nodes kept. */
      void
      set_positions(SolidData                         &s,
                    const Vector<double>              &u_start,
                    const std::vector<Tensor<1, dim>> &v,
                    const double                       dt);
      /** Re-solves the current fluid time step with the current force. */
      void
      resolve_fluid(const TrilinosWrappers::MPI::Vector &force,
                    unsigned int                        &newton,
                    unsigned int                        &linear);
      /** Checks a velocity set; throws SolverFailure. */
      void
      check_velocities(const SolidData                   &s,
                       const std::vector<Tensor<1, dim>> &v) const;
      /** min J over the solid's quadrature points. */
      double
      min_jacobian(const SolidData &s) const;
      void
      record_statistics(const unsigned int newton,
                        const unsigned int linear,
                        const unsigned int coupling,
                        const double       wall);
      /**
       * Writes Output directory/checkpoint.*: the fluid's (NavierStokes::
       * save) and checkpoint.fsi (rank 0, text with 17 digits: the step,
       * the statistics row count, the output counters, every solid's
       * displacement, v_s^n, v_s^{n-1} and int v_s dOmega_0).
       */
      void
      save_checkpoint();
      /**
       * One pass of `FSI/Refinement levels near solids`: flags the fluid
       * cells near a solid node below the target level for refinement and
       * those away from all solids above the initial level for coarsening.
       * With @p transfer_state, NavierStokes::refine_flagged_cells()
       * transfers the fluid state and the driver's vectors and transfers
       * are rebuilt; without, only the mesh changes (before setup()).
       */
      void
      refine_near_solids(const bool transfer_state);
      /** Reads checkpoint.fsi (after the fluid's load()); InputError. */
      void
      load_solids(const std::string &filename);
      /** Writes the last good state and throws SolverFailure. */
      [[noreturn]] void
      fail(const std::string &what);

      ParameterHandler  &prm;
      MPI_Comm           comm;
      ConditionalOStream pcout;
      /** Wall time of solid, coupling and fluid parts (printed by run()). */
      mutable TimerOutput           timer;
      fluid::NavierStokesParameters fluid_params;
      OutputParameters              output;
      CouplingScheme                scheme;
      /** `FSI/Position update = heun` (explicit scheme). */
      bool heun_update = false;
      /** Semi-implicit / implicit: (v . grad) v in the excess inertia. */
      bool           excess_convection = true;
      Tensor<1, dim> gravity;
      double         max_velocity;
      double         subiteration_tolerance;
      double         subiteration_abs_tolerance;
      unsigned int   max_subiterations;
      double         initial_relaxation;
      /** `FSI/Refinement ...`: levels, interval, band; the initial level. */
      unsigned int refinement_levels   = 0;
      unsigned int refinement_interval = 1;
      double       refinement_band     = 2;
      unsigned int base_level          = 0;
      /** `FSI/Wall repulsion stiffness` and `distance` (0: off / auto). */
      double wall_stiffness = 0, wall_distance = 0;
      /** `Output/Checkpoint interval` (0: none) and `Output/Restart`. */
      unsigned int checkpoint_interval = 0;
      bool         restart             = false;
      /** `FSI/Force solids`: indices of the solids in drag and lift. */
      std::vector<unsigned int> force_solids;
      /** 2 / (rho U^2 A) of the monitors' coefficients. */
      double coefficient_scale = 0;
      /** The implicit scheme's coupling term (set anew every step). */
      std::shared_ptr<ImplicitElasticity<dim>> elastic_term;
      /** Whether the solids' excess mass goes to the fluid's mass term. */
      bool
                                                spreads_mass() const;
      std::unique_ptr<fluid::NavierStokes<dim>> ns;
      std::unique_ptr<fluid::Monitors<dim>>     monitors;
      std::vector<std::unique_ptr<SolidData>>   solids;
      std::unique_ptr<Statistics>               statistics;
      std::unique_ptr<PVDRecord>                fluid_record;
      /** Per velocity component, the locally owned fluid DoFs. */
      std::vector<IndexSet> component_dofs;
      /** The time derivative for the monitors (sub-iterated steps). */
      TrilinosWrappers::MPI::Vector time_derivative;
      /** The fluid solution of the first solve of a sub-iterated step. */
      TrilinosWrappers::MPI::Vector first_solution;
      unsigned int                  n_output_files   = 0;
      unsigned int                  last_output_step = 0;
      bool                          is_set_up        = false;
      /** The step being computed and its start time (for messages). */
      unsigned int step_in_progress = 0;
      double       time_n           = 0;
      double       wall_start       = 0;
    };

    /** The scheme called @p name; InputError naming `FSI/Coupling scheme`. */
    CouplingScheme
    coupling_scheme_from_name(const std::string &name);
  } // namespace fsi
} // namespace ifem

#endif
