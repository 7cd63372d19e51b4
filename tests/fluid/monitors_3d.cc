// The 3d fluid monitors on an interpolated analytic field in the box
// [0,L] x [0,H] x [0,W] (colorized: bottom y = 0 has boundary id 2), h = H/2^n:
// plane Poiseuille flow between y = 0 and y = H plus a shear in z,
//   u = (4 U y (H - y) / H^2, 0, c y),  p = G (L - x),  G = 8 mu U / H^2,
// an exact Navier-Stokes solution. The force of the fluid on the bottom
// wall is (mu du/dy(0), -p, mu c) integrated: (4 mu U L W / H, -G L^2 W / 2,
// mu c L W). As in 2d (monitors_poiseuille.cc) Q1 makes the wall gradient of
// u equal u(h)/h, so both methods give the drag 4 mu U L W (H - h)/H^2
// exactly (order 1 in h); lift and lift_z are exact (linear fields).
// Point probes, dp and a line probe against the Q1 interpolant (exact
// formula), cD/cL/cL_z against 2 F / (rho U^2 A) with `Reference area`.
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
  constexpr double W   = 1.;
  constexpr double U   = 0.45;
  constexpr double c   = 0.3;
  constexpr double mu  = 0.02;
  constexpr double rho = 1.1;
  constexpr double G   = 8. * mu * U / (H * H);
  constexpr double A   = 0.041; // Reference area

  double
  u_exact(const double y)
  {
    return 4. * U * y * (H - y) / (H * H);
  }

  double
  u_interpolated(const double y, const double h)
  {
    const double yj = std::min(std::floor(y / h) * h, H - h);
    return u_exact(y) - 4. * U / (H * H) * (y - yj) * (yj + h - y);
  }

  ifem::fluid::Monitors<3>
  make_monitors(const std::string &method)
  {
    return ifem_tests::make_monitors<3>(
      {{"Force boundary ids", "2"},
       {"Force method", method},
       {"Reference velocity", "0.2"},
       {"Reference area", "0.041"},
       {"Pressure difference points", "0.3,0.7,0.4 ; 1.7,0.2,0.9"},
       {"Point probes", "q: 0.3,0.7,0.4; vertex: 1,0.5,0.5"},
       {"Line probes", "across: 1.1,0,0.3 : 1.1,1,0.3 : 6"}});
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

  const FunctionFromFunctionObjects<3> field(
    {[](const Point<3> &x) { return u_exact(x[1]); },
     [](const Point<3> &) { return 0.; },
     [](const Point<3> &x) { return c * x[1]; },
     [](const Point<3> &x) { return G * (L - x[0]); }});

  const auto       variational = make_monitors("variational");
  const auto       surface     = make_monitors("surface");
  ifem::Statistics stats(MPI_COMM_WORLD, "statistics.csv");
  const double     tol = 1e-12;
  const double     F   = 4. * mu * U * L * W / H;

  out << "3d Poiseuille + shear: exact force " << F << ", "
      << -G * L * L * W / 2 << ", " << mu * c * L * W << "\n"
      << "h  drag_variational  drag_surface  rel_error  order\n";
  double last_error = 0;
  for (unsigned int n = 1; n <= 3; ++n)
    {
      const double h = H / std::pow(2., n);

      parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
      GridGenerator::subdivided_hyper_rectangle(tria,
                                                {2, 1, 1},
                                                Point<3>(0, 0, 0),
                                                Point<3>(L, H, W),
                                                true);
      tria.refine_global(n);
      const FESystem<3> fe(FE_Q<3>(1), 3, FE_Q<3>(1), 1);
      DoFHandler<3>     dof_handler(tria);
      dof_handler.distribute_dofs(fe);
      const MappingQ<3> mapping(1);
      ifem_tests::check("every rank owns cells",
                        Utilities::MPI::min(tria.n_locally_owned_active_cells(),
                                            MPI_COMM_WORLD)
                          > 0);

      const auto solution
        = ifem_tests::interpolate_ghosted(mapping, dof_handler, field);

      const std::string at     = " (h = " + std::to_string(h) + ")";
      const double      drag_h = 4. * mu * U * L * W * (H - h) / (H * H);
      double            drag[2];
      unsigned int      m = 0;
      for (const auto *monitors : {&variational, &surface})
        {
          const std::string name = m == 0 ? "variational " : "surface ";
          monitors
            ->evaluate(mapping, dof_handler, solution, nullptr, rho, mu, stats);
          stats.end_row();
          drag[m++] = stats.last_value("drag");
          ifem_tests::check_close(name + "drag" + at,
                                  stats.last_value("drag"),
                                  drag_h,
                                  tol);
          ifem_tests::check_close(name + "lift" + at,
                                  stats.last_value("lift"),
                                  -G * L * L * W / 2,
                                  tol);
          ifem_tests::check_close(name + "lift_z" + at,
                                  stats.last_value("lift_z"),
                                  mu * c * L * W,
                                  tol);
          const double scale = 2. / (rho * 0.2 * 0.2 * A);
          ifem_tests::check_close("cD" + at,
                                  stats.last_value("cD"),
                                  scale * stats.last_value("drag"),
                                  1e-10);
          ifem_tests::check_close("cL" + at,
                                  stats.last_value("cL"),
                                  scale * stats.last_value("lift"),
                                  1e-10);
          ifem_tests::check_close("cL_z" + at,
                                  stats.last_value("cL_z"),
                                  scale * stats.last_value("lift_z"),
                                  1e-10);
          ifem_tests::check_close("dp" + at,
                                  stats.last_value("dp"),
                                  G * (1.7 - 0.3),
                                  tol);
          ifem_tests::check_close("q_u" + at,
                                  stats.last_value("q_u"),
                                  u_interpolated(0.7, h),
                                  tol);
          ifem_tests::check_close("q_v" + at, stats.last_value("q_v"), 0, tol);
          ifem_tests::check_close("q_w" + at,
                                  stats.last_value("q_w"),
                                  c * 0.7,
                                  tol);
          ifem_tests::check_close("q_p" + at,
                                  stats.last_value("q_p"),
                                  G * (L - 0.3),
                                  tol);
          ifem_tests::check_close("vertex_u" + at,
                                  stats.last_value("vertex_u"),
                                  u_exact(0.5),
                                  tol);
        }
      const double error = std::abs(drag[0] - F) / F;
      out << h << "  " << drag[0] << "  " << drag[1] << "  " << error;
      if (n > 1)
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

      if (n == 3)
        {
          variational.write_line_probes(mapping, dof_handler, solution, ".");
          if (root)
            {
              std::ifstream in("across.csv");
              std::string   line;
              std::getline(in, line);
              ifem_tests::check("across.csv header", line == "x,y,z,u,v,w,p");
              out << "across.csv:\n" << line << "\n";
              unsigned int rows = 0;
              while (std::getline(in, line))
                {
                  out << line << "\n";
                  const std::vector<double> v = ifem_tests::csv_numbers(line);
                  if (!ifem_tests::check("7 columns", v.size() == 7))
                    break;
                  const double y = rows / 5.;
                  ifem_tests::check_close("line x", v[0], 1.1, 1e-9);
                  ifem_tests::check_close("line y", v[1], y, 1e-9);
                  ifem_tests::check_close("line z", v[2], 0.3, 1e-9);
                  ifem_tests::check_close("line u",
                                          v[3],
                                          u_interpolated(y, h),
                                          1e-9);
                  ifem_tests::check_close("line v", v[4], 0, 1e-9);
                  ifem_tests::check_close("line w", v[5], c * y, 1e-9);
                  ifem_tests::check_close("line p", v[6], G * (L - 1.1), 1e-9);
                  ++rows;
                }
              ifem_tests::check("across.csv has 6 rows", rows == 6);
            }
        }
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
