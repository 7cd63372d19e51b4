// Runs an FSI .prm (as build/ifem does, 2d) and checks columns of the last
// statistics.csv row against published values:
//   test_fsi_run_checks FILE.prm [--set "Section/entry=value"]...
//        [--check column=value:tolerance]... [--steady column:tolerance]...
//        [--periodic column=amplitude:rtol:frequency:rtol]...
// --check: |last - value| <= tolerance; --steady: the column changed by at
// most tolerance (relative to its last value) over the last fifth of the
// run (a steady state reached, not a transient passing through the band);
// --periodic: over the last fifth of the run, the amplitude (max - min) / 2
// and the frequency (from the upward crossings of the mean, interpolated
// in time) within the relative tolerances of the published values.
#include <ifem/base/exceptions.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>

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
                << " FILE.prm [--set a=b] [--check c=v:tol] [--steady c:tol]"
                << std::endl;
      return 1;
    }
  const auto options  = ifem_tests::parse_options(argc, argv);
  const auto checks   = options["--check"];
  const auto steady   = options["--steady"];
  const auto periodic = options["--periodic"];
  const auto columns
    = ifem_tests::run_prm_file(argv[1], options.overrides, false);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  if (columns.empty())
    return ifem_tests::exit_code();
  const auto column = [&](const std::string &name) {
    return ifem_tests::csv_column(columns, name);
  };
  for (const auto &c : checks)
    {
      const auto        eq = c.find('='), colon = c.find(':');
      const std::string name = c.substr(0, eq);
      const double      v    = std::stod(c.substr(eq + 1, colon - eq - 1));
      const double      tol  = std::stod(c.substr(colon + 1));
      const double      last = column(name).back();
      std::cout << name << " = " << last << " (published " << v << ", "
                << 100. * (last - v) / v << " %)" << std::endl;
      ifem_tests::check_close(name, last, v, tol);
    }
  for (const auto &c : steady)
    {
      const auto         colon = c.find(':');
      const std::string  name  = c.substr(0, colon);
      const double       tol   = std::stod(c.substr(colon + 1));
      const auto         col   = column(name);
      const unsigned int from  = col.size() - 1 - (col.size() - 1) / 5;
      double             lo = col[from], hi = col[from];
      for (unsigned int i = from; i < col.size(); ++i)
        {
          lo = std::min(lo, col[i]);
          hi = std::max(hi, col[i]);
        }
      const double change = (hi - lo) / std::abs(col.back());
      std::cout << name << " changed by " << change
                << " (relative) over the last fifth of the run" << std::endl;
      ifem_tests::check_close(name + " steady", change, 0., tol);
    }
  for (const auto &c : periodic)
    {
      const auto        eq   = c.find('=');
      const std::string name = c.substr(0, eq);
      const auto        v    = Utilities::string_to_double(
        Utilities::split_string_list(c.substr(eq + 1), ':'));
      ifem_tests::check("--periodic " + c + " has four values", v.size() == 4);
      if (v.size() != 4)
        continue;
      const auto         col  = column(name);
      const auto         time = column("time");
      const unsigned int from = col.size() - 1 - (col.size() - 1) / 5;
      double             lo = col[from], hi = col[from], mean = 0;
      for (unsigned int i = from; i < col.size(); ++i)
        {
          lo = std::min(lo, col[i]);
          hi = std::max(hi, col[i]);
          mean += col[i] / (col.size() - from);
        }
      std::vector<double> crossings;
      for (unsigned int i = from + 1; i < col.size() && i < time.size(); ++i)
        if (col[i - 1] < mean && col[i] >= mean)
          crossings.push_back(time[i - 1]
                              + (time[i] - time[i - 1]) * (mean - col[i - 1])
                                  / (col[i] - col[i - 1]));
      const double amplitude = (hi - lo) / 2;
      const double frequency
        = crossings.size() < 2
            ? 0.
            : (crossings.size() - 1) / (crossings.back() - crossings.front());
      std::cout << name << ": mean " << mean << ", amplitude " << amplitude
                << " (published " << v[0] << ", "
                << 100. * (amplitude - v[0]) / v[0] << " %), frequency "
                << frequency << " (published " << v[2] << ", "
                << 100. * (frequency - v[2]) / v[2] << " %) from "
                << crossings.size() << " upward crossings" << std::endl;
      ifem_tests::check_close(name + " amplitude",
                              amplitude,
                              v[0],
                              v[1] * v[0]);
      ifem_tests::check_close(name + " frequency",
                              frequency,
                              v[2],
                              v[3] * v[2]);
    }
  return ifem_tests::exit_code();
}
