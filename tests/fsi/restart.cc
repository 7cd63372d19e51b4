// Checkpoint/restart of the FSI driver (Output/Checkpoint interval,
// Output/Restart): the disc in the cavity (prm/disc_in_cavity.prm, the
// argument) on a coarse mesh, explicit coupling with Heun's update (the
// step needs v_s^n and v_s^{n-1}: the lagged inertia), direct solver:
//   (a) 12 steps in one run;
//   (b) 6 steps with a checkpoint every 3 steps (the one at 6 overwrites
//       the one at 3), then a restart to 12 in the same Output directory;
//   (c) the same as (b) with Coupling scheme = semi-implicit, against its
//       own uninterrupted run.
// statistics.csv of (b) must equal that of (a) in every column but the wall
// time, to 1e-9 relative (the restart repeats the same operations on the
// same data), with one row per step 0..12.
//   (d) a checkpoint of another number of ranks (the solids' DoF order
//       depends on it) is refused, naming the file and both counts: the
//       ranks line of (b)'s checkpoint is changed to one more rank.
//   restart PRM
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using ifem_tests::read_csv;

namespace
{
  void
  run(const std::string                                      &text,
      const std::vector<std::pair<std::string, std::string>> &extra)
  {
    std::vector<std::pair<std::string, std::string>> overrides
      = {{"Mesh/Global refinements", "4"},
         {"disc/Mesh/Global refinements", "2"},
         {"Time stepping/Time step", "0.02"},
         {"Output/Write fields", "false"},
         // a kept Jacobian is not part of the fluid's checkpoint
         {"Nonlinear solver/Jacobian reuse", "0"}};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    ParameterHandler prm;
    ifem_tests::run_quietly<2>(prm, text, overrides);
  }

  void
  compare(const std::string &full, const std::string &restarted)
  {
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    auto a = read_csv(full + "/statistics.csv");
    auto b = read_csv(restarted + "/statistics.csv");
    ifem_tests::check(full + ": 13 rows", a["step"].size() == 13);
    ifem_tests::check(restarted + ": 13 rows", b["step"].size() == 13);
    ifem_tests::check(restarted + ": same columns", a.size() == b.size());
    double max_rel = 0;
    for (const auto &[name, values] : a)
      {
        if (name == "wall_time")
          continue;
        const auto &other = b[name];
        ifem_tests::check(restarted + ": column " + name,
                          other.size() == values.size());
        double scale = 0;
        for (const double x : values)
          scale = std::max(scale, std::abs(x));
        for (unsigned int i = 0; i < values.size() && i < other.size(); ++i)
          max_rel = std::max(max_rel,
                             std::abs(values[i] - other[i]) / (scale + 1e-300));
      }
    std::cout << restarted << ": max relative difference to " << full
              << " (all columns but wall_time) "
              << (max_rel < 1e-12 ? std::string("< 1e-12")
                                  : std::to_string(max_rel))
              << std::endl;
    ifem_tests::check_close(restarted + " = " + full, max_rel, 0, 1e-9);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    return 1;
  const std::string text = ifem::read_file(argv[1]);
  for (const std::string scheme : {"explicit", "semi-implicit"})
    {
      const std::string full = "full-" + scheme, part = "restarted-" + scheme;
      run(text,
          {{"Output/Output directory", full},
           {"FSI/Coupling scheme", scheme},
           {"Time stepping/End time", "0.24"}});
      run(text,
          {{"Output/Output directory", part},
           {"FSI/Coupling scheme", scheme},
           {"Time stepping/End time", "0.12"},
           {"Output/Checkpoint interval", "3"}});
      run(text,
          {{"Output/Output directory", part},
           {"FSI/Coupling scheme", scheme},
           {"Time stepping/End time", "0.24"},
           {"Output/Restart", "true"}});
      compare(full, part);
    }

  const unsigned int n_ranks  = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const std::string  fsi_file = "restarted-explicit/checkpoint.fsi";
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ifstream      in(fsi_file);
      std::ostringstream text_out;
      std::string        line;
      bool               found = false;
      while (std::getline(in, line))
        {
          if (line == "ranks " + std::to_string(n_ranks))
            {
              line  = "ranks " + std::to_string(n_ranks + 1);
              found = true;
            }
          text_out << line << "\n";
        }
      in.close();
      ifem_tests::check("the checkpoint names its number of ranks", found);
      std::ofstream(fsi_file) << text_out.str();
    }
  MPI_Barrier(MPI_COMM_WORLD);
  std::string message;
  try
    {
      run(text,
          {{"Output/Output directory", "restarted-explicit"},
           {"Time stepping/End time", "0.3"},
           {"Output/Restart", "true"}});
    }
  catch (const ifem::InputError &e)
    {
      message = e.what();
    }
  const bool named = message.find("checkpoint.fsi") != std::string::npos
                     && message.find(std::to_string(n_ranks + 1) + " rank(s)")
                          != std::string::npos;
  std::cout << "restart from a checkpoint of another number of ranks: "
            << (named ? "refused, naming the file and the ranks"
                      : "NOT refused")
            << std::endl;
  std::cerr << message << std::endl;
  ifem_tests::check("a checkpoint of other ranks is refused", named);
  return ifem_tests::exit_code();
}
