/**
 * @file
 * Close pairs of solids by one rtree over the points of all of them, and
 * the clusters those pairs join (doc/fsi.md, copies of a solid).
 */
#ifndef ifem_physics_surface_search_h
#define ifem_physics_surface_search_h

#include <deal.II/base/point.h>

#include <utility>
#include <vector>

namespace ifem
{
  namespace physics
  {
    using namespace dealii;

    /**
     * The pairs (a, b), a < b, of point sets @p points[a], @p points[b] that
     * come closer than @p distance (some point of a within @p distance of
     * some point of b), sorted. One rtree over all points
     * (pack_rtree_of_indices): N log N in the number of points plus the
     * number of close point pairs. With @p min_distances, the smallest
     * distance of each pair's points goes there (in the pairs' order).
     */
    template <int dim>
    std::vector<std::pair<unsigned int, unsigned int>>
    close_pairs(const std::vector<std::vector<Point<dim>>> &points,
                const double                                distance,
                std::vector<double> *min_distances = nullptr);

    /**
     * The number of connected components of the graph on @p n vertices
     * with the edges @p pairs (union-find).
     */
    unsigned int
    count_clusters(
      const unsigned int                                        n,
      const std::vector<std::pair<unsigned int, unsigned int>> &pairs);
  } // namespace physics
} // namespace ifem

#endif
