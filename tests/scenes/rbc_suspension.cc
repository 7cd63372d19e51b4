// The effective viscosity of a red blood cell suspension against the shear
// rate (prm/rbc_suspension_shear.prm, 2d; the paper's Fig. 13, Sec. 3.6.5):
//   rbc_suspension PRM --rate R [--no-potential 1] [--strain S]
//                  [--window-from W] [--strain-step s] [--result FILE]
//                  [--restart 1] [--set ...]
// runs the scene at the shear rate R (1/s; the walls at -+R H / 2) to the
// strain R t = S (default 6) with the time step min(s / R, the .prm's) (s
// default 1/80: at 1/40 the dense suspension's Newton failed at 3 1/s),
// without the interaction terms if --no-potential, with a
// checkpoint every 50 steps (--restart 1 continues from it). It prints
// mu_eff (column mu_eff, Eq. 23) every half strain unit, and its mean,
// scatter (sample standard deviation), least and largest value over the
// strain window [W, S] (W default 2: the packing's start-up is over), and
// appends the line "rate,potential,mean,std,min,max,samples" to FILE.
//   rbc_suspension --check FILE [--half-drop f] [--high-rate-match m]
// reads FILE (the last line per rate and potential counts) and checks the
// paper's shape of Fig. 13 for the runs with the potential:
// - the mean mu_eff falls from each shear rate to the next;
// - the drop from 0.5 to 3 1/s is at least f (default 0.5) of the drop
//   from the lowest to the highest rate;
// - at the highest rate it is within m (default 0.05) of the run without
//   the potential (the aggregation no longer counts).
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

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  using ifem_tests::box_height;
  using ifem_tests::option;

  int
  run(const std::string &prm_file, ifem_tests::Options &options)
  {
    const bool   root   = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const double rate   = option(options, "--rate", 0.25);
    const double strain = option(options, "--strain", 6.);
    const double window = option(options, "--window-from", 2.);
    const double strain_step = option(options, "--strain-step", 1. / 80);
    const bool   potential   = options["--no-potential"].empty();

    // the .prm as the run reads it, for H and dt
    ParameterHandler given;
    ifem_tests::read_fsi_parameters(prm_file, options.overrides, given);
    given.enter_subsection("Time stepping");
    const double prm_dt = given.get_double("Time step");
    given.leave_subsection();
    const double H  = box_height(given);
    const double U0 = rate * H / 2;
    const double dt = std::min(prm_dt, strain_step / rate);

    auto &o     = options.overrides;
    auto  shear = ifem_tests::shear_overrides(U0, dt, strain / rate);
    shear.emplace_back("Output/Checkpoint interval", "50");
    o.insert(o.begin(), shear.begin(), shear.end());
    if (!potential)
      o.insert(o.begin(), {"Interactions/Terms", ""});
    if (!options["--restart"].empty())
      o.emplace_back("Output/Restart", "true");
    if (root)
      std::cout << "gammadot = " << rate << " 1/s, U_0 = " << U0
                << " um/s, dt = " << dt << " s, to gammadot t = " << strain
                << (potential ? ", with" : ", without") << " the potential"
                << std::endl;

    const auto c = ifem_tests::run_prm_file(prm_file, o, true);
    if (!root || c.empty())
      return ifem_tests::exit_code();

    const auto  &time   = ifem_tests::csv_column(c, "time");
    const auto  &mu_eff = ifem_tests::csv_column(c, "mu_eff");
    double       next   = 0;
    unsigned int n      = 0;
    double       sum = 0, sum2 = 0, least = 1e300, most = -1e300;
    for (unsigned int k = 0; k < time.size(); ++k)
      {
        const double s = rate * time[k];
        if (s >= next - 1e-9 || k + 1 == time.size())
          {
            std::cout << "gammadot t = " << std::setw(6) << s
                      << "  t = " << std::setw(8) << time[k]
                      << "  mu_eff = " << mu_eff[k] << std::endl;
            next += 0.5;
          }
        if (s >= window - 1e-9)
          {
            ++n;
            sum += mu_eff[k];
            sum2 += mu_eff[k] * mu_eff[k];
            least = std::min(least, mu_eff[k]);
            most  = std::max(most, mu_eff[k]);
          }
      }
    ifem_tests::check_close("final strain",
                            rate * time.back(),
                            strain,
                            1e-6 + 0.01 * strain);
    ifem_tests::check("samples in the strain window", n > 1);
    if (n < 2)
      return ifem_tests::exit_code();
    const double mean = sum / n;
    const double std_dev
      = std::sqrt(std::max(0., (sum2 - n * mean * mean) / (n - 1)));
    ifem_tests::check("mu_eff is finite", std::isfinite(mean));
    std::cout << std::setprecision(6) << "mu_eff over gammadot t in [" << window
              << ", " << strain << "]: mean " << mean << ", std " << std_dev
              << ", " << least << " to " << most << " (" << n << " steps)"
              << std::endl;
    for (const auto &file : options["--result"])
      {
        const bool    fresh = !std::ifstream(file).good();
        std::ofstream out(file, std::ios::app);
        if (fresh)
          out << "rate,potential,mean,std,min,max,samples\n";
        out << std::setprecision(8) << rate << "," << potential << "," << mean
            << "," << std_dev << "," << least << "," << most << "," << n
            << "\n";
      }
    return ifem_tests::exit_code();
  }

  struct Mean
  {
    double mean, std_dev;
  };

  int
  check(const std::string &file, const ifem_tests::Options &options)
  {
    const double half_drop = option(options, "--half-drop", 0.5);
    const double match     = option(options, "--high-rate-match", 0.05);
    // the last line per (rate, potential)
    std::map<bool, std::map<double, Mean>> curve;
    const auto                             c = ifem_tests::read_csv(file);
    const auto rate = ifem_tests::csv_column(c, "rate");
    const auto pot  = ifem_tests::csv_column(c, "potential");
    const auto mean = ifem_tests::csv_column(c, "mean");
    const auto sd   = ifem_tests::csv_column(c, "std");
    for (unsigned int k = 0; k < rate.size(); ++k)
      curve[pot[k] != 0][rate[k]] = {mean[k], sd[k]};
    for (const bool p : {true, false})
      {
        std::cout << (p ? "with" : "without") << " the potential:";
        for (const auto &[r, m] : curve[p])
          std::cout << "  " << r << ": " << m.mean << " (" << m.std_dev << ")";
        std::cout << std::endl;
      }
    const auto &with = curve[true];
    if (!ifem_tests::check("runs with the potential at 0.5 and 3 1/s and "
                           "at two more rates",
                           with.size() >= 4 && with.count(0.5)
                             && with.count(3.)))
      return ifem_tests::exit_code();
    for (auto it = with.begin(); std::next(it) != with.end(); ++it)
      ifem_tests::check(
        "mu_eff falls from " + ifem_tests::number_text(it->first) + " to "
          + ifem_tests::number_text(std::next(it)->first) + " 1/s ("
          + ifem_tests::number_text(it->second.mean) + " -> "
          + ifem_tests::number_text(std::next(it)->second.mean) + ")",
        std::next(it)->second.mean < it->second.mean);
    const double whole = with.begin()->second.mean - with.rbegin()->second.mean;
    const double mid   = with.at(0.5).mean - with.at(3.).mean;
    std::cout << "drop 0.5 -> 3 1/s: " << mid << " of " << whole << " ("
              << mid / whole << ")" << std::endl;
    ifem_tests::check("the drop from 0.5 to 3 1/s ("
                        + ifem_tests::number_text(mid) + ") is at least "
                        + ifem_tests::number_text(half_drop)
                        + " of the whole drop ("
                        + ifem_tests::number_text(whole) + ")",
                      mid >= half_drop * whole);
    const double top     = with.rbegin()->first;
    const auto   without = curve[false].find(top);
    if (ifem_tests::check("a run without the potential at "
                            + ifem_tests::number_text(top) + " 1/s",
                          without != curve[false].end()))
      {
        const double ratio = with.rbegin()->second.mean / without->second.mean;
        std::cout << "at " << top << " 1/s: with / without the potential "
                  << ratio << std::endl;
        ifem_tests::check_close("mu_eff with / without the potential at "
                                  + ifem_tests::number_text(top) + " 1/s",
                                ratio,
                                1.,
                                match);
      }
    return ifem_tests::exit_code();
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 3)
    {
      std::cerr << "usage: rbc_suspension PRM --rate R [--no-potential 1] "
                   "[--strain S] [--window-from W] [--strain-step s] "
                   "[--result FILE] [--restart 1] [--set ...]\n"
                   "       rbc_suspension --check FILE [--half-drop f] "
                   "[--high-rate-match m]"
                << std::endl;
      return 1;
    }
  if (std::string(argv[1]) == "--check")
    {
      // the options after FILE
      auto options = ifem_tests::parse_options(argc - 1, argv + 1);
      return check(argv[2], options);
    }
  auto options = ifem_tests::parse_options(argc, argv);
  return run(argv[1], options);
}
