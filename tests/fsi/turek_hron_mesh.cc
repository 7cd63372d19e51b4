// Mesh/Grid generator = turek_hron_channel (ifem::turek_hron_channel): the
// Turek-Hron channel [0, 2.5] x [0, 0.41] around a cylinder of diameter 0.1
// at (0.2, 0.2). Against the exact geometry, after 2 refinements with a
// Q2 mapping: area 2.5 * 0.41 - pi 0.05^2, the length of each boundary id
// (0 inflow 0.41, 1 outflow 0.41, 2 cylinder 0.1 pi, 3 walls 2 * 2.5), a
// conforming mesh (no hanging nodes: every interior face has a neighbour
// on the same level) and the channel's x-extent.
#include <ifem/base/mesh.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <iostream>
#include <map>

#include "../tests.h"

using namespace dealii;

int
main()
{
  ifem::MeshParameters params;
  params.grid_generator     = "turek_hron_channel";
  params.grid_arguments     = "0.03 : 2 : 2.0";
  params.global_refinements = 2;
  Triangulation<2> tria;
  ifem::create_mesh(tria, params);

  const MappingQ<2>              mapping(2);
  const FE_Q<2>                  fe(1);
  const QGauss<2>                quad(4);
  const QGauss<1>                face_quad(4);
  FEValues<2>                    fv(mapping, fe, quad, update_JxW_values);
  FEFaceValues<2>                ff(mapping, fe, face_quad, update_JxW_values);
  double                         area = 0, xmax = 0;
  std::map<unsigned int, double> length;
  bool                           conforming = true;
  for (const auto &cell : tria.active_cell_iterators())
    {
      fv.reinit(cell);
      for (unsigned int q = 0; q < quad.size(); ++q)
        area += fv.JxW(q);
      for (const auto f : cell->face_indices())
        {
          for (unsigned int v = 0; v < 2; ++v)
            xmax = std::max(xmax, cell->face(f)->vertex(v)[0]);
          if (cell->face(f)->at_boundary())
            {
              ff.reinit(cell, f);
              for (unsigned int q = 0; q < face_quad.size(); ++q)
                length[cell->face(f)->boundary_id()] += ff.JxW(q);
            }
          else if (cell->face(f)->has_children()
                   || cell->neighbor(f)->level() != cell->level())
            conforming = false;
        }
    }
  const double pi = numbers::PI;
  std::cout << "turek_hron_channel, 2 refinements: " << tria.n_active_cells()
            << " cells, area " << area << ", lengths " << length[0] << " "
            << length[1] << " " << length[2] << " " << length[3] << std::endl;
  ifem_tests::check_close("area", area, 2.5 * 0.41 - pi * 0.05 * 0.05, 1e-6);
  ifem_tests::check_close("inflow length (id 0)", length[0], 0.41, 1e-12);
  ifem_tests::check_close("outflow length (id 1)", length[1], 0.41, 1e-12);
  ifem_tests::check_close("cylinder perimeter (id 2)",
                          length[2],
                          0.1 * pi,
                          1e-6);
  ifem_tests::check_close("walls (id 3)", length[3], 5.0, 1e-12);
  ifem_tests::check_close("channel length", xmax, 2.5, 1e-12);
  ifem_tests::check("conforming (no hanging nodes)", conforming);
  ifem_tests::check("only ids 0-3", length.size() == 4);
  return ifem_tests::exit_code();
}
