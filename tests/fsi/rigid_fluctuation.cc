// The rigid penalty's fluctuation (fsi::RigidConstraint::add_solid() with
// k_B T > 0; doc/brownian.md, "The rigid penalty's fluctuation"): on a 2d
// and a 3d fluid mesh with a cloud of solid nodes of unequal weights, over
// many seeds,
//   - the force on the fluid has no net force and no torque: the rigid
//     velocity fields (translations, rotations about the nodes' centroid)
//     dotted with it give 0 (1e-12 of its norm) in every draw;
//   - its sample covariance is 2 k_B T (-J) / dt, J the penalty's
//     Jacobian block: the trace within 4 standard errors, and the
//     Frobenius misfit within 1.3 times its expectation (tr(C)^2 +
//     |C|_F^2) / N for Gaussian samples (a factor 1.1 on the covariance
//     moves the trace by tens of standard errors; a force without the
//     projection 1 - P^T fails the first check);
//   - the same seed gives the same force, k_B T = 0 gives none;
//   - J, assembled from the per-node sparse blocks and the low-rank rigid
//     part of blocks(), is symmetric and has the rigid fields as its null
//     space (1e-12).
#include <ifem/coupling/transfer.h>
#include <ifem/fsi/rigid_motion.h>

#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "../tests.h"

using namespace dealii;

namespace
{
  template <int dim>
  void
  check(const unsigned int n_draws)
  {
    Triangulation<dim> tria;
    GridGenerator::hyper_cube(tria, 0, 1);
    tria.refine_global(dim == 2 ? 3 : 2);
    const FESystem<dim> fe(FE_Q<dim>(1), dim, FE_Q<dim>(1), 1);
    DoFHandler<dim>     dh(tria);
    dh.distribute_dofs(fe);
    AffineConstraints<double> constraints;
    constraints.close();

    // a cloud of nodes around c0 with unequal weights
    std::mt19937_64                        g(7);
    std::uniform_real_distribution<double> uniform(-0.2, 0.2);
    std::vector<Point<dim>>                x(dim == 2 ? 14 : 20);
    std::vector<double>                    w(x.size());
    for (unsigned int a = 0; a < x.size(); ++a)
      {
        for (unsigned int d = 0; d < dim; ++d)
          x[a][d] = 0.5 + uniform(g);
        w[a] = 0.02 * (1 + a % 3);
      }
    ifem::coupling::Transfer<dim> transfer("rkpm", 1.2);
    transfer.reinit(dh, constraints, x);

    const double                  kappa = 50., kT = 0.3, dt = 0.1;
    TrilinosWrappers::MPI::Vector u(complete_index_set(dh.n_dofs()),
                                    MPI_COMM_WORLD);
    const auto draw = [&](const double temperature, const unsigned int seed) {
      ifem::fsi::RigidConstraint<dim> rc;
      rc.add_solid(transfer, x, w, kappa, temperature, dt, {seed, 11u});
      std::vector<ifem::fluid::CouplingBlock> out;
      rc.blocks(u, true, [&](ifem::fluid::CouplingBlock &b) {
        out.push_back(b);
      });
      return out;
    };

    // the rigid fields on the first block's DoFs (all of the solid's)
    const auto         blocks = draw(kT, 0);
    const auto        &first  = blocks.at(0);
    const auto        &dofs   = first.dofs;
    const unsigned int n      = dofs.size();
    // J = U V^T + the per-node blocks
    FullMatrix<double> J(n, n);
    first.low_rank_u.mTmult(J, first.low_rank_v);
    {
      std::map<types::global_dof_index, unsigned int> local;
      for (unsigned int k = 0; k < n; ++k)
        local[dofs[k]] = k;
      for (unsigned int b = 1; b < blocks.size(); ++b)
        for (unsigned int i = 0; i < blocks[b].dofs.size(); ++i)
          for (unsigned int j = 0; j < blocks[b].dofs.size(); ++j)
            J(local.at(blocks[b].dofs[i]), local.at(blocks[b].dofs[j]))
              += blocks[b].jacobian(i, j);
    }
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(MappingQ1<dim>(), dh, support);
    std::vector<unsigned int> component(dh.n_dofs());
    {
      std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
      for (const auto &cell : dh.active_cell_iterators())
        {
          cell->get_dof_indices(indices);
          for (unsigned int i = 0; i < indices.size(); ++i)
            component[indices[i]] = fe.system_to_component_index(i).first;
        }
    }
    Point<dim> c;
    double     mass = 0;
    for (unsigned int a = 0; a < x.size(); ++a)
      {
        c += w[a] * x[a];
        mass += w[a];
      }
    c /= mass;
    std::vector<Vector<double>> rigid;
    for (unsigned int d = 0; d < dim; ++d)
      {
        Vector<double> v(n);
        for (unsigned int k = 0; k < n; ++k)
          v(k) = component[dofs[k]] == d ? 1. : 0.;
        rigid.push_back(v);
      }
    for (unsigned int axis = 0; axis < (dim == 2 ? 1 : 3); ++axis)
      {
        Tensor<1, 3> omega;
        omega[dim == 2 ? 2 : axis] = 1;
        Vector<double> v(n);
        for (unsigned int k = 0; k < n; ++k)
          {
            Tensor<1, 3> r;
            for (unsigned int d = 0; d < dim; ++d)
              r[d] = support[dofs[k]][d] - c[d];
            const unsigned int comp = component[dofs[k]];
            if (comp < dim)
              v(k) = cross_product_3d(omega, r)[comp];
          }
        rigid.push_back(v);
      }

    double asymmetry = 0, null_part = 0;
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        asymmetry = std::max(asymmetry, std::abs(J(i, j) - J(j, i)));
    for (const auto &v : rigid)
      {
        Vector<double> Jv(n);
        J.vmult(Jv, v);
        null_part = std::max(null_part, Jv.l2_norm() / v.l2_norm());
      }
    asymmetry /= J.linfty_norm();
    null_part /= J.frobenius_norm();
    std::cout << dim << "d: Jacobian asymmetry " << asymmetry
              << ", |J v_rigid| / |J| |v_rigid| " << null_part << std::endl;
    ifem_tests::check("the Jacobian is symmetric", asymmetry < 1e-12);
    ifem_tests::check("the rigid fields are the Jacobian's null space",
                      null_part < 1e-12);

    // -J: the expected covariance per 2 k_B T / dt
    FullMatrix<double> C(n, n);
    C.add(-2 * kT / dt, J);
    double trace = 0, frobenius = 0;
    for (unsigned int i = 0; i < n; ++i)
      {
        trace += C(i, i);
        for (unsigned int j = 0; j < n; ++j)
          frobenius += C(i, j) * C(i, j);
      }

    FullMatrix<double> S(n, n);
    double             worst_rigid = 0, trace_sum = 0, trace_sq = 0;
    for (unsigned int k = 0; k < n_draws; ++k)
      {
        const auto b = draw(kT, k).at(0);
        for (const auto &v : rigid)
          worst_rigid
            = std::max(worst_rigid,
                       std::abs(v * b.force) / b.force.l2_norm() / v.l2_norm());
        double t = 0;
        for (unsigned int i = 0; i < n; ++i)
          {
            t += b.force(i) * b.force(i);
            for (unsigned int j = 0; j < n; ++j)
              S(i, j) += b.force(i) * b.force(j) / n_draws;
          }
        trace_sum += t;
        trace_sq += t * t;
      }
    const double t_mean = trace_sum / n_draws;
    const double t_se
      = std::sqrt((trace_sq / n_draws - t_mean * t_mean) / (n_draws - 1));
    double misfit = 0;
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        misfit += (S(i, j) - C(i, j)) * (S(i, j) - C(i, j));
    const double expected_misfit = (trace * trace + frobenius) / n_draws;
    std::cout << dim << "d, " << n << " DoFs, " << n_draws
              << " draws: rigid part " << worst_rigid << ", trace " << t_mean
              << " +- " << t_se << " (expected " << trace
              << "), Frobenius misfit / expectation "
              << misfit / expected_misfit << std::endl;
    ifem_tests::check("no net force or torque", worst_rigid < 1e-12);
    ifem_tests::check_close("trace of the covariance", t_mean, trace, 4 * t_se);
    ifem_tests::check("Frobenius misfit", misfit < 1.3 * expected_misfit);

    const auto     again = draw(kT, 0).at(0), cold = draw(0., 0).at(0);
    Vector<double> diff = again.force;
    diff -= first.force;
    ifem_tests::check("the same seed, the same force", diff.l2_norm() == 0.);
    ifem_tests::check("k_B T = 0: no force", cold.force.l2_norm() == 0.);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check<2>(20000);
  check<3>(4000);
  return ifem_tests::exit_code();
}
