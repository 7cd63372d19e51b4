// NavierStokes::resolve(): a time step taken by advance() with a nodal force
// f1 and solved again after set_external_force(f2) must give the solution
// and the time derivative that advance() gives when it takes the same step
// with f2 from the start (the discrete equations of the step are the same,
// only Newton's start differs), to Newton tolerance. This is checked with
// the direct solver, with `Tau state = extrapolated` and `Jacobian reuse`
// (tau must stay the step's extrapolation: tau at the re-solve's start would
// change the equations by O(dt^2)), and with GMRES + AMG. A NaN force makes
// resolve() and advance() fail: both must restore the state before the step
// exactly (time, step, u, du/dt), and the step taken again afterwards must
// equal the reference. A channel with a ramped inflow, hanging nodes, BDF2;
// 1 and 2 ranks.
#include <ifem/base/exceptions.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  using T       = BoundaryCondition::Type;
  using LS      = NavierStokesParameters::LinearSolver;
  using Precond = NavierStokesParameters::Preconditioner;

  const MPI_Comm comm = MPI_COMM_WORLD;

  bool
  root()
  {
    return Utilities::MPI::this_mpi_process(comm) == 0;
  }

  struct Variant
  {
    std::string name;
    bool        tau_extrapolated;
    double      jacobian_reuse;
    LS          linear_solver;
    Precond     preconditioner;
    double      tolerance;
  };

  BoundaryCondition
  make_bc(const T                                type,
          const std::vector<types::boundary_id> &ids,
          const std::string                     &velocity = "")
  {
    BoundaryCondition bc;
    bc.type            = type;
    bc.ids             = ids;
    bc.vector_function = velocity;
    bc.name            = "test/";
    return bc;
  }

  NavierStokesParameters
  channel(const Variant &v)
  {
    NavierStokesParameters params;
    params.density                 = 1.;
    params.viscosity               = 0.01;
    params.time.scheme             = ifem::TimeStepping::Scheme::bdf2;
    params.time.dt                 = 0.05;
    params.time.end_time           = 1.;
    params.mesh.grid_generator     = "subdivided_hyper_rectangle";
    params.mesh.grid_arguments     = "2,1 : 0,0 : 2,1 : true";
    params.mesh.global_refinements = 3;
    params.mesh.local_refinement_boxes
      = {ifem::MeshParameters::Box{{0.5, 0.}, {1., 0.5}, 1}};
    params.boundary_conditions
      = {make_bc(T::dirichlet, {0}, "4*y*(1-y)*t/(t+0.1); 0"),
         make_bc(T::noslip, {2, 3})};
    params.tau_extrapolated          = v.tau_extrapolated;
    params.jacobian_reuse            = v.jacobian_reuse;
    params.linear_solver             = v.linear_solver;
    params.preconditioner            = v.preconditioner;
    params.linear_tolerance          = 1e-8;
    params.newton_tolerance          = 1e-12;
    params.newton_relative_tolerance = 0.;
    params.newton_max_iterations     = 40;
    return params;
  }

  // A smooth nodal force of amplitude a (its size is that of a body force
  // of amplitude 50 a integrated over a cell).
  class ForceFunction : public Function<2>
  {
  public:
    explicit ForceFunction(const double a)
        : Function<2>(3)
        , a(a)
    {}
    double
    value(const Point<2> &x, const unsigned int c) const override
    {
      if (c == 0)
        return a * std::sin(M_PI * x[0]) * std::sin(M_PI * x[1]);
      if (c == 1)
        return -0.5 * a * std::cos(M_PI * x[0]) * x[1];
      return 0.;
    }

  private:
    const double a;
  };

  TrilinosWrappers::MPI::Vector
  force(const NavierStokes<2> &ns, const double a)
  {
    TrilinosWrappers::MPI::Vector f(ns.locally_owned_dofs(), comm);
    VectorTools::interpolate(ns.get_mapping(),
                             ns.get_dof_handler(),
                             ForceFunction(a),
                             f);
    return f;
  }

  TrilinosWrappers::MPI::Vector
  owned(const NavierStokes<2> &ns, const TrilinosWrappers::MPI::Vector &v)
  {
    TrilinosWrappers::MPI::Vector o(ns.locally_owned_dofs(), comm);
    o = v;
    return o;
  }

  double
  relative_difference(const TrilinosWrappers::MPI::Vector &a,
                      const TrilinosWrappers::MPI::Vector &b)
  {
    TrilinosWrappers::MPI::Vector d = a;
    d -= b;
    return d.l2_norm() / b.l2_norm();
  }

  double
  max_difference(const TrilinosWrappers::MPI::Vector &a,
                 const TrilinosWrappers::MPI::Vector &b)
  {
    TrilinosWrappers::MPI::Vector d = a;
    d -= b;
    return d.linfty_norm();
  }

  void
  check_equal(const std::string     &what,
              const NavierStokes<2> &a,
              const NavierStokes<2> &b,
              const double           tolerance)
  {
    ifem_tests::check(what + ": same time", a.time() == b.time());
    ifem_tests::check(what + ": same step", a.step_number() == b.step_number());
    const double du = relative_difference(owned(a, a.get_solution()),
                                          owned(b, b.get_solution()));
    const double dt = relative_difference(owned(a, a.get_time_derivative()),
                                          owned(b, b.get_time_derivative()));
    if (root())
      std::cout << "  " << what << ": |u - u_ref|/|u_ref| = " << du
                << ", |du/dt - ref|/|ref| = " << dt << " (tolerance "
                << tolerance << ")" << std::endl;
    ifem_tests::check_close(what + ": u", du, 0., tolerance);
    ifem_tests::check_close(what + ": du/dt", dt, 0., tolerance);
  }

  // The state of a at a step, to compare with after a failed solve.
  struct Snapshot
  {
    Snapshot(const NavierStokes<2> &ns)
        : u(owned(ns, ns.get_solution()))
        , dudt(owned(ns, ns.get_time_derivative()))
        , time(ns.time())
        , step(ns.step_number())
    {}
    void
    check_restored(const std::string &what, const NavierStokes<2> &ns) const
    {
      ifem_tests::check(what + ": time restored", ns.time() == time);
      ifem_tests::check(what + ": step restored", ns.step_number() == step);
      const double du = max_difference(owned(ns, ns.get_solution()), u);
      const double dd
        = max_difference(owned(ns, ns.get_time_derivative()), dudt);
      if (root())
        std::cout << "  " << what << ": t, step, u, du/dt restored "
                  << (ns.time() == time && ns.step_number() == step && du == 0.
                          && dd == 0.
                        ? "exactly"
                        : "NOT exactly")
                  << std::endl;
      ifem_tests::check_close(what + ": u restored", du, 0., 0.);
      ifem_tests::check_close(what + ": du/dt restored", dd, 0., 0.);
    }
    TrilinosWrappers::MPI::Vector u, dudt;
    double                        time;
    unsigned int                  step;
  };

  bool
  fails(NavierStokes<2> &ns, const bool use_resolve)
  {
    try
      {
        if (use_resolve)
          ns.resolve();
        else
          ns.advance();
      }
    catch (const ifem::SolverFailure &)
      {
        return true;
      }
    return false;
  }

  void
  test(const Variant &v, const bool test_failure)
  {
    if (root())
      std::cout << v.name << std::endl;
    const NavierStokesParameters params = channel(v);
    NavierStokes<2>              a(comm, params), b(comm, params);
    for (auto *ns : {&a, &b})
      {
        ns->make_mesh();
        ns->setup();
      }
    const TrilinosWrappers::MPI::Vector f1 = force(a, 0.01);
    const TrilinosWrappers::MPI::Vector f2 = force(a, -0.02);
    for (unsigned int step = 1; step <= 2; ++step)
      for (auto *ns : {&a, &b})
        {
          ns->set_external_force(f1);
          ns->advance();
        }

    // Step 3: a with f1, then again with f2; b with f2.
    a.set_external_force(f1);
    a.advance();
    const TrilinosWrappers::MPI::Vector u_f1 = owned(a, a.get_solution());
    a.set_external_force(f2);
    const SolveInfo info = a.resolve();
    b.set_external_force(f2);
    b.advance();
    ifem_tests::check("resolve() took Newton iterations",
                      info.newton_iterations > 0);
    const double change = relative_difference(u_f1, owned(b, b.get_solution()));
    if (root())
      std::cout << "  resolve(): " << info.newton_iterations
                << " Newton iterations; |u(f1) - u(f2)|/|u(f2)| = " << change
                << std::endl;
    ifem_tests::check("the force changes the step's solution (by "
                        + std::to_string(change) + ")",
                      change > 1e-4);
    check_equal("advance(f1) + resolve(f2) = advance(f2)", a, b, v.tolerance);
    // Once more at the converged state: nothing to do.
    const SolveInfo again = a.resolve();
    ifem_tests::check("a second resolve() takes no Newton iteration",
                      again.newton_iterations == 0);
    check_equal("second resolve()", a, b, v.tolerance);
    if (!test_failure)
      return;

    // A failed re-solve of step 4 restores step 3; then step 4 again.
    const Snapshot                step3(a);
    TrilinosWrappers::MPI::Vector f_nan = f2;
    for (const auto i : a.locally_owned_dofs())
      {
        f_nan[i] = std::numeric_limits<double>::quiet_NaN();
        break;
      }
    f_nan.compress(VectorOperation::insert);
    a.set_external_force(f2);
    a.advance();
    a.set_external_force(f_nan);
    ifem_tests::check("resolve() with a NaN force throws SolverFailure",
                      fails(a, true));
    step3.check_restored("failed resolve()", a);
    bool refused = false;
    try
      {
        a.resolve();
      }
    catch (const ExceptionBase &)
      {
        refused = true;
      }
    ifem_tests::check("resolve() after a failed solve is refused", refused);

    a.set_external_force(f2);
    a.advance();
    b.set_external_force(f2);
    b.advance();
    check_equal("step 4 after the failed resolve()", a, b, v.tolerance);

    // The same for a failed advance(): back to step 4.
    const Snapshot step4(a);
    a.set_external_force(f_nan);
    ifem_tests::check("advance() with a NaN force throws SolverFailure",
                      fails(a, false));
    step4.check_restored("failed advance()", a);
    a.set_external_force(f2);
    a.advance();
    a.set_external_force(f1);
    a.resolve();
    b.set_external_force(f1);
    b.advance();
    check_equal("step 5 after the failed advance()", a, b, v.tolerance);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test({"direct solver", false, 0., LS::direct, Precond::ilu, 1e-10}, true);
  test({"direct solver, Tau state = extrapolated, Jacobian reuse = 0.5",
        true,
        0.5,
        LS::direct,
        Precond::ilu,
        1e-10},
       false);
  test({"GMRES + AMG, Jacobian reuse = 0.5",
        false,
        0.5,
        LS::gmres,
        Precond::amg,
        1e-9},
       false);
  return ifem_tests::exit_code();
}
