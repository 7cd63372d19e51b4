// Runs the fluid driver on a .prm file with overrides, its progress into
// driver.log: the shared step of the restart tests.
#ifndef ifem_tests_fluid_run_prm_h
#define ifem_tests_fluid_run_prm_h

#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>

#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace ifem_tests
{
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  /** FluidProblem<2> on @p prm_file with @p overrides (entry, value); the
      driver's standard output is appended to driver.log. */
  inline void
  run_fluid_prm(const std::string &prm_file, const Overrides &overrides)
  {
    dealii::ParameterHandler prm;
    ifem::declare_top_level_parameters(prm);
    ifem::fluid::FluidProblem<2>::declare_parameters(prm);
    ifem::parse_parameters(prm, ifem::read_file(prm_file), prm_file, overrides);
    ifem::fluid::FluidProblem<2> problem(prm);
    std::ofstream                log("driver.log", std::ios::app);
    std::streambuf              *stdout_buffer = std::cout.rdbuf(log.rdbuf());
    try
      {
        problem.run();
      }
    catch (...)
      {
        std::cout.rdbuf(stdout_buffer);
        throw;
      }
    std::cout.rdbuf(stdout_buffer);
  }
} // namespace ifem_tests

#endif
