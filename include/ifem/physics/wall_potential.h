/**
 * @file
 * `wall`: a potential between the surfaces of solids and walls of the
 * fluid domain of any shape, the boundary faces of the fluid mesh with
 * given boundary ids (doc/physics.md).
 */
#ifndef ifem_physics_wall_potential_h
#define ifem_physics_wall_potential_h

#include <ifem/physics/interaction_term.h>

#include <deal.II/base/types.h>

#include <array>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace ifem
{
  namespace physics
  {
    /**
     * Phi_h = sum over the solids of `Solids` and their surface quadrature
     * points p with g_p < r_c of w_p (phi(g_p) - phi(r_c)): w_p the
     * reference area weight, g_p the distance of x_p from the nearest wall
     * element, phi one of the potentials of potential_laws.h. The nodal
     * force is f_a = -dPhi_h/dx_a = -sum_p N_a(xi_p) w_p phi'(g_p) n_p
     * exactly, n_p = (x_p - c_p) / g_p the unit vector from the closest
     * point c_p on the wall (the gradient of the distance).
     *
     * The wall elements are the boundary faces of the fluid mesh with one
     * of the `Boundary ids`, gathered from all ranks (set_fluid_mesh()),
     * each cut into the straight segments (2d) or flat triangles (3d)
     * between its points at the fluid mapping's degree p (p + 1 points per
     * face edge, placed by the mapping): a curved wall is the polygon of
     * the mesh, to O(h^2 / R) of the curve at curvature radius R. g is the
     * unsigned distance from that polygon. The elements within r_c of a
     * point are found with an rtree of their bounding boxes.
     */
    template <int dim>
    class WallPotential : public InteractionTerm<dim>
    {
    public:
      /** A segment (2d) or a triangle (3d): its dim corners. */
      using Element = std::array<Point<dim>, dim>;

      /**
       * `Boundary ids`, `Solids`, `Potential`, the entries of each
       * potential and `Cut-off radius`.
       */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads the subsection (entered); InputError naming the entry at
       * fault (an unknown solid, a negative strength, a cut-off not above
       * r0 or sigma, an entry of another potential).
       */
      WallPotential(ParameterHandler               &prm,
                    const std::vector<std::string> &solid_names);

      ~WallPotential() override;

      std::string
      name() const override
      {
        return "wall";
      }

      /**
       * Gathers the wall elements from all ranks and builds the tree;
       * InputError naming `Interactions/wall/Boundary ids` for an id that
       * no boundary face of the mesh has.
       */
      void
      set_fluid_mesh(const Triangulation<dim> &triangulation,
                     const Mapping<dim>       &mapping) override;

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

      /** phi(r). */
      double
      phi(const double r) const;

      /** phi'(r). */
      double
      dphi(const double r) const;

      /** r_c. */
      double
      cutoff_radius() const;

      /**
       * The distance from @p x to the nearest wall element and the closest
       * point on it (into @p closest); r_c if no element is within r_c.
       */
      double
      distance(const Point<dim> &x, Point<dim> &closest) const;

      /** The wall elements, in a fixed order (the same on every rank). */
      const std::vector<Element> &
      elements() const;

    private:
      std::set<types::boundary_id> boundary_ids;
      /** Indices into FSI/Solids of the solids the walls act on. */
      std::vector<unsigned int>           solids;
      double                              cutoff = 0;
      std::function<double(const double)> phi_law, dphi_law;

      struct Walls;
      std::unique_ptr<const Walls> walls;
    };
  } // namespace physics
} // namespace ifem

#endif
