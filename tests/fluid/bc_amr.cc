// NavierStokes::refine_flagged_cells() on a running solution.
//
// Refining nests the Q1 spaces, so the transferred solution must be the
// old finite element function itself:
//   (a) its values at the old vertices are the old values (to rounding);
//   (b) its moments int u_c x^a y^b (a, b <= 2, exact Gauss rule) are the
//       old moments, which checks the new vertices too;
//   (c) the hanging node constraints of the new mesh hold for it.
// Checked for the solution and the BDF time derivative, after which the
// solve goes on:
//   1. Couette flow with a ramped wall, u = (t y, 0), p = 0, with the body
//      force f = (rho y, 0): linear in x and t, so Q1 in space and BDF2 in
//      time are exact (r_M = 0, du/dt = (y, 0)); Dirichlet inlet and top
//      wall, no-slip bottom, do-nothing outlet. BDF2, 3 steps, half of the
//      cells (x < L/2) refined, 3 more steps: u_h, p_h and du/dt stay exact
//      to solver tolerance -- which also needs u^n and u^{n-1} transferred
//      (BDF2 uses both), and the hanging node constraints on the refined
//      interface. 2d and 3d.
//   2. Steady Poiseuille flow (parabola in, do-nothing out; not nodally
//      exact, see bc_pressure.cc), the middle half 0.5 < x < 1.5 refined,
//      solved again: the L2 velocity error against the parabola (in the
//      refined part and overall) and the error of the flux against 2/3 U H
//      must lie between those of the coarse mesh and of the mesh refined
//      everywhere.
//   3. Periodic Poiseuille flow (body force, no-slip walls), the half x < 1
//      refined, so that fine cells at x = 0 face coarse ones at x = 2
//      across the periodic boundary: (a)-(c), all constraints (periodicity
//      included) hold, and the re-solved L2 error converges at order >= 1.7
//      between level 3 and level 4 meshes refined the same way.
// After each refinement all constraints (hanging nodes, periodicity,
// Dirichlet) must hold for the new solution.
// Run on 1 and 2 ranks (p4est repartitions after the refinement, so the
// old vertex values are gathered on every rank).
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  using T = BoundaryCondition::Type;

  bool
  root()
  {
    return Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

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

  using Key = std::array<long long, 3>;

  template <int dim>
  Key
  key(const Point<dim> &x)
  {
    Key k{{0, 0, 0}};
    for (unsigned int d = 0; d < dim; ++d)
      k[d] = std::llround(x[d] * 1e9);
    return k;
  }

  // The values of @p v at every vertex of the mesh, gathered on all ranks.
  template <int dim>
  std::map<Key, std::vector<double>>
  vertex_values(const NavierStokes<dim>             &ns,
                const TrilinosWrappers::MPI::Vector &v)
  {
    std::vector<double> mine;
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int i : cell->vertex_indices())
          {
            for (unsigned int d = 0; d < dim; ++d)
              mine.push_back(cell->vertex(i)[d]);
            for (unsigned int c = 0; c <= dim; ++c)
              mine.push_back(v[cell->vertex_dof_index(i, c)]);
          }
    std::map<Key, std::vector<double>> all;
    for (const auto &part : Utilities::MPI::all_gather(MPI_COMM_WORLD, mine))
      for (unsigned int i = 0; i < part.size(); i += 2 * dim + 1)
        {
          Point<dim> x;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] = part[i + d];
          all[key(x)] = std::vector<double>(part.begin() + i + dim,
                                            part.begin() + i + 2 * dim + 1);
        }
    return all;
  }

  // int v_c x^a y^b over the domain for every component c and a, b <= 2.
  template <int dim>
  std::vector<double>
  moments(const NavierStokes<dim> &ns, const TrilinosWrappers::MPI::Vector &v)
  {
    const QGauss<dim>           quadrature(3);
    FEValues<dim>               fe_values(ns.get_mapping(),
                            ns.get_fe(),
                            quadrature,
                            update_values | update_quadrature_points
                              | update_JxW_values);
    std::vector<Vector<double>> values(quadrature.size(),
                                       Vector<double>(dim + 1));
    std::vector<double>         m((dim + 1) * 9, 0.);
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(v, values);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const Point<dim> &x = fe_values.quadrature_point(q);
              for (unsigned int c = 0; c <= dim; ++c)
                for (unsigned int a = 0; a < 3; ++a)
                  for (unsigned int b = 0; b < 3; ++b)
                    m[c * 9 + a * 3 + b] += values[q][c] * std::pow(x[0], a)
                                            * std::pow(x[1], b)
                                            * fe_values.JxW(q);
            }
        }
    std::vector<double> total(m.size());
    Utilities::MPI::sum(ArrayView<const double>(m),
                        MPI_COMM_WORLD,
                        ArrayView<double>(total));
    return total;
  }

  // |v_i - sum_j c_ij v_j| over the hanging node constraints of the mesh;
  // also returns how many there are (summed over ranks).
  template <int dim>
  std::pair<double, unsigned int>
  hanging_node_defect(const NavierStokes<dim>             &ns,
                      const TrilinosWrappers::MPI::Vector &v)
  {
    AffineConstraints<double> hanging(ns.locally_relevant_dofs());
    DoFTools::make_hanging_node_constraints(ns.get_dof_handler(), hanging);
    hanging.close();
    double       defect = 0;
    unsigned int n      = 0;
    for (const auto &line : hanging.get_lines())
      if (ns.locally_owned_dofs().is_element(line.index))
        {
          double value = line.inhomogeneity;
          for (const auto &entry : line.entries)
            value += entry.second * v[entry.first];
          defect = std::max(defect, std::abs(v[line.index] - value));
          ++n;
        }
    return {Utilities::MPI::max(defect, MPI_COMM_WORLD),
            Utilities::MPI::sum(n, MPI_COMM_WORLD)};
  }

  // Refines the cells with center x_lo < x < x_hi and checks (a)-(c) for
  // the solution and the time derivative.
  template <int dim>
  void
  refine_and_check(NavierStokes<dim> &ns,
                   const double       x_lo,
                   const double       x_hi,
                   const std::string &name)
  {
    const auto old_u     = vertex_values(ns, ns.get_solution());
    const auto old_dudt  = vertex_values(ns, ns.get_time_derivative());
    const auto old_mu    = moments(ns, ns.get_solution());
    const auto old_mdudt = moments(ns, ns.get_time_derivative());
    const auto n_cells   = ns.get_triangulation().n_global_active_cells();

    for (const auto &cell : ns.get_triangulation().active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] > x_lo
          && cell->center()[0] < x_hi)
        cell->set_refine_flag();
    ns.refine_flagged_cells();
    ifem_tests::check(name + ": cells were refined",
                      ns.get_triangulation().n_global_active_cells() > n_cells);

    const std::array<const TrilinosWrappers::MPI::Vector *, 2> vectors
      = {{&ns.get_solution(), &ns.get_time_derivative()}};
    const std::array<const std::map<Key, std::vector<double>> *, 2> olds
      = {{&old_u, &old_dudt}};
    const std::array<const std::vector<double> *, 2> old_moments
      = {{&old_mu, &old_mdudt}};
    const std::array<std::string, 2> what = {{"u", "du/dt"}};
    for (unsigned int k = 0; k < 2; ++k)
      {
        const auto   now  = vertex_values(ns, *vectors[k]);
        double       diff = 0, scale = 1e-300;
        unsigned int found = 0;
        for (const auto &[x, values] : *olds[k])
          {
            const auto it = now.find(x);
            if (it == now.end())
              continue;
            ++found;
            for (unsigned int c = 0; c <= dim; ++c)
              {
                diff  = std::max(diff, std::abs(it->second[c] - values[c]));
                scale = std::max(scale, std::abs(values[c]));
              }
          }
        ifem_tests::check(name + ": every old vertex is a new vertex ("
                            + what[k] + ")",
                          found == olds[k]->size());
        ifem_tests::check_close(name + ": " + what[k]
                                  + " at the old vertices unchanged",
                                diff / scale,
                                0.,
                                1e-13);
        const auto m  = moments(ns, *vectors[k]);
        double     dm = 0, ms = 1e-300;
        for (unsigned int i = 0; i < m.size(); ++i)
          {
            dm = std::max(dm, std::abs(m[i] - (*old_moments[k])[i]));
            ms = std::max(ms, std::abs((*old_moments[k])[i]));
          }
        ifem_tests::check_close(name + ": moments of " + what[k] + " unchanged",
                                dm / ms,
                                0.,
                                1e-12);
        const auto [defect, n] = hanging_node_defect(ns, *vectors[k]);
        ifem_tests::check(name + ": hanging nodes exist", n > 0);
        ifem_tests::check_close(name + ": hanging node constraints of "
                                  + what[k],
                                defect / scale,
                                0.,
                                1e-13);
        if (root())
          std::cout << "  " << what[k] << ": " << found
                    << " old vertices unchanged: "
                    << (diff / scale < 1e-13 ? "yes" : "no")
                    << ", moments unchanged: "
                    << (dm / ms < 1e-12 ? "yes" : "no")
                    << ", hanging node constraints hold: "
                    << (defect / scale < 1e-13 ? "yes" : "no") << std::endl;
      }
    // All constraints of the new mesh (hanging nodes, periodicity, the
    // Dirichlet data) hold for the new solution.
    TrilinosWrappers::MPI::Vector u(ns.locally_owned_dofs(), MPI_COMM_WORLD);
    u                                         = ns.get_solution();
    TrilinosWrappers::MPI::Vector distributed = u;
    ns.get_constraints().distribute(distributed);
    distributed -= u;
    const double defect = distributed.linfty_norm() / u.linfty_norm();
    ifem_tests::check_close(name + ": all constraints hold for u",
                            defect,
                            0.,
                            1e-13);
  }

  // Max nodal error of u_h, p_h and du/dt against u = (t y, 0), p = 0.
  template <int dim>
  double
  couette_error(const NavierStokes<dim> &ns)
  {
    double       e = 0;
    const auto  &u = ns.get_solution();
    const auto  &a = ns.get_time_derivative();
    const double t = ns.time();
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          {
            const double y = cell->vertex(v)[1];
            for (unsigned int c = 0; c <= dim; ++c)
              {
                const unsigned int i = cell->vertex_dof_index(v, c);
                e                    = std::max({e,
                                                 std::abs(u[i] - (c == 0 ? t * y : 0.)),
                                                 std::abs(a[i] - (c == 0 ? y : 0.))});
              }
          }
    return Utilities::MPI::max(e, MPI_COMM_WORLD);
  }

  template <int dim>
  void
  ramped_couette()
  {
    const std::string name = "Ramped Couette (" + std::to_string(dim) + "d)";
    if (root())
      std::cout << name << ", BDF2, refined after step 3" << std::endl;
    NavierStokesParameters params;
    params.density             = 1.3;
    params.viscosity           = 0.02;
    params.mesh.grid_generator = "subdivided_hyper_rectangle";
    params.mesh.grid_arguments
      = dim == 2 ? "2,1 : 0,0 : 2,1 : true" : "2,1,1 : 0,0,0 : 2,1,1 : true";
    params.mesh.global_refinements = dim == 2 ? 3 : 1;
    const std::string zero         = dim == 2 ? "0" : "0; 0";
    params.boundary_conditions = {make_bc(T::dirichlet, {0}, "t*y; " + zero),
                                  make_bc(T::do_nothing, {1}),
                                  make_bc(T::noslip, {2}),
                                  make_bc(T::dirichlet, {3}, "t; " + zero)};
    if (dim == 3)
      params.boundary_conditions.push_back(make_bc(T::slip, {4, 5}));
    params.body_force       = "1.3*y; " + zero;
    params.time.scheme      = ifem::TimeStepping::Scheme::bdf2;
    params.time.dt          = 0.1;
    params.time.end_time    = 0.6;
    params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
    params.newton_tolerance = 1e-12;

    NavierStokes<dim> ns(MPI_COMM_WORLD, params);
    ns.make_mesh();
    ns.setup();
    for (unsigned int step = 0; step < 3; ++step)
      ns.advance();
    // The first BDF2 step is BDF1, exact too for a solution linear in t.
    ifem_tests::check_close(name + ": exact before refinement",
                            couette_error(ns),
                            0.,
                            1e-10);
    refine_and_check(ns, -1., 1., name);
    for (unsigned int step = 0; step < 3; ++step)
      ns.advance();
    const double e = couette_error(ns);
    if (root())
      std::cout << "  after 3 more steps on the refined mesh: u, p, du/dt "
                   "exact to 1e-10: "
                << (e < 1e-10 ? "yes" : "no") << std::endl;
    ifem_tests::check_close(name + ": exact after refinement", e, 0., 1e-10);
  }

  // Periodic Poiseuille flow driven by a body force (nodally exact on a
  // uniform mesh, bc_periodic.cc), refined for x < 1: the cells at the
  // periodic boundary x = 0 are then finer than their partners at x = 2.
  void
  periodic_poiseuille()
  {
    if (root())
      std::cout << "Periodic Poiseuille (2d), x < 1 refined: refined and "
                   "coarse cells meet across the periodic boundary"
                << std::endl;
    const double mu   = 0.1;
    const auto   make = [&](const unsigned int level) {
      NavierStokesParameters params;
      params.density                 = 1.;
      params.viscosity               = mu;
      params.mesh.grid_generator     = "subdivided_hyper_rectangle";
      params.mesh.grid_arguments     = "2,1 : 0,0 : 2,1 : true";
      params.mesh.global_refinements = level;
      BoundaryCondition periodic     = make_bc(T::periodic, {0});
      periodic.periodic_id           = 1;
      params.boundary_conditions     = {periodic, make_bc(T::noslip, {2, 3})};
      params.body_force              = "1; 0";
      params.pressure_point          = {1., 0.};
      params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
      params.newton_tolerance = 1e-12;
      auto ns = std::make_unique<NavierStokes<2>>(MPI_COMM_WORLD, params);
      ns->make_mesh();
      ns->setup();
      ns->solve_steady();
      return ns;
    };
    const FunctionFromFunctionObjects<2> exact(
      {[&](const Point<2> &x) { return x[1] * (1. - x[1]) / (2. * mu); },
       [](const Point<2> &) { return 0.; },
       [](const Point<2> &) { return 0.; }});
    const ComponentSelectFunction<2> velocity(std::make_pair(0u, 2u), 3);
    const auto                       error = [&](const NavierStokes<2> &ns) {
      Vector<double> cellwise(ns.get_triangulation().n_active_cells());
      VectorTools::integrate_difference(ns.get_mapping(),
                                        ns.get_dof_handler(),
                                        ns.get_solution(),
                                        exact,
                                        cellwise,
                                        QGauss<2>(4),
                                        VectorTools::L2_norm,
                                        &velocity);
      return VectorTools::compute_global_error(ns.get_triangulation(),
                                               cellwise,
                                               VectorTools::L2_norm);
    };
    auto         ns = make(3);
    const double e0 = error(*ns);
    refine_and_check(*ns, -1., 1., "Periodic Poiseuille");
    const SolveInfo info = ns->solve_steady();
    ifem_tests::check("periodic Poiseuille: Newton converged on the refined "
                      "mesh",
                      info.final_residual <= 1e-12);
    const double e1 = error(*ns);
    // The same mesh once more refined everywhere (level 4, x < 1 refined
    // once more).
    auto finer = make(4);
    for (const auto &cell : finer->get_triangulation().active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] < 1.)
        cell->set_refine_flag();
    finer->refine_flagged_cells();
    finer->solve_steady();
    const double e2    = error(*finer);
    const double order = std::log2(e1 / e2);
    if (root())
      std::cout << std::scientific << std::setprecision(2)
                << "  L2 error: uniform level 3 " << e0
                << ", level 3 + (x < 1) " << e1 << ", level 4 + (x < 1) " << e2
                << ", order " << std::fixed << order << std::endl;
    // The uniform mesh is nodally exact, the locally refined one is not:
    // where tau jumps, the PSPG term of r_M = -f (the missing -mu Lap u_h)
    // no longer integrates to zero, so e1 is about e0 rather than smaller.
    // On the locally refined meshes the error converges (order 1.85 from
    // level 3 to 4).
    ifem_tests::check("periodic Poiseuille: order >= 1.7 on the locally "
                      "refined meshes",
                      order >= 1.7);
  }

  void
  steady_poiseuille()
  {
    const double U = 1., H = 1., L = 2.;
    if (root())
      std::cout << "Steady Poiseuille (2d), middle half refined" << std::endl;
    const auto make = [&](const unsigned int level) {
      NavierStokesParameters params;
      params.density                 = 1.;
      params.viscosity               = 0.05;
      params.mesh.grid_generator     = "subdivided_hyper_rectangle";
      params.mesh.grid_arguments     = "2,1 : 0,0 : 2,1 : true";
      params.mesh.global_refinements = level;
      params.boundary_conditions = {make_bc(T::dirichlet, {0}, "4*y*(1-y); 0"),
                                    make_bc(T::do_nothing, {1}),
                                    make_bc(T::noslip, {2, 3})};
      params.linear_solver       = NavierStokesParameters::LinearSolver::direct;
      params.newton_tolerance    = 1e-12;
      auto ns = std::make_unique<NavierStokes<2>>(MPI_COMM_WORLD, params);
      ns->make_mesh();
      ns->setup();
      ns->solve_steady();
      return ns;
    };

    const FunctionFromFunctionObjects<2> exact(
      {[&](const Point<2> &x) { return 4. * U * x[1] * (H - x[1]) / (H * H); },
       [](const Point<2> &) { return 0.; },
       [](const Point<2> &) { return 0.; }});
    const ComponentSelectFunction<2> velocity(std::make_pair(0u, 2u), 3);
    // L2 error of the velocity on the cells with x0 < center < x1.
    const auto errors =
      [&](const NavierStokes<2> &ns, const double x0, const double x1) {
        Vector<double> cellwise(ns.get_triangulation().n_active_cells());
        VectorTools::integrate_difference(ns.get_mapping(),
                                          ns.get_dof_handler(),
                                          ns.get_solution(),
                                          exact,
                                          cellwise,
                                          QGauss<2>(4),
                                          VectorTools::L2_norm,
                                          &velocity);
        double e = 0;
        for (const auto &cell : ns.get_triangulation().active_cell_iterators())
          if (cell->is_locally_owned() && cell->center()[0] > x0
              && cell->center()[0] < x1)
            e += std::pow(cellwise[cell->active_cell_index()], 2);
        return std::sqrt(Utilities::MPI::sum(e, MPI_COMM_WORLD));
      };
    // The error of the mean flux (1/L) int u_x against 2/3 U H.
    const auto flux_error = [&](const NavierStokes<2> &ns) {
      const QGauss<2>           quadrature(2);
      FEValues<2>               fe_values(ns.get_mapping(),
                            ns.get_fe(),
                            quadrature,
                            update_values | update_JxW_values);
      std::vector<Tensor<1, 2>> u(quadrature.size());
      double                    q = 0;
      for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[FEValuesExtractors::Vector(0)]
              .get_function_values(ns.get_solution(), u);
            for (unsigned int k = 0; k < quadrature.size(); ++k)
              q += u[k][0] * fe_values.JxW(k);
          }
      const double Q = 2. / 3. * U * H;
      return std::abs(Utilities::MPI::sum(q, MPI_COMM_WORLD) / L - Q) / Q;
    };

    auto         ns     = make(3);
    const double e_mid0 = errors(*ns, 0.5, 1.5), e_all0 = errors(*ns, 0, 2),
                 q0 = flux_error(*ns);
    // The middle half, away from the inlet: new inlet nodes would get the
    // parabola itself, not the interpolant of the old values (as they
    // should), which (b) would see.
    refine_and_check(*ns, 0.5, 1.5, "Steady Poiseuille");
    const SolveInfo info = ns->solve_steady();
    ifem_tests::check("Poiseuille: Newton converged on the refined mesh",
                      info.final_residual <= 1e-12);
    const double e_mid1 = errors(*ns, 0.5, 1.5), e_all1 = errors(*ns, 0, 2),
                 q1 = flux_error(*ns);
    // The same channel refined everywhere: the bound from below.
    const auto   fine   = make(4);
    const double e_mid2 = errors(*fine, 0.5, 1.5), e_all2 = errors(*fine, 0, 2),
                 q2 = flux_error(*fine);
    if (root())
      std::cout << std::scientific << std::setprecision(2)
                << "  mesh: coarse, middle refined, all refined\n"
                << "  L2 error 0.5 < x < 1.5: " << e_mid0 << ", " << e_mid1
                << ", " << e_mid2 << "\n  L2 error, whole channel: " << e_all0
                << ", " << e_all1 << ", " << e_all2 << "\n  flux error: " << q0
                << ", " << q1 << ", " << q2 << std::endl;
    ifem_tests::check("Poiseuille: refined-half error between the coarse and "
                      "the fine one",
                      e_mid2 <= e_mid1 && e_mid1 < e_mid0);
    ifem_tests::check("Poiseuille: total error between the coarse and the "
                      "fine one",
                      e_all2 <= e_all1 && e_all1 < e_all0);
    ifem_tests::check("Poiseuille: flux error between the coarse and the "
                      "fine one",
                      q2 <= q1 && q1 < q0);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ramped_couette<2>();
  ramped_couette<3>();
  steady_poiseuille();
  periodic_poiseuille();
  return ifem_tests::exit_code();
}
