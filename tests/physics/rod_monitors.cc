// The rod monitors and the electrode geometry of the nanotube assembly
// (doc/electrokinetics.md, "The nanotube assembly"):
//   (a) principal_axis of a rotated box's nodes is the box's long axis;
//   (b) S = 1 for rods along the field, -1/2 across it, 0 within 4
//       standard errors for 20000 isotropic axes (P2 of an isotropic axis
//       has the standard deviation 1/sqrt(5)); field_direction;
//   (c) the `electrode_box` generator: two pads with a gap and two half
//       discs on the bottom of a box, the face counts and areas of the
//       pads, the distance from a pad against the closed form, rods
//       across the gap (bridging), on a pad (deposited) and in the bulk
//       (neither); 1 and 2 ranks;
//   (d) `electro-orientation` in a uniform field E = (1, 0, 0) on a rod at
//       the angle alpha in the x-y plane: total force 0, torque T_z =
//       -2 Gamma eps_m Re{K_f} E^2 sin(alpha) cos(alpha) (DC), and 0 for a
//       rod along the field;
//   (e) bad `electrode_box` arguments: InputError naming Mesh/Grid
//       arguments.
#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>
#include <ifem/base/parameters.h>
#include <ifem/physics/dielectric.h>
#include <ifem/physics/electric_field.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/physics/rod_monitors.h>
#include <ifem/solid/surface_quadrature.h>

#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q.h>

#include <cmath>
#include <iostream>
#include <random>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem;

namespace
{
  /** The nodes of a box l x d x d along @p axis (unit) about @p centre. */
  std::vector<Point<3>>
  rod_nodes(const Point<3>     &centre,
            const Tensor<1, 3> &axis,
            const double        l,
            const double        d)
  {
    Tensor<1, 3> u = cross_product_3d(axis, Tensor<1, 3>({0.3, 0.5, 0.8}));
    u /= u.norm();
    const Tensor<1, 3>    w = cross_product_3d(axis, u);
    std::vector<Point<3>> x;
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 1; ++j)
        for (int k = 0; k <= 1; ++k)
          x.push_back(centre + (i / 8. - 0.5) * l * axis + (j - 0.5) * d * u
                      + (k - 0.5) * d * w);
    return x;
  }

  void
  axes_and_order()
  {
    const Tensor<1, 3> a = Tensor<1, 3>({1., 2., -0.5}) / std::sqrt(5.25);
    const Tensor<1, 3> n
      = physics::principal_axis(rod_nodes(Point<3>(0.3, 0.1, 0.2), a, 1., 0.1));
    ifem_tests::check_close("principal axis |n . a|",
                            std::abs(n * a),
                            1.,
                            1e-12);

    const Tensor<1, 3>        e({0., 0., 1.});
    std::vector<Tensor<1, 3>> along(5, e),
      across(5, Tensor<1, 3>({1., 0., 0.}));
    std::vector<Tensor<1, 3>> dirs(5, -e);
    ifem_tests::check_close("S, rods along the field",
                            physics::order_parameter(along, dirs),
                            1.,
                            1e-14);
    ifem_tests::check_close("S, rods across the field",
                            physics::order_parameter(across, dirs),
                            -0.5,
                            1e-14);

    std::mt19937_64                  rng(11);
    std::normal_distribution<double> normal;
    const unsigned int               N = 20000;
    std::vector<Tensor<1, 3>>        random(N), field(N);
    for (unsigned int i = 0; i < N; ++i)
      {
        for (unsigned int d = 0; d < 3; ++d)
          {
            random[i][d] = normal(rng);
            field[i][d]  = normal(rng);
          }
        random[i] /= random[i].norm();
        field[i] /= field[i].norm();
      }
    const double S  = physics::order_parameter(random, field);
    const double se = 1. / std::sqrt(5. * N);
    if (physics_tests::is_root())
      std::cout << "isotropic S = " << S << " (standard error " << se << ")"
                << std::endl;
    ifem_tests::check_close("S, isotropic axes", S, 0., 4 * se);

    const Tensor<1, 3> E_re({0., 3., 0.}), E_im({1., 0., 0.});
    ifem_tests::check_close("field direction, AC",
                            std::abs(physics::field_direction(E_re, E_im)[1]),
                            1.,
                            1e-12);
    ifem_tests::check_close(
      "field direction, no field",
      physics::field_direction(Tensor<1, 3>(), Tensor<1, 3>()).norm(),
      0.,
      0.);
  }

  double
  area(const Triangulation<3> &tria, const types::boundary_id id)
  {
    double A = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && face->boundary_id() == id)
            A += face->measure();
    return Utilities::MPI::sum(A, MPI_COMM_WORLD);
  }

  void
  electrodes()
  {
    // pads on z = 0: x <= 1.8 (id 6), x >= 2.2 (id 7) on h = 0.2
    const auto tria = physics_tests::make_mesh<3>(
      "electrode_box",
      "0,0,0 : 4,2,1 : 20,10,5 ; 6 : 0,0,0 : 1.8,2,0 ; 7 : 2.2,0,0 : 4,2,0",
      0);
    ifem_tests::check_close("pad 6 area", area(*tria, 6), 1.8 * 2, 1e-12);
    ifem_tests::check_close("pad 7 area", area(*tria, 7), 1.8 * 2, 1e-12);
    ifem_tests::check_close("the gap's floor (id 4) area",
                            area(*tria, 4),
                            0.4 * 2,
                            1e-12);

    const physics::ElectrodeSurfaces<3> pads(*tria, {{6}, {7}});
    ifem_tests::check_close("distance above pad 6",
                            pads.distance(0, Point<3>(1., 1., 0.5)),
                            0.5,
                            1e-14);
    ifem_tests::check_close("distance from pad 6's edge",
                            pads.distance(0, Point<3>(2.1, 1., 0.4)),
                            0.5,
                            1e-14);
    ifem_tests::check_close("distance outside the box corner",
                            pads.distance(1, Point<3>(4.3, 2.4, -1.2)),
                            1.3,
                            1e-14);

    const Tensor<1, 3>                 x({1., 0., 0.});
    std::vector<std::vector<Point<3>>> rods
      = {rod_nodes(Point<3>(2., 1., 0.1), x, 0.6, 0.05),   // across the gap
         rod_nodes(Point<3>(1., 0.5, 0.1), x, 0.6, 0.05),  // on pad 6
         rod_nodes(Point<3>(3., 1.5, 0.5), x, 0.6, 0.05)}; // in the bulk
    const auto c = physics::rod_contacts(rods, pads, 0.1);
    ifem_tests::check("one rod bridging", c.n_bridging == 1);
    ifem_tests::check("one rod deposited", c.n_deposited == 1);
    ifem_tests::check_close("bridging fraction",
                            c.bridging_fraction,
                            1. / 3,
                            1e-15);
    ifem_tests::check_close("deposited fraction",
                            c.deposited_fraction,
                            1. / 3,
                            1e-15);

    // half discs of radius 1 about (1.5, 1, 0) (x <= 1.5) and (2.5, 1, 0)
    // (x >= 2.5) on h = 0.1: the face centres in each half disc
    const auto half = physics_tests::make_mesh<3>(
      "electrode_box",
      "0,0,0 : 4,2,1 : 40,20,2 ; 6 : 0,0,0 : 1.5,2,0 : 1.5,1,0 : 1 ; "
      "7 : 2.5,0,0 : 4,2,0 : 2.5,1,0 : 1",
      0);
    unsigned int expected = 0;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 20; ++j)
        {
          const double cx = 0.05 + 0.1 * i, cy = 0.05 + 0.1 * j;
          expected += (cx <= 1.5 && std::hypot(cx - 1.5, cy - 1) <= 1);
        }
    ifem_tests::check_close("half disc 6 area = its face centres' cells",
                            area(*half, 6),
                            0.01 * expected,
                            1e-12);
    ifem_tests::check_close("half discs 6 and 7 mirror each other",
                            area(*half, 7),
                            area(*half, 6),
                            1e-12);
    ifem_tests::check("half disc area within 5 % of pi / 2",
                      std::abs(area(*half, 6) / (M_PI / 2) - 1) < 0.05);
  }

  void
  orientation_torque()
  {
    const auto tria
      = physics_tests::make_mesh<3>("subdivided_hyper_rectangle",
                                    "4,4,4 : 0,0,0 : 1,1,1 : true",
                                    0);
    const MappingQ<3>         mapping(1);
    const double              sigma_m = 2e-3, eps_m = 7e-10;
    physics::ElectricField<3> dc(
      *tria,
      mapping,
      physics_tests::field_parameters(
        "set Electrodes = 0 : 1, 1 : 0\nset Conductivity = 2e-3\n"
        "set Permittivity = 7e-10\nset Linear solver = direct"));
    dc.solve();
    const double      d = 0.02, l = 0.4, sigma_p = 1e4;
    const std::string text = "subsection Interactions\n set Terms = "
                             "electro-orientation\n subsection "
                             "electro-orientation\n  set Rod diameter = 0.02\n"
                             "  set Rod length = 0.4\n"
                             "  set Particle conductivity = 1e4\n"
                             "  set Particle permittivity = 5e-11\n end\nend\n";
    ParameterHandler  prm;
    physics::InteractionParameters::declare_parameters(prm, text);
    ifem::parse_parameters(prm, text, "test", {});
    physics::InteractionParameters p;
    p.parse_parameters(prm);
    auto term = std::move(p.create_terms<3>(prm, {"A"}).front());
    term->set_electric_field(dc);

    const double K = (sigma_p - sigma_m) / sigma_m;
    for (const double alpha : {0., 0.3, 1.2})
      {
        const auto x
          = rod_nodes(Point<3>(0.5, 0.5, 0.5),
                      Tensor<1, 3>({std::cos(alpha), std::sin(alpha), 0.}),
                      l,
                      d);
        const std::vector<Tensor<1, 3>>    v(x.size());
        const solid::SurfaceQuadrature<3>  surface;
        std::vector<physics::SolidView<3>> views{{"A", x, v, surface, nullptr}};
        std::vector<std::vector<Tensor<1, 3>>> f(1,
                                                 std::vector<Tensor<1, 3>>(
                                                   x.size()));
        term->add_nodal_forces(views, 0., f);
        Tensor<1, 3> F, T;
        Point<3>     c(0.5, 0.5, 0.5);
        for (unsigned int a = 0; a < x.size(); ++a)
          {
            F += f[0][a];
            T += cross_product_3d(x[a] - c, f[0][a]);
          }
        const double expected = -2 * physics::dielectric::gamma_rod(d, l)
                                * eps_m * K * std::sin(alpha) * std::cos(alpha);
        const double scale
          = 2 * physics::dielectric::gamma_rod(d, l) * eps_m * K;
        if (physics_tests::is_root())
          std::cout << "alpha " << alpha << ": T_z = " << T[2] << " expected "
                    << expected << std::endl;
        ifem_tests::check_close("orientation: total force",
                                F.norm() / scale,
                                0.,
                                1e-12);
        ifem_tests::check_close("orientation: T_z",
                                T[2] / scale,
                                expected / scale,
                                1e-8);
        ifem_tests::check_close("orientation: T_x, T_y",
                                std::hypot(T[0], T[1]) / scale,
                                0.,
                                1e-8);
      }
  }

  void
  bad_input()
  {
    const auto refused
      = [](const std::string &arguments, const std::string &part) {
          bool ok = false;
          try
            {
              physics_tests::make_mesh<3>("electrode_box", arguments, 0);
            }
          catch (const InputError &e)
            {
              const std::string what = e.what();
              if (physics_tests::is_root())
                std::cout << "refused: " << what << std::endl;
              ok = what.find("Mesh/Grid arguments") != std::string::npos
                   && what.find(part) != std::string::npos;
            }
          ifem_tests::check("electrode_box '" + arguments + "' is refused", ok);
        };
    refused("0,0,0 : 4,2,1", "0,0,0 : 4,2,1");
    refused("0,0,0 : 4,2 : 2,2,2", "0,0,0 : 4,2 : 2,2,2");
    refused("0,0,0 : 0,2,1 : 2,2,2", "upper");
    refused("0,0,0 : 4,2,1 : 2,0,2", "subdivision");
    refused("0,0,0 : 4,2,1 : 2,2,2 ; 6 : 0,0,0", "6 : 0,0,0");
    refused("0,0,0 : 4,2,1 : 2,2,2 ; 3 : 0,0,0 : 1,1,0", "the id 3");
    refused("0,0,0 : 4,2,1 : 2,2,2 ; 6 : 0,0,0 : 1,1,0 : 0,0,0 : -1", "radius");
    refused("0,0,0 : 4,2,1 : 2,2,2 ; 6 : 0,0,5 : 1,1,5", "no boundary face");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  axes_and_order();
  electrodes();
  orientation_torque();
  bad_input();
  return ifem_tests::exit_code();
}
