// Normal and sickle red blood cells through a contraction (2d; the paper's
// Figs. 14-15, section 3.6.6):
//   rbc_contraction NORMAL_PRM --sickle SICKLE_PRM [--end T] [--last f]
//                   [--throat x] [--ratio r] [--every e] [--set ...]
// runs prm/rbc_contraction.prm (deformable cells, group rbc) and
// prm/rbc_contraction_sickle.prm (rigid crescents, group sickle) at the
// same driving pressure, each to the time T (default: the .prm's), with the
// `--set` entries applied to both (a coarser mesh for the test). It prints
// the flow rate flux_out (um^2/s) every e (default 0.5 s) for both, then
// checks:
// - every normal cell's centroid x (rbc_k_x) has passed the throat's end
//   x (default 32 um) by the end of the run (the paper's Fig. 14: the
//   normal cells squeeze through);
// - the sickle case's mean flow rate over the last fraction f (default
//   0.25) of the run is below r (default 0.5) times the normal case's (the
//   paper's Fig. 15: the sickle cells block the entrance). r = 0.5: a
//   throat that the cells keep open passes nearly the empty vessel's flow,
//   one plugged by a rigid cell only the leak past it, so "well below" is
//   taken as at most half; a sickle flow within 50 % of the normal one is
//   no blockage.
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  using Columns = std::map<std::string, std::vector<double>>;
  using ifem_tests::option;

  /** The mean of flux_out over the rows with time >= (1 - f) t_end. */
  double
  late_mean_flux(const Columns &c, const double f)
  {
    const auto  &time = ifem_tests::csv_column(c, "time");
    const auto  &flux = ifem_tests::csv_column(c, "flux_out");
    const double from = (1 - f) * time.back();
    double       sum  = 0;
    unsigned int n    = 0;
    for (unsigned int k = 0; k < time.size(); ++k)
      if (time[k] >= from - 1e-12)
        {
          sum += flux[k];
          ++n;
        }
    return n > 0 ? sum / n : 0;
  }

  /** The number of copies NAME_1, NAME_2, ... with a column NAME_k_x. */
  unsigned int
  n_copies(const Columns &c, const std::string &name)
  {
    unsigned int n = 0;
    while (c.count(name + "_" + std::to_string(n + 1) + "_x") > 0)
      ++n;
    return n;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 4)
    {
      std::cerr << "usage: rbc_contraction NORMAL_PRM --sickle SICKLE_PRM "
                   "[--end T] [--last f] [--throat x] [--ratio r] "
                   "[--every e] [--set ...]"
                << std::endl;
      return 1;
    }
  const bool   root    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  auto         options = ifem_tests::parse_options(argc, argv);
  const double last    = option(options, "--last", 0.25);
  const double throat  = option(options, "--throat", 32.);
  const double ratio   = option(options, "--ratio", 0.5);
  const double every   = option(options, "--every", 0.5);
  auto        &o       = options.overrides;
  if (!options["--end"].empty())
    o.emplace_back("Time stepping/End time", options["--end"].back());

  const std::string normal_prm = argv[1];
  const std::string sickle_prm
    = options["--sickle"].empty() ? std::string() : options["--sickle"].back();
  ifem_tests::check("--sickle PRM given", !sickle_prm.empty());
  const auto normal = ifem_tests::run_prm_file(normal_prm, o, true);
  const auto sickle = sickle_prm.empty()
                        ? Columns()
                        : ifem_tests::run_prm_file(sickle_prm, o, true);
  if (!root || normal.empty() || sickle.empty())
    return ifem_tests::exit_code();

  std::cout << std::setprecision(5) << "t (s)   flux_out normal   sickle "
            << "(um^2/s)" << std::endl;
  const auto &tn   = ifem_tests::csv_column(normal, "time");
  const auto &qn   = ifem_tests::csv_column(normal, "flux_out");
  const auto &ts   = ifem_tests::csv_column(sickle, "time");
  const auto &qs   = ifem_tests::csv_column(sickle, "flux_out");
  double      next = 0;
  for (unsigned int k = 0; k < std::min(tn.size(), ts.size()); ++k)
    if (tn[k] >= next - 1e-9 || k + 1 == tn.size())
      {
        std::cout << std::setw(6) << tn[k] << "  " << std::setw(10) << qn[k]
                  << "  " << std::setw(10) << qs[k] << std::endl;
        next += every;
      }

  const unsigned int n = n_copies(normal, "rbc");
  ifem_tests::check("normal cells found", n > 0);
  for (unsigned int k = 1; k <= n; ++k)
    {
      const auto &x
        = ifem_tests::csv_column(normal, "rbc_" + std::to_string(k) + "_x");
      const auto first = std::find_if(x.begin(), x.end(), [&](double v) {
        return v > throat;
      });
      std::cout << "normal cell " << k << ": centroid x " << x.front() << " -> "
                << x.back() << " um";
      if (first != x.end())
        std::cout << ", past x = " << throat
                  << " at t = " << tn[first - x.begin()] << " s";
      std::cout << std::endl;
      ifem_tests::check("normal cell " + std::to_string(k)
                          + " passes the throat",
                        x.back() > throat);
    }
  const unsigned int m = n_copies(sickle, "sickle");
  for (unsigned int k = 1; k <= m; ++k)
    {
      const auto &x
        = ifem_tests::csv_column(sickle, "sickle_" + std::to_string(k) + "_x");
      std::cout << "sickle cell " << k << ": centroid x " << x.front() << " -> "
                << x.back() << " um" << std::endl;
    }

  const double mean_normal = late_mean_flux(normal, last);
  const double mean_sickle = late_mean_flux(sickle, last);
  std::cout << "mean flux_out over the last " << last << " of the run: normal "
            << mean_normal << ", sickle " << mean_sickle << " um^2/s, ratio "
            << mean_sickle / mean_normal << std::endl;
  ifem_tests::check("sickle flow rate < " + std::to_string(ratio)
                      + " x the normal one",
                    mean_sickle < ratio * mean_normal);
  return ifem_tests::exit_code();
}
