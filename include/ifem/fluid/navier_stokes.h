/**
 * @file
 * The stabilized Q1Q1 incompressible Navier-Stokes solver (design.md,
 * section 3, "Fluid"): SUPG + PSPG + LSIC, steady/BDF1/BDF2, Newton with a
 * line search, GMRES (ILU or AMG) or a direct solver, on a
 * parallel::distributed::Triangulation with Trilinos linear algebra.
 */
#ifndef ifem_fluid_navier_stokes_h
#define ifem_fluid_navier_stokes_h

#include <ifem/base/functions.h>
#include <ifem/fluid/parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  class FieldSeries;

  namespace fluid
  {
    using namespace dealii;

    /** What one solve (a steady solve or one time step) took. */
    struct SolveInfo
    {
      unsigned int newton_iterations = 0;
      /** GMRES iterations summed over the Newton iterations (0 for the
          direct solver). */
      unsigned int linear_iterations = 0;
      /** Initial and final l2 norm of the (condensed) residual. */
      double initial_residual = 0;
      double final_residual   = 0;
    };

    /**
     * One dense block of a coupling term (CouplingTerm): global fluid DoF
     * indices, a force vector on them (added to the momentum residual as a
     * force, like NavierStokes::set_external_force(); entries on pressure
     * DoFs act on the continuity equation, so leave them zero) and, when the
     * Jacobian is assembled, d(force)/du. NOTE the sign: the residual is
     * R = ... - F, so the Newton matrix gets MINUS this jacobian.
     */
    struct CouplingBlock
    {
      std::vector<types::global_dof_index> dofs;
      Vector<double>                       force;
      /** d force_i / d u_j (dofs.size() x dofs.size()); may be empty (then
          the block adds its force only). */
      FullMatrix<double> jacobian;
      /**
       * A low-rank part of d force / d u: U V^T with @p low_rank_u and
       * @p low_rank_v of dofs.size() x r (both empty: none). It does not
       * enter the sparsity pattern, so a block with only a low-rank part
       * (and @p jacobian empty) needs no group of its own: the coupling
       * groups must cover its DoFs, not its pairs. The fluid's linear
       * solver applies it: by the Sherman-Morrison-Woodbury formula with
       * the direct solver (r extra substitutions per factorization), in
       * the operator of the Krylov solvers (the preconditioner sees only
       * the sparse matrix). For a term whose Jacobian is a sparse part
       * plus a few dense modes, such as the rigidity constraint's rigid
       * projection (6 modes per solid), the pattern stays sparse.
       */
      FullMatrix<double> low_rank_u;
      FullMatrix<double> low_rank_v;
    };

    /**
     * A term of the momentum equation that depends on the fluid velocity
     * through a non-local operator, e.g. the implicit elastic force of an
     * immersed solid, F(u) = S^T f(d^n + c dt I u), whose Jacobian is a sum
     * of small dense blocks on groups of fluid DoFs that are not neighbours
     * in the finite-element sparsity pattern. Set it with
     * NavierStokes::set_coupling_term(). Each block is condensed with the
     * zero constraints exactly as a cell matrix is, so hanging nodes,
     * periodicity and Dirichlet rows are right whatever DoFs a block names.
     */
    template <int dim>
    class CouplingTerm
    {
    public:
      virtual ~CouplingTerm() = default;
      /**
       * Groups of DoFs that couple: all pairs within a group enter the
       * sparsity pattern. Called collectively on every rank by
       * NavierStokes::set_coupling_term() and update_coupling_sparsity();
       * each rank may return any subset (the fluid gathers them, so the
       * union over the ranks counts). The jacobian of a block of blocks()
       * must lie inside one group; a block with a force or a low-rank part
       * only needs its DoFs to lie in groups.
       */
      virtual std::vector<std::vector<types::global_dof_index>>
      coupling_groups() const = 0;
      /**
       * The blocks at the Newton iterate @p u. @p u is ghosted: it holds
       * the locally relevant DoFs and every DoF of every gathered group,
       * and satisfies the constraints. Called collectively on every rank in
       * each assembly (residual: @p jacobian false, the jacobian members may
       * stay empty). Every block must be returned by exactly one rank (any
       * rank: the fluid writes into non-owned rows and communicates them).
       * Each block is handed to @p add as soon as it is made, which
       * condenses it into the fluid's matrix and right-hand side (and may
       * take its contents): a term with many large blocks, such as the
       * implicit elastic force of a 3d solid, never holds them all at
       * once.
       */
      virtual void
      blocks(const TrilinosWrappers::MPI::Vector        &u,
             const bool                                  jacobian,
             const std::function<void(CouplingBlock &)> &add)
        = 0;
    };

    /**
     * The fluid solver. One DoFHandler for FESystem(FE_Q(1)^dim, FE_Q(1)):
     * velocity components 0..dim-1, pressure component dim; non-block
     * Trilinos vectors and matrix; AffineConstraints with hanging nodes,
     * periodicity and Dirichlet data.
     *
     * The weak form uses the Laplacian form of the viscous term, so that the
     * natural ("do-nothing") condition is mu grad(u) n - p n = 0, the one of
     * the DFG benchmarks. With the residual
     *   r_M = rho (du/dt + u.grad u) - mu Lap u + grad p - f
     * the discrete residual of test functions (v, q) is
     *   (rho du/dt + rho u.grad u - f, v) + (mu grad u, grad v) - (p, div v)
     *   + (q, div u) + sum_K (tau (u.grad) v + tau/rho grad q, r_M)_K
     *   + sum_K (rho tau_LSIC div u, div v)_K + boundary terms - F_ext,
     * where F_ext is an external nodal force vector (set_external_force()).
     *
     * Use:
     * @code
     *   NavierStokes<2> ns(MPI_COMM_WORLD, params);
     *   ns.make_mesh();     // or fill ns.get_triangulation() yourself
     *   ns.setup();         // DoFs, constraints, initial condition
     *   while (ns.time() < end) { ns.set_external_force(f); ns.advance(); }
     * @endcode
     */
    template <int dim>
    class BlockSchurPreconditioner;
    class DirectSolver;
    template <int dim>
    class MatrixFreeResidual;
    struct AssemblyCoefficients;
    template <int dim>
    struct AssemblyFields;

    template <int dim>
    class NavierStokes
    {
    public:
      NavierStokes(const MPI_Comm                comm,
                   const NavierStokesParameters &parameters);
      ~NavierStokes();

      /**
       * Creates the mesh of the `Mesh` parameters, declares the periodic
       * pairs to p4est on the coarse mesh and then refines (globally and in
       * the local refinement boxes). Checks that every boundary id named by
       * a boundary condition exists.
       */
      void
      make_mesh();

      /**
       * Distributes the DoFs, builds constraints and matrices and sets the
       * solution to the initial condition at time zero. Call it after
       * make_mesh() or after filling get_triangulation() yourself.
       */
      void
      setup();

      /** Sets solution and the old solutions to @p initial (dim + 1
          components) at the current time. */
      void
      set_initial_condition(const Function<dim> &initial);

      /** Solves the steady equations by Newton from the current solution
          (time and boundary data at the current time). */
      SolveInfo
      solve_steady();

      /**
       * Advances one time step dt of the `Time stepping` scheme (BDF1 or
       * BDF2, the first BDF2 step being BDF1). On failure the solution and
       * time are those of the last good step and SolverFailure is thrown.
       */
      SolveInfo
      advance();

      /**
       * Solves the time step that the last advance() took once more: the
       * same time, dt, BDF coefficients, old solutions and constraints,
       * from the present solution (the last solve's, or what
       * set_solution() put there), with the external force, extra mass,
       * body force and coupling term that are set now. This is the solve of
       * a coupling sub-iteration: it uses the same Newton method as
       * advance(), so every `Nonlinear solver` and `Linear solver` option
       * applies (line search, `Jacobian reuse`: the Jacobian kept from the
       * step is used while it contracts, the direct solver, GMRES with ILU
       * or AMG), and with `Stabilization/Tau state = extrapolated` tau
       * stays the one of the step. The time derivative is then recomputed
       * as advance() computes it.
       *
       * On SolverFailure the state before the time step is restored, as
       * advance() does (solution u^n, time, step number, old solutions,
       * BDF coefficients, time derivative), so that the caller can write
       * the last good state, and the exception is rethrown.
       *
       * It may be called any number of times after a successful advance();
       * setup(), load(), refine_flagged_cells(), solve_steady() and a
       * failed advance() or resolve() end that (resolve() then throws an
       * ExcMessage).
       */
      SolveInfo
      resolve();

      /**
       * Refines and coarsens the cells the caller has flagged on
       * get_triangulation(), transferring the solution and the old
       * solutions, and rebuilds DoFs, constraints and matrices. A set
       * external force is dropped (its layout changes).
       */
      void
      refine_flagged_cells();

      /**
       * An external nodal force vector in the DoF layout of dof_handler
       * (locally owned, velocity components; pressure entries are ignored
       * as forces on the continuity equation would be meaningless) added to
       * the right-hand side of the momentum equations as it is, not
       * integrated: it is what the IFEM spreading produces. Constrained
       * entries are condensed onto their masters. With `Stabilization/Force
       * in strong residual` (the default) its density f_J / m_J (m_J = int
       * phi_J, the lumped mass; before condensation) also enters the strong
       * momentum residual r_M of SUPG/PSPG as a body force would, so that a
       * force balanced by a pressure gradient gives r_M = 0 (without it,
       * PSPG turns such a force into a spurious div u). The force of a
       * CouplingTerm does not enter r_M.
       */
      void
      set_external_force(const TrilinosWrappers::MPI::Vector &force);

      /** Removes the external force. */
      void
      clear_external_force();

      /**
       * An extra lumped (diagonal) mass @p m, a vector on the locally owned
       * DoFs of dof_handler (velocity entries; pressure entries are
       * ignored), for the semi-implicit IFEM variant in which the solid's
       * excess inertia (rho_s - rho_f) moves with the fluid. In a transient
       * step, DoF i of the momentum residual gets
       *   m_i (a_0 u_i^{n+1} + a_1 u_i^n + a_2 u_i^{n-1}) / dt,
       * the same BDF derivative the fluid's mass term uses, and the Jacobian
       * m_i a_0 / dt on its diagonal; both are condensed with the zero
       * constraints as the cell terms are (a constrained DoF's mass goes to
       * its masters). A zero vector, or one of size 0, switches it off, and
       * then it costs nothing. The vector keeps its meaning until the next
       * call; refine_flagged_cells() drops it (its layout changes). It has
       * no effect in steady solves.
       */
      void
      set_extra_mass(const TrilinosWrappers::MPI::Vector &m);

      /**
       * @name A coupling term (see CouplingTerm)
       *
       * set_coupling_term() installs a term depending on u through a
       * non-local operator (nullptr removes it); it gathers the term's
       * coupling_groups() and rebuilds the sparsity pattern and the matrix,
       * so it is collective. Every assemble() then adds, for each block,
       * its force to the right-hand side and (Jacobian) minus its jacobian
       * to the matrix, both condensed with the zero constraints (for DoFs
       * that are not locally relevant, their constraints are fetched from
       * their owners). Call update_coupling_sparsity() when the groups have
       * changed (the solid moved); its cost is a sparsity pattern and a
       * matrix set-up, as in setup(). Either call invalidates a kept
       * Jacobian (`Jacobian reuse`), except with `Jacobian reuse over
       * coupling`: then set_coupling_term() keeps pattern, matrix and
       * factorization when the new groups lie inside the pattern's (and
       * when the term is removed). setup(), load() and
       * refine_flagged_cells() remove the term (the DoF numbering changes).
       * Without a term nothing of this costs anything.
       */
      /** @{ */
      void
      set_coupling_term(std::shared_ptr<CouplingTerm<dim>> term);
      void
      update_coupling_sparsity();
      /** @} */

      /**
       * The velocity u_b on the boundaries of Type `electro-osmotic`: a
       * vector in the DoF layout of dof_handler (locally owned entries);
       * its velocity entries on those boundaries' DoFs are the Dirichlet
       * values, every other entry is ignored. A DoF that another condition
       * or a hanging node constrains already keeps that constraint
       * (`noslip` walls win at corners). The values enter the constraints
       * that the next advance() or solve_steady() builds (a resolve() keeps
       * those of its step); until a call they are zero. setup(), load() and
       * refine_flagged_cells() drop them (their layout changes).
       */
      void
      set_boundary_velocity(const TrilinosWrappers::MPI::Vector &velocity);

      /**
       * A body force per unit volume (dim components, or dim + 1 with the
       * last ignored), evaluated at the new time level; replaces the
       * `Body force` of the parameters. nullptr removes it.
       */
      void
      set_body_force(std::shared_ptr<Function<dim>> force);

      /**
       * @name Checkpoint and restart
       *
       * save() writes the state a time step needs to continue: the mesh
       * (parallel::distributed::Triangulation::save, so adaptively refined
       * meshes too), the solution u^{n+1}, the old solutions u^n and
       * u^{n-1} of BDF2 and du/dt (parallel::distributed::SolutionTransfer::
       * prepare_for_serialization), and PREFIX.state, a text file with
       * time, step number, dt and the BDF coefficients of the last step.
       * Files: PREFIX.state, PREFIX.mesh, PREFIX.mesh.info,
       * PREFIX.mesh_fixed.data. All ranks call it collectively.
       *
       * load() reads such a checkpoint: it recreates the coarse mesh from
       * the `Mesh` parameters (as make_mesh() does, with the periodic
       * pairs), loads the refinement and the vectors, and rebuilds DoFs,
       * constraints and matrices; it replaces make_mesh() + setup(). The
       * next advance() then computes bit-for-bit (to solver tolerance) what
       * it would have computed without the interruption, on the same
       * number of ranks (on another number of ranks the partition changes,
       * so results agree to solver tolerance). The external force and the
       * extra mass are not part of the checkpoint: set them again. The
       * `Time stepping/Time step` must be the checkpoint's dt (an
       * InputError names both otherwise) unless @p allow_new_dt: then the
       * first step after the restart is variable-step BDF2
       * (TimeStepping::bdf2_coefficients()) from the checkpoint's dt to the
       * new one. The `Mesh` coarse mesh must be the checkpoint's.
       *
       * @code
       *   ns.save(dir + "/checkpoint");          // every n steps
       *   // ... later, in a new run with the same parameters:
       *   NavierStokes<2> ns(MPI_COMM_WORLD, params);
       *   ns.load(dir + "/checkpoint");          // instead of make_mesh/setup
       *   while (ns.time() < end) ns.advance();
       * @endcode
       * A driver that checkpoints more than the fluid (FSIProblem) calls
       * save()/load() with its own prefix and stores its own state beside.
       */
      /** @{ */
      void
      save(const std::string &prefix) const;
      void
      load(const std::string &prefix, const bool allow_new_dt = false);
      /** @} */

      /**
       * Writes the fields velocity, pressure and subdomain of step
       * NNNN = @p index into @p directory as solution-NNNN.pvtu (with a
       * solution-NNNN.RRRR.vtu per rank) or solution-NNNN.h5, in the
       * format of @p series, and adds it to @p series.
       */
      void
      write_output(const std::string &directory,
                   const unsigned int index,
                   FieldSeries       &series) const;

      /** @name Access for monitors, coupling and FSI drivers */
      /** @{ */
      parallel::distributed::Triangulation<dim> &
      get_triangulation();
      const parallel::distributed::Triangulation<dim> &
      get_triangulation() const;
      const DoFHandler<dim> &
      get_dof_handler() const;
      const FESystem<dim> &
      get_fe() const;
      const Mapping<dim> &
      get_mapping() const;
      /** The constraints of the solution (hanging nodes, periodicity,
          Dirichlet values at the current time). */
      const AffineConstraints<double> &
      get_constraints() const;
      /** The same with homogeneous Dirichlet values: what a force vector
          or an update is condensed with. */
      const AffineConstraints<double> &
      get_zero_constraints() const;
      const IndexSet &
      locally_owned_dofs() const;
      const IndexSet &
      locally_relevant_dofs() const;
      /** The current solution, ghosted (locally relevant). */
      const TrilinosWrappers::MPI::Vector &
      get_solution() const;
      /** The BDF time derivative du/dt of the last step, ghosted (zero for
          the steady scheme and before the first step). */
      const TrilinosWrappers::MPI::Vector &
      get_time_derivative() const;
      /** Replaces the current solution (a locally owned or ghosted vector). */
      void
      set_solution(const TrilinosWrappers::MPI::Vector &solution);
      double
      time() const;
      unsigned int
      step_number() const;
      double
      density() const;
      double
      viscosity() const;
      const NavierStokesParameters &
      get_parameters() const;
      TimerOutput &
      get_timer();
      /** @} */

      /**
       * @name The discrete operator, for tests and custom drivers
       * assemble() computes system_rhs = -R(U) and, if @p assemble_matrix,
       * system_matrix = dR/dU (with the d tau/dU terms that `Stabilization/
       * Tau derivative` selects) at the
       * ghosted @p evaluation_point, condensed with the zero constraints.
       * If @p stabilization_point is given, tau and the element length are
       * computed from it instead of the evaluation point: with it fixed,
       * the Jacobian is the exact derivative of the residual (what the
       * finite-difference test checks).
       */
      /** @{ */
      void
      assemble(const TrilinosWrappers::MPI::Vector &evaluation_point,
               const bool                           assemble_matrix,
               const TrilinosWrappers::MPI::Vector *stabilization_point
               = nullptr);
      /** The assembled sparse Newton matrix; a coupling term's low-rank
          part (CouplingBlock::low_rank_u) is not in it: jacobian_vmult()
          applies both. */
      const TrilinosWrappers::SparseMatrix &
      get_system_matrix() const;
      /** @p dst = J @p src with the last assembled Newton matrix J: the
          sparse matrix plus the coupling term's low-rank part (owned
          vectors). */
      void
      jacobian_vmult(TrilinosWrappers::MPI::Vector       &dst,
                     const TrilinosWrappers::MPI::Vector &src) const;
      const TrilinosWrappers::MPI::Vector &
      get_system_rhs() const;
      /** Sets the BDF coefficients (a_0, a_1, a_2) and dt used by
          assemble(); the time-stepping functions set them themselves. */
      void
      set_time_discretization(const std::array<double, 3> &bdf,
                              const double                 dt);
      /** Sets the old solutions u^n and u^{n-1} (locally owned or ghosted). */
      void
      set_old_solutions(const TrilinosWrappers::MPI::Vector &old_solution,
                        const TrilinosWrappers::MPI::Vector &older_solution);
      /** @} */

    private:
      /** The coarse mesh of the `Mesh` parameters, the periodic pairs
          declared to p4est and the boundary ids checked. */
      void
      make_coarse_mesh();
      void
      setup_dofs();
      void
      make_constraints(const double t);
      /** The Dirichlet lines of the `electro-osmotic` boundaries in @p c
          (values of set_boundary_velocity(), or zero), where no earlier
          constraint holds the DoF. */
      void
      add_boundary_velocity_constraints(AffineConstraints<double> &c,
                                        const bool homogeneous) const;
      /** Builds the sparsity pattern (with the coupling term's groups if a
          term is set) and reinitializes system_matrix with it. */
      void
      make_sparsity_pattern();
      /** The coupling_groups() of @p term on all ranks, each sorted and
          without duplicates, on every rank (collective). */
      std::vector<std::vector<types::global_dof_index>>
      gather_coupling_groups(const CouplingTerm<dim> &term) const;
      /** The coupling term's blocks at the ghosted @p evaluation_point,
          condensed into system_matrix (if @p assemble_matrix) and
          system_rhs; called by assemble() before the compress(). */
      void
      assemble_coupling_term(
        const TrilinosWrappers::MPI::Vector &evaluation_point,
        const bool                           assemble_matrix);
      /** One block's force (and, if @p assemble_matrix, minus its
          jacobian, negated in place) condensed into system_rhs (and
          system_matrix). */
      void
      distribute_coupling_block(CouplingBlock &block,
                                const bool     assemble_matrix);
      /** The blocks' low-rank parts, condensed into low_rank_u and
          low_rank_v (collective); called with every assembled matrix. */
      void
      assemble_low_rank(const std::vector<CouplingBlock> &blocks);
      /** The name of the current time step in messages. */
      std::string
      time_step_name() const;
      /** Shifts the solutions, sets time, step, BDF coefficients,
          constraints, the Newton start and the tau state of a new time
          step, and keeps what roll_back_time_step() needs. */
      void
      begin_time_step();
      /** Newton on the current time step and the new time derivative; on
          SolverFailure the state before the step is restored and the
          exception rethrown. */
      SolveInfo
      solve_time_step(const std::string &what);
      /** time_derivative = (a_0 u^{n+1} + a_1 u^n + a_2 u^{n-1}) / dt. */
      void
      compute_time_derivative();
      /** Back to the state before begin_time_step(). */
      void
      roll_back_time_step();
      /** The cell and boundary terms of assemble() by FEValues, condensed
          into system_rhs and (if @p assemble_matrix) system_matrix; with
          @p brownian the random stress too. */
      void
      assemble_cells(const AssemblyCoefficients &coef,
                     const AssemblyFields<dim>  &fields,
                     const bool                  assemble_matrix,
                     const bool                  brownian);
      /** The traction and pressure boundaries' terms of the residual alone
          (the matrix-free residual's complement), into system_rhs. */
      void
      assemble_boundary_residual();
      /** The extra lumped mass's terms of a transient step, condensed into
          system_rhs and (if @p assemble_matrix) system_matrix. */
      void
      assemble_extra_mass(const TrilinosWrappers::MPI::Vector &evaluation_point,
                          const bool                           assemble_matrix);
      /** What line_search() found. */
      struct LineSearch
      {
        /** The accepted step length and the residual there (system_rhs
            holds that residual). */
        double alpha    = 1.;
        double residual = 0.;
        /** The trial with the smallest residual. */
        double best_alpha    = 0.;
        double best_residual = 0.;
        /** No trial decreased the residual (with `Line search` only). */
        bool no_decrease = false;
      };
      /** The backtracking line search from @p present along @p update
          (halving, Armijo 1e-4, 8 halvings); @p trial gets the accepted
          state. */
      LineSearch
      line_search(const TrilinosWrappers::MPI::Vector &present,
                  const TrilinosWrappers::MPI::Vector &update,
                  const double                         residual,
                  const TrilinosWrappers::MPI::Vector *stab,
                  TrilinosWrappers::MPI::Vector       &trial);
      /** Newton on the current step; returns its statistics or throws. */
      SolveInfo
      newton(const std::string &what);
      /** Solves system_matrix update = rhs; with @p new_matrix the
          factorization or preconditioner is rebuilt, otherwise the last
          one is used again. */
      /** With a low-rank part and the direct solver: turns @p update =
          A^-1 b of the factorization into (A + U V^T)^-1 b (Woodbury),
          computing Z and the capacitance after a @p new_factorization. */
      void
      apply_woodbury(TrilinosWrappers::MPI::Vector &update,
                     const bool                     new_factorization);
      unsigned int
      solve_linear(TrilinosWrappers::MPI::Vector       &update,
                   const TrilinosWrappers::MPI::Vector &rhs,
                   const bool                           new_matrix = true);

      MPI_Comm                                  comm;
      NavierStokesParameters                    params;
      ConditionalOStream                        pcout;
      mutable TimerOutput                       timer;
      parallel::distributed::Triangulation<dim> triangulation;
      MappingQ<dim>                             mapping;
      FESystem<dim>                             fe;
      DoFHandler<dim>                           dof_handler;

      IndexSet                  owned_dofs;
      IndexSet                  relevant_dofs;
      AffineConstraints<double> constraints;
      AffineConstraints<double> zero_constraints;
      std::vector<
        GridTools::PeriodicFacePair<typename DoFHandler<dim>::cell_iterator>>
        periodic_dof_faces;

      TrilinosWrappers::SparseMatrix system_matrix;
      /** Kept for `Nonlinear solver/Jacobian reuse`: the factorization or
          the preconditioner of system_matrix, and the BDF coefficients
          it was assembled with. */
      std::shared_ptr<DirectSolver>                       direct_solver;
      std::unique_ptr<TrilinosWrappers::PreconditionBase> preconditioner;
      /** `Linear solver/Preconditioner = block` (navier_stokes_solver.cc). */
      std::shared_ptr<BlockSchurPreconditioner<dim>> block_preconditioner;
      bool                                           jacobian_valid = false;
      /** `Nonlinear solver/Residual = matrix-free`: the cell terms of the
          residual (matrix_free_residual.cc), built on first use and again
          when the constrained DoFs change. */
      std::shared_ptr<MatrixFreeResidual<dim>> matrix_free_residual;
      /** The (sorted) coupling groups system_matrix's pattern was built
          with; empty without a term. */
      std::vector<std::vector<types::global_dof_index>> pattern_groups;
      /** Set by newton() for one step whose exact Jacobian (with the d
       *  tau / d u terms) gave no descent: assemble() then leaves them out. */
      bool                          freeze_tau   = false;
      std::array<double, 4>         jacobian_bdf = {{0., 0., 0., 0.}};
      TrilinosWrappers::MPI::Vector system_rhs;
      TrilinosWrappers::MPI::Vector solution;       // ghosted
      TrilinosWrappers::MPI::Vector old_solution;   // ghosted, u^n
      TrilinosWrappers::MPI::Vector older_solution; // ghosted, u^{n-1}
      TrilinosWrappers::MPI::Vector time_derivative;
      /** Ghosted: the state tau is computed from with `Tau state =
          extrapolated` (used when use_stabilization_state). */
      TrilinosWrappers::MPI::Vector stabilization_state;
      bool                          use_stabilization_state = false;
      TrilinosWrappers::MPI::Vector external_force; // owned, condensed
      /** Ghosted: the external force over the lumped mass (`Force in strong
          residual`), and that lumped mass (owned; size 0: not computed yet
          on this mesh). */
      TrilinosWrappers::MPI::Vector external_force_density;
      TrilinosWrappers::MPI::Vector lumped_mass;
      bool                          has_external_force = false;
      /** The coupling term, its constraints (zero_constraints extended to
          every DoF of its groups and their masters) and a vector ghosted
          on the locally relevant DoFs and all group DoFs. */
      std::shared_ptr<CouplingTerm<dim>> coupling_term;
      AffineConstraints<double>          coupling_constraints;
      TrilinosWrappers::MPI::Vector      coupling_state;
      /** The low-rank part of the Newton matrix, condensed: J = system_matrix
          + sum_c low_rank_u[c] low_rank_v[c]^T (owned vectors; empty:
          none), rebuilt with every assembled matrix. */
      std::vector<TrilinosWrappers::MPI::Vector> low_rank_u;
      std::vector<TrilinosWrappers::MPI::Vector> low_rank_v;
      /** With the direct solver, for the Woodbury formula: Z = A^-1 U of
          the kept factorization and the inverse of the capacitance 1 + V^T
          Z (r x r, the same on every rank). */
      std::vector<TrilinosWrappers::MPI::Vector> low_rank_z;
      FullMatrix<double>                         low_rank_capacitance;
      TrilinosWrappers::MPI::Vector extra_mass; // owned, velocity entries
      bool                          has_extra_mass = false;

      /** Ghosted: the values of set_boundary_velocity() (size 0: none). */
      TrilinosWrappers::MPI::Vector boundary_velocity;

      std::vector<std::unique_ptr<Function<dim>>> boundary_functions;
      std::shared_ptr<Function<dim>>              body_force;
      std::unique_ptr<Function<dim>>              pressure_value;

      /** The state before the current time step, for
          roll_back_time_step(); resolvable: a successful advance() took
          the current step, so resolve() may solve it again. */
      TrilinosWrappers::MPI::Vector step_start_older_solution;
      TrilinosWrappers::MPI::Vector step_start_time_derivative;
      std::array<double, 3>         step_start_bdf    = {{0., 0., 0.}};
      double                        step_start_bdf_dt = 0.;
      double                        step_start_time   = 0.;
      bool                          resolvable        = false;

      std::array<double, 3> bdf          = {{0., 0., 0.}};
      double                bdf_dt       = 0.;
      double                current_time = 0.;
      unsigned int          current_step = 0;
    };

    /**
     * The finite element function @p from of @p from_dofs (ghosted) in the
     * numbering of @p to_dofs, a DoFHandler with the same element on the
     * same mesh (a renumbered one, or one without the renumbering),
     * ghosted. Cell by cell, so constraints that @p from satisfies hold
     * for the copy. NavierStokes::write_output() writes the fields of the
     * velocity-first numbering through it.
     */
    template <int dim>
    TrilinosWrappers::MPI::Vector
    copy_to_numbering(const DoFHandler<dim>               &from_dofs,
                      const TrilinosWrappers::MPI::Vector &from,
                      const DoFHandler<dim>               &to_dofs);
  } // namespace fluid
} // namespace ifem

#endif
