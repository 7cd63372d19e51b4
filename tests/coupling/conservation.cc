// Spreading: total force and torque of random point forces are kept by the
// spread nodal forces (rkpm, fe; hanging nodes condensed onto their
// masters), power sum_J F_J.v_J = sum_I f_I.v(x_I) and adjointness
// <spread(f), v> = <f, interpolate(v)> hold to 1e-12 for every kernel, with
// hanging-node and with Dirichlet constraints; the scalar (mass) spreading
// keeps the total and is the transpose of interpolation too. Uniform,
// graded and adaptively refined meshes, 2d and 3d.
#include <deal.II/fe/mapping_q1.h>

#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace coupling_tests;

namespace
{
  // x cross f: a scalar in 2d (stored in component 0), a vector in 3d
  template <int dim>
  Tensor<1, 3>
  moment(const Point<dim> &x, const Tensor<1, dim> &f)
  {
    Tensor<1, 3> m;
    if (dim == 2)
      m[2] = x[0] * f[1] - x[1] * f[0];
    else
      {
        m[0] = x[1] * f[2] - x[2] * f[1];
        m[1] = x[2] * f[0] - x[0] * f[2];
        m[2] = x[0] * f[1] - x[1] * f[0];
      }
    return m;
  }

  template <int dim>
  void
  run(const MeshKind kind, const unsigned int level)
  {
    const auto   points = random_points<dim>(150, true, 3);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1., 1.);
    std::vector<Tensor<1, dim>>            forces;
    std::vector<double>                    masses;
    random_loads(gen, points.size(), forces, masses);
    Tensor<1, dim> total_force;
    Tensor<1, 3>   total_torque;
    double         total_mass = 0, scale = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      {
        total_force += forces[i];
        total_torque += moment(points[i], forces[i]);
        total_mass += masses[i];
        scale += forces[i].norm();
      }

    for (const bool dirichlet : {false, true})
      {
        Fluid<dim> fluid(kind, level, true, dirichlet);
        std::map<types::global_dof_index, Point<dim>> support;
        DoFTools::map_dofs_to_support_points(StaticMappingQ1<dim>::mapping,
                                             fluid.dof_handler,
                                             support);
        // a random field that satisfies the constraints (zero on the walls
        // if there are any), and a smooth one
        TrilinosWrappers::MPI::Vector random = fluid.zero_vector();
        for (const auto i : fluid.owned)
          random[i] = u(gen);
        random.compress(VectorOperation::insert);
        fluid.constraints.distribute(random);
        TrilinosWrappers::MPI::Vector random_ghosted(fluid.owned,
                                                     fluid.relevant,
                                                     MPI_COMM_WORLD);
        random_ghosted    = random;
        const auto smooth = fluid.field([](const Point<dim> &x) {
          Tensor<1, dim> v;
          for (unsigned int d = 0; d < dim; ++d)
            v[d] = std::cos(x[d] + 2 * x[(d + 1) % dim]);
          return v;
        });
        TrilinosWrappers::MPI::Vector smooth_owned = fluid.zero_vector();
        smooth_owned                               = smooth;

        std::vector<IndexSet> component_dofs;
        for (unsigned int c = 0; c < dim; ++c)
          component_dofs.push_back(fluid.velocity_dofs(c));

        for (const std::string kernel : {"rkpm", "fe", "peskin4"})
          {
            const std::string what = std::to_string(dim) + "d "
                                     + mesh_name(kind)
                                     + (dirichlet ? " walls " : " ") + kernel;
            ifem::coupling::Transfer<dim> transfer(kernel);
            transfer.reinit(fluid.dof_handler, fluid.constraints, points);
            TrilinosWrappers::MPI::Vector F = fluid.zero_vector();
            transfer.spread(forces, F);
            TrilinosWrappers::MPI::Vector M = fluid.zero_vector();
            transfer.spread_scalar(masses, M);

            // totals over the spread nodal forces
            Tensor<1, dim> F_total;
            Tensor<1, 3>   F_torque;
            double         on_constrained = 0, M_total = 0;
            for (unsigned int c = 0; c < dim; ++c)
              for (const auto i : component_dofs[c])
                {
                  Tensor<1, dim> f;
                  f[c] = F[i];
                  F_total += f;
                  F_torque += moment(support.at(i), f);
                  if (fluid.constraints.is_constrained(i))
                    on_constrained = std::max(on_constrained,
                                              std::abs(F[i]) + std::abs(M[i]));
                  if (c == 0)
                    M_total += M[i];
                }
            for (unsigned int d = 0; d < dim; ++d)
              F_total[d] = Utilities::MPI::sum(F_total[d], MPI_COMM_WORLD);
            for (unsigned int d = 0; d < 3; ++d)
              F_torque[d] = Utilities::MPI::sum(F_torque[d], MPI_COMM_WORLD);
            M_total = Utilities::MPI::sum(M_total, MPI_COMM_WORLD);

            // power and adjointness
            std::vector<Tensor<1, dim>> v_smooth, v_random;
            transfer.interpolate(smooth, v_smooth);
            transfer.interpolate(random_ghosted, v_random);
            double p_points = 0, a_points = 0, m_points = 0, p_scale = 0,
                   a_scale = 0, m_scale = 0;
            for (unsigned int i = 0; i < points.size(); ++i)
              {
                p_points += forces[i] * v_smooth[i];
                a_points += forces[i] * v_random[i];
                m_points += masses[i] * v_random[i][0];
                for (unsigned int d = 1; d < dim; ++d)
                  m_points += masses[i] * v_random[i][d];
                p_scale += forces[i].norm() * v_smooth[i].norm();
                a_scale += forces[i].norm() * v_random[i].norm();
                m_scale += masses[i] * v_random[i].norm();
              }
            const double p_fluid = F * smooth_owned;
            const double a_fluid = F * random;
            const double m_fluid = M * random;

            std::cout << std::left << std::setw(28) << what << std::scientific
                      << std::setprecision(2) << " force "
                      << (F_total - total_force).norm() / scale << " torque "
                      << (F_torque - total_torque).norm() / scale << " mass "
                      << std::abs(M_total - total_mass) / total_mass
                      << " power " << std::abs(p_fluid - p_points) / p_scale
                      << " adjoint " << std::abs(a_fluid - a_points) / a_scale
                      << " mass-adjoint "
                      << std::abs(m_fluid - m_points) / m_scale << std::endl;

            // every kernel: spreading is the transpose of interpolation
            ifem_tests::check_close(what + " power",
                                    p_fluid,
                                    p_points,
                                    1e-12 * p_scale);
            ifem_tests::check_close(what + " adjointness",
                                    a_fluid,
                                    a_points,
                                    1e-12 * a_scale);
            ifem_tests::check_close(what + " scalar adjointness",
                                    m_fluid,
                                    m_points,
                                    1e-12 * m_scale);
            // nothing stays on a constrained DoF
            ifem_tests::check_close(what + " force on constrained DoFs",
                                    on_constrained,
                                    0.,
                                    0.);
            if (!dirichlet && kernel != "peskin4")
              {
                // reproducing kernels, no wall: nothing is lost
                ifem_tests::check_close(what + " total force",
                                        (F_total - total_force).norm(),
                                        0.,
                                        1e-12 * scale);
                ifem_tests::check_close(what + " total torque",
                                        (F_torque - total_torque).norm(),
                                        0.,
                                        1e-12 * scale);
                ifem_tests::check_close(what + " total mass",
                                        M_total,
                                        total_mass,
                                        1e-12 * total_mass);
              }
            if (dirichlet)
              // the walls take a share of the force: what reaches the fluid
              // is less than the total (sanity of the test setup)
              ifem_tests::check(what + " walls take force",
                                (F_total - total_force).norm() > 1e-3 * scale);
          }
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const MeshKind kind : all_meshes)
    run<2>(kind, 4);
  for (const MeshKind kind : all_meshes)
    run<3>(kind, 3);
  return ifem_tests::exit_code();
}
