/**
 * @file
 * A short-range repulsion of solid nodes from the walls of a box-shaped
 * fluid domain (physics::ForceTerm): an IFEM solid has no lubrication
 * resistance, so without it a solid carried against a wall ends within the
 * kernel's reach of the wall's Dirichlet DoFs, where its elastic force is
 * dropped (doc/fsi.md, disc in a cavity).
 */
#ifndef ifem_physics_wall_repulsion_h
#define ifem_physics_wall_repulsion_h

#include <ifem/physics/force_term.h>

#include <deal.II/base/bounding_box.h>

namespace ifem
{
  namespace physics
  {
    /**
     * f_a += k (1 - g / d) n for every wall of @p box within distance d of
     * node a (gap g, n the inward normal): a linear spring per node that
     * starts at distance d from the wall.
     */
    template <int dim>
    class WallRepulsion : public ForceTerm<dim>
    {
    public:
      WallRepulsion(const BoundingBox<dim> &box,
                    const double            stiffness,
                    const double            distance)
          : box(box)
          , stiffness(stiffness)
          , distance(distance)
      {}

      std::string
      name() const override
      {
        return "wall repulsion";
      }

      void
      add_nodal_forces(const SolidState<dim>       &state,
                       std::vector<Tensor<1, dim>> &forces) const override
      {
        const auto &lo = box.get_boundary_points().first;
        const auto &hi = box.get_boundary_points().second;
        for (unsigned int a = 0; a < state.positions.size(); ++a)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double g_lo = state.positions[a][d] - lo[d];
              const double g_hi = hi[d] - state.positions[a][d];
              if (g_lo < distance)
                forces[a][d] += stiffness * (1. - g_lo / distance);
              if (g_hi < distance)
                forces[a][d] -= stiffness * (1. - g_hi / distance);
            }
      }

    private:
      BoundingBox<dim> box;
      double           stiffness, distance;
    };
  } // namespace physics
} // namespace ifem

#endif
