/**
 * @file
 * statistics.csv: a header row of named columns and one row per time step
 * (design.md, section 4).
 */
#ifndef ifem_base_statistics_h
#define ifem_base_statistics_h

#include <deal.II/base/mpi.h>

#include <map>
#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * Collects the values of one row at a time and writes the file on rank 0
   * after every row, so a run that stops early keeps all rows it reached.
   * Columns appear in the order they are first added. A column first added
   * in a later row is written empty in the earlier ones.
   */
  class Statistics
  {
  public:
    Statistics(const MPI_Comm comm, const std::string &filename);

    /** Sets @p column of the current row. */
    void
    add_value(const std::string &column, const double value);

    /** Ends the current row and rewrites/appends the file. */
    void
    end_row();

    /** The value of @p column in the last finished row (NaN if none). */
    double
    last_value(const std::string &column) const;

    /** The value of @p column in finished row @p row (NaN if unset). */
    double
    value(const unsigned int row, const std::string &column) const;

    /** Number of finished rows. */
    unsigned int
    n_rows() const;

    /** Drops all rows after the first @p n (used by restart). */
    void
    truncate(const unsigned int n);

    /**
     * Reads an existing file written by this class (for a restart): its
     * columns and rows become this object's.
     */
    void
    read(const std::string &filename);

  private:
    void
    write_all() const;

    MPI_Comm                                   comm;
    std::string                                filename;
    std::vector<std::string>                   columns;
    std::vector<std::map<std::string, double>> rows;
    std::map<std::string, double>              current;
    bool                                       header_changed = true;
  };
} // namespace ifem

#endif
