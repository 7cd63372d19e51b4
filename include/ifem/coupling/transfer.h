/**
 * @file
 * The discrete delta functions of the IFEM (design.md, "Coupling"; Eq. 11-12
 * of the paper): interpolation of the fluid velocity to a cloud of points
 * (the solid nodes) and spreading of point forces to the fluid nodes, with
 * one set of coefficients so that spreading is the exact transpose of
 * interpolation.
 */
#ifndef ifem_coupling_transfer_h
#define ifem_coupling_transfer_h

#include <ifem/coupling/fluid_nodes.h>
#include <ifem/coupling/kernel.h>
#include <ifem/coupling/parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/grid_tools_cache.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <boost/signals2/connection.hpp>

namespace ifem
{
  namespace coupling
  {
    using namespace dealii;

    /**
     * Transfer between a fluid DoFHandler and a set of points that every
     * rank knows identically (the solid nodes of a parallel::shared or
     * serial solid mesh; any point cloud).
     *
     * The fluid DoFHandler may live on a serial, parallel::shared or
     * parallel::distributed::Triangulation. Its finite element must carry
     * `dim` consecutive Q1 (FE_Q(1)) components starting at
     * `first_velocity_component`, e.g. FESystem(FE_Q(1)^dim, FE_Q(1)) with
     * velocity components 0..dim-1 and the pressure at dim, or a plain
     * FESystem(FE_Q(1)^dim). Cells are mapped by MappingQ1.
     *
     * The weights phi_J(x_I) are the kernel's (a Kernel<dim> strategy made
     * by name through the KernelRegistry); Transfer finds the fluid nodes
     * and the cells that hold the points, and applies the weights.
     *
     * What each rank computes: the weights phi_J(x_I) of the fluid nodes J
     * that it owns (rkpm, peskin4), or of the nodes of the locally owned
     * cell that holds x_I (fe; each point is given to exactly one rank). The
     * moment matrices of rkpm are summed over all ranks, so the weights do
     * not depend on the partition. interpolate() sums over ranks; spread()
     * adds into the rank's own entries (and, for fe, into ghost entries that
     * compress() sends to their owners).
     *
     * Constraints:
     * - interpolate() reads the fluid vector as it is; it must satisfy the
     *   constraints (AffineConstraints::distribute() applied, as for every
     *   fluid solution), so hanging nodes hold their interpolated values.
     * - spread() computes the force on every node, hanging ones included,
     *   then adds it through AffineConstraints::distribute_local_to_global():
     *   the force on a hanging node goes to its master nodes with the
     *   interpolation weights, which keeps the total force, torque and power
     *   exactly. The force on a Dirichlet-constrained DoF is dropped: the
     *   wall there takes the load, the fluid equations on those DoFs are
     *   replaced by the boundary condition anyway.
     * With these two rules, spread() is the exact transpose of interpolate()
     * on the space of vectors that satisfy the homogeneous constraints:
     * <spread(f), v> = <f, interpolate(v)>.
     *
     * The DoFHandler and the constraints are kept by pointer: they must
     * outlive the use of this object (the fluid solver owns both).
     *
     * Errors: a point that no fluid cell holds, or whose moment matrix is
     * singular (too few fluid nodes in its support; raise
     * `Coupling/Dilation factor`), makes reinit() throw an InputError that
     * names the point index and its coordinates, on every rank.
     */
    template <int dim>
    class Transfer
    {
    public:
      /**
       * A transfer with the kernel of @p parameters (validated: InputError
       * naming `Coupling/Kernel` or `Coupling/Dilation factor`).
       */
      explicit Transfer(const TransferParameters &parameters);

      /** The same with the kernel by name and the dilation factor c. */
      explicit Transfer(const std::string &kernel          = "rkpm",
                        const double       dilation_factor = 1.2);

      /** Parses subsection `Coupling` of @p prm, then as above. */
      explicit Transfer(ParameterHandler &prm);

      ~Transfer();

      Transfer(const Transfer &) = delete;
      Transfer &
      operator=(const Transfer &)
        = delete;

      /** TransferParameters::declare_parameters(). */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads subsection `Coupling` and makes its kernel; the next reinit()
       * rebuilds all data.
       */
      void
      parse_parameters(ParameterHandler &prm);

      /**
       * Sets up the transfer for @p points on the fluid mesh of
       * @p dof_handler. When called again on the same DoFHandler and an
       * unchanged triangulation, only the point data is recomputed, and the
       * search structures (GridTools::Cache, the rtree of the node supports,
       * the cell that held each point before) are reused. After a change of
       * the triangulation this is detected and everything is rebuilt; after
       * renumbering the DoFs without changing the mesh, call reinit_mesh().
       *
       * @p constraints is kept by reference and used by spread(): it must
       * outlive this object (or the next reinit) and be closed; it may
       * change between calls (time-dependent Dirichlet data).
       *
       * Collective on the triangulation's communicator.
       */
      void
      reinit(const DoFHandler<dim>           &dof_handler,
             const AffineConstraints<double> &constraints,
             const std::vector<Point<dim>>   &points,
             const unsigned int               first_velocity_component = 0);

      /**
       * The periodic directions of the fluid domain (its `Boundary
       * conditions` of type periodic, make_periodic_box()). A point is then
       * wrapped into the box by whole periods, and its kernel support
       * continues across a periodic pair of boundaries through the periodic
       * images of the fluid nodes: the weights are those of the continued
       * mesh, whatever period the point is in. The force spread onto a node
       * of the side whose DoFs are periodicity-constrained goes to their
       * masters (the constraints' distribute_local_to_global()), so the
       * total force is kept. The next reinit() rebuilds the fluid data.
       */
      void
      set_periodic_box(const PeriodicBox<dim> &box);

      const PeriodicBox<dim> &
      get_periodic_box() const;

      /** Rebuilds the fluid-mesh data (nodes, volumes, dilations, trees). */
      void
      reinit_mesh(const DoFHandler<dim>           &dof_handler,
                  const AffineConstraints<double> &constraints,
                  const unsigned int first_velocity_component = 0);

      /** New point positions on the mesh set by reinit_mesh(). Collective. */
      void
      move_points(const std::vector<Point<dim>> &points);

      /**
       * Eq. 11: v_I = sum_J phi_J(x_I) v_J for every point, on every rank.
       * @p fluid_vector must hold the locally relevant entries (a ghosted
       * vector; on one rank a plain one) and satisfy the constraints.
       * Collective.
       */
      void
      interpolate(const TrilinosWrappers::MPI::Vector &fluid_vector,
                  std::vector<Tensor<1, dim>>         &values) const;

      /**
       * The velocity gradient (grad v)_{ij} = d v_i / d x_j at every point,
       * by evaluating the FE field in the fluid cell that holds the point
       * (whatever the kernel). Same requirements as interpolate().
       */
      void
      interpolate_gradient(const TrilinosWrappers::MPI::Vector &fluid_vector,
                           std::vector<Tensor<2, dim>> &gradients) const;

      /**
       * Eq. 12: F_J += sum_I phi_J(x_I) f_I, added into @p fluid_vector (a
       * non-ghosted vector), then condensed by the constraints (see the
       * class documentation). Ends with
       * fluid_vector.compress(VectorOperation::add). Collective.
       */
      void
      spread(const std::vector<Tensor<1, dim>> &point_forces,
             TrilinosWrappers::MPI::Vector     &fluid_vector) const;

      /**
       * m_J += sum_I phi_J(x_I) m_I added into each of the dim velocity DoFs
       * of node J (e.g. the solid's excess mass for the semi-implicit
       * coupling, a lumped mass per velocity DoF), condensed like spread().
       */
      void
      spread_scalar(const std::vector<double>     &point_values,
                    TrilinosWrappers::MPI::Vector &fluid_vector) const;

      /** The number of points of the last reinit(). */
      unsigned int
      n_points() const;

      /** The points of the last reinit(), as given (not wrapped). */
      const std::vector<Point<dim>> &
      get_points() const;

      /** The kernel, e.g. get_kernel().name() == "rkpm". */
      const Kernel<dim> &
      get_kernel() const;

      const TransferParameters &
      get_parameters() const;

      /** `Coupling/Dilation factor` (what the rkpm window uses). */
      double
      get_dilation_factor() const;

      /**
       * The fluid nodes (position) and weights phi_J(x_I) that this rank
       * contributes to point @p point (all of them on one rank). Across a
       * periodic boundary a node appears at the image nearest the point as
       * given, so that sum phi_J x_J = x_I holds for the unwrapped point.
       */
      std::vector<std::pair<Point<dim>, double>>
      local_weights(const unsigned int point) const;

      /**
       * The weights of every point onto the fluid velocity DoFs, gathered
       * from all ranks: for point I the pairs (the dim velocity DoFs of
       * fluid node J, phi_J(x_I)), the same on every rank. Interpolation of
       * component d is v_I[d] = sum over the pairs of phi * v[dofs[d]]
       * (the operator I of the implicit elastic coupling; spreading is its
       * transpose). Collective.
       */
      std::vector<std::vector<
        std::pair<std::array<types::global_dof_index, dim>, double>>>
      gather_dof_weights() const;

      /**
       * The rank whose locally owned cell holds point @p point (the one
       * whose cell evaluates the gradient and, for `fe`, the values).
       */
      unsigned int
      point_owner(const unsigned int point) const;

      /**
       * The total number of (node, weight) pairs over all points on this
       * rank; a measure of the work of interpolate() and spread().
       */
      std::size_t
      n_local_weights() const;

    private:
      /** Where the fluid values of the nodes in used_nodes are gathered. */
      void
      gather_node_values(const TrilinosWrappers::MPI::Vector &fluid_vector,
                         std::vector<Tensor<1, dim>> &node_values) const;

      /** Adds node_values (per node, per component) through the constraints. */
      void
      add_node_values(const std::vector<Tensor<1, dim>> &node_values,
                      TrilinosWrappers::MPI::Vector     &fluid_vector) const;

      /** Finds, for each point, the locally owned cell that holds it. */
      void
      locate_points();

      /**
       * N_J(x_I) and grad N_J(x_I) in the cell that holds each owned point:
       * the rows @p cell_values and gradient_rows.
       */
      void
      compute_cell_rows(WeightRows<double> &cell_values);

      /** The (node, weight) pairs of each point. */
      void
      compute_weights();

      TransferParameters           parameters;
      std::unique_ptr<Kernel<dim>> kernel;

      const DoFHandler<dim>           *dof_handler     = nullptr;
      const AffineConstraints<double> *constraints     = nullptr;
      unsigned int                     first_component = 0;
      MPI_Comm                         communicator;
      unsigned int                     this_rank   = 0;
      types::global_dof_index          mesh_n_dofs = 0;
      /** Points this close outside a cell count as inside it. */
      double search_tolerance = 0.;

      std::unique_ptr<GridTools::Cache<dim>> cache;
      boost::signals2::connection            tria_listener;
      bool                                   mesh_changed = true;

      /** The Q1 velocity nodes of the owned and ghost cells. */
      FluidNodes<dim> nodes;

      std::vector<Point<dim>> points;
      /** The points wrapped into the periodic box: where they are located. */
      std::vector<Point<dim>> located;
      PeriodicBox<dim>        periodic_box;
      /** Per point: the owning rank; on it, the cell and the unit point. */
      std::vector<unsigned int>                                   owner;
      std::vector<typename DoFHandler<dim>::active_cell_iterator> point_cell;
      std::vector<Point<dim>>                                     point_unit;

      /** phi_J(x_I), J local nodes. */
      WeightRows<double> weights;

      /** grad N_J(x_I) in the holding cell (owned points). */
      WeightRows<Tensor<1, dim>> gradient_rows;

      /** The nodes that appear in the rows above. */
      std::vector<unsigned int> used_nodes;
      /** The mesh nodes that they stand for (their periodic originals). */
      std::vector<unsigned int> used_mesh_nodes;
    };
  } // namespace coupling
} // namespace ifem

#endif
