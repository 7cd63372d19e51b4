// The fluid's hdf5 output (Output/Output format = hdf5) across a restart:
// tests/fluid/restart_new_dt.prm (u = (t, 0) everywhere, exact in BDF2 and
// Q1) with dt 0.1 to t = 0.3 and a checkpoint there, then a restart with dt
// 0.05 to t = 0.5 in the same Output directory.
//   - exactly solution-0000.h5 ... solution-0007.h5 (one per output step,
//     whatever the number of ranks) and no .vtu/.pvtu/.pvd;
//   - solution.xdmf lists the 8 steps at t = 0, 0.1, 0.2, 0.3, 0.35, ...,
//     0.5, each data item an existing data set of the stated dimensions,
//     and its first 4 steps as the run before the restart wrote them;
//   - every step has 4 nodes per cell (64 cells), velocity = (t, 0) at
//     each: t rounded to single precision (the precision of deal.II's
//     patches) to 1e-12, and the subdomain ids of the ranks.
//   hdf5_restart PRM
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <iostream>

#include "../hdf5_files.h"
#include "../tests.h"
#include "run_prm.h"

using namespace dealii;

using ifem_tests::Overrides;
using ifem_tests::run_fluid_prm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  if (argc < 2)
    return 1;
  const std::string  prm     = argv[1];
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
  const Overrides    hdf5
    = {{"Output/Output format", "hdf5"}, {"Output/Output directory", "hdf5"}};
  run_fluid_prm(prm, hdf5);
  const auto before = ifem_tests::read_xdmf("hdf5/solution.xdmf");
  MPI_Barrier(comm);
  Overrides restart = hdf5;
  restart.insert(restart.end(),
                 {{"Time stepping/Time step", "0.05"},
                  {"Time stepping/End time", "0.5"},
                  {"Output/Restart", "true"}});
  run_fluid_prm(prm, restart);
  if (Utilities::MPI::this_mpi_process(comm) != 0)
    return ifem_tests::exit_code();

  std::vector<std::string> expected_files;
  for (unsigned int s = 0; s < 8; ++s)
    expected_files.push_back("solution-" + Utilities::int_to_string(s, 4)
                             + ".h5");
  const auto files = ifem_tests::files_ending_in("hdf5", ".h5");
  std::cout << files.size() << " .h5 files on " << n_ranks << " rank(s)"
            << std::endl;
  ifem_tests::check("one .h5 per output step", files == expected_files);
  ifem_tests::check("no vtu, pvtu or pvd",
                    ifem_tests::files_ending_in("hdf5", "vtu").empty()
                      && ifem_tests::files_ending_in("hdf5", ".pvd").empty());

  const std::vector<double> times = {0, 0.1, 0.2, 0.3, 0.35, 0.4, 0.45, 0.5};
  const auto                steps = ifem_tests::read_xdmf("hdf5/solution.xdmf");
  bool                      listed = steps.size() == times.size();
  for (unsigned int s = 0; listed && s < steps.size(); ++s)
    listed = std::abs(steps[s].time - times[s]) < 1e-12
             && !steps[s].items.empty()
             && steps[s].items[0].file == expected_files[s];
  std::cout << "solution.xdmf across the restart: "
            << (listed ? "8 steps at 0, 0.1, 0.2, 0.3, 0.35, ..., 0.5"
                       : "WRONG STEPS")
            << std::endl;
  ifem_tests::check("solution.xdmf lists every step at its time", listed);
  ifem_tests::check("solution.xdmf items are data sets of the h5 files",
                    ifem_tests::xdmf_items_exist("hdf5", steps));
  bool kept = before.size() == 4 && steps.size() >= 4;
  for (unsigned int s = 0; kept && s < 4; ++s)
    kept = before[s].text == steps[s].text;
  ifem_tests::check("the steps before the restart as that run wrote them",
                    kept);

  double max_u = 0, max_subdomain = 0;
  bool   sizes = true;
  for (unsigned int s = 0; s < expected_files.size(); ++s)
    {
      const std::string h5    = "hdf5/" + expected_files[s];
      const auto        nodes = ifem_tests::read_h5(h5, "nodes");
      const auto        u     = ifem_tests::read_h5(h5, "velocity");
      const auto        rank  = ifem_tests::read_h5(h5, "subdomain");
      if (nodes.n_rows() != 64 * 4 || u.n_rows() != nodes.n_rows()
          || u.n_columns() < 2 || rank.n_rows() != nodes.n_rows())
        {
          sizes = false;
          continue;
        }
      const double t = static_cast<float>(times[s]);
      for (std::size_t i = 0; i < u.n_rows(); ++i)
        {
          max_u = std::max({max_u, std::abs(u(i, 0) - t), std::abs(u(i, 1))});
          max_subdomain = std::max(max_subdomain, rank(i, 0));
        }
    }
  std::cerr << "max |u - (float(t), 0)| " << max_u << ", max subdomain "
            << max_subdomain << std::endl;
  ifem_tests::check("4 nodes per cell in every step", sizes);
  ifem_tests::check_close("velocity = (t, 0) at every node", max_u, 0, 1e-12);
  ifem_tests::check_close("subdomain ids of the ranks",
                          max_subdomain,
                          n_ranks - 1.,
                          0);
  return ifem_tests::exit_code();
}
