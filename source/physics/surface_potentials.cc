// Surface pair potentials (morse, lennard-jones, spring) between the
// surface quadrature points of two solids, neighbours found with an rtree.

#include <ifem/base/exceptions.h>
#include <ifem/physics/potential_laws.h>
#include <ifem/physics/surface_potentials.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/utilities.h>

#include <deal.II/numerics/rtree.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <utility>

namespace ifem
{
  namespace physics
  {
    namespace
    {
      std::string
      entry_name(const std::string &term, const std::string &entry)
      {
        return "Interactions/" + term + "/" + entry;
      }

      /** Whether two faces share a node (their node lists are sorted). */
      bool
      share_a_node(const std::vector<unsigned int> &a,
                   const std::vector<unsigned int> &b)
      {
        auto i = a.begin();
        auto j = b.begin();
        while (i != a.end() && j != b.end())
          {
            if (*i == *j)
              return true;
            if (*i < *j)
              ++i;
            else
              ++j;
          }
        return false;
      }

      /** Adds -N_a(xi_p) g_p to the nodes of each point p. */
      template <int dim>
      void
      distribute(const solid::SurfaceQuadrature<dim> &surface,
                 const std::vector<Tensor<1, dim>>   &g,
                 std::vector<Tensor<1, dim>>         &forces)
      {
        for (unsigned int p = 0; p < surface.size(); ++p)
          {
            const auto &nodes = surface.face_nodes[surface.point_face[p]];
            for (unsigned int k = 0; k < nodes.size(); ++k)
              forces[nodes[k]] -= surface.shape_values[p][k] * g[p];
          }
      }
    } // namespace

    template <int dim>
    const std::vector<std::pair<unsigned int, unsigned int>> &
    SurfacePairPotential<dim>::pairs() const
    {
      return solid_pairs;
    }

    template <int dim>
    double
    SurfacePairPotential<dim>::cutoff_radius() const
    {
      return cutoff;
    }

    template <int dim>
    void
    SurfacePairPotential<dim>::declare_common_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Pairs",
                        "all",
                        Patterns::Anything(),
                        "The pairs of solids (names of FSI/Solids) the "
                        "potential acts between: a comma-separated list "
                        "A:B, A:A (A:A: self-contact of A's surface), or "
                        "all (every pair of two different solids).");
      prm.declare_entry("Cut-off radius",
                        "0",
                        Patterns::Double(0.),
                        "r_c: surface points farther apart do not "
                        "interact. It must exceed the potential's length "
                        "(r0, sigma, lambda).");
    }

    template <int dim>
    void
    SurfacePairPotential<dim>::parse_common_parameters(
      ParameterHandler               &prm,
      const std::string              &term,
      const std::vector<std::string> &solid_names)
    {
      cutoff                  = prm.get_double("Cut-off radius");
      const std::string list  = Utilities::trim(prm.get("Pairs"));
      const std::string entry = entry_name(term, "Pairs");
      solid_pairs.clear();
      if (list == "all")
        {
          for (unsigned int a = 0; a < solid_names.size(); ++a)
            for (unsigned int b = a + 1; b < solid_names.size(); ++b)
              solid_pairs.emplace_back(a, b);
          return;
        }
      const auto indices_of = [&](const std::string &name) {
        const auto found = solids_named(name, solid_names);
        if (found.empty())
          throw InputError(entry + ": '" + name
                           + "' is not one of FSI/Solids (nor the name of "
                             "a solid's copies)");
        return found;
      };
      for (const auto &item : Utilities::split_string_list(list, ','))
        {
          if (item.empty())
            continue;
          const auto ab = Utilities::split_string_list(item, ':');
          if (ab.size() != 2)
            throw InputError(entry + ": '" + item
                             + "' is not a pair A:B of solid names (or "
                               "write all)");
          const auto A = indices_of(ab[0]);
          const auto B = indices_of(ab[1]);
          // a group of copies pairs distinct copies only; A:A of one
          // solid is its self-contact
          const bool single = A.size() == 1 && B.size() == 1;
          std::vector<std::pair<unsigned int, unsigned int>> expanded;
          for (const unsigned int a : A)
            for (const unsigned int b : B)
              if (single || a != b)
                expanded.emplace_back(std::min(a, b), std::max(a, b));
          std::sort(expanded.begin(), expanded.end());
          expanded.erase(std::unique(expanded.begin(), expanded.end()),
                         expanded.end());
          for (const auto &pair : expanded)
            {
              if (std::binary_search(solid_pairs.begin(),
                                     solid_pairs.end(),
                                     pair))
                throw InputError(entry + ": the pair '"
                                 + solid_names[pair.first] + ":"
                                 + solid_names[pair.second] + "' (in '" + item
                                 + "') is named twice");
              solid_pairs.insert(std::lower_bound(solid_pairs.begin(),
                                                  solid_pairs.end(),
                                                  pair),
                                 pair);
            }
        }
      if (solid_pairs.empty())
        throw InputError(entry + ": names no pair of solids");
    }

    template <int dim>
    void
    SurfacePairPotential<dim>::check_non_negative(const double       x,
                                                  const std::string &term,
                                                  const std::string &entry)
    {
      if (!(x >= 0))
        throw InputError(entry_name(term, entry) + " = " + std::to_string(x)
                         + ": must not be negative");
    }

    template <int dim>
    void
    SurfacePairPotential<dim>::check_cutoff_above(
      const double       length,
      const std::string &term,
      const std::string &entry) const
    {
      if (!(cutoff > length))
        throw InputError(entry_name(term, "Cut-off radius") + " = "
                         + std::to_string(cutoff) + " must exceed " + entry
                         + " = " + std::to_string(length));
    }

    template <int dim>
    bool
    SurfacePairPotential<dim>::acts_between(const unsigned int a,
                                            const unsigned int b) const
    {
      return std::binary_search(solid_pairs.begin(),
                                solid_pairs.end(),
                                std::make_pair(std::min(a, b), std::max(a, b)));
    }

    template <int dim>
    double
    SurfacePairPotential<dim>::add_nodal_forces(
      const std::vector<SolidView<dim>>        &solids,
      const double                              time,
      std::vector<std::vector<Tensor<1, dim>>> &forces) const
    {
      (void)time;
      namespace bgi        = boost::geometry::index;
      const double phi_c   = phi(cutoff);
      const double cutoff2 = cutoff * cutoff;
      // the solids of the pairs, and which of them touch themselves
      std::vector<bool> involved(solids.size(), false),
        self(solids.size(), false);
      for (const auto &[a, b] : solid_pairs)
        {
          involved[a] = involved[b] = true;
          if (a == b)
            self[a] = true;
        }
      // Across periodic boundaries each solid is taken at the period that
      // holds the centre of its surface's bounding box (so that it stays
      // continuous), and every point also meets the others at the
      // neighbouring period shifts.
      std::vector<Tensor<1, dim>> shift_of(solids.size());
      if (this->periodic_box.any())
        for (unsigned int s = 0; s < solids.size(); ++s)
          if (involved[s] && solids[s].surface.size() > 0)
            shift_of[s] = this->periodic_box.wrap_shift(
              BoundingBox<dim>(solids[s].surface.points).center());
      std::vector<Tensor<1, dim>> translations(1);
      for (const auto &t : this->periodic_box.image_shifts())
        translations.push_back(t);
      // one tree over the surface points of all of them
      std::vector<Point<dim>>   points;
      std::vector<unsigned int> owner, local;
      for (unsigned int s = 0; s < solids.size(); ++s)
        if (involved[s])
          for (unsigned int p = 0; p < solids[s].surface.size(); ++p)
            {
              points.push_back(solids[s].surface.points[p] + shift_of[s]);
              owner.push_back(s);
              local.push_back(p);
            }
      if (points.empty())
        return 0.;
      const auto             tree = pack_rtree_of_indices(points);
      const BoundingBox<dim> all(points);

      double                                   energy = 0;
      std::vector<std::vector<Tensor<1, dim>>> g(solids.size());
      for (unsigned int s = 0; s < solids.size(); ++s)
        if (involved[s])
          g[s].resize(solids[s].surface.size());
      std::vector<unsigned int> near;
      for (unsigned int a = 0; a < solids.size(); ++a)
        {
          if (!involved[a])
            continue;
          const auto &A = solids[a].surface;
          // faces' node lists sorted, for the self pair's neighbour rule
          std::vector<std::vector<unsigned int>> sorted_nodes;
          if (self[a])
            {
              sorted_nodes = A.face_nodes;
              for (auto &n : sorted_nodes)
                std::sort(n.begin(), n.end());
            }
          for (unsigned int p = 0; p < A.size(); ++p)
            for (const auto &translation : translations)
              {
                const bool       image = translation.norm_square() > 0.;
                const Point<dim> x  = A.points[p] + shift_of[a] + translation;
                Point<dim>       lo = x, hi = x;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    lo[d] -= cutoff;
                    hi[d] += cutoff;
                  }
                const BoundingBox<dim> box({lo, hi});
                if (image
                    && box.get_neighbor_type(all)
                         == NeighborType::not_neighbors)
                  continue;
                near.clear();
                tree.query(bgi::intersects(box), std::back_inserter(near));
                // a fixed summation order (by solid, then point), whatever
                // the tree's
                std::sort(near.begin(), near.end());
                for (const unsigned int i : near)
                  {
                    const unsigned int b = owner[i], q = local[i];
                    // each unordered pair once: from its first solid
                    if (b < a)
                      continue;
                    double factor = 1.;
                    if (b == a)
                      {
                        if (!self[a])
                          continue;
                        if (image)
                          // met at t and at -t: each counts half
                          factor = 0.5;
                        else if (q <= p
                                 || share_a_node(sorted_nodes[A.point_face[p]],
                                                 sorted_nodes[A.point_face[q]]))
                          continue;
                      }
                    else if (!acts_between(a, b))
                      continue;
                    const auto          &B  = solids[b].surface;
                    const Tensor<1, dim> dx = x - points[i];
                    const double         r2 = dx.norm_square();
                    if (!(r2 < cutoff2) || r2 == 0.)
                      continue;
                    const double r = std::sqrt(r2);
                    const double w = factor * A.weights[p] * B.weights[q];
                    energy += (phi(r) - phi_c) * w;
                    const Tensor<1, dim> gp = (dphi(r) * w / r) * dx;
                    g[a][p] += gp;
                    g[b][q] -= gp;
                  }
              }
        }
      for (unsigned int s = 0; s < solids.size(); ++s)
        if (involved[s])
          distribute(solids[s].surface, g[s], forces[s]);
      return energy;
    }

    template <int dim>
    double
    SurfacePairPotential<dim>::add_nodal_forces_per_pair(
      const std::vector<SolidView<dim>>        &solids,
      std::vector<std::vector<Tensor<1, dim>>> &forces) const
    {
      namespace bgi        = boost::geometry::index;
      const double phi_c   = phi(cutoff);
      const double cutoff2 = cutoff * cutoff;
      double       energy  = 0;
      // one tree per solid, built when a pair first needs it
      using Tree = decltype(pack_rtree_of_indices(
        std::declval<const std::vector<Point<dim>> &>()));
      std::vector<std::unique_ptr<Tree>> trees(solids.size());
      // Across periodic boundaries: each solid is taken at the period that
      // holds the centre of its surface's bounding box (so that it stays
      // continuous), and a pair interacts at every translation by whole
      // periods (none, the neighbouring images) that brings it within the
      // cut-off.
      std::vector<Tensor<1, dim>>   shift_of(solids.size());
      std::vector<BoundingBox<dim>> boxes(solids.size());
      for (unsigned int i = 0; i < solids.size(); ++i)
        if (!solids[i].surface.points.empty())
          {
            boxes[i]    = BoundingBox<dim>(solids[i].surface.points);
            shift_of[i] = this->periodic_box.wrap_shift(boxes[i].center());
          }
      std::vector<Tensor<1, dim>> translations(1);
      for (const auto &t : this->periodic_box.image_shifts())
        translations.push_back(t);
      for (const auto &[a, b] : solid_pairs)
        {
          const auto &A    = solids[a].surface;
          const auto &B    = solids[b].surface;
          const bool  self = a == b;
          if (A.size() == 0 || B.size() == 0)
            continue;
          // faces' node lists sorted, for the self pair's neighbour rule
          std::vector<std::vector<unsigned int>> sorted_nodes;
          if (self)
            {
              sorted_nodes = A.face_nodes;
              for (auto &n : sorted_nodes)
                std::sort(n.begin(), n.end());
            }
          if (!trees[b])
            trees[b] = std::make_unique<Tree>(pack_rtree_of_indices(B.points));
          const Tree &tree = *trees[b];
          // dPhi_h/dx_p on both surfaces
          std::vector<Tensor<1, dim>> g_a(A.size()), g_b(B.size());
          std::vector<unsigned int>   near;
          for (const auto &translation : translations)
            {
              // B's points as seen from A's frame: y_q + offset
              const Tensor<1, dim> offset
                = shift_of[b] - shift_of[a] + translation;
              const bool image = translation.norm_square() > 0.;
              // the two boxes apart by more than the cut-off: no pair
              double gap2 = 0;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const auto   ba = boxes[a].get_boundary_points();
                  const auto   bb = boxes[b].get_boundary_points();
                  const double lo = bb.first[d] + offset[d];
                  const double hi = bb.second[d] + offset[d];
                  const double gap
                    = std::max({0., lo - ba.second[d], ba.first[d] - hi});
                  gap2 += gap * gap;
                }
              if (!(gap2 < cutoff2))
                continue;
              // a solid with its own image: every (p, q) pair is met twice
              // (at t and at -t), so each counts half
              const double factor = self && image ? 0.5 : 1.;
              for (unsigned int p = 0; p < A.size(); ++p)
                {
                  const Point<dim> x  = A.points[p] - offset;
                  Point<dim>       lo = x, hi = x;
                  for (unsigned int d = 0; d < dim; ++d)
                    {
                      lo[d] -= cutoff;
                      hi[d] += cutoff;
                    }
                  near.clear();
                  tree.query(bgi::intersects(BoundingBox<dim>({lo, hi})),
                             std::back_inserter(near));
                  // a fixed summation order, whatever the tree's
                  std::sort(near.begin(), near.end());
                  for (const unsigned int q : near)
                    {
                      if (self && !image
                          && (q <= p
                              || share_a_node(sorted_nodes[A.point_face[p]],
                                              sorted_nodes[A.point_face[q]])))
                        continue;
                      const Tensor<1, dim> dx = x - B.points[q];
                      const double         r2 = dx.norm_square();
                      if (!(r2 < cutoff2) || r2 == 0.)
                        continue;
                      const double r = std::sqrt(r2);
                      const double w = factor * A.weights[p] * B.weights[q];
                      energy += (phi(r) - phi_c) * w;
                      const Tensor<1, dim> g = (dphi(r) * w / r) * dx;
                      g_a[p] += g;
                      g_b[q] -= g;
                    }
                }
            }
          distribute(A, g_a, forces[a]);
          distribute(B, g_b, forces[b]);
        }
      return energy;
    }

    template <int dim>
    void
    MorsePotential<dim>::declare_parameters(ParameterHandler &prm)
    {
      SurfacePairPotential<dim>::declare_common_parameters(prm);
      prm.declare_entry("Surface energy",
                        "0",
                        Patterns::Double(),
                        "D_e: the depth of the well, energy per area "
                        "squared (phi w_p w_q is an energy).");
      prm.declare_entry("Zero force length",
                        "0",
                        Patterns::Double(),
                        "r0: the distance of zero force (the well's "
                        "minimum).");
      prm.declare_entry("Scaling factor",
                        "1",
                        Patterns::Double(),
                        "beta: the inverse width of the well (1/length).");
    }

    template <int dim>
    MorsePotential<dim>::MorsePotential(
      ParameterHandler               &prm,
      const std::vector<std::string> &solid_names)
    {
      this->parse_common_parameters(prm, "morse", solid_names);
      D_e  = prm.get_double("Surface energy");
      r0   = prm.get_double("Zero force length");
      beta = prm.get_double("Scaling factor");
      this->check_non_negative(D_e, "morse", "Surface energy");
      this->check_non_negative(r0, "morse", "Zero force length");
      if (!(beta > 0))
        throw InputError("Interactions/morse/Scaling factor = "
                         + std::to_string(beta) + ": must be positive");
      this->check_cutoff_above(r0, "morse", "Zero force length");
    }

    template <int dim>
    double
    MorsePotential<dim>::phi(const double r) const
    {
      return MorseLaw{D_e, beta, r0}.phi(r);
    }

    template <int dim>
    double
    MorsePotential<dim>::dphi(const double r) const
    {
      return MorseLaw{D_e, beta, r0}.dphi(r);
    }

    template <int dim>
    void
    LennardJonesPotential<dim>::declare_parameters(ParameterHandler &prm)
    {
      SurfacePairPotential<dim>::declare_common_parameters(prm);
      prm.declare_entry("Well depth",
                        "0",
                        Patterns::Double(),
                        "epsilon, energy per area squared.");
      prm.declare_entry("Length",
                        "0",
                        Patterns::Double(),
                        "sigma: phi(sigma) = 0; the minimum is at "
                        "2^(1/6) sigma.");
    }

    template <int dim>
    LennardJonesPotential<dim>::LennardJonesPotential(
      ParameterHandler               &prm,
      const std::vector<std::string> &solid_names)
    {
      this->parse_common_parameters(prm, "lennard-jones", solid_names);
      epsilon = prm.get_double("Well depth");
      sigma   = prm.get_double("Length");
      this->check_non_negative(epsilon, "lennard-jones", "Well depth");
      if (!(sigma > 0))
        throw InputError("Interactions/lennard-jones/Length = "
                         + std::to_string(sigma) + ": must be positive");
      this->check_cutoff_above(sigma, "lennard-jones", "Length");
    }

    template <int dim>
    double
    LennardJonesPotential<dim>::phi(const double r) const
    {
      return LennardJonesLaw{epsilon, sigma}.phi(r);
    }

    template <int dim>
    double
    LennardJonesPotential<dim>::dphi(const double r) const
    {
      return LennardJonesLaw{epsilon, sigma}.dphi(r);
    }

    template <int dim>
    void
    SpringPotential<dim>::declare_parameters(ParameterHandler &prm)
    {
      SurfacePairPotential<dim>::declare_common_parameters(prm);
      prm.declare_entry("Stiffness",
                        "0",
                        Patterns::Double(),
                        "k, energy per area squared per length squared.");
      prm.declare_entry("Rest length",
                        "0",
                        Patterns::Double(),
                        "lambda: the distance of zero force.");
    }

    template <int dim>
    SpringPotential<dim>::SpringPotential(
      ParameterHandler               &prm,
      const std::vector<std::string> &solid_names)
    {
      this->parse_common_parameters(prm, "spring", solid_names);
      stiffness   = prm.get_double("Stiffness");
      rest_length = prm.get_double("Rest length");
      this->check_non_negative(stiffness, "spring", "Stiffness");
      this->check_non_negative(rest_length, "spring", "Rest length");
      this->check_cutoff_above(rest_length, "spring", "Rest length");
    }

    template <int dim>
    double
    SpringPotential<dim>::phi(const double r) const
    {
      return SpringLaw{stiffness, rest_length}.phi(r);
    }

    template <int dim>
    double
    SpringPotential<dim>::dphi(const double r) const
    {
      return SpringLaw{stiffness, rest_length}.dphi(r);
    }

    template class SurfacePairPotential<2>;
    template class SurfacePairPotential<3>;
    template class MorsePotential<2>;
    template class MorsePotential<3>;
    template class LennardJonesPotential<2>;
    template class LennardJonesPotential<3>;
    template class SpringPotential<2>;
    template class SpringPotential<3>;

    IFEM_REGISTER_FORCE_TERM("morse",
                             "Morse potential between solid surfaces (Eq. 20)",
                             MorsePotential)
    IFEM_REGISTER_FORCE_TERM("lennard-jones",
                             "Lennard-Jones potential between solid surfaces",
                             LennardJonesPotential)
    IFEM_REGISTER_FORCE_TERM("spring",
                             "linear spring k (r - lambda)^2 / 2 between solid "
                             "surfaces",
                             SpringPotential)
  } // namespace physics
} // namespace ifem
