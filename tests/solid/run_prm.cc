// Runs a .prm of the solid problem like build/ifem does (same registry,
// same exit codes), but linked with the base and solid components only, so
// the solid tests do not depend on the other components. Then checks the
// monitors given as NAME=VALUE:TOL arguments against statistics.csv.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/base/statistics.h>

#include <deal.II/base/mpi.h>

#include <iostream>

#include "../tests.h"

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
  std::vector<std::string>                         checks;
  for (int i = 2; i + 1 < argc; i += 2)
    {
      const std::string opt = argv[i], arg = argv[i + 1];
      const auto        eq = arg.find('=');
      if (opt == "--set")
        overrides.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
      else if (opt == "--check")
        checks.push_back(arg);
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
      const auto &entry = ifem::ProblemRegistry::get(top.get("Problem type"));
      const unsigned int dim = top.get_integer("Dimension");
      ParameterHandler   prm;
      declare_top(prm);
      entry.declare_parameters(prm);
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
      return 1;
    }
  catch (const ifem::SolverFailure &e)
    {
      if (root)
        std::cerr << "ifem: the run stopped: " << e.what() << std::endl;
      return 2;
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
  return ifem_tests::exit_code();
}
