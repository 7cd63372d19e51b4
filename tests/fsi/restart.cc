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
//   (d) a checkpoint of another number of ranks written in that run's own
//       solid DoF order (the files before the line 'order
//       rank-independent') is refused, naming the file and both counts:
//       (b)'s checkpoint without that line and with one more rank.
//   (e) with SHARED and FLAG_PRM (prm/turek_hron_fsi1.prm): the 1-rank run
//       leaves in SHARED 10 steps of FSI1 on a coarse fluid mesh and the
//       checkpoint of its first 5; the 2-rank run (a ctest fixture after
//       it) continues that checkpoint to 10 steps on 2 ranks and compares
//       with the 1-rank run to 1e-8 relative (1 and 2 ranks differ in the
//       order of sums); columns below 1e-6 (the transfer balance checks,
//       round-off of 1e-12 and less) to 1e-14 absolute. The 2-rank run
//       also leaves in SHARED the checkpoint of 5 steps on 2 ranks;
//   (f) with the argument 'from-2-ranks' (a ctest fixture after (e)'s
//       2-rank run), on 1 rank only: that checkpoint continued to 10
//       steps, against the uninterrupted 1-rank run, as in (e).
//   restart PRM [SHARED FLAG_PRM [from-2-ranks]]
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <filesystem>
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
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  // a kept Jacobian is not part of the fluid's checkpoint
  const Overrides disc_case = {{"Mesh/Global refinements", "4"},
                               {"disc/Mesh/Global refinements", "2"},
                               {"Time stepping/Time step", "0.02"},
                               {"Output/Write fields", "false"},
                               {"Nonlinear solver/Jacobian reuse", "0"}};
  // FSI1 on a coarse fluid mesh: unlike the disc's, the flag's DoFs are
  // numbered differently on 1 and 2 ranks (checked: read in the writing
  // run's order, the restart's drag is 5 % off in its first step).
  const Overrides flag_case = {{"Mesh/Global refinements", "1"},
                               {"Mesh/Local refinement boxes", ""},
                               {"Output/Write fields", "false"},
                               {"Nonlinear solver/Jacobian reuse", "0"}};

  void
  run(const std::string &text,
      const Overrides   &extra,
      const Overrides   &base = disc_case)
  {
    Overrides overrides = base;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    ParameterHandler prm;
    ifem_tests::run_quietly<2>(prm, text, overrides);
  }

  // Each column's differences relative to max(its largest value, floor):
  // with a floor, columns of round-off (the transfer balance checks, zero
  // in exact arithmetic) are compared absolutely.
  void
  compare(const std::string &full,
          const std::string &restarted,
          const double       tolerance = 1e-9,
          const double       floor     = 0,
          const unsigned int rows      = 13)
  {
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    auto              a = read_csv(full + "/statistics.csv");
    auto              b = read_csv(restarted + "/statistics.csv");
    const std::string n = std::to_string(rows) + " rows";
    ifem_tests::check(full + ": " + n, a["step"].size() == rows);
    ifem_tests::check(restarted + ": " + n, b["step"].size() == rows);
    ifem_tests::check(restarted + ": same columns", a.size() == b.size());
    double max_rel = 0;
    for (const auto &[name, values] : a)
      {
        if (name == "wall_time")
          continue;
        const auto &other = b[name];
        ifem_tests::check(restarted + ": column " + name,
                          other.size() == values.size());
        double scale = floor;
        for (const double x : values)
          scale = std::max(scale, std::abs(x));
        for (unsigned int i = 0; i < values.size() && i < other.size(); ++i)
          max_rel = std::max(max_rel,
                             std::abs(values[i] - other[i]) / (scale + 1e-300));
      }
    std::cout << restarted << ": max relative difference to " << full
              << " (all columns but wall_time) "
              << (max_rel < 1e-12 ? std::string("< 1e-12")
                                  : (max_rel < 1e-8 ? std::string("< 1e-8")
                                                    : std::to_string(max_rel)))
              << std::endl;
    ifem_tests::check_close(restarted + " = " + full, max_rel, 0, tolerance);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    return 1;
  const std::string  text    = ifem::read_file(argv[1]);
  const std::string  shared  = argc > 3 ? argv[2] : "";
  const std::string  flag    = argc > 3 ? ifem::read_file(argv[3]) : "";
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const auto copy = [root](const std::string &from, const std::string &to) {
    if (root)
      {
        std::filesystem::remove_all(to);
        std::filesystem::copy(from,
                              to,
                              std::filesystem::copy_options::recursive);
      }
    MPI_Barrier(MPI_COMM_WORLD);
  };
  if (argc > 4 && std::string(argv[4]) == "from-2-ranks")
    {
      copy(shared + "/part-2-ranks", "from-2-ranks");
      run(flag,
          {{"Output/Output directory", "from-2-ranks"},
           {"Time stepping/End time", "0.4"},
           {"Output/Restart", "true"}},
          flag_case);
      compare(shared + "/full", "from-2-ranks", 1e-8, 1e-6, 11);
      return ifem_tests::exit_code();
    }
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

  // (e) FSI1, 10 steps of dt 0.04: on 1 rank uninterrupted and 5 steps with
  // a checkpoint into SHARED, continued on more ranks.
  if (!shared.empty() && n_ranks == 1)
    {
      std::filesystem::create_directories(shared);
      run(flag,
          {{"Output/Output directory", shared + "/full"},
           {"Time stepping/End time", "0.4"}},
          flag_case);
      run(flag,
          {{"Output/Output directory", shared + "/part"},
           {"Time stepping/End time", "0.2"},
           {"Output/Checkpoint interval", "5"}},
          flag_case);
    }
  if (!shared.empty() && n_ranks > 1)
    {
      copy(shared + "/part", "cross-ranks");
      run(flag,
          {{"Output/Output directory", "cross-ranks"},
           {"Time stepping/End time", "0.4"},
           {"Output/Restart", "true"}},
          flag_case);
      compare(shared + "/full", "cross-ranks", 1e-8, 1e-6, 11);
      run(flag,
          {{"Output/Output directory", shared + "/part-2-ranks"},
           {"Time stepping/End time", "0.2"},
           {"Output/Checkpoint interval", "5"}},
          flag_case);
    }

  const std::string fsi_file = "restarted-explicit/checkpoint.fsi";
  if (root)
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
          if (line == "order rank-independent")
            continue;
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
