// The `electrode_box` grid generator (electrode_box.h).
#include <ifem/base/exceptions.h>

#include <deal.II/base/point.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/grid_generator.h>

#include "electrode_box.h"

#include <stdexcept>

namespace ifem
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    Point<dim>
    read_point(const std::string &text)
    {
      const std::vector<double> x
        = Utilities::string_to_double(Utilities::split_string_list(text, ','));
      if (x.size() != dim)
        throw std::invalid_argument("'" + text + "' is not "
                                    + std::to_string(dim) + " numbers");
      Point<dim> p;
      for (unsigned int d = 0; d < dim; ++d)
        p[d] = x[d];
      return p;
    }

    template <int dim>
    struct Patch
    {
      types::boundary_id id;
      Point<dim>         lower, upper, centre;
      double             radius = -1;

      bool
      contains(const Point<dim> &x, const double tolerance) const
      {
        for (unsigned int d = 0; d < dim; ++d)
          if (x[d] < lower[d] - tolerance || x[d] > upper[d] + tolerance)
            return false;
        return radius < 0 || x.distance(centre) <= radius + tolerance;
      }
    };

    template <int dim>
    Patch<dim>
    read_patch(const std::string &text)
    {
      const auto parts = Utilities::split_string_list(text, ':');
      if (parts.size() != 3 && parts.size() != 5)
        throw std::invalid_argument(
          "a patch is 'id : lower : upper [: centre : radius]'");
      Patch<dim> patch;
      const int  id = Utilities::string_to_int(parts[0]);
      if (id < 2 * dim || id > 254)
        throw std::invalid_argument(
          "the id " + parts[0] + " is not in " + std::to_string(2 * dim)
          + " ... 254 (0 ... " + std::to_string(2 * dim - 1)
          + " are the box's sides)");
      patch.id    = static_cast<types::boundary_id>(id);
      patch.lower = read_point<dim>(parts[1]);
      patch.upper = read_point<dim>(parts[2]);
      if (parts.size() == 5)
        {
          patch.centre = read_point<dim>(parts[3]);
          patch.radius = Utilities::string_to_double(parts[4]);
          if (!(patch.radius > 0))
            throw std::invalid_argument("the radius must be positive");
        }
      return patch;
    }
  } // namespace

  template <int dim>
  void
  electrode_box_from_arguments(Triangulation<dim> &tria,
                               const std::string  &arguments)
  {
    const auto items = Utilities::split_string_list(arguments, ';');
    const auto fail  = [](const std::string &part, const std::string &why) {
      return InputError("Mesh/Grid arguments: electrode_box: '" + part
                        + "': " + why);
    };
    if (items.empty())
      throw fail(arguments, "expected 'lower : upper : subdivisions'");

    Point<dim>                lower, upper;
    std::vector<unsigned int> subdivisions(dim);
    try
      {
        const auto box = Utilities::split_string_list(items[0], ':');
        if (box.size() != 3)
          throw std::invalid_argument(
            "expected 'lower : upper : subdivisions'");
        lower                       = read_point<dim>(box[0]);
        upper                       = read_point<dim>(box[1]);
        const Point<dim> n_expected = read_point<dim>(box[2]);
        for (unsigned int d = 0; d < dim; ++d)
          {
            if (!(upper[d] > lower[d]))
              throw std::invalid_argument("upper corner not above lower");
            if (n_expected[d] < 1 || n_expected[d] != std::round(n_expected[d]))
              throw std::invalid_argument("a subdivision is not an integer "
                                          ">= 1");
            subdivisions[d] = static_cast<unsigned int>(n_expected[d]);
          }
      }
    catch (const std::exception &e)
      {
        throw fail(items[0], e.what());
      }

    std::vector<Patch<dim>> patches;
    for (unsigned int i = 1; i < items.size(); ++i)
      try
        {
          patches.push_back(read_patch<dim>(items[i]));
        }
      catch (const std::exception &e)
        {
          throw fail(items[i], e.what());
        }

    GridGenerator::subdivided_hyper_rectangle(tria,
                                              subdivisions,
                                              lower,
                                              upper,
                                              true);

    const double tolerance = 1e-10 * lower.distance(upper);
    for (unsigned int i = 0; i < patches.size(); ++i)
      {
        unsigned int n_faces = 0;
        for (const auto &cell : tria.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary()
                && patches[i].contains(face->center(), tolerance))
              {
                face->set_boundary_id(patches[i].id);
                ++n_faces;
              }
        if (n_faces == 0)
          throw fail(items[i + 1], "holds no boundary face centre of the box");
      }
  }

  template void
  electrode_box_from_arguments(Triangulation<2> &, const std::string &);
  template void
  electrode_box_from_arguments(Triangulation<3> &, const std::string &);
} // namespace ifem
