// Energy of a solid-only run with interaction terms (Problem type = solid,
// tests/solid/bouncing_discs.prm): two elastic discs held together by a
// spring term between their surfaces and kept apart by a Lennard-Jones
// term, no fluid, no walls. The terms' forces enter the Newmark residual
// at the new configuration, and each force is -dPhi_h/dx of its energy, so
// with the average acceleration rule the total energy E = kinetic + strain
// + Phi_h changes only by the trapezoidal rule's second-order error:
// - |E(t) - E(0)| <= 1e-3 K_max over the run at the given time step, with
//   K_max the largest kinetic energy (the zero of Phi_h is arbitrary: it
//   is shifted by phi(r_c));
// - the discs meet 10 times (the centres' distance falls through the
//   middle of its range 10 times, one minimum each) and come within
//   2 R + sigma; they deform (strain energy above K_max / 10);
// - the momentum stays zero (equal and opposite pair forces, equal discs
//   moving toward each other): |v_left + v_right| <= 1e-9;
// - 1.5 times the time step gives an error 1.5^p times larger over the
//   first three encounters, with p between 1.5 and 2.6 (second order, so
//   that the bound above fails for a wrong force or an explicit term).
// ARGS: the .prm, then the time step.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/solid_problem/solid_problem.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include "../tests.h"

using namespace dealii;

namespace
{
  struct Run
  {
    double drift = 0, early_drift = 0, strain = 0, closest = 1e300,
           momentum         = 0;
    unsigned int encounters = 0, minima = 0, max_newton = 0;
  };

  Run
  run(const std::string &file,
      const double       dt,
      const double       end_time,
      const double       early_time,
      const std::string &dir)
  {
    const std::string text = ifem::read_file(file);
    ParameterHandler  prm;
    prm.declare_entry("Problem type", "solid", Patterns::Anything());
    prm.declare_entry("Dimension", "2", Patterns::Integer(2, 3));
    ifem::solid::SolidProblem<2>::declare_parameters(prm, text);
    const auto number = [](const double x) {
      std::ostringstream os;
      os << std::setprecision(17) << x;
      return os.str();
    };
    ifem::parse_parameters(
      prm,
      text,
      file,
      {{"Output/Output directory", dir},
       {"left/Solid/Time integration/Time step", number(dt)},
       {"right/Solid/Time integration/Time step", number(dt)},
       {"left/Solid/Time integration/End time", number(end_time)},
       {"right/Solid/Time integration/End time", number(end_time)}});
    {
      ifem::solid::SolidProblem<2> problem(prm);
      problem.run();
    }
    auto        c  = ifem_tests::read_csv(dir + "/statistics.csv");
    const auto &E  = c["total_energy"];
    const auto &K  = c["kinetic_energy"];
    const auto &W  = c["strain_energy"];
    const auto &xl = c["left_x"], &xr = c["right_x"];
    const auto &vl = c["left_vx"], &vr = c["right_vx"];
    const auto &its = c["newton_iterations"];
    Run         r;
    // Phi_h is shifted by phi(r_c) (its zero is arbitrary): the scale of
    // the energy that changes form is the largest kinetic energy.
    const double        K_max = *std::max_element(K.begin(), K.end());
    std::vector<double> gap(E.size());
    for (unsigned int i = 0; i < E.size(); ++i)
      gap[i] = xr[i] - xl[i];
    const double g_min = *std::min_element(gap.begin(), gap.end());
    const double g_max = *std::max_element(gap.begin(), gap.end());
    const double g_mid = (g_min + g_max) / 2;
    for (unsigned int i = 0; i < E.size(); ++i)
      {
        r.drift = std::max(r.drift, std::abs(E[i] - E[0]) / K_max);
        if (c["time"][i] <= early_time + 1e-12)
          r.early_drift = std::max(r.early_drift, r.drift);
        r.strain   = std::max(r.strain, W[i] / K_max);
        r.momentum = std::max(r.momentum, std::abs(vl[i] + vr[i]));
        r.max_newton
          = std::max(r.max_newton, static_cast<unsigned int>(its[i]));
        // an encounter: the distance falls through the middle of its range
        if (i > 0 && gap[i - 1] >= g_mid && gap[i] < g_mid)
          ++r.encounters;
        if (i > 0 && i + 1 < E.size() && gap[i] < gap[i - 1]
            && gap[i] <= gap[i + 1])
          ++r.minima;
      }
    r.closest = g_min;
    std::cout << "dt = " << dt << ": " << E.size() - 1 << " steps, "
              << r.encounters << " encounters (" << r.minima
              << " minima of the distance), closest centre distance "
              << r.closest << ", largest kinetic energy " << K_max
              << ", max |E - E0| / K_max = " << r.drift
              << " (up to t = " << early_time << ": " << r.early_drift << ")"
              << ", max strain energy / K_max = " << r.strain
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
      // the error is a transient of each encounter: the coarse run's
      // first three encounters are compared with the fine run's
      const double early  = 1.2;
      const Run    fine   = run(file, dt, 3.7, early, "output-fine");
      const Run    coarse = run(file, 1.5 * dt, early, early, "output-coarse");
      ifem_tests::check("|E - E0| <= 1e-3 K_max", fine.drift <= 1e-3);
      ifem_tests::check("10 encounters", fine.encounters == 10);
      ifem_tests::check("one minimum of the distance per encounter",
                        fine.minima == fine.encounters);
      ifem_tests::check("the discs came within 2 R + sigma",
                        fine.closest < 1.25);
      ifem_tests::check("the discs deform (strain energy > K_max / 10)",
                        fine.strain > 0.1);
      ifem_tests::check("zero momentum", fine.momentum <= 1e-9);
      const double order
        = std::log(coarse.early_drift / fine.early_drift) / std::log(1.5);
      std::cout << "observed order of the energy error: " << order << std::endl;
      ifem_tests::check("second order in dt", order > 1.5 && order < 2.6);
    }
  catch (const std::exception &e)
    {
      std::cerr << "error: " << e.what() << std::endl;
      return 1;
    }
  return ifem_tests::exit_code();
}
