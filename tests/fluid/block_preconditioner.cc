// `Linear solver/Preconditioner = block` (FGMRES with the block triangular
// preconditioner: AMG on the velocity block, the Cahouet-Chabard Schur
// complement approximation) on the lid-driven cavity at Re = 100.
//
// Argument `solution`: on a 16 x 16 mesh with a refined corner (hanging
// nodes), steady and three BDF2 steps, the block-preconditioned Newton
// gives the solution of the direct solver (Amesos KLU) to solver
// tolerance. The block preconditioner numbers the DoFs velocity first, so
// the two are compared at the mesh vertices, every component.
//
// Arguments `iterations steady` and `iterations bdf2`: the FGMRES
// iterations per Newton step grow by at most 1.3x per refinement from
// 32 x 32 to 64 x 64 to 128 x 128 (steady; three BDF2 steps with dt = 0.01
// from rest), the target of a preconditioner that is robust in h; with
// `bdf2` also: on 64 x 64, dt = 0.001, 0.01 and 0.1 change them by at most
// 2x (robust in dt).
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "../tests.h"
#include "common.h"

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
  cavity(const unsigned int refinements,
         const bool         hanging_nodes,
         const bool         transient,
         const LS           solver,
         const double       dt = 0.01)
  {
    NavierStokesParameters params;
    params.density   = 1.;
    params.viscosity = 0.01;
    if (transient)
      {
        params.time.scheme   = ifem::TimeStepping::Scheme::bdf2;
        params.time.dt       = dt;
        params.time.end_time = 1000. * dt;
      }
    else
      params.time.scheme = ifem::TimeStepping::Scheme::steady;
    ifem_tests::set_unit_box_mesh<2>(params.mesh, refinements, 0.25, true);
    if (!hanging_nodes)
      params.mesh.local_refinement_boxes.clear();
    params.boundary_conditions
      = {make_bc(T::noslip, {0, 1, 2}), make_bc(T::dirichlet, {3}, "1; 0")};
    params.pressure_point            = {0., 0.};
    params.linear_solver             = solver;
    params.preconditioner            = Precond::block;
    params.linear_tolerance          = 1e-10;
    params.newton_tolerance          = 1e-11;
    params.newton_relative_tolerance = 0.;
    params.newton_max_iterations     = 30;
    return params;
  }

  /** max over the mesh vertices and components of |a - b|. */
  double
  vertex_difference(const NavierStokes<2> &a, const NavierStokes<2> &b)
  {
    const auto &ua     = a.get_solution();
    const auto &ub     = b.get_solution();
    double      result = 0.;
    auto        cb     = b.get_dof_handler().begin_active();
    for (const auto &ca : a.get_dof_handler().active_cell_iterators())
      {
        if (ca->is_locally_owned())
          {
            ifem_tests::check("same cells", ca->center() == cb->center());
            for (const unsigned int v : ca->vertex_indices())
              for (unsigned int c = 0; c < 3; ++c)
                result = std::max(result,
                                  std::abs(ua[ca->vertex_dof_index(v, c)]
                                           - ub[cb->vertex_dof_index(v, c)]));
          }
        ++cb;
      }
    return Utilities::MPI::max(result, comm);
  }

  void
  check_solution(const bool transient)
  {
    const std::string what = transient ? "BDF2, 3 steps" : "steady";
    NavierStokes<2>   direct(comm, cavity(4, true, transient, LS::direct));
    NavierStokes<2>   block(comm, cavity(4, true, transient, LS::gmres));
    unsigned int      newton = 0, fgmres = 0;
    for (NavierStokes<2> *ns : {&direct, &block})
      {
        ns->make_mesh();
        ns->setup();
        SolveInfo info;
        if (transient)
          for (unsigned int step = 0; step < 3; ++step)
            info = ns->advance();
        else
          info = ns->solve_steady();
        newton = info.newton_iterations;
        fgmres = info.linear_iterations;
      }
    const double d = vertex_difference(direct, block);
    if (root())
      std::cout << what << ": " << direct.get_dof_handler().n_dofs()
                << " DoFs, block: Newton " << newton << ", FGMRES " << fgmres
                << "; max |u_block - u_direct| at the vertices = "
                << (d < 1e-9 ? "< 1e-9" : std::to_string(d)) << std::endl;
    ifem_tests::check_close(what + ": block = direct", d, 0., 1e-9);
  }

  /** FGMRES iterations per Newton step (over three steps in time). */
  double
  iterations_per_newton_step(const unsigned int refinements,
                             const bool         transient,
                             const double       dt = 0.01)
  {
    NavierStokes<2> ns(comm,
                       cavity(refinements, false, transient, LS::gmres, dt));
    ns.make_mesh();
    ns.setup();
    unsigned int newton = 0, linear = 0;
    for (unsigned int step = 0; step < (transient ? 3 : 1); ++step)
      {
        const SolveInfo info = transient ? ns.advance() : ns.solve_steady();
        newton += info.newton_iterations;
        linear += info.linear_iterations;
      }
    const double per_step = double(linear) / newton;
    if (root())
      std::cout << "  " << ns.get_dof_handler().n_dofs() << " DoFs"
                << (transient ? ", dt = " + std::to_string(dt) : "")
                << ": Newton " << newton << ", FGMRES " << linear
                << ", per Newton step " << per_step << std::endl;
    return per_step;
  }

  void
  check_iterations(const bool transient)
  {
    const std::string what = transient ? "BDF2, dt = 0.01" : "steady";
    if (root())
      std::cout << what << ":" << std::endl;
    std::vector<double> per_step;
    for (const unsigned int refinements : {5u, 6u, 7u})
      per_step.push_back(iterations_per_newton_step(refinements, transient));
    for (unsigned int k = 1; k < per_step.size(); ++k)
      {
        const double growth = per_step[k] / per_step[k - 1];
        if (root())
          std::cout << "  growth at refinement " << k + 5 << ": " << growth
                    << std::endl;
        ifem_tests::check(what + ": iterations grow by at most 1.3x",
                          growth <= 1.3);
      }
    if (!transient)
      return;
    std::vector<double> over_dt;
    for (const double dt : {0.001, 0.1})
      over_dt.push_back(iterations_per_newton_step(6, true, dt));
    over_dt.push_back(per_step[1]);
    const auto [low, high]
      = std::minmax_element(over_dt.begin(), over_dt.end());
    if (root())
      std::cout << "  dt = 0.001 ... 0.1 on 64 x 64: max / min = "
                << *high / *low << std::endl;
    ifem_tests::check("BDF2: dt = 0.001 ... 0.1 change the iterations by at "
                      "most 2x",
                      *high <= 2. * *low);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                mode = argc > 1 ? argv[1] : "solution";
  if (mode == "iterations")
    check_iterations(argc > 2 && std::string(argv[2]) == "bdf2");
  else
    for (const bool transient : {false, true})
      check_solution(transient);
  return ifem_tests::exit_code();
}
