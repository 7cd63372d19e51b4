// The FSI driver's field series across a restart, in both output formats:
// the disc in the cavity (prm/disc_in_cavity.prm, the argument) with an
// electric field (electrodes on the walls 2 and 3) on a coarse mesh, dt
// 0.02, output every step, 2 steps with a checkpoint at 2, then a restart
// to 4 steps in the same Output directory.
//   - Output format = hdf5: exactly solution-0000.h5 ... solution-0004.h5,
//     disc/solid-0000.h5 ... disc/solid-0004.h5 and electric_field_0000.h5
//     ... electric_field_0004.h5 (one per output step whatever the number
//     of ranks), no .vtu; solution.xdmf, disc/solid.xdmf and
//     electric_field.xdmf list the 5 steps at t = 0, 0.02, ..., 0.08, each
//     data item an existing data set of the stated dimensions, the first 3
//     as the run before the restart wrote them;
//   - Output format = vtu: solution.pvd, disc/solid.pvd and
//     electric_field.pvd list the 5 steps at their times.
//   hdf5_restart PRM
#include <ifem/base/parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <tuple>

#include "../hdf5_files.h"
#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  void
  run(const std::string &text,
      const std::string &format,
      const Overrides   &extra)
  {
    Overrides overrides = {{"Mesh/Global refinements", "4"},
                           {"disc/Mesh/Global refinements", "2"},
                           {"Time stepping/Time step", "0.02"},
                           {"Output/Output interval", "1"},
                           {"Output/Output format", format},
                           {"Output/Output directory", format}};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    ParameterHandler prm;
    ifem_tests::run_quietly<2>(prm, text, overrides);
  }

  /** The times of the steps of a .pvd file. */
  std::vector<double>
  pvd_times(const std::string &filename)
  {
    std::ifstream       in(filename);
    std::vector<double> times;
    for (std::string line; std::getline(in, line);)
      {
        const auto at = line.find("timestep=\"");
        if (at != std::string::npos)
          times.push_back(std::stod(line.substr(at + 10)));
      }
    return times;
  }

  bool
  same_times(const std::vector<double> &a, const std::vector<double> &b)
  {
    bool same = a.size() == b.size();
    for (unsigned int i = 0; same && i < a.size(); ++i)
      same = std::abs(a[i] - b[i]) < 1e-12;
    return same;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    return 1;
  const std::string text = ifem::read_file(argv[1])
                           + "subsection Electric field\n"
                             "  set Electrodes = 2 : 1, 3 : 0\n"
                             "end\n";
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::vector<double> times = {0, 0.02, 0.04, 0.06, 0.08};
  for (const std::string format : {"hdf5", "vtu"})
    {
      run(text,
          format,
          {{"Time stepping/End time", "0.04"},
           {"Output/Checkpoint interval", "2"}});
      const auto fluid_before
        = ifem_tests::read_xdmf(format + "/solution.xdmf");
      const auto solid_before
        = ifem_tests::read_xdmf(format + "/disc/solid.xdmf");
      const auto electric_before
        = ifem_tests::read_xdmf(format + "/electric_field.xdmf");
      MPI_Barrier(MPI_COMM_WORLD);
      run(text,
          format,
          {{"Time stepping/End time", "0.08"}, {"Output/Restart", "true"}});
      if (!root)
        continue;
      if (format == "vtu")
        {
          bool all = true;
          for (const std::string pvd :
               {"solution.pvd", "disc/solid.pvd", "electric_field.pvd"})
            {
              const bool ok = same_times(pvd_times("vtu/" + pvd), times);
              ifem_tests::check("vtu: " + pvd + " lists every step", ok);
              all = all && ok;
            }
          std::cout << "vtu: solution.pvd, disc/solid.pvd and "
                       "electric_field.pvd across the restart: "
                    << (all ? "5 steps at 0, 0.02, ..., 0.08" : "WRONG STEPS")
                    << std::endl;
          continue;
        }
      ifem_tests::check(
        "hdf5: no .vtu",
        ifem_tests::files_ending_in("hdf5", "vtu").empty()
          && ifem_tests::files_ending_in("hdf5/disc", "vtu").empty());
      for (const auto &[directory, name, separator, before] :
           {std::make_tuple(std::string("hdf5"),
                            std::string("solution"),
                            std::string("-"),
                            fluid_before),
            std::make_tuple(std::string("hdf5/disc"),
                            std::string("solid"),
                            std::string("-"),
                            solid_before),
            std::make_tuple(std::string("hdf5"),
                            std::string("electric_field"),
                            std::string("_"),
                            electric_before)})
        {
          std::vector<std::string> expected, files;
          for (unsigned int s = 0; s < times.size(); ++s)
            expected.push_back(name + separator + Utilities::int_to_string(s, 4)
                               + ".h5");
          for (const auto &f : ifem_tests::files_ending_in(directory, ".h5"))
            if (f.rfind(name + separator, 0) == 0)
              files.push_back(f);
          const std::string what = "hdf5: " + name + ": ";
          ifem_tests::check(what + "one .h5 per output step",
                            files == expected);
          const auto steps
            = ifem_tests::read_xdmf(directory + "/" + name + ".xdmf");
          bool listed = steps.size() == times.size();
          for (unsigned int s = 0; listed && s < steps.size(); ++s)
            listed = std::abs(steps[s].time - times[s]) < 1e-12
                     && !steps[s].items.empty()
                     && steps[s].items[0].file == expected[s];
          std::cout << what << name << ".xdmf across the restart: "
                    << (listed ? "5 steps at 0, 0.02, ..., 0.08"
                               : "WRONG STEPS")
                    << std::endl;
          ifem_tests::check(what + "the .xdmf lists every step", listed);
          ifem_tests::check(what + "its items are data sets of the h5 files",
                            ifem_tests::xdmf_items_exist(directory, steps));
          bool kept = before.size() == 3 && steps.size() >= 3;
          for (unsigned int s = 0; kept && s < 3; ++s)
            kept = before[s].text == steps[s].text;
          ifem_tests::check(what + "the steps before the restart as written",
                            kept);
        }
    }
  return ifem_tests::exit_code();
}
