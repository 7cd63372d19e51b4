// A thin immersed obstacle (doc/benchmarks.md): the drag of the plate of
// prm/thin_plate_channel.prm (IFEM, stiff solid clamped on the channel wall)
// converges under refinement of fluid and solid toward the drag of the same
// plate computed body-fitted (prm/thin_plate_body_fitted.prm: the plate a
// no-slip hole, steady).
//
//   fsi_thin_plate IFEM_PRM BODY_FITTED_PRM --levels 0,1,2
//     --reference-level R --min-order P --max-error E --max-leak L
//
// Level g: `Mesh/Global refinements = g` in both runs and
// `plate/Mesh/Global refinements = g` for the solid. Checked:
//  - each IFEM run is steady (plate_fluid_force_x changes by < 1 % over the
//    last 20 % of the run) and the plate stays put (|tip_ux| < 1 % of its
//    thickness);
//  - the relative error |F_g / F_ref - 1| of the IFEM drag F_g =
//    plate_fluid_force_x falls at every level, with an observed order
//    log2(e_g / e_{g+1}) >= P, and is <= E at the finest level;
//  - the flow through the plate, the integral of u over the line probe
//    `leak` on its mid-plane (trapezoidal rule), is a fraction <= L of the
//    channel's flux_out at the finest level and falls with the level (or
//    stays below 1e-6: the solvers' noise, which moves with round-off).
#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "common.h"

using namespace dealii;

namespace
{
  // The body-fitted drag (Monitors/Force boundary ids = the plate) at
  // global refinement level g.
  double
  body_fitted_drag(const std::string &filename, const unsigned int g)
  {
    const std::string directory = "body-fitted-" + std::to_string(g);
    ParameterHandler  prm;
    ifem::declare_top_level_parameters(prm);
    ifem::fluid::FluidProblem<2>::declare_parameters(prm);
    ifem::parse_parameters(prm,
                           ifem::read_file(filename),
                           filename,
                           {{"Mesh/Global refinements", std::to_string(g)},
                            {"Output/Output directory", directory}});
    std::ostringstream sink;
    std::streambuf    *console = std::cout.rdbuf(sink.rdbuf());
    {
      ifem::fluid::FluidProblem<2> problem(prm);
      problem.run();
    }
    std::cout.rdbuf(console);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return 0;
    return ifem_tests::read_csv(directory + "/statistics.csv")["drag"].back();
  }

  // int u dy over the line probe (trapezoidal rule of its points)
  double
  line_flux(const std::string &filename)
  {
    auto         probe = ifem_tests::read_csv(filename);
    const auto  &y = probe["y"], &u = probe["u"];
    double       q = 0;
    unsigned int n = std::min(y.size(), u.size());
    for (unsigned int i = 0; i + 1 < n; ++i)
      q += 0.5 * (u[i] + u[i + 1]) * (y[i + 1] - y[i]);
    ifem_tests::check(filename + " has points", n >= 2);
    return q;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  AssertThrow(argc >= 3 && argc % 2 == 1,
              ExcMessage("usage: fsi_thin_plate IFEM_PRM BODY_FITTED_PRM "
                         "--levels 0,1,2 --reference-level R --min-order P "
                         "--max-error E --max-leak L"));
  const std::string ifem_prm = argv[1], body_fitted_prm = argv[2];
  // parse_options reads the "--key value" pairs from argv[2] on
  const auto options = ifem_tests::parse_options(argc - 1, argv + 1);
  const auto single  = [&](const std::string &key) {
    AssertThrow(options[key].size() == 1, ExcMessage(key + " is needed"));
    return options[key][0];
  };
  std::vector<unsigned int> levels;
  for (const int g : Utilities::string_to_int(
         Utilities::split_string_list(single("--levels"), ',')))
    levels.push_back(g);
  const unsigned int reference = std::stoi(single("--reference-level"));
  const double       min_order = std::stod(single("--min-order"));
  const double       max_error = std::stod(single("--max-error"));
  const double       max_leak  = std::stod(single("--max-leak"));
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  const double F_ref = body_fitted_drag(body_fitted_prm, reference);
  if (root)
    std::cout << std::setprecision(6) << "body-fitted drag (level " << reference
              << ") " << F_ref << std::endl;

  std::vector<double> errors, leaks;
  for (const unsigned int g : levels)
    {
      const std::string directory = "ifem-" + std::to_string(g);
      const auto        st        = ifem_tests::run_prm_file(
        ifem_prm,
        {{"Mesh/Global refinements", std::to_string(g)},
                       {"plate/Mesh/Global refinements", std::to_string(g)},
                       {"Output/Output directory", directory},
                       {"Output/Write fields", "false"}},
        true);
      if (!root)
        continue;
      const auto   t    = ifem_tests::csv_column(st, "time");
      const auto   F    = ifem_tests::csv_column(st, "plate_fluid_force_x");
      const auto   tip  = ifem_tests::csv_column(st, "tip_ux");
      const auto   Q    = ifem_tests::csv_column(st, "flux_out");
      const auto   wall = ifem_tests::csv_column(st, "wall_time");
      unsigned int i    = 0;
      while (i + 1 < t.size() && t[i] < 0.8 * t.back())
        ++i;
      const double leak = line_flux(directory + "/leak.csv") / Q.back();
      double       cost = 0;
      for (const double w : wall)
        cost += w;
      errors.push_back(F.back() / F_ref - 1);
      leaks.push_back(leak);
      std::cout << std::setprecision(6) << "level " << g << ": IFEM drag "
                << F.back() << ", relative error " << errors.back()
                << ", leak fraction " << leak << ", tip deflection "
                << tip.back() << ", " << t.size() - 1 << " steps, " << cost
                << " s" << std::endl;
      ifem_tests::check_close("steady: drag change over the last 20 %",
                              F.back() / F[i],
                              1.,
                              1e-2);
      ifem_tests::check_close("the plate stays put: tip_ux / thickness",
                              tip.back() / 0.1,
                              0.,
                              1e-2);
    }
  if (!root)
    return ifem_tests::exit_code();

  for (unsigned int k = 0; k + 1 < errors.size(); ++k)
    {
      const double order = std::log2(std::abs(errors[k] / errors[k + 1]));
      std::cout << "observed order levels " << levels[k] << "-" << levels[k + 1]
                << ": " << order << std::endl;
      ifem_tests::check("observed order " + std::to_string(order)
                          + " >= " + std::to_string(min_order),
                        order >= min_order);
      // below 1e-6 of the flow the leak is the solvers' noise (it moves
      // with round-off), and it would change the drag by ~1e-6
      ifem_tests::check("the leak falls with the level or stays below 1e-6",
                        std::abs(leaks[k + 1]) < std::abs(leaks[k])
                          || std::abs(leaks[k + 1]) < 1e-6);
    }
  ifem_tests::check_close("relative drag error at the finest level",
                          errors.back(),
                          0.,
                          max_error);
  ifem_tests::check_close("leak fraction at the finest level",
                          leaks.back(),
                          0.,
                          max_leak);
  return ifem_tests::exit_code();
}
