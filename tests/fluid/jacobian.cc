// The assembled Jacobian of NavierStokes<dim> against central finite
// differences of its residual, at a random state with random old solutions
// (BDF2), on a mesh with hanging nodes and Dirichlet rows, with SUPG, PSPG
// and LSIC on. tau and the element length are frozen at the base state
// (the documented approximation: d tau/dU is left out of the Jacobian), so
// the two must agree to finite-difference accuracy; with tau following the
// state the difference is printed to show the size of what is left out.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>

#include <iostream>
#include <random>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;

template <int dim>
void
test()
{
  const MPI_Comm         comm = MPI_COMM_WORLD;
  NavierStokesParameters params;
  params.density                 = 2.;
  params.viscosity               = 0.01;
  params.mesh.grid_generator     = "hyper_cube";
  params.mesh.grid_arguments     = "0 : 1 : true";
  params.mesh.global_refinements = dim == 2 ? 2 : 1;
  ifem::MeshParameters::Box box;
  box.lower                          = std::vector<double>(dim, 0.);
  box.upper                          = std::vector<double>(dim, 0.3);
  box.levels                         = 1;
  params.mesh.local_refinement_boxes = {box};
  BoundaryCondition wall;
  wall.type = BoundaryCondition::Type::noslip;
  wall.ids  = {0};
  wall.name = "wall/";
  BoundaryCondition inflow;
  inflow.type            = BoundaryCondition::Type::dirichlet;
  inflow.ids             = {2};
  inflow.vector_function = dim == 2 ? "sin(x); x*y" : "sin(x); x*y; z";
  inflow.name            = "inflow/";
  BoundaryCondition outflow;
  outflow.type               = BoundaryCondition::Type::pressure;
  outflow.ids                = {1};
  outflow.pressure_function  = "1 + y";
  outflow.name               = "outflow/";
  params.boundary_conditions = {wall, inflow, outflow};
  params.body_force          = dim == 2 ? "x; y*y" : "x; y*y; z";

  NavierStokes<dim> ns(comm, params);
  ns.make_mesh();
  ns.setup();

  std::mt19937                           gen(42);
  std::uniform_real_distribution<double> rnd(-1., 1.);
  const auto random_vector = [&](const AffineConstraints<double> &c) {
    TrilinosWrappers::MPI::Vector v(ns.locally_owned_dofs(), comm);
    for (const auto i : ns.locally_owned_dofs())
      v[i] = rnd(gen);
    v.compress(VectorOperation::insert);
    c.distribute(v);
    TrilinosWrappers::MPI::Vector g(ns.locally_owned_dofs(),
                                    ns.locally_relevant_dofs(),
                                    comm);
    g = v;
    return g;
  };
  const TrilinosWrappers::MPI::Vector u = random_vector(ns.get_constraints());
  ns.set_old_solutions(random_vector(ns.get_constraints()),
                       random_vector(ns.get_constraints()));
  ns.set_time_discretization({{1.5, -2., 0.5}}, 0.1);

  ns.assemble(u, true, &u);
  TrilinosWrappers::SparseMatrix J;
  J.copy_from(ns.get_system_matrix());

  const double eps = 1e-6;
  for (const bool frozen : {true, false})
    {
      double max_rel = 0;
      for (unsigned int trial = 0; trial < 3; ++trial)
        {
          const TrilinosWrappers::MPI::Vector w
            = random_vector(ns.get_zero_constraints());
          TrilinosWrappers::MPI::Vector w_owned(ns.locally_owned_dofs(), comm);
          w_owned = w;
          TrilinosWrappers::MPI::Vector Jw(ns.locally_owned_dofs(), comm);
          J.vmult(Jw, w_owned);

          TrilinosWrappers::MPI::Vector up(ns.locally_owned_dofs(), comm),
            um(ns.locally_owned_dofs(), comm);
          TrilinosWrappers::MPI::Vector state(ns.locally_owned_dofs(),
                                              ns.locally_relevant_dofs(),
                                              comm);
          up = u;
          up.add(eps, w_owned);
          state = up;
          ns.assemble(state, false, frozen ? &u : nullptr);
          TrilinosWrappers::MPI::Vector rp = ns.get_system_rhs();
          um                               = u;
          um.add(-eps, w_owned);
          state = um;
          ns.assemble(state, false, frozen ? &u : nullptr);
          TrilinosWrappers::MPI::Vector fd = ns.get_system_rhs();
          // system_rhs = -R: dR/dU w = -(rhs(u + eps w) - rhs(u - eps w)) /
          // 2eps
          fd -= rp;
          fd *= 1. / (2. * eps);

          // Constrained rows carry the matrix diagonal but no residual:
          // compare the free rows only.
          TrilinosWrappers::MPI::Vector diff = Jw;
          diff -= fd;
          for (const auto i : ns.locally_owned_dofs())
            if (ns.get_zero_constraints().is_constrained(i))
              {
                diff[i] = 0;
                Jw[i]   = 0;
              }
          diff.compress(VectorOperation::insert);
          Jw.compress(VectorOperation::insert);
          max_rel = std::max(max_rel, diff.l2_norm() / Jw.l2_norm());
        }
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::cout << dim << "d, " << ns.get_dof_handler().n_dofs()
                  << " DoFs, tau " << (frozen ? "frozen" : "following u")
                  << ": max |J w - FD| / |J w| = " << max_rel << std::endl;
      if (frozen)
        ifem_tests::check(std::to_string(dim)
                            + "d Jacobian = finite differences (tau frozen)",
                          max_rel < 1e-6);
      else
        // What d tau/dU contributes: clearly larger than FD noise, which
        // shows that the comparison above can tell a wrong Jacobian.
        ifem_tests::check(std::to_string(dim)
                            + "d: the omitted d tau/dU is visible",
                          max_rel > 1e-5);
    }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>();
  test<3>();
  return ifem_tests::exit_code();
}
