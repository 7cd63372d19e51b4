// Reproduction of the discrete delta functions: sum_J phi_J(x) = 1 and
// sum_J phi_J(x) x_J = x to 1e-12 at random points (inside, next to, on the
// boundary, at corners), for rkpm (two dilation factors) and fe on uniform,
// graded and adaptively refined meshes with hanging nodes, 2d and 3d, on the
// fluid's FESystem(Q1^dim, Q1) and on a plain FESystem(Q1^dim). Peskin's
// kernel reproduces both only on a uniform mesh away from the boundary: that
// is checked too, as is its failure next to the boundary.
#include <deal.II/grid/grid_tools.h>

#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace coupling_tests;

namespace
{
  template <int dim>
  void
  run(const unsigned int level, const unsigned int n_points)
  {
    const auto points = random_points<dim>(n_points, true);
    for (const bool with_pressure : {true, false})
      for (const MeshKind kind : all_meshes)
        {
          if (!with_pressure && kind != MeshKind::adaptive)
            continue;
          Fluid<dim> fluid(kind, level, with_pressure);
          for (const auto &[name, c] :
               std::vector<std::pair<std::string, double>>{{"rkpm", 1.2},
                                                           {"rkpm", 2.0},
                                                           {"fe", 1.}})
            {
              ifem::coupling::Transfer<dim> transfer(name, c);
              transfer.reinit(fluid.dof_handler, fluid.constraints, points);
              const auto [e0, e1] = reproduction_error(transfer);
              const std::string what
                = std::to_string(dim) + "d " + mesh_name(kind)
                  + (with_pressure ? " Q1^d-Q1 " : " Q1^d ") + name
                  + " c=" + std::to_string(c).substr(0, 3);
              std::cout << std::left << std::setw(36) << what
                        << " max|sum phi - 1| = " << std::scientific
                        << std::setprecision(2) << e0
                        << "  max|sum phi (x_J - x)| = " << e1 << std::endl;
              ifem_tests::check_close(what + " sum phi", e0, 0., 1e-12);
              ifem_tests::check_close(what + " sum phi x_J", e1, 0., 1e-12);
            }
        }

    // A randomly distorted mesh (non-affine cells, boundary kept): the
    // reproduction holds whatever the cell shapes, and the fe gradient
    // (through the Jacobian of the Q1 map at the point) is exact for a
    // linear field.
    {
      Fluid<dim> fluid(MeshKind::uniform, level);
      GridTools::distort_random(0.25, fluid.tria, true, 7);
      fluid.reset_dofs();
      Tensor<2, dim> A;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          A[i][j] = 1. + i - 2. * j;
      const auto v = fluid.field([&](const Point<dim> &x) { return A * x; });
      for (const std::string name : {"rkpm", "fe"})
        {
          ifem::coupling::Transfer<dim> transfer(name);
          transfer.reinit(fluid.dof_handler, fluid.constraints, points);
          const auto [e0, e1] = reproduction_error(transfer);
          std::vector<Tensor<2, dim>> g;
          transfer.interpolate_gradient(v, g);
          double eg = 0;
          for (const auto &gi : g)
            eg = std::max(eg, (gi - A).norm());
          const std::string what = std::to_string(dim) + "d distorted " + name;
          std::cout << std::left << std::setw(36) << what
                    << " max|sum phi - 1| = " << std::scientific
                    << std::setprecision(2) << e0
                    << "  max|sum phi (x_J - x)| = " << e1
                    << "  gradient error = " << eg << std::endl;
          ifem_tests::check_close(what + " sum phi", e0, 0., 1e-12);
          ifem_tests::check_close(what + " sum phi x_J", e1, 0., 1e-12);
          ifem_tests::check_close(what + " gradient", eg, 0., 1e-11);
        }
    }

    // Peskin: exact on a uniform mesh for points 2h away from the boundary
    // (the kernel's moment conditions), not next to the boundary.
    Fluid<dim>              fluid(MeshKind::uniform, level);
    const double            h = 1. / (1 << level);
    std::vector<Point<dim>> inner, outer;
    for (const auto &p : points)
      {
        bool is_inner = true;
        for (unsigned int d = 0; d < dim; ++d)
          is_inner = is_inner && p[d] > 2 * h && p[d] < 1 - 2 * h;
        (is_inner ? inner : outer).push_back(p);
      }
    ifem::coupling::Transfer<dim> transfer("peskin4");
    transfer.reinit(fluid.dof_handler, fluid.constraints, inner);
    auto [e0, e1] = reproduction_error(transfer);
    std::cout << dim
              << "d uniform peskin4, interior:      max|sum phi - 1| = " << e0
              << "  max|sum phi (x_J - x)| = " << e1 << std::endl;
    ifem_tests::check_close("peskin4 interior sum phi", e0, 0., 1e-12);
    ifem_tests::check_close("peskin4 interior sum phi x_J", e1, 0., 1e-12);
    transfer.reinit(fluid.dof_handler, fluid.constraints, outer);
    std::tie(e0, e1) = reproduction_error(transfer);
    std::cout << dim
              << "d uniform peskin4, near boundary: max|sum phi - 1| = " << e0
              << "  max|sum phi (x_J - x)| = " << e1 << std::endl;
    ifem_tests::check("peskin4 does not reproduce 1 at the boundary",
                      e0 > 1e-2);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  run<2>(4, 300);
  run<3>(3, 100);
  return ifem_tests::exit_code();
}
