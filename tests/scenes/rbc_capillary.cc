// A cell squeezing through a capillary (3d; the paper's Figs. 16-17,
// section 3.6.7):
//   rbc_capillary PRM [--throat a,b] [--wide x] [--rise r] [--volume v]
//                 [--cavity 0|1] [--pass 0|1] [--every e] [--set ...]
// runs prm/rbc_capillary_3d.prm (with the `--set` entries: a coarser mesh
// for the test), prints the driving pressure dp, the flow rate, the cell's
// centre and its enclosed volume every e (default 0.01 s), then checks:
// - the cell's centre enters the throat [a, b] (default 16, 26 um), and
//   with --pass 1 leaves it (x > b) by the end of the run;
// - the driving pressure rises while the cell is in the throat: its
//   maximum there is at least r (default 1.3) times dp when the cell's
//   centre passes x (default 10 um) in the wide tube, the flow settled
//   (the paper's Fig. 17: the pressure rises several-fold while the cell
//   squeezes through);
// - the cell's volume, the cavity's and the membrane's together (the
//   volume inside the outer surface), stays within v (default 0.01) of
//   its initial value at every step.
// `cell_enclosed_volume` is the volume inside the outer surface (the
// .prm's `Enclosed volume boundaries = 1`), or with --cavity 1 the
// cavity's (boundary 0); the cavity's or the cell's volume is then the
// difference to or the sum with the membrane's `cell_volume`.
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "../tests.h"
#include "common.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    {
      std::cerr << "usage: rbc_capillary PRM [--throat a,b] [--rise r] "
                   "[--volume v] [--cavity 0|1] [--every e] [--set ...]"
                << std::endl;
      return 1;
    }
  const bool   root    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  auto         options = ifem_tests::parse_options(argc, argv);
  const double rise    = ifem_tests::option(options, "--rise", 1.3);
  const double bound   = ifem_tests::option(options, "--volume", 0.01);
  const double every   = ifem_tests::option(options, "--every", 0.01);
  const double wide    = ifem_tests::option(options, "--wide", 10.);
  const bool   pass    = ifem_tests::option(options, "--pass", 0.) != 0.;
  const bool   cavity  = ifem_tests::option(options, "--cavity", 0.) != 0.;
  double       a = 16, b = 26;
  if (!options["--throat"].empty())
    {
      const auto ab = Utilities::string_to_double(
        Utilities::split_string_list(options["--throat"].back()));
      a = ab.at(0);
      b = ab.at(1);
    }
  const auto c = ifem_tests::run_prm_file(argv[1], options.overrides, true);
  if (!root || c.empty())
    return ifem_tests::exit_code();

  const auto &t  = ifem_tests::csv_column(c, "time");
  const auto &dp = ifem_tests::csv_column(c, "dp");
  const auto &q  = ifem_tests::csv_column(c, "flux_out");
  const auto &x  = ifem_tests::csv_column(c, "cell_x");
  const auto &Ve = ifem_tests::csv_column(c, "cell_enclosed_volume");
  const auto &Vm = ifem_tests::csv_column(c, "cell_volume");
  // the cell's (inside the outer surface) and the cavity's volume
  std::vector<double> Vc(t.size()), Vv(t.size());
  for (unsigned int k = 0; k < t.size(); ++k)
    {
      Vc[k] = cavity ? Ve[k] + Vm[k] : Ve[k];
      Vv[k] = cavity ? Ve[k] : Ve[k] - Vm[k];
    }
  std::cout << std::setprecision(5)
            << "t (s)    dp (Pa)   flux_out (um^3/s)   cell x (um)   "
               "cell dV/V   cavity dV/V"
            << std::endl;
  double next = 0;
  for (unsigned int k = 1; k < t.size(); ++k)
    if (t[k] >= next - 1e-9 || k + 1 == t.size())
      {
        std::cout << std::setw(7) << t[k] << "  " << std::setw(8) << dp[k]
                  << "  " << std::setw(10) << q[k] << "  " << std::setw(8)
                  << x[k] << "  " << std::setw(11) << Vc[k] / Vc[0] - 1 << "  "
                  << std::setw(11) << Vv[k] / Vv[0] - 1 << std::endl;
        next += every;
      }

  double dp_throat = 0, dV_max = 0, dM_max = 0, dC_max = 0, dp_wide = 0;
  for (unsigned int k = 1; k < t.size(); ++k)
    {
      if (dp_wide == 0 && x[k] >= wide)
        dp_wide = dp[k];
      if (x[k] >= a && x[k] <= b)
        dp_throat = std::max(dp_throat, dp[k]);
      dV_max = std::max(dV_max, std::abs(Vv[k] / Vv[0] - 1));
      dM_max = std::max(dM_max, std::abs(Vm[k] / Vm[0] - 1));
      dC_max = std::max(dC_max, std::abs(Vc[k] / Vc[0] - 1));
    }
  std::cout << "dp with the cell at x = " << wide << ": " << dp_wide
            << " Pa, max in the throat " << dp_throat << " Pa (x "
            << dp_throat / dp_wide << "); max |dV/V| cell " << dC_max
            << ", cavity " << dV_max << ", membrane " << dM_max << std::endl;
  ifem_tests::check("the cell enters the throat (x > " + std::to_string(a)
                      + ")",
                    x.back() > a);
  if (pass)
    ifem_tests::check("the cell passes the throat (x > " + std::to_string(b)
                        + ")",
                      x.back() > b);
  ifem_tests::check("the cell reaches x = " + std::to_string(wide),
                    dp_wide > 0);
  ifem_tests::check("dp rises by " + std::to_string(rise) + " x in the throat",
                    dp_throat >= rise * dp_wide);
  ifem_tests::check("the cell's volume within the bound", dC_max <= bound);
  return ifem_tests::exit_code();
}
