// Shared by the fsi tests: an FSIProblem built from the text of a .prm
// exactly as build/ifem builds it (two-pass declaration, strict parse).
#ifndef ifem_tests_fsi_common_h
#define ifem_tests_fsi_common_h

#include <ifem/base/parameters.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ifem_tests
{
  template <int dim>
  std::unique_ptr<ifem::fsi::FSIProblem<dim>>
  make_fsi_problem(
    dealii::ParameterHandler                               &prm,
    const std::string                                      &text,
    const std::vector<std::pair<std::string, std::string>> &overrides = {})
  {
    ifem::declare_top_level_parameters(prm);
    ifem::fsi::FSIProblem<dim>::declare_parameters(prm, text);
    ifem::parse_parameters(prm, text, "test", overrides);
    return std::make_unique<ifem::fsi::FSIProblem<dim>>(prm);
  }
} // namespace ifem_tests

#endif
