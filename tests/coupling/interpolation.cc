// Interpolation: a linear velocity field (and its constant gradient) is
// interpolated exactly by rkpm and fe on uniform, graded and adaptively
// refined meshes, 2d and 3d; a smooth field converges at order 2 (values)
// and 1 (gradients, FE evaluation in the holding cell) under refinement,
// asserted from the error table.
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace coupling_tests;

namespace
{
  template <int dim>
  Tensor<2, dim>
  linear_matrix()
  {
    Tensor<2, dim> A;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        A[i][j] = 0.3 + i - 0.7 * j + (i == j ? 1. : 0.);
    return A;
  }

  template <int dim>
  Tensor<1, dim>
  smooth(const Point<dim> &x)
  {
    Tensor<1, dim> v;
    for (unsigned int c = 0; c < dim; ++c)
      {
        v[c] = std::sin(numbers::PI * x[0] + c) * std::cos(2 * x[1] - 0.5 * c);
        if (dim == 3)
          v[c] *= std::exp(0.5 * x[dim - 1]);
      }
    return v;
  }

  template <int dim>
  Tensor<2, dim>
  smooth_gradient(const Point<dim> &x)
  {
    // central differences of an analytic function: error 1e-10, far below
    // the FE error on these meshes
    Tensor<2, dim> g;
    const double   eps = 1e-5;
    for (unsigned int j = 0; j < dim; ++j)
      {
        Point<dim> p = x, m = x;
        p[j] += eps;
        m[j] -= eps;
        const Tensor<1, dim> d = (smooth(p) - smooth(m)) / (2 * eps);
        for (unsigned int i = 0; i < dim; ++i)
          g[i][j] = d[i];
      }
    return g;
  }

  template <int dim>
  void
  linear_exact(const MeshKind kind, const unsigned int level)
  {
    Fluid<dim>           fluid(kind, level);
    const Tensor<2, dim> A = linear_matrix<dim>();
    Tensor<1, dim>       b;
    for (unsigned int d = 0; d < dim; ++d)
      b[d] = 0.1 * (d + 1);
    const auto v = fluid.field([&](const Point<dim> &x) { return A * x + b; });
    const auto points = random_points<dim>(200, true, 7);
    for (const std::string kernel : {"rkpm", "fe"})
      {
        ifem::coupling::Transfer<dim> transfer(kernel);
        transfer.reinit(fluid.dof_handler, fluid.constraints, points);
        std::vector<Tensor<1, dim>> values;
        std::vector<Tensor<2, dim>> gradients;
        transfer.interpolate(v, values);
        transfer.interpolate_gradient(v, gradients);
        double ev = 0, eg = 0;
        for (unsigned int i = 0; i < points.size(); ++i)
          {
            ev = std::max(ev, (values[i] - (A * points[i] + b)).norm());
            eg = std::max(eg, (gradients[i] - A).norm());
          }
        const std::string what = std::to_string(dim) + "d " + mesh_name(kind)
                                 + " " + kernel + " linear field";
        std::cout << std::left << std::setw(32) << what
                  << " max value error = " << std::scientific
                  << std::setprecision(2) << ev
                  << "  max gradient error = " << eg << std::endl;
        ifem_tests::check_close(what + " values", ev, 0., 1e-12);
        // gradients carry a 1/h: round-off 1e-16 / h
        ifem_tests::check_close(what + " gradients", eg, 0., 1e-11);
      }
  }

  template <int dim>
  void
  convergence(const MeshKind     kind,
              const unsigned int min_level,
              const unsigned int max_level)
  {
    const auto points = random_points<dim>(300, true, 11);
    for (const std::string kernel : {"rkpm", "fe"})
      {
        std::cout << dim << "d " << mesh_name(kind) << " " << kernel
                  << ", smooth field:\n  level   value error  order   "
                     "gradient error  order\n";
        double last_ev = 0, last_eg = 0, order_v = 0, order_g = 0;
        for (unsigned int level = min_level; level <= max_level; ++level)
          {
            Fluid<dim>                    fluid(kind, level);
            const auto                    v = fluid.field(&smooth<dim>);
            ifem::coupling::Transfer<dim> transfer(kernel);
            transfer.reinit(fluid.dof_handler, fluid.constraints, points);
            std::vector<Tensor<1, dim>> values;
            std::vector<Tensor<2, dim>> gradients;
            transfer.interpolate(v, values);
            transfer.interpolate_gradient(v, gradients);
            double ev = 0, eg = 0;
            for (unsigned int i = 0; i < points.size(); ++i)
              {
                ev = std::max(ev, (values[i] - smooth(points[i])).norm());
                eg = std::max(
                  eg,
                  (gradients[i] - smooth_gradient(points[i])).norm());
              }
            if (level > min_level)
              {
                order_v = std::log2(last_ev / ev);
                order_g = std::log2(last_eg / eg);
              }
            std::cout << "  " << std::setw(5) << level << "   "
                      << std::scientific << std::setprecision(3) << ev << "  "
                      << std::fixed << std::setprecision(2)
                      << (level > min_level ? order_v : 0.) << "   "
                      << std::scientific << std::setprecision(3) << eg
                      << "     " << std::fixed << std::setprecision(2)
                      << (level > min_level ? order_g : 0.) << "\n";
            last_ev = ev;
            last_eg = eg;
          }
        const std::string what
          = std::to_string(dim) + "d " + mesh_name(kind) + " " + kernel;
        ifem_tests::check(what + " value order " + std::to_string(order_v)
                            + " >= 1.8",
                          order_v >= 1.8 && order_v < 2.5);
        ifem_tests::check(what + " gradient order " + std::to_string(order_g)
                            + " >= 0.9",
                          order_g >= 0.9 && order_g < 1.5);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const MeshKind kind : all_meshes)
    linear_exact<2>(kind, 4);
  for (const MeshKind kind : all_meshes)
    linear_exact<3>(kind, 3);
  for (const MeshKind kind : all_meshes)
    convergence<2>(kind, 3, 7);
  for (const MeshKind kind : all_meshes)
    convergence<3>(kind, 3, 5);
  return ifem_tests::exit_code();
}
