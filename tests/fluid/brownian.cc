// The random stress of fluctuating hydrodynamics (`Brownian motion`,
// doc/brownian.md).
//   statistics: the stress at every Gauss point of every cell of a 2d
//     (32 x 32, mapped) and a 3d (8^3) mesh over 40 (2d) and 30 (3d) steps,
//     scaled by sqrt(2 k_B T mu / (dV_q dt)), dV_q = JxW: each sample
//     covariance <A_ij A_kl> equals d_ik d_jl + d_il d_jk - (2/d) d_ij d_kl
//     within 4 of its standard errors (the standard error of a diagonal
//     entry is 0.3 % to 0.5 % of it: a factor 2, a trace left in or the
//     cell's volume for dV_q fails by hundreds of them), two Gauss points
//     of a cell are uncorrelated and the mean is zero (4 standard errors),
//     the trace is zero and the same (seed, step, cell) gives the same
//     stresses while another step or seed does not.
//   run: a Taylor-Green vortex in a periodic box (2d, 16 x 16, BDF1) with
//     the random stress, 6 steps: its kinetic energy per step is the
//     stored output (1 and 2 ranks, 1e-10);
//     3 steps + save + load + 3 steps equals the 6 steps (1e-12); Temperature
//     0 with a seed is bitwise the run without the subsection.
//   bad input: a negative temperature, a temperature without a seed, a seed
//     that is no integer and a steady scheme with a temperature are
//     InputErrors naming the entry.
#include <ifem/base/exceptions.h>
#include <ifem/fluid/brownian_stress.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  template <int dim>
  double
  expected_covariance(const unsigned int i,
                      const unsigned int j,
                      const unsigned int k,
                      const unsigned int l)
  {
    return (i == k && j == l) + (i == l && j == k)
           - 2. / dim * (i == j && k == l);
  }

  /** Accumulates the sample moments of the scaled stresses. */
  template <int dim>
  struct Moments
  {
    static constexpr unsigned int n
      = SymmetricTensor<2, dim>::n_independent_components;
    std::vector<double> sum   = std::vector<double>(n * n, 0.);
    std::vector<double> sum2  = std::vector<double>(n * n, 0.);
    std::vector<double> mean  = std::vector<double>(n, 0.);
    std::vector<double> mean2 = std::vector<double>(n, 0.);
    // <A^0_00 A^1_00> of the first two Gauss points of a cell
    double        cross = 0, cross2 = 0;
    double        max_trace = 0;
    unsigned long samples = 0, cells = 0;

    void
    add(const SymmetricTensor<2, dim> &s)
    {
      max_trace = std::max(max_trace, std::abs(trace(s)));
      for (unsigned int a = 0; a < n; ++a)
        {
          const double x = s[s.unrolled_to_component_indices(a)];
          mean[a] += x;
          mean2[a] += x * x;
          for (unsigned int b = 0; b < n; ++b)
            {
              const double y = s[s.unrolled_to_component_indices(b)];
              sum[a * n + b] += x * y;
              sum2[a * n + b] += x * y * x * y;
            }
        }
      ++samples;
    }
  };

  template <int dim>
  void
  check_moments(const Moments<dim> &mo)
  {
    constexpr unsigned int n     = Moments<dim>::n;
    const double           m     = mo.samples;
    double                 worst = 0; // in standard errors
    for (unsigned int a = 0; a < n; ++a)
      {
        const auto ia
          = SymmetricTensor<2, dim>::unrolled_to_component_indices(a);
        const double mu_a    = mo.mean[a] / m;
        const double se_mean = std::sqrt((mo.mean2[a] / m - mu_a * mu_a) / m);
        worst                = std::max(worst, std::abs(mu_a) / se_mean);
        for (unsigned int b = 0; b < n; ++b)
          {
            const auto ib
              = SymmetricTensor<2, dim>::unrolled_to_component_indices(b);
            const double c  = mo.sum[a * n + b] / m;
            const double se = std::sqrt((mo.sum2[a * n + b] / m - c * c) / m);
            const double e
              = expected_covariance<dim>(ia[0], ia[1], ib[0], ib[1]);
            worst = std::max(worst, std::abs(c - e) / se);
            ifem_tests::check_close(std::to_string(dim) + "d <A_"
                                      + std::to_string(ia[0])
                                      + std::to_string(ia[1]) + " A_"
                                      + std::to_string(ib[0])
                                      + std::to_string(ib[1]) + ">",
                                    c,
                                    e,
                                    4. * se);
            if (a == 0 && b == 0)
              std::cout << dim << "d: " << mo.samples
                        << " samples, <A_00 A_00> = " << std::setprecision(4)
                        << c << " against " << e << " (standard error "
                        << se / e * 100 << " %)" << std::endl;
          }
      }
    const double c  = mo.cross / mo.cells;
    const double se = std::sqrt((mo.cross2 / mo.cells - c * c) / mo.cells);
    worst           = std::max(worst, std::abs(c) / se);
    ifem_tests::check_close(std::to_string(dim)
                              + "d <A_00 A_00> of two Gauss points",
                            c,
                            0.,
                            4. * se);
    std::cout << dim << "d: the largest deviation of a covariance or a mean "
              << (worst < 4 ? "is below 4" : "EXCEEDS 4") << " standard errors"
              << std::endl;
    ifem_tests::check_close("trace", mo.max_trace, 0., 1e-12);
  }

  template <int dim>
  void
  statistics(const unsigned int refinements, const unsigned int n_steps)
  {
    Triangulation<dim> tria;
    GridGenerator::hyper_cube(tria, 0., 2.);
    tria.refine_global(refinements);
    // unequal cells and Gauss points: dV_q differs from point to point
    GridTools::transform(
      [](const Point<dim> &x) {
        Point<dim> y = x;
        y[0] += 0.2 * x[0] * x[1];
        return y;
      },
      tria);
    FE_Q<dim>          fe(1);
    FEValues<dim>      fe_values(fe, QGauss<dim>(2), update_JxW_values);
    BrownianParameters p;
    p.temperature        = 300.;
    p.boltzmann_constant = 1.380649e-2;
    p.seed               = 12345678901ull;
    const double mu = 1e-3, dt = 0.01;
    const double kt_mu = 2. * p.boltzmann_constant * p.temperature * mu / dt;

    Moments<dim>                         moments;
    std::vector<double>                  volumes(fe_values.n_quadrature_points);
    std::vector<SymmetricTensor<2, dim>> stresses;
    for (unsigned int step = 1; step <= n_steps; ++step)
      for (const auto &cell : tria.active_cell_iterators())
        {
          fe_values.reinit(cell);
          for (unsigned int q = 0; q < volumes.size(); ++q)
            volumes[q] = fe_values.JxW(q);
          brownian_stresses<dim>(p,
                                 mu,
                                 volumes,
                                 dt,
                                 step,
                                 cell->id(),
                                 stresses);
          for (unsigned int q = 0; q < volumes.size(); ++q)
            {
              stresses[q] /= std::sqrt(kt_mu / volumes[q]);
              moments.add(stresses[q]);
            }
          const double x = stresses[0][0][0] * stresses[1][0][0];
          moments.cross += x;
          moments.cross2 += x * x;
          ++moments.cells;
        }
    check_moments(moments);

    const auto cell = tria.begin_active();
    fe_values.reinit(cell);
    for (unsigned int q = 0; q < volumes.size(); ++q)
      volumes[q] = fe_values.JxW(q);
    const auto draw = [&](const BrownianParameters &b, const unsigned int n) {
      std::vector<SymmetricTensor<2, dim>> s;
      brownian_stresses<dim>(b, mu, volumes, dt, n, cell->id(), s);
      return s;
    };
    const auto difference
      = [&](const BrownianParameters &b, const unsigned int n) {
          const auto s1 = draw(p, 3), s2 = draw(b, n);
          double     d = 0;
          for (unsigned int q = 0; q < s1.size(); ++q)
            d += (s1[q] - s2[q]).norm();
          return d;
        };
    ifem_tests::check("same seed, step and cell: the same stresses",
                      difference(p, 3) == 0.);
    ifem_tests::check("another step: other stresses", difference(p, 4) > 0.);
    BrownianParameters q = p;
    q.seed += 1ull << 32;
    ifem_tests::check("another seed (high word): other stresses",
                      difference(q, 3) > 0.);
  }

  NavierStokesParameters
  box_parameters()
  {
    NavierStokesParameters params;
    params.density                 = 1.;
    params.viscosity               = 0.01;
    params.time.scheme             = ifem::TimeStepping::Scheme::bdf1;
    params.time.dt                 = 0.05;
    params.time.end_time           = 0.3;
    params.mesh.grid_generator     = "hyper_cube";
    params.mesh.grid_arguments     = "0 : 1 : true";
    params.mesh.global_refinements = 4;
    params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
    params.newton_tolerance = 1e-12;
    params.tau_extrapolated = true;
    for (unsigned int d = 0; d < 2; ++d)
      {
        BoundaryCondition bc;
        bc.type               = BoundaryCondition::Type::periodic;
        bc.ids                = {types::boundary_id(2 * d)};
        bc.periodic_id        = 2 * d + 1;
        bc.periodic_direction = d;
        bc.name               = "periodic " + std::to_string(d) + "/";
        params.boundary_conditions.push_back(bc);
      }
    params.pressure_point   = std::vector<double>(2, 0.);
    params.initial_velocity = "0.01*sin(2*pi*x)*cos(2*pi*y);"
                              "-0.01*cos(2*pi*x)*sin(2*pi*y)";
    return params;
  }

  /** The fluid's kinetic energy and x momentum. */
  std::array<double, 2>
  energy_momentum(const NavierStokes<2> &ns)
  {
    const QGauss<2>           quadrature(2);
    FEValues<2>               fe_values(ns.get_mapping(),
                          ns.get_fe(),
                          quadrature,
                          update_values | update_JxW_values);
    std::vector<Tensor<1, 2>> u(quadrature.size());
    std::array<double, 2>     r = {{0., 0.}};
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[FEValuesExtractors::Vector(0)]
            .get_function_values(ns.get_solution(), u);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              r[0]
                += 0.5 * ns.density() * u[q].norm_square() * fe_values.JxW(q);
              r[1] += ns.density() * u[q][0] * fe_values.JxW(q);
            }
        }
    const MPI_Comm comm = ns.get_dof_handler().get_communicator();
    return {{Utilities::MPI::sum(r[0], comm), Utilities::MPI::sum(r[1], comm)}};
  }

  TrilinosWrappers::MPI::Vector
  owned_copy(const NavierStokes<2> &ns)
  {
    TrilinosWrappers::MPI::Vector v(ns.locally_owned_dofs(),
                                    ns.get_dof_handler().get_communicator());
    v = ns.get_solution();
    return v;
  }

  void
  run(const std::string &directory)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool     root = Utilities::MPI::this_mpi_process(comm) == 0;

    NavierStokesParameters params      = box_parameters();
    params.brownian.temperature        = 1.;
    params.brownian.boltzmann_constant = 1e-8;
    params.brownian.seed               = 2024;

    NavierStokes<2> ns(comm, params);
    ns.make_mesh();
    ns.setup();
    for (unsigned int step = 1; step <= 6; ++step)
      {
        ns.advance();
        const auto em = energy_momentum(ns);
        if (root)
          std::cout << "step " << step << " kinetic energy "
                    << std::setprecision(12) << em[0] << std::endl;
        if (step == 3)
          ns.save(directory + "/brownian");
      }
    const TrilinosWrappers::MPI::Vector u6 = owned_copy(ns);

    NavierStokes<2> restarted(comm, params);
    restarted.load(directory + "/brownian");
    for (unsigned int step = 4; step <= 6; ++step)
      restarted.advance();
    TrilinosWrappers::MPI::Vector diff = owned_copy(restarted);
    diff -= u6;
    const double restart_error = diff.linfty_norm() / u6.linfty_norm();
    if (root)
      std::cout << "restart: 3 + 3 steps against 6 "
                << (restart_error <= 1e-12 ? "<= 1e-12" : "DIFFER")
                << std::endl;
    ifem_tests::check_close("restart", restart_error, 0., 1e-12);

    // Temperature 0 (with a seed) against no random stress at all.
    NavierStokesParameters off       = box_parameters();
    NavierStokesParameters zero      = box_parameters();
    zero.brownian.seed               = 2024;
    zero.brownian.boltzmann_constant = 1e-8;
    NavierStokes<2> a(comm, off), b(comm, zero);
    for (NavierStokes<2> *x : {&a, &b})
      {
        x->make_mesh();
        x->setup();
        for (unsigned int step = 1; step <= 6; ++step)
          x->advance();
      }
    TrilinosWrappers::MPI::Vector d0 = owned_copy(a);
    d0 -= owned_copy(b);
    TrilinosWrappers::MPI::Vector thermal = owned_copy(a);
    thermal -= u6;
    // collective: on every rank
    const double off_difference     = d0.linfty_norm();
    const double thermal_difference = thermal.linfty_norm();
    if (root)
      std::cout << "Temperature 0: "
                << (off_difference == 0. ? "bitwise" : "NOT")
                << " the run without the random stress" << std::endl;
    ifem_tests::check("Temperature 0 is bitwise no stress",
                      off_difference == 0.);
    ifem_tests::check("the random stress changes the flow",
                      thermal_difference > 0.);
  }

  void
  expect_input_error(
    const std::vector<std::pair<std::string, std::string>> &set,
    const std::string                                      &expected)
  {
    ParameterHandler prm;
    NavierStokesParameters::declare_parameters(prm);
    for (const auto &[path, value] : set)
      {
        const auto slash = path.find('/');
        prm.enter_subsection(path.substr(0, slash));
        prm.set(path.substr(slash + 1), value);
        prm.leave_subsection();
      }
    std::string message = "(no error)";
    try
      {
        NavierStokesParameters p;
        p.parse_parameters(prm, 2);
      }
    catch (const ifem::InputError &e)
      {
        message = e.what();
      }
    std::cout << "bad input: " << message << std::endl;
    ifem_tests::check("the error names " + expected,
                      message.find(expected) != std::string::npos);
  }

  void
  bad_input()
  {
    const std::pair<std::string, std::string> bdf1
      = {"Time stepping/Scheme", "bdf1"};
    expect_input_error({bdf1, {"Brownian motion/Temperature", "-1"}},
                       "Brownian motion/Temperature");
    expect_input_error({bdf1, {"Brownian motion/Temperature", "300"}},
                       "Brownian motion/Seed");
    expect_input_error({bdf1,
                        {"Brownian motion/Temperature", "300"},
                        {"Brownian motion/Seed", "1.5"}},
                       "Brownian motion/Seed");
    expect_input_error({bdf1,
                        {"Brownian motion/Temperature", "300"},
                        {"Brownian motion/Seed", "-3"}},
                       "Brownian motion/Seed");
    expect_input_error({{"Brownian motion/Temperature", "300"},
                        {"Brownian motion/Seed", "3"}},
                       "Brownian motion/Temperature");
    expect_input_error({bdf1,
                        {"Brownian motion/Temperature", "300"},
                        {"Brownian motion/Boltzmann constant", "0"}},
                       "Brownian motion/Boltzmann constant");
    expect_input_error({bdf1,
                        {"Brownian motion/Temperature", "300"},
                        {"Brownian motion/Seed", "3"},
                        {"Nonlinear solver/Residual", "matrix-free"}},
                       "Nonlinear solver/Residual = matrix-free");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                mode = argc > 1 ? argv[1] : "statistics";
  if (mode == "statistics")
    {
      statistics<2>(5, 40);
      statistics<3>(3, 30);
    }
  else if (mode == "run")
    {
      const std::string dir
        = "brownian_run_"
          + std::to_string(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD));
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::filesystem::create_directories(dir);
      MPI_Barrier(MPI_COMM_WORLD);
      run(dir);
    }
  else
    bad_input();
  return ifem_tests::exit_code();
}
