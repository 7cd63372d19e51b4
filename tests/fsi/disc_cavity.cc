// The disc-in-cavity scene (prm/disc_in_cavity.prm, given as the argument)
// on a coarse mesh for 20 steps, as a regression test: the printed values
// are compared with the stored output (the same file for 1 and 2 ranks, so
// the two runs agree to the numdiff tolerance). Independent checks: the
// area is kept to 1 %, the spread force equals the solid force (the disc is
// far from the walls, so nothing is dropped on Dirichlet DoFs), the power
// the solid puts into the fluid is the same both ways (spreading is the
// transpose of interpolation), the net force on the fluid is zero (a free
// elastic body's internal forces sum to zero: printed as 0 if below
// 1e-12), and the disc has started to move.
#include <ifem/base/parameters.h>
#include <ifem/base/statistics.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  AssertThrow(argc > 1,
              ExcMessage("usage: disc_cavity prm/disc_in_cavity.prm"));
  ParameterHandler prm;
  auto             problem
    = ifem_tests::run_quietly<2>(prm,
                                 ifem::read_file(argv[1]),
                                 {{"Mesh/Global refinements", "5"},
                                  {"disc/Mesh/Global refinements", "3"},
                                  {"Time stepping/Time step", "0.05"},
                                  {"Time stepping/End time", "1"},
                                  {"Output/Output directory", "output-disc"},
                                  {"Output/Output interval", "10"}});
  auto &st = problem->get_statistics();
  ifem_tests::check("20 steps", problem->step_number() == 20);
  const double dx = st.last_value("disc_x") - 0.6,
               dy = st.last_value("disc_y") - 0.5;
  ifem_tests::check("the disc moves", std::hypot(dx, dy) > 1e-4);
  ifem_tests::check_close("area change",
                          st.last_value("disc_volume_change"),
                          0,
                          1e-2);
  const double f
    = std::hypot(st.last_value("disc_force_x"), st.last_value("disc_force_y"));
  ifem_tests::check_close("force balance",
                          st.last_value("disc_force_balance"),
                          0,
                          1e-10 * (1 + f));
  ifem_tests::check_close("power mismatch",
                          st.last_value("disc_power_mismatch"),
                          0,
                          1e-10 * (1 + std::abs(st.last_value("disc_power"))));
  ifem_tests::check_close("net force", f, 0, 1e-12);
  ifem_tests::print_last_values(
    st,
    {"time", "disc_x", "disc_y", "disc_vx", "disc_vy", "disc_volume"});
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    for (const std::string c : {"disc_force_x", "disc_force_y"})
      std::cout << c << " = "
                << ifem_tests::zero_roundoff(st.last_value(c), 1e-12)
                << std::endl;
  ifem_tests::print_last_values(st, {"disc_strain_energy", "P_ux", "P_uy"});
  return ifem_tests::exit_code();
}
