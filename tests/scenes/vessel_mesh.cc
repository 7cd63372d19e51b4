// Mesh/Grid generator = contraction and crescent (ifem/base/vessel.h), the
// meshes of the contraction scene (prm/rbc_contraction*.prm):
//
// 1. The contraction 60, 12 : 3 : 28, 32, 6 (um): at every refinement
//    level every vertex of a wall face (ids 2, 3) lies on y = +-w(x)/2 to
//    round-off (1e-12), the inlet (id 0) and outlet (id 1) are W = 12 long,
//    the throat's vertices are w = 3 apart, every cell has positive area,
//    and the Q1 area is the closed form W L - (W - w) (throat + taper) =
//    630 um^2 to round-off (1e-10 relative), itself checked against a Gauss
//    rule of w(x) over the pieces where it is smooth: the polygon's area is
//    the trapezoidal rule of w(x) at the vertices' x, equally spaced over
//    each taper, which is exact for the cosine blend (odd about the
//    taper's middle).
// 2. The crescent 1, 2 : 4, 1.5 : 1.1357: every boundary vertex on one of
//    the arcs r = R +- t/2 or the radial ends |theta| = theta_0 (1e-12),
//    the Q1 area converging at order 2 to 2 theta_0 R t, which equals the
//    Evans-Fung cross-section's pi R^2 (C0/2 + C1/8 + C2/16) = 13.628 um^2
//    (R = 3.91 um, to 1e-4 relative: the .prm's sickle cell has the normal
//    cell's area).
// 3. The capillary 40, 8 : 4.7 : 16, 26, 3 : 10 (3d, diameters): at every
//    level every wall vertex (id 2) lies at w(x)/2 from the axis to
//    round-off, the throat's vertices are 4.7 across, outlet area = inlet
//    area, every cell has positive volume, and the Q1 volume and inlet
//    area converge at order 2 to pi int w(x)^2/4 dx (Gauss) and pi W^2/4.
// 4. Malformed or impossible arguments and the wrong dimension are
//    refused by name.
#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>
#include <ifem/base/vessel.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <set>

#include "../tests.h"

using namespace dealii;

namespace
{
  /** The observed order of the last two levels' errors (levels + 1 apart). */
  double
  order_of(const std::vector<double> &errors)
  {
    return std::log2(errors[errors.size() - 2] / errors.back());
  }

  void
  check_contraction()
  {
    ifem::ContractionShape shape; // the defaults: 60, 12 : 3 : 28, 32, 6
    const double           exact = shape.area();
    // w(x) by Gauss on [0, 22], [22, 28], [28, 32], [32, 38], [38, 60]
    const QGauss<1> gauss(20);
    double          by_quadrature = 0;
    for (const auto &[a, b] : std::vector<std::pair<double, double>>{{0, 22},
                                                                     {22, 28},
                                                                     {28, 32},
                                                                     {32, 38},
                                                                     {38, 60}})
      for (unsigned int q = 0; q < gauss.size(); ++q)
        by_quadrature += shape.width_at(a + (b - a) * gauss.point(q)[0])
                         * (b - a) * gauss.weight(q);
    std::cout << std::setprecision(12) << "contraction: exact area " << exact
              << ", by quadrature " << by_quadrature << std::endl;
    ifem_tests::check_close("contraction area closed form", exact, 630, 1e-12);
    ifem_tests::check_close("contraction area by quadrature",
                            by_quadrature,
                            exact,
                            1e-10 * exact);

    ifem::MeshParameters params;
    params.grid_generator = "contraction";
    params.grid_arguments = "60, 12 : 3 : 28, 32, 6 : 30, 6";
    for (const unsigned int level : {0, 1, 2, 3, 4})
      {
        params.global_refinements = level;
        Triangulation<2> tria;
        ifem::create_mesh(tria, params);
        double residual = 0, min_measure = 1e300, throat = 1e300;
        std::map<types::boundary_id, double> lengths;
        for (const auto &cell : tria.active_cell_iterators())
          {
            min_measure = std::min(min_measure, cell->measure());
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary())
                {
                  lengths[face->boundary_id()] += face->measure();
                  if (face->boundary_id() >= 2)
                    for (const auto v : face->vertex_indices())
                      {
                        const Point<2> x = face->vertex(v);
                        residual
                          = std::max(residual,
                                     std::abs(std::abs(x[1])
                                              - shape.width_at(x[0]) / 2));
                        if (x[0] >= 28 && x[0] <= 32)
                          throat = std::min(throat, 2 * std::abs(x[1]));
                      }
                }
          }
        const double area = GridTools::volume(tria);
        std::cout << "contraction level " << level << ": "
                  << tria.n_active_cells() << " cells, area "
                  << std::setprecision(10) << area << " (error "
                  << std::setprecision(3) << area - exact << "), wall residual "
                  << residual << ", throat width " << throat << ", inlet "
                  << lengths[0] << ", outlet " << lengths[1] << std::endl;
        ifem_tests::check_close("contraction area", area, exact, 1e-10 * exact);
        ifem_tests::check_close("walls on the shape", residual, 0, 1e-12);
        ifem_tests::check_close("throat width", throat, 3, 1e-12);
        ifem_tests::check_close("inlet length", lengths[0], 12, 1e-12);
        ifem_tests::check_close("outlet length", lengths[1], 12, 1e-12);
        ifem_tests::check("four boundary ids", lengths.size() == 4);
        ifem_tests::check("positive cells", min_measure > 0);
      }
  }

  void
  check_crescent()
  {
    const double   R = 4, t = 1.5, theta0 = 1.1357;
    const Point<2> origin(1, 2 - R);
    const double   exact = 2 * theta0 * R * t;
    const double   evans_fung
      = 3.91 * 3.91 * numbers::PI * (0.2072 / 2 + 2.0026 / 8 - 1.1228 / 16);
    std::cout << std::setprecision(10) << "crescent: exact area " << exact
              << ", Evans-Fung cross-section " << evans_fung << std::endl;
    ifem_tests::check_close("crescent area = the normal cell's",
                            exact,
                            evans_fung,
                            1e-4 * evans_fung);

    ifem::MeshParameters params;
    params.grid_generator = "crescent";
    params.grid_arguments = "1, 2 : 4, 1.5 : 1.1357";
    std::vector<double> errors;
    for (const unsigned int level : {1, 2, 3, 4, 5})
      {
        params.global_refinements = level;
        Triangulation<2> tria;
        ifem::create_mesh(tria, params);
        double residual = 0, min_measure = 1e300;
        for (const auto &cell : tria.active_cell_iterators())
          {
            min_measure = std::min(min_measure, cell->measure());
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary())
                for (const auto v : face->vertex_indices())
                  {
                    const Tensor<1, 2> d     = face->vertex(v) - origin;
                    const double       r     = d.norm();
                    const double       theta = std::atan2(d[0], d[1]);
                    residual
                      = std::max(residual,
                                 std::min(
                                   {std::abs(r - (R - t / 2)),
                                    std::abs(r - (R + t / 2)),
                                    std::abs(std::abs(theta) - theta0) * R}));
                  }
          }
        const double area = GridTools::volume(tria);
        errors.push_back(std::abs(area - exact));
        std::cout << "crescent level " << level << ": " << tria.n_active_cells()
                  << " cells, area " << std::setprecision(10) << area
                  << " (error " << std::setprecision(3) << errors.back()
                  << "), boundary residual " << residual << std::endl;
        ifem_tests::check_close("crescent boundary on the shape",
                                residual,
                                0,
                                1e-12);
        ifem_tests::check("positive cells", min_measure > 0);
      }
    std::cout << "crescent observed order " << std::setprecision(4)
              << order_of(errors) << std::endl;
    ifem_tests::check_close("crescent order of the area",
                            order_of(errors),
                            2.,
                            0.15);
  }

  void
  check_capillary()
  {
    ifem::ContractionShape shape;
    shape.length       = 40;
    shape.width        = 8;
    shape.throat_width = 4.7;
    shape.throat_start = 16;
    shape.throat_end   = 26;
    shape.taper        = 3;
    // pi int w(x)^2 / 4 dx by Gauss over the pieces where w is smooth
    const QGauss<1> gauss(20);
    double          exact = 0;
    for (const auto &[a, b] : std::vector<std::pair<double, double>>{{0, 13},
                                                                     {13, 16},
                                                                     {16, 26},
                                                                     {26, 29},
                                                                     {29, 40}})
      for (unsigned int q = 0; q < gauss.size(); ++q)
        {
          const double w = shape.width_at(a + (b - a) * gauss.point(q)[0]);
          exact += numbers::PI * w * w / 4 * (b - a) * gauss.weight(q);
        }
    const double disc = numbers::PI * 16;
    std::cout << std::setprecision(12) << "capillary: volume " << exact
              << std::endl;

    ifem::MeshParameters params;
    params.grid_generator = "capillary";
    params.grid_arguments = "40, 8 : 4.7 : 16, 26, 3 : 10";
    std::vector<double> volume_errors, inlet_errors;
    for (const unsigned int level : {0, 1, 2, 3})
      {
        params.global_refinements = level;
        Triangulation<3> tria;
        ifem::create_mesh(tria, params);
        double residual = 0, min_measure = 1e300, throat = 1e300;
        std::map<types::boundary_id, double> areas;
        for (const auto &cell : tria.active_cell_iterators())
          {
            min_measure = std::min(min_measure, cell->measure());
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary())
                {
                  areas[face->boundary_id()] += face->measure();
                  if (face->boundary_id() == 2)
                    for (const auto v : face->vertex_indices())
                      {
                        const Point<3> x = face->vertex(v);
                        const double   r = std::hypot(x[1], x[2]);
                        residual
                          = std::max(residual,
                                     std::abs(r - shape.width_at(x[0]) / 2));
                        if (x[0] >= 16 && x[0] <= 26)
                          throat = std::min(throat, 2 * r);
                      }
                }
          }
        volume_errors.push_back(std::abs(GridTools::volume(tria) - exact));
        inlet_errors.push_back(std::abs(areas[0] - disc));
        std::cout << "capillary level " << level << ": "
                  << tria.n_active_cells() << " cells, volume error "
                  << std::setprecision(3) << volume_errors.back()
                  << ", inlet area error " << inlet_errors.back() << ", outlet "
                  << areas[1] - areas[0] << " from the inlet, wall residual "
                  << residual << ", throat diameter " << std::setprecision(10)
                  << throat << std::endl;
        ifem_tests::check_close("capillary wall on the shape",
                                residual,
                                0,
                                1e-12);
        ifem_tests::check_close("capillary throat diameter",
                                throat,
                                4.7,
                                1e-12);
        ifem_tests::check_close("outlet = inlet", areas[1], areas[0], 1e-12);
        ifem_tests::check("three boundary ids", areas.size() == 3);
        ifem_tests::check("positive cells", min_measure > 0);
      }
    std::cout << "capillary observed orders: volume " << std::setprecision(4)
              << order_of(volume_errors) << ", inlet area "
              << order_of(inlet_errors) << std::endl;
    ifem_tests::check_close("capillary order of the volume",
                            order_of(volume_errors),
                            2.,
                            0.15);
    ifem_tests::check_close("capillary order of the inlet area",
                            order_of(inlet_errors),
                            2.,
                            0.15);
  }

  template <int dim>
  void
  check_refused(const std::string &generator,
                const std::string &arguments,
                const std::string &message)
  {
    ifem::MeshParameters params;
    params.grid_generator = generator;
    params.grid_arguments = arguments;
    Triangulation<dim> tria;
    bool               refused = false;
    try
      {
        ifem::create_mesh(tria, params);
      }
    catch (const ifem::InputError &e)
      {
        refused = std::string(e.what()).find(message) != std::string::npos;
        std::cout << "refused " << generator << " '" << arguments
                  << "': " << e.what() << std::endl;
      }
    ifem_tests::check("refused: " + generator + " " + arguments, refused);
  }
} // namespace

int
main()
{
  check_contraction();
  check_crescent();
  check_refused<2>("contraction", "60, 12 : 13", "contraction needs");
  check_refused<2>("contraction", "60, 12 : 3 : 2, 32, 6", "contraction needs");
  check_refused<2>("contraction", "60 : 3", "contraction takes");
  check_refused<2>("contraction",
                   "60, 12 : 3 : 28, 32, 6 : 0, 6",
                   "contraction takes");
  check_refused<2>("crescent", "0, 0 : 1, 3", "crescent needs");
  check_refused<2>("crescent", "0, 0 : 4, 1 : 3.2", "crescent needs");
  check_refused<2>("crescent", "0 : 4, 1", "crescent takes");
  check_refused<3>("crescent", "", "is a 2d mesh");
  check_capillary();
  check_refused<3>("capillary", "40, 8 : 9 : 16, 26, 3", "capillary needs");
  check_refused<3>("capillary",
                   "40, 8 : 4 : 16, 26, 3 : 10, 2",
                   "capillary takes");
  check_refused<2>("capillary", "", "is a 3d mesh");
  return ifem_tests::exit_code();
}
