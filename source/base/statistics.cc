#include <ifem/base/exceptions.h>
#include <ifem/base/statistics.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace ifem
{
  Statistics::Statistics(const MPI_Comm comm, const std::string &filename)
      : comm(comm)
      , filename(filename)
  {}

  void
  Statistics::add_value(const std::string &column, const double value)
  {
    if (std::find(columns.begin(), columns.end(), column) == columns.end())
      {
        columns.push_back(column);
        header_changed = true;
      }
    current[column] = value;
  }

  void
  Statistics::end_row()
  {
    rows.push_back(current);
    current.clear();
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    if (header_changed || rows.size() == 1)
      {
        write_all();
        header_changed = false;
        return;
      }
    std::ofstream out(filename, std::ios::app);
    out << std::setprecision(10);
    for (unsigned int c = 0; c < columns.size(); ++c)
      {
        if (c > 0)
          out << ',';
        const auto it = rows.back().find(columns[c]);
        if (it != rows.back().end())
          out << it->second;
      }
    out << '\n';
  }

  void
  Statistics::write_all() const
  {
    std::ofstream out(filename);
    if (!out)
      throw InputError("cannot write the statistics file '" + filename + "'");
    out << std::setprecision(10);
    for (unsigned int c = 0; c < columns.size(); ++c)
      out << (c > 0 ? "," : "") << columns[c];
    out << '\n';
    for (const auto &row : rows)
      {
        for (unsigned int c = 0; c < columns.size(); ++c)
          {
            if (c > 0)
              out << ',';
            const auto it = row.find(columns[c]);
            if (it != row.end())
              out << it->second;
          }
        out << '\n';
      }
  }

  double
  Statistics::last_value(const std::string &column) const
  {
    if (rows.empty())
      return std::numeric_limits<double>::quiet_NaN();
    const auto it = rows.back().find(column);
    return it == rows.back().end() ? std::numeric_limits<double>::quiet_NaN()
                                   : it->second;
  }

  double
  Statistics::value(const unsigned int row, const std::string &column) const
  {
    AssertIndexRange(row, rows.size());
    const auto it = rows[row].find(column);
    return it == rows[row].end() ? std::numeric_limits<double>::quiet_NaN()
                                 : it->second;
  }

  unsigned int
  Statistics::n_rows() const
  {
    return rows.size();
  }

  void
  Statistics::truncate(const unsigned int n)
  {
    if (rows.size() > n)
      rows.resize(n);
    header_changed = true;
  }

  void
  Statistics::read(const std::string &name)
  {
    std::ifstream in(name);
    if (!in)
      throw InputError("cannot read the statistics file '" + name + "'");
    std::string line;
    std::getline(in, line);
    columns = Utilities::split_string_list(line, ',');
    rows.clear();
    while (std::getline(in, line))
      {
        if (line.empty())
          continue;
        std::map<std::string, double> row;
        std::istringstream            ls(line);
        std::string                   field;
        for (unsigned int c = 0; c < columns.size(); ++c)
          {
            if (!std::getline(ls, field, ','))
              break;
            if (!field.empty())
              row[columns[c]] = std::stod(field);
          }
        rows.push_back(row);
      }
    header_changed = true;
  }
} // namespace ifem
