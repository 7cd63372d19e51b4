// Checkpoints of the fluid driver across numbers of ranks: the case of
// tests/fluid/restart.cc (DFG 2D-2, coarse mesh with a local refinement
// box: hanging nodes; BDF2 in the inflow ramp; direct solver).
//   restart_ranks PRM SHARED write: on n ranks, 12 steps into SHARED/n/full
//     and 6 steps with a checkpoint every 3 into SHARED/n/part.
//   restart_ranks PRM SHARED continue: on n ranks, continues the checkpoint
//     of every other number of ranks m in SHARED (1, 2) to 12 steps and
//     compares its statistics.csv with the uninterrupted runs on m and on
//     n ranks: every column but the wall time to 1e-8 relative to the
//     column's largest value (1 and 2 ranks differ in the order of sums;
//     the file has 10 digits), the Newton iterations exactly.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "../tests.h"
#include "run_prm.h"

using namespace dealii;

using ifem_tests::read_csv;

using ifem_tests::Overrides;

namespace
{
  void
  run(const std::string &prm_file, const Overrides &extra)
  {
    Overrides overrides
      = {{"Mesh/Global refinements", "1"},
         {"Mesh/Local refinement boxes", "0.1,0.1 : 0.4,0.3 : 1"},
         {"Time stepping/Time step", "0.02"},
         {"Output/Write fields", "false"},
         {"Nonlinear solver/Jacobian reuse", "0"}};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    ifem_tests::run_fluid_prm(prm_file, overrides);
  }

  void
  compare(const std::string &full, const std::string &continued)
  {
    auto a = read_csv(full + "/statistics.csv");
    auto b = read_csv(continued + "/statistics.csv");
    ifem_tests::check(full + ": 12 rows", a["step"].size() == 12);
    ifem_tests::check(continued + ": 12 rows", b["step"].size() == 12);
    ifem_tests::check(continued + ": same columns", a.size() == b.size());
    double max_rel = 0;
    for (const auto &[name, values] : a)
      {
        if (name == "wall_time")
          continue;
        const auto &other = b[name];
        ifem_tests::check(continued + ": column " + name,
                          other.size() == values.size());
        double scale = 0;
        for (const double x : values)
          scale = std::max(scale, std::abs(x));
        for (unsigned int i = 0; i < values.size() && i < other.size(); ++i)
          {
            max_rel
              = std::max(max_rel,
                         std::abs(values[i] - other[i]) / (scale + 1e-300));
            if (name == "newton_iterations")
              ifem_tests::check(continued + ": Newton iterations of row "
                                  + std::to_string(i),
                                values[i] == other[i]);
          }
      }
    std::cout << continued << " vs " << full << ": "
              << (max_rel <= 1e-8 ? "equal to 1e-8" : "DIFFERENT") << std::endl;
    std::cerr << continued << " vs " << full << ": max relative difference "
              << max_rel << std::endl;
    ifem_tests::check_close(continued + " = " + full, max_rel, 0, 1e-8);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 4)
    return 1;
  const std::string  prm     = argv[1];
  const std::string  shared  = argv[2];
  const std::string  mode    = argv[3];
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string mine = shared + "/" + std::to_string(n_ranks);
  if (mode == "write")
    {
      run(prm,
          {{"Output/Output directory", mine + "/full"},
           {"Time stepping/End time", "0.24"}});
      run(prm,
          {{"Output/Output directory", mine + "/part"},
           {"Time stepping/End time", "0.12"},
           {"Output/Checkpoint interval", "3"}});
      return ifem_tests::exit_code();
    }
  for (const unsigned int m : {1u, 2u})
    {
      if (m == n_ranks)
        continue;
      const std::string other     = shared + "/" + std::to_string(m);
      const std::string continued = "from-" + std::to_string(m) + "-ranks";
      if (root)
        {
          std::filesystem::remove_all(continued);
          std::filesystem::copy(other + "/part",
                                continued,
                                std::filesystem::copy_options::recursive);
        }
      MPI_Barrier(MPI_COMM_WORLD);
      run(prm,
          {{"Output/Output directory", continued},
           {"Time stepping/End time", "0.24"},
           {"Output/Restart", "true"}});
      if (root)
        {
          compare(other + "/full", continued);
          compare(mine + "/full", continued);
        }
    }
  return ifem_tests::exit_code();
}
