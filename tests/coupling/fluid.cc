// The transfer on the fluid solver's own objects, as the FSI driver uses
// it: NavierStokes<2> (p4est mesh with a locally refined box, so hanging
// nodes; no-slip walls and a lid), its DoFHandler, its solution and its
// homogeneous constraints. A linear initial velocity is interpolated exactly
// (values and gradient) at points whose kernels do not reach the walls;
// spread forces keep the total and satisfy <F, u> = sum f.u(x_I); the
// fluid accepts them as its external force and takes a step.
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/parameters.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_tools.h>

#include <iostream>
#include <random>

#include "../tests.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  constexpr int                    dim  = 2;
  const MPI_Comm                   comm = MPI_COMM_WORLD;

  ifem::fluid::NavierStokesParameters params;
  params.time.scheme             = ifem::TimeStepping::Scheme::bdf1;
  params.time.dt                 = 0.01;
  params.mesh.grid_generator     = "hyper_cube";
  params.mesh.grid_arguments     = "0 : 1 : true";
  params.mesh.global_refinements = 4;
  params.mesh.local_refinement_boxes.push_back({{0.3, 0.3}, {0.7, 0.7}, 1});
  ifem::fluid::BoundaryCondition walls, lid;
  walls.type                 = ifem::fluid::BoundaryCondition::Type::noslip;
  walls.ids                  = {0, 1, 2};
  lid.type                   = ifem::fluid::BoundaryCondition::Type::dirichlet;
  lid.ids                    = {3};
  lid.vector_function        = "1; 0";
  params.boundary_conditions = {walls, lid};
  params.pressure_point      = {0., 0.};
  params.linear_solver
    = ifem::fluid::NavierStokesParameters::LinearSolver::direct;

  ifem::fluid::NavierStokes<dim> ns(comm, params);
  ns.make_mesh();
  ns.setup();
  Tensor<2, dim> A;
  A[0][0] = 1.;
  A[0][1] = -2.;
  A[1][0] = 0.5;
  A[1][1] = 1.;
  const Tensor<1, dim> b({0.3, 0.1});
  class Linear : public Function<dim>
  {
  public:
    Linear(const Tensor<2, dim> &A, const Tensor<1, dim> &b)
        : Function<dim>(dim + 1)
        , A(A)
        , b(b)
    {}
    double
    value(const Point<dim> &p, const unsigned int c) const override
    {
      return c < dim ? (A * p + b)[c] : 0.;
    }
    Tensor<2, dim> A;
    Tensor<1, dim> b;
  };
  ns.set_initial_condition(Linear(A, b));

  std::mt19937                           gen(3);
  std::uniform_real_distribution<double> u(0.3, 0.7), f(-1., 1.);
  std::vector<Point<dim>>                points(200);
  std::vector<Tensor<1, dim>>            forces(points.size());
  Tensor<1, dim>                         total;
  for (unsigned int i = 0; i < points.size(); ++i)
    {
      points[i] = Point<dim>(u(gen), u(gen));
      forces[i] = Tensor<1, dim>({f(gen), f(gen)});
      total += forces[i];
    }

  for (const std::string kernel : {"rkpm", "fe"})
    {
      ifem::coupling::Transfer<dim> transfer(kernel);
      transfer.reinit(ns.get_dof_handler(), ns.get_zero_constraints(), points);
      std::vector<Tensor<1, dim>> v;
      std::vector<Tensor<2, dim>> g;
      transfer.interpolate(ns.get_solution(), v);
      transfer.interpolate_gradient(ns.get_solution(), g);
      double ev = 0, eg = 0;
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          ev = std::max(ev, (v[i] - (A * points[i] + b)).norm());
          eg = std::max(eg, (g[i] - A).norm());
        }
      std::cout << kernel << ": linear field error " << ev
                << ", gradient error " << eg << std::endl;
      ifem_tests::check_close(kernel + " linear velocity", ev, 0., 1e-12);
      ifem_tests::check_close(kernel + " velocity gradient", eg, 0., 1e-11);

      TrilinosWrappers::MPI::Vector F(ns.locally_owned_dofs(), comm);
      transfer.spread(forces, F);
      TrilinosWrappers::MPI::Vector solution(ns.locally_owned_dofs(), comm);
      solution     = ns.get_solution();
      double power = 0, scale = 0;
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          power += forces[i] * v[i];
          scale += forces[i].norm() * v[i].norm();
        }
      ifem_tests::check_close(kernel + " power",
                              F * solution,
                              power,
                              1e-12 * scale);
      // the total force: sum over the velocity DoFs, component by component
      Tensor<1, dim> spread_total;
      for (unsigned int c = 0; c < dim; ++c)
        {
          std::vector<bool> mask(dim + 1, false);
          mask[c] = true;
          for (const auto i : DoFTools::extract_dofs(ns.get_dof_handler(),
                                                     ComponentMask(mask)))
            spread_total[c] += F[i];
          spread_total[c] = Utilities::MPI::sum(spread_total[c], comm);
        }
      ifem_tests::check_close(kernel + " total force",
                              (spread_total - total).norm(),
                              0.,
                              1e-12 * total.norm());

      ns.set_external_force(F);
    }
  const auto info = ns.advance();
  std::cout << "one fluid step with the spread force: "
            << info.newton_iterations << " Newton iterations" << std::endl;
  ifem_tests::check("fluid step with the spread force",
                    info.newton_iterations > 0
                      && std::isfinite(ns.get_solution().l2_norm()));
  return ifem_tests::exit_code();
}
