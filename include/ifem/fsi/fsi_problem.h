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
#include <ifem/base/periodic_box.h>
#include <ifem/base/time_stepping.h>
#include <ifem/coupling/parameters.h>
#include <ifem/fluid/parameters.h>
#include <ifem/fsi/parameters.h>
#include <ifem/physics/interaction_term.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>

#include <deal.II/grid/tria.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  class Statistics;
  class FieldSeries;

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
    template <int dim>
    class ElectricField;
    struct ElectricFieldParameters;
  } // namespace physics

  namespace fsi
  {
    using namespace dealii;

    template <int dim>
    class ImplicitElasticity;
    template <int dim>
    class RigidConstraint;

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
     * - `Coupling scheme` (explicit | subiterated | semi-implicit |
     *   implicit), `Gravity` (acts on rho_s - rho_f, i.e. buoyancy; the
     *   fluid pressure is the one without the hydrostatic part), `Maximum
     *   velocity` (blow-up guard), `Rigid solids` and `Rigid penalty`
     *   (solids moving as rigid bodies, doc/fsi.md "Rigid solids"), and
     *   the sub-iteration controls (FSIParameters).
     *
     * `Interactions`: the force terms between the solids
     * (physics::InteractionParameters, doc/physics.md), evaluated once per
     * force evaluation at the solids' current configuration and added to
     * f_ext of Eq. 13a in every coupling scheme.
     *
     * statistics.csv: time, step, newton_iterations, linear_iterations,
     * coupling_iterations, wall_time, the fluid monitors, momentum_x/y(/z)
     * (fluid momentum plus the solids' excess momentum), and per solid NAME:
     * NAME_x, NAME_y, (NAME_z) (centre of mass), NAME_vx, ... (mean
     * velocity), NAME_volume, NAME_volume_change ((V - V0) / V0), with
     * `Solid/Enclosed volume boundaries` NAME_enclosed_volume and
     * NAME_enclosed_volume_change (the cavity's),
     * NAME_force_x, ... (the force the solid exerts on the fluid, summed over
     * the fluid DoFs after spreading), NAME_force_balance (|sum_J F_J -
     * sum_I f_I|: nonzero only where force lands on Dirichlet DoFs),
     * NAME_power (sum_I f_I . v_I), NAME_power_mismatch (|F . v - sum_I f_I .
     * v_I|), NAME_kinetic_energy, NAME_strain_energy, and the displacements
     * P_ux, P_uy, (P_uz) of the solid's monitor points P; per
     * interaction term with an energy, TERM_energy (Phi_h at the step's
     * last force evaluation; TERM is the term's label).
     *
     * Copies (`NAME/Copies`, doc/fsi.md): a solid subsection that places
     * copies of its mesh yields the solids NAME_1, NAME_2, ..., each with
     * its own Solid and transfers; their solid columns are written only
     * with `Statistics per cell`, and the group's aggregates always:
     * NAME_mean_volume_change and NAME_max_volume_change (of |dV/V| over
     * the copies), NAME_clusters (copies joined by surfaces closer than
     * `Cluster distance`) and NAME_x, NAME_y, (NAME_z) (the volume-weighted
     * centroid of the suspension). Two solids whose surface nodes come
     * closer than the smaller of their smallest cell diameters with no
     * interaction term acting between them get a warning naming the pair,
     * once per pair.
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
      /**
       * Phi_h of interaction term @p i (`Interactions/Terms` order) at the
       * last force evaluation; 0 for a term without an energy.
       */
      double
      interaction_energy(const unsigned int i) const;
      /**
       * The pairs of solids (indices, a < b) warned of so far as coming
       * into contact without an interaction term, in the order warned.
       */
      const std::vector<std::pair<unsigned int, unsigned int>> &
      near_contact_warnings() const;
      /**
       * The electric field of `subsection Electric field` (solved by
       * setup() and then per `Re-solve interval`); null without it.
       */
      const physics::ElectricField<dim> *
      get_electric_field() const;
      /** @} */

    private:
      struct SolidData;

      /** The copies of one solid subsection (`NAME/Copies`, groups.cc). */
      struct CopyGroup
      {
        std::string  name;
        unsigned int first = 0, size = 0;
        bool         per_cell_statistics = false;
        double       cluster_distance    = 0;
      };

      /**
       * Creates the solid(s) of the subsection @p name of FSI/Solids: one
       * solid, or its copies (a CopyGroup); InputError naming the entry.
       */
      void
      create_solids(const std::string &name);
      /** The group's aggregate columns (statistics.cc calls it). */
      void
      record_group_statistics(const CopyGroup &group);
      /**
       * The near-contact warning: pairs of solids closer than one solid
       * cell with no interaction term between them, once per pair.
       */
      void
      check_near_contacts();
      /**
       * InputError naming FSI/Solids if two solids overlap at t = 0: a
       * boundary node of one lies in the other. Copies of one solid are
       * checked by their placement; here every other pair is, where the
       * boxes of their nodes meet.
       */
      void
      check_initial_overlaps() const;

      /** What one coupling scheme's step gives. */
      struct StepResult
      {
        /** v^{n+1} of every solid's nodes (node order of each solid). */
        std::vector<std::vector<Tensor<1, dim>>> velocities;
        unsigned int                             newton_iterations   = 0;
        unsigned int                             linear_iterations   = 0;
        unsigned int                             coupling_iterations = 1;
      };

      /**
       * @name The coupling schemes (solver_schemes.cc)
       * Each takes the state at t^n to the solid velocities v^{n+1} and
       * leaves the fluid at t^{n+1}; do_time_step() then moves the solids.
       * A failure throws SolverFailure; do_time_step() restores the solids
       * and reports it.
       */
      /** @{ */
      StepResult
      explicit_step();
      StepResult
      semi_implicit_step();
      StepResult
      implicit_step();
      StepResult
      subiterated_step();
      /** @} */

      /**
       * The sum of the interaction terms' volume stiffnesses of solid @p i
       * (physics::InteractionTerm::enclosed_volume_stiffness()), which the
       * implicit scheme takes inside the fluid's solve.
       */
      double
      volume_stiffness(const unsigned int i) const;

      /**
       * @name The parts of a step (Section 2.2 of the paper)
       */
      /** @{ */
      /** (v^n - v^{n-1}) / dt: the explicit scheme's lagged acceleration. */
      std::vector<Tensor<1, dim>>
      lagged_acceleration(const SolidData &s) const;
      /**
       * The acceleration in the spread force when the excess mass is in
       * the fluid's mass term: none, or its convective part (`FSI/Excess
       * convection`); a solid lighter than the fluid keeps the lagged one.
       */
      std::vector<Tensor<1, dim>>
      excess_acceleration(const SolidData &s) const;
      /**
       * Eq. 13a at the solid's current configuration with the nodal
       * accelerations @p acc: the force on the free components into
       * s.force, the held components' share into s.support_force.
       */
      void
      compute_fsi_force(SolidData &s, const std::vector<Tensor<1, dim>> &acc);
      /**
       * The interaction terms' nodal forces on every solid at the solids'
       * current configuration (into s.interaction_force, which
       * compute_fsi_force() adds to f_ext) and their energies.
       */
      void
      compute_interaction_forces();
      /**
       * @name The electric field (electric_coupling.cc)
       * `subsection Electric field`: the quasi-static potential on the fluid
       * mesh, solved at the first step and every `Re-solve interval`
       * steps (and again after refinement or a restart), for the terms
       * that use it (electrophoresis, dielectrophoresis).
       */
      /** @{ */
      /**
       * Reads `Electric field` if the scene declares it; InputError naming
       * a term that uses the field when there is none.
       */
      void
      parse_electric_field_parameters();
      /** Creates the field and hands it to the terms that use it. */
      void
      setup_electric_field();
      /**
       * Solves the field if the step @p step is due or the mesh changed;
       * hands the electro-osmotic slip of the field at the next time level
       * to the fluid's `electro-osmotic` walls.
       */
      void
      update_electric_field(const unsigned int step);
      /** Writes phi, E and |E_rms|^2 of output step @p step. */
      void
      write_electric_field(const unsigned int step);
      /**
       * `Solid media`: per fluid cell, the medium mixed with the solids'
       * materials by the volume fraction chi that they cover, chi_J =
       * sum_a phi_J(x_a) V_a / int N_J (the kernel's spread of the solid
       * nodes' lumped volumes over the fluid nodes' volumes), averaged
       * over the cell's nodes; handed to the field before it is solved.
       */
      void
      set_solid_media();
      /** @} */
      /** The interaction terms' end_time_step() at the accepted x^{n+1}. */
      void
      end_interaction_step();
      /** Eq. 13b: spreads all solids' forces (into their s.spread). */
      TrilinosWrappers::MPI::Vector
      spread_forces();
      /**
       * Spreads all solids' lumped excess masses (rho_s - rho_f) M_a and
       * hands them to the fluid's mass term.
       */
      void
      apply_masses();
      /** The inertia -sum_J m_J (du/dt)_J the excess mass put on the fluid. */
      void
      record_excess_inertia();
      /** Eq. 13e at the solids' current positions, checked. */
      std::vector<std::vector<Tensor<1, dim>>>
      interpolate_velocities();
      /**
       * Heun's rule on the new fluid field: the average of @p v at x^n and
       * at the Euler predictor x^n + dt v.
       */
      void
      average_with_predictor(std::vector<std::vector<Tensor<1, dim>>> &v);
      /** The power of the forces put on the fluid, both ways. */
      void
      compute_power(const std::vector<std::vector<Tensor<1, dim>>> &v);
      /**
       * The solids at the end of the step with velocities @p v: the
       * scheme's position rule, checked (an inverted element, a solid
       * outside the fluid domain: SolverFailure), the transfers relocated.
       */
      void
      move_solids(const std::vector<std::vector<Tensor<1, dim>>> &v);
      /**
       * @name Rigid solids (rigid_solids.cc; doc/fsi.md, "Rigid solids")
       */
      /** @{ */
      /**
       * Installs the rigidity constraint (RigidConstraint) of the rigid
       * solids at their current positions in the fluid's next solve.
       */
      void
      set_rigid_constraint();
      /**
       * Replaces the interpolated nodal velocities @p v of rigid solid
       * @p s by their rigid projection; records the non-rigid part.
       */
      void
      project_rigid(SolidData &s, std::vector<Tensor<1, dim>> &v) const;
      /**
       * The exact rigid motion of @p s over the step from x^n with the
       * rigid projection of @p v at x^n; the nodal velocities of the
       * rigid field at x^{n+1}.
       */
      void
      move_rigid(SolidData &s, const std::vector<Tensor<1, dim>> &v);
      /** The rigid columns of record_solid_statistics(). */
      void
      record_rigid_statistics(const SolidData &s);
      /** @} */
      /** Back to the configuration at t^n (after a failure). */
      void
      restore_solids();
      /** Sets the transfers of every solid to its current positions. */
      void
      locate_solids();
      /**
       * Translates the solids that have left through their `Re-entry`
       * boundary to the opposite one (re_entry.cc); once per accepted
       * step, at x^{n+1}.
       */
      void
      re_enter_solids();
      /** @} */

      /** Throws SolverFailure if a node of @p s is too fast or not finite. */
      void
      check_velocities(const SolidData                   &s,
                       const std::vector<Tensor<1, dim>> &v) const;
      /** Writes a statistics row and the progress line (statistics.cc). */
      void
      record_statistics(const StepResult &result, const double wall);
      /** record_statistics()' columns of one solid; the fluid's force on it. */
      Tensor<1, dim>
      record_solid_statistics(SolidData &s);
      /**
       * Writes Output directory/checkpoint.* (checkpoint.cc): the fluid's
       * (NavierStokes::save) and checkpoint.fsi (rank 0, text with 17
       * digits: the step, the statistics row count, the output counters,
       * every solid's d^n, d^{n-1}, v_s^n, v_s^{n-1} and int v_s dOmega_0,
       * in an order that does not depend on the number of ranks).
       */
      void
      save_checkpoint();
      /** Reads checkpoint.fsi (after the fluid's load()); InputError. */
      void
      load_solids(const std::string &filename);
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
      /** The driver's vectors in the fluid's DoF layout (after a change). */
      void
      setup_fluid_vectors();
      /**
       * The solids' initial state: displacement and velocity from their
       * .prm, the lumped excess mass; InputError for an inverted element.
       */
      void
      setup_solids();
      /** Hands the fluid mesh to the interaction terms (set_fluid_mesh). */
      void
      pass_fluid_mesh_to_terms();
      /** Writes the last good state and throws SolverFailure. */
      [[noreturn]] void
      fail(const std::string &what);

      ParameterHandler  &prm;
      MPI_Comm           comm;
      ConditionalOStream pcout;
      /** Wall time of solid, coupling and fluid parts (printed by run()). */
      mutable TimerOutput            timer;
      fluid::NavierStokesParameters  fluid_params;
      OutputParameters               output;
      FSIParameters                  params;
      coupling::TransferParameters   coupling_params;
      physics::InteractionParameters interaction_params;
      /** `Interactions/Terms`, in order, and their last energies. */
      std::vector<std::unique_ptr<physics::InteractionTerm<dim>>>
                          interaction_terms;
      std::vector<double> interaction_energies;
      /** `Electric field`, if the scene has that subsection. */
      std::unique_ptr<physics::ElectricFieldParameters> electric_params;
      std::unique_ptr<physics::ElectricField<dim>>      electric_field;
      std::unique_ptr<FieldSeries>                      electric_record;
      /** The solids of each `Electric field/Solid media` item. */
      std::vector<std::vector<unsigned int>> medium_solids;
      Tensor<1, dim>                         gravity;
      /** The fluid's `electro-osmotic` walls: boundary id -> zeta. */
      std::map<types::boundary_id, double> electro_osmotic_zeta;

      /**
       * The fluid's periodic directions; the solids' positions stay
       * unwrapped (continuous) across them.
       */
      PeriodicBox<dim> periodic_box;
      /** The initial finest level of the fluid mesh. */
      unsigned int base_level = 0;
      /** `FSI/Force solids`: indices of the solids in drag and lift. */
      std::vector<unsigned int> force_solids;
      /** 2 / (rho U^2 A) of the monitors' coefficients. */
      double coefficient_scale = 0;
      /** The implicit scheme's coupling term (set anew every step). */
      std::shared_ptr<ImplicitElasticity<dim>> elastic_term;
      /** The rigidity constraint of the rigid solids (set every step). */
      std::shared_ptr<RigidConstraint<dim>>     rigid_term;
      std::unique_ptr<fluid::NavierStokes<dim>> ns;
      std::unique_ptr<fluid::Monitors<dim>>     monitors;
      std::vector<std::unique_ptr<SolidData>>   solids;
      /** The solids' names (copies expanded), in order. */
      std::vector<std::string> solid_names;
      std::vector<CopyGroup>   copy_groups;
      /** The coarse fluid mesh (serial), for placing copies. */
      std::unique_ptr<Triangulation<dim>>                coarse_fluid_mesh;
      std::vector<std::pair<unsigned int, unsigned int>> warned_pairs;
      std::unique_ptr<Statistics>                        statistics;
      std::unique_ptr<FieldSeries>                       fluid_record;
      /** Per velocity component, the locally owned fluid DoFs. */
      std::vector<IndexSet> component_dofs;
      /** The fluid's du/dt of the step, for the monitors. */
      TrilinosWrappers::MPI::Vector time_derivative;
      unsigned int                  n_output_files   = 0;
      unsigned int                  last_output_step = 0;
      bool                          is_set_up        = false;
      /** The step being computed and its start time (for messages). */
      unsigned int step_in_progress = 0;
      double       time_n           = 0;
      double       wall_start       = 0;
    };
  } // namespace fsi
} // namespace ifem

#endif
