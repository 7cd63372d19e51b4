// Traction, pressure and do-nothing boundaries against plane Poiseuille
// and Womersley flow in the channel [0, L] x [0, H] (ids 0 inlet, 1 outlet,
// 2, 3 no-slip walls), rho = 1.
//
// With the Laplacian form of the viscous term the natural condition is
// mu grad(u) n - p n = t; for a flow u(y) e_x the inlet/outlet normal
// derivative vanishes, so a pressure P (t = -P n) or the traction (P, 0) at
// the inlet and P = 0 (or do-nothing) at the outlet drive the Poiseuille
// flow u = G/(2 mu) y (H - y), G = P/L, whose flux is Q = G H^3/(12 mu).
// The Q1Q1 solution is not nodally exact here (r_M = grad p_h - mu Lap u_h
// = -G e_x on affine Q1 cells: the PSPG/SUPG O(h^2) inconsistency that
// doc/fluid.md describes), so the checks are the flux against Q and its
// observed order (>= 1.8) under refinement:
//   1. pressure inlet, pressure outlet;
//   2. traction inlet (P, 0), do-nothing outlet;
//   3. 3d: the same between no-slip plates y = 0, H with slip side walls
//      z = 0, 1 (the 2d flow is exact there too), pressure inlet and outlet;
//      its flux must equal the 2d flux of the same level to 1e-10;
//   4. Dirichlet parabola at the inlet, do-nothing outlet: the outflow
//      profile stays the parabola (max nodal error on the outlet and on
//      x = 1 -> 0 at order >= 1.8 on levels 4-6) and p_h -> 0 at the
//      outlet (order 1: the PSPG boundary term of the missing -mu Lap u_h).
//   5. Time-periodic pressure P(t) = P0 + P1 sin(omega t) at the inlet,
//      0 at the outlet: plane Womersley flow, exact for any Womersley
//      number: with a = H/2, k = sqrt(i omega/nu), G1 = P1/L,
//        u = G0/(2 mu) y (H - y)
//          + Im[G1/(i omega rho) (1 - cosh(k (y - a))/cosh(k a)) e^{i omega t}]
//        Q = G0 H^3/(12 mu) + Im[G1/(i omega rho) (H - 2 tanh(k a)/k)
//                                e^{i omega t}].
//      Started from the exact field, one period with BDF2; the largest flux
//      error over the period must fall at order >= 1.5 as h and dt halve,
//      and at the finest level be well below the gap between the Womersley
//      and the quasi-steady flux G(t) H^3/(12 mu). The time-periodic
//      traction (P(t), 0) at the inlet gives the same flux history to 1e-10.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <array>
#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <map>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  using T            = BoundaryCondition::Type;
  using LS           = NavierStokesParameters::LinearSolver;
  constexpr double L = 2.;
  constexpr double H = 1.;
  bool
  root()
  {
    return Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  BoundaryCondition
  make_bc(const T                                type,
          const std::vector<types::boundary_id> &ids,
          const std::string                     &vector_function   = "",
          const std::string                     &pressure_function = "0")
  {
    BoundaryCondition bc;
    bc.type              = type;
    bc.ids               = ids;
    bc.vector_function   = vector_function;
    bc.pressure_function = pressure_function;
    bc.name              = "test/";
    return bc;
  }

  // (1/L) int u_x: the mean flux through the cross sections.
  template <int dim>
  double
  flux(const NavierStokes<dim> &ns, const double depth = 1.)
  {
    const QGauss<dim>           quadrature(2);
    FEValues<dim>               fe_values(ns.get_mapping(),
                            ns.get_fe(),
                            quadrature,
                            update_values | update_JxW_values);
    std::vector<Tensor<1, dim>> u(quadrature.size());
    double                      q = 0;
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[FEValuesExtractors::Vector(0)]
            .get_function_values(ns.get_solution(), u);
          for (unsigned int k = 0; k < quadrature.size(); ++k)
            q += u[k][0] * fe_values.JxW(k);
        }
    return Utilities::MPI::sum(q, MPI_COMM_WORLD) / (L * depth);
  }

  template <int dim>
  NavierStokesParameters
  channel(const unsigned int level, const double mu)
  {
    NavierStokesParameters params;
    params.density             = 1.;
    params.viscosity           = mu;
    params.mesh.grid_generator = "subdivided_hyper_rectangle";
    params.mesh.grid_arguments
      = dim == 2 ? "2,1 : 0,0 : 2,1 : true" : "2,1,1 : 0,0,0 : 2,1,1 : true";
    params.mesh.global_refinements = level;
    params.linear_solver           = LS::direct;
    params.newton_tolerance        = 1e-12;
    return params;
  }

  std::map<unsigned int, double> &
  flux_2d()
  {
    static std::map<unsigned int, double> q;
    return q;
  }

  // Cases 1-3: the flux of the pressure-driven channel.
  template <int dim>
  void
  pressure_driven(const std::string &name, const bool traction_inlet)
  {
    const double mu = 0.05, P = 0.2, G = P / L;
    const double Q = G * H * H * H / (12. * mu);
    if (root())
      std::cout << std::defaultfloat << std::setprecision(6) << name
                << ": analytic flux Q = " << Q
                << "\nlevel  DoFs  Q_h  rel_error  order\n";
    double last = 0;
    for (unsigned int level = 1; level <= (dim == 2 ? 4 : 2); ++level)
      {
        NavierStokesParameters params = channel<dim>(level, mu);
        if (traction_inlet)
          params.boundary_conditions
            = {make_bc(T::traction, {0}, dim == 2 ? "0.2; 0" : "0.2; 0; 0"),
               make_bc(T::do_nothing, {1})};
        else
          params.boundary_conditions = {make_bc(T::pressure, {0}, "", "0.2"),
                                        make_bc(T::pressure, {1}, "", "0")};
        params.boundary_conditions.push_back(make_bc(T::noslip, {2, 3}));
        if (dim == 3)
          params.boundary_conditions.push_back(make_bc(T::slip, {4, 5}));
        NavierStokes<dim> ns(MPI_COMM_WORLD, params);
        ns.make_mesh();
        ns.setup();
        const SolveInfo info = ns.solve_steady();
        ifem_tests::check(name + ": Newton converged",
                          info.final_residual <= 1e-12);
        const double q     = flux(ns);
        const double error = std::abs(q - Q) / Q;
        // The slip side walls make the 3d problem the 2d one: the same
        // flux as the 2d run on the same level, to solver tolerance.
        if (dim == 2 && !traction_inlet)
          flux_2d()[level] = q;
        if (dim == 3)
          ifem_tests::check_close(name + ": flux equals the 2d flux, level "
                                    + std::to_string(level),
                                  q,
                                  flux_2d()[level],
                                  1e-10 * Q);
        const double order = last > 0 ? std::log2(last / error) : 0.;
        if (root())
          std::cout << level << "  " << ns.get_dof_handler().n_dofs() << "  "
                    << std::setprecision(6) << std::fixed << q << "  "
                    << std::scientific << std::setprecision(2) << error << "  "
                    << std::fixed << std::setprecision(2) << order << std::endl;
        if (last > 0)
          ifem_tests::check(name + ": flux order >= 1.8 at level "
                              + std::to_string(level),
                            order >= 1.8);
        last = error;
      }
    if (dim == 2)
      ifem_tests::check(name + ": flux within 0.5 % on the finest mesh",
                        last < 5e-3);
  }

  // Case 4: a Dirichlet parabola in, do-nothing out.
  void
  do_nothing_outlet()
  {
    const double mu = 0.05, U = 1.;
    const double dp = 8. * mu * U / (H * H) * L; // exact p(0) - p(L)
    if (root())
      std::cout << "Do-nothing outlet of a Poiseuille channel (Re = "
                << U * H / mu
                << ")\nlevel  outlet: max|u_h - u|/U  order  "
                   "max|p_h|/dp  order  x = 1: max|u_h - u|/U  order\n";
    std::array<double, 3> last = {{0., 0., 0.}}, order = {{0., 0., 0.}};
    for (unsigned int level = 4; level <= 6; ++level)
      {
        NavierStokesParameters params = channel<2>(level, mu);
        params.boundary_conditions
          = {make_bc(T::dirichlet, {0}, "4*y*(1-y); 0"),
             make_bc(T::do_nothing, {1}),
             make_bc(T::noslip, {2, 3})};
        NavierStokes<2> ns(MPI_COMM_WORLD, params);
        ns.make_mesh();
        ns.setup();
        const SolveInfo info = ns.solve_steady();
        ifem_tests::check("do-nothing outlet: Newton converged",
                          info.final_residual <= 1e-12);
        // [0]: velocity at the outlet, [1]: pressure at the outlet,
        // [2]: velocity on the section x = 1.
        std::array<double, 3> e = {{0., 0., 0.}};
        const auto           &s = ns.get_solution();
        for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              {
                const Point<2> x = cell->vertex(v);
                const double   du
                  = std::max(std::abs(s[cell->vertex_dof_index(v, 0)]
                                      - 4. * U * x[1] * (1. - x[1])),
                             std::abs(s[cell->vertex_dof_index(v, 1)]));
                if (std::abs(x[0] - L) < 1e-12)
                  {
                    e[0] = std::max(e[0], du / U);
                    e[1] = std::max(e[1],
                                    std::abs(s[cell->vertex_dof_index(v, 2)])
                                      / dp);
                  }
                if (std::abs(x[0] - 1.) < 1e-12)
                  e[2] = std::max(e[2], du / U);
              }
        for (unsigned int k = 0; k < 3; ++k)
          {
            e[k]     = Utilities::MPI::max(e[k], MPI_COMM_WORLD);
            order[k] = last[k] > 0 ? std::log2(last[k] / e[k]) : 0.;
            last[k]  = e[k];
          }
        if (root())
          std::cout << level << "  " << std::scientific << std::setprecision(2)
                    << e[0] << "  " << std::fixed << order[0] << "  "
                    << std::scientific << e[1] << "  " << std::fixed << order[1]
                    << "  " << std::scientific << e[2] << "  " << std::fixed
                    << order[2] << std::endl;
      }
    // The velocity converges at order 2 (from below on coarse meshes: 1.3,
    // 1.4, 1.75, 1.88 on levels 2-6); the outlet pressure at order 1, the
    // PSPG boundary term of the missing -mu Lap u_h (doc/fluid.md).
    ifem_tests::check("do-nothing outlet: outlet profile order >= 1.8",
                      order[0] >= 1.8);
    ifem_tests::check("do-nothing outlet: profile order at x = 1 >= 1.8",
                      order[2] >= 1.8);
    ifem_tests::check("do-nothing outlet: outlet pressure order >= 0.9",
                      order[1] >= 0.9);
    ifem_tests::check("do-nothing outlet: outlet profile within 0.1 % of U",
                      last[0] < 1e-3);
  }

  // Case 5: Womersley flow.
  struct Womersley
  {
    double mu = 1., omega = 2. * numbers::PI, P0 = 2., P1 = 2.;
    double
    G0() const
    {
      return P0 / L;
    }
    std::complex<double>
    amplitude() const // G1/(i omega rho)
    {
      return (P1 / L) / std::complex<double>(0., omega);
    }
    std::complex<double>
    k() const
    {
      return std::sqrt(std::complex<double>(0., omega / mu));
    }
    double
    u(const double y, const double t) const
    {
      const double a = H / 2.;
      return G0() / (2. * mu) * y * (H - y)
             + std::imag(amplitude()
                         * (1. - std::cosh(k() * (y - a)) / std::cosh(k() * a))
                         * std::exp(std::complex<double>(0., omega * t)));
    }
    double
    flux(const double t) const
    {
      return G0() * H * H * H / (12. * mu)
             + std::imag(amplitude()
                         * (H - 2. * std::tanh(k() * (H / 2.)) / k())
                         * std::exp(std::complex<double>(0., omega * t)));
    }
    double
    quasi_steady_flux(const double t) const
    {
      return (P0 + P1 * std::sin(omega * t)) / L * H * H * H / (12. * mu);
    }
  };

  void
  womersley()
  {
    const Womersley w;
    const double    alpha = H / 2. * std::sqrt(w.omega / w.mu);
    double          gap = 0, q_max = 0;
    for (unsigned int i = 0; i < 100; ++i)
      {
        const double t = i / 100.;
        gap   = std::max(gap, std::abs(w.flux(t) - w.quasi_steady_flux(t)));
        q_max = std::max(q_max, std::abs(w.flux(t)));
      }
    if (root())
      std::cout << "Womersley flow, P(t) = 2 + 2 sin(2 pi t), mu = 1, "
                   "Womersley number "
                << std::setprecision(3) << alpha << ", max|Q| = " << q_max
                << ", max|Q - Q_quasi-steady|/max|Q| = " << gap / q_max
                << "\nny  steps  max_t|Q_h - Q|/max|Q|  order\n";
    double last = 0;
    // The flux after each of the steps of one period, with the inlet as a
    // pressure or as the traction (P(t), 0) (the same condition: sigma n =
    // -P n with n = (-1, 0)).
    const auto run = [&](const unsigned int ny, const bool traction) {
      const unsigned int     n_steps = 5 * ny / 2;
      NavierStokesParameters params  = channel<2>(0, w.mu);
      params.mesh.grid_arguments
        = "4," + std::to_string(ny) + " : 0,0 : 2,1 : true";
      params.boundary_conditions
        = {traction ? make_bc(T::traction, {0}, "2 + 2*sin(2*pi*t); 0")
                    : make_bc(T::pressure, {0}, "", "2 + 2*sin(2*pi*t)"),
           make_bc(T::pressure, {1}, "", "0"),
           make_bc(T::noslip, {2, 3})};
      params.time.scheme               = ifem::TimeStepping::Scheme::bdf2;
      params.time.dt                   = 1. / n_steps;
      params.time.end_time             = 1.;
      params.newton_relative_tolerance = 1e-10;
      NavierStokes<2> ns(MPI_COMM_WORLD, params);
      ns.make_mesh();
      ns.setup();
      const FunctionFromFunctionObjects<2> initial(
        {[&](const Point<2> &x) { return w.u(x[1], 0.); },
         [](const Point<2> &) { return 0.; },
         [&](const Point<2> &x) { return w.P0 * (1. - x[0] / L); }});
      ns.set_initial_condition(initial);
      std::vector<std::pair<double, double>> history;
      for (unsigned int step = 0; step < n_steps; ++step)
        {
          ns.advance();
          history.emplace_back(ns.time(), flux(ns));
        }
      return history;
    };
    for (unsigned int ny = 8; ny <= 32; ny *= 2)
      {
        const unsigned int n_steps = 5 * ny / 2;
        const auto         history = run(ny, false);
        double             error   = 0;
        for (const auto &[t, q] : history)
          error = std::max(error, std::abs(q - w.flux(t)));
        if (ny == 8)
          {
            const auto with_traction = run(ny, true);
            double     diff          = 0;
            for (unsigned int i = 0; i < history.size(); ++i)
              diff = std::max(diff,
                              std::abs(history[i].second
                                       - with_traction[i].second));
            ifem_tests::check_close(
              "Womersley: traction inlet = pressure inlet",
              diff / q_max,
              0.,
              1e-10);
          }
        error /= q_max;
        const double order = last > 0 ? std::log2(last / error) : 0.;
        if (root())
          std::cout << ny << "  " << n_steps << "  " << std::scientific
                    << std::setprecision(2) << error << "  " << std::fixed
                    << order << std::endl;
        if (last > 0)
          ifem_tests::check("Womersley: flux error order >= 1.5 at ny = "
                              + std::to_string(ny),
                            order >= 1.5);
        last = error;
      }
    ifem_tests::check("Womersley: error < gap to the quasi-steady flux / 5",
                      last < gap / q_max / 5.);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  pressure_driven<2>("2d, pressure inlet and outlet", false);
  pressure_driven<2>("2d, traction inlet, do-nothing outlet", true);
  pressure_driven<3>("3d, pressure inlet and outlet, slip side walls", false);
  do_nothing_outlet();
  womersley();
  return ifem_tests::exit_code();
}
