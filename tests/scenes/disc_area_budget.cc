// Where the disc in the cavity gains or loses area (the scene's target:
// the area changes by less than 1 % over one turn). For a Q1 solid in 2d
// the area is the area of the boundary polygon, quadratic in the node
// positions, so the change over one position update x^{n+1} = x^n + dt v
// is exactly
//   A^{n+1} - A^n = dt sum_{boundary segments} L n . (v_a + v_b) / 2
// with the segment's length L and outward normal n taken at the midpoint
// configuration x^{n+1/2} = x^n + dt v / 2: the flux of the solid's nodal
// (interpolated) velocity through its boundary. That identity is the
// independent check of this test (the driver's disc_volume_change against
// the summed fluxes, to round-off). Beside it the program splits the flux
// into
//   - the flux of the fluid's own velocity u_h^{n+1} through the same
//     polygon (2-point Gauss per segment): int_disc div u_h, the part of
//     the area change that the fluid's discrete divergence makes;
//   - the rest, the kernel's (RKPM's) interpolation error of the normal
//     velocity at the boundary nodes;
// each also restricted to the segments within the kernel's reach of the lid
// (y > 1 - 2 c h, c = Coupling/Dilation factor, h the finest fluid cell),
// and records the gap between the disc and the lid, 1 - max_a y_a.
// Usage: disc_area_budget PRM [--set Section/entry=value ...] [--every N]
// writes Output directory/disc_area_budget.csv (a row per step) and prints
// every N-th row; rank 0 evaluates the fluid field, so run it on 1 rank.
#include <ifem/base/parameters.h>
#include <ifem/base/statistics.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/fe_field_function.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "../fsi/common.h"
#include "../tests.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  AssertThrow(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1,
              ExcMessage("disc_area_budget runs on one rank"));
  AssertThrow(argc > 1,
              ExcMessage("usage: disc_area_budget PRM [--set A/b=v] "
                         "[--every N]"));
  ifem_tests::Overrides overrides;
  unsigned int          every = 10;
  for (int i = 2; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "--set" && i + 1 < argc)
        {
          const std::string kv = argv[++i];
          const auto        eq = kv.find('=');
          AssertThrow(eq != std::string::npos,
                      ExcMessage("--set wants Section/entry=value"));
          overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
        }
      else if (a == "--every" && i + 1 < argc)
        every = std::stoi(argv[++i]);
      else
        AssertThrow(false, ExcMessage("unknown argument " + a));
    }

  ParameterHandler prm;
  auto             problem
    = ifem_tests::make_fsi_problem<2>(prm, ifem::read_file(argv[1]), overrides);
  prm.enter_subsection("Time stepping");
  const double dt    = prm.get_double("Time step"),
               t_end = prm.get_double("End time");
  prm.leave_subsection();
  prm.enter_subsection("Coupling");
  const double c = prm.get_double("Dilation factor");
  prm.leave_subsection();
  prm.enter_subsection("Output");
  const std::string dir = prm.get("Output directory");
  prm.leave_subsection();

  std::ostringstream sink;
  std::streambuf    *console = std::cout.rdbuf(sink.rdbuf());
  problem->setup();
  std::cout.rdbuf(console);

  auto        &solid = problem->get_solid(0);
  auto        &ns    = problem->get_fluid();
  const double h
    = GridTools::minimal_cell_diameter(ns.get_triangulation()) / std::sqrt(2.);
  const double reach = 2 * c * h;

  // boundary segments of the disc as node pairs, with a node of their cell
  // off the segment to orient the normal outwards
  std::map<types::global_dof_index, unsigned int> node_of_dof;
  for (unsigned int a = 0; a < solid.n_nodes(); ++a)
    node_of_dof[solid.node_dof_indices()[a][0]] = a;
  struct Segment
  {
    unsigned int a, b, inner;
  };
  std::vector<Segment> segments;
  for (const auto &cell : solid.get_dof_handler().active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        {
          Segment s;
          s.a     = node_of_dof.at(cell->face(f)->vertex_dof_index(0, 0));
          s.b     = node_of_dof.at(cell->face(f)->vertex_dof_index(1, 0));
          s.inner = s.a;
          for (const unsigned int v : cell->vertex_indices())
            {
              const unsigned int n
                = node_of_dof.at(cell->vertex_dof_index(v, 0));
              if (n != s.a && n != s.b)
                s.inner = n;
            }
          segments.push_back(s);
        }

  std::ofstream csv(dir + "/disc_area_budget.csv");
  csv << "time,gap,volume_change,interpolated,interpolated_near_lid,fluid,"
         "fluid_near_lid\n";
  std::cout << "h = " << h << ", kernel reach 2 c h = " << reach << ", "
            << segments.size() << " boundary segments\n"
            << "columns: t, gap to the lid, dV/V (driver), and the summed "
               "flux dt * (...) / V0 of: the interpolated velocity (all, "
               "near the lid), u_h (all, near the lid)\n";
  const double V0          = solid.reference_volume();
  double       cum[4]      = {0, 0, 0, 0};
  double       max_gap_err = 0;
  const double gauss[2]
    = {0.5 - 0.5 / std::sqrt(3.), 0.5 + 0.5 / std::sqrt(3.)};
  while (problem->time() < t_end - 1e-9 * dt)
    {
      std::cout.rdbuf(sink.rdbuf());
      problem->do_time_step();
      std::cout.rdbuf(console);
      sink.str("");
      const auto            x_new = solid.current_positions();
      const auto           &v     = problem->solid_velocities(0);
      std::vector<Point<2>> x(x_new.size());
      double                y_max = 0;
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          x[a]  = x_new[a] - 0.5 * dt * v[a];
          y_max = std::max(y_max, x_new[a][1]);
        }
      Functions::FEFieldFunction<2, TrilinosWrappers::MPI::Vector>
        u_h(ns.get_dof_handler(), ns.get_solution(), ns.get_mapping());
      Vector<double> value(3);
      double         step[4] = {0, 0, 0, 0};
      for (const auto &s : segments)
        {
          const Tensor<1, 2> e = x[s.b] - x[s.a];
          Tensor<1, 2>       n({e[1], -e[0]}); // |n| = L
          if ((x[s.inner] - x[s.a]) * n > 0)
            n = -n;
          const bool   near = 0.5 * (x[s.a][1] + x[s.b][1]) > 1 - reach;
          const double fi   = 0.5 * (v[s.a] + v[s.b]) * n;
          double       ff   = 0;
          for (const double g : gauss)
            {
              const Point<2> p = x[s.a] + g * e;
              u_h.vector_value(p, value);
              ff += 0.5 * (value[0] * n[0] + value[1] * n[1]);
            }
          step[0] += fi;
          step[2] += ff;
          if (near)
            {
              step[1] += fi;
              step[3] += ff;
            }
        }
      for (unsigned int k = 0; k < 4; ++k)
        cum[k] += dt * step[k] / V0;
      const double dv = problem->get_statistics().last_value(
        problem->solid_name(0) + "_volume_change");
      max_gap_err = std::max(max_gap_err, std::abs(dv - cum[0]));
      csv << std::setprecision(10) << problem->time() << ',' << 1 - y_max << ','
          << dv << ',' << cum[0] << ',' << cum[1] << ',' << cum[2] << ','
          << cum[3] << '\n';
      if (problem->step_number() % every == 0)
        std::cout << std::setprecision(4) << problem->time() << "  "
                  << 1 - y_max << "  " << dv << "  " << cum[0] << "  " << cum[1]
                  << "  " << cum[2] << "  " << cum[3] << std::endl;
    }
  // the identity: the driver's area change is the summed boundary flux of
  // the nodal velocity (round-off of the summation over the steps)
  ifem_tests::check_close("dV/V = sum of the boundary fluxes of v",
                          max_gap_err,
                          0,
                          1e-12 * problem->step_number());
  std::cout << "max |dV/V - sum of fluxes| = " << max_gap_err << std::endl;
  return ifem_tests::exit_code();
}
