// Parameter errors name the entry and the source; --set reaches nested
// entries; BDF coefficients are consistent (sum to zero, exact for linear
// functions of t); variable-step BDF2 differentiates 1, t, t^2 exactly at
// step ratios 1/2, 1 and 3.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/base/time_stepping.h>

#include <deal.II/base/mpi.h>

#include <iostream>

#include "../tests.h"

using namespace dealii;

namespace
{
  void
  declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    prm.declare_entry("Global refinements", "2", Patterns::Integer(0, 10));
    prm.leave_subsection();
    ifem::TimeStepping::declare_parameters(prm);
  }

  std::string
  error_of(const std::string &text, const ifem::CommandLine &cl = {})
  {
    ParameterHandler prm;
    declare(prm);
    try
      {
        ifem::parse_parameters(prm, text, "scene.prm", cl.overrides);
      }
    catch (const ifem::InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const std::string misspelled
    = error_of("subsection Mesh\n  set Global refinement = 3\nend\n");
  std::cout << "misspelled entry:\n" << misspelled << "\n\n";
  ifem_tests::check("misspelled entry named",
                    misspelled.find("Global refinement") != std::string::npos
                      && misspelled.find("scene.prm") != std::string::npos);

  const std::string range
    = error_of("subsection Mesh\n  set Global refinements = 30\nend\n");
  std::cout << "out of range:\n" << range << "\n\n";
  ifem_tests::check("out-of-range value named",
                    range.find("Global refinements") != std::string::npos);

  char a0[] = "ifem", a1[] = "x.prm", a2[] = "--set",
       a3[]                 = "Time stepping/Scheme=bdf7";
  char             *argv_[] = {a0, a1, a2, a3};
  const auto        cl      = ifem::parse_command_line(4, argv_);
  const std::string bad_set = error_of("", cl);
  std::cout << "bad --set:\n" << bad_set << "\n\n";
  ifem_tests::check("bad --set named",
                    bad_set.find("Time stepping/Scheme") != std::string::npos);

  ParameterHandler prm;
  declare(prm);
  ifem::set_parameter(prm, "Time stepping/Scheme", "bdf2");
  ifem::set_parameter(prm, "Time stepping/Time step", "0.1");
  ifem::TimeStepping ts;
  ts.parse_parameters(prm);
  for (unsigned int step : {1u, 2u})
    {
      const auto a = ts.bdf_coefficients(step);
      // exact for u(t) = t: (a0 t_{n+1} + a1 t_n + a2 t_{n-1}) / dt = 1
      const double derivative = (a[0] * 2. + a[1] * 1. + a[2] * 0.);
      ifem_tests::check_close("BDF sum", a[0] + a[1] + a[2], 0., 1e-15);
      ifem_tests::check_close("BDF derivative of t", derivative, 1., 1e-15);
    }
  ifem_tests::check("n_steps", ts.n_steps() == 10);
  for (const double dt_old : {0.2, 0.1, 0.1 / 3.})
    {
      const double dt = 0.1;
      const auto   a  = ifem::TimeStepping::bdf2_coefficients(dt, dt_old);
      // t_{n+1} = 1, t_n = 1 - dt, t_{n-1} = 1 - dt - dt_old
      const double      t1 = 1., t0 = t1 - dt, tm = t0 - dt_old;
      const std::string w
        = " (dt/dt_old = " + std::to_string(dt / dt_old) + ")";
      ifem_tests::check_close("BDF2 of 1" + w, a[0] + a[1] + a[2], 0., 1e-14);
      ifem_tests::check_close("BDF2 of t" + w,
                              (a[0] * t1 + a[1] * t0 + a[2] * tm) / dt,
                              1.,
                              1e-12);
      ifem_tests::check_close("BDF2 of t^2" + w,
                              (a[0] * t1 * t1 + a[1] * t0 * t0 + a[2] * tm * tm)
                                / dt,
                              2. * t1,
                              1e-12);
    }
  const auto fixed = ifem::TimeStepping::bdf2_coefficients(0.1, 0.1);
  ifem_tests::check_close("BDF2 at equal steps", fixed[0], 1.5, 1e-15);
  return ifem_tests::exit_code();
}
