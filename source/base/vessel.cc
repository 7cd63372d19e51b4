// The vessel scenes' meshes: a channel with a smooth contraction (2d), a
// round capillary with a throat (3d) and a crescent (the sickle cell), each
// with the chart that keeps refinement on its shape.

#include <ifem/base/exceptions.h>
#include <ifem/base/vessel.h>

#include <deal.II/base/derivative_form.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/manifold_lib.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ifem
{
  namespace
  {
    /** (x, y) -> (x, y width_at(x) / W): the straight channel onto the
        contraction. */
    class ContractionChart : public ChartManifold<2>
    {
    public:
      explicit ContractionChart(const ContractionShape &shape)
          : shape(shape)
      {}

      std::unique_ptr<Manifold<2>>
      clone() const override
      {
        return std::make_unique<ContractionChart>(shape);
      }

      Point<2>
      pull_back(const Point<2> &x) const override
      {
        return Point<2>(x[0], x[1] * shape.width / shape.width_at(x[0]));
      }

      Point<2>
      push_forward(const Point<2> &a) const override
      {
        return Point<2>(a[0], a[1] * shape.width_at(a[0]) / shape.width);
      }

    private:
      const ContractionShape shape;
    };

    /** (theta, r) -> O + r (sin theta, cos theta): the crescent's polar
        chart about O, theta from the +y axis. */
    class CrescentChart : public ChartManifold<2>
    {
    public:
      explicit CrescentChart(const Point<2> &origin)
          : origin(origin)
      {}

      std::unique_ptr<Manifold<2>>
      clone() const override
      {
        return std::make_unique<CrescentChart>(origin);
      }

      Point<2>
      pull_back(const Point<2> &x) const override
      {
        const Tensor<1, 2> d = x - origin;
        return Point<2>(std::atan2(d[0], d[1]), d.norm());
      }

      Point<2>
      push_forward(const Point<2> &a) const override
      {
        return origin + a[1] * Point<2>(std::sin(a[0]), std::cos(a[0]));
      }

    private:
      const Point<2> origin;
    };

    /** (x, r, theta) -> (x, r s(x) cos theta, r s(x) sin theta), s =
        width_at(x) / W: the straight tube onto the capillary. */
    class CapillaryChart : public ChartManifold<3>
    {
    public:
      explicit CapillaryChart(const ContractionShape &shape)
          : ChartManifold<3>(Tensor<1, 3>({0., 0., 2 * numbers::PI}))
          , shape(shape)
      {}

      std::unique_ptr<Manifold<3>>
      clone() const override
      {
        return std::make_unique<CapillaryChart>(shape);
      }

      Point<3>
      pull_back(const Point<3> &x) const override
      {
        const double r = std::hypot(x[1], x[2]);
        return Point<3>(x[0], r / scale(x[0]), std::atan2(x[2], x[1]));
      }

      Point<3>
      push_forward(const Point<3> &c) const override
      {
        const double r = c[1] * scale(c[0]);
        return Point<3>(c[0], r * std::cos(c[2]), r * std::sin(c[2]));
      }

      DerivativeForm<1, 3, 3>
      push_forward_gradient(const Point<3> &c) const override
      {
        const double s = scale(c[0]), h = 1e-6 * shape.length;
        const double ds = (scale(c[0] + h) - scale(c[0] - h)) / (2 * h);
        const double cs = std::cos(c[2]), sn = std::sin(c[2]);
        DerivativeForm<1, 3, 3> J;
        J[0][0] = 1;
        J[1][0] = c[1] * ds * cs;
        J[2][0] = c[1] * ds * sn;
        J[1][1] = s * cs;
        J[2][1] = s * sn;
        J[1][2] = -c[1] * s * sn;
        J[2][2] = c[1] * s * cs;
        return J;
      }

    private:
      double
      scale(const double x) const
      {
        return shape.width_at(x) / shape.width;
      }

      const ContractionShape shape;
    };

    /** The numbers of the ','-separated @p text. */
    std::vector<double>
    numbers_of(const std::string &text)
    {
      return Utilities::string_to_double(
        Utilities::split_string_list(text, ','));
    }

    /** A positive integer, refused otherwise. */
    unsigned int
    count_of(const double x)
    {
      if (!(x >= 1) || x != std::floor(x) || x > 1e6)
        throw std::invalid_argument("not a positive integer");
      return static_cast<unsigned int>(x);
    }
  } // namespace

  double
  ContractionShape::width_at(const double x) const
  {
    const double narrowing = width - throat_width;
    double       s         = 0; // 0: the full width, 1: the throat
    if (x >= throat_start && x <= throat_end)
      s = 1;
    else if (taper > 0 && x > throat_start - taper && x < throat_start)
      s = (x - (throat_start - taper)) / taper;
    else if (taper > 0 && x > throat_end && x < throat_end + taper)
      s = (throat_end + taper - x) / taper;
    return width - narrowing * (1 - std::cos(numbers::PI * s)) / 2;
  }

  double
  ContractionShape::area() const
  {
    // each taper's mean width is (W + w) / 2 (the cosine blend is odd
    // about its middle)
    return width * length
           - (width - throat_width) * (throat_end - throat_start + taper);
  }

  void
  contraction(Triangulation<2>       &tria,
              const ContractionShape &shape,
              const unsigned int      nx,
              const unsigned int      ny)
  {
    GridGenerator::subdivided_hyper_rectangle(tria,
                                              {nx, ny},
                                              Point<2>(0, -shape.width / 2),
                                              Point<2>(shape.length,
                                                       shape.width / 2),
                                              /*colorize=*/true);
    const ContractionChart chart(shape);
    GridTools::transform([&chart](
                           const Point<2> &a) { return chart.push_forward(a); },
                         tria);
    tria.set_all_manifold_ids(0);
    tria.set_manifold(0, chart);
  }

  void
  crescent(Triangulation<2> &tria, const CrescentShape &shape)
  {
    const double       arc = 2 * shape.half_angle * shape.radius;
    const unsigned int n
      = std::max(1, static_cast<int>(std::round(arc / shape.thickness)));
    GridGenerator::subdivided_hyper_rectangle(
      tria,
      {n, 1},
      Point<2>(-shape.half_angle, shape.radius - shape.thickness / 2),
      Point<2>(shape.half_angle, shape.radius + shape.thickness / 2));
    const CrescentChart chart(
      Point<2>(shape.centre[0], shape.centre[1] - shape.radius));
    GridTools::transform([&chart](
                           const Point<2> &a) { return chart.push_forward(a); },
                         tria);
    tria.set_all_manifold_ids(0);
    tria.set_manifold(0, chart);
  }


  namespace
  {
    /** The shape and the subdivisions of contraction (@p dim 2) or
        capillary (@p dim 3) from their `Grid arguments`. */
    std::pair<ContractionShape, std::vector<unsigned int>>
    contraction_from_arguments(const std::string &arguments,
                               const unsigned int dim)
    {
      const std::string name = dim == 2 ? "contraction" : "capillary";
      const std::string usage
        = dim == 2 ? "'L, W : w : throat start, throat end, "
                     "taper : nx, ny' (e.g. 60, 12 : 3 : 28, 32, "
                     "6 : 30, 6)"
                   : "'L, W : w : throat start, throat end, "
                     "taper : nx' (e.g. 40, 8 : 4.7 : 16, 26, 3 : "
                     "10)";
      const auto       parts = Utilities::split_string_list(arguments, ':');
      ContractionShape shape;
      std::vector<unsigned int> n = dim == 2 ? std::vector<unsigned int>{30, 6}
                                             : std::vector<unsigned int>{10};
      try
        {
          if (parts.size() > 4)
            throw std::invalid_argument("more than four parts");
          if (parts.size() > 0)
            {
              const auto a = numbers_of(parts[0]);
              if (a.size() != 2)
                throw std::invalid_argument("L, W");
              shape.length = a[0];
              shape.width  = a[1];
            }
          if (parts.size() > 1)
            shape.throat_width = Utilities::string_to_double(parts[1]);
          if (parts.size() > 2)
            {
              const auto a = numbers_of(parts[2]);
              if (a.size() != 3)
                throw std::invalid_argument("start, end, taper");
              shape.throat_start = a[0];
              shape.throat_end   = a[1];
              shape.taper        = a[2];
            }
          if (parts.size() > 3)
            {
              const auto a = numbers_of(parts[3]);
              if (a.size() != n.size())
                throw std::invalid_argument("subdivisions");
              for (unsigned int d = 0; d < n.size(); ++d)
                n[d] = count_of(a[d]);
            }
        }
      catch (const std::exception &)
        {
          throw InputError("Mesh/Grid arguments = '" + arguments + "': " + name
                           + " takes " + usage);
        }
      const auto &s = shape;
      if (!(s.width > 0 && s.throat_width > 0 && s.throat_width < s.width
            && s.taper >= 0 && s.throat_start - s.taper >= 0
            && s.throat_start <= s.throat_end
            && s.throat_end + s.taper <= s.length))
        throw InputError("Mesh/Grid arguments = '" + arguments + "': " + name
                         + " needs 0 < w < W and 0 <= throat start - taper, "
                           "throat start <= throat end, throat end + taper <= "
                           "L");
      return {shape, n};
    }
  } // namespace

  void
  capillary(Triangulation<3>       &tria,
            const ContractionShape &shape,
            const unsigned int      nx)
  {
    GridGenerator::subdivided_cylinder(tria,
                                       nx,
                                       shape.width / 2,
                                       shape.length / 2);
    tria.reset_all_manifolds();
    const CapillaryChart chart(shape);
    GridTools::transform(
      [&](const Point<3> &p) {
        const double s = shape.width_at(p[0] + shape.length / 2) / shape.width;
        return Point<3>(p[0] + shape.length / 2, s * p[1], s * p[2]);
      },
      tria);
    // cylinder ids: 0 the hull, 1 x = -L/2, 2 x = +L/2
    tria.set_all_manifold_ids(1);
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const auto id = face->boundary_id();
            face->set_boundary_id(id == 1 ? 0 : id == 2 ? 1 : 2);
            if (id == 0)
              face->set_all_manifold_ids(0);
          }
    tria.set_manifold(0, chart);
    TransfiniteInterpolationManifold<3> cells;
    cells.initialize(tria);
    tria.set_manifold(1, cells);
  }

  void
  capillary_from_arguments(Triangulation<3> &tria, const std::string &arguments)
  {
    const auto [shape, n] = contraction_from_arguments(arguments, 3);
    capillary(tria, shape, n[0]);
  }

  void
  vessel_mesh_from_arguments(Triangulation<2>  &tria,
                             const std::string &name,
                             const std::string &arguments)
  {
    const auto parts = Utilities::split_string_list(arguments, ':');
    if (name == "contraction")
      {
        const auto [shape, n] = contraction_from_arguments(arguments, 2);
        contraction(tria, shape, n[0], n[1]);
      }
    else if (name == "crescent")
      {
        CrescentShape shape;
        try
          {
            if (parts.size() > 3)
              throw std::invalid_argument("more than three parts");
            if (parts.size() > 0 && !parts[0].empty())
              {
                const auto c = numbers_of(parts[0]);
                if (c.size() != 2)
                  throw std::invalid_argument("centre");
                shape.centre = Point<2>(c[0], c[1]);
              }
            if (parts.size() > 1)
              {
                const auto a = numbers_of(parts[1]);
                if (a.size() != 2)
                  throw std::invalid_argument("R, t");
                shape.radius    = a[0];
                shape.thickness = a[1];
              }
            if (parts.size() > 2)
              shape.half_angle = Utilities::string_to_double(parts[2]);
          }
        catch (const std::exception &)
          {
            throw InputError("Mesh/Grid arguments = '" + arguments
                             + "': crescent takes 'centre : R, t : theta_0' "
                               "(e.g. 0, 0 : 4, 1.5 : 1.1357)");
          }
        if (!(shape.thickness > 0 && shape.thickness < 2 * shape.radius
              && shape.half_angle > 0 && shape.half_angle < numbers::PI))
          throw InputError("Mesh/Grid arguments = '" + arguments
                           + "': crescent needs 0 < t < 2 R and 0 < "
                             "theta_0 < pi");
        crescent(tria, shape);
      }
    else
      throw InputError("Mesh/Grid generator = " + name
                       + ": not a vessel mesh (contraction, crescent)");
  }
} // namespace ifem
