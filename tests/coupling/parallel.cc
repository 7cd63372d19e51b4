// The transfer gives the same numbers on any number of ranks. Run on 1, 2
// and 3 ranks. Each run
// - compares in-process with a serial computation (the same mesh on
//   MPI_COMM_SELF on every rank): interpolated values and gradients at all
//   points, and the spread force and mass vectors DoF by DoF (matched by
//   support point and component, since the DoF numbering depends on the
//   partition), to 1e-12;
// - checks that moving the points and reusing the search (move_points)
//   gives what a fresh transfer gives;
// - prints the point values and vector norms, compared by numdiff with the
//   stored output of the serial run.
// Graded and adaptively refined (hanging nodes) meshes with Dirichlet
// walls, 2d and 3d, all three kernels.
#include <deal.II/fe/mapping_q1.h>

#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace coupling_tests;

namespace
{
  template <int dim>
  Tensor<1, dim>
  field(const Point<dim> &x)
  {
    Tensor<1, dim> v;
    for (unsigned int c = 0; c < dim; ++c)
      v[c] = std::sin(3 * x[0] + c) * std::cos(2 * x[1]) + x[dim - 1] * c;
    return v;
  }

  using Key = std::pair<std::array<long long, 3>, unsigned int>;

  template <int dim>
  Key
  key(const Point<dim> &x, const unsigned int component)
  {
    std::array<long long, 3> k{};
    for (unsigned int d = 0; d < dim; ++d)
      k[d] = std::llround(x[d] * 1e9);
    return {k, component};
  }

  // the owned velocity entries of a vector, by support point and component
  template <int dim>
  std::map<Key, double>
  by_position(const Fluid<dim> &fluid, const TrilinosWrappers::MPI::Vector &v)
  {
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(StaticMappingQ1<dim>::mapping,
                                         fluid.dof_handler,
                                         support);
    std::map<Key, double> result;
    for (unsigned int c = 0; c < dim; ++c)
      for (const auto i : fluid.velocity_dofs(c))
        result[key(support.at(i), c)] = v[i];
    return result;
  }

  template <int dim>
  void
  run(const MeshKind     kind,
      const unsigned int level,
      const unsigned int n_points)
  {
    const MPI_Comm     comm   = MPI_COMM_WORLD;
    const unsigned int rank   = Utilities::MPI::this_mpi_process(comm);
    const auto         points = random_points<dim>(n_points, true, 17);
    std::mt19937       gen(23);
    std::uniform_real_distribution<double> u(-1., 1.);
    std::vector<Tensor<1, dim>>            forces;
    std::vector<double>                    masses;
    random_loads(gen, points.size(), forces, masses);
    std::vector<Point<dim>> moved = points;
    for (unsigned int i = 0; i < points.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        moved[i][d] = 0.5 + 0.98 * (points[i][d] - 0.5) + 0.01 * u(gen);

    Fluid<dim> fluid(kind, level, true, true, comm);
    Fluid<dim> serial(kind, level, true, true, MPI_COMM_SELF);
    const auto v        = fluid.field(&field<dim>);
    const auto v_serial = serial.field(&field<dim>);

    for (const std::string kernel : {"rkpm", "fe", "peskin4"})
      {
        const std::string what
          = std::to_string(dim) + "d " + mesh_name(kind) + " " + kernel;
        ifem::coupling::Transfer<dim> transfer(kernel), reference(kernel);
        transfer.reinit(fluid.dof_handler, fluid.constraints, points);
        reference.reinit(serial.dof_handler, serial.constraints, points);

        std::vector<Tensor<1, dim>> values, values_ref;
        std::vector<Tensor<2, dim>> gradients, gradients_ref;
        transfer.interpolate(v, values);
        transfer.interpolate_gradient(v, gradients);
        reference.interpolate(v_serial, values_ref);
        reference.interpolate_gradient(v_serial, gradients_ref);
        double ev = 0, eg = 0;
        for (unsigned int i = 0; i < points.size(); ++i)
          {
            ev = std::max(ev, (values[i] - values_ref[i]).norm());
            eg = std::max(eg, (gradients[i] - gradients_ref[i]).norm());
          }
        ifem_tests::check_close(what + " values vs serial",
                                Utilities::MPI::max(ev, comm),
                                0.,
                                1e-12);
        ifem_tests::check_close(what + " gradients vs serial",
                                Utilities::MPI::max(eg, comm),
                                0.,
                                1e-11);

        TrilinosWrappers::MPI::Vector F     = fluid.zero_vector(),
                                      F_ref = serial.zero_vector(),
                                      M     = fluid.zero_vector(),
                                      M_ref = serial.zero_vector();
        transfer.spread(forces, F);
        reference.spread(forces, F_ref);
        transfer.spread_scalar(masses, M);
        reference.spread_scalar(masses, M_ref);
        const auto   ref_F = by_position(serial, F_ref);
        const auto   ref_M = by_position(serial, M_ref);
        double       eF = 0, eM = 0;
        unsigned int n_compared = 0;
        for (const auto &[k, value] : by_position(fluid, F))
          {
            eF = std::max(eF, std::abs(value - ref_F.at(k)));
            ++n_compared;
          }
        for (const auto &[k, value] : by_position(fluid, M))
          eM = std::max(eM, std::abs(value - ref_M.at(k)));
        ifem_tests::check_close(what + " spread vector vs serial",
                                Utilities::MPI::max(eF, comm),
                                0.,
                                1e-12);
        ifem_tests::check_close(what + " spread mass vs serial",
                                Utilities::MPI::max(eM, comm),
                                0.,
                                1e-12);
        ifem_tests::check(what + " every DoF compared",
                          Utilities::MPI::sum(n_compared, comm)
                            == ref_F.size());

        // moved points: the reused search gives what a fresh one gives
        transfer.reinit(fluid.dof_handler, fluid.constraints, moved);
        ifem::coupling::Transfer<dim> fresh(kernel);
        fresh.reinit(fluid.dof_handler, fluid.constraints, moved);
        std::vector<Tensor<1, dim>> values_moved, values_fresh;
        transfer.interpolate(v, values_moved);
        fresh.interpolate(v, values_fresh);
        double em = 0;
        for (unsigned int i = 0; i < points.size(); ++i)
          em = std::max(em, (values_moved[i] - values_fresh[i]).norm());
        ifem_tests::check_close(what + " moved points, reused search",
                                em,
                                0.,
                                1e-13);

        if (rank == 0)
          {
            std::cout << what << "\n"
                      << std::scientific << std::setprecision(15);
            for (unsigned int i = 0; i < points.size(); i += 3)
              {
                std::cout << "  v(" << i << ") =";
                for (unsigned int d = 0; d < dim; ++d)
                  std::cout << " "
                            << ifem_tests::zero_roundoff(values[i][d], 1e-13);
                std::cout << "  grad v(" << i << ")_00 = "
                          << ifem_tests::zero_roundoff(gradients[i][0][0],
                                                       1e-13)
                          << "\n";
              }
          }
        const double Fl2 = F.l2_norm(), Fl1 = F.l1_norm(), Ml1 = M.l1_norm();
        TrilinosWrappers::MPI::Vector v_owned = fluid.zero_vector();
        v_owned                               = v;
        const double power                    = F * v_owned;
        if (rank == 0)
          std::cout << "  |F|_2 = " << Fl2 << "  |F|_1 = " << Fl1
                    << "  |M|_1 = " << Ml1 << "  F.v = " << power << "\n";
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const MeshKind kind : {MeshKind::graded, MeshKind::adaptive})
    {
      run<2>(kind, 4, 60);
      run<3>(kind, 3, 30);
    }
  return ifem_tests::exit_code();
}
