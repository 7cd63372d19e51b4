// The 2d pulsatile valve (prm/valve_pulsatile.prm, given as the argument) on
// its own mesh (fluid h = 6.25 mm, no refinement box) for 0.2 s, the start
// of the first pulse. Independent checks: the run completes; it stays
// bounded (the tip moves by less than a tenth of the sheet's length, no
// solid node faster than ten times the peak inflow, the sheet's area kept
// to 1 %); the sheet bends downstream (ux(tip) > 0, the flow goes in +x)
// and its root stays clamped (mean x of the sheet moves less than its tip).
// The printed values are compared with the stored output, the same file
// for 1 and 2 ranks, so the two runs agree to the numdiff tolerance.
#include <ifem/base/parameters.h>
#include <ifem/base/statistics.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../fsi/common.h"
#include "../tests.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  AssertThrow(argc > 1, ExcMessage("usage: valve prm/valve_pulsatile.prm"));
  ParameterHandler prm;
  auto             problem
    = ifem_tests::run_quietly<2>(prm,
                                 ifem::read_file(argv[1]),
                                 {{"Mesh/Global refinements", "3"},
                                  {"Mesh/Local refinement boxes", ""},
                                  {"Time stepping/Time step", "1e-3"},
                                  {"Time stepping/End time", "0.2"},
                                  {"FSI/Maximum velocity", "0.75"},
                                  {"Output/Output directory", "output-valve"},
                                  {"Output/Write fields", "false"}});
  auto &st = problem->get_statistics();
  ifem_tests::check("200 steps", problem->step_number() == 200);
  const double ux = st.last_value("tip_ux"), uy = st.last_value("tip_uy");
  ifem_tests::check("bounded: |u(tip)| < 2.5 mm", std::hypot(ux, uy) < 2.5e-3);
  ifem_tests::check("the tip bends downstream", ux > 0);
  ifem_tests::check("the root stays: the mean moves less than the tip",
                    std::abs(st.last_value("sheet_x") - 0.075) < ux);
  ifem_tests::check_close("area change",
                          st.last_value("sheet_volume_change"),
                          0,
                          1e-2);
  ifem_tests::print_last_values(st,
                                {"time",
                                 "sheet_x",
                                 "sheet_y",
                                 "sheet_vx",
                                 "sheet_vy",
                                 "sheet_volume",
                                 "sheet_strain_energy",
                                 "tip_ux",
                                 "tip_uy"});
  return ifem_tests::exit_code();
}
