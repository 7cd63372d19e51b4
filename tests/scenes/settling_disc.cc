// The settling disc (prm/settling_disc.prm) against Faxen's wall-corrected
// Stokes drag of a cylinder midway between two plane walls (Faxen 1946, in
// Happel & Brenner, Low Reynolds Number Hydrodynamics, 1965, Section 7-5):
//   D = 4 pi mu U / (ln(1/k) - 0.9157 + 1.7244 k^2 - 1.7302 k^4
//                    + 2.4056 k^6 - 4.5913 k^8),  k = radius / half-width.
// Two modes:
//   settling_disc frame PRM TOL [--set ...]: the body-fitted fluid problem
//     in the disc's frame (prm/settling_disc_frame.prm): the drag per unit
//     velocity, the `lift` column over the wall velocity, within TOL
//     (relative) of Faxen's, and of the set-up's own value D (relative
//     tolerance RTOL) with `--expect-drag D:RTOL`;
//   settling_disc ifem PRM TOL [--set ...]: the IFEM scene: the disc's
//     settling velocity at the end within TOL (relative) of Faxen's
//     terminal velocity (rho_s - rho_f) g pi r^2 / (D / U), and terminal:
//     it changed by less than 3 % (`--terminal RTOL`: RTOL) of itself over
//     the last 20 % of the run; its area kept to 1e-3 (`--area TOL`:
//     max |dV/V| over the run below TOL);
//     each `--expect T=U:RTOL` also checks the settling velocity at the
//     step nearest to time T against the set-up's own value U (relative
//     tolerance RTOL).
// The geometry and material numbers are read back from the parameters, so
// the expectation follows the .prm.
#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;

namespace
{
  double
  faxen_drag_per_velocity(const double mu, const double k)
  {
    const double k2 = k * k;
    return 4 * M_PI * mu
           / (std::log(1 / k) - 0.9157 + 1.7244 * k2 - 1.7302 * k2 * k2
              + 2.4056 * k2 * k2 * k2 - 4.5913 * k2 * k2 * k2 * k2);
  }

  // the box [0, W] x ... of the .prm's subdivided_hyper_rectangle or
  // plate_with_a_hole (radius : outer : pads ...)
  constexpr double radius = 0.05, half_width = 0.2;
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  AssertThrow(argc >= 4 && argc % 2 == 0,
              ExcMessage("usage: settling_disc frame|ifem PRM TOL [--set "
                         "entry=value ...] [--expect T=U:RTOL ...] "
                         "[--terminal RTOL] [--area TOL]"));
  const std::string                                mode = argv[1];
  const double                                     tol  = std::stod(argv[3]);
  std::vector<std::pair<std::string, std::string>> overrides
    = {{"Output/Output directory", "results"},
       {"Output/Write fields", "false"}};
  std::vector<std::string> expectations, drag_expectations;
  double                   terminal = 0.03, area = -1;
  for (int i = 4; i + 1 < argc; i += 2)
    {
      const std::string a = argv[i + 1];
      if (std::string(argv[i]) == "--expect")
        {
          expectations.push_back(a);
          continue;
        }
      if (std::string(argv[i]) == "--expect-drag")
        {
          drag_expectations.push_back(a);
          continue;
        }
      if (std::string(argv[i]) == "--terminal")
        {
          terminal = std::stod(a);
          continue;
        }
      if (std::string(argv[i]) == "--area")
        {
          area = std::stod(a);
          continue;
        }
      const auto eq = a.find('=');
      overrides.emplace_back(a.substr(0, eq), a.substr(eq + 1));
    }
  const std::string text = ifem::read_file(argv[2]);
  ParameterHandler  prm;
  ifem::declare_top_level_parameters(prm);
  std::ofstream   log("driver.log");
  std::streambuf *stdout_buffer = std::cout.rdbuf(log.rdbuf());
  double          mu = 0, rho_f = 0, rho_s = 0, g = 0;
  if (mode == "frame")
    {
      ifem::fluid::FluidProblem<2>::declare_parameters(prm);
      ifem::parse_parameters(prm, text, argv[2], overrides);
      prm.enter_subsection("Physical properties");
      mu = prm.get_double("Viscosity");
      prm.leave_subsection();
      ifem::fluid::FluidProblem<2> problem(prm);
      problem.run();
    }
  else
    {
      ifem::fsi::FSIProblem<2>::declare_parameters(prm, text);
      ifem::parse_parameters(prm, text, argv[2], overrides);
      prm.enter_subsection("Physical properties");
      mu    = prm.get_double("Viscosity");
      rho_f = prm.get_double("Density");
      prm.leave_subsection();
      prm.enter_subsection("FSI");
      g = -Utilities::string_to_double(
        Utilities::split_string_list(prm.get("Gravity"), ','))[1];
      prm.leave_subsection();
      prm.enter_subsection("disc");
      prm.enter_subsection("Solid");
      rho_s = prm.get_double("Density");
      prm.leave_subsection();
      prm.leave_subsection();
      ifem::fsi::FSIProblem<2> problem(prm);
      problem.run();
    }
  std::cout.rdbuf(stdout_buffer);
  if (!root)
    return ifem_tests::exit_code();

  const double D_per_U = faxen_drag_per_velocity(mu, radius / half_width);
  auto         st      = ifem_tests::read_csv("results/statistics.csv");
  std::cout << std::setprecision(6);
  if (mode == "frame")
    {
      // the wall velocity is the reference velocity of the monitors
      prm.enter_subsection("Monitors");
      const double U = prm.get_double("Reference velocity");
      prm.leave_subsection();
      const double measured = st["lift"].back() / U;
      std::cout << "body-fitted D/U = " << measured << ", Faxen " << D_per_U
                << ", relative difference " << measured / D_per_U - 1
                << std::endl;
      ifem_tests::check_close("D/U / Faxen", measured / D_per_U, 1., tol);
      for (const auto &e : drag_expectations)
        {
          const auto   colon = e.find(':');
          const double D_e   = std::stod(e.substr(0, colon));
          const double rtol  = std::stod(e.substr(colon + 1));
          std::cout << "body-fitted D/U expected " << D_e << " +- "
                    << 100 * rtol << " %" << std::endl;
          ifem_tests::check_close("D/U", measured, D_e, rtol * D_e);
        }
    }
  else
    {
      const double U_t = (rho_s - rho_f) * g * M_PI * radius * radius / D_per_U;
      const auto  &t = st["time"], &v = st["disc_vy"];
      const double T = t.back(), v_end = -v.back();
      unsigned int i = 0;
      while (t[i] < 0.8 * T)
        ++i;
      const double v_before = -v[i];
      std::cout << "IFEM settling velocity " << v_end << " at t = " << T << " ("
                << v_before << " at t = " << t[i] << "), Faxen " << U_t
                << ", relative difference " << v_end / U_t - 1 << std::endl;
      ifem_tests::check_close("U / U_Faxen", v_end / U_t, 1., tol);
      ifem_tests::check_close("terminal: change over the last 20 %",
                              v_end / v_before,
                              1.,
                              terminal);
      ifem_tests::check_close("area change",
                              st["disc_volume_change"].back(),
                              0.,
                              1e-3);
      if (area >= 0)
        {
          double dV = 0;
          for (const double x : st["disc_volume_change"])
            dV = std::max(dV, std::abs(x));
          std::cout << "max |dV/V| " << (dV <= area ? "below " : "")
                    << (dV <= area ? area : dV) << std::endl;
          ifem_tests::check_close("max |dV/V|", dV, 0., area);
        }
      for (const auto &e : expectations)
        {
          const auto   eq = e.find('='), colon = e.find(':');
          const double T_e  = std::stod(e.substr(0, eq));
          const double U_e  = std::stod(e.substr(eq + 1, colon - eq - 1));
          const double rtol = std::stod(e.substr(colon + 1));
          unsigned int j    = 0;
          for (unsigned int k = 1; k < t.size(); ++k)
            if (std::abs(t[k] - T_e) < std::abs(t[j] - T_e))
              j = k;
          std::cout << "settling velocity at t = " << t[j] << ": " << -v[j]
                    << " (expected " << U_e << " +- " << 100 * rtol << " %), "
                    << -v[j] / U_t - 1 << " from Faxen" << std::endl;
          ifem_tests::check_close("U(" + e.substr(0, eq) + ")",
                                  -v[j],
                                  U_e,
                                  rtol * U_e);
        }
    }
  return ifem_tests::exit_code();
}
