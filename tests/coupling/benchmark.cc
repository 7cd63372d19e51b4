// Benchmark (LABELS benchmark, not in the default run): the cost of the
// transfer per point, for 1e3 .. 1e5 points in a ball (a solid) on the
// fluid solver's own 3d mesh and DoFHandler (FESystem(Q1^3, Q1), 32^3 and
// 64^3 cells: about 1e5 and 8e5 velocity DoFs), next to the time of one
// Newton iteration of the fluid (one BDF1 step of a lid-driven cavity, GMRES
// + AMG). Wall times, max over ranks. Arguments: the finest level (default
// 6) and whether to time the fluid (default 1).
//
// It also asserts what must hold whatever the timing: the linear field is
// interpolated exactly on the fluid's mesh and spreading is the transpose of
// interpolation with the fluid's constraints.
#include <ifem/base/exceptions.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/numerics/vector_tools.h>

#include <iomanip>
#include <iostream>
#include <random>

#include "../tests.h"

using namespace dealii;

namespace
{
  constexpr int dim = 3;

  std::vector<Point<dim>>
  ball_points(const unsigned int n, const unsigned int seed)
  {
    std::mt19937                           gen(seed);
    std::uniform_real_distribution<double> u(-1., 1.);
    std::vector<Point<dim>>                p;
    while (p.size() < n)
      {
        Point<dim> x(u(gen), u(gen), u(gen));
        if (x.norm() < 1.)
          p.push_back(Point<dim>(0.5, 0.5, 0.5) + 0.2 * x);
      }
    return p;
  }

  template <typename F>
  double
  wall_time(const MPI_Comm comm, const F &f, const unsigned int repeat = 1)
  {
    MPI_Barrier(comm);
    Timer timer;
    for (unsigned int r = 0; r < repeat; ++r)
      f();
    MPI_Barrier(comm);
    return Utilities::MPI::max(timer.wall_time(), comm) / repeat;
  }

  void
  run(const unsigned int level, const bool time_fluid)
  {
    const MPI_Comm     comm = MPI_COMM_WORLD;
    ConditionalOStream pcout(std::cout,
                             Utilities::MPI::this_mpi_process(comm) == 0);

    ifem::fluid::NavierStokesParameters params;
    params.density                 = 1.;
    params.viscosity               = 1e-2;
    params.time.scheme             = ifem::TimeStepping::Scheme::bdf1;
    params.time.dt                 = 0.01;
    params.time.end_time           = 1.;
    params.mesh.grid_generator     = "hyper_cube";
    params.mesh.grid_arguments     = "0 : 1 : true";
    params.mesh.global_refinements = level;
    ifem::fluid::BoundaryCondition walls, lid;
    walls.type          = ifem::fluid::BoundaryCondition::Type::noslip;
    walls.ids           = {0, 1, 2, 4, 5};
    lid.type            = ifem::fluid::BoundaryCondition::Type::dirichlet;
    lid.ids             = {3};
    lid.vector_function = "1; 0; 0";
    params.boundary_conditions = {walls, lid};
    params.pressure_point      = {0., 0., 0.};
    params.preconditioner
      = ifem::fluid::NavierStokesParameters::Preconditioner::amg;
    params.newton_tolerance      = 1e-8;
    params.newton_max_iterations = 1;

    ifem::fluid::NavierStokes<dim> ns(comm, params);
    const double                   t_setup     = wall_time(comm, [&]() {
      ns.make_mesh();
      ns.setup();
    });
    const auto                    &dof_handler = ns.get_dof_handler();
    const double                   h           = 1. / (1 << level);
    pcout << "fluid mesh 3d, " << (1 << level) << "^3 cells, "
          << dof_handler.n_dofs() << " DoFs (" << dof_handler.n_dofs() * 3 / 4
          << " velocity), " << Utilities::MPI::n_mpi_processes(comm)
          << " rank(s); fluid setup " << std::fixed << std::setprecision(2)
          << t_setup << " s" << std::endl;

    // a linear field that satisfies the fluid's constraints: zero velocity
    // on the walls would not be linear, so use the hanging-node-only part
    // (none here) and check interpolation of the fluid's own solution
    TrilinosWrappers::MPI::Vector linear(ns.locally_owned_dofs(), comm);
    {
      class Linear : public Function<dim>
      {
      public:
        Linear()
            : Function<dim>(dim + 1)
        {}
        double
        value(const Point<dim> &p, const unsigned int c) const override
        {
          return c < dim ? 0.3 + p[0] - 2 * p[1] + c * p[2] : 0.;
        }
      };
      VectorTools::interpolate(ns.get_mapping(), dof_handler, Linear(), linear);
    }
    TrilinosWrappers::MPI::Vector linear_ghosted(ns.locally_owned_dofs(),
                                                 ns.locally_relevant_dofs(),
                                                 comm);
    linear_ghosted = linear;

    pcout << "kernel   points  reinit(new mesh) move_points interpolate "
             "spread gradient   [microseconds per point]   weights/point\n";
    for (const std::string kernel : {"rkpm", "fe", "peskin4"})
      for (const unsigned int n : {1000u, 10000u, 100000u})
        {
          if (kernel != "rkpm" && n != 10000u)
            continue;
          const auto points = ball_points(n, 1);
          auto       moved  = points;
          for (auto &p : moved)
            p[0] += 0.1 * h;
          ifem::coupling::Transfer<dim> transfer(kernel);
          const double                  t_reinit = wall_time(comm, [&]() {
            transfer.reinit(dof_handler, ns.get_zero_constraints(), points);
          });
          const double                  t_move   = wall_time(comm, [&]() {
            transfer.reinit(dof_handler, ns.get_zero_constraints(), moved);
          });
          std::vector<Tensor<1, dim>>   values, forces(n);
          std::vector<Tensor<2, dim>>   gradients;
          const double                  t_interp = wall_time(
            comm,
            [&]() { transfer.interpolate(linear_ghosted, values); },
            3);
          const double t_grad = wall_time(
            comm,
            [&]() { transfer.interpolate_gradient(linear_ghosted, gradients); },
            3);
          for (unsigned int i = 0; i < n; ++i)
            forces[i] = Tensor<1, dim>({1., 0.5 * (i % 3), -0.25});
          TrilinosWrappers::MPI::Vector F(ns.locally_owned_dofs(), comm);
          const double                  t_spread = wall_time(
            comm,
            [&]() { transfer.spread(forces, F); },
            3);

          // independent of timing: linear field exact (the ball is far
          // from the walls), spreading = transpose of interpolation
          double err = 0;
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int c = 0; c < dim; ++c)
              err = std::max(err,
                             std::abs(values[i][c]
                                      - (0.3 + moved[i][0] - 2 * moved[i][1]
                                         + c * moved[i][2])));
          ifem_tests::check_close(kernel + " linear field on the fluid mesh",
                                  err,
                                  0.,
                                  kernel == "peskin4" ? 1e-10 : 1e-12);
          F = 0;
          transfer.spread(forces, F);
          double fv = 0, scale = 0;
          for (unsigned int i = 0; i < n; ++i)
            {
              fv += forces[i] * values[i];
              scale += forces[i].norm() * values[i].norm();
            }
          ifem_tests::check_close(kernel + " <spread f, v> = <f, interp v>",
                                  F * linear,
                                  fv,
                                  1e-12 * scale);

          const double weights
            = Utilities::MPI::sum(static_cast<double>(
                                    transfer.n_local_weights()),
                                  comm)
              / n;
          pcout << std::left << std::setw(8) << kernel << std::right
                << std::setw(7) << n << std::fixed << std::setprecision(2)
                << std::setw(14) << 1e6 * t_reinit / n << std::setw(12)
                << 1e6 * t_move / n << std::setw(12) << 1e6 * t_interp / n
                << std::setw(8) << 1e6 * t_spread / n << std::setw(9)
                << 1e6 * t_grad / n << std::setw(30) << std::setprecision(1)
                << weights << "   (reinit " << std::setprecision(3) << t_reinit
                << " s, move " << t_move << " s, interpolate " << t_interp
                << " s, spread " << t_spread << " s)" << std::endl;
        }

    if (time_fluid)
      {
        // One Newton iteration (assembly of residual and Jacobian, AMG
        // setup, GMRES): the fluid is allowed one iteration only and
        // reports that it did not converge, which is expected here.
        const double t_step = wall_time(comm, [&]() {
          try
            {
              ns.advance();
            }
          catch (const ifem::SolverFailure &)
            {}
        });
        pcout << "fluid: one Newton iteration (BDF1 step of a lid-driven "
                 "cavity, GMRES + AMG) "
              << std::setprecision(2) << t_step << " s" << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int max_level  = argc > 1 ? std::stoi(argv[1]) : 6;
  const bool         time_fluid = argc > 2 ? std::stoi(argv[2]) != 0 : true;
  for (unsigned int level = 5; level <= max_level; ++level)
    run(level, time_fluid);
  return ifem_tests::exit_code();
}
