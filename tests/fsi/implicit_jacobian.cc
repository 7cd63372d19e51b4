// The implicit elastic coupling term (fsi::ImplicitElasticity) against
// independent computations, 2d and 3d, on a fluid mesh with hanging nodes
// in the kernel's reach and Dirichlet DoFs, a Q2 solid clamped at one end:
// 1. force: the sum of the blocks' forces, condensed with the fluid's zero
//    constraints, equals Transfer::spread() of -f_int(P_s) computed by
//    Solid::fsi_force() (rho_f = rho_s, no gravity, no fluid stress) at
//    d(u) = d_base + c I u with I = Transfer::interpolate() (held
//    components: no velocity, no force);
// 2. Jacobian: sum_b C^T J_b du equals the central finite difference
//    (F(u + h du) - F(u - h du)) / 2h of that spread force, F as in 1;
// 3. displacement(): d_base + c I u node by node.
// Runs on 1 and 2 ranks (the blocks of a rank's solid cells may name fluid
// DoFs that rank does not own).
#include <ifem/base/exceptions.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/parameters.h>
#include <ifem/fsi/implicit_elasticity.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "../solid/solid_test_util.h"
#include "../tests.h"
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

using namespace dealii;

namespace
{
  // a complete serial copy of a distributed vector (every rank)
  Vector<double>
  gather(const TrilinosWrappers::MPI::Vector &v, const MPI_Comm comm)
  {
    Vector<double> r(v.size());
    for (const auto i : v.locally_owned_elements())
      r[i] = v[i];
    Utilities::MPI::sum(r, comm, r);
    return r;
  }

  template <int dim>
  void
  test()
  {
    const MPI_Comm    comm = MPI_COMM_WORLD;
    const std::string tag  = std::to_string(dim) + "d: ";

    ifem::fluid::NavierStokesParameters params;
    params.density                 = 1.;
    params.viscosity               = 1.;
    params.time.scheme             = ifem::TimeStepping::Scheme::bdf1;
    params.time.dt                 = 0.01;
    params.mesh.grid_generator     = "hyper_cube";
    params.mesh.grid_arguments     = "0 : 1 : true";
    params.mesh.global_refinements = dim == 2 ? 4 : 3;
    ifem::fluid::BoundaryCondition walls;
    walls.type = ifem::fluid::BoundaryCondition::Type::noslip;
    for (unsigned int b = 0; b < 2 * dim; ++b)
      walls.ids.push_back(b);
    params.boundary_conditions = {walls};
    params.pressure_point      = std::vector<double>(dim, 0.);
    ifem::fluid::NavierStokes<dim> ns(comm, params);
    ns.make_mesh();
    // hanging nodes across x = 0.5, inside the solid's kernel reach
    for (const auto &cell : ns.get_triangulation().active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] < 0.5)
        cell->set_refine_flag();
    ns.get_triangulation().execute_coarsening_and_refinement();
    ns.setup();
    const auto &dh = ns.get_dof_handler();
    const auto &zc = ns.get_zero_constraints();

    std::ostringstream text;
    text
      << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
      << " set Grid arguments = "
      << (dim == 2 ? "4, 2 : 0.3, 0.4 : 0.7, 0.6"
                   : "3, 2, 2 : 0.3, 0.4, 0.4 : 0.7, 0.6, 0.6")
      << " : true\nend\nsubsection Solid\n set Material = neo-Hookean\n"
      << " set Density = 1\n set Shear modulus = 2\n"
      << " set Poisson ratio = 0.3\n set Finite element degree = 2\n"
      << " set Dirichlet boundaries = 0 : 0; 0" << (dim == 3 ? "; 0" : "")
      << "\nend\n";
    ParameterHandler prm;
    auto             solid = make_solid<dim>(prm, text.str());
    // a deformed state d^n (clamped end at rest)
    Vector<double>                     d_n(solid->displacement().size());
    const auto                        &X  = solid->reference_positions();
    const auto                        &nd = solid->node_dof_indices();
    std::vector<std::array<bool, dim>> fixed(X.size());
    for (unsigned int n = 0; n < X.size(); ++n)
      {
        const double s = X[n][0] - 0.3;
        for (unsigned int c = 0; c < dim; ++c)
          {
            fixed[n][c] = std::abs(s) < 1e-12;
            d_n[nd[n][c]]
              = (c == 1 ? 0.1 * s * s : 0.02 * s * std::sin(7. * X[n][1]));
          }
      }
    solid->set_displacement(d_n);
    ifem::coupling::Transfer<dim> transfer("rkpm", 1.2);
    transfer.reinit(dh, zc, solid->current_positions());
    const double c = 0.013;

    ifem::fsi::ImplicitElasticity<dim> term;
    term.add_solid(*solid, transfer, fixed, d_n, c);

    // a fluid velocity satisfying the constraints, the same on all ranks,
    // ghosted on every DoF (what the fluid passes to blocks())
    const IndexSet all   = complete_index_set(dh.n_dofs());
    const auto     field = [&](const double a, const double b) {
      TrilinosWrappers::MPI::Vector v(ns.locally_owned_dofs(), comm);
      for (const auto i : ns.locally_owned_dofs())
        v[i] = std::sin(a * i + b);
      v.compress(VectorOperation::insert);
      zc.distribute(v);
      return v;
    };
    const TrilinosWrappers::MPI::Vector u0 = field(1.3, 0.4),
                                        du = field(0.7, 1.1);

    // F(u) by the independent route: interpolate, d = d_n + c I u, the
    // solid's own fsi_force, zero on held components, spread
    const auto spread_force = [&](const TrilinosWrappers::MPI::Vector &u) {
      TrilinosWrappers::MPI::Vector g(ns.locally_owned_dofs(),
                                      ns.locally_relevant_dofs(),
                                      comm);
      g = u;
      std::vector<Tensor<1, dim>> v;
      transfer.interpolate(g, v);
      Vector<double> d = d_n;
      for (unsigned int n = 0; n < X.size(); ++n)
        for (unsigned int k = 0; k < dim; ++k)
          if (!fixed[n][k])
            d[nd[n][k]] += c * v[n][k];
      solid->set_displacement(d);
      const auto f = solid->fsi_force(solid->density(),
                                      0.,
                                      Tensor<1, dim>(),
                                      std::vector<Tensor<1, dim>>(X.size()),
                                      {});
      solid->set_displacement(d_n);
      auto total = f.total;
      for (unsigned int n = 0; n < X.size(); ++n)
        for (unsigned int k = 0; k < dim; ++k)
          if (fixed[n][k])
            total[n][k] = 0.;
      TrilinosWrappers::MPI::Vector F(ns.locally_owned_dofs(), comm);
      transfer.spread(total, F);
      return std::make_pair(gather(F, comm), v);
    };

    TrilinosWrappers::MPI::Vector u_all(ns.locally_owned_dofs(), all, comm);
    u_all = u0;
    std::vector<ifem::fluid::CouplingBlock> blocks;
    term.blocks(u_all, true, [&](ifem::fluid::CouplingBlock &b) {
      blocks.push_back(b);
    });
    ifem_tests::check(tag + "no inverted element", term.inverted().empty());
    const unsigned int n_blocks = Utilities::MPI::sum(blocks.size(), comm);
    ifem_tests::check(
      tag + "one block per solid cell ("
        + std::to_string(
          solid->get_dof_handler().get_triangulation().n_active_cells())
        + ")",
      n_blocks
        == solid->get_dof_handler().get_triangulation().n_active_cells());

    // assembled with the constraints into a complete vector: C^T sum_b
    Vector<double>                B(dh.n_dofs()), JB(dh.n_dofs());
    TrilinosWrappers::MPI::Vector du_all(ns.locally_owned_dofs(), all, comm);
    du_all = du;
    // the condensation needs every constraint of the blocks' DoFs: they
    // are all in the complete constraint set of rank 0's view only if it
    // knows them, so condense with a full copy of the constraints
    AffineConstraints<double> zc_all;
    {
      // gather the constraint lines of all ranks
      std::vector<
        std::pair<types::global_dof_index,
                  std::vector<std::pair<types::global_dof_index, double>>>>
        lines;
      for (const auto &l : zc.get_lines())
        if (ns.locally_owned_dofs().is_element(l.index))
          lines.emplace_back(l.index, l.entries);
      zc_all.reinit(all);
      for (const auto &part : Utilities::MPI::all_gather(comm, lines))
        for (const auto &l : part)
          {
            zc_all.add_line(l.first);
            zc_all.add_entries(l.first, l.second);
          }
      zc_all.close();
    }
    for (const auto &b : blocks)
      {
        Vector<double> du_b(b.dofs.size()), jdu(b.dofs.size());
        for (unsigned int k = 0; k < b.dofs.size(); ++k)
          du_b[k] = du_all[b.dofs[k]];
        b.jacobian.vmult(jdu, du_b);
        zc_all.distribute_local_to_global(b.force, b.dofs, B);
        zc_all.distribute_local_to_global(jdu, b.dofs, JB);
      }
    Utilities::MPI::sum(B, comm, B);
    Utilities::MPI::sum(JB, comm, JB);

    const auto [F0, v0] = spread_force(u0);
    Vector<double> diff = B;
    diff -= F0;
    ifem_tests::check_close(
      tag + "sum of block forces = spread -f_int(d(u)) (rel)",
      diff.linfty_norm() / F0.linfty_norm(),
      0.,
      1e-12);

    const double h  = 1e-6;
    auto         up = u0, um = u0;
    up.add(h, du);
    um.add(-h, du);
    Vector<double> fd = spread_force(up).first;
    fd -= spread_force(um).first;
    fd /= 2 * h;
    diff = JB;
    diff -= fd;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        Vector<double> e = B;
        e -= F0;
        std::cout << tag << "|F| = " << F0.linfty_norm() << ", force error "
                  << e.linfty_norm() << ", |FD| = " << fd.linfty_norm()
                  << ", Jacobian error " << diff.linfty_norm() << std::endl;
      }
    ifem_tests::check_close(tag + "block Jacobian du = finite difference (rel)",
                            diff.linfty_norm() / fd.linfty_norm(),
                            0.,
                            1e-6);
    ifem_tests::check(tag + "the Jacobian is not trivially zero",
                      fd.linfty_norm() > 0.1 * F0.linfty_norm());

    const Vector<double> d_term = term.displacement(0, v0);
    double               err    = 0;
    for (unsigned int n = 0; n < X.size(); ++n)
      for (unsigned int k = 0; k < dim; ++k)
        err = std::max(err,
                       std::abs(d_term[nd[n][k]] - d_n[nd[n][k]]
                                - (fixed[n][k] ? 0. : c * v0[n][k])));
    ifem_tests::check_close(tag + "displacement() = d_base + c I u",
                            err,
                            0.,
                            1e-14);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      test<2>();
      test<3>();
    }
  catch (const std::exception &e)
    {
      std::cerr << "exception: " << e.what() << std::endl;
      return 1;
    }
  return ifem_tests::exit_code();
}
