// The coaxial capacitor: the annulus R1 = 0.5 < r < R2 = 2 (2d), the inner
// circle at V = 1, the outer at 0, sigma = 1, DC:
//   phi = V ln(R2/r) / ln(R2/R1),  E = V / (r ln(R2/R1)) e_r,
//   d|E|^2/dr = -2 V^2 / (r^3 ln^2(R2/R1)).
// Mesh: GridGenerator::hyper_shell with 12 coarse cells (its
// SphericalManifold) on a MappingQ(2), two cases of 49920 DoFs each:
// Q1 with 6 global refinements (64 x 768 cells) and Q2 with 5.
// Asserts at 7 radii x 7 angles, through ElectricField::evaluate at the
// points: |E*| (the recovered field) to 0.5 %, its direction radial to
// 1e-3, phi to 2e-4 V (Q1) and 2e-5 V (Q2), d|E_rms|^2/dr to 2 % (Q1) and
// 0.5 % (Q2); at every cell's midpoint, the discrete -grad phi to 0.5 %;
// and that the cell evaluation equals the point evaluation at the same
// points. Prints the radial profiles; 1 and 2 ranks compare them with the
// same stored output.
#include <ifem/physics/electric_field.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/mapping_q.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::physics;

const double R1 = 0.5, R2 = 2., V = 1.;
const double L = std::log(R2 / R1);

double
exact_E(const double r)
{
  return V / (r * L);
}

void
run(const unsigned int  refinements,
    const unsigned int  degree,
    const double        phi_tolerance,
    const double        gradient_tolerance,
    ConditionalOStream &out)
{
  const auto        tria = physics_tests::make_mesh<2>("hyper_shell",
                                                "0, 0 : 0.5 : 2 : 12 : true",
                                                refinements);
  const MappingQ<2> mapping(2);
  const auto        params = physics_tests::field_parameters(
    "set Mode = dc\nset Conductivity = 1\nset Electrodes = 0 : 1, 1 : 0\n"
           "set Tolerance = 1e-12\nset Polynomial degree = "
    + std::to_string(degree));
  ElectricField<2> field(*tria, mapping, params);
  field.solve();
  out << "hyper_shell R1 = 0.5, R2 = 2, 12 coarse cells, " << refinements
      << " refinements, Q" << degree << ": " << tria->n_global_active_cells()
      << " cells, " << field.n_dofs() << " DoFs, MappingQ(2)\n";

  const std::vector<double> radii = {0.6, 0.8, 1., 1.25, 1.5, 1.75, 1.9};
  std::vector<Point<2>>     points;
  for (const double r : radii)
    for (unsigned int k = 0; k < 7; ++k)
      {
        const double a = 0.1 + 2. * M_PI * k / 7.;
        points.emplace_back(r * std::cos(a), r * std::sin(a));
      }
  const auto values = field.evaluate(points);

  double max_E = 0., max_dir = 0., max_phi = 0., max_grad = 0.;
  out << std::setw(6) << "r" << std::setw(16) << "|E*|" << std::setw(16)
      << "exact" << std::setw(16) << "d|E|^2/dr" << std::setw(16) << "exact"
      << "\n";
  for (unsigned int i = 0; i < points.size(); ++i)
    {
      const double        r         = points[i].norm();
      const Tensor<1, 2>  e_r       = points[i] / r;
      const Tensor<1, 2> &E         = values[i].E_star_re;
      const double        dE2       = values[i].grad_E2_rms * e_r;
      const double        dE2_exact = -2. * V * V / (r * r * r * L * L);
      max_E    = std::max(max_E, std::abs(E.norm() / exact_E(r) - 1.));
      max_dir  = std::max(max_dir, std::abs(E * e_r / E.norm() - 1.));
      max_phi  = std::max(max_phi,
                         std::abs(values[i].phi_re - V * std::log(R2 / r) / L));
      max_grad = std::max(max_grad, std::abs(dE2 / dE2_exact - 1.));
      ifem_tests::check("E2_rms = |E*|^2",
                        std::abs(values[i].E2_rms - E.norm_square())
                          <= 1e-12 * E.norm_square());
      if (i % 7 == 0)
        out << std::fixed << std::setprecision(2) << std::setw(6) << r
            << std::scientific << std::setprecision(8) << std::setw(16)
            << E.norm() << std::setw(16) << exact_E(r) << std::setw(16) << dE2
            << std::setw(16) << dE2_exact << "\n";
    }
  ifem_tests::check_close("max relative error of |E*|", max_E, 0., 5e-3);
  ifem_tests::check_close("max 1 - cos(E*, e_r)", max_dir, 0., 1e-3);
  ifem_tests::check_close("max error of phi", max_phi, 0., phi_tolerance);
  ifem_tests::check_close("max relative error of d|E|^2/dr",
                          max_grad,
                          0.,
                          gradient_tolerance);

  // The discrete -grad phi at the cells' midpoints, and the cell
  // evaluation against the point evaluation at the same points.
  const QMidpoint<2>         midpoint;
  const QGauss<2>            gauss(2);
  double                     max_mid = 0., max_diff = 0.;
  std::vector<Point<2>>      cell_points;
  std::vector<FieldValue<2>> cell_values;
  for (const auto &cell : tria->active_cell_iterators())
    if (cell->is_locally_owned())
      {
        const Point<2> x
          = mapping.transform_unit_to_real_cell(cell, midpoint.point(0));
        const auto v = field.evaluate(cell, midpoint);
        max_mid      = std::max(max_mid,
                           std::abs(v[0].E_re.norm() / exact_E(x.norm()) - 1.));
        if (cell->active_cell_index() % 50 == 0)
          {
            const auto g = field.evaluate(cell, gauss);
            for (unsigned int q = 0; q < gauss.size(); ++q)
              {
                cell_points.push_back(
                  mapping.transform_unit_to_real_cell(cell, gauss.point(q)));
                cell_values.push_back(g[q]);
              }
          }
      }
  const auto at_points = field.evaluate(cell_points);
  for (unsigned int i = 0; i < cell_points.size(); ++i)
    max_diff = std::max(
      {max_diff,
       (at_points[i].E_re - cell_values[i].E_re).norm(),
       (at_points[i].E_star_re - cell_values[i].E_star_re).norm(),
       std::abs(at_points[i].phi_re - cell_values[i].phi_re),
       (at_points[i].grad_E2_rms - cell_values[i].grad_E2_rms).norm()});
  max_mid  = Utilities::MPI::max(max_mid, MPI_COMM_WORLD);
  max_diff = Utilities::MPI::max(max_diff, MPI_COMM_WORLD);
  ifem_tests::check_close("max relative error of |-grad phi| at midpoints",
                          max_mid,
                          0.,
                          5e-3);
  ifem_tests::check_close("cell evaluation - point evaluation",
                          max_diff,
                          0.,
                          1e-10);

  const std::string pvtu
    = field.write_output(".", "capacitor_q" + std::to_string(degree));
  if (physics_tests::is_root())
    ifem_tests::check("wrote " + pvtu, std::ifstream(pvtu).good());

  out << std::scientific << std::setprecision(3) << "max error: phi " << max_phi
      << " V, relative: |E*| " << max_E << ", d|E|^2/dr " << max_grad
      << ", |-grad phi| at midpoints " << max_mid << "\n";
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ConditionalOStream               out(std::cout, physics_tests::is_root());
  try
    {
      // test_physics_potential_capacitor LEVEL DEGREE runs one other
      // mesh, for a convergence study.
      if (argc > 2)
        run(std::stoi(argv[1]), std::stoi(argv[2]), 1e-4, 2e-2, out);
      else
        {
          run(6, 1, 2e-4, 2e-2, out);
          run(5, 2, 2e-5, 5e-3, out);
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "exception: " << e.what() << std::endl;
      return 1;
    }
  return ifem_tests::exit_code();
}
