/**
 * @file
 * The total-Lagrangian hyperelastic solid on its own Triangulation
 * (design.md section 3, "Solid"): quasi-static load stepping with Newton,
 * Newmark dynamics with a consistent mass, and the functions the FSI driver
 * uses (nodal positions and velocities, the nodal FSI force of Eq. 13a, the
 * solid's geometry and kinematics).
 */
#ifndef ifem_solid_solid_h
#define ifem_solid_solid_h

#include <ifem/base/mesh.h>
#include <ifem/base/parameters.h>
#include <ifem/base/time_stepping.h>
#include <ifem/solid/materials.h>
#include <ifem/solid/solid_parameters.h>
#include <ifem/solid/surface_quadrature.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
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
  class Statistics;
  class FieldSeries;

  namespace solid
  {
    using namespace dealii;

    /**
     * The three parts of the nodal FSI force of Eq. 13a and their sum
     * f = -f_inert - f_int + f_ext, one Tensor per solid node (in the order
     * of Solid::reference_positions()).
     */
    template <int dim>
    struct FSIForce
    {
      std::vector<Tensor<1, dim>> inertial, internal, external, total;
    };

    /**
     * Integrals over the solid at its current state, from one loop over the
     * quadrature points of all cells (Solid::integrals()).
     */
    template <int dim>
    struct SolidIntegrals
    {
      /** The current volume int J dOmega_0 (area in 2d). */
      double volume = 0;
      /**
       * The reference volume int dOmega_0 as the sum of the quadrature
       * weights (Solid::reference_volume() is GridTools::volume()).
       */
      double reference_volume = 0;
      /**
       * int x dOmega_0 / int dOmega_0: the centre of mass of a solid of
       * uniform density (the reference measure is the mass measure).
       */
      Tensor<1, dim> centroid;
      /** int v dOmega_0 / int dOmega_0: the mean (mass-averaged) velocity. */
      Tensor<1, dim> mean_velocity;
      /** 1/2 rho_s int v.v dOmega_0. */
      double kinetic_energy = 0;
    };

    /**
     * A finite-strain hyperelastic solid in the total-Lagrangian
     * formulation, displacement FE_Q(degree)^dim on a
     * parallel::shared::Triangulation (every rank holds the whole mesh and
     * the whole displacement and velocity vectors, which the transfer to
     * the fluid needs). 2d is plane strain.
     *
     * As a Problem (`Problem type = solid`) it runs a scene: `Solid/Time
     * integration/Scheme = static` steps the loads from 1/n to 1 with Newton
     * and step halving; `newmark` integrates in time with the average
     * acceleration rule. The FSI driver constructs it from the
     * SolidParameters of the solid's subsection and calls the FSI functions
     * instead.
     */
    template <int dim>
    class Solid : public Problem
    {
    public:
      /** Declares every entry (mesh, material, loads, solver, output). */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Creates the mesh and the DoFs of @p parameters (parsed by
       * SolidParameters::parse_parameters()). Throws InputError naming the
       * entry at fault (e.g. a monitor point outside the mesh).
       */
      explicit Solid(const SolidParameters<dim> &parameters,
                     const MPI_Comm              comm = MPI_COMM_WORLD);

      /**
       * Reads and checks all parameters (SolidParameters), then as the
       * constructor above. run() writes @p prm to parameters.prm.
       */
      explicit Solid(ParameterHandler &prm,
                     const MPI_Comm    comm = MPI_COMM_WORLD);

      ~Solid() override;

      /** Runs the scene: statics or dynamics, with output and monitors. */
      void
      run() override;

      /**
       * Quasi-static solve: load steps with Newton; a step whose Newton
       * iteration fails is halved (up to `Max step halvings` times).
       * Throws SolverFailure naming the step (and the cell of an inverted
       * element) after writing the last converged state.
       */
      void
      solve_static();

      /**
       * Sets the initial displacement and velocity from the .prm functions
       * and the consistent initial acceleration M a0 = f_ext - f_int
       * (set_initial_state(), then initialize_acceleration()).
       */
      void
      initialize_dynamics();

      /**
       * u and v at t = 0 from `Initial displacement` and `Initial
       * velocity`, with the Dirichlet values at t = 0.
       */
      void
      set_initial_state();

      /**
       * The consistent initial acceleration M a0 = f_ext - f_int(u0) +
       * @p extra_forces (nodal forces in node order, e.g. the interaction
       * terms'; may be empty). InputError if u0 inverts an element.
       */
      void
      initialize_acceleration(const std::vector<Tensor<1, dim>> &extra_forces
                              = {});

      /**
       * One Newmark (or generalized-alpha, Chung & Hulbert 1993) step of
       * size @p dt from the current state.
       */
      void
      do_time_step(const double dt);

      /**
       * @name A Newmark step whose Newton iteration the caller drives
       *
       * For forces that depend on several solids (SolidProblem): each
       * iterate holds the Newmark u, v, a of t^{n+1} = time() + dt, so the
       * caller can evaluate its forces at the iterate, pass them to
       * assemble_time_step() and call newton_update() until converged.
       * Only `Scheme = newmark` (no generalized-alpha weights).
       */
      /** @{ */

      /**
       * Keeps the state at t^n, predicts u^{n+1} = u^n + dt v^n with the
       * Dirichlet values at t^{n+1}, and sets v and a of that iterate.
       */
      void
      begin_time_step(const double dt);

      /**
       * Assembles the Newmark residual R = M a + f_int - f_ext -
       * @p extra_forces (nodal, node order; may be empty) at the current
       * iterate and its tangent without the extra forces' derivative.
       * Returns |R| on the unconstrained DoFs. Throws SolverFailure naming
       * the cell if the iterate inverts an element.
       */
      double
      assemble_time_step(const std::vector<Tensor<1, dim>> &extra_forces);

      /**
       * Solves with the tangent of the last assemble_time_step(), adds the
       * update to u and sets v and a of the new iterate. Returns whether
       * the update is negligible against u (|du| <= `Newton relative
       * tolerance` |u|: converged at the residual's round-off floor).
       * Adds the linear iterations to last_linear_iterations.
       */
      bool
      newton_update();

      /** Accepts the iterate: time() becomes t^{n+1}. */
      void
      end_time_step();

      /** Puts u, v and a back to t^n. */
      void
      restore_time_step();

      /** The time of the accepted state. */
      double
      time() const;
      /** @} */

      /** The parameters the solid was built from. */
      const SolidParameters<dim> &
      get_parameters() const;

      /** `Solid/Monitor points`: name and reference point, in input order. */
      const std::vector<typename SolidParameters<dim>::MonitorPoint> &
      monitor_points() const;

      /** @name The interface of the FSI driver */
      /** @{ */

      /** Number of solid nodes (support points of the FE). */
      unsigned int
      n_nodes() const;

      /**
       * The reference (undeformed) nodal positions X_a, a fixed ordering
       * that all the other nodal functions use: by increasing DoF index of
       * the node's x-component, the same on every rank.
       */
      const std::vector<Point<dim>> &
      reference_positions() const;

      /**
       * The displacement DoF of each component of each node, in the order
       * of reference_positions().
       */
      const std::vector<std::array<types::global_dof_index, dim>> &
      node_dof_indices() const;

      /**
       * For each DoF, its index in an order that does not depend on the
       * number of MPI ranks: DoFs numbered as they are first met walking
       * the active cells (the same cells in the same order on every rank
       * and for every rank count, parallel::shared) and each cell's local
       * DoFs. The DoF handler's own numbering goes by subdomain, so a
       * checkpoint written in this order can be read on another number of
       * ranks.
       */
      std::vector<types::global_dof_index>
      rank_independent_dof_order() const;

      /** x_a = X_a + u_a. */
      std::vector<Point<dim>>
      current_positions() const;

      /**
       * Whether each of the points @p x lies in the solid's current
       * configuration (on its boundary counts as in): the cells are
       * mapped by X + u at the solid's degree, and the points are located
       * through a tree of the mapped cells' boxes. Any rank, no
       * communication.
       */
      std::vector<bool>
      contains(const std::vector<Point<dim>> &x) const;

      /** The nodal velocities v_a. */
      std::vector<Tensor<1, dim>>
      nodal_velocities() const;

      /** Sets the nodal velocities (e.g. interpolated from the fluid). */
      void
      set_nodal_velocities(const std::vector<Tensor<1, dim>> &velocities);

      /**
       * x^{n+1} = x^n + dt v (Eq. 13e): u += dt v, and the acceleration
       * (v - v_previous) / dt from the velocity at the last advance.
       */
      void
      advance_positions(const double dt);

      /** The nodal accelerations of the last advance_positions(). */
      std::vector<Tensor<1, dim>>
      nodal_accelerations() const;

      /**
       * The fluid velocity gradient grad v (with respect to the current
       * coordinates) at quadrature point @p q of the solid cell with active
       * index @p cell, whose current position is @p x.
       */
      using VelocityGradient
        = std::function<Tensor<2, dim>(const unsigned int cell,
                                       const unsigned int q,
                                       const Point<dim>  &x)>;

      /**
       * The nodal FSI force of Eq. 13a:
       * - f_inert_a = int (rho_s - rho_f) N_a N_b dOmega0 acc_b (consistent
       *   mass, @p accelerations one per node),
       * - f_int_a = int (P_s - P_f) : Grad N_a dOmega0 with
       *   P_f = J sigma_f F^-T, sigma_f = mu_f (grad v + grad v^T) from
       *   @p fluid_velocity_gradient (none: P_f = 0),
       * - f_ext_a = int (rho_s - rho_f) g N_a dOmega0 + @p extra_forces_a
       *   (may be empty).
       * The result is the same on every rank. Throws SolverFailure naming
       * the cell if the current state has J <= 0 somewhere.
       */
      FSIForce<dim>
      fsi_force(const double                       fluid_density,
                const double                       fluid_viscosity,
                const Tensor<1, dim>              &gravity,
                const std::vector<Tensor<1, dim>> &accelerations,
                const VelocityGradient            &fluid_velocity_gradient,
                const std::vector<Tensor<1, dim>> &extra_forces = {}) const;

      /** The quadrature rule of the cells, which indexes (cell, q). */
      const Quadrature<dim> &
      quadrature() const;

      /**
       * The elastic part of f_int of fsi_force() on one cell, at the
       * displacement @p displacement (a complete DoF vector, not
       * necessarily the solid's own): f_e(i) = int_e P_s : Grad N_i
       * dOmega_0 (without the fluid stress P_f) in the order of
       * cell->get_dof_indices(), and, if @p tangent is not null, the
       * consistent tangent K_e = d f_e / d u_e (material and geometric
       * parts, the same as the static tangent). Works on any cell (every
       * rank holds the whole mesh). Returns min J over the cell's
       * quadrature points; where J <= 0 the point is skipped (the caller
       * decides: the implicit FSI coupling reports it).
       */
      double
      elastic_cell_terms(
        const typename DoFHandler<dim>::active_cell_iterator &cell,
        const Vector<double>                                 &displacement,
        Vector<double>                                       &force,
        FullMatrix<double>                                   *tangent) const;

      /**
       * The elastic part of f_int of all cells, per node: f_a = int P_s :
       * Grad N_a dOmega_0 at the displacement @p displacement (a complete
       * DoF vector), assembled from elastic_cell_terms() over every cell
       * on every rank (no communication). Returns min J (a point with
       * J <= 0 is skipped, as there).
       */
      double
      elastic_nodal_force(const Vector<double>        &displacement,
                          std::vector<Tensor<1, dim>> &force) const;

      /**
       * The current positions x = X + u of the quadrature points of every
       * cell, entry active_cell_index * quadrature().size() + q (the
       * indices of VelocityGradient).
       */
      std::vector<Point<dim>>
      quadrature_positions() const;

      /**
       * The reference weights JxW_0 of the quadrature points, in the order
       * of quadrature_positions().
       */
      std::vector<double>
      quadrature_weights() const;

      /**
       * The nodal forces f_a = int b N_a dOmega_0 (node order) of a body
       * force density @p density per reference volume, given at the
       * quadrature points in the order of quadrature_positions(): the
       * consistent load of a body force term (over all cells on every
       * rank, no communication).
       */
      std::vector<Tensor<1, dim>>
      body_force_nodal_forces(const std::vector<Tensor<1, dim>> &density) const;

      /** min over all quadrature points of J = det(I + Grad u). */
      double
      min_jacobian() const;

      /** min J = det(I + Grad d) of the displacement @p displacement. */
      double
      min_jacobian(const Vector<double> &displacement) const;

      /**
       * Which components of each node (node order) the solid's
       * `Dirichlet boundaries` hold: those of the nodes on a face with
       * the item's boundary id, for the components of its mask.
       */
      const std::vector<std::array<bool, dim>> &
      clamped_components() const;

      /** Whether any component of any node is held (clamped_components()). */
      bool
      has_clamped_components() const;

      /**
       * The row sums of the consistent mass without density, int N_a
       * dOmega_0, per node (node order).
       */
      std::vector<double>
      lumped_mass() const;

      /**
       * Nodal values (node order) as a DoF vector of the displacement FE:
       * entry node_dof_indices()[n][d] is @p values[n][d].
       */
      Vector<double>
      nodal_to_dof_vector(const std::vector<Tensor<1, dim>> &values) const;

      /**
       * int v dOmega_0 of the nodal velocities @p velocities (node order)
       * interpolated by the FE, over all cells (no communication).
       */
      Tensor<1, dim>
      velocity_integral(const std::vector<Tensor<1, dim>> &velocities) const;

      /**
       * Volume, reference volume, centroid, mean velocity and kinetic
       * energy (with the solid's density) at the current displacement and
       * the nodal velocities @p velocities (node order), in one loop over
       * all cells (no communication).
       */
      SolidIntegrals<dim>
      integrals(const std::vector<Tensor<1, dim>> &velocities) const;

      /** Whether `Traction boundaries` or `Pressure boundaries` are set. */
      bool
      has_surface_loads() const;

      /**
       * The nodal forces (node order) of `Traction boundaries` (dead load:
       * int t N_a dA_0) and `Pressure boundaries` (follower pressure on the
       * current surface: -int p N_a J F^-T N dA_0) at the current
       * displacement, with the functions at @p time: the surface part of
       * f_ext in the solid's own residual at load factor 1. Over all
       * boundary faces on every rank (no communication).
       */
      std::vector<Tensor<1, dim>>
      surface_load_nodal_forces(const double time) const;

      /**
       * The Gauss points (the rule of the surface loads) of every boundary
       * face at the current displacement: positions, unit outward normals
       * (Nanson: F^-T N normalized), the reference area weights and the
       * shape values that map point forces to nodal forces. Over all
       * boundary faces on every rank, in the order of the active cells and
       * their faces (no communication).
       */
      SurfaceQuadrature<dim>
      surface_quadrature() const;
      /** @} */

      /** The displacement at the reference point @p p (any rank). */
      Tensor<1, dim>
      point_displacement(const Point<dim> &p) const;

      /** int W dOmega0 */
      double
      strain_energy() const;

      /** 1/2 int rho v.v dOmega0 */
      double
      kinetic_energy() const;

      /** Reference volume (area in 2d). */
      double
      reference_volume() const;

      /**
       * The volume (area in 2d) that the faces of `Solid/Enclosed volume
       * boundaries` close, at the current displacement (@p current true)
       * or in the reference configuration: by the divergence theorem,
       * |1/dim sum_faces int x . n da| with the solid's outward normal n,
       * which points into a cavity (the inner surface of a hollow cell:
       * the cavity's volume) and out of an outer surface (the volume
       * inside it, the solid's and its cavities'). The surface is the FE
       * interpolation of the nodes, so a rigid motion leaves the value
       * unchanged and x = A X + c scales it by det A to round-off. Zero
       * without such boundaries. The reference value is computed once, at
       * construction.
       */
      double
      enclosed_volume(const bool current = true) const;

      /** enclosed_volume() at the displacement @p d (a complete DoF
          vector). */
      double
      enclosed_volume(const Vector<double> &d) const;

      /**
       * dV/dx_a of enclosed_volume() at the current displacement, per node
       * (node order of reference_positions()): -+int N_a n da over the
       * faces (- for a cavity, + for an outer surface), exactly (the first
       * variation of the volume of the interpolated surface). Zero without
       * `Solid/Enclosed volume boundaries`.
       */
      std::vector<Tensor<1, dim>>
      enclosed_volume_gradient() const;

      /** enclosed_volume_gradient() at the displacement @p d. */
      std::vector<Tensor<1, dim>>
      enclosed_volume_gradient(const Vector<double> &d) const;

      /** L2 and H1-seminorm errors of u against @p exact (dim components). */
      std::pair<double, double>
      displacement_errors(const Function<dim> &exact) const;

      /**
       * Replaces the body force per unit mass g(x, t) of `Solid/Gravity`
       * (e.g. a manufactured solution's, or one from the physics terms).
       */
      void
      set_gravity(std::unique_ptr<Function<dim>> g);

      /** The solid's density rho_s. */
      double
      density() const;

      const DoFHandler<dim> &
      get_dof_handler() const;

      /** The displacement vector (complete on every rank). */
      const Vector<double> &
      displacement() const;

      /** Sets the displacement (complete vector, e.g. a restart or a test). */
      void
      set_displacement(const Vector<double> &u);

      /**
       * Writes solid-NNNN.vtu/.pvtu (listed in solid.pvd) or solid-NNNN.h5
       * (listed in solid.xdmf), in the `Output format`.
       */
      void
      write_output(const unsigned int step, const double time);

      /**
       * Restart: adds the field file of @p step that a run before this one
       * wrote, if it exists, at @p time to the series.
       */
      void
      continue_output(const unsigned int step, const double time);

      /** Newton and linear iterations of the last solve. */
      unsigned int last_newton_iterations = 0, last_linear_iterations = 0;

    private:
      struct BoundaryFunction
      {
        types::boundary_id             id;
        std::unique_ptr<Function<dim>> function;
        ComponentMask                  mask;
      };

      /** The functions of a parsed boundary list. */
      static std::vector<BoundaryFunction>
      make_boundary_functions(
        const std::vector<typename SolidParameters<dim>::BoundaryItem> &items,
        const unsigned int n_components,
        const std::string &entry);

      void
      setup_system();

      /** The nodes (support points) and the DoFs of each. */
      void
      setup_nodes();

      /** The node values (node order) of a DoF vector; the inverse of
          nodal_to_dof_vector(). */
      std::vector<Tensor<1, dim>>
      dof_to_nodal(const Vector<double> &values) const;

      /** clamped_components() from the Dirichlet boundaries. */
      void
      find_clamped_components();

      /** InputError if a monitor point is outside the mesh. */
      void
      check_monitor_points() const;

      /**
       * Refuses `Solid/Enclosed volume boundaries` whose faces are absent
       * or do not close a volume (int n da != 0, or no volume).
       */
      void
      check_enclosed_volume_boundaries() const;

      /**
       * F = I + Grad d and J = det F at the quadrature points of the cell
       * @p fe_values was last reinitialized on (it needs update_gradients).
       */
      static void
      deformation(const FEValues<dim>         &fe_values,
                  const Vector<double>        &d,
                  std::vector<Tensor<2, dim>> &F,
                  std::vector<double>         &J);

      /**
       * The volume terms of assemble() on one cell: -R into @p cell_rhs,
       * the lower half of the tangent into @p cell_matrix if @p matrix.
       * Records the first point with J <= 0 in @p inverted.
       */
      void
      assemble_cell(const typename DoFHandler<dim>::active_cell_iterator &cell,
                    FEValues<dim>        &fe_values,
                    const bool            matrix,
                    const double          load,
                    const double          time,
                    const double          mass_coefficient,
                    const Vector<double> *acceleration,
                    const bool            stiffness,
                    FullMatrix<double>   &cell_matrix,
                    Vector<double>       &cell_rhs,
                    std::string          &inverted) const;

      /**
       * The traction and pressure terms of assemble() on the boundary
       * faces of one cell, into @p cell_rhs (f_ext) and, if @p matrix, the
       * follower pressure's tangent into @p cell_matrix.
       */
      void
      assemble_boundary(
        const typename DoFHandler<dim>::active_cell_iterator &cell,
        FEFaceValues<dim>                                    &fe_face,
        const bool                                            matrix,
        const bool                                            stiffness,
        const double                                          load,
        const double                                          time,
        FullMatrix<double>                                   &cell_matrix,
        Vector<double>                                       &cell_rhs) const;

      /**
       * Residual R = f_int + inertia - f_ext (into system_rhs as -R) and,
       * if @p matrix, the tangent dR/du. @p load scales the static loads,
       * @p time is the functions' t; @p mass_coefficient multiplies the
       * mass matrix in the tangent, @p acceleration (may be null) gives the
       * inertia in the residual. @p stiffness = false leaves K out (used
       * for the initial acceleration). @p extra_force (a DoF vector, may be
       * null) is added to f_ext. Returns the l2 norm of R on the
       * unconstrained DoFs. Throws the internal InvertedElement if J <= 0.
       */
      double
      assemble(const bool            matrix,
               const double          load,
               const double          time,
               const double          mass_coefficient,
               const Vector<double> *acceleration,
               const bool            stiffness   = true,
               const Vector<double> *extra_force = nullptr);

      /**
       * a and v of the Newmark rule from u and the state at t^n:
       * a = (u - u^n - dt v^n) / (beta dt^2) - (1 / (2 beta) - 1) a^n,
       * v = v^n + dt ((1 - gamma) a^n + gamma a).
       */
      void
      newmark_kinematics();

      unsigned int
      solve_linear(Vector<double> &du);

      /**
       * Newton on the current u (Dirichlet values already set); returns
       * false if it does not converge. @p newmark: the dynamic residual.
       */
      bool
      newton(const double load,
             const double time,
             const bool   newmark,
             const double dt,
             std::string &why);

      void
      apply_dirichlet(const double load, const double time);

      void
      record_statistics(const unsigned int step, const double time);

      MPI_Comm           comm;
      ConditionalOStream pcout;
      /** The handler of the constructor from a ParameterHandler, or null. */
      const ParameterHandler *prm = nullptr;

      SolidParameters<dim>           parameters;
      std::unique_ptr<Function<dim>> gravity;
      std::vector<BoundaryFunction>  dirichlet, traction, pressure;
      std::unique_ptr<Function<dim>> initial_displacement, initial_velocity;
      /** Newmark's Beta and Gamma (generalized-alpha: its second-order
          ones) and the generalized-alpha weights. */
      double newmark_beta, newmark_gamma;
      double alpha_m = 0., alpha_f = 0.;

      // discretization
      parallel::shared::Triangulation<dim> triangulation;
      std::unique_ptr<Material<dim>>       material;
      FESystem<dim>                        fe;
      DoFHandler<dim>                      dof_handler;
      QGauss<dim>                          quadrature_formula;
      /** elastic_cell_terms()' FEValues, made on its first call: the
          implicit coupling calls it per cell in every Newton iteration,
          and an FEValues costs more to build than to use. */
      mutable std::unique_ptr<FEValues<dim>> cell_terms_values;
      QGauss<dim - 1>                        face_quadrature_formula;
      IndexSet                       locally_owned_dofs, locally_relevant_dofs;
      AffineConstraints<double>      hanging_node_constraints;
      AffineConstraints<double>      newton_constraints;
      TrilinosWrappers::SparseMatrix system_matrix;
      TrilinosWrappers::MPI::Vector  system_rhs;
      std::vector<std::vector<bool>> constant_modes;

      // state: complete vectors, identical on all ranks
      Vector<double> u, v, a, u_old, v_old, a_old, v_fsi_previous;
      double         current_time = 0;
      /** dt and t^{n+1} of the step begin_time_step() started. */
      double step_dt = 0, step_time = 0;

      /** enclosed_volume(false), computed once: the reference
          configuration does not change after construction. */
      double reference_enclosed_volume = 0;

      // nodes
      std::vector<Point<dim>>                               node_points;
      std::vector<std::array<types::global_dof_index, dim>> node_dofs;
      std::vector<std::array<bool, dim>>                    clamped;
      bool                                                  any_clamped = false;

      TimerOutput                  timer;
      std::unique_ptr<Statistics>  statistics;
      std::unique_ptr<FieldSeries> series;
      unsigned int                 n_outputs = 0, last_output_step = 0;
      double                       last_output_time = 0;
      double                       wall_start;
    };
  } // namespace solid
} // namespace ifem

#endif
