// `Linear solver/Preconditioner = block`, `pcd` and `simple` (FGMRES with
// the block triangular preconditioner: AMG on the velocity block, the
// Cahouet-Chabard, the pressure convection-diffusion or SIMPLE's Schur
// complement approximation).
//
// Argument `solution [block|pcd|simple]`: on the lid-driven cavity at Re = 100,
// 16 x 16 with a refined corner (hanging nodes), steady and three BDF2 steps,
// the block-preconditioned Newton gives the solution of the direct solver
// (Amesos KLU) to solver tolerance; with `pcd` or `simple` also on DFG 2D-2's
// channel (level 1, the cylinder's ring refined once more: hanging nodes, an
// inflow whose pressure the PCD Laplacian holds at zero, a curved
// boundary), three BDF2 steps from the Poiseuille flow at Re = 100. The
// block preconditioner numbers the DoFs velocity first, so the two are
// compared at the mesh vertices, every component.
//
// Arguments `iterations steady [pcd]` and `iterations bdf2 [pcd]`: the FGMRES
// iterations per Newton step grow by at most 1.3x per refinement from
// 32 x 32 to 64 x 64 to 128 x 128 (steady; three BDF2 steps with dt = 0.01
// from rest), the target of a preconditioner that is robust in h; with
// `bdf2` also: on 64 x 64, dt = 0.001, 0.01 and 0.1 change them by at most
// 2x (robust in dt).
//
// Arguments `iterations dfg [pcd|simple] [fine]`: the same two criteria on
// DFG 2D-2's channel with the solver settings of prm/dfg_2d2.prm, the runs
// of tools/bench_preconditioners.py --cases dfg dt (levels 1, 2, 3 at dt
// 0.01, 10 steps, or 2, 3, 4 with `fine`; dt 0.001, 0.01, 0.1 at level 2, 5
// steps). No approximation meets them (doc/benchmarks.md), so this is a
// measurement, not a ctest.
//
// `simple` (SIMPLE's Schur approximation) is not robust in the steady
// viscous limit, so its ctests run `solution` only.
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

  /** The preconditioner under test (`block` unless the arguments say). */
  Precond preconditioner = Precond::block;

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
    params.preconditioner            = preconditioner;
    params.linear_tolerance          = 1e-10;
    params.newton_tolerance          = 1e-11;
    params.newton_relative_tolerance = 0.;
    params.newton_max_iterations     = 30;
    return params;
  }

  /**
   * DFG 2D-2's channel (prm/dfg_2d2.prm: rho = 1, mu = 1e-3, the
   * parabolic inflow at full strength, Re = 100) at Global refinements
   * @p refinements, with the cylinder's ring refined once more if @p ring,
   * BDF2 with @p dt, starting from the inflow profile everywhere.
   */
  NavierStokesParameters
  channel(const LS           solver,
          const unsigned int refinements = 1,
          const bool         ring        = true,
          const double       dt          = 0.01)
  {
    const std::string      inflow = "4*1.5*y*(0.41-y)/0.41^2; 0";
    NavierStokesParameters params;
    params.density                 = 1.;
    params.viscosity               = 1e-3;
    params.time.scheme             = ifem::TimeStepping::Scheme::bdf2;
    params.time.dt                 = dt;
    params.time.end_time           = 1000. * dt;
    params.mesh.grid_generator     = "channel_with_cylinder";
    params.mesh.grid_arguments     = "0.03 : 2 : 2.0 : true";
    params.mesh.global_refinements = refinements;
    if (ring)
      {
        ifem::MeshParameters::Box box;
        box.lower                          = {0.145, 0.145};
        box.upper                          = {0.255, 0.255};
        box.levels                         = 1;
        params.mesh.local_refinement_boxes = {box};
      }
    params.mapping_degree = 2;
    // tau from the extrapolated state and lethe's viscous constant, as
    // prm/dfg_2d2.prm: the Jacobian is exact and Newton quadratic.
    params.tau_extrapolated     = true;
    params.tau_viscous_constant = 12.;
    params.boundary_conditions  = {make_bc(T::dirichlet, {0}, inflow),
                                   make_bc(T::noslip, {2, 3}),
                                   make_bc(T::do_nothing, {1})};
    params.initial_velocity     = inflow;
    params.linear_solver        = solver;
    params.preconditioner       = preconditioner;
    params.linear_tolerance     = 1e-10;
    // The residual of the direct solve stagnates at a few 1e-9 (the
    // assembly's round-off on this mesh).
    params.newton_tolerance          = 1e-8;
    params.newton_relative_tolerance = 0.;
    params.newton_max_iterations     = 30;
    return params;
  }

  /** FGMRES iterations per Newton step on the channel with the solver
      settings of prm/dfg_2d2.prm, over @p steps steps. */
  double
  channel_iterations(const unsigned int refinements,
                     const double       dt,
                     const unsigned int steps)
  {
    NavierStokesParameters params = channel(LS::gmres, refinements, false, dt);
    params.newton_tolerance       = 1e-8;
    params.newton_relative_tolerance = 1e-5;
    params.newton_max_iterations     = 25;
    params.jacobian_reuse            = 0.6;
    params.linear_tolerance          = 1e-6;
    NavierStokes<2> ns(comm, params);
    ns.make_mesh();
    ns.setup();
    unsigned int newton = 0, linear = 0;
    for (unsigned int step = 0; step < steps; ++step)
      {
        const SolveInfo info = ns.advance();
        newton += info.newton_iterations;
        linear += info.linear_iterations;
      }
    const double per_step = double(linear) / newton;
    if (root())
      std::cout << "  level " << refinements << ", "
                << ns.get_dof_handler().n_dofs() << " DoFs, dt = " << dt
                << ": Newton " << newton << ", FGMRES " << linear
                << ", per Newton step " << per_step << std::endl;
    return per_step;
  }

  void
  check_channel_iterations(const std::vector<unsigned int> &levels)
  {
    if (root())
      std::cout << "DFG 2D-2 channel, dt = 0.01, 10 steps:" << std::endl;
    std::vector<double> per_step;
    for (const unsigned int refinements : levels)
      per_step.push_back(channel_iterations(refinements, 0.01, 10));
    for (unsigned int k = 1; k < per_step.size(); ++k)
      {
        const double growth = per_step[k] / per_step[k - 1];
        if (root())
          std::cout << "  growth at level " << levels[k] << ": " << growth
                    << std::endl;
        ifem_tests::check("DFG 2D-2: iterations grow by at most 1.3x",
                          growth <= 1.3);
      }
    std::vector<double> over_dt;
    for (const double dt : {0.001, 0.01, 0.1})
      over_dt.push_back(channel_iterations(2, dt, 5));
    const auto [low, high]
      = std::minmax_element(over_dt.begin(), over_dt.end());
    if (root())
      std::cout << "  dt = 0.001 ... 0.1 at level 2: max / min = "
                << *high / *low << std::endl;
    ifem_tests::check("DFG 2D-2: dt = 0.001 ... 0.1 change the iterations "
                      "by at most 2x",
                      *high <= 2. * *low);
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

  /** The block-preconditioned solution against the direct one: the
      cavity (steady or BDF2) or, with @p dfg, the channel (BDF2). */
  void
  check_solution(const bool transient, const bool dfg = false)
  {
    const std::string what = std::string(dfg ? "DFG 2D-2 channel, " : "")
                             + (transient ? "BDF2, 3 steps" : "steady");
    NavierStokes<2> direct(comm,
                           dfg ? channel(LS::direct)
                               : cavity(4, true, transient, LS::direct));
    NavierStokes<2> block(comm,
                          dfg ? channel(LS::gmres)
                              : cavity(4, true, transient, LS::gmres));
    unsigned int    newton = 0, fgmres = 0;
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
  const auto                       has  = [&](const std::string &option) {
    return std::find(argv + 1, argv + argc, option) != argv + argc;
  };
  if (has("pcd"))
    preconditioner = Precond::pcd;
  if (has("simple"))
    preconditioner = Precond::simple;
  if (mode == "iterations" && has("dfg"))
    check_channel_iterations(has("fine") ? std::vector<unsigned int>{2, 3, 4}
                                         : std::vector<unsigned int>{1, 2, 3});
  else if (mode == "iterations")
    check_iterations(has("bdf2"));
  else
    {
      for (const bool transient : {false, true})
        check_solution(transient);
      if (preconditioner != Precond::block)
        check_solution(true, true);
    }
  return ifem_tests::exit_code();
}
