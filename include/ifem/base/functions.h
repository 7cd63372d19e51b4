/**
 * @file
 * muparser functions of (x, t) from .prm strings.
 */
#ifndef ifem_base_functions_h
#define ifem_base_functions_h

#include <deal.II/base/function.h>

#include <memory>
#include <string>

namespace ifem
{
  using namespace dealii;

  /**
   * A muparser function of x, y, (z,) t with @p n_components components
   * given as ';'-separated expressions, with the constant pi. Throws
   * InputError naming @p parameter_name if the expression does not parse or
   * has the wrong number of components.
   */
  template <int dim>
  std::unique_ptr<Function<dim>>
  make_function(const std::string &expressions,
                const unsigned int n_components,
                const std::string &parameter_name);
} // namespace ifem

#endif
