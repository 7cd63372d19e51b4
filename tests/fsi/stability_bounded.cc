// Stability edge of a coupling variant (doc/fsi.md, "Stability map"): runs
// an FSI .prm (2d) whose solid NAME starts pre-deformed in a fluid at rest
// and checks that the run stays bounded:
//   test_fsi_stability_bounded FILE.prm --solid NAME [--set a=b]...
//        [--energy BOUND] [--volume BOUND] [--released FRACTION]
// Nothing feeds the solid: its kinetic + strain energy can only fall below
// the initial strain energy E0 (the fluid takes and dissipates the rest),
// so at every step (KE + SE) / E0 <= BOUND (default 1.1: 10 % for the
// scheme's own energy error); |NAME_volume_change| <= BOUND (default 1e-2);
// and, so that "bounded" is not "nothing happened", the strain energy must
// have fallen below FRACTION E0 (default 1: off) at some step. The run must
// reach its End time without a SolverFailure.
#include <ifem/base/exceptions.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    {
      std::cerr << "usage: " << argv[0]
                << " FILE.prm --solid NAME [--set a=b] [--energy r]"
                   " [--volume v] [--released f]"
                << std::endl;
      return 1;
    }
  const auto options = ifem_tests::parse_options(argc, argv);
  const auto last    = [&](const std::string &key, const std::string &value) {
    const auto v = options[key];
    return v.empty() ? value : v.back();
  };
  const std::string solid        = last("--solid", "flag");
  const double      energy_bound = std::stod(last("--energy", "1.1"));
  const double      volume_bound = std::stod(last("--volume", "1e-2"));
  const double      released     = std::stod(last("--released", "1"));
  const auto        columns
    = ifem_tests::run_prm_file(argv[1], options.overrides, true);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  if (columns.empty())
    return ifem_tests::exit_code();
  const auto column = [&](const std::string &name) {
    return ifem_tests::csv_column(columns, name);
  };
  const auto   ke = column(solid + "_kinetic_energy");
  const auto   se = column(solid + "_strain_energy");
  const auto   dv = column(solid + "_volume_change");
  const double e0 = se.front();
  ifem_tests::check("the solid starts pre-deformed (E0 > 0)", e0 > 0);
  double e_max = 0, se_min = 1e300, dv_max = 0;
  for (unsigned int i = 0; i < ke.size() && i < se.size(); ++i)
    {
      e_max  = std::max(e_max, (ke[i] + se[i]) / e0);
      se_min = std::min(se_min, se[i] / e0);
    }
  for (const double v : dv)
    dv_max = std::max(dv_max, std::abs(v));
  std::cout << ke.size() - 1 << " steps; max (KE + SE) / E0 = " << e_max
            << ", min SE / E0 = " << se_min << ", max |dV/V| = " << dv_max
            << std::endl;
  ifem_tests::check("energy bounded by its initial value",
                    e_max <= energy_bound);
  ifem_tests::check("volume change bounded", dv_max <= volume_bound);
  ifem_tests::check("the solid released its strain energy", se_min <= released);
  return ifem_tests::exit_code();
}
