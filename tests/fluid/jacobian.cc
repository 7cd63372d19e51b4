// The assembled Jacobian of NavierStokes<dim> against central finite
// differences of its residual, at a random state with random old solutions
// (BDF2), on a mesh with hanging nodes and Dirichlet rows, SUPG + PSPG +
// LSIC: (1) with tau frozen at the base state; (2) with tau following the
// state and d tau/du (through |u| and the flow-direction element length) in
// the Jacobian. Both must agree to finite-difference accuracy. (3) Leaving
// d tau/du out must show, so the test can tell a wrong Jacobian.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>

#include <iostream>
#include <random>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::fluid;

template <int dim>
NavierStokesParameters
make_parameters()
{
  NavierStokesParameters params;
  params.density   = 2.;
  params.viscosity = 0.01;
  ifem_tests::set_unit_box_mesh<dim>(params.mesh, dim == 2 ? 2 : 1, 0.3, true);
  params.boundary_conditions
    = ifem_tests::wall_inflow_outflow(dim == 2 ? "sin(x); x*y"
                                               : "sin(x); x*y; z",
                                      "1 + y");
  params.body_force = dim == 2 ? "x; y*y" : "x; y*y; z";
  return params;
}

// max over random directions w of |J w - FD(w)| / |J w|, the Jacobian
// assembled at a random state u; with @p frozen, tau is computed from u
// for the Jacobian and for every residual of the finite differences.
template <int dim>
double
mismatch(const NavierStokesParameters &params,
         const bool                    frozen,
         const bool                    with_extra_mass = false)
{
  const MPI_Comm    comm = MPI_COMM_WORLD;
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
  if (with_extra_mass)
    {
      // A random positive lumped mass on every DoF (set_extra_mass drops
      // the pressure entries), hanging and Dirichlet DoFs included.
      TrilinosWrappers::MPI::Vector m(ns.locally_owned_dofs(), comm);
      for (const auto i : ns.locally_owned_dofs())
        m[i] = 0.01 * (1.5 + rnd(gen));
      m.compress(VectorOperation::insert);
      ns.set_extra_mass(m);
    }
  const TrilinosWrappers::MPI::Vector u = random_vector(ns.get_constraints());
  ns.set_old_solutions(random_vector(ns.get_constraints()),
                       random_vector(ns.get_constraints()));
  ns.set_time_discretization({{1.5, -2., 0.5}}, 0.1);

  ns.assemble(u, true, frozen ? &u : nullptr);
  TrilinosWrappers::SparseMatrix J;
  J.copy_from(ns.get_system_matrix());

  const double eps     = 1e-6;
  double       max_rel = 0;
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
      // system_rhs = -R: dR/dU w = -(rhs(u + eps w) - rhs(u - eps w)) / 2eps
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
  return max_rel;
}

template <int dim>
void
test()
{
  const bool root     = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string d = std::to_string(dim) + "d: ";

  // 1. tau frozen, SUPG + PSPG + LSIC: the Jacobian is exact.
  NavierStokesParameters params = make_parameters<dim>();
  const double           frozen = mismatch<dim>(params, true);
  // 1b. The same with an extra lumped mass (NavierStokes::set_extra_mass).
  const double frozen_mass = mismatch<dim>(params, true, true);
  // 2. tau following u, with the full d tau/du in the Jacobian: exact again.
  params.tau_derivative  = NavierStokesParameters::TauDerivative::full;
  const double following = mismatch<dim>(params, false);
  // The same with the viscous constant 12 (`Tau viscous constant`).
  params.tau_viscous_constant = 12.;
  const double following_12   = mismatch<dim>(params, false);
  params.tau_viscous_constant = 4.;
  // The default, d tau/du through |u| only: in between.
  params.tau_derivative  = NavierStokesParameters::TauDerivative::magnitude;
  const double magnitude = mismatch<dim>(params, false);
  // 3. The same without d tau/du: the difference must be visible, which
  //    shows that the comparisons above can tell a wrong Jacobian.
  params.tau_derivative = NavierStokesParameters::TauDerivative::none;
  const double without  = mismatch<dim>(params, false);
  if (root)
    std::cout << d << "max |J w - FD| / |J w|: tau frozen " << frozen
              << "; tau frozen with extra mass " << frozen_mass
              << "; tau(u) with d tau/du " << following
              << " (c_nu = 12: " << following_12 << ")"
              << "; with d tau/d|u| only " << magnitude << "; without d tau/du "
              << without << std::endl;
  ifem_tests::check(d + "Jacobian = FD with tau frozen", frozen < 1e-6);
  ifem_tests::check(d + "Jacobian = FD with extra mass", frozen_mass < 1e-6);
  ifem_tests::check(d + "Jacobian = FD with d tau/du", following < 1e-6);
  ifem_tests::check(d + "Jacobian = FD with d tau/du, c_nu = 12",
                    following_12 < 1e-6);
  ifem_tests::check(d + "omitting d tau/du is visible", without > 1e-4);
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>();
  test<3>();
  return ifem_tests::exit_code();
}
