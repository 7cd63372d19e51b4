/**
 * @file
 * The interface through which optional physics terms (potentials,
 * adhesion, electrokinetics, Brownian forces, ...) add nodal forces to a
 * solid of the FSI driver. A scene turns on only the terms it needs; a solid
 * without terms costs nothing (design.md, section 3, "Physics terms").
 */
#ifndef ifem_physics_force_term_h
#define ifem_physics_force_term_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace ifem
{
  namespace physics
  {
    using namespace dealii;

    /**
     * What a force term sees of one solid at the time its forces are
     * evaluated: the current nodal positions and velocities (in the node
     * order of solid::Solid::reference_positions()) and the time.
     */
    template <int dim>
    struct SolidState
    {
      const std::vector<Point<dim>>     &reference_positions;
      const std::vector<Point<dim>>     &positions;
      const std::vector<Tensor<1, dim>> &velocities;
      double                             time;
      /** The index of the solid in `FSI/Solids`. */
      unsigned int solid_index;
    };

    /**
     * A term that adds integrated (nodal) forces on the nodes of a solid.
     * They enter f_ext of Eq. 13a, so they are spread to the fluid with the
     * rest of the FSI force. Implementations must give the same result on
     * every rank (the state they see is identical on all ranks).
     */
    template <int dim>
    class ForceTerm
    {
    public:
      virtual ~ForceTerm() = default;

      /** A short name for the log. */
      virtual std::string
      name() const = 0;

      /**
       * Adds this term's force on each node into @p forces (one entry per
       * node, already sized).
       */
      virtual void
      add_nodal_forces(const SolidState<dim>       &state,
                       std::vector<Tensor<1, dim>> &forces) const = 0;
    };
  } // namespace physics
} // namespace ifem

#endif
