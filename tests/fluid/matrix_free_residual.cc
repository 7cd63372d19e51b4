// `Nonlinear solver/Residual = matrix-free` against the FEValues assembly:
// the residual -R(U) at a random state, with random old solutions, must be
// the assembled one to round-off (relative max norm 1e-11) on
// (1) the unit box with hanging nodes, Dirichlet, no-slip and a pressure
//     outflow, BDF2, tau from a separate stabilization state, a body force
//     and a random external nodal force in the strong residual (2d, 3d);
// (2) the same box, steady, tau from the evaluation point (2d, 3d);
// (3) an annulus with a curved mapping (degree 2), a slip outer wall (its
//     constraints couple the components), a Dirichlet inner wall and a
//     pinned pressure point, BDF1 (2d);
// (4) a channel periodic in x (and z), no-slip walls, a body force, a
//     pinned pressure point, BDF1 (2d, 3d).
// A residual whose LSIC factor is off by 1 % must differ by far more than
// the tolerance, so the comparison can tell a wrong term.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <iostream>
#include <random>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  enum class Case
  {
    transient_box,
    steady_box,
    annulus,
    periodic
  };

  template <int dim>
  NavierStokesParameters
  make_parameters(const Case c)
  {
    NavierStokesParameters params;
    params.density   = 2.;
    params.viscosity = 0.01;
    if (c == Case::annulus)
      {
        using T                        = BoundaryCondition::Type;
        params.mapping_degree          = 2;
        params.mesh.grid_generator     = "hyper_shell";
        params.mesh.grid_arguments     = "0,0 : 0.5 : 1 : 8 : true";
        params.mesh.global_refinements = 2;
        auto inner
          = ifem_tests::make_boundary_condition(T::dirichlet, {0}, "inner/");
        inner.vector_function = "-y; x";
        auto outer
          = ifem_tests::make_boundary_condition(T::slip, {1}, "outer/");
        params.boundary_conditions = {inner, outer};
        params.pressure_point      = {0.75, 0.};
        return params;
      }
    if (c == Case::periodic)
      {
        using T                        = BoundaryCondition::Type;
        params.mesh.grid_generator     = "subdivided_hyper_rectangle";
        params.mesh.grid_arguments     = dim == 2 ? "2,1 : 0,0 : 2,1 : true"
                                                  : "2,1,1 : 0,0,0 : 2,1,1 : true";
        params.mesh.global_refinements = dim == 2 ? 3 : 2;
        for (unsigned int d = 0; d < dim; d += 2)
          {
            auto bc = ifem_tests::make_boundary_condition(
              T::periodic,
              {static_cast<types::boundary_id>(2 * d)},
              "periodic/");
            bc.periodic_id        = 2 * d + 1;
            bc.periodic_direction = d;
            params.boundary_conditions.push_back(bc);
          }
        params.boundary_conditions.push_back(
          ifem_tests::make_boundary_condition(T::noslip, {2, 3}, "walls/"));
        params.body_force        = dim == 2 ? "1; 0" : "1; 0; 0";
        params.pressure_point    = std::vector<double>(dim, 0.);
        params.pressure_point[0] = 1.;
        return params;
      }
    ifem_tests::set_unit_box_mesh<dim>(params.mesh,
                                       dim == 2 ? 3 : 2,
                                       0.3,
                                       true);
    params.boundary_conditions
      = ifem_tests::wall_inflow_outflow(dim == 2 ? "sin(x); x*y"
                                                 : "sin(x); x*y; z",
                                        "1 + y");
    params.body_force = dim == 2 ? "x; y*y" : "x; y*y; z";
    return params;
  }

  /** max |rhs_mf - rhs_assembled| / max |rhs_assembled| at one random state
      of @p c; @p lsic_off scales the assembled residual's LSIC factor. */
  template <int dim>
  double
  mismatch(const Case c, const double lsic_off = 1.)
  {
    const MPI_Comm         comm   = MPI_COMM_WORLD;
    NavierStokesParameters params = make_parameters<dim>(c);
    NavierStokesParameters mf     = params;
    mf.matrix_free_residual       = true;
    params.lsic_factor *= lsic_off;
    NavierStokes<dim> assembled(comm, params), matrix_free(comm, mf);
    for (NavierStokes<dim> *ns : {&assembled, &matrix_free})
      {
        ns->make_mesh();
        ns->setup();
      }

    std::mt19937                           gen(7);
    std::uniform_real_distribution<double> rnd(-1., 1.);
    const auto random_owned = [&](const AffineConstraints<double> *c) {
      TrilinosWrappers::MPI::Vector v(assembled.locally_owned_dofs(), comm);
      for (const auto i : assembled.locally_owned_dofs())
        v[i] = rnd(gen);
      v.compress(VectorOperation::insert);
      if (c)
        c->distribute(v);
      return v;
    };
    const auto ghosted = [&](const TrilinosWrappers::MPI::Vector &v) {
      TrilinosWrappers::MPI::Vector g(assembled.locally_owned_dofs(),
                                      assembled.locally_relevant_dofs(),
                                      comm);
      g = v;
      return g;
    };
    const auto &constraints = assembled.get_constraints();
    const auto  u           = ghosted(random_owned(&constraints));
    const auto  stab        = ghosted(random_owned(&constraints));
    const auto  old         = ghosted(random_owned(&constraints));
    const auto  older       = ghosted(random_owned(&constraints));
    const auto  force       = random_owned(nullptr);
    for (NavierStokes<dim> *ns : {&assembled, &matrix_free})
      if (c != Case::steady_box)
        {
          ns->set_old_solutions(old, older);
          if (c == Case::transient_box)
            {
              ns->set_time_discretization({{1.5, -2., 0.5}}, 0.1);
              ns->set_external_force(force);
            }
          else
            ns->set_time_discretization({{1., -1., 0.}}, 0.05);
        }

    const TrilinosWrappers::MPI::Vector *s
      = c == Case::transient_box ? &stab : nullptr;
    Timer timer;
    assembled.assemble(u, false, s);
    const double t_assembled = timer.wall_time();
    timer.restart();
    matrix_free.assemble(u, false, s); // builds the MatrixFree object
    const double t_setup = timer.wall_time();
    timer.restart();
    matrix_free.assemble(u, false, s);
    const double t_matrix_free = timer.wall_time();

    TrilinosWrappers::MPI::Vector diff = matrix_free.get_system_rhs();
    diff -= assembled.get_system_rhs();
    const double rel
      = diff.linfty_norm() / assembled.get_system_rhs().linfty_norm();
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << dim << "d case " << static_cast<int>(c) << ": "
                << assembled.locally_owned_dofs().size() << " DoFs, "
                << "|R_mf - R| / |R| = " << rel << " (assembled " << t_assembled
                << " s, matrix-free " << t_matrix_free << " s, its set-up "
                << t_setup - t_matrix_free << " s)" << std::endl;
    return rel;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                     tol = 1e-11;
  ifem_tests::check("2d box, BDF2, stabilization state, forces",
                    mismatch<2>(Case::transient_box) < tol);
  ifem_tests::check("3d box, BDF2, stabilization state, forces",
                    mismatch<3>(Case::transient_box) < tol);
  ifem_tests::check("2d box, steady", mismatch<2>(Case::steady_box) < tol);
  ifem_tests::check("3d box, steady", mismatch<3>(Case::steady_box) < tol);
  ifem_tests::check("2d annulus, mapping 2, slip, pressure point",
                    mismatch<2>(Case::annulus) < tol);
  ifem_tests::check("2d periodic channel", mismatch<2>(Case::periodic) < tol);
  ifem_tests::check("3d periodic channel", mismatch<3>(Case::periodic) < tol);
  ifem_tests::check("a 1 % wrong LSIC factor shows (2d)",
                    mismatch<2>(Case::transient_box, 1.01) > 1e3 * tol);
  ifem_tests::check("a 1 % wrong LSIC factor shows (3d)",
                    mismatch<3>(Case::steady_box, 1.01) > 1e3 * tol);
  return ifem_tests::exit_code();
}
