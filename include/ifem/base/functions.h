/**
 * @file
 * muparser functions of (x, t) from .prm strings, and the .pvd record of a
 * time series of field files.
 */
#ifndef ifem_base_functions_h
#define ifem_base_functions_h

#include <deal.II/base/function.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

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

  /**
   * Keeps the (time, file) pairs of a field file series and rewrites the
   * .pvd file (rank 0) each time one is added.
   */
  class PVDRecord
  {
  public:
    explicit PVDRecord(const std::string &pvd_filename);

    void
    add(const double time, const std::string &relative_filename);

    const std::vector<std::pair<double, std::string>> &
    entries() const
    {
      return records;
    }

    /** Keep only the records up to @p time (used by restart). */
    void
    truncate_after(const double time);

  private:
    std::string                                 pvd_filename;
    std::vector<std::pair<double, std::string>> records;
  };
} // namespace ifem

#endif
