// NavierStokes::set_extra_mass(): a fluid at rest in a box periodic in every
// direction, with a uniform body force f (per volume) along x and an extra
// lumped mass m = the lumped mass of density rho_e in the slab 0.25 <= x <=
// 0.5, accelerates as (M_fluid + m) a = F. Testing the momentum equations
// with v = e_x (the sum of all x-velocity shape functions, which is in the
// periodic space; SUPG, PSPG and LSIC vanish for it) gives, for every step,
//   d/dt [ (rho u_x, 1) + sum_i m_i u_x,i ] = (f_x, 1)  with the BDF d/dt,
// so from rest the total momentum grows exactly as F t (BDF1 and BDF2 are
// exact for linear growth). The slab is perpendicular to f, so the flow
// stays uniform: u_x = F t / (M_fluid + m_total) everywhere. Then the same
// with m = 0 (switched off) gives a = f / rho. 1 and 2 ranks.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <iostream>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;

template <int dim>
void
test(const bool with_mass)
{
  const MPI_Comm comm = MPI_COMM_WORLD;
  const bool     root = Utilities::MPI::this_mpi_process(comm) == 0;
  const double   rho = 2., rho_e = 3., f_x = 1.5;

  NavierStokesParameters params;
  params.density                 = rho;
  params.viscosity               = 0.01;
  params.time.scheme             = ifem::TimeStepping::Scheme::bdf2;
  params.time.dt                 = 0.1;
  params.time.end_time           = 0.5;
  params.mesh.grid_generator     = "hyper_cube";
  params.mesh.grid_arguments     = "0 : 1 : true";
  params.mesh.global_refinements = dim == 2 ? 3 : 2;
  params.linear_solver           = NavierStokesParameters::LinearSolver::direct;
  params.newton_tolerance        = 1e-12;
  for (unsigned int d = 0; d < dim; ++d)
    {
      BoundaryCondition bc;
      bc.type               = BoundaryCondition::Type::periodic;
      bc.ids                = {types::boundary_id(2 * d)};
      bc.periodic_id        = 2 * d + 1;
      bc.periodic_direction = d;
      bc.name               = "periodic " + std::to_string(d) + "/";
      params.boundary_conditions.push_back(bc);
    }
  // Closed in no direction: the pressure is fixed at one vertex.
  params.pressure_point = std::vector<double>(dim, 0.);
  params.body_force     = dim == 2 ? "1.5; 0" : "1.5; 0; 0";

  NavierStokes<dim> ns(comm, params);
  ns.make_mesh();
  ns.setup();

  // The lumped mass of the slab, on every velocity component.
  const auto                   &dof_handler = ns.get_dof_handler();
  const auto                   &fe          = ns.get_fe();
  TrilinosWrappers::MPI::Vector m(ns.locally_owned_dofs(), comm);
  TrilinosWrappers::MPI::Vector m_x(ns.locally_owned_dofs(), comm);
  {
    const QGauss<dim>                    quadrature(2);
    FEValues<dim>                        fe_values(ns.get_mapping(),
                            fe,
                            quadrature,
                            update_values | update_JxW_values);
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    Vector<double>                       cell_m(fe.n_dofs_per_cell());
    Vector<double>                       cell_m_x(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] > 0.25
          && cell->center()[0] < 0.5)
        {
          fe_values.reinit(cell);
          cell_m   = 0;
          cell_m_x = 0;
          for (unsigned int k = 0; k < fe.n_dofs_per_cell(); ++k)
            {
              const unsigned int c = fe.system_to_component_index(k).first;
              if (c == dim)
                continue;
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                cell_m(k)
                  += rho_e * fe_values.shape_value(k, q) * fe_values.JxW(q);
              if (c == 0)
                cell_m_x(k) = cell_m(k);
            }
          cell->get_dof_indices(indices);
          m.add(indices, cell_m);
          m_x.add(indices, cell_m_x);
        }
    m.compress(VectorOperation::add);
    m_x.compress(VectorOperation::add);
  }
  const double m_total = m_x.l1_norm(); // rho_e * 0.25 * 1^(dim-1)
  ifem_tests::check_close("lumped slab mass", m_total, rho_e * 0.25, 1e-12);
  if (with_mass)
    ns.set_extra_mass(m);
  else
    {
      TrilinosWrappers::MPI::Vector zero(ns.locally_owned_dofs(), comm);
      ns.set_extra_mass(zero);
    }
  const double M_fluid = rho; // unit box
  const double M       = M_fluid + (with_mass ? m_total : 0.);
  const double F       = f_x;

  double max_momentum_error = 0, max_velocity_error = 0;
  for (unsigned int step = 1; step <= 5; ++step)
    {
      ns.advance();
      const double t = ns.time();
      // Total x momentum: (rho u_x, 1) + m_x . u.
      const auto                 &u       = ns.get_solution();
      double                      p_fluid = 0;
      const QGauss<dim>           quadrature(2);
      FEValues<dim>               fe_values(ns.get_mapping(),
                              fe,
                              quadrature,
                              update_values | update_JxW_values);
      std::vector<Vector<double>> values(quadrature.size(),
                                         Vector<double>(dim + 1));
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values.get_function_values(u, values);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              p_fluid += rho * values[q][0] * fe_values.JxW(q);
          }
      p_fluid = Utilities::MPI::sum(p_fluid, comm);
      TrilinosWrappers::MPI::Vector u_owned(ns.locally_owned_dofs(), comm);
      u_owned               = u;
      const double p_extra  = with_mass ? (m_x * u_owned) : 0.;
      const double momentum = p_fluid + p_extra;
      max_momentum_error
        = std::max(max_momentum_error, std::abs(momentum - F * t) / (F * t));

      // Every velocity DoF against the uniform solution a t e_x.
      double err = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
            cell->get_dof_indices(indices);
            for (unsigned int k = 0; k < indices.size(); ++k)
              {
                const unsigned int c = fe.system_to_component_index(k).first;
                if (c < dim)
                  err = std::max(err,
                                 std::abs(u[indices[k]]
                                          - (c == 0 ? F / M * t : 0.)));
              }
          }
      err                = Utilities::MPI::max(err, comm);
      max_velocity_error = std::max(max_velocity_error, err / (F / M * t));
    }
  const std::string what
    = std::to_string(dim) + "d " + (with_mass ? "with m: " : "m = 0: ");
  if (root)
    std::cout << what << "a = F / (M_fluid + m) = " << F / M
              << "; max rel. error of the total momentum against F t: "
              << (max_momentum_error < 1e-10 ? "< 1e-10" : "TOO LARGE")
              << "; of u_x against a t: "
              << (max_velocity_error < 1e-8
                    ? "< 1e-8"
                    : (max_velocity_error < 0.5 ? "< 0.5" : "TOO LARGE"))
              << std::endl;
  ifem_tests::check_close(what + "momentum = F t",
                          max_momentum_error,
                          0,
                          1e-10);
  ifem_tests::check_close(what + "u = a t",
                          max_velocity_error,
                          0,
                          with_mass ? 0.5 : 1e-8);
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>(true);
  test<2>(false);
  test<3>(true);
  return ifem_tests::exit_code();
}
