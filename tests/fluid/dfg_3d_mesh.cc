// The DFG 3D channel of `Grid generator = dfg_3d_channel`: bounding box
// [0, 2.5] x [0, 0.41]^2, the volume 2.5 H^2 - pi R^2 H and the areas of the
// boundary ids (inflow H^2, outflow H^2, cylinder 2 pi R H, walls) against
// the exact values with a Q2 mapping after refinement (the cylinder and the
// transfinite manifold must follow the circle, so the error falls with h),
// also with one more level in the box of the 3D-1Z box run (hanging nodes
// in 3d next to the curved cylinder: the refined faces must lie on it).
#include <ifem/base/mesh.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dealii;

int
main()
{
  const double H = 0.41, R = 0.05, L = 2.5;
  const double exact_volume = L * H * H - M_PI * R * R * H;
  const double exact_area[4]
    = {H * H, H * H, 2 * M_PI * R * H, 2 * L * H + 2 * (L * H - M_PI * R * R)};
  double last_error = 1;
  // level 2 = level 1 plus the box of the 3D-1Z box run around the
  // cylinder and the near wake (hanging nodes on the curved cylinder).
  for (unsigned int level = 0; level < 3; ++level)
    {
      Triangulation<3>     tria;
      ifem::MeshParameters params;
      params.grid_generator     = "dfg_3d_channel";
      params.grid_arguments     = "";
      params.global_refinements = std::min(level, 1u);
      if (level == 2)
        {
          ifem::MeshParameters::Box box;
          box.lower                     = {0.35, 0.05, 0.};
          box.upper                     = {0.9, 0.35, 0.41};
          box.levels                    = 1;
          params.local_refinement_boxes = {box};
        }
      ifem::create_mesh(tria, params);
      const auto box = GridTools::compute_bounding_box(tria);
      if (level == 0)
        {
          ifem_tests::check_close("x min", box.lower_bound(0), 0., 1e-12);
          ifem_tests::check_close("x max", box.upper_bound(0), L, 1e-12);
          ifem_tests::check_close("y max", box.upper_bound(1), H, 1e-12);
          ifem_tests::check_close("z max", box.upper_bound(2), H, 1e-12);
        }
      const MappingQ<3> mapping(2);
      const QGauss<3>   quadrature(3);
      const QGauss<2>   face_quadrature(3);
      FE_Nothing<3>     fe;
      FEValues<3>       fe_values(mapping, fe, quadrature, update_JxW_values);
      FEFaceValues<3>   fe_face_values(mapping,
                                     fe,
                                     face_quadrature,
                                     update_JxW_values);
      double            volume = 0, area[4] = {0, 0, 0, 0};
      for (const auto &cell : tria.active_cell_iterators())
        {
          fe_values.reinit(cell);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            volume += fe_values.JxW(q);
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              {
                ifem_tests::check("boundary id <= 3", face->boundary_id() <= 3);
                fe_face_values.reinit(cell, face);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  area[face->boundary_id() % 4] += fe_face_values.JxW(q);
              }
        }
      double error = std::abs(volume / exact_volume - 1);
      for (unsigned int b = 0; b < 4; ++b)
        error = std::max(error, std::abs(area[b] / exact_area[b] - 1));
      std::cout << "level " << level << ": " << tria.n_active_cells()
                << " cells, max relative error of volume and areas "
                << (error < 1e-3 ? (error < 1e-4 ? "< 1e-4" : "< 1e-3")
                                 : "LARGE")
                << std::endl;
      std::cerr << "volume " << volume << " (" << exact_volume << "), areas "
                << area[0] << " " << area[1] << " " << area[2] << " " << area[3]
                << ", error " << error << std::endl;
      ifem_tests::check("volume and areas within 1e-3 (level 0), 1e-4",
                        error < (level == 0 ? 1e-3 : 1e-4));
      if (level > 0)
        ifem_tests::check("the error falls with refinement",
                          error < last_error);
      last_error = error;
    }
  return ifem_tests::exit_code();
}
