// The wall potential (`Interactions/wall`) against the boundary faces of a
// distributed fluid mesh (run on 1 and 2 ranks):
// (a) the nodal forces equal -dPhi_h/dx_a by central differences of the
//     energy over every displacement DoF (h = 1e-5), to 1e-6 relative to
//     max |f_a|: a randomly displaced Q2 block near the circular wall of a
//     disc mesh (MappingQ2: the wall is a polygon through the mapping's
//     points) for morse, lennard-jones and spring, and a Q1 cube near the
//     wall of a ball mesh (flat triangles) for morse;
// (b) the distance from the wall of the disc mesh (radius 1, 64 boundary
//     faces, vertices on the circle) at 2000 random points: it equals the
//     closed form of the inscribed regular N-gon, cos(pi/N) - rho
//     cos(theta - theta_mid), to 1e-12 (N = 64 with MappingQ1, N = 128
//     with MappingQ2, whose face midpoints lie on the circle); it differs
//     from the circle's 1 - rho by at most the sagitta 1 - cos(pi/N), by
//     more than half of it somewhere; every rank sees all N elements;
// (c) bad input: a negative strength, a cut-off not above r0 or sigma, an
//     unknown solid, an entry of another potential, a boundary id the mesh
//     does not have are InputErrors naming the entry.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/physics/wall_potential.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "../tests.h"
#include "prm_text.h"

using namespace dealii;
using namespace ifem;

namespace
{
  const std::vector<std::string> names = {"A", "B"};

  template <int dim>
  std::unique_ptr<solid::Solid<dim>>
  make_block(const std::string &arguments, const unsigned int degree)
  {
    std::ostringstream t;
    t << "subsection Mesh\n set Grid generator = subdivided_hyper_rectangle\n"
      << " set Grid arguments = " << arguments << "\nend\n"
      << "subsection Solid\n set Finite element degree = " << degree
      << "\nend\n";
    return physics_tests::solid_from_text<dim>(t.str(), MPI_COMM_SELF);
  }

  template <int dim>
  std::unique_ptr<physics::WallPotential<dim>>
  make_term(const std::string &entries)
  {
    return std::unique_ptr<physics::WallPotential<dim>>(
      dynamic_cast<physics::WallPotential<dim> *>(
        physics_tests::term_from_text<dim>("wall", entries, names).release()));
  }

  /** The disc (2d) or ball (3d) of radius 1 at 0, distributed. */
  template <int dim>
  std::unique_ptr<parallel::distributed::Triangulation<dim>>
  make_ball(const unsigned int refinements)
  {
    auto tria = std::make_unique<parallel::distributed::Triangulation<dim>>(
      MPI_COMM_WORLD);
    GridGenerator::hyper_ball(*tria);
    tria->refine_global(refinements);
    return tria;
  }

  /** Phi_h and the nodal forces of @p term on solid A (B stays away). */
  template <int dim>
  double
  evaluate(const physics::InteractionTerm<dim>      &term,
           const solid::Solid<dim>                  &solid,
           std::vector<std::vector<Tensor<1, dim>>> &forces)
  {
    const auto                           surface = solid.surface_quadrature();
    const auto                           x       = solid.current_positions();
    const std::vector<Tensor<1, dim>>    v(solid.n_nodes());
    std::vector<physics::SolidView<dim>> views = {{names[0], x, v, surface}};
    forces.assign(1, std::vector<Tensor<1, dim>>(solid.n_nodes()));
    return term.add_nodal_forces(views, 0., forces);
  }

  /** (a) for one term on @p solid, displaced at random. */
  template <int dim>
  void
  test_derivative(const std::string        &entries,
                  const Triangulation<dim> &tria,
                  const Mapping<dim>       &mapping,
                  solid::Solid<dim>        &solid,
                  const std::string        &what)
  {
    const auto term = make_term<dim>(entries + "\n set Solids = A");
    term->set_fluid_mesh(tria, mapping);
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    Vector<double>                         u0(solid.displacement().size());
    for (auto &x : u0)
      x = u(random);
    solid.set_displacement(u0);

    std::vector<std::vector<Tensor<1, dim>>> f, scratch;
    const double                             energy = evaluate(*term, solid, f);
    double                                   f_max = 0, error = 0;
    for (const auto &fa : f[0])
      f_max = std::max(f_max, fa.norm());
    const double h = 1e-5;
    for (unsigned int a = 0; a < solid.n_nodes(); ++a)
      for (unsigned int c = 0; c < dim; ++c)
        {
          Vector<double> w = u0;
          w[solid.node_dof_indices()[a][c]] += h;
          solid.set_displacement(w);
          const double e_plus = evaluate(*term, solid, scratch);
          w[solid.node_dof_indices()[a][c]] -= 2 * h;
          solid.set_displacement(w);
          const double e_minus = evaluate(*term, solid, scratch);
          error
            = std::max(error,
                       std::abs(-(e_plus - e_minus) / (2 * h) - f[0][a][c]));
        }
    solid.set_displacement(u0);
    std::cout << what << ": Phi_h = " << energy << ", max |f_a| = " << f_max
              << ", max |f - (-dPhi/dx)_fd| / max |f_a| = " << error / f_max
              << std::endl;
    ifem_tests::check(what + ": forces are not zero", f_max > 0);
    ifem_tests::check_close(what + ": f = -dPhi_h/dx_a (central differences)",
                            error / f_max,
                            0.,
                            1e-6);
  }

  void
  test_derivatives()
  {
    {
      const auto  tria = make_ball<2>(3);
      MappingQ<2> mapping(2);
      // corners at radii 0.68-0.92 of the wall at radius 1
      auto block = make_block<2>("3, 2 : 0.6, -0.3 : 0.9, 0.15 : false", 2);
      test_derivative<2>(" set Boundary ids = 0\n set Potential = morse\n"
                         " set Surface energy = 1\n set Zero force length "
                         "= 0.05\n set Scaling factor = 10\n set Cut-off "
                         "radius = 0.25",
                         *tria,
                         mapping,
                         *block,
                         "2d morse");
      test_derivative<2>(" set Boundary ids = 0\n set Potential = "
                         "lennard-jones\n set Well depth = 1e-3\n set "
                         "Length = 0.05\n set Cut-off radius = 0.25",
                         *tria,
                         mapping,
                         *block,
                         "2d lennard-jones");
      test_derivative<2>(" set Boundary ids = 0\n set Potential = spring\n"
                         " set Stiffness = 10\n set Cut-off radius = 0.25",
                         *tria,
                         mapping,
                         *block,
                         "2d spring");
    }
    {
      const auto  tria = make_ball<3>(2);
      MappingQ<3> mapping(1);
      auto block = make_block<3>("2, 2, 2 : 0.5, -0.1, -0.1 : 0.75, 0.15, "
                                 "0.15 : false",
                                 1);
      test_derivative<3>(" set Boundary ids = 0\n set Potential = morse\n"
                         " set Surface energy = 1\n set Zero force length "
                         "= 0.05\n set Scaling factor = 10\n set Cut-off "
                         "radius = 0.4",
                         *tria,
                         mapping,
                         *block,
                         "3d morse");
    }
  }

  /** (b) with the mapping of degree @p degree. */
  void
  test_circle_distance(const unsigned int degree)
  {
    const auto  tria = make_ball<2>(4);
    MappingQ<2> mapping(degree);
    const auto  term = make_term<2>(" set Boundary ids = 0\n set "
                                    "Stiffness = 1\n set Cut-off radius = 0.5");
    term->set_fluid_mesh(*tria, mapping);
    const unsigned int n_faces = 64, n = n_faces * degree;
    const unsigned int n_elements = term->elements().size();
    ifem_tests::check("Q" + std::to_string(degree) + ": every rank has all "
                        + std::to_string(n) + " wall elements",
                      Utilities::MPI::min(n_elements, MPI_COMM_WORLD) == n
                        && Utilities::MPI::max(n_elements, MPI_COMM_WORLD)
                             == n);
    // the polygon's first corner, as the mesh has it
    const Point<2> &corner  = term->elements().front()[0];
    const double    phi0    = std::atan2(corner[1], corner[0]);
    const double    sagitta = 1. - std::cos(M_PI / n);
    std::mt19937    random(3);
    std::uniform_real_distribution<double> radius(0.6, 0.99),
      angle(-M_PI, M_PI);
    double polygon_error = 0, circle_error = 0;
    for (unsigned int i = 0; i < 2000; ++i)
      {
        const double   rho = radius(random), theta = angle(random);
        const Point<2> x(rho * std::cos(theta), rho * std::sin(theta));
        Point<2>       c;
        const double   g = term->distance(x, c);
        // the sector of theta between two corners, and its chord's midpoint
        const double step = 2. * M_PI / n;
        const double k    = std::floor((theta - phi0) / step);
        const double mid  = phi0 + (k + 0.5) * step;
        const double exact_polygon
          = std::cos(M_PI / n) - rho * std::cos(theta - mid);
        polygon_error = std::max(polygon_error, std::abs(g - exact_polygon));
        circle_error  = std::max(circle_error, std::abs(g - (1. - rho)));
      }
    std::cout << "Q" << degree << " circle, " << n
              << " segments: max |g - g_polygon| = " << polygon_error
              << ", max |g - (1 - rho)| = " << circle_error << " (sagitta "
              << sagitta << ")" << std::endl;
    ifem_tests::check_close("Q" + std::to_string(degree)
                              + ": g = the inscribed polygon's distance",
                            polygon_error,
                            0.,
                            1e-12);
    ifem_tests::check("Q" + std::to_string(degree)
                        + ": sagitta / 2 < max |g - (1 - rho)| <= sagitta",
                      circle_error <= sagitta * (1 + 1e-9)
                        && circle_error > 0.5 * sagitta);
  }

  void
  expect_input_error(const std::string &what,
                     const std::string &entries,
                     const std::string &expected)
  {
    std::string message;
    try
      {
        const auto  term = make_term<2>(entries);
        const auto  tria = make_ball<2>(0);
        MappingQ<2> mapping(1);
        term->set_fluid_mesh(*tria, mapping);
      }
    catch (const InputError &e)
      {
        message = e.what();
      }
    std::cout << what << ": " << message << std::endl;
    ifem_tests::check(what + " names " + expected,
                      message.find(expected) != std::string::npos);
  }

  void
  test_bad_input()
  {
    expect_input_error("negative stiffness",
                       " set Boundary ids = 0\n set Stiffness = -1\n set "
                       "Cut-off radius = 0.1",
                       "Interactions/wall/Stiffness");
    expect_input_error("cut-off below r0",
                       " set Boundary ids = 0\n set Potential = morse\n set "
                       "Surface energy = 1\n set Zero force length = 0.2\n"
                       " set Cut-off radius = 0.1",
                       "Interactions/wall/Cut-off radius");
    expect_input_error("cut-off below sigma",
                       " set Boundary ids = 0\n set Potential = "
                       "lennard-jones\n set Well depth = 1\n set Length = "
                       "0.2\n set Cut-off radius = 0.1",
                       "Interactions/wall/Cut-off radius");
    expect_input_error("unknown solid",
                       " set Boundary ids = 0\n set Solids = A, C\n set "
                       "Stiffness = 1\n set Cut-off radius = 0.1",
                       "Interactions/wall/Solids");
    expect_input_error("an entry of another potential",
                       " set Boundary ids = 0\n set Stiffness = 1\n set "
                       "Well depth = 1\n set Cut-off radius = 0.1",
                       "Interactions/wall/Well depth");
    expect_input_error("a missing strength",
                       " set Boundary ids = 0\n set Potential = morse\n set "
                       "Zero force length = 0.01\n set Cut-off radius = 0.1",
                       "Interactions/wall/Surface energy");
    expect_input_error("a boundary id not on the mesh",
                       " set Boundary ids = 0, 3\n set Stiffness = 1\n set "
                       "Cut-off radius = 0.1",
                       "Interactions/wall/Boundary ids: 3");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      test_derivatives();
      test_circle_distance(1);
      test_circle_distance(2);
      test_bad_input();
    }
  catch (const std::exception &e)
    {
      std::cerr << "exception: " << e.what() << std::endl;
      return 2;
    }
  return ifem_tests::exit_code();
}
