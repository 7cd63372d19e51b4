// `Stabilization/Force in strong residual`: the hydrostatic test. In a
// closed box (no-slip everywhere, p pinned at a corner, hanging nodes), an
// external nodal force f_J = int phi_J g of a constant g is balanced by the
// pressure p = g.x exactly: with the force's density in the SUPG/PSPG
// residual the discrete solution is u = 0, p = g.x (to solver accuracy), as
// with the same g as a body force; without it PSPG sees r_M = grad p != 0,
// turns it into div u != 0 and the fluid moves (a spurious flow).
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>

#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  const Tensor<1, 2> g({2., -3.});

  NavierStokesParameters
  make_parameters(const bool force_in_residual, const bool as_body_force)
  {
    NavierStokesParameters params;
    params.density   = 1.;
    params.viscosity = 0.01;
    ifem_tests::set_unit_box_mesh<2>(params.mesh, 3, 0.4, false);
    params.boundary_conditions
      = {ifem_tests::make_boundary_condition(BoundaryCondition::Type::noslip,
                                             {0},
                                             "wall/")};
    params.pressure_point = {1., 1.};
    params.pressure_value = "2*x - 3*y";
    if (as_body_force)
      params.body_force = "2; -3";
    params.force_in_residual = force_in_residual;
    params.linear_solver     = NavierStokesParameters::LinearSolver::direct;
    params.newton_tolerance  = 1e-12;
    return params;
  }

  // max |u| and max |p - g.x| over the locally owned DoFs (all ranks).
  std::pair<double, double>
  solve(const bool force_in_residual, const bool as_body_force)
  {
    const MPI_Comm  comm = MPI_COMM_WORLD;
    NavierStokes<2> ns(comm, make_parameters(force_in_residual, as_body_force));
    ns.make_mesh();
    ns.setup();
    const auto &fe = ns.get_fe();
    if (!as_body_force)
      {
        // f_J = int phi_J g, not condensed (hanging DoFs get their share).
        TrilinosWrappers::MPI::Vector        f(ns.locally_owned_dofs(), comm);
        const QGauss<2>                      quadrature(2);
        FEValues<2>                          fv(ns.get_mapping(),
                       fe,
                       quadrature,
                       update_values | update_JxW_values);
        std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
        Vector<double>                       local(fe.n_dofs_per_cell());
        for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
          if (cell->is_locally_owned())
            {
              fv.reinit(cell);
              local = 0;
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                {
                  const unsigned int c = fe.system_to_component_index(i).first;
                  if (c < 2)
                    for (unsigned int q = 0; q < quadrature.size(); ++q)
                      local(i) += fv.shape_value(i, q) * g[c] * fv.JxW(q);
                }
              cell->get_dof_indices(indices);
              f.add(indices, local);
            }
        f.compress(VectorOperation::add);
        ns.set_external_force(f);
      }
    ns.solve_steady();

    std::map<types::global_dof_index, Point<2>> support;
    DoFTools::map_dofs_to_support_points(ns.get_mapping(),
                                         ns.get_dof_handler(),
                                         support);
    std::vector<unsigned int> component(ns.get_dof_handler().n_dofs(), 0);
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          for (unsigned int k = 0; k < indices.size(); ++k)
            component[indices[k]] = fe.system_to_component_index(k).first;
        }
    double u_max = 0, p_error = 0;
    for (const auto i : ns.locally_owned_dofs())
      if (component[i] < 2)
        u_max = std::max(u_max, std::abs(ns.get_solution()[i]));
      else
        p_error
          = std::max(p_error, std::abs(ns.get_solution()[i] - g * support[i]));
    return {Utilities::MPI::max(u_max, comm),
            Utilities::MPI::max(p_error, comm)};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const auto body    = solve(true, true);
  const auto with    = solve(true, false);
  const auto without = solve(false, false);
  if (root)
    std::cout << "hydrostatic box, max |u| / max |p - g.x|: body force "
              << body.first << " / " << body.second
              << "; nodal force with its density in r_M " << with.first << " / "
              << with.second << "; without " << without.first << " / "
              << without.second << std::endl;
  ifem_tests::check("body force: u = 0", body.first < 1e-10);
  ifem_tests::check("body force: p = g.x", body.second < 1e-9);
  ifem_tests::check("nodal force in r_M: u = 0", with.first < 1e-10);
  ifem_tests::check("nodal force in r_M: p = g.x", with.second < 1e-9);
  ifem_tests::check("nodal force not in r_M: spurious flow",
                    without.first > 1e-5);
  return ifem_tests::exit_code();
}
