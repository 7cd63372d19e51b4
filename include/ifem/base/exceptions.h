/**
 * @file
 * The two kinds of failure ifem reports to its user.
 */
#ifndef ifem_base_exceptions_h
#define ifem_base_exceptions_h

#include <deal.II/base/point.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace ifem
{
  /**
   * Bad input: a parameter, a file or a point at fault. The message names
   * it. The executable prints the message and exits with status 1 before
   * any work is done.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * A solve that cannot go on: a diverging Newton iteration, an inverted
   * element, a NaN. The message says what happened and where; the driver
   * that throws it has already written its last good output. The executable
   * exits with status 2.
   */
  class SolverFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /** A point as "(x, y)" or "(x, y, z)", for the messages above. */
  template <int dim>
  std::string
  point_string(const dealii::Point<dim> &p)
  {
    std::ostringstream os;
    os << "(";
    for (unsigned int d = 0; d < dim; ++d)
      os << (d ? ", " : "") << p[d];
    os << ")";
    return os.str();
  }
} // namespace ifem

#endif
