/**
 * @file
 * The fluid monitors: force on a set of boundaries and its coefficients,
 * volume fluxes through named sets of boundaries, a pressure difference,
 * point probes (columns of statistics.csv) and line probes (one csv file
 * each). See doc/monitors.md.
 */
#ifndef ifem_fluid_monitors_h
#define ifem_fluid_monitors_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  class Statistics;

  namespace fluid
  {
    using namespace dealii;

    /**
     * The monitors of subsection `Monitors` of a fluid (or FSI) run.
     *
     * The DoFHandler the functions take carries the Taylor-Hood-like
     * equal-order system FESystem(FE_Q(k)^dim, FE_Q(k)): velocity components
     * 0..dim-1, pressure component dim. It may live on a serial or a
     * parallel::distributed::Triangulation, with hanging nodes. All
     * functions are collective: every rank calls them, and every rank gets
     * the same values.
     *
     * Columns added to the current row of statistics.csv by evaluate(), in
     * this order (each only if its monitor is on):
     * - `drag`, `lift` (and `lift_z` in 3d): the force the fluid exerts on
     *   the boundaries `Force boundary ids`, its x, y (and z) components;
     * - `cD`, `cL` (and `cL_z` in 3d): 2 F / (rho U^2 A) with U = `Reference
     *   velocity`, A = `Reference area`;
     * - `mu_eff`: the effective viscosity of the shear cell between the
     *   two walls `Effective viscosity walls` (compute_effective_viscosity());
     * - `flux_NAME` for each flux NAME of `Flux boundaries`: int u . n ds
     *   over its boundary ids, n the fluid's outward normal (compute_flux());
     * - `dp` = p(P1) - p(P2) for `Pressure difference points` P1; P2;
     * - `NAME_u`, `NAME_v`, (`NAME_w`), `NAME_p` for each point probe NAME.
     *
     * Force methods:
     * - `surface`: F = int_S sigma n_S ds with sigma = -p I + mu (grad u +
     *   grad u^T) and n_S the normal of the body, pointing into the fluid
     *   (i.e. F = -int sigma n ds with n the outward normal of the fluid).
     * - `variational` (default): F . e_k = -R_k, the residual of the
     *   Galerkin momentum equation
     *   R_k = int rho (du/dt + (u.grad) u) . w_k
     *         + mu (grad u + grad u^T) : grad w_k - p div w_k dx
     *   tested with the finite element function w_k that is e_k at the
     *   velocity DoFs on the force boundaries and zero at all others (hanging
     *   node constraints applied, so w_k is conforming). For a discrete
     *   solution this is the reaction force at the constrained boundary DoFs;
     *   it is much more accurate than the surface integral of the Q1
     *   gradient (which converges only like the gradient on the boundary). Body
     * forces, the solver's stabilization terms (SUPG, LSIC) and external nodal
     * forces are not included: they are zero or negligible in the cells next to
     * the force boundaries of the scenes. Where a force boundary meets another
     * boundary (a corner), w_k also tests the traction on the first cell of
     * that boundary.
     */
    template <int dim>
    class Monitors
    {
    public:
      /** How the force on the boundaries is computed. */
      enum class ForceMethod
      {
        variational,
        surface
      };

      /** A named point whose velocity and pressure become columns. */
      struct PointProbe
      {
        std::string name;
        Point<dim>  point;
      };

      /** A named set of boundary ids whose volume flux becomes a column. */
      struct Flux
      {
        std::string                     name;
        std::vector<types::boundary_id> ids;
      };

      /** A named segment sampled at n equally spaced points into NAME.csv. */
      struct LineProbe
      {
        std::string  name;
        Point<dim>   start;
        Point<dim>   end;
        unsigned int n_points;
      };

      /**
       * Declares the entries of subsection `Monitors` (enters and leaves the
       * subsection itself).
       */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads and validates subsection `Monitors` (enters and leaves it
       * itself). Throws ifem::InputError naming the entry and the item at
       * fault. Whether the points lie in the domain can only be checked with
       * the mesh: see check_points().
       */
      void
      parse_parameters(ParameterHandler &prm);

      /**
       * Throws ifem::InputError naming the probe and the point if a point of
       * a probe or of the pressure difference lies outside the domain, or
       * naming the id if no boundary face has one of `Force boundary ids`.
       * evaluate() and write_line_probes() check the same, so calling this
       * (after the mesh is made) only makes the error come before any work.
       */
      void
      check_points(const Mapping<dim>    &mapping,
                   const DoFHandler<dim> &dof_handler) const;

      /**
       * Evaluates all monitors for @p solution (ghosted) and adds their
       * columns to the current row of @p stats. @p time_derivative is du/dt
       * (ghosted, same layout), or nullptr for a steady solution; it only
       * enters the variational force.
       */
      void
      evaluate(const Mapping<dim>                  &mapping,
               const DoFHandler<dim>               &dof_handler,
               const TrilinosWrappers::MPI::Vector &solution,
               const TrilinosWrappers::MPI::Vector *time_derivative,
               const double                         rho,
               const double                         mu,
               Statistics                          &stats) const;

      /**
       * Writes `DIRECTORY/NAME.csv` for each line probe, columns x, y, (z),
       * u, v, (w), p, one row per point (rank 0 writes).
       */
      void
      write_line_probes(const Mapping<dim>                  &mapping,
                        const DoFHandler<dim>               &dof_handler,
                        const TrilinosWrappers::MPI::Vector &solution,
                        const std::string                   &directory) const;

      /**
       * The force the fluid exerts on the boundaries `Force boundary ids` by
       * the chosen method (zero if there are none). Collective.
       */
      Tensor<1, dim>
      compute_force(const Mapping<dim>                  &mapping,
                    const DoFHandler<dim>               &dof_handler,
                    const TrilinosWrappers::MPI::Vector &solution,
                    const TrilinosWrappers::MPI::Vector *time_derivative,
                    const double                         rho,
                    const double                         mu) const;

      /**
       * The effective viscosity of the shear cell between the two plane,
       * parallel walls a, b of `Effective viscosity walls` (Eq. 23 of the
       * paper, mu_eff = H F / (L U_0), for walls moving at any two
       * velocities):
       *   mu_eff = gap ((F_a - F_b) . t) / (2 A |U_b - U_a|),
       * F_a, F_b the forces the fluid exerts on the walls (by the `Force
       * method`), A their area (2d: length), gap the distance between them,
       * U_a, U_b their mean velocities over the walls (the Dirichlet values
       * the solution carries) and t the direction of the tangential part of
       * U_b - U_a. The mean of the two walls' forces leaves out the inertia
       * of the cell's content, so that an unsteady cell has the shear stress
       * of its mid-plane. Without suspended matter (plane Couette flow) it
       * is mu exactly. NaN if the walls do not move relative to each other.
       * Throws InputError naming the entry if a wall is not a plane or the
       * walls are not parallel. Collective.
       */
      double
      compute_effective_viscosity(
        const Mapping<dim>                  &mapping,
        const DoFHandler<dim>               &dof_handler,
        const TrilinosWrappers::MPI::Vector &solution,
        const TrilinosWrappers::MPI::Vector *time_derivative,
        const double                         rho,
        const double                         mu) const;

      /**
       * The volume flux int_S u . n ds of @p solution through the boundary
       * faces S with one of the ids @p ids, n the outward normal of the
       * fluid domain (positive out of the domain), by the Gauss rule of
       * degree + 1 points on each face (exact for the finite element
       * function on a straight-sided mesh). Equal on all ranks. Throws
       * InputError naming `Monitors/Flux boundaries` if no boundary face
       * carries one of the ids. Collective.
       */
      static double
      compute_flux(const Mapping<dim>                    &mapping,
                   const DoFHandler<dim>                 &dof_handler,
                   const TrilinosWrappers::MPI::Vector   &solution,
                   const std::vector<types::boundary_id> &ids);

      /** The fluxes of `Flux boundaries`, in the order given. */
      const std::vector<Flux> &
      get_fluxes() const
      {
        return fluxes;
      }

      /** `Effective viscosity walls`; empty if mu_eff is off. */
      const std::vector<types::boundary_id> &
      get_viscosity_walls() const
      {
        return viscosity_walls;
      }

      /**
       * The values (u, v, (w), p) of @p solution at @p points, equal on all
       * ranks. A point on a face or vertex gets the average over the cells
       * that share it. Throws InputError naming @p what and the point if one
       * is outside the domain. Collective.
       */
      static std::vector<Tensor<1, dim + 1>>
      point_values(const Mapping<dim>                  &mapping,
                   const DoFHandler<dim>               &dof_handler,
                   const TrilinosWrappers::MPI::Vector &solution,
                   const std::vector<Point<dim>>       &points,
                   const std::vector<std::string>      &what);

      /**
       * 2 / (rho U^2 A) with U = `Reference velocity` and A = `Reference
       * area` (or length): a force times it is its coefficient cD, cL.
       */
      double
      force_coefficient_scale(const double rho) const
      {
        return 2.
               / (rho * reference_velocity * reference_velocity
                  * reference_area);
      }

      /** `Force boundary ids`; empty if the force monitor is off. */
      const std::vector<types::boundary_id> &
      get_force_boundary_ids() const
      {
        return force_boundary_ids;
      }

      /** The point probes. */
      const std::vector<PointProbe> &
      get_point_probes() const
      {
        return point_probes;
      }

      /** The line probes. */
      const std::vector<LineProbe> &
      get_line_probes() const
      {
        return line_probes;
      }

    private:
      /** The evaluation points of evaluate(): P1, P2 (if dp), the probes. */
      void
      collect_points(std::vector<Point<dim>>  &points,
                     std::vector<std::string> &what) const;

      /** The force on the boundaries @p ids by the `Force method`. */
      Tensor<1, dim>
      boundary_force(const Mapping<dim>                    &mapping,
                     const DoFHandler<dim>                 &dof_handler,
                     const TrilinosWrappers::MPI::Vector   &solution,
                     const TrilinosWrappers::MPI::Vector   *time_derivative,
                     const double                           rho,
                     const double                           mu,
                     const std::vector<types::boundary_id> &ids) const;

      Tensor<1, dim>
      surface_force(const Mapping<dim>                    &mapping,
                    const DoFHandler<dim>                 &dof_handler,
                    const TrilinosWrappers::MPI::Vector   &solution,
                    const double                           mu,
                    const std::vector<types::boundary_id> &ids) const;

      Tensor<1, dim>
      variational_force(const Mapping<dim>                    &mapping,
                        const DoFHandler<dim>                 &dof_handler,
                        const TrilinosWrappers::MPI::Vector   &solution,
                        const TrilinosWrappers::MPI::Vector   *time_derivative,
                        const double                           rho,
                        const double                           mu,
                        const std::vector<types::boundary_id> &ids) const;

      std::vector<types::boundary_id> force_boundary_ids;
      ForceMethod                     force_method = ForceMethod::variational;
      double                          reference_velocity = 1.;
      double                          reference_length   = 1.;
      double                          reference_area     = 1.;
      std::vector<types::boundary_id> viscosity_walls;
      std::vector<Flux>               fluxes;

      bool                      pressure_difference = false;
      std::array<Point<dim>, 2> pressure_points;

      std::vector<PointProbe> point_probes;
      std::vector<LineProbe>  line_probes;

      /**
       * The point location of evaluate(), kept between calls (locating the
       * points costs more than evaluating all monitors) and dropped when
       * the triangulation changes (refinement, repartition, mesh movement)
       * or another triangulation or mapping is passed.
       */
      struct PointCache;
      mutable std::shared_ptr<PointCache> point_cache;

      std::vector<Tensor<1, dim + 1>>
      cached_point_values(const Mapping<dim>                  &mapping,
                          const DoFHandler<dim>               &dof_handler,
                          const TrilinosWrappers::MPI::Vector &solution,
                          const std::vector<Point<dim>>       &points,
                          const std::vector<std::string>      &what) const;
    };
  } // namespace fluid
} // namespace ifem

#endif
