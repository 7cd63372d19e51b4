// Energy of a solid-only run with interaction terms (Problem type = solid,
// tests/solid/bouncing_discs.prm): two elastic discs held together by a
// spring term between their surfaces and kept apart by a Lennard-Jones
// term, no fluid, no walls. The terms' forces enter the Newmark residual
// at the new configuration, and each force is -dPhi_h/dx of its energy, so
// with the average acceleration rule the total energy E = kinetic + strain
// + Phi_h changes only by the trapezoidal rule's second-order error:
// - |E(t) - E(0)| / E(0) <= 1e-3 over the run at the file's time step,
//   while the potential energy swings by more than half of E(0);
// - the discs meet at least 10 times (minima of their centres' distance),
//   and the lowest centre distance is below 2 R + 2 sigma (they came into
//   the Lennard-Jones range);
// - the momentum stays zero (equal and opposite pair forces, equal discs
//   moving toward each other): |v_left + v_right| <= 1e-9;
// - twice the time step gives a drift 2^p times larger with p between 1.5
//   and 2.6 (the second order that makes the bound above meaningful).
// ARGS: the .prm, then the time step.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/solid_problem/solid_problem.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dealii;

namespace
{
  struct Run
  {
    double       drift = 0, swing = 0, closest = 1e300, momentum = 0;
    unsigned int encounters = 0, max_newton = 0;
  };

  Run
  run(const std::string &file, const double dt, const std::string &dir)
  {
    const std::string text = ifem::read_file(file);
    ParameterHandler  prm;
    prm.declare_entry("Problem type", "solid", Patterns::Anything());
    prm.declare_entry("Dimension", "2", Patterns::Integer(2, 3));
    ifem::solid::SolidProblem<2>::declare_parameters(prm, text);
    const std::string step = std::to_string(dt);
    ifem::parse_parameters(prm,
                           text,
                           file,
                           {{"Output/Output directory", dir},
                            {"left/Solid/Time integration/Time step", step},
                            {"right/Solid/Time integration/Time step", step}});
    {
      ifem::solid::SolidProblem<2> problem(prm);
      problem.run();
    }
    auto         c = ifem_tests::read_csv(dir + "/statistics.csv");
    Run          r;
    const auto  &E = c["total_energy"], &P = c["potential_energy"];
    const auto  &xl = c["left_x"], &xr = c["right_x"];
    const auto  &vl = c["left_vx"], &vr = c["right_vx"];
    const auto  &its  = c["newton_iterations"];
    const double E0   = E[0];
    double       pmin = P[0], pmax = P[0];
    for (unsigned int i = 0; i < E.size(); ++i)
      {
        r.drift    = std::max(r.drift, std::abs(E[i] - E0) / E0);
        pmin       = std::min(pmin, P[i]);
        pmax       = std::max(pmax, P[i]);
        r.closest  = std::min(r.closest, xr[i] - xl[i]);
        r.momentum = std::max(r.momentum, std::abs(vl[i] + vr[i]));
        r.max_newton
          = std::max(r.max_newton, static_cast<unsigned int>(its[i]));
        if (i > 0 && i + 1 < E.size() && xr[i] - xl[i] < xr[i - 1] - xl[i - 1]
            && xr[i] - xl[i] <= xr[i + 1] - xl[i + 1])
          ++r.encounters;
      }
    r.swing = (pmax - pmin) / E0;
    std::cout << "dt = " << dt << ": " << E.size() - 1 << " steps, "
              << r.encounters << " encounters, closest centre distance "
              << r.closest << ", max |E - E0| / E0 = " << r.drift
              << ", potential swing / E0 = " << r.swing
              << ", max |v_left + v_right| = " << r.momentum
              << ", max Newton iterations " << r.max_newton << std::endl;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 3)
    {
      std::cerr << "usage: bouncing_discs FILE.prm TIME_STEP" << std::endl;
      return 3;
    }
  const std::string file = argv[1];
  const double      dt   = std::stod(argv[2]);
  try
    {
      const Run fine   = run(file, dt, "output-fine");
      const Run coarse = run(file, 2. * dt, "output-coarse");
      ifem_tests::check("|E - E0| / E0 <= 1e-3", fine.drift <= 1e-3);
      ifem_tests::check("the potential energy swings by more than E0 / 2",
                        fine.swing > 0.5);
      ifem_tests::check("at least 10 encounters", fine.encounters >= 10);
      ifem_tests::check("the discs came within 2 R + 2 sigma",
                        fine.closest < 1.2);
      ifem_tests::check("zero momentum", fine.momentum <= 1e-9);
      const double order = std::log2(coarse.drift / fine.drift);
      std::cout << "observed order of the energy drift: " << order << std::endl;
      ifem_tests::check("second order in dt", order > 1.5 && order < 2.6);
    }
  catch (const std::exception &e)
    {
      std::cerr << "error: " << e.what() << std::endl;
      return 1;
    }
  return ifem_tests::exit_code();
}
