// Pseudo-periodic re-entry (`<solid>/Re-entry`) of passive discs in a
// uniform flow U (exact on the mesh, so a node's path is x^n = X + n dt U
// to round-off until the disc is translated; see passive_tracer.cc):
// (a) mirrored through a periodic boundary (x = 1 of a doubly periodic
//     box): once the centre of the disc's bounding box has crossed x = 1,
//     the disc is one period back, and every node is at X + n dt U - e_x;
// (b) mirrored through a boundary that is not periodic (Dirichlet U at
//     x = 0 and x = 1, periodic in y): when the box comes within `Margin`
//     of x = 1 it is placed `Margin` from x = 0, same y;
// (c) random, with a second, larger disc in the way at the entry: the new
//     y of the centre is the first of the draws U[0, 1) of
//     std::mt19937_64(Seed) whose box, grown by `Clearance`, meets no
//     periodic image of the other disc's box, computed here independently;
//     for several seeds, some of which need more than one draw; the disc
//     never overlaps the other one; the ranks hold the same positions;
// (d) the random state survives save() / load();
// (e) bad input: Seed with mirrored, a boundary id that is no face.
// 1 and 2 ranks.
#include <ifem/base/exceptions.h>
#include <ifem/base/periodic_box.h>
#include <ifem/base/statistics.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/re_entry.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>

#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  const double dt = 0.05;

  std::string
  disc(const std::string &name,
       const Point<2>    &centre,
       const double       r,
       const std::string &re_entry)
  {
    std::ostringstream t;
    t << "subsection " << name << "\n  subsection Mesh\n"
      << "    set Grid generator = hyper_ball\n    set Grid arguments = "
      << centre[0] << ", " << centre[1] << " : " << r << " : false\n"
      << "    set Global refinements = 2\n  end\n  subsection Solid\n"
      << "    set Material = neo-Hookean\n    set Shear modulus = 1e-12\n"
      << "    set Density = 1\n  end\n  subsection Re-entry\n"
      << re_entry << "  end\nend\n";
    return t.str();
  }

  std::string
  scene(const Tensor<1, 2> &U,
        const bool          periodic_x,
        const std::string  &solids,
        const std::string  &discs)
  {
    std::ostringstream t;
    t << "set Problem type = fsi\nset Dimension = 2\n"
      << "subsection Physical properties\n  set Density = 1\n"
      << "  set Viscosity = 0.01\nend\n"
      << "subsection Time stepping\n  set Scheme = bdf1\n  set Time step = "
      << dt << "\n  set End time = 1\nend\n"
      << "subsection Mesh\n  set Grid generator = hyper_cube\n"
      << "  set Grid arguments = 0 : 1 : true\n  set Global refinements = 4\n"
      << "end\nsubsection Boundary conditions\n"
      << "  subsection Boundary condition 0\n";
    if (periodic_x)
      t << "    set Boundary ids = 0\n    set Type = periodic\n"
        << "    set Periodic boundary id = 1\n"
        << "    set Periodic direction = 0\n";
    else
      t << "    set Boundary ids = 0, 1\n    set Type = dirichlet\n"
        << "    set Velocity = " << U[0] << "; " << U[1] << "\n";
    t << "  end\n  subsection Boundary condition 1\n"
      << "    set Boundary ids = 2\n    set Type = periodic\n"
      << "    set Periodic boundary id = 3\n"
      << "    set Periodic direction = 1\n  end\nend\n"
      << "subsection Initial condition\n  set Velocity = " << U[0] << "; "
      << U[1] << "\nend\n"
      << ifem_tests::box_solver_output_text("0.5, 0.5",
                                            "output-re-entry",
                                            solids)
      << discs;
    return t.str();
  }

  /** Runs @p n steps; the node positions of every solid at every step. */
  std::vector<std::vector<std::vector<Point<2>>>>
  run(const std::string &text, const unsigned int n)
  {
    ParameterHandler   prm;
    std::ostringstream sink;
    std::streambuf    *console = std::cout.rdbuf(sink.rdbuf());
    std::vector<std::vector<std::vector<Point<2>>>> x(n + 1);
    try
      {
        auto problem = ifem_tests::make_fsi_problem<2>(prm, text);
        problem->setup();
        for (unsigned int k = 0; k <= n; ++k)
          {
            if (k > 0)
              problem->do_time_step();
            for (unsigned int i = 0; i < problem->n_solids(); ++i)
              x[k].push_back(problem->get_solid(i).current_positions());
          }
      }
    catch (...)
      {
        std::cout.rdbuf(console);
        throw;
      }
    std::cout.rdbuf(console);
    return x;
  }

  std::vector<Point<2>>
  translated(const std::vector<Point<2>> &X, const Tensor<1, 2> &t)
  {
    std::vector<Point<2>> x = X;
    for (auto &p : x)
      p += t;
    return x;
  }

  double
  max_distance(const std::vector<Point<2>> &a, const std::vector<Point<2>> &b)
  {
    double e = 0;
    for (unsigned int k = 0; k < a.size(); ++k)
      e = std::max(e, a[k].distance(b[k]));
    return e;
  }

  /** Whether box @p a grown by @p c meets an image of @p b (unit box). */
  bool
  meet(const BoundingBox<2> &a, const BoundingBox<2> &b, const double c)
  {
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j)
        {
          const auto [alo, ahi] = a.get_boundary_points();
          const auto [blo, bhi] = b.get_boundary_points();
          const Tensor<1, 2> s({double(i), double(j)});
          bool               m = true;
          for (unsigned int d = 0; d < 2; ++d)
            m = m && blo[d] + s[d] < ahi[d] + c && alo[d] - c < bhi[d] + s[d];
          if (m)
            return true;
        }
    return false;
  }

  void
  mirrored_periodic()
  {
    const Tensor<1, 2> U({1., 0.5});
    const Point<2>     c(0.83, 0.5);
    const auto         x
      = run(scene(U, true, "a", disc("a", c, 0.1, "    set Boundary id = 1\n")),
            6);
    double error = 0;
    for (unsigned int n = 0; n <= 6; ++n)
      {
        // the centre passes x = 1 in step 4 (0.98 after 3 steps)
        Tensor<1, 2> t = n * dt * U;
        if (n >= 4)
          t[0] -= 1.;
        error = std::max(error, max_distance(x[n][0], translated(x[0][0], t)));
      }
    ifem_tests::check_close("(a) mirrored, periodic x: path", error, 0, 1e-11);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "(a) mirrored, periodic x: max path error " << error
                << std::endl;
    const BoundingBox<2> b(x[6][0]);
    ifem_tests::check("(a) inside the box again",
                      b.center()[0] > 0 && b.center()[0] < 1);
  }

  void
  mirrored_wall()
  {
    const Tensor<1, 2> U({1., 0.5});
    const double       margin = 0.06;
    const auto         x      = run(scene(U,
                             false,
                             "a",
                             disc("a",
                                  Point<2>(0.72, 0.5),
                                  0.1,
                                  "    set Boundary id = 1\n"
                                               "    set Margin = 0.06\n")),
                       6);
    // the rule, applied to the exact path
    Tensor<1, 2> shift;
    double       error = 0;
    unsigned int count = 0;
    for (unsigned int n = 0; n <= 6; ++n)
      {
        auto                 expected = translated(x[0][0], n * dt * U + shift);
        const BoundingBox<2> b(expected);
        if (b.get_boundary_points().second[0] > 1. - margin)
          {
            shift[0] += margin - b.get_boundary_points().first[0];
            expected = translated(x[0][0], n * dt * U + shift);
            ++count;
          }
        error = std::max(error, max_distance(x[n][0], expected));
      }
    ifem_tests::check("(b) re-entered once", count == 1);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "(b) mirrored at the margin: max path error " << error
                << std::endl;
    ifem_tests::check_close("(b) mirrored at the margin: path",
                            error,
                            0,
                            1e-11);
  }

  /** (c) for one seed; returns the number of draws it needed. */
  unsigned int
  random_entry(const unsigned int seed)
  {
    const Tensor<1, 2> U({1., 0.});
    const double       clearance = 0.1;
    const auto         x
      = run(scene(U,
                  true,
                  "a, b",
                  disc("a",
                       Point<2>(0.83, 0.5),
                       0.1,
                       "    set Boundary id = 1\n    set Position = random\n"
                       "    set Seed = "
                         + std::to_string(seed) + "\n    set Clearance = 0.1\n")
                    + disc("b", Point<2>(0.12, 0.5), 0.15, "")),
            5);
    // step 4: the draws of the test's own generator
    std::mt19937_64                        rng(seed);
    std::uniform_real_distribution<double> uniform(0., 1.);
    const auto                             a4 = translated(x[0][0], 4 * dt * U);
    const BoundingBox<2>                   b4(translated(x[0][1], 4 * dt * U));
    Tensor<1, 2>                           t;
    unsigned int                           draws = 0;
    for (; draws < 1000; ++draws)
      {
        const BoundingBox<2> a(a4);
        t[0] = -1.;
        t[1] = uniform(rng) - a.center()[1];
        if (!meet(BoundingBox<2>(translated(a4, t)), b4, clearance))
          break;
      }
    double error = 0;
    for (unsigned int n = 0; n <= 5; ++n)
      {
        const Tensor<1, 2> s = n * dt * U + (n >= 4 ? t : Tensor<1, 2>());
        error = std::max(error, max_distance(x[n][0], translated(x[0][0], s)));
        error
          = std::max(error,
                     max_distance(x[n][1], translated(x[0][1], n * dt * U)));
        if (n >= 4)
          ifem_tests::check(
            "(c) seed " + std::to_string(seed) + ": clear of the other disc",
            !meet(BoundingBox<2>(x[n][0]), BoundingBox<2>(x[n][1]), 0.));
      }
    ifem_tests::check_close("(c) seed " + std::to_string(seed)
                              + ": path with the drawn position",
                            error,
                            0,
                            1e-11);
    // every rank holds the same positions
    double sum = 0;
    for (const auto &p : x[5][0])
      sum += p[0] + 3. * p[1];
    ifem_tests::check("(c) seed " + std::to_string(seed)
                        + ": the same on all "
                          "ranks",
                      Utilities::MPI::max(sum, MPI_COMM_WORLD)
                        == Utilities::MPI::min(sum, MPI_COMM_WORLD));
    return draws + 1;
  }

  void
  save_and_load()
  {
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    GridGenerator::hyper_cube(tria, 0., 1., true);
    ifem::PeriodicBox<2> box;
    box.upper       = Point<2>(1, 1);
    box.periodic[0] = box.periodic[1] = true;
    ifem::fsi::ReEntryParameters p;
    p.boundary_id = 1;
    p.random      = true;
    p.seed        = 3;
    ifem::fsi::ReEntry<2>       r(p, "a", tria, box), s(p, "a", tria, box);
    const std::vector<Point<2>> x = {Point<2>(1.05, 0.4), Point<2>(1.1, 0.5)};
    r.translation(x, {});
    std::stringstream state;
    r.save(state);
    const auto t1 = r.translation(x, {}), t2 = r.translation(x, {});
    s.load(state);
    ifem_tests::check("(d) the random state survives save and load",
                      s.translation(x, {}) == t1 && s.translation(x, {}) == t2
                        && s.n_re_entries() == 3 && t1 != t2);
  }

  std::string
  error_of(const std::string &text)
  {
    try
      {
        run(text, 0);
      }
    catch (const ifem::InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  mirrored_periodic();
  mirrored_wall();
  unsigned int redrawn = 0;
  for (const unsigned int seed : {1u, 3u, 4u})
    {
      const unsigned int draws = random_entry(seed);
      redrawn += draws > 1;
      if (root)
        std::cout << "seed " << seed << ": " << draws << " draw(s)"
                  << std::endl;
    }
  ifem_tests::check("(c) some seeds need more than one draw", redrawn > 0);
  save_and_load();

  const std::string seeded
    = error_of(scene(Tensor<1, 2>({1., 0.}),
                     true,
                     "a",
                     disc("a",
                          Point<2>(0.5, 0.5),
                          0.1,
                          "    set Boundary id = 1\n    set Seed = 4\n")));
  ifem_tests::check("(e) Seed with mirrored: " + seeded,
                    seeded.find("a/Re-entry/Seed") != std::string::npos);
  const std::string no_face = error_of(
    scene(Tensor<1, 2>({1., 0.}),
          true,
          "a",
          disc("a", Point<2>(0.5, 0.5), 0.1, "    set Boundary id = 7\n")));
  ifem_tests::check("(e) no such boundary: " + no_face,
                    no_face.find("a/Re-entry/Boundary id")
                      != std::string::npos);
  if (root)
    std::cout << "done" << std::endl;
  return ifem_tests::exit_code();
}
