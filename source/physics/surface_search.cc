// Close pairs of point sets with one rtree, and union-find clusters.

#include <ifem/physics/surface_search.h>

#include <deal.II/base/bounding_box.h>

#include <deal.II/numerics/rtree.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <numeric>

namespace ifem
{
  namespace physics
  {
    template <int dim>
    std::vector<std::pair<unsigned int, unsigned int>>
    close_pairs(const std::vector<std::vector<Point<dim>>> &points,
                const double                                distance,
                std::vector<double>                        *min_distances)
    {
      namespace bgi = boost::geometry::index;
      std::vector<Point<dim>>   all;
      std::vector<unsigned int> owner;
      for (unsigned int s = 0; s < points.size(); ++s)
        for (const auto &p : points[s])
          {
            all.push_back(p);
            owner.push_back(s);
          }
      std::vector<std::pair<unsigned int, unsigned int>> pairs;
      if (min_distances != nullptr)
        min_distances->clear();
      if (all.empty())
        return pairs;
      // per close pair, the smallest squared distance
      std::map<std::pair<unsigned int, unsigned int>, double> found;
      const auto                tree = pack_rtree_of_indices(all);
      const double              d2   = distance * distance;
      std::vector<unsigned int> near;
      for (unsigned int i = 0; i < all.size(); ++i)
        {
          Point<dim> lo = all[i], hi = all[i];
          for (unsigned int d = 0; d < dim; ++d)
            {
              lo[d] -= distance;
              hi[d] += distance;
            }
          near.clear();
          tree.query(bgi::intersects(BoundingBox<dim>({lo, hi})),
                     std::back_inserter(near));
          for (const unsigned int j : near)
            if (owner[j] > owner[i])
              {
                const double r2 = all[i].distance_square(all[j]);
                if (r2 < d2)
                  {
                    const auto key = std::make_pair(owner[i], owner[j]);
                    const auto it  = found.find(key);
                    if (it == found.end())
                      found.emplace(key, r2);
                    else
                      it->second = std::min(it->second, r2);
                  }
              }
        }
      for (const auto &[pair, r2] : found)
        {
          pairs.push_back(pair);
          if (min_distances != nullptr)
            min_distances->push_back(std::sqrt(r2));
        }
      return pairs;
    }

    unsigned int
    count_clusters(
      const unsigned int                                        n,
      const std::vector<std::pair<unsigned int, unsigned int>> &pairs)
    {
      std::vector<unsigned int> parent(n);
      std::iota(parent.begin(), parent.end(), 0u);
      const auto root = [&parent](unsigned int i) {
        while (parent[i] != i)
          i = parent[i] = parent[parent[i]];
        return i;
      };
      unsigned int clusters = n;
      for (const auto &[a, b] : pairs)
        {
          const unsigned int ra = root(a), rb = root(b);
          if (ra != rb)
            {
              parent[std::max(ra, rb)] = std::min(ra, rb);
              --clusters;
            }
        }
      return clusters;
    }

    template std::vector<std::pair<unsigned int, unsigned int>>
    close_pairs(const std::vector<std::vector<Point<2>>> &,
                const double,
                std::vector<double> *);
    template std::vector<std::pair<unsigned int, unsigned int>>
    close_pairs(const std::vector<std::vector<Point<3>>> &,
                const double,
                std::vector<double> *);
  } // namespace physics
} // namespace ifem
