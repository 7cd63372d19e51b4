// Shared by the test programs: a check that prints what it compared and
// makes the program exit non-zero at the end if any check failed.
#ifndef ifem_tests_h
#define ifem_tests_h

#include <cmath>
#include <iostream>
#include <string>

namespace ifem_tests
{
  inline int &
  n_failures()
  {
    static int n = 0;
    return n;
  }

  /** Checks |value - expected| <= tol; prints a line either way. */
  inline bool
  check_close(const std::string &what,
              const double       value,
              const double       expected,
              const double       tol)
  {
    const bool ok = std::abs(value - expected) <= tol && std::isfinite(value);
    if (!ok)
      {
        ++n_failures();
        std::cerr << "FAILED: " << what << " = " << value << ", expected "
                  << expected << " +- " << tol << std::endl;
      }
    return ok;
  }

  inline bool
  check(const std::string &what, const bool ok)
  {
    if (!ok)
      {
        ++n_failures();
        std::cerr << "FAILED: " << what << std::endl;
      }
    return ok;
  }

  /** Return this from main(). */
  inline int
  exit_code()
  {
    if (n_failures() > 0)
      std::cerr << n_failures() << " check(s) failed" << std::endl;
    return n_failures() == 0 ? 0 : 1;
  }
} // namespace ifem_tests

#endif
