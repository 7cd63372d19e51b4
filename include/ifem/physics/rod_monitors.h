/**
 * @file
 * Monitors of rod suspensions between electrodes (the nanotube assembly,
 * doc/electrokinetics.md): a rod's axis, the orientation order parameter
 * S = <(3 cos^2 theta - 1) / 2> of the axes against the local field
 * direction, and the rods that bridge an electrode gap or lie on an
 * electrode.
 */
#ifndef ifem_physics_rod_monitors_h
#define ifem_physics_rod_monitors_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/grid/tria.h>

#include <vector>

namespace ifem
{
  namespace physics
  {
    using namespace dealii;

    /**
     * The unit principal axis of @p nodes: the eigenvector of the largest
     * eigenvalue of sum_a (x_a - c)(x_a - c)^T about their mean c (for a
     * rod's nodes, its long axis; the sign is arbitrary). InputError for
     * fewer than two distinct nodes.
     */
    template <int dim>
    Tensor<1, dim>
    principal_axis(const std::vector<Point<dim>> &nodes);

    /**
     * The direction of the field along which it acts on a dipole: the
     * unit eigenvector of the largest eigenvalue of E_re E_re^T + E_im
     * E_im^T (the period average of E(t) E(t)^T up to a factor 2; in DC,
     * and in AC with in-phase electrodes, the direction of E_re). The zero
     * tensor where the field vanishes.
     */
    template <int dim>
    Tensor<1, dim>
    field_direction(const Tensor<1, dim> &E_re, const Tensor<1, dim> &E_im);

    /**
     * S = (1/N) sum_i (3 (n_i . e_i)^2 - 1) / 2 over the pairs of unit
     * axes @p axes and unit field directions @p directions (1: all along
     * the field, 0: isotropic in 3d, -1/2: all across it). A pair whose
     * direction is zero (no field) is left out of the mean; 0 if no pair
     * is left. InputError if the sizes differ.
     */
    template <int dim>
    double
    order_parameter(const std::vector<Tensor<1, dim>> &axes,
                    const std::vector<Tensor<1, dim>> &directions);

    /**
     * The electrodes' surfaces: the boundary faces of a (possibly
     * distributed) mesh whose boundary ids belong to each electrode,
     * gathered from all ranks on construction (collective), with the
     * distance of a point from each (exact for the straight-sided faces:
     * segments in 2d, a quadrilateral's two triangles (v0, v1, v3),
     * (v0, v3, v2) in 3d). The search is over all faces of the electrode:
     * a few thousand faces and rod nodes are fast.
     */
    template <int dim>
    class ElectrodeSurfaces
    {
    public:
      /**
       * @p electrodes: per electrode, its boundary ids. InputError if an
       * electrode has no face on the mesh.
       */
      ElectrodeSurfaces(
        const Triangulation<dim>                           &triangulation,
        const std::vector<std::vector<types::boundary_id>> &electrodes);

      unsigned int
      n_electrodes() const;

      /** The distance of @p x from electrode @p e. */
      double
      distance(const unsigned int e, const Point<dim> &x) const;

    private:
      /** Per electrode, its faces' vertices (2 in 2d, 4 in 3d each). */
      std::vector<std::vector<std::vector<Point<dim>>>> faces;
    };

    /** How many rods touch electrodes (rod_contacts()). */
    struct RodContacts
    {
      /** Rods within the distance of at least two electrodes. */
      unsigned int n_bridging = 0;
      /** Rods within the distance of exactly one electrode. */
      unsigned int n_deposited        = 0;
      unsigned int n_rods             = 0;
      double       bridging_fraction  = 0;
      double       deposited_fraction = 0;
    };

    /**
     * The rods (each its current node positions) within @p distance of
     * exactly one electrode (deposited on it) and of two or more (bridging
     * the gap); the two sets are disjoint. A rod is within the distance
     * when one of its nodes is.
     */
    template <int dim>
    RodContacts
    rod_contacts(const std::vector<std::vector<Point<dim>>> &rods,
                 const ElectrodeSurfaces<dim>               &electrodes,
                 const double                                distance);
  } // namespace physics
} // namespace ifem

#endif
