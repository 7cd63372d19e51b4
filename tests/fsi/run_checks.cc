// Runs an FSI .prm (as build/ifem does, 2d or 3d) and checks its
// statistics.csv:
//   test_fsi_run_checks FILE.prm [--set "Section/entry=value"]...
//        [--check column=value:tolerance]... [--steady column:tolerance]...
//        [--periodic column=amplitude:rtol:frequency:rtol]...
//        [--end T] [--max column=value:tolerance[:t0:t1]]...
//        [--max-abs column=value:tolerance[:t0:t1]]...
//        [--time-of-max column=time:tolerance[:t0:t1]]...
//        [--below column=bound]... [--speed SOLID=bound]...
//        [--moved SOLID=distance]... [--turn SOLID=cx:cy:time:tolerance]...
// --check: |last - value| <= tolerance; --steady: the column changed by at
// most tolerance (relative to its last value) over the last fifth of the
// run (a steady state reached, not a transient passing through the band);
// --periodic: over the last fifth of the run, the amplitude (max - min) / 2
// and the frequency (from the upward crossings of the mean, interpolated
// in time) within the relative tolerances of the published values;
// --end: the last row is at time T (the run reached its End time);
// --max, --max-abs, --time-of-max: the largest value, the largest absolute
// value, the time of the largest value, over the rows with t0 <= time <= t1
// (all rows without them); --below: |column| <= bound in every row;
// --speed: the solid's rms speed sqrt(2 SOLID_kinetic_energy / (rho_s
// SOLID_volume)) <= bound in every row (rho_s from SOLID/Solid/Density);
// --moved: the solid's centroid (SOLID_x, SOLID_y) got at least distance
// away from where it started (a run in which nothing moves fails);
// --turn: the first time at which the centroid's angle about (cx, cy) has
// gone through 2 pi (one turn) within tolerance of time.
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

namespace
{
  using Columns = std::map<std::string, std::vector<double>>;

  /** "name=a:b:..." split into the name and the numbers. */
  std::pair<std::string, std::vector<double>>
  name_and_values(const std::string &option)
  {
    const auto eq = option.find('=');
    return {option.substr(0, eq),
            Utilities::string_to_double(
              Utilities::split_string_list(option.substr(eq + 1), ':'))};
  }

  /** --max, --max-abs, --time-of-max: value:tolerance[:t0:t1]. */
  void
  check_extremum(const Columns     &columns,
                 const std::string &kind,
                 const std::string &option)
  {
    const auto [name, v] = name_and_values(option);
    if (!ifem_tests::check(kind + " " + option + " has two or four values",
                           v.size() == 2 || v.size() == 4))
      return;
    const auto   col  = ifem_tests::csv_column(columns, name);
    const auto   time = ifem_tests::csv_column(columns, "time");
    const double t0   = v.size() == 4 ? v[2] : -1e300;
    const double t1   = v.size() == 4 ? v[3] : 1e300;
    double       best = -1e300, at = 0;
    unsigned int n = 0;
    for (unsigned int i = 0; i < col.size() && i < time.size(); ++i)
      if (time[i] >= t0 && time[i] <= t1)
        {
          const double x = kind == "--max-abs" ? std::abs(col[i]) : col[i];
          if (x > best || !std::isfinite(x))
            {
              best = x;
              at   = time[i];
            }
          ++n;
        }
    ifem_tests::check(kind + " " + option + ": rows in the window", n > 0);
    const double value = kind == "--time-of-max" ? at : best;
    std::cout << (kind == "--max-abs" ? "max |" + name + "|"
                  : kind == "--max"   ? "max " + name
                                      : "time of max " + name);
    if (v.size() == 4)
      std::cout << " over t in [" << v[2] << ", " << v[3] << "]";
    std::cout << " = " << value << " (expected " << v[0] << " +- " << v[1]
              << ")" << std::endl;
    ifem_tests::check_close(kind + " " + name, value, v[0], v[1]);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2 || (argc - 2) % 2 != 0)
    {
      std::cerr << "usage: " << argv[0]
                << " FILE.prm [--set a=b] [--check c=v:tol] [--steady c:tol]"
                   " [--periodic c=a:rtol:f:rtol] [--end T]"
                   " [--max c=v:tol[:t0:t1]] [--max-abs c=v:tol[:t0:t1]]"
                   " [--time-of-max c=t:tol[:t0:t1]] [--below c=bound]"
                   " [--speed SOLID=bound] [--moved SOLID=distance]"
                   " [--turn SOLID=cx:cy:t:tol]"
                << std::endl;
      return 1;
    }
  const auto       options = ifem_tests::parse_options(argc, argv);
  ParameterHandler prm;
  const auto       columns
    = ifem_tests::run_prm_file(argv[1], options.overrides, false, &prm);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  if (columns.empty())
    return ifem_tests::exit_code();
  const auto column = [&](const std::string &name) {
    return ifem_tests::csv_column(columns, name);
  };
  for (const auto &c : options["--check"])
    {
      const auto        eq = c.find('='), colon = c.find(':');
      const std::string name = c.substr(0, eq);
      const double      v    = std::stod(c.substr(eq + 1, colon - eq - 1));
      const double      tol  = std::stod(c.substr(colon + 1));
      const double      last = column(name).back();
      std::cout << name << " = " << last << " (expected " << v << " +- " << tol
                << ", " << 100. * (last - v) / v << " %)" << std::endl;
      ifem_tests::check_close(name, last, v, tol);
    }
  for (const auto &c : options["--steady"])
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
  for (const auto &c : options["--periodic"])
    {
      const auto [name, v] = name_and_values(c);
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
  for (const auto &c : options["--end"])
    {
      const double end  = std::stod(c);
      const double last = column("time").back();
      std::cout << "the run reached t = " << last << " (End time " << end << ")"
                << std::endl;
      ifem_tests::check_close("the last row's time", last, end, 1e-9 * end);
    }
  for (const std::string kind : {"--max", "--max-abs", "--time-of-max"})
    for (const auto &c : options[kind])
      check_extremum(columns, kind, c);
  for (const auto &c : options["--below"])
    {
      const auto [name, v] = name_and_values(c);
      double largest       = 0;
      for (const double x : column(name))
        largest = std::isfinite(x) ? std::max(largest, std::abs(x)) : 1e300;
      std::cout << "max |" << name << "| = " << largest << " (bound " << v[0]
                << ")" << std::endl;
      ifem_tests::check(name + " bounded", largest <= v[0]);
    }
  for (const auto &c : options["--speed"])
    {
      const auto [solid, v] = name_and_values(c);
      prm.enter_subsection(solid);
      prm.enter_subsection("Solid");
      const double rho = prm.get_double("Density");
      prm.leave_subsection();
      prm.leave_subsection();
      const auto ke      = column(solid + "_kinetic_energy");
      const auto V       = column(solid + "_volume");
      double     largest = 0;
      for (unsigned int i = 0; i < ke.size() && i < V.size(); ++i)
        {
          const double speed = std::sqrt(2 * ke[i] / (rho * V[i]));
          largest = std::isfinite(speed) ? std::max(largest, speed) : 1e300;
        }
      std::cout << "max rms speed of " << solid << " = " << largest
                << " (bound " << v[0] << ")" << std::endl;
      ifem_tests::check(solid + " speed bounded", largest <= v[0]);
    }
  for (const auto &c : options["--moved"])
    {
      const auto [solid, v] = name_and_values(c);
      const auto x = column(solid + "_x"), y = column(solid + "_y");
      double     farthest = 0;
      for (unsigned int i = 0; i < x.size() && i < y.size(); ++i)
        farthest = std::max(farthest, std::hypot(x[i] - x[0], y[i] - y[0]));
      std::cout << solid << "'s centroid got " << farthest
                << " away from its start (at least " << v[0] << ")"
                << std::endl;
      ifem_tests::check(solid + " moved", farthest >= v[0]);
    }
  for (const auto &c : options["--turn"])
    {
      const auto [solid, v] = name_and_values(c);
      if (!ifem_tests::check("--turn " + c + " has four values", v.size() == 4))
        continue;
      const auto x = column(solid + "_x"), y = column(solid + "_y");
      const auto time  = column("time");
      double     angle = 0, turn = -1;
      for (unsigned int i = 1; i < x.size() && i < time.size(); ++i)
        {
          const double a  = std::atan2(y[i] - v[1], x[i] - v[0]);
          const double a0 = std::atan2(y[i - 1] - v[1], x[i - 1] - v[0]);
          angle += std::remainder(a - a0, 2 * M_PI);
          if (std::abs(angle) >= 2 * M_PI)
            {
              turn = time[i];
              break;
            }
        }
      std::cout << solid << " turned once about (" << v[0] << ", " << v[1]
                << ") at t = " << turn << " (expected " << v[2] << " +- "
                << v[3] << "; -1: not in the run)" << std::endl;
      ifem_tests::check_close(solid + " turn time", turn, v[2], v[3]);
    }
  return ifem_tests::exit_code();
}
