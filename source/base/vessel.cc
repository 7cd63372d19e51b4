// The vessel scenes' meshes: a channel with a smooth contraction and a
// crescent (the sickle cell), each with the chart that keeps refinement on
// its shape.

#include <ifem/base/exceptions.h>
#include <ifem/base/vessel.h>

#include <deal.II/base/utilities.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold.h>

#include <cmath>
#include <memory>
#include <stdexcept>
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

  void
  vessel_mesh_from_arguments(Triangulation<2>  &tria,
                             const std::string &name,
                             const std::string &arguments)
  {
    const auto parts = Utilities::split_string_list(arguments, ':');
    if (name == "contraction")
      {
        ContractionShape shape;
        unsigned int     nx = 30, ny = 6;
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
                if (a.size() != 2)
                  throw std::invalid_argument("nx, ny");
                nx = count_of(a[0]);
                ny = count_of(a[1]);
              }
          }
        catch (const std::exception &)
          {
            throw InputError(
              "Mesh/Grid arguments = '" + arguments
              + "': contraction takes 'L, W : w : throat start, throat end, "
                "taper : nx, ny' (e.g. 60, 12 : 3 : 28, 32, 6 : 30, 6)");
          }
        const auto &s = shape;
        if (!(s.width > 0 && s.throat_width > 0 && s.throat_width < s.width
              && s.taper >= 0 && s.throat_start - s.taper >= 0
              && s.throat_start <= s.throat_end
              && s.throat_end + s.taper <= s.length))
          throw InputError("Mesh/Grid arguments = '" + arguments
                           + "': contraction needs 0 < w < W and 0 <= "
                             "throat start - taper, throat start <= throat "
                             "end, throat end + taper <= L");
        contraction(tria, shape, nx, ny);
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
