// Copies of one solid: the entries of `NAME/Copies` and the placements
// (a list, checked; or a random packing).

#include <ifem/base/exceptions.h>
#include <ifem/fsi/copies.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/rtree.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <set>
#include <sstream>

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      template <int dim>
      Point<dim>
      parse_point(const std::string &text, const std::string &entry)
      {
        const auto items = Utilities::split_string_list(text, ',');
        if (items.size() != dim)
          throw InputError(entry + ": '" + text + "' is not a point with "
                           + std::to_string(dim) + " coordinates");
        Point<dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          {
            try
              {
                p[d] = Utilities::string_to_double(items[d]);
              }
            catch (...)
              {
                throw InputError(entry + ": '" + items[d]
                                 + "' is not a number");
              }
          }
        return p;
      }

      template <int dim>
      std::string
      point_text(const Point<dim> &p)
      {
        std::ostringstream os;
        os << "(" << p[0];
        for (unsigned int d = 1; d < dim; ++d)
          os << ", " << p[d];
        os << ")";
        return os.str();
      }

      /** Whether points lie in a mesh (Q1 cells), by a tree of cell boxes. */
      template <int dim>
      class Region
      {
      public:
        explicit Region(const Triangulation<dim> &tria)
            : cells(active_cells(tria))
            , boxes(bounding_boxes(cells))
            , tree(pack_rtree_of_indices(boxes))
        {}

        // the tree refers to #boxes
        Region(const Region &) = delete;
        Region &
        operator=(const Region &)
          = delete;

        bool
        inside(const Point<dim> &p) const
        {
          namespace bgi = boost::geometry::index;
          std::vector<unsigned int> found;
          tree.query(bgi::intersects(BoundingBox<dim>({p, p})),
                     std::back_inserter(found));
          for (const unsigned int c : found)
            {
              try
                {
                  const Point<dim> xi
                    = mapping.transform_real_to_unit_cell(cells[c], p);
                  if (GeometryInfo<dim>::is_inside_unit_cell(xi, 1e-10))
                    return true;
                }
              catch (...)
                {
                  // the point is far outside this cell
                }
            }
          return false;
        }

      private:
        using Cell = typename Triangulation<dim>::active_cell_iterator;

        static std::vector<Cell>
        active_cells(const Triangulation<dim> &tria)
        {
          std::vector<Cell> c;
          for (const auto &cell : tria.active_cell_iterators())
            c.push_back(cell);
          return c;
        }

        static std::vector<BoundingBox<dim>>
        bounding_boxes(const std::vector<Cell> &cells)
        {
          std::vector<BoundingBox<dim>> b;
          for (const auto &cell : cells)
            b.push_back(cell->bounding_box());
          return b;
        }

        MappingQ1<dim>                                            mapping;
        std::vector<Cell>                                         cells;
        std::vector<BoundingBox<dim>>                             boxes;
        decltype(pack_rtree_of_indices(
          std::declval<const std::vector<BoundingBox<dim>> &>())) tree;
      };

      /** What the placement needs of the copied mesh. */
      template <int dim>
      struct Shape
      {
        explicit Shape(const Triangulation<dim> &tria)
            : region(tria)
        {
          centroid = solid::mesh_centroid(tria);
          volume   = GridTools::volume(tria);
          std::set<unsigned int> on_boundary;
          for (const auto &cell : tria.active_cell_iterators())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                for (const unsigned int v : cell->face(f)->vertex_indices())
                  on_boundary.insert(cell->face(f)->vertex_index(v));
          for (const unsigned int v : on_boundary)
            {
              boundary.push_back(tria.get_vertices()[v]);
              radius = std::max(radius, boundary.back().distance(centroid));
            }
        }

        /** Whether the copies @p a and @p b overlap. */
        bool
        overlap(const solid::Placement<dim> &a,
                const solid::Placement<dim> &b) const
        {
          if (a.position.distance(b.position) >= 2. * radius)
            return false;
          const auto in_other = [this](const solid::Placement<dim> &x,
                                       const solid::Placement<dim> &y) {
            const Tensor<2, dim> Ry = y.rotation();
            for (const auto &v : boundary)
              {
                const Point<dim> p = x.map(centroid, v);
                if (region.inside(centroid + transpose(Ry) * (p - y.position)))
                  return true;
              }
            return false;
          };
          return in_other(a, b) || in_other(b, a);
        }

        /**
         * Whether the copies @p a and @p b overlap or their boundary
         * vertices come closer than @p margin.
         */
        bool
        too_close(const solid::Placement<dim> &a,
                  const solid::Placement<dim> &b,
                  const double                 margin) const
        {
          if (a.position.distance(b.position) >= 2. * radius + margin)
            return false;
          if (overlap(a, b))
            return true;
          std::vector<Point<dim>> on_b;
          for (const auto &v : boundary)
            on_b.push_back(b.map(centroid, v));
          for (const auto &v : boundary)
            {
              const Point<dim> p = a.map(centroid, v);
              for (const auto &q : on_b)
                if (p.distance(q) < margin)
                  return true;
            }
          return false;
        }

        Point<dim>              centroid;
        double                  volume = 0, radius = 0;
        std::vector<Point<dim>> boundary;
        Region<dim>             region;
      };

      /** A uniform number in [0, 1) from 53 bits (the same everywhere). */
      double
      uniform(std::mt19937_64 &rng)
      {
        return (rng() >> 11) * 0x1.0p-53;
      }
    } // namespace

    template <int dim>
    void
    CopiesParameters<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Copies");
      prm.declare_entry("Positions",
                        "",
                        Patterns::Anything(),
                        "Copies of this solid's mesh with their centroids "
                        "at these points ('x, y[, z]; x, y[, z]; ...'); each "
                        "copy is a solid NAME_k (k = 1, 2, ...). Empty: no "
                        "list.");
      prm.declare_entry("Angles",
                        "",
                        Patterns::Anything(),
                        "Per position, the rotation about the mesh's "
                        "centroid in radians (2d: one angle; 3d: 'ax, ay, "
                        "az', about x, then y, then z), ';'-separated. "
                        "Empty: none.");
      prm.declare_entry("Packing fraction",
                        "0",
                        Patterns::Double(0., 1.),
                        "Instead of Positions: copies drawn at random in "
                        "Packing box until they fill this volume (area) "
                        "fraction of it, without overlap (bounding circles "
                        "or spheres plus Packing margin) and inside the "
                        "fluid domain. 0: no packing.");
      prm.declare_entry("Packing box",
                        "",
                        Patterns::Anything(),
                        "'x0, y0[, z0] : x1, y1[, z1]', the region of the "
                        "packing; empty: the fluid domain's bounding box.");
      prm.declare_entry("Packing margin",
                        "0",
                        Patterns::Double(0.),
                        "The least gap between two packed copies: between "
                        "their bounding circles (spheres), or with Packing "
                        "overlap = shape between their boundary vertices.");
      prm.declare_entry("Packing overlap",
                        "bounding",
                        Patterns::Selection("bounding|shape"),
                        "Packing: when two copies are too close. bounding: "
                        "their bounding circles (spheres) plus Packing "
                        "margin meet; shape: a boundary vertex of one lies "
                        "in the other, or two boundary vertices come closer "
                        "than Packing margin (denser packings of elongated "
                        "shapes).");
      prm.declare_entry("Packing attempts",
                        "1000",
                        Patterns::Integer(1),
                        "Packing: draws per copy before the packing gives "
                        "up (random sequential placement slows down near "
                        "its jamming fraction).");
      prm.declare_entry("Random rotation",
                        "true",
                        Patterns::Bool(),
                        "Packing: draw each copy's angles uniformly in "
                        "[0, 2 pi).");
      prm.declare_entry("Seed",
                        "1",
                        Patterns::Integer(0),
                        "Packing: the seed of the random numbers "
                        "(std::mt19937_64), drawn alike on every rank.");
      prm.declare_entry("Statistics per cell",
                        "false",
                        Patterns::Bool(),
                        "Write the solid columns of every copy (NAME_k_x, "
                        "...); the group's aggregates are always written.");
      prm.declare_entry("Cluster distance",
                        "0",
                        Patterns::Double(0.),
                        "Two copies whose surfaces come closer than this "
                        "are in one cluster (column NAME_clusters); 0: the "
                        "smallest cell diameter of the mesh.");
      prm.leave_subsection();
    }

    template <int dim>
    void
    CopiesParameters<dim>::parse_parameters(ParameterHandler  &prm,
                                            const std::string &solid)
    {
      const std::string section = solid + "/Copies/";
      prm.enter_subsection("Copies");
      positions.clear();
      for (const auto &item :
           Utilities::split_string_list(prm.get("Positions"), ';'))
        if (!item.empty())
          positions.push_back(parse_point<dim>(item, section + "Positions"));
      angles.clear();
      const unsigned int n_angles = dim == 2 ? 1 : 3;
      for (const auto &item :
           Utilities::split_string_list(prm.get("Angles"), ';'))
        if (!item.empty())
          {
            const auto a = Utilities::split_string_list(item, ',');
            if (a.size() != n_angles)
              throw InputError(section + "Angles: '" + item + "' is not "
                               + std::to_string(n_angles) + " angle(s)");
            std::array<double, 3> angle = {{0., 0., 0.}};
            for (unsigned int i = 0; i < n_angles; ++i)
              angle[i] = Utilities::string_to_double(a[i]);
            angles.push_back(angle);
          }
      fraction = prm.get_double("Packing fraction");
      box.clear();
      const std::string box_text = Utilities::trim(prm.get("Packing box"));
      if (!box_text.empty())
        {
          const auto corners = Utilities::split_string_list(box_text, ':');
          if (corners.size() != 2)
            throw InputError(section + "Packing box: '" + box_text
                             + "' is not 'lower corner : upper corner'");
          for (const auto &c : corners)
            box.push_back(parse_point<dim>(c, section + "Packing box"));
          for (unsigned int d = 0; d < dim; ++d)
            if (!(box[0][d] < box[1][d]))
              throw InputError(section
                               + "Packing box: the lower corner "
                                 "must lie below the upper one");
        }
      margin          = prm.get_double("Packing margin");
      overlap         = prm.get("Packing overlap") == "shape" ? Overlap::shape
                                                              : Overlap::bounding;
      attempts        = prm.get_integer("Packing attempts");
      random_rotation = prm.get_bool("Random rotation");
      seed            = prm.get_integer("Seed");
      per_cell_statistics = prm.get_bool("Statistics per cell");
      cluster_distance    = prm.get_double("Cluster distance");
      prm.leave_subsection();

      if (!angles.empty() && angles.size() != positions.size())
        throw InputError(section + "Angles: " + std::to_string(angles.size())
                         + " angles for " + std::to_string(positions.size())
                         + " positions");
      if (!positions.empty() && fraction > 0)
        throw InputError(section
                         + "Packing fraction: either Positions or a "
                           "packing, not both");
      // entries a scene does not use are refused
      const CopiesParameters<dim> defaults;
      if (fraction == 0
          && (!box.empty() || margin != defaults.margin
              || overlap != defaults.overlap || attempts != defaults.attempts
              || random_rotation != defaults.random_rotation
              || seed != defaults.seed))
        throw InputError(section
                         + "Packing box, Packing margin, Packing "
                           "overlap, Packing attempts, Random rotation and "
                           "Seed need Packing fraction");
      if (!active() && (per_cell_statistics || cluster_distance != 0))
        throw InputError(section
                         + "Statistics per cell and Cluster distance "
                           "need Positions or Packing fraction");
    }

    template <int dim>
    std::vector<solid::Placement<dim>>
    place_copies(const CopiesParameters<dim> &params,
                 const Triangulation<dim>    &shape_mesh,
                 const Triangulation<dim>    &fluid,
                 const std::string           &solid)
    {
      const Shape<dim>  shape(shape_mesh);
      const Region<dim> domain(fluid);
      const auto        inside_domain = [&](const solid::Placement<dim> &p) {
        for (const auto &v : shape.boundary)
          if (!domain.inside(p.map(shape.centroid, v)))
            return false;
        return true;
      };
      std::vector<solid::Placement<dim>> placed;
      const auto                         copy_name = [&](const unsigned int k) {
        return "'" + solid + "_" + std::to_string(k + 1) + "'";
      };

      if (!params.positions.empty())
        {
          const std::string entry = solid + "/Copies/Positions";
          for (unsigned int k = 0; k < params.positions.size(); ++k)
            {
              solid::Placement<dim> p;
              p.position = params.positions[k];
              if (!params.angles.empty())
                p.angles = params.angles[k];
              if (!inside_domain(p))
                throw InputError(entry + ": the copy " + copy_name(k) + " at "
                                 + point_text(p.position)
                                 + " lies (partly) outside the fluid domain");
              for (unsigned int j = 0; j < k; ++j)
                if (shape.overlap(placed[j], p))
                  throw InputError(entry + ": the copies " + copy_name(j)
                                   + " and " + copy_name(k) + " overlap");
              placed.push_back(p);
            }
          return placed;
        }

      // the packing
      const std::string entry = solid + "/Copies/Packing fraction";
      Point<dim>        lo, hi;
      if (params.box.empty())
        {
          const auto b = GridTools::compute_bounding_box(fluid);
          lo           = b.get_boundary_points().first;
          hi           = b.get_boundary_points().second;
        }
      else
        {
          lo = params.box[0];
          hi = params.box[1];
        }
      double box_volume = 1;
      for (unsigned int d = 0; d < dim; ++d)
        box_volume *= hi[d] - lo[d];
      const unsigned int n = static_cast<unsigned int>(
        std::ceil(params.fraction * box_volume / shape.volume - 1e-9));
      const auto inside_box = [&](const solid::Placement<dim> &p) {
        for (const auto &v : shape.boundary)
          {
            const Point<dim> x = p.map(shape.centroid, v);
            for (unsigned int d = 0; d < dim; ++d)
              if (x[d] < lo[d] || x[d] > hi[d])
                return false;
          }
        return true;
      };
      const double min_distance = 2. * shape.radius + params.margin;
      const bool   by_shape
        = params.overlap == CopiesParameters<dim>::Overlap::shape;
      const unsigned int n_angles = dim == 2 ? 1 : 3;
      const std::size_t  max_attempts
        = std::size_t(params.attempts) * std::max(n, 1u);
      std::size_t     attempts = 0;
      std::mt19937_64 rng(params.seed);
      while (placed.size() < n && attempts < max_attempts)
        {
          ++attempts;
          solid::Placement<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            p.position[d] = lo[d] + (hi[d] - lo[d]) * uniform(rng);
          for (unsigned int i = 0; i < n_angles; ++i)
            {
              const double a = 2. * numbers::PI * uniform(rng);
              if (params.random_rotation)
                p.angles[i] = a;
            }
          bool free = true;
          for (const auto &q : placed)
            if (by_shape ? shape.too_close(q, p, params.margin)
                         : q.position.distance(p.position) < min_distance)
              {
                free = false;
                break;
              }
          if (free && inside_box(p) && inside_domain(p))
            placed.push_back(p);
        }
      if (placed.size() < n)
        throw InputError(
          entry + " = " + std::to_string(params.fraction) + ": placed "
          + std::to_string(placed.size()) + " of " + std::to_string(n)
          + " copies in " + std::to_string(attempts) + " attempts ("
          + (by_shape ? std::string("shapes")
                      : "bounding radius " + std::to_string(shape.radius))
          + " plus Packing margin); lower the fraction or the margin, or "
            "raise Packing attempts");
      return placed;
    }

    template struct CopiesParameters<2>;
    template struct CopiesParameters<3>;
    template std::vector<solid::Placement<2>>
    place_copies(const CopiesParameters<2> &,
                 const Triangulation<2> &,
                 const Triangulation<2> &,
                 const std::string &);
    template std::vector<solid::Placement<3>>
    place_copies(const CopiesParameters<3> &,
                 const Triangulation<3> &,
                 const Triangulation<3> &,
                 const std::string &);
  } // namespace fsi
} // namespace ifem
