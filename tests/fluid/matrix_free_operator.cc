// `Linear solver/Operator = matrix-free`: GMRES multiplies by the finite
// difference of the residual instead of the assembled Jacobian. On the
// unit box channel (hanging nodes, a parabolic inflow of peak 1 at x = 0,
// no-slip walls, pressure 0 at x = 1, Re = 50 on the box), 2d with ILU
// and 3d with AMG:
// (1) a steady solve with the matrix-free operator reaches the solution of
//     the assembled one (relative l2 difference below 1e-7; Newton
//     tolerance 1e-10);
// (2) three BDF2 steps with `Jacobian reuse = 0.6` (the preconditioner
//     kept over iterations and steps): each step's solution is the
//     assembled run's to 1e-7, and the matrix-free operator, the Jacobian
//     at every iterate (with tau frozen there), needs no more Newton
//     iterations than the kept assembled Jacobian does.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>

#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  template <int dim>
  NavierStokesParameters
  make_parameters(const bool matrix_free, const bool transient)
  {
    using P = NavierStokesParameters;
    P params;
    params.density   = 1.;
    params.viscosity = 0.02;
    ifem_tests::set_unit_box_mesh<dim>(params.mesh,
                                       dim == 2 ? 4 : 2,
                                       0.5,
                                       true);
    // inflow at x = 0 (id 0), pressure 0 at x = 1 (id 1), walls elsewhere
    using T   = BoundaryCondition::Type;
    auto wall = ifem_tests::make_boundary_condition(
      T::noslip,
      dim == 2 ? std::vector<types::boundary_id>{2, 3}
               : std::vector<types::boundary_id>{2, 3, 4, 5},
      "wall/");
    auto in = ifem_tests::make_boundary_condition(T::dirichlet, {0}, "in/");
    in.vector_function = dim == 2 ? "4 * y * (1 - y); 0"
                                  : "16 * y * (1 - y) * z * (1 - z); 0; 0";
    auto out = ifem_tests::make_boundary_condition(T::pressure, {1}, "out/");
    out.pressure_function      = "0";
    params.boundary_conditions = {wall, in, out};
    params.preconditioner
      = dim == 2 ? P::Preconditioner::ilu : P::Preconditioner::amg;
    params.linear_tolerance          = 1e-10;
    params.newton_tolerance          = 1e-10;
    params.newton_relative_tolerance = 0.;
    params.matrix_free_operator      = matrix_free;
    params.matrix_free_residual      = matrix_free;
    if (transient)
      {
        params.time.scheme           = ifem::TimeStepping::Scheme::bdf2;
        params.time.dt               = 0.05;
        params.time.end_time         = 0.15;
        params.jacobian_reuse        = 0.6;
        params.newton_max_iterations = 60;
      }
    return params;
  }

  template <int dim>
  void
  test()
  {
    const MPI_Comm    comm = MPI_COMM_WORLD;
    const bool        root = Utilities::MPI::this_mpi_process(comm) == 0;
    const std::string d    = std::to_string(dim) + "d: ";

    // (1) steady
    {
      NavierStokes<dim> assembled(comm, make_parameters<dim>(false, false));
      NavierStokes<dim> matrix_free(comm, make_parameters<dim>(true, false));
      SolveInfo         info[2];
      unsigned int      k = 0;
      for (NavierStokes<dim> *ns : {&assembled, &matrix_free})
        {
          ns->make_mesh();
          ns->setup();
          info[k++] = ns->solve_steady();
        }
      TrilinosWrappers::MPI::Vector diff(assembled.locally_owned_dofs(), comm);
      diff = matrix_free.get_solution();
      TrilinosWrappers::MPI::Vector a(assembled.locally_owned_dofs(), comm);
      a = assembled.get_solution();
      diff -= a;
      const double rel = diff.l2_norm() / a.l2_norm();
      if (root)
        std::cout << d << "steady: Newton " << info[0].newton_iterations
                  << " / " << info[1].newton_iterations << ", GMRES "
                  << info[0].linear_iterations << " / "
                  << info[1].linear_iterations
                  << " (assembled / matrix-free), |u_mf - u| / |u| = " << rel
                  << std::endl;
      ifem_tests::check(d + "steady solution", rel < 1e-7);
    }

    // (2) BDF2 steps with a kept preconditioner
    {
      NavierStokes<dim> assembled(comm, make_parameters<dim>(false, true));
      NavierStokes<dim> matrix_free(comm, make_parameters<dim>(true, true));
      for (NavierStokes<dim> *ns : {&assembled, &matrix_free})
        {
          ns->make_mesh();
          ns->setup();
        }
      unsigned int newton[2] = {0, 0}, gmres[2] = {0, 0};
      double       worst = 0;
      for (unsigned int step = 0; step < 3; ++step)
        {
          unsigned int k = 0;
          for (NavierStokes<dim> *ns : {&assembled, &matrix_free})
            {
              const SolveInfo info = ns->advance();
              newton[k] += info.newton_iterations;
              gmres[k++] += info.linear_iterations;
            }
          TrilinosWrappers::MPI::Vector diff(assembled.locally_owned_dofs(),
                                             comm);
          diff = matrix_free.get_solution();
          TrilinosWrappers::MPI::Vector a(assembled.locally_owned_dofs(), comm);
          a = assembled.get_solution();
          diff -= a;
          worst = std::max(worst, diff.l2_norm() / a.l2_norm());
        }
      if (root)
        std::cout << d << "3 BDF2 steps, Jacobian reuse 0.6: Newton "
                  << newton[0] << " / " << newton[1] << ", GMRES " << gmres[0]
                  << " / " << gmres[1]
                  << " (assembled / matrix-free), max |u_mf - u| / |u| = "
                  << worst << std::endl;
      ifem_tests::check(d + "transient solutions", worst < 1e-7);
      ifem_tests::check(d + "no more Newton iterations than the kept Jacobian",
                        newton[1] <= newton[0]);
    }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>();
  test<3>();
  return ifem_tests::exit_code();
}
