// statistics.csv: header from the columns in first-use order, a row per
// end_row(), a late column back-filled empty, and read() giving the same
// rows back (what restart relies on).
#include <ifem/base/statistics.h>

#include <deal.II/base/mpi.h>

#include <fstream>
#include <iostream>

#include "../tests.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ifem::Statistics stats(MPI_COMM_WORLD, "statistics.csv");
  for (unsigned int step = 1; step <= 3; ++step)
    {
      stats.add_value("time", 0.5 * step);
      stats.add_value("step", step);
      if (step >= 2)
        stats.add_value("late", 10. * step);
      stats.end_row();
    }
  std::ifstream in("statistics.csv");
  std::cout << in.rdbuf();

  ifem::Statistics back(MPI_COMM_WORLD, "copy.csv");
  back.read("statistics.csv");
  ifem_tests::check("three rows read back", back.n_rows() == 3);
  ifem_tests::check_close("last time", back.last_value("time"), 1.5, 0);
  ifem_tests::check_close("last late", back.last_value("late"), 30., 0);
  return ifem_tests::exit_code();
}
