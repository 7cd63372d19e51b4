/*
 * ifem tutorial, step-1: tracers carried by a channel flow.
 *
 * What no .prm offers: we solve a steady plane Poiseuille flow with the
 * stabilized Q1Q1 solver of the library (ifem::fluid::NavierStokes), then
 * carry a column of marker points through it with velocities interpolated
 * by the RKPM delta function of the coupling component
 * (ifem::coupling::Transfer), the same operation that moves an IFEM solid.
 * In this flow a marker released at (x0, y0) moves on the straight line
 * x(t) = x0 + u(y0) t with u(y) = 4 U y (1 - y), so we can measure how
 * accurately the fluid solve and the transfer together move a solid node,
 * and how that error falls as the fluid mesh is refined.
 */

// The fluid solver and its parameters, and the transfer between meshes:
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/parameters.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace dealii;

namespace step1
{
  constexpr double U = 1.; // the centre-line velocity

  double
  exact_velocity(const double y)
  {
    return 4. * U * y * (1. - y);
  }

  // Solves the channel flow on a mesh of 4n x n cells and moves 9 markers
  // from x = 0.5 for one time unit. Returns the largest distance of a
  // marker from its exact position.
  double
  run(const unsigned int n)
  {
    // The parameters a .prm would set, filled in code. The channel
    // [0, 4] x [0, 1] with colorized boundaries: 0 inflow, 1 outflow,
    // 2 and 3 the walls.
    ifem::fluid::NavierStokesParameters prm;
    prm.density               = 1.;
    prm.viscosity             = 0.1; // Re = 10 on the channel width
    prm.mesh.grid_generator   = "subdivided_hyper_rectangle";
    prm.mesh.grid_arguments   = std::to_string(4 * n) + "," +
                              std::to_string(n) + " : 0,0 : 4,1 : true";
    prm.linear_solver         = ifem::fluid::NavierStokesParameters::
      LinearSolver::direct;

    ifem::fluid::BoundaryCondition inflow;
    inflow.type            = ifem::fluid::BoundaryCondition::Type::dirichlet;
    inflow.ids             = {0};
    inflow.vector_function = "4*y*(1-y); 0";
    ifem::fluid::BoundaryCondition walls;
    walls.type = ifem::fluid::BoundaryCondition::Type::noslip;
    walls.ids  = {2, 3};
    // Boundary 1 has no condition: do-nothing outflow.
    prm.boundary_conditions = {inflow, walls};

    ifem::fluid::NavierStokes<2> fluid(MPI_COMM_WORLD, prm);
    fluid.make_mesh();
    fluid.setup();
    const auto info = fluid.solve_steady();

    // The markers: a column at x = 0.5, known on every rank (as the nodes
    // of an IFEM solid are).
    std::vector<Point<2>> markers, start;
    for (unsigned int i = 1; i <= 9; ++i)
      start.emplace_back(0.5, 0.1 * i);
    markers = start;

    // The RKPM transfer with the default dilation. reinit() locates the
    // points in the fluid mesh; the later calls reuse that search.
    ifem::coupling::Transfer<2> transfer("rkpm", 1.2);
    transfer.reinit(fluid.get_dof_handler(),
                    fluid.get_zero_constraints(),
                    markers);

    // Heun's method in time: the velocity field does not change along a
    // path here, so all of the error is the fluid's and the transfer's.
    const double                dt = 0.05;
    std::vector<Tensor<1, 2>>   v0, v1;
    std::vector<Point<2>>       predicted(markers.size());
    for (unsigned int step = 0; step < 20; ++step)
      {
        transfer.reinit(fluid.get_dof_handler(),
                        fluid.get_zero_constraints(),
                        markers);
        transfer.interpolate(fluid.get_solution(), v0);
        for (unsigned int i = 0; i < markers.size(); ++i)
          predicted[i] = markers[i] + dt * v0[i];
        transfer.reinit(fluid.get_dof_handler(),
                        fluid.get_zero_constraints(),
                        predicted);
        transfer.interpolate(fluid.get_solution(), v1);
        for (unsigned int i = 0; i < markers.size(); ++i)
          markers[i] += 0.5 * dt * (v0[i] + v1[i]);
      }

    double max_error = 0;
    for (unsigned int i = 0; i < markers.size(); ++i)
      {
        const Point<2> exact(start[i][0] + exact_velocity(start[i][1]) * 1.,
                             start[i][1]);
        max_error = std::max(max_error, markers[i].distance(exact));
      }
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << std::setw(4) << n << std::setw(8)
                << fluid.get_dof_handler().n_dofs() << std::setw(8)
                << info.newton_iterations << std::setw(14)
                << std::scientific << std::setprecision(3) << max_error
                << std::defaultfloat << std::endl;
    return max_error;
  }
} // namespace step1

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      std::cout << "   n    DoFs  Newton  marker error" << std::endl;
      std::vector<double> errors;
      for (const unsigned int n : {4u, 8u, 16u})
        errors.push_back(step1::run(n));
      // Q1 velocity and a linearly reproducing kernel: second order.
      const double rate = std::log2(errors[1] / errors[2]);
      std::cout << "observed order " << std::setprecision(2) << rate
                << std::endl;
      if (!(rate > 1.5))
        {
          std::cerr << "step-1: the marker error does not converge at "
                       "second order"
                    << std::endl;
          return 1;
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "step-1: " << e.what() << std::endl;
      return 2;
    }
  return 0;
}
