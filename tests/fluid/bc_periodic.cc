// Periodic boundaries against exact solutions.
//
// 1. Poiseuille flow driven by a body force f = G e_x between no-slip
//    walls y = 0, H, periodic in x (and in z in 3d): u = G/(2 mu) y (H - y).
//    The discrete problem is exact at the nodes: with u_h = u_h(y) e_x and
//    p_h constant, u_h.grad u_h = 0, div u_h = 0, Lap u_h = 0 on the
//    affine cells, so r_M = -f; the SUPG and PSPG terms are then integrals
//    of tau(y) d(v)/dx over whole periods in x, which vanish for periodic
//    test functions, and what remains is the 1d linear finite element
//    problem -mu u'' = G with the exact load, whose nodal values are exact.
//    So max nodal |u_h - u| is at solver tolerance, and the L2 error is the
//    interpolation error of the parabola: order 2 (ratio 4 per level).
//    Without the periodicity constraints (or with a wrong pairing) the flow
//    would not be x-independent and the check fails.
// 2. Taylor-Green vortex on [0, 2 pi]^2, periodic in x and y:
//    u = (-cos x sin y, sin x cos y) e^{-2 nu t}, so the kinetic energy
//    decays as E(t) = E(0) e^{-4 nu t} (k = 1). BDF2 with dt ~ h; the error
//    of E_h(T)/E_h(0) against e^{-4 nu T} must fall under refinement (h and
//    dt halved) at an observed order >= 1.5 (the scheme is second order in
//    dt; in h it is second order in L2 before SUPG/PSPG dissipation).
// 3. The pressure reference point on the periodic boundary (x = 0 or the
//    same point x = 2, one of them a periodic slave): p_h = the reference
//    value everywhere.
// Argument "short" (the 2-rank run, to keep the default suite fast): without
// the Taylor-Green part (1 and 3 cross ranks there).
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>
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
          const types::boundary_id               partner   = 0,
          const unsigned int                     direction = 0)
  {
    BoundaryCondition bc;
    bc.type               = type;
    bc.ids                = ids;
    bc.periodic_id        = partner;
    bc.periodic_direction = direction;
    bc.name               = "test/";
    return bc;
  }

  template <int dim>
  double
  kinetic_energy(const NavierStokes<dim> &ns)
  {
    const QGauss<dim>                quadrature(3);
    FEValues<dim>                    fe_values(ns.get_mapping(),
                            ns.get_fe(),
                            quadrature,
                            update_values | update_JxW_values);
    const FEValuesExtractors::Vector velocities(0);
    std::vector<Tensor<1, dim>>      u(quadrature.size());
    double                           e = 0;
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[velocities].get_function_values(ns.get_solution(), u);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            e += 0.5 * u[q].norm_square() * fe_values.JxW(q);
        }
    return Utilities::MPI::sum(e, MPI_COMM_WORLD);
  }

  // The pressure reference on a periodic boundary: (0, 0) and (2, 0) are
  // the same point of the periodic channel, and one of their pressure
  // DoFs is a periodic slave. Either must pin p to its value.
  void
  pressure_reference_on_periodic_boundary()
  {
    const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    for (const double x : {0., 2.})
      {
        NavierStokesParameters params;
        params.density                 = 1.;
        params.viscosity               = 0.1;
        params.mesh.grid_generator     = "subdivided_hyper_rectangle";
        params.mesh.grid_arguments     = "2,1 : 0,0 : 2,1 : true";
        params.mesh.global_refinements = 2;
        params.boundary_conditions
          = {make_bc(T::periodic, {0}, 1, 0), make_bc(T::noslip, {2, 3})};
        params.body_force       = "1; 0";
        params.pressure_point   = {x, 0.};
        params.pressure_value   = "0.25";
        params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
        params.newton_tolerance = 1e-12;
        NavierStokes<2> ns(MPI_COMM_WORLD, params);
        ns.make_mesh();
        ns.setup();
        ns.solve_steady();
        double      err = 0;
        const auto &s   = ns.get_solution();
        for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              err = std::max(err,
                             std::abs(s[cell->vertex_dof_index(v, 2)] - 0.25));
        err = Utilities::MPI::max(err, MPI_COMM_WORLD);
        if (root)
          std::cout << "Pressure reference at (" << x
                    << ", 0) on the periodic boundary: p_h = 0.25 everywhere: "
                    << (err < 1e-10 ? "yes" : "no") << std::endl;
        ifem_tests::check_close("pressure reference at (" + std::to_string(x)
                                  + ", 0): p_h - 0.25",
                                err,
                                0.,
                                1e-10);
      }
  }

  template <int dim>
  void
  periodic_poiseuille()
  {
    const bool   root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const double G = 1., mu = 0.1, H = 1.;
    const double u_max = G * H * H / (8. * mu);
    if (root)
      std::cout << "Periodic Poiseuille (" << dim
                << "d), body force G = 1, mu = 0.1, u_max = " << u_max
                << "\nlevel  DoFs  nodal_exact  L2_error  order\n";
    double last = 0;
    for (unsigned int level = (dim == 2 ? 2 : 1); level <= (dim == 2 ? 4 : 2);
         ++level)
      {
        NavierStokesParameters params;
        params.density                 = 1.;
        params.viscosity               = mu;
        params.mesh.grid_generator     = "subdivided_hyper_rectangle";
        params.mesh.grid_arguments     = dim == 2 ? "2,1 : 0,0 : 2,1 : true"
                                                  : "2,1,2 : 0,0,0 : 2,1,2 : true";
        params.mesh.global_refinements = level;
        params.boundary_conditions
          = {make_bc(T::periodic, {0}, 1, 0), make_bc(T::noslip, {2, 3})};
        if (dim == 3)
          params.boundary_conditions.push_back(make_bc(T::periodic, {4}, 5, 2));
        params.body_force = dim == 2 ? "1; 0" : "1; 0; 0";
        // Pinned at a wall vertex away from the periodic boundaries, where
        // the pressure DoF is not a periodic slave.
        params.pressure_point   = dim == 2 ? std::vector<double>{1., 0.}
                                           : std::vector<double>{1., 0., 1.};
        params.pressure_value   = "0.25";
        params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
        params.newton_tolerance = 1e-12;

        NavierStokes<dim> ns(MPI_COMM_WORLD, params);
        ns.make_mesh();
        ns.setup();
        const SolveInfo info = ns.solve_steady();
        ifem_tests::check("periodic Poiseuille: Newton converged",
                          info.final_residual <= 1e-12);

        // Nodal values against the parabola and the pinned pressure.
        double      err      = 0;
        const auto &solution = ns.get_solution();
        for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              {
                const double y = cell->vertex(v)[1];
                for (unsigned int c = 0; c <= dim; ++c)
                  {
                    const double exact = c == 0 ? G / (2. * mu) * y * (H - y)
                                         : c == dim ? 0.25
                                                    : 0.;
                    err
                      = std::max(err,
                                 std::abs(solution[cell->vertex_dof_index(v, c)]
                                          - exact));
                  }
              }
        err = Utilities::MPI::max(err, MPI_COMM_WORLD);
        ifem_tests::check_close("periodic Poiseuille: max nodal error, level "
                                  + std::to_string(level),
                                err / u_max,
                                0.,
                                1e-10);

        std::vector<std::function<double(const Point<dim> &)>> components(
          dim + 1,
          [](const Point<dim> &) { return 0.; });
        components[0] = [&](const Point<dim> &x) {
          return G / (2. * mu) * x[1] * (H - x[1]);
        };
        const FunctionFromFunctionObjects<dim> exact(components);
        Vector<double> cellwise(ns.get_triangulation().n_active_cells());
        const ComponentSelectFunction<dim> velocity_mask(std::make_pair(0u,
                                                                        dim),
                                                         dim + 1);
        VectorTools::integrate_difference(ns.get_mapping(),
                                          ns.get_dof_handler(),
                                          ns.get_solution(),
                                          exact,
                                          cellwise,
                                          QGauss<dim>(4),
                                          VectorTools::L2_norm,
                                          &velocity_mask);
        const double l2
          = VectorTools::compute_global_error(ns.get_triangulation(),
                                              cellwise,
                                              VectorTools::L2_norm);
        const double order = last > 0 ? std::log2(last / l2) : 0.;
        if (root)
          std::cout << level << "  " << ns.get_dof_handler().n_dofs() << "  "
                    << (err / u_max < 1e-10 ? "yes" : "no") << "  "
                    << std::setprecision(4) << std::scientific << l2 << "  "
                    << std::fixed << std::setprecision(2) << order << std::endl;
        if (last > 0)
          ifem_tests::check_close("periodic Poiseuille: L2 order",
                                  order,
                                  2.,
                                  0.05);
        last = l2;
      }
  }

  // One Taylor-Green run: returns E_h(T)/E_h(0).
  double
  taylor_green(const unsigned int level,
               const double       nu,
               const double       end_time,
               const unsigned int n_steps,
               unsigned int      &newton)
  {
    NavierStokesParameters params;
    params.density                 = 1.;
    params.viscosity               = nu;
    params.mesh.grid_generator     = "subdivided_hyper_rectangle";
    params.mesh.grid_arguments     = "2,2 : 0,0 : 6.283185307179586,"
                                     "6.283185307179586 : true";
    params.mesh.global_refinements = level;
    params.boundary_conditions
      = {make_bc(T::periodic, {0}, 1, 0), make_bc(T::periodic, {2}, 3, 1)};
    params.pressure_point = {numbers::PI, numbers::PI};
    params.pressure_value
      = "-0.5*exp(-4*" + Utilities::to_string(nu, 17) + "*t)";
    params.initial_velocity = "-cos(x)*sin(y); sin(x)*cos(y)";
    params.initial_pressure = "-0.25*(cos(2*x)+cos(2*y))";
    params.time.scheme      = ifem::TimeStepping::Scheme::bdf2;
    params.time.dt          = end_time / n_steps;
    params.time.end_time    = end_time;
    params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
    params.newton_tolerance = 1e-12;
    params.newton_relative_tolerance = 1e-10;

    NavierStokes<2> ns(MPI_COMM_WORLD, params);
    ns.make_mesh();
    ns.setup();
    const double e0 = kinetic_energy(ns);
    newton          = 0;
    for (unsigned int step = 0; step < n_steps; ++step)
      newton += ns.advance().newton_iterations;
    return kinetic_energy(ns) / e0;
  }

  void
  taylor_green_decay()
  {
    const bool   root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const double nu = 0.02, end_time = 2.;
    const double exact = std::exp(-4. * nu * end_time);
    if (root)
      std::cout << "Taylor-Green, nu = " << nu << ", T = " << end_time
                << ", E(T)/E(0) exact " << std::setprecision(6) << exact
                << "\nlevel  cells  steps  E_h(T)/E_h(0)  error  order\n";
    double             last      = 0;
    const unsigned int max_level = 4;
    for (unsigned int level = 2; level <= max_level; ++level)
      {
        const unsigned int n_steps = 5u << (level - 2);
        unsigned int       newton  = 0;
        const double ratio = taylor_green(level, nu, end_time, n_steps, newton);
        const double error = std::abs(ratio - exact);
        const double order = last > 0 ? std::log2(last / error) : 0.;
        if (root)
          std::cout << level << "  " << (4u << (2 * level)) << "  " << n_steps
                    << "  " << std::setprecision(5) << std::fixed << ratio
                    << "  " << std::scientific << std::setprecision(2) << error
                    << "  " << std::fixed << std::setprecision(1) << order
                    << std::endl;
        if (last > 0)
          ifem_tests::check("Taylor-Green: KE error order >= 1.5 at level "
                              + std::to_string(level),
                            order >= 1.5);
        last = error;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool short_run = argc > 1 && std::string(argv[1]) == "short";
  periodic_poiseuille<2>();
  periodic_poiseuille<3>();
  pressure_reference_on_periodic_boundary();
  if (!short_run)
    taylor_green_decay();
  return ifem_tests::exit_code();
}
