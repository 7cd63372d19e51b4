// The three kernels side by side on one smooth field, 2d and 3d. Expected:
// - points 2h away from the walls of a uniform mesh: every kernel
//   reproduces linear fields there, so all converge at order 2; fe has the
//   smallest error (the narrowest support);
// - all points (walls included) on a graded and an adaptively refined
//   mesh: fe and rkpm still
//   converge at order 2 with fe < rkpm, while peskin4, which does not
//   reproduce constants next to a wall or where h varies, has an O(1)
//   error that does not converge, so fe < rkpm < peskin4.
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
      v[c] = 1. + std::sin(2 * x[0] + c) * std::cos(1.5 * x[1])
             + (dim == 3 ? 0.5 * x[dim - 1] * x[dim - 1] : 0.);
    return v;
  }

  template <int dim>
  void
  run(const MeshKind kind, const bool interior, const unsigned int level)
  {
    auto                    all = random_points<dim>(400, !interior, 13);
    std::vector<Point<dim>> points;
    for (const auto &p : all)
      {
        bool keep = true;
        for (unsigned int d = 0; d < dim; ++d)
          keep = keep && (!interior || (p[d] > 0.25 && p[d] < 0.75));
        if (keep)
          points.push_back(p);
      }
    const std::vector<std::string> kernels = {"fe", "rkpm", "peskin4"};
    std::map<std::string, std::array<double, 2>> errors;
    for (unsigned int l = 0; l < 2; ++l)
      {
        Fluid<dim> fluid(kind, level + l);
        const auto v = fluid.field(&field<dim>);
        for (const auto &k : kernels)
          {
            ifem::coupling::Transfer<dim> transfer(k);
            transfer.reinit(fluid.dof_handler, fluid.constraints, points);
            std::vector<Tensor<1, dim>> values;
            transfer.interpolate(v, values);
            double e = 0;
            for (unsigned int i = 0; i < points.size(); ++i)
              e = std::max(e, (values[i] - field(points[i])).norm());
            errors[k][l] = e;
          }
      }
    const std::string what = std::to_string(dim) + "d " + mesh_name(kind)
                             + (interior ? " interior" : " all points");
    std::cout << what << " (" << points.size()
              << " points), max error at levels " << level << ", " << level + 1
              << ", order:\n";
    std::map<std::string, double> order;
    for (const auto &k : kernels)
      {
        order[k] = std::log2(errors[k][0] / errors[k][1]);
        std::cout << "  " << std::left << std::setw(8) << k << std::scientific
                  << std::setprecision(3) << errors[k][0] << "  "
                  << errors[k][1] << "  " << std::fixed << std::setprecision(2)
                  << order[k] << "\n";
      }
    ifem_tests::check(what + ": fe < rkpm",
                      errors["fe"][1] < errors["rkpm"][1]);
    ifem_tests::check(what + ": fe, rkpm order 2",
                      order["fe"] > 1.8 && order["rkpm"] > 1.8);
    if (interior)
      ifem_tests::check(what + ": peskin4 order 2", order["peskin4"] > 1.8);
    else
      {
        ifem_tests::check(what + ": rkpm < peskin4",
                          errors["rkpm"][1] < errors["peskin4"][1]);
        ifem_tests::check(what + ": peskin4 does not converge",
                          order["peskin4"] < 0.5);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  run<2>(MeshKind::uniform, true, 5);
  run<2>(MeshKind::graded, false, 5);
  run<2>(MeshKind::adaptive, false, 5);
  run<3>(MeshKind::uniform, true, 4);
  run<3>(MeshKind::graded, false, 4);
  run<3>(MeshKind::adaptive, false, 4);
  return ifem_tests::exit_code();
}
