// Shared by the test programs: a check that prints what it compared and
// makes the program exit non-zero at the end if any check failed.
#ifndef ifem_tests_h
#define ifem_tests_h

#include <deal.II/base/utilities.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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

  /** @p x, or 0 if |x| <= @p zero: a value that is zero up to round-off,
      printed into a stored output as 0 rather than as its round-off. */
  inline double
  zero_roundoff(const double x, const double zero)
  {
    return std::abs(x) <= zero ? 0. : x;
  }

  /** The numbers of one comma-separated line; an empty field is
      @p empty. */
  inline std::vector<double>
  csv_numbers(const std::string &line,
              const double empty = std::numeric_limits<double>::quiet_NaN())
  {
    std::vector<double> values;
    std::istringstream  fields(line);
    std::string         field;
    while (std::getline(fields, field, ','))
      values.push_back(field.empty() ? empty : std::stod(field));
    return values;
  }

  /** The columns of a csv file with a header row (statistics.csv, a line
      probe), by name; an empty field is @p empty; a missing file is a
      failed check. */
  inline std::map<std::string, std::vector<double>>
  read_csv(const std::string &filename,
           const double       empty = std::numeric_limits<double>::quiet_NaN())
  {
    std::ifstream in(filename);
    check("can read " + filename, static_cast<bool>(in));
    std::string line;
    std::getline(in, line);
    const auto names = dealii::Utilities::split_string_list(line, ',');
    std::map<std::string, std::vector<double>> columns;
    while (std::getline(in, line))
      {
        const auto fields = dealii::Utilities::split_string_list(line, ',');
        for (unsigned int i = 0; i < names.size() && i < fields.size(); ++i)
          columns[names[i]].push_back(fields[i].empty() ? empty
                                                        : std::stod(fields[i]));
      }
    return columns;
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
