// The monitors on the curved boundary of the DFG channel
// (GridGenerator::channel_with_cylinder: cylinder of radius r = 0.05 at
// (0.2, 0.2), boundary id 2) with the mapping the driver passes.
// Field u = 0, p = G (L - x). The surface force on the cylinder is
// F = -oint sigma n_fluid ds = oint p_h n_fluid ds over the discrete boundary.
// The test computes this independently from the mesh: on each boundary face
// the mapping's curve through the two vertices and (MappingQ(2)) the
// manifold midpoint on the circle, or (MappingQ(1)) the straight segment;
// p_h is linear in the face's reference coordinate between the exact vertex
// values. Both mappings must match it to round-off, so the monitors use the
// mapping they are given. Against G pi r^2 (the continuous value) the error
// is of order 2 for both: the Q1 p_h along a curved face is not linear in x.
// lift = 0 (symmetric mesh). dp at the DFG points (0.15, 0.2), (0.25, 0.2)
// on the cylinder (mesh vertices, p_h = p): 0.1 G exactly, so the points on
// the curved boundary are found.
#include <ifem/base/statistics.h>
#include <ifem/fluid/monitors.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool    root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::ostream  null_stream(nullptr);
  std::ostream &out = root ? std::cout : null_stream;
  out << std::setprecision(10);

  const double   L = 2.2, G = 0.8, r = 0.05, rho = 1, mu = 1e-3;
  const Point<2> center(0.2, 0.2);
  const auto     monitors = ifem_tests::make_monitors<2>(
    {{"Force boundary ids", "2"},
         {"Force method", "surface"},
         {"Reference velocity", "0.2"},
         {"Reference length", "0.1"},
         {"Pressure difference points", "0.15,0.2 ; 0.25,0.2"}});

  const FunctionFromFunctionObjects<2> field(
    {[](const Point<2> &) { return 0.; },
     [](const Point<2> &) { return 0.; },
     [&](const Point<2> &x) { return G * (L - x[0]); }});
  ifem::Statistics stats(MPI_COMM_WORLD, "statistics.csv");

  const double exact = G * numbers::PI * r * r;
  out << "surface drag on the cylinder, exact G pi r^2 = " << exact << "\n";
  for (const unsigned int degree : {1u, 2u})
    {
      out << "MappingQ(" << degree << ")\n"
          << "faces  drag  rel_error  order\n";
      double last_error = 0;
      for (unsigned int n = 0; n <= 3; ++n)
        {
          parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
          GridGenerator::channel_with_cylinder(tria, 0.03, 2, 2., true);
          tria.refine_global(n);
          const FESystem<2> fe(FE_Q<2>(1), 2, FE_Q<2>(1), 1);
          DoFHandler<2>     dof_handler(tria);
          dof_handler.distribute_dofs(fe);
          const MappingQ<2> mapping(degree);
          const auto        solution
            = ifem_tests::interpolate_ghosted(mapping, dof_handler, field);

          // oint p_h n ds over the mapped boundary, by hand
          Tensor<1, 2> expected;
          unsigned int n_faces = 0;
          const auto   p = [&](const Point<2> &x) { return G * (L - x[0]); };
          for (const auto &cell : tria.active_cell_iterators())
            if (cell->is_locally_owned())
              for (const auto &face : cell->face_iterators())
                if (face->at_boundary() && face->boundary_id() == 2)
                  {
                    const Point<2>     v0 = face->vertex(0);
                    const Point<2>     v1 = face->vertex(1);
                    const Tensor<1, 2> s  = (v0 - center) + (v1 - center);
                    const Point<2>     m  = degree == 1
                                              ? Point<2>((v0 + v1) / 2.)
                                              : Point<2>(center + r * s / s.norm());
                    const QGauss<1>    gauss(3);
                    for (unsigned int q = 0; q < gauss.size(); ++q)
                      {
                        const double       xi = gauss.point(q)[0];
                        const Point<2>     x(Tensor<1, 2>(
                          v0 * (1 - xi) * (1 - 2 * xi) + m * 4 * xi * (1 - xi)
                          + v1 * xi * (2 * xi - 1)));
                        const Tensor<1, 2> t = v0 * (4 * xi - 3)
                                               + m * (4 - 8 * xi)
                                               + v1 * (4 * xi - 1);
                        Tensor<1, 2> n_ds;
                        n_ds[0] = t[1];
                        n_ds[1] = -t[0];
                        if (n_ds * (center - x) < 0)
                          n_ds = -n_ds; // into the cylinder
                        const double p_h = p(v0) * (1 - xi) + p(v1) * xi;
                        expected += p_h * n_ds * gauss.weight(q);
                      }
                    ++n_faces;
                  }
          expected = Utilities::MPI::sum(expected, MPI_COMM_WORLD);
          n_faces  = Utilities::MPI::sum(n_faces, MPI_COMM_WORLD);

          monitors
            .evaluate(mapping, dof_handler, solution, nullptr, rho, mu, stats);
          stats.end_row();
          const double      drag = stats.last_value("drag");
          const std::string at = " (MappingQ(" + std::to_string(degree) + "), "
                                 + std::to_string(n_faces) + " faces)";
          ifem_tests::check_close("lift" + at,
                                  stats.last_value("lift"),
                                  0.,
                                  1e-12);
          ifem_tests::check_close("dp" + at,
                                  stats.last_value("dp"),
                                  0.1 * G,
                                  1e-12);
          ifem_tests::check_close("drag = oint p_h n_x" + at,
                                  drag,
                                  expected[0],
                                  1e-12 * exact);
          ifem_tests::check_close("oint p_h n_y = 0" + at,
                                  expected[1],
                                  0.,
                                  1e-12);
          const double error = std::abs(drag - exact) / exact;
          out << n_faces << "  " << drag << "  " << error;
          if (n > 0)
            {
              const double order = std::log2(last_error / error);
              out << "  " << order;
              ifem_tests::check_close("order" + at, order, 2., 0.05);
            }
          out << "\n";
          last_error = error;
        }
    }
  return ifem_tests::exit_code();
}
