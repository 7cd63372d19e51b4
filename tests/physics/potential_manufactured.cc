// The DC potential against a manufactured solution, Q1, sigma = 2.5, on
// four uniform refinements of [0, 1]^d (2d: 3 x 2 coarse cells, 3d: 2^3):
//   2d: phi = 1 + cos(pi x) sin(pi y / 2),
//   3d: phi = 1 + cos(pi x) cos(pi y) sin(pi z / 2),
// with the source f = -sigma Lap phi. Mixed conditions: the faces normal to
// x (and y) are insulating (d phi / dn = 0 there), the face z = 0 (y = 0 in
// 2d) is the electrode at 1 V, the opposite face has phi's values.
// Asserts the observed L2 order 2 and H1 order 1 of each refinement step,
// and that the recovered field |E*| converges at least at order 1.8 in L2.
#include <ifem/physics/electric_field.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/mapping_q.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::physics;

const double sigma = 2.5;

template <int dim>
class Exact : public Function<dim>
{
public:
  // The part that varies, without the constant 1.
  static double
  shape(const Point<dim> &p)
  {
    double v = std::sin(M_PI * p[dim - 1] / 2.);
    for (unsigned int d = 0; d + 1 < dim; ++d)
      v *= std::cos(M_PI * p[d]);
    return v;
  }

  double
  value(const Point<dim> &p, const unsigned int = 0) const override
  {
    return 1. + shape(p);
  }

  Tensor<1, dim>
  gradient(const Point<dim> &p, const unsigned int = 0) const override
  {
    Tensor<1, dim> g;
    for (unsigned int k = 0; k < dim; ++k)
      {
        double v = 1.;
        for (unsigned int d = 0; d + 1 < dim; ++d)
          v *= d == k ? -M_PI * std::sin(M_PI * p[d]) : std::cos(M_PI * p[d]);
        v *= k == dim - 1 ? M_PI / 2. * std::cos(M_PI * p[dim - 1] / 2.)
                          : std::sin(M_PI * p[dim - 1] / 2.);
        g[k] = v;
      }
    return g;
  }
};

// -sigma Lap phi = sigma pi^2 ((dim - 1) + 1/4) (phi - 1)
template <int dim>
class Source : public Function<dim>
{
public:
  double
  value(const Point<dim> &p, const unsigned int = 0) const override
  {
    return sigma * M_PI * M_PI * ((dim - 1) + 0.25) * Exact<dim>::shape(p);
  }
};

// -E_exact = grad phi as a dim-component function for integrate_difference
template <int dim>
class ExactField : public Function<dim>
{
public:
  ExactField()
      : Function<dim>(dim)
  {}

  void
  vector_value(const Point<dim> &p, Vector<double> &v) const override
  {
    const auto g = Exact<dim>().gradient(p);
    for (unsigned int d = 0; d < dim; ++d)
      v[d] = -g[d];
  }
};

template <int dim>
void
run(const std::string  &arguments,
    const unsigned int  first_level,
    const unsigned int  n_levels,
    ConditionalOStream &out)
{
  out << dim << "d, sigma = " << sigma << ", Q1, mixed boundary conditions\n"
      << std::setw(6) << "level" << std::setw(10) << "dofs" << std::setw(14)
      << "L2(phi)" << std::setw(7) << "order" << std::setw(14) << "H1(phi)"
      << std::setw(7) << "order" << std::setw(14) << "L2(E*)" << std::setw(7)
      << "order\n";
  const types::boundary_id electrode = 2 * (dim - 1), top = electrode + 1;
  const auto               params = physics_tests::field_parameters(
    "set Mode = dc\nset Conductivity = " + std::to_string(sigma)
    + "\nset Electrodes = " + std::to_string(electrode)
    + " : 1\nset Tolerance = 1e-12");

  double l2_old = 0., h1_old = 0., e_old = 0.;
  for (unsigned int level = first_level; level < first_level + n_levels;
       ++level)
    {
      const auto tria
        = physics_tests::make_mesh<dim>("subdivided_hyper_rectangle",
                                        arguments,
                                        level);
      const MappingQ<dim> mapping(1);
      ElectricField<dim>  field(*tria, mapping, params);
      field.set_source(std::make_shared<Source<dim>>());
      field.set_boundary_potential(top, std::make_shared<Exact<dim>>());
      field.solve();

      const QGauss<dim> quadrature(3);
      Vector<float>     cell_errors(tria->n_active_cells());
      VectorTools::integrate_difference(mapping,
                                        field.get_dof_handler(),
                                        field.get_potential(),
                                        Exact<dim>(),
                                        cell_errors,
                                        quadrature,
                                        VectorTools::L2_norm);
      const double l2 = VectorTools::compute_global_error(*tria,
                                                          cell_errors,
                                                          VectorTools::L2_norm);
      VectorTools::integrate_difference(mapping,
                                        field.get_dof_handler(),
                                        field.get_potential(),
                                        Exact<dim>(),
                                        cell_errors,
                                        quadrature,
                                        VectorTools::H1_seminorm);
      const double h1
        = VectorTools::compute_global_error(*tria,
                                            cell_errors,
                                            VectorTools::H1_seminorm);

      // The recovered field at the cells' quadrature points.
      double                e2 = 0.;
      const ExactField<dim> exact_field;
      FEValues<dim>         fe_values(mapping,
                              field.get_dof_handler().get_fe(),
                              quadrature,
                              update_quadrature_points | update_JxW_values);
      Vector<double>        E_exact(dim);
      for (const auto &cell : tria->active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            const auto values = field.evaluate(cell, quadrature);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                exact_field.vector_value(fe_values.quadrature_point(q),
                                         E_exact);
                // E2_rms = |E*|^2: the recovered field through its norm.
                const double Es = std::sqrt(values[q].E2_rms);
                e2 += std::pow(Es - E_exact.l2_norm(), 2) * fe_values.JxW(q);
              }
          }
      const double e = std::sqrt(Utilities::MPI::sum(e2, MPI_COMM_WORLD));

      out << std::setw(6) << level << std::setw(10) << field.n_dofs()
          << std::scientific << std::setprecision(4) << std::setw(14) << l2;
      if (level > first_level)
        {
          const double o_l2 = std::log2(l2_old / l2),
                       o_h1 = std::log2(h1_old / h1),
                       o_e  = std::log2(e_old / e);
          out << std::fixed << std::setprecision(2) << std::setw(7) << o_l2
              << std::scientific << std::setprecision(4) << std::setw(14) << h1
              << std::fixed << std::setprecision(2) << std::setw(7) << o_h1
              << std::scientific << std::setprecision(4) << std::setw(14) << e
              << std::fixed << std::setprecision(2) << std::setw(7) << o_e
              << "\n";
          const std::string at
            = std::to_string(dim) + "d level " + std::to_string(level);
          ifem_tests::check_close(at + ": L2 order", o_l2, 2., 0.1);
          ifem_tests::check_close(at + ": H1 order", o_h1, 1., 0.1);
          ifem_tests::check(at + ": L2 order of |E*| >= 1.8", o_e >= 1.8);
        }
      else
        out << std::setw(7) << "" << std::scientific << std::setprecision(4)
            << std::setw(14) << h1 << std::setw(7) << "" << std::setw(14) << e
            << "\n";
      l2_old = l2;
      h1_old = h1;
      e_old  = e;
    }
  out << std::defaultfloat;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ConditionalOStream               out(std::cout, physics_tests::is_root());
  try
    {
      run<2>("3, 2 : 0, 0 : 1, 1 : true", 3, 4, out);
      run<3>("2, 2, 2 : 0, 0, 0 : 1, 1, 1 : true", 1, 4, out);
    }
  catch (const std::exception &e)
    {
      std::cerr << "exception: " << e.what() << std::endl;
      return 1;
    }
  return ifem_tests::exit_code();
}
