#include <ifem/base/exceptions.h>
#include <ifem/base/periodic_box.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <limits>

namespace ifem
{
  template <int dim>
  PeriodicBox<dim>
  make_periodic_box(const Triangulation<dim>                       &tria,
                    const std::vector<std::array<unsigned int, 3>> &pairs,
                    const std::string                              &entry)
  {
    PeriodicBox<dim> box;
    const auto       bounds = GridTools::compute_bounding_box(tria);
    box.lower               = bounds.get_boundary_points().first;
    box.upper               = bounds.get_boundary_points().second;
    const MPI_Comm comm     = tria.get_communicator();
    for (const auto &[a, b, d] : pairs)
      {
        if (d >= dim)
          throw InputError(entry + ": periodic direction " + std::to_string(d)
                           + " in " + std::to_string(dim) + "d");
        // the farthest a face of a (or b) lies from the box face it must
        // be on, whichever of the two that is
        double off_a_low = 0, off_a_high = 0, off_b_low = 0, off_b_high = 0;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const auto f : cell->face_indices())
              if (cell->at_boundary(f))
                {
                  const auto   face = cell->face(f);
                  const double x    = face->center()[d];
                  if (face->boundary_id() == a)
                    {
                      off_a_low
                        = std::max(off_a_low, std::abs(x - box.lower[d]));
                      off_a_high
                        = std::max(off_a_high, std::abs(x - box.upper[d]));
                    }
                  else if (face->boundary_id() == b)
                    {
                      off_b_low
                        = std::max(off_b_low, std::abs(x - box.lower[d]));
                      off_b_high
                        = std::max(off_b_high, std::abs(x - box.upper[d]));
                    }
                }
        const double tolerance = 1e-10 * box.period(d);
        const double ab        = std::max(Utilities::MPI::max(off_a_low, comm),
                                   Utilities::MPI::max(off_b_high, comm));
        const double ba        = std::max(Utilities::MPI::max(off_b_low, comm),
                                   Utilities::MPI::max(off_a_high, comm));
        if (!(std::min(ab, ba) <= tolerance))
          throw InputError(entry + ": the periodic boundaries "
                           + std::to_string(a) + " and " + std::to_string(b)
                           + " are not the faces x_" + std::to_string(d)
                           + " = const of the fluid's bounding box");
        box.periodic[d] = true;
      }
    return box;
  }

  template PeriodicBox<2>
  make_periodic_box(const Triangulation<2> &,
                    const std::vector<std::array<unsigned int, 3>> &,
                    const std::string &);
  template PeriodicBox<3>
  make_periodic_box(const Triangulation<3> &,
                    const std::vector<std::array<unsigned int, 3>> &,
                    const std::string &);
} // namespace ifem
