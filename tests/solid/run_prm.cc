// Runs a .prm of the solid problem like build/ifem does (same registry,
// same exit codes), but linked with the base and solid components only, so
// the solid tests do not depend on the other components. Then checks the
// monitors given as NAME=VALUE:TOL arguments against statistics.csv.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/base/statistics.h>

#include <deal.II/base/mpi.h>

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "../tests.h"

// The registry's declare_parameters takes (prm) or (prm, text), depending
// on the version of base: call whichever exists.
template <typename E>
auto
declare_problem(const E &e, dealii::ParameterHandler &p, const std::string &t)
  -> decltype(e.declare_parameters(p, t), void())
{
  e.declare_parameters(p, t);
}
template <typename E>
auto
declare_problem(const E &e, dealii::ParameterHandler &p, const std::string &)
  -> decltype(e.declare_parameters(p), void())
{
  e.declare_parameters(p);
}

int
main(int argc, char **argv)
{
  using namespace dealii;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (argc < 2)
    {
      std::cerr << "usage: run_prm FILE.prm [--set path=value]... "
                   "[--check column=value:tol]..."
                << std::endl;
      return 3;
    }
  std::vector<std::pair<std::string, std::string>> overrides;
  std::vector<std::string>                         checks, periods;
  double                                           energy_tolerance = -1;
  // --expect-failure TEXT: the run must stop with SolverFailure (exit 2)
  // whose message contains every |-separated part of TEXT, and the last
  // good output (statistics.csv, solid.pvd) must exist.
  std::string expect_failure;
  // --expect-input-error TEXT: the run must stop with InputError (exit 1)
  // before any work, its message containing TEXT.
  std::string expect_input_error;
  for (int i = 2; i + 1 < argc; i += 2)
    {
      const std::string opt = argv[i], arg = argv[i + 1];
      const auto        eq = arg.find('=');
      if (opt == "--set")
        overrides.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
      else if (opt == "--check")
        checks.push_back(arg);
      else if (opt == "--check-period")
        periods.push_back(arg);
      else if (opt == "--expect-input-error")
        expect_input_error = arg;
      else if (opt == "--expect-failure")
        expect_failure = arg;
      else if (opt == "--check-energy")
        energy_tolerance = std::stod(arg);
    }
  std::string directory;
  try
    {
      const std::string text = ifem::read_file(argv[1]);
      // base's declare_top_level_parameters() defaults to `fluid`, which is
      // not linked here: declare the two top-level entries directly.
      const auto declare_top = [](ParameterHandler &p) {
        p.declare_entry("Problem type", "solid", Patterns::Anything());
        p.declare_entry("Dimension", "2", Patterns::Integer(2, 3));
      };
      ParameterHandler top;
      declare_top(top);
      top.parse_input_from_string(text, "", true);
      for (const auto &[path, value] : overrides)
        if (path == "Problem type" || path == "Dimension")
          top.set(path, value);
      const auto &entry = ifem::ProblemRegistry::get(top.get("Problem type"));
      const unsigned int dim = top.get_integer("Dimension");
      ParameterHandler   prm;
      declare_top(prm);
      declare_problem(entry, prm, text);
      ifem::parse_parameters(prm, text, argv[1], overrides);
      prm.enter_subsection("Output");
      directory = prm.get("Output directory");
      prm.leave_subsection();
      auto problem = entry.create(dim, prm);
      problem->run();
    }
  catch (const ifem::InputError &e)
    {
      if (root)
        std::cerr << "ifem: input error: " << e.what() << std::endl;
      if (expect_input_error.empty())
        return 1;
      const std::string msg = e.what();
      ifem_tests::check("the message names '" + expect_input_error + "'",
                        msg.find(expect_input_error) != std::string::npos);
      if (root)
        std::cout << "input error as expected: " << msg << std::endl;
      return ifem_tests::exit_code();
    }
  catch (const ifem::SolverFailure &e)
    {
      if (root)
        std::cerr << "ifem: the run stopped: " << e.what() << std::endl;
      if (expect_failure.empty())
        return 2;
      const std::string msg = e.what();
      for (const auto &part : Utilities::split_string_list(expect_failure, '|'))
        ifem_tests::check("the message names '" + part + "'",
                          msg.find(part) != std::string::npos);
      for (const std::string f : {"/statistics.csv", "/solid.pvd"})
        ifem_tests::check("the last good output " + directory + f + " exists",
                          static_cast<bool>(std::ifstream(directory + f)));
      if (root)
        std::cout << "failed as expected: " << msg << std::endl;
      return ifem_tests::exit_code();
    }
  if (!expect_failure.empty() || !expect_input_error.empty())
    {
      std::cerr << "the run was expected to fail" << std::endl;
      return 1;
    }
  ifem::Statistics stats(MPI_COMM_WORLD, "unused.csv");
  stats.read(directory + "/statistics.csv");
  for (const auto &c : checks)
    {
      const auto        eq = c.find('='), colon = c.find(':');
      const std::string column   = c.substr(0, eq);
      const double      expected = std::stod(c.substr(eq + 1, colon - eq - 1));
      const double      tol      = std::stod(c.substr(colon + 1));
      const double      value    = stats.last_value(column);
      if (root)
        std::cout << column << " = " << value << " (expected " << expected
                  << " +- " << tol << ")" << std::endl;
      ifem_tests::check_close(column, value, expected, tol);
    }

  // the whole columns, for the time series checks
  auto columns = ifem_tests::read_csv(directory + "/statistics.csv", 0.);
  if (energy_tolerance >= 0)
    {
      // max |E(t) - E(0)| / E(0) over all rows
      const auto &E   = columns["total_energy"];
      double      dev = 0;
      for (const double e : E)
        dev = std::max(dev, std::abs(e - E[0]) / E[0]);
      if (root)
        std::cout << "total energy: " << E.size()
                  << " rows, max relative deviation "
                  << (dev < energy_tolerance ? "below " : "ABOVE ")
                  << energy_tolerance << std::endl;
      ifem_tests::check_close("max relative energy deviation",
                              dev,
                              0.,
                              energy_tolerance);
    }
  for (const auto &c : periods)
    {
      // the mean period between downward crossings of the column's mean
      const auto   eq = c.find('='), colon = c.find(':');
      const auto  &y        = columns[c.substr(0, eq)];
      const auto  &t        = columns["time"];
      const double expected = std::stod(c.substr(eq + 1, colon - eq - 1));
      const double tol      = std::stod(c.substr(colon + 1));
      double       mean     = 0;
      for (const double v : y)
        mean += v / y.size();
      std::vector<double> crossings;
      for (unsigned int i = 1; i < y.size(); ++i)
        if (y[i - 1] > mean && y[i] <= mean)
          crossings.push_back(t[i - 1]
                              + (t[i] - t[i - 1]) * (y[i - 1] - mean)
                                  / (y[i - 1] - y[i]));
      const double period
        = crossings.size() > 1
            ? (crossings.back() - crossings.front()) / (crossings.size() - 1)
            : 0.;
      if (root)
        std::cout << c.substr(0, eq) << ": " << crossings.size()
                  << " crossings, period " << period << " (expected "
                  << expected << " +- " << tol << ")" << std::endl;
      ifem_tests::check_close("period of " + c.substr(0, eq),
                              period,
                              expected,
                              tol);
    }
  return ifem_tests::exit_code();
}
