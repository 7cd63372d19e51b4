// Checkpoint/restart of the fluid driver (Output/Checkpoint interval,
// Output/Restart; NavierStokes::save/load): DFG 2D-2 on a coarse mesh with a
// local refinement box (hanging nodes), BDF2, during the inflow ramp (time-
// dependent Dirichlet data), direct solver:
//   (a) N steps in one run;
//   (b) N/2 steps with a checkpoint every N/4 steps (the last one, at N/2,
//       overwrites the first), then a restart to N in the same Output
//       directory.
// The statistics.csv of (b) must equal that of (a) in every column but the
// wall time, to 1e-9 relative (they are identical up to round-off of the
// same operations: the restart continues bit-for-bit), with one row per
// step.
//   (c) a restart with another time step (tests/fluid/restart_new_dt.prm:
//       u = (t, 0) everywhere, which BDF2 reproduces exactly at any step
//       ratio): dt 0.1 to t = 0.3, then dt 0.05 to t = 0.5 in the same
//       Output directory. Every row's probe u must equal its time, to 1e-9,
//       and solution.pvd must list the field files at their own times.
//   restart DFG_PRM NEW_DT_PRM
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "run_prm.h"

using namespace dealii;

using ifem_tests::read_csv;

using ifem_tests::Overrides;
using ifem_tests::run_fluid_prm;

void
run(const std::string &prm_file, const Overrides &extra)
{
  Overrides overrides
    = {{"Mesh/Global refinements", "1"},
       {"Mesh/Local refinement boxes", "0.1,0.1 : 0.4,0.3 : 1"},
       {"Time stepping/Time step", "0.02"},
       {"Output/Write fields", "false"},
       // A kept Jacobian is not part of the checkpoint (a restart starts
       // with a new one, which changes the Newton iterates below the
       // tolerance), so bit-for-bit needs a new Jacobian every iteration.
       {"Nonlinear solver/Jacobian reuse", "0"}};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  run_fluid_prm(prm_file, overrides);
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (argc < 3)
    return 1;
  const std::string prm        = argv[1];
  const std::string new_dt_prm = argv[2];

  // (a) 12 steps at once.
  run(prm,
      {{"Output/Output directory", "full"},
       {"Time stepping/End time", "0.24"}});
  // (b) 6 steps with checkpoints every 3 steps, then a restart to 12.
  run(prm,
      {{"Output/Output directory", "restarted"},
       {"Time stepping/End time", "0.12"},
       {"Output/Checkpoint interval", "3"}});
  run(prm,
      {{"Output/Output directory", "restarted"},
       {"Time stepping/End time", "0.24"},
       {"Output/Restart", "true"}});

  // (c) dt 0.1 to t = 0.3, then dt 0.05 to t = 0.5.
  run_fluid_prm(new_dt_prm, {});
  run_fluid_prm(new_dt_prm,
                {{"Time stepping/Time step", "0.05"},
                 {"Time stepping/End time", "0.5"},
                 {"Output/Restart", "true"}});

  if (root)
    {
      auto a = read_csv("full/statistics.csv");
      auto b = read_csv("restarted/statistics.csv");
      ifem_tests::check("12 rows in the full run", a["step"].size() == 12);
      ifem_tests::check("12 rows after the restart", b["step"].size() == 12);
      ifem_tests::check("same columns", a.size() == b.size());
      double max_rel = 0;
      for (const auto &[name, values] : a)
        {
          if (name == "wall_time")
            continue;
          const auto &other = b[name];
          ifem_tests::check("column " + name + " complete",
                            other.size() == values.size());
          for (unsigned int i = 0; i < values.size() && i < other.size(); ++i)
            max_rel = std::max(max_rel,
                               std::abs(values[i] - other[i])
                                 / std::max(std::abs(values[i]), 1e-3));
        }
      std::cout << "statistics.csv of 12 steps vs 6 + restart + 6: "
                << (max_rel <= 1e-9 ? "equal to 1e-9" : "DIFFERENT")
                << std::endl;
      std::cerr << "max relative difference " << max_rel << std::endl;
      ifem_tests::check_close("restart = uninterrupted run", max_rel, 0, 1e-9);

      auto c = read_csv("new-dt/statistics.csv");
      ifem_tests::check("3 + 4 rows across the change of dt",
                        c["step"].size() == 7);
      ifem_tests::check_close("last time", c["time"].back(), 0.5, 1e-12);
      double max_error = 0;
      for (unsigned int i = 0; i < c["time"].size(); ++i)
        for (const std::string probe : {"centre_u", "corner_u"})
          max_error = std::max(max_error, std::abs(c[probe][i] - c["time"][i]));
      std::cout << "u = (t, 0) across dt 0.1 -> 0.05: "
                << (max_error <= 1e-9 ? "exact to 1e-9" : "NOT EXACT")
                << std::endl;
      std::cerr << "max |u - t| " << max_error << std::endl;
      ifem_tests::check_close("u = t across the change of dt",
                              max_error,
                              0,
                              1e-9);

      std::ifstream       pvd("new-dt/solution.pvd");
      std::string         line;
      std::vector<double> times;
      while (std::getline(pvd, line))
        {
          const auto at = line.find("timestep=\"");
          if (at != std::string::npos)
            times.push_back(std::stod(line.substr(at + 10)));
        }
      const std::vector<double> expected
        = {0, 0.1, 0.2, 0.3, 0.35, 0.4, 0.45, 0.5};
      bool same = times.size() == expected.size();
      for (unsigned int i = 0; same && i < times.size(); ++i)
        same = std::abs(times[i] - expected[i]) < 1e-12;
      std::cout << "solution.pvd across the change of dt: "
                << (same ? "0, 0.1, 0.2, 0.3, 0.35, ..., 0.5" : "WRONG TIMES")
                << std::endl;
      ifem_tests::check("solution.pvd times across the change of dt", same);
    }
  return ifem_tests::exit_code();
}
