// `Nonlinear solver/Jacobian reuse over coupling` (a Jacobian, with its
// factorization, kept across the implicit coupling's new elastic term of
// every step) and `Direct solver = Amesos_Mumps` change only how Newton
// gets to the solution of each step, not the solution: Turek-Hron FSI1 on
// the coarse mesh (level 1, dt 0.05, 10 steps into the inflow ramp) with
// the lagged Jacobian and MUMPS against a fresh Jacobian in every Newton
// iteration and KLU. Both converge to the Newton tolerance (relative 1e-8
// in every step), so drag, lift and the tip displacement agree to ~1e-7
// relative. The lagged run must also assemble (and so factor) fewer
// Jacobians than the fresh one, counted by the fluid's timer sections
// ("assemble Jacobian": every assembly of the matrix is followed by its
// factorization), while taking more Newton iterations (the kept Jacobian
// was used across the steps' new coupling terms). On 1 and 2 ranks the
// printed values are the same.
#include <ifem/base/statistics.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 2)
    {
      std::cerr << "usage: " << argv[0] << " prm/turek_hron_fsi1.prm"
                << std::endl;
      return 1;
    }
  std::ifstream in(argv[1]);
  if (!ifem_tests::check(std::string("can read ") + argv[1],
                         static_cast<bool>(in)))
    return ifem_tests::exit_code();
  std::ostringstream text;
  text << in.rdbuf();
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  // The coarse set-up (level 1, one box over cylinder, wake and flag and
  // one more over the flag, 35 x 2 flag); the .prm's own finest level
  // refines the flag's box further and the flag to 140 x 8.
  const ifem_tests::Overrides common
    = {{"Mesh/Global refinements", "1"},
       {"Mesh/Local refinement boxes",
        "0.1, 0.1 : 0.7, 0.3 : 1 ; 0.22, 0.16 : 0.65, 0.24 : 1"},
       {"flag/Mesh/Grid arguments", "35, 2 : 0.25, 0.19 : 0.6, 0.21 : true"},
       {"Time stepping/Time step", "0.05"},
       {"Time stepping/End time", "0.5"},
       {"Output/Write fields", "false"}};
  const std::vector<std::string> columns = {"drag", "lift", "A_ux", "A_uy"};

  std::map<std::string, double> value[2];
  double                        newton[2]    = {0, 0};
  double                        jacobians[2] = {0, 0};
  for (const unsigned int lagged : {0u, 1u})
    {
      ifem_tests::Overrides o = common;
      o.emplace_back("Output/Output directory",
                     lagged ? "solver_lagged" : "solver_fresh");
      o.emplace_back("Linear solver/Method", "direct");
      o.emplace_back("Linear solver/Direct solver",
                     lagged ? "Amesos_Mumps" : "Amesos_Klu");
      o.emplace_back("Nonlinear solver/Jacobian reuse", lagged ? "0.3" : "0");
      o.emplace_back("Nonlinear solver/Jacobian reuse over coupling",
                     lagged ? "true" : "false");
      ParameterHandler prm;
      auto             problem = ifem_tests::run_quietly<2>(prm, text.str(), o);
      auto            &st      = problem->get_statistics();
      for (const auto &c : columns)
        value[lagged][c] = st.last_value(c);
      const auto csv = ifem_tests::read_csv(
        std::string(lagged ? "solver_lagged" : "solver_fresh")
        + "/statistics.csv");
      for (const double n : csv.at("newton_iterations"))
        newton[lagged] += n;
      const auto calls = problem->get_fluid().get_timer().get_summary_data(
        TimerOutput::OutputData::n_calls);
      const auto it     = calls.find("assemble Jacobian");
      jacobians[lagged] = it == calls.end() ? 0. : it->second;
    }

  for (const auto &c : columns)
    {
      const double ref = value[0][c];
      ifem_tests::check_close(c + " lagged = fresh",
                              value[1][c],
                              ref,
                              1e-6 * std::abs(ref) + 1e-12);
      if (root)
        std::cout << c << " = " << std::setprecision(6) << ref
                  << " (lagged MUMPS = fresh KLU to 1e-6: "
                  << (std::abs(value[1][c] - ref)
                          <= 1e-6 * std::abs(ref) + 1e-12
                        ? "yes"
                        : "no")
                  << ")" << std::endl;
    }
  // Fresh: quadratic Newton (2 iterations a step), one Jacobian and
  // factorization each. Lagged: more iterations in total, fewer Jacobians.
  const bool more = newton[1] > newton[0];
  ifem_tests::check("the lagged run takes more Newton iterations", more);
  ifem_tests::check("the fresh run assembles a Jacobian in every Newton "
                    "iteration",
                    jacobians[0] >= newton[0] && jacobians[0] > 0);
  const bool fewer = jacobians[1] < 0.75 * jacobians[0];
  ifem_tests::check("the lagged run assembles fewer Jacobians (below 3/4 "
                    "of the fresh run's)",
                    fewer);
  if (root)
    {
      std::cout << "lagged run: more Newton iterations than fresh: "
                << (more ? "yes" : "no") << std::endl;
      std::cout << "lagged run: fewer Jacobians (and factorizations) than "
                   "fresh, below 3/4: "
                << (fewer ? "yes" : "no") << std::endl;
      std::cerr << "Newton iterations fresh " << newton[0] << ", lagged "
                << newton[1] << "; Jacobians fresh " << jacobians[0]
                << ", lagged " << jacobians[1] << std::endl;
    }
  return ifem_tests::exit_code();
}
