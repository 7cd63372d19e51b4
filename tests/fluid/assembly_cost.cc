// The cost of the fluid's assembly per cell (doc/benchmarks.md, "Fluid
// assembly"): NavierStokes<dim>::assemble() at a smooth BDF2 state on the
// unit box (2d: 128 x 128 cells, 3d: 32^3; `--refinements n` sets 2^n
// cells per side), SUPG + PSPG + LSIC, the residual alone, the residual
// with the Jacobian, and the residual of `Nonlinear solver/Residual =
// matrix-free`, each timed over repeated calls, and a product with the
// assembled Jacobian (wall, one rank):
//   fluid_assembly_cost [--dim 2|3] [--refinements n] [--repeat k]
// prints the microseconds per cell of each. A measurement, label
// benchmark; the check is only that the three give the same residual (to
// round-off), so a residual-only path cannot drift from the Jacobian's.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  /** A smooth flow, divergence-free in the x-y plane, and a pressure. */
  template <int dim>
  class State : public Function<dim>
  {
  public:
    explicit State(const double phase)
        : Function<dim>(dim + 1)
        , phase(phase)
    {}

    double
    value(const Point<dim> &p, const unsigned int c) const override
    {
      const double x = p[0], y = p[1];
      if (c == 0)
        return std::sin(M_PI * x + phase) * std::cos(M_PI * y);
      if (c == 1)
        return -std::cos(M_PI * x + phase) * std::sin(M_PI * y);
      if (c == dim)
        return x * y;
      return 0.1 * std::sin(M_PI * p[dim - 1]);
    }

  private:
    const double phase;
  };

  template <int dim>
  void
  run(const unsigned int refinements, const unsigned int repeat)
  {
    const MPI_Comm         comm = MPI_COMM_WORLD;
    NavierStokesParameters params;
    params.density   = 1.;
    params.viscosity = 0.01;
    ifem_tests::set_unit_box_mesh<dim>(params.mesh, refinements, 0., true);
    params.mesh.local_refinement_boxes.clear();
    params.boundary_conditions
      = ifem_tests::wall_inflow_outflow(dim == 2 ? "1; 0" : "1; 0; 0", "0");
    NavierStokes<dim> ns(comm, params);
    params.matrix_free_residual = true;
    NavierStokes<dim> mf(comm, params);
    for (NavierStokes<dim> *n : {&ns, &mf})
      {
        n->make_mesh();
        n->setup();
      }
    ns.set_initial_condition(State<dim>(0.));
    const auto u = ns.get_solution();
    for (NavierStokes<dim> *n : {&ns, &mf})
      {
        n->set_initial_condition(State<dim>(0.1));
        const auto old = n->get_solution();
        n->set_initial_condition(State<dim>(0.2));
        n->set_old_solutions(old, n->get_solution());
        n->set_time_discretization({{1.5, -2., 0.5}}, 0.01);
      }
    const double cells = ns.get_triangulation().n_global_active_cells();

    Timer timer;
    for (unsigned int k = 0; k < repeat; ++k)
      ns.assemble(u, false);
    const double                  residual = timer.wall_time() / repeat;
    TrilinosWrappers::MPI::Vector r        = ns.get_system_rhs();
    timer.restart();
    for (unsigned int k = 0; k < repeat; ++k)
      ns.assemble(u, true);
    const double jacobian = timer.wall_time() / repeat;
    r -= ns.get_system_rhs();
    const double mismatch = r.l2_norm() / ns.get_system_rhs().l2_norm();
    // one product with the assembled Jacobian, for the matrix-free
    // operator's product (one residual) to compare with
    TrilinosWrappers::MPI::Vector product(ns.get_system_rhs());
    timer.restart();
    for (unsigned int k = 0; k < 10 * repeat; ++k)
      ns.get_system_matrix().vmult(product, ns.get_system_rhs());
    const double vmult = timer.wall_time() / (10 * repeat);
    timer.restart();
    mf.assemble(u, false);
    const double setup = timer.wall_time();
    timer.restart();
    for (unsigned int k = 0; k < repeat; ++k)
      mf.assemble(u, false);
    const double matrix_free = timer.wall_time() / repeat;
    r                        = mf.get_system_rhs();
    r -= ns.get_system_rhs();
    const double mf_mismatch = r.l2_norm() / ns.get_system_rhs().l2_norm();

    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << dim << "d, " << cells << " cells, "
                << ns.get_dof_handler().n_dofs() << " DoFs: residual "
                << std::setprecision(3) << 1e6 * residual / cells
                << " us/cell, residual + Jacobian " << 1e6 * jacobian / cells
                << " us/cell (" << residual << " s, " << jacobian
                << " s per assembly), matrix-free residual "
                << 1e6 * matrix_free / cells << " us/cell (" << matrix_free
                << " s, its first call " << setup << " s), Jacobian vmult "
                << 1e6 * vmult / cells << " us/cell (" << vmult
                << " s); residuals agree to " << mismatch << " and "
                << mf_mismatch << std::endl;
    ifem_tests::check_close("residual of both assemblies", mismatch, 0., 1e-12);
    ifem_tests::check_close("matrix-free residual", mf_mismatch, 0., 1e-12);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  unsigned int                     dim = 0, refinements = 0, repeat = 5;
  for (int i = 1; i + 1 < argc; i += 2)
    {
      if (std::strcmp(argv[i], "--dim") == 0)
        dim = std::stoi(argv[i + 1]);
      else if (std::strcmp(argv[i], "--refinements") == 0)
        refinements = std::stoi(argv[i + 1]);
      else if (std::strcmp(argv[i], "--repeat") == 0)
        repeat = std::stoi(argv[i + 1]);
    }
  if (dim != 3)
    run<2>(refinements ? refinements : 7, repeat);
  if (dim != 2)
    run<3>(refinements ? refinements : 5, repeat);
  return ifem_tests::exit_code();
}
