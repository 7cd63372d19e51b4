// The fluid monitors on interpolated analytic fields in the channel
// [0,L] x [0,H] (boundary ids 0 left, 1 right, 2 bottom, 3 top), h = H/2^n:
//
// 1. Plane Poiseuille flow u = (4 U y (H - y) / H^2, 0), p = G (L - x),
//    G = 8 mu U / H^2. The force of the fluid on the bottom wall is
//    (mu du/dy(0) L, -int p dx) = (4 mu U L / H, -G L^2 / 2): the fluid
//    drags the wall in +x and the pressure pushes it down.
//    Q1 interpolates u by the piecewise linear u_h in y; its wall gradient is
//    u(h)/h, so the surface method gives mu L u(h)/h = 4 mu U L (H - h)/H^2
//    exactly (relative error h/H, order 1). The variational method gives the
//    same number: w = (1 - y/h) e_x in the first row, div w = 0, and
//    int mu du_h/dy * (-1/h) = -mu L u(h)/h (the O(h) is the traction on the
//    inlet/outlet corner cells that w also tests). The lift is exact for both
//    (p is linear: Q1 reproduces it). With du/dt = (a, b), the variational
//    force gets -rho (a, b) int w = -rho (a, b) L h / 2.
// 2. Stagnation flow u = (x, -y), p = -rho (x^2 + y^2) / 2 (an exact
//    Navier-Stokes solution; u is in Q1, p is not): the convective term.
//    variational drag = -int rho x (1 - y/h) = -rho L^2 h / 4, surface drag
//    = 0; surface lift = -int p_h(x,0) dx - 2 mu L
//                     = rho/2 (L^3/3 + L h^2/6) - 2 mu L (trapezoidal rule),
//    variational lift = rho L^3/6 + rho L h^2/6 - 2 mu L.
// 3. dp and point probes: p is exact (1e-12); u_h(P) = u(y) - (4U/H^2)
//    (y - y_j)(y_j + h - y) on [y_j, y_j + h] (the Q1 interpolation error of
//    a quadratic), v = 0. Points on a vertex, on the boundary, in a cell.
// 4. A line probe file with columns x,y,u,v,p and the same values.
// 5. Couette flow u = (gamma y, 0), p = p0 (an exact Navier-Stokes solution
//    in Q1, constant stress sigma) on a mesh refined twice next to the wall
//    for x > 1 (hanging nodes on x = 1 and in the fluid). Surface: the exact
//    force L (mu gamma, -p0). Variational: R_k = int sigma_kj d_j(phi) =
//    sigma_kj oint phi n_j, which for a conforming phi (w = phi e_k) is the
//    wall term plus the inlet/outlet corner cells of heights h_in, h_out:
//    F = (mu gamma L + p0 (h_out - h_in)/2, -p0 L - mu gamma (h_out - h_in)/2).
//    A non-conforming w (no hanging node constraints) adds the jump of phi
//    on the one coarse/fine interface x = 1, so this fails without them.
// Run on 1 and 2 ranks with the same stored output.
#include <ifem/base/statistics.h>
#include <ifem/fluid/monitors.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  constexpr double L   = 2.;
  constexpr double H   = 1.;
  constexpr double U   = 1.5;
  constexpr double mu  = 0.01;
  constexpr double rho = 1.2;
  constexpr double G   = 8. * mu * U / (H * H);

  double
  u_exact(const double y)
  {
    return 4. * U * y * (H - y) / (H * H);
  }

  // the Q1 interpolant of u_exact on the rows of height h
  double
  u_interpolated(const double y, const double h)
  {
    const double yj = std::min(std::floor(y / h) * h, H - h);
    return u_exact(y) - 4. * U / (H * H) * (y - yj) * (yj + h - y);
  }

  double
  p_exact(const Point<2> &x)
  {
    return G * (L - x[0]);
  }

  ifem::fluid::Monitors<2>
  make_monitors(const std::string &method)
  {
    return ifem_tests::make_monitors<2>(
      {{"Force boundary ids", "2"},
       {"Force method", method},
       {"Reference velocity", "1"},
       {"Reference length", "0.1"},
       {"Pressure difference points", "0.3,0.7 ; 1.7,0.2"},
       {"Point probes", "a: 0.3,0.7; mid: 1,0.5 ; corner: 2,1"},
       {"Line probes", "vertical: 1,0 : 1,1 : 11"}});
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool    root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::ostream  null_stream(nullptr);
  std::ostream &out = root ? std::cout : null_stream;
  out << std::setprecision(10);

  const FunctionFromFunctionObjects<2> poiseuille(
    {[](const Point<2> &x) { return u_exact(x[1]); },
     [](const Point<2> &) { return 0.; },
     [](const Point<2> &x) { return p_exact(x); }});
  const double                         a = 0.7, b = -0.4;
  const FunctionFromFunctionObjects<2> acceleration(
    {[&](const Point<2> &) { return a; },
     [&](const Point<2> &) { return b; },
     [](const Point<2> &) { return 0.; }});
  const FunctionFromFunctionObjects<2> stagnation(
    {[](const Point<2> &x) { return x[0]; },
     [](const Point<2> &x) { return -x[1]; },
     [](const Point<2> &x) { return -rho * x.norm_square() / 2.; }});

  const auto variational = make_monitors("variational");
  const auto surface     = make_monitors("surface");

  ifem::Statistics stats(MPI_COMM_WORLD, "statistics.csv");
  const double     F   = 4. * mu * U * L / H; // exact wall shear force
  const double     tol = 1e-12;

  out << "Poiseuille: drag on the bottom wall, exact " << F << ", lift exact "
      << -G * L * L / 2 << "\n"
      << "h  drag_variational  drag_surface  rel_error  order\n";
  double last_error = 0;
  for (unsigned int n = 2; n <= 6; ++n)
    {
      const double h = H / std::pow(2., n);

      parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
      GridGenerator::subdivided_hyper_rectangle(tria,
                                                {2, 1},
                                                Point<2>(0, 0),
                                                Point<2>(L, H),
                                                true);
      tria.refine_global(n);
      const FESystem<2> fe(FE_Q<2>(1), 2, FE_Q<2>(1), 1);
      DoFHandler<2>     dof_handler(tria);
      dof_handler.distribute_dofs(fe);
      const MappingQ<2> mapping(1);
      ifem_tests::check("every rank owns cells",
                        Utilities::MPI::min(tria.n_locally_owned_active_cells(),
                                            MPI_COMM_WORLD)
                          > 0);

      const auto solution
        = ifem_tests::interpolate_ghosted(mapping, dof_handler, poiseuille);
      const auto dudt
        = ifem_tests::interpolate_ghosted(mapping, dof_handler, acceleration);
      const std::string at = " (h = " + std::to_string(h) + ")";

      // Poiseuille, steady
      variational
        .evaluate(mapping, dof_handler, solution, nullptr, rho, mu, stats);
      stats.end_row();
      const double drag_h = 4. * mu * U * L * (H - h) / (H * H);
      const double drag_v = stats.last_value("drag");
      ifem_tests::check_close("variational drag" + at, drag_v, drag_h, tol);
      ifem_tests::check_close("variational lift" + at,
                              stats.last_value("lift"),
                              -G * L * L / 2,
                              tol);
      ifem_tests::check_close("cD = 2 drag / (rho U^2 A)" + at,
                              stats.last_value("cD"),
                              2. * drag_v / (rho * 1. * 0.1),
                              tol);
      ifem_tests::check_close("cL = 2 lift / (rho U^2 A)" + at,
                              stats.last_value("cL"),
                              2. * stats.last_value("lift") / (rho * 0.1),
                              tol);
      ifem_tests::check_close("dp" + at,
                              stats.last_value("dp"),
                              G * (1.7 - 0.3),
                              tol);
      const std::vector<std::pair<std::string, Point<2>>> probes
        = {{"a", Point<2>(0.3, 0.7)},
           {"mid", Point<2>(1, 0.5)},
           {"corner", Point<2>(2, 1)}};
      for (const auto &[name, x] : probes)
        {
          ifem_tests::check_close(name + "_u" + at,
                                  stats.last_value(name + "_u"),
                                  u_interpolated(x[1], h),
                                  tol);
          ifem_tests::check_close(name + "_v" + at,
                                  stats.last_value(name + "_v"),
                                  0.,
                                  tol);
          ifem_tests::check_close(name + "_p" + at,
                                  stats.last_value(name + "_p"),
                                  p_exact(x),
                                  tol);
        }
      // the point 'a' is not on a node: the interpolation error is there
      ifem_tests::check("a_u differs from u(0.7) by the Q1 error" + at,
                        std::abs(stats.last_value("a_u") - u_exact(0.7))
                          > 1e-6 * h * h);

      // Poiseuille with du/dt = (a, b)
      variational
        .evaluate(mapping, dof_handler, solution, &dudt, rho, mu, stats);
      stats.end_row();
      ifem_tests::check_close("variational drag with du/dt" + at,
                              stats.last_value("drag"),
                              drag_h - rho * a * L * h / 2,
                              tol);
      ifem_tests::check_close("variational lift with du/dt" + at,
                              stats.last_value("lift"),
                              -G * L * L / 2 - rho * b * L * h / 2,
                              tol);

      // Poiseuille, surface method (du/dt does not enter)
      surface.evaluate(mapping, dof_handler, solution, &dudt, rho, mu, stats);
      stats.end_row();
      const double drag_s = stats.last_value("drag");
      ifem_tests::check_close("surface drag" + at, drag_s, drag_h, tol);
      ifem_tests::check_close("surface lift" + at,
                              stats.last_value("lift"),
                              -G * L * L / 2,
                              tol);

      const double error = std::abs(drag_v - F) / F;
      out << h << "  " << drag_v << "  " << drag_s << "  " << error;
      if (n > 2)
        {
          const double order = std::log2(last_error / error);
          out << "  " << order;
          ifem_tests::check_close("order of the drag error" + at,
                                  order,
                                  1.,
                                  1e-8);
        }
      out << "\n";
      last_error = error;

      // stagnation flow: the convective term
      const auto stagnation_solution
        = ifem_tests::interpolate_ghosted(mapping, dof_handler, stagnation);
      variational.evaluate(mapping,
                           dof_handler,
                           stagnation_solution,
                           nullptr,
                           rho,
                           mu,
                           stats);
      stats.end_row();
      const double drag_sv = stats.last_value("drag");
      const double lift_sv = stats.last_value("lift");
      ifem_tests::check_close("stagnation variational drag" + at,
                              drag_sv,
                              -rho * L * L * h / 4,
                              tol);
      ifem_tests::check_close("stagnation variational lift" + at,
                              lift_sv,
                              rho * L * L * L / 6 + rho * L * h * h / 6
                                - 2 * mu * L,
                              tol);
      surface.evaluate(mapping,
                       dof_handler,
                       stagnation_solution,
                       nullptr,
                       rho,
                       mu,
                       stats);
      stats.end_row();
      ifem_tests::check_close("stagnation surface drag" + at,
                              stats.last_value("drag"),
                              0.,
                              tol);
      ifem_tests::check_close("stagnation surface lift" + at,
                              stats.last_value("lift"),
                              rho / 2 * (L * L * L / 3 + L * h * h / 6)
                                - 2 * mu * L,
                              tol);
      out << "  stagnation: drag_variational " << drag_sv
          << "  lift_variational " << lift_sv << "  lift_surface "
          << stats.last_value("lift") << "\n";

      // the line probe on the finest mesh
      if (n == 6)
        {
          variational.write_line_probes(mapping, dof_handler, solution, ".");
          if (root)
            {
              std::ifstream in("vertical.csv");
              std::string   line;
              std::getline(in, line);
              ifem_tests::check("vertical.csv header", line == "x,y,u,v,p");
              out << "vertical.csv:\n" << line << "\n";
              unsigned int rows = 0;
              while (std::getline(in, line))
                {
                  out << line << "\n";
                  const std::vector<double> v = ifem_tests::csv_numbers(line);
                  if (!ifem_tests::check("5 columns", v.size() == 5))
                    break;
                  const double y = rows / 10.;
                  // the file has 10 significant digits
                  ifem_tests::check_close("line x", v[0], 1., 1e-9);
                  ifem_tests::check_close("line y", v[1], y, 1e-9);
                  ifem_tests::check_close("line u",
                                          v[2],
                                          u_interpolated(y, h),
                                          1e-9);
                  ifem_tests::check_close("line v", v[3], 0., 1e-9);
                  ifem_tests::check_close("line p", v[4], G * (L - 1.), 1e-9);
                  ++rows;
                }
              ifem_tests::check("vertical.csv has 11 rows", rows == 11);
            }
        }
    }

  // Couette flow on a locally refined mesh
  {
    const double                         gamma = 0.8, p0 = 0.35;
    const FunctionFromFunctionObjects<2> couette(
      {[&](const Point<2> &x) { return gamma * x[1]; },
       [](const Point<2> &) { return 0.; },
       [&](const Point<2> &) { return p0; }});
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_rectangle(tria,
                                              {2, 1},
                                              Point<2>(0, 0),
                                              Point<2>(L, H),
                                              true);
    tria.refine_global(3);
    for (unsigned int cycle = 0; cycle < 2; ++cycle)
      {
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned() && cell->center()[0] > 1.
              && cell->center()[1] < 0.3)
            cell->set_refine_flag();
        tria.execute_coarsening_and_refinement();
      }
    const FESystem<2> fe(FE_Q<2>(1), 2, FE_Q<2>(1), 1);
    DoFHandler<2>     dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    const MappingQ<2> mapping(2);
    ifem_tests::check("the mesh has hanging nodes", tria.has_hanging_nodes());
    const auto solution
      = ifem_tests::interpolate_ghosted(mapping, dof_handler, couette);
    // the heights of the corner cells at the inlet and the outlet
    double h_in = 0, h_out = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            const double height = cell->extent_in_direction(1);
            if (cell->vertex(v).distance(Point<2>(0, 0)) < 1e-12)
              h_in = height;
            if (cell->vertex(v).distance(Point<2>(L, 0)) < 1e-12)
              h_out = height;
          }
    h_in  = Utilities::MPI::max(h_in, MPI_COMM_WORLD);
    h_out = Utilities::MPI::max(h_out, MPI_COMM_WORLD);
    ifem_tests::check_close("inlet corner cell height", h_in, 1. / 8, 1e-14);
    ifem_tests::check_close("outlet corner cell height", h_out, 1. / 32, 1e-14);
    const double corner = (h_out - h_in) / 2;
    out << "Couette on a locally refined mesh (" << tria.n_global_active_cells()
        << " cells): surface force exact " << L * mu * gamma << ", " << -L * p0
        << "\n";
    for (const auto *monitors : {&variational, &surface})
      {
        monitors
          ->evaluate(mapping, dof_handler, solution, nullptr, rho, mu, stats);
        stats.end_row();
        const bool        v    = monitors == &variational;
        const std::string name = v ? "variational" : "surface";
        ifem_tests::check_close("Couette " + name + " drag",
                                stats.last_value("drag"),
                                L * mu * gamma + (v ? p0 * corner : 0.),
                                tol);
        ifem_tests::check_close("Couette " + name + " lift",
                                stats.last_value("lift"),
                                -L * p0 - (v ? mu * gamma * corner : 0.),
                                tol);
        ifem_tests::check_close("Couette a_u",
                                stats.last_value("a_u"),
                                gamma * 0.7,
                                tol);
        ifem_tests::check_close("Couette mid_u (on x = 1)",
                                stats.last_value("mid_u"),
                                gamma * 0.5,
                                tol);
        out << "  " << name << ": drag " << stats.last_value("drag")
            << ", lift " << stats.last_value("lift") << "\n";
      }
    // the same triangulation refined once more: the cached point location
    // of evaluate() must be dropped (refinement renumbers the cells)
    tria.refine_global(1);
    dof_handler.distribute_dofs(fe);
    const auto finer
      = ifem_tests::interpolate_ghosted(mapping, dof_handler, couette);
    const FunctionFromFunctionObjects<2> shifted(
      {[&](const Point<2> &x) { return gamma * x[1] + x[0] * x[0]; },
       [](const Point<2> &) { return 0.; },
       [&](const Point<2> &) { return p0; }});
    const auto shifted_solution
      = ifem_tests::interpolate_ghosted(mapping, dof_handler, shifted);
    variational.evaluate(mapping, dof_handler, finer, nullptr, rho, mu, stats);
    stats.end_row();
    ifem_tests::check_close("Couette a_u after refinement",
                            stats.last_value("a_u"),
                            gamma * 0.7,
                            tol);
    variational.evaluate(mapping,
                         dof_handler,
                         shifted_solution,
                         nullptr,
                         rho,
                         mu,
                         stats);
    stats.end_row();
    // x^2 interpolated on cells of width 1/16 there (1/8 before)
    ifem_tests::check_close("u = gamma y + x^2: a_u after refinement",
                            stats.last_value("a_u"),
                            gamma * 0.7 + 0.09 + 0.05 * (0.25 + 1. / 16 - 0.3),
                            tol);
    ifem_tests::check_close("u = gamma y + x^2: corner_u after refinement",
                            stats.last_value("corner_u"),
                            gamma * 1 + 4,
                            tol);
  }

  if (root)
    {
      std::ifstream in("statistics.csv");
      std::string   header;
      std::getline(in, header);
      out << "statistics.csv columns: " << header << "\n";
    }
  return ifem_tests::exit_code();
}
