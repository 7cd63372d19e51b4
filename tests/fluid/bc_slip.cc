// Slip walls (u.n = 0, free tangential velocity) against exact solutions.
//
// Plug flow u = U d (a constant vector along the channel axis d), p = 0, in
// a channel with a Dirichlet inlet u = U d, slip side walls and a
// do-nothing outlet, is an exact Navier-Stokes solution that lies in the
// Q1Q1 space: grad u = 0, so the strong residual r_M, div u, the viscous
// term and the natural condition mu grad(u) n - p n = 0 all vanish and
// the stabilization terms are zero. The discrete solution is therefore u_h
// = U d and p_h = 0 to solver tolerance -- but only if the slip constraint
// removes exactly the normal component of the velocity at every wall node
// (a wrong normal, or a wall node left free or fully fixed, would change
// the flow). Cases:
//   1. 2d channel [0,4] x [0,1], walls y = 0, 1 (normals along an axis);
//   2. the same channel rotated by 30 degrees (normals (-sin, cos): no
//      axis), started from rest;
//   3. a 3d box [0,2] x [0,1] x [0,1] rotated about two axes, slip on all
//      four side walls (the edges where two slip walls meet get the
//      two-normal constraint), GMRES + ILU;
//   4. case 2 with hanging nodes on the slip walls (cells next to the
//      walls of the inlet half refined once more).
// A curved slip wall: the annulus r1 < r < r2 with the inner wall turning
// (u = omega r1 e_theta at r1) and a slip outer wall. With the Laplacian
// form the natural condition there is (d u/d n) . t = d u_theta/dr = 0
// (not the stress-free r d/dr(u_theta/r) = 0, whose solution would be the
// rigid rotation). The steady solution u_theta = A r + B/r with
// u_theta(r1) = omega r1 and u_theta'(r2) = 0:
//   A = omega r1^2/(r1^2 + r2^2), B = A r2^2,
// p' = rho u_theta^2/r (an exact Navier-Stokes solution for any Re). It is
// not in Q1, so the check is the L2 velocity error: order 2 (>= 1.8) on
// levels 2-4 with a Q2 mapping, and the normal velocity at the outer wall
// nodes zero to rounding (the constraint uses the mapping's normals, which
// are nowhere axis-aligned except at 4 points). The rigid rotation is far
// (> 10 times the error) from the solution: the test tells the two
// conditions apart.
// The Newton start is zero velocity, so the solver has to find the flow.
// Argument "short" (the 2-rank run): the annulus on levels 2-3 only.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  using T = BoundaryCondition::Type;

  BoundaryCondition
  make_bc(const T                                type,
          const std::vector<types::boundary_id> &ids,
          const std::string                     &function = "")
  {
    BoundaryCondition bc;
    bc.type            = type;
    bc.ids             = ids;
    bc.vector_function = function;
    bc.name            = "test/";
    return bc;
  }

  // max over the mesh vertices of |u_h - u| and |p_h - p| for the constant
  // exact velocity @p u and pressure 0, and the largest |u_h . n_wall| is
  // implied (u is tangential).
  template <int dim>
  std::pair<double, double>
  nodal_errors(const NavierStokes<dim> &ns, const Tensor<1, dim> &u)
  {
    double      eu = 0, ep = 0;
    const auto &solution = ns.get_solution();
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            for (unsigned int c = 0; c < dim; ++c)
              eu = std::max(eu,
                            std::abs(solution[cell->vertex_dof_index(v, c)]
                                     - u[c]));
            ep = std::max(ep,
                          std::abs(solution[cell->vertex_dof_index(v, dim)]));
          }
    return {Utilities::MPI::max(eu, MPI_COMM_WORLD),
            Utilities::MPI::max(ep, MPI_COMM_WORLD)};
  }

  // Rotation of the plane by @p angle (2d), or about z then about x (3d).
  template <int dim>
  Tensor<2, dim>
  rotation(const double a, const double b)
  {
    Tensor<2, dim> r;
    if (dim == 2)
      {
        r[0][0] = std::cos(a);
        r[0][1] = -std::sin(a);
        r[1][0] = std::sin(a);
        r[1][1] = std::cos(a);
      }
    else
      {
        Tensor<2, dim> rz, rx;
        rz[0][0] = std::cos(a);
        rz[0][1] = -std::sin(a);
        rz[1][0] = std::sin(a);
        rz[1][1] = std::cos(a);
        rz[2][2] = 1;
        rx[0][0] = 1;
        rx[1][1] = std::cos(b);
        rx[1][2] = -std::sin(b);
        rx[2][1] = std::sin(b);
        rx[2][2] = std::cos(b);
        r        = rx * rz;
      }
    return r;
  }

  template <int dim>
  void
  plug_flow(const std::string &name,
            const double       angle_a,
            const double       angle_b,
            const bool         hanging)
  {
    const bool     root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const double   U    = 1.5;
    const auto     R    = rotation<dim>(angle_a, angle_b);
    Tensor<1, dim> axis;
    axis[0]                = 1.;
    const Tensor<1, dim> u = U * (R * axis);

    NavierStokesParameters params;
    params.density   = 1.;
    params.viscosity = 0.01;
    std::string inflow;
    for (unsigned int d = 0; d < dim; ++d)
      inflow += (d ? "; " : "") + Utilities::to_string(u[d], 17);
    params.boundary_conditions.push_back(make_bc(T::dirichlet, {0}, inflow));
    std::vector<types::boundary_id> walls;
    for (unsigned int i = 2; i < 2 * dim; ++i)
      walls.push_back(i);
    params.boundary_conditions.push_back(make_bc(T::slip, walls));
    params.boundary_conditions.push_back(make_bc(T::do_nothing, {1}));
    params.linear_solver    = dim == 2
                                ? NavierStokesParameters::LinearSolver::direct
                                : NavierStokesParameters::LinearSolver::gmres;
    params.linear_tolerance = 1e-12;
    params.newton_tolerance = 1e-11;

    NavierStokes<dim>         ns(MPI_COMM_WORLD, params);
    auto                     &tria = ns.get_triangulation();
    std::vector<unsigned int> repetitions(dim, 1);
    repetitions[0] = dim == 2 ? 4 : 2;
    Point<dim> top;
    for (unsigned int d = 0; d < dim; ++d)
      top[d] = d == 0 ? repetitions[0] : 1.;
    GridGenerator::subdivided_hyper_rectangle(tria,
                                              repetitions,
                                              Point<dim>(),
                                              top,
                                              true);
    // The coarse mesh is on every rank: rotating it before refining moves
    // every vertex once.
    GridTools::transform([&](const Point<dim> &x) { return Point<dim>(R * x); },
                         tria);
    tria.refine_global(dim == 2 ? 3 : 2);
    if (hanging)
      {
        const auto Rt = transpose(R);
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const Point<dim> x(Rt * cell->center());
              if (x[0] < 0.5 * top[0] && (x[1] < 0.2 || x[1] > 0.8))
                cell->set_refine_flag();
            }
        tria.execute_coarsening_and_refinement();
      }
    ns.setup();
    const SolveInfo info     = ns.solve_steady();
    const auto [eu, ep]      = nodal_errors(ns, u);
    const unsigned int n_dof = ns.get_dof_handler().n_dofs();
    if (root)
      std::cout << name << ": " << n_dof << " DoFs, Newton converged "
                << (info.final_residual <= 1e-11 ? "yes" : "no")
                << ", max|u_h - U d| < 1e-9: " << (eu < 1e-9 ? "yes" : "no")
                << ", max|p_h| < 1e-9: " << (ep < 1e-9 ? "yes" : "no")
                << std::endl;
    ifem_tests::check_close(name + ": max nodal |u_h - U d|", eu, 0., 1e-9);
    ifem_tests::check_close(name + ": max nodal |p_h|", ep, 0., 1e-9);
    ifem_tests::check(name + ": Newton converged",
                      info.final_residual <= 1e-11);
    // Hanging nodes on the slip walls: the mesh must really have them.
    if (hanging)
      {
        AffineConstraints<double> hanging_nodes;
        DoFTools::make_hanging_node_constraints(ns.get_dof_handler(),
                                                hanging_nodes);
        ifem_tests::check(name + ": hanging nodes present",
                          Utilities::MPI::sum(static_cast<unsigned int>(
                                                hanging_nodes.n_constraints()),
                                              MPI_COMM_WORLD)
                            > 0);
      }
  }
  void
  annulus(const unsigned int max_level)
  {
    const bool   root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const double r1 = 0.5, r2 = 1., omega = 1.;
    const double A = omega * r1 * r1 / (r1 * r1 + r2 * r2), B = A * r2 * r2;
    const auto   u_theta = [&](const double r) { return A * r + B / r; };
    const FunctionFromFunctionObjects<2> exact(
      {[&](const Point<2> &x) { return -u_theta(x.norm()) * x[1] / x.norm(); },
       [&](const Point<2> &x) { return u_theta(x.norm()) * x[0] / x.norm(); },
       [](const Point<2> &) { return 0.; }});
    const FunctionFromFunctionObjects<2> rigid(
      {[&](const Point<2> &x) { return -omega * x[1]; },
       [&](const Point<2> &x) { return omega * x[0]; },
       [](const Point<2> &) { return 0.; }});
    if (root)
      std::cout << "Annulus, inner wall turning, slip outer wall: u_theta = "
                   "A r + B/r\nlevel  DoFs  |u - u_h|_L2  order  "
                   "max|u_h.n|_outer  |u_h - rigid|_L2\n";
    double last = 0;
    for (unsigned int level = 2; level <= max_level; ++level)
      {
        NavierStokesParameters params;
        params.density                 = 1.;
        params.viscosity               = 0.1;
        params.mapping_degree          = 2;
        params.mesh.grid_generator     = "hyper_shell";
        params.mesh.grid_arguments     = "0,0 : 0.5 : 1 : 8 : true";
        params.mesh.global_refinements = level;
        params.boundary_conditions
          = {make_bc(T::dirichlet, {0}, "-y; x"), make_bc(T::slip, {1})};
        params.pressure_point   = {r1, 0.};
        params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
        params.newton_tolerance = 1e-12;
        NavierStokes<2> ns(MPI_COMM_WORLD, params);
        ns.make_mesh();
        ns.setup();
        const SolveInfo info = ns.solve_steady();
        ifem_tests::check("annulus: Newton converged",
                          info.final_residual <= 1e-12);

        const ComponentSelectFunction<2> velocity(std::make_pair(0u, 2u), 3);
        Vector<double> cellwise(ns.get_triangulation().n_active_cells());
        const auto     l2 = [&](const Function<2> &f) {
          VectorTools::integrate_difference(ns.get_mapping(),
                                            ns.get_dof_handler(),
                                            ns.get_solution(),
                                            f,
                                            cellwise,
                                            QGauss<2>(4),
                                            VectorTools::L2_norm,
                                            &velocity);
          return VectorTools::compute_global_error(ns.get_triangulation(),
                                                   cellwise,
                                                   VectorTools::L2_norm);
        };
        const double error = l2(exact), to_rigid = l2(rigid);
        double       un = 0;
        const auto  &s  = ns.get_solution();
        for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              if (std::abs(cell->vertex(v).norm() - r2) < 1e-10)
                un = std::max(un,
                              std::abs(s[cell->vertex_dof_index(v, 0)]
                                         * cell->vertex(v)[0]
                                       + s[cell->vertex_dof_index(v, 1)]
                                           * cell->vertex(v)[1]));
        un                 = Utilities::MPI::max(un, MPI_COMM_WORLD);
        const double order = last > 0 ? std::log2(last / error) : 0.;
        if (root)
          std::cout << level << "  " << ns.get_dof_handler().n_dofs() << "  "
                    << std::scientific << std::setprecision(2) << error << "  "
                    << std::fixed << order << "  "
                    << (un < 1e-12 ? "< 1e-12" : "LARGE") << "  "
                    << std::scientific << to_rigid << std::endl;
        ifem_tests::check_close("annulus: u_h.n at the slip wall",
                                un,
                                0.,
                                1e-12);
        if (last > 0)
          ifem_tests::check("annulus: L2 order >= 1.8", order >= 1.8);
        ifem_tests::check("annulus: far from the rigid rotation",
                          to_rigid > 10. * error);
        last = error;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  plug_flow<2>("2d channel, axis-aligned walls", 0., 0., false);
  plug_flow<2>("2d channel rotated by 30 degrees", numbers::PI / 6, 0., false);
  plug_flow<2>("2d rotated channel, hanging nodes on the walls",
               numbers::PI / 6,
               0.,
               true);
  plug_flow<3>("3d box rotated about z and x", 0.4, 0.7, false);
  // "short" (the 2-rank run): the annulus on levels 2-3 only.
  annulus(argc > 1 && std::string(argv[1]) == "short" ? 3 : 4);
  return ifem_tests::exit_code();
}
