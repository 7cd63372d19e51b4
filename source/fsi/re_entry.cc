// Pseudo-periodic re-entry of a solid through the opposite boundary
// (ReEntry), and the driver's step that applies it.

#include <ifem/base/exceptions.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/re_entry.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    void
    ReEntryParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Boundary id",
                        "-1",
                        Patterns::Integer(-1),
                        "The fluid boundary through which the solid leaves "
                        "and, translated to the opposite boundary, "
                        "re-enters (a face x_d = const of the fluid's "
                        "bounding box); -1: no re-entry.");
      prm.declare_entry("Position",
                        "mirrored",
                        Patterns::Selection("mirrored|random"),
                        "mirrored: the same transverse coordinates; random: "
                        "uniform over the transverse extent in which the "
                        "solid fits, redrawn while it would meet another "
                        "solid.");
      prm.declare_entry("Seed",
                        "0",
                        Patterns::Integer(0),
                        "The seed of the random positions (std::mt19937_64).");
      prm.declare_entry("Clearance",
                        "0",
                        Patterns::Double(0.),
                        "The gap the solid's bounding box keeps to the other "
                        "solids' when it re-enters.");
      prm.declare_entry("Margin",
                        "0",
                        Patterns::Double(0.),
                        "Along a direction that is not periodic: the solid "
                        "re-enters when it comes within Margin of the "
                        "boundary, and is placed Margin from the opposite "
                        "one (it must exceed a node's motion in one step).");
    }



    void
    ReEntryParameters::parse_parameters(ParameterHandler &prm)
    {
      const std::string path = "Re-entry/";
      boundary_id            = prm.get_integer("Boundary id");
      random                 = prm.get("Position") == "random";
      seed                   = prm.get_integer("Seed");
      clearance              = prm.get_double("Clearance");
      margin                 = prm.get_double("Margin");
      if (!active())
        {
          if (random || seed != 0 || clearance != 0 || margin != 0)
            throw InputError(path
                             + "Position, Seed, Clearance and Margin need a "
                               "Boundary id");
        }
      else if (!random && seed != 0)
        throw InputError(path + "Seed: not used by Position = mirrored");
    }



    template <int dim>
    ReEntry<dim>::ReEntry(const ReEntryParameters  &parameters,
                          const std::string        &solid,
                          const Triangulation<dim> &tria,
                          const PeriodicBox<dim>   &periodic_box)
        : parameters(parameters)
        , solid(solid)
        , box(periodic_box)
        , rng(parameters.seed)
    {
      if (!box.any())
        {
          const auto bounds = GridTools::compute_bounding_box(tria);
          box.lower         = bounds.get_boundary_points().first;
          box.upper         = bounds.get_boundary_points().second;
        }
      // the box faces that every face of the boundary lies on
      std::vector<unsigned int> on_face(2 * dim, 1);
      unsigned int              n_faces = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto f : cell->face_indices())
            if (cell->at_boundary(f)
                && cell->face(f)->boundary_id()
                     == static_cast<types::boundary_id>(parameters.boundary_id))
              {
                ++n_faces;
                const Point<dim> c = cell->face(f)->center();
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    const double tol = 1e-10 * box.period(d);
                    if (std::abs(c[d] - box.lower[d]) > tol)
                      on_face[2 * d] = 0;
                    if (std::abs(c[d] - box.upper[d]) > tol)
                      on_face[2 * d + 1] = 0;
                  }
              }
      const MPI_Comm comm = tria.get_communicator();
      n_faces             = Utilities::MPI::sum(n_faces, comm);
      MPI_Allreduce(MPI_IN_PLACE,
                    on_face.data(),
                    on_face.size(),
                    MPI_UNSIGNED,
                    MPI_MIN,
                    comm);
      unsigned int found = 2 * dim;
      for (unsigned int k = 0; k < 2 * dim && n_faces > 0; ++k)
        if (on_face[k])
          found = k;
      if (found == 2 * dim)
        throw InputError(solid + "/Re-entry/Boundary id: "
                         + std::to_string(parameters.boundary_id)
                         + (n_faces == 0 ? " is not a boundary id of the "
                                           "fluid mesh"
                                         : " is not a face x_d = const of "
                                           "the fluid's bounding box"));
      direction = found / 2;
      upper     = found % 2 == 1;
    }



    template <int dim>
    bool
    ReEntry<dim>::overlaps(const BoundingBox<dim>              &b,
                           const std::vector<BoundingBox<dim>> &others) const
    {
      const auto                  bb = b.get_boundary_points();
      const double                c  = parameters.clearance;
      std::vector<Tensor<1, dim>> translations(1);
      for (const auto &t : box.image_shifts())
        translations.push_back(t);
      for (const auto &o : others)
        {
          // the other box in the period of b, then its neighbouring images
          const Tensor<1, dim> to_b
            = box.wrap_shift(o.center()) - box.wrap_shift(b.center());
          const auto ob = o.get_boundary_points();
          for (const auto &t : translations)
            {
              bool meet = true;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const double lo = ob.first[d] + to_b[d] + t[d];
                  const double hi = ob.second[d] + to_b[d] + t[d];
                  meet = meet && lo < bb.second[d] + c && bb.first[d] - c < hi;
                }
              if (meet)
                return true;
            }
        }
      return false;
    }



    template <int dim>
    Tensor<1, dim>
    ReEntry<dim>::translation(const std::vector<Point<dim>>       &x,
                              const std::vector<BoundingBox<dim>> &others)
    {
      const BoundingBox<dim> b(x);
      const Point<dim>       lo = b.get_boundary_points().first;
      const Point<dim>       hi = b.get_boundary_points().second;
      const unsigned int     d  = direction;
      const double           m  = parameters.margin;
      Tensor<1, dim>         t;
      if (box.periodic[d])
        {
          // the centre has crossed the boundary: one period back
          const double c = 0.5 * (lo[d] + hi[d]);
          if (upper && c > box.upper[d])
            t[d] = -box.period(d);
          else if (!upper && c < box.lower[d])
            t[d] = box.period(d);
        }
      else if (upper && hi[d] > box.upper[d] - m)
        t[d] = box.lower[d] + m - lo[d];
      else if (!upper && lo[d] < box.lower[d] + m)
        t[d] = box.upper[d] - m - hi[d];
      if (t[d] == 0.)
        return t;

      const auto moved = [&](const Tensor<1, dim> &s) {
        return BoundingBox<dim>(std::make_pair(lo + s, hi + s));
      };
      if (!parameters.random)
        {
          if (overlaps(moved(t), others))
            return Tensor<1, dim>(); // waits until the place is free
          ++count;
          return t;
        }
      // uniform over the transverse range of the centre where the solid
      // fits (a periodic direction: the whole period)
      std::uniform_real_distribution<double> uniform(0., 1.);
      for (unsigned int draw = 0; draw < 1000; ++draw)
        {
          for (unsigned int k = 0; k < dim; ++k)
            if (k != d)
              {
                const double half = 0.5 * (hi[k] - lo[k]);
                const double a
                  = box.periodic[k] ? box.lower[k] : box.lower[k] + m + half;
                const double e
                  = box.periodic[k] ? box.upper[k] : box.upper[k] - m - half;
                const double target = a + (e - a) * uniform(rng);
                t[k] = e > a ? target - 0.5 * (lo[k] + hi[k]) : 0.;
              }
          if (!overlaps(moved(t), others))
            {
              ++count;
              return t;
            }
        }
      throw SolverFailure("solid '" + solid
                          + "' finds no place to re-enter that is clear of "
                            "the other solids in 1000 random draws");
    }



    template <int dim>
    void
    ReEntry<dim>::save(std::ostream &out) const
    {
      out << count << " " << rng << "\n";
    }



    template <int dim>
    void
    ReEntry<dim>::load(std::istream &in)
    {
      if (!(in >> count >> rng))
        throw InputError("Output/Restart: the re-entry state of solid '" + solid
                         + "' is incomplete");
    }



    template <int dim>
    void
    FSIProblem<dim>::re_enter_solids()
    {
      bool moved = false;
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          SolidData &s = *solids[i];
          if (!s.re_entry)
            continue;
          std::vector<BoundingBox<dim>> others;
          for (unsigned int j = 0; j < solids.size(); ++j)
            if (j != i)
              others.emplace_back(solids[j]->solid->current_positions());
          const Tensor<1, dim> t
            = s.re_entry->translation(s.solid->current_positions(), others);
          if (t.norm_square() == 0.)
            continue;
          // d^{n+1} and d^n (the BDF2 position rule of the implicit scheme)
          Vector<double> u = s.solid->displacement();
          for (const auto &dofs : s.node_dofs())
            for (unsigned int d = 0; d < dim; ++d)
              {
                u[dofs[d]] += t[d];
                s.u_old[dofs[d]] += t[d];
              }
          s.solid->set_displacement(u);
          moved = true;
          pcout << "fsi: solid '" << s.name
                << "' re-enters at t = " << ns->time() << ", translated by "
                << t << std::endl;
        }
      if (moved)
        locate_solids();
    }



    template class ReEntry<2>;
    template class ReEntry<3>;
    template void
    FSIProblem<2>::re_enter_solids();
    template void
    FSIProblem<3>::re_enter_solids();
  } // namespace fsi
} // namespace ifem
