// The electrokinetic force terms against closed forms:
// (a) electrophoresis (Eq. 15) in the uniform field of two plate
//     electrodes (2d box, phi = 1 at x = 0, 0 at x = 1, E = (1, 0)): the
//     nodal forces on a disc sum to Q E for `Total charge` and to
//     q_s A_0 E for `Surface charge density` (A_0 the reference perimeter),
//     to 1e-9; in AC (electrode phase 30 degrees) they follow
//     E(t) = cos(omega t + 30 deg) (1, 0) at three times;
// (b) dielectrophoresis (Eq. 16) on a small sphere (a = 0.05) at r = 1 in
//     the coaxial field of a 3d cylinder shell (R1 = 0.5 at 1 V, R2 = 2 at
//     0, insulating ends): the total force equals
//     2 pi eps_m a^3 Re{K} d|E_rms|^2/dr e_r, d|E|^2/dr = -2 V^2 / (r^3
//     ln^2(R2/R1)) (|E_rms|^2 = |E|^2 / 2 in AC, V the amplitude), to 1 % with
//     `Distribution = centroid` and `body`, in AC with K from the closed form
//     written out here (a bead with surface conductance, below its crossover:
//     Re{K} > 0) and in DC with K = (sigma_p - sigma_m) / (sigma_p + 2
//     sigma_m);
// (c) bad input names the entry.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/physics/electric_field.h>
#include <ifem/physics/electrokinetic_terms.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "../tests.h"
#include "common.h"
#include "prm_text.h"

using namespace dealii;
using namespace ifem;

namespace
{
  template <int dim>
  std::unique_ptr<solid::Solid<dim>>
  make_ball(const std::string &arguments, const unsigned int refinements)
  {
    std::ostringstream t;
    t << "subsection Mesh\n set Grid generator = hyper_ball\n"
      << " set Grid arguments = " << arguments << "\n"
      << " set Global refinements = " << refinements << "\nend\n";
    return physics_tests::solid_from_text<dim>(t.str());
  }

  template <int dim>
  std::unique_ptr<physics::InteractionTerm<dim>>
  make_term(const std::string &term, const std::string &entries)
  {
    return physics_tests::term_from_text<dim>(term, entries, {"A"});
  }

  /** The sum of the term's nodal forces on the one solid @p s. */
  template <int dim>
  Tensor<1, dim>
  total_force(const physics::InteractionTerm<dim> &term,
              const solid::Solid<dim>             &s,
              const double                         time)
  {
    const auto                               surface = s.surface_quadrature();
    const auto                               x       = s.current_positions();
    const std::vector<Tensor<1, dim>>        v(s.n_nodes());
    std::vector<physics::SolidView<dim>>     views{{"A", x, v, surface, &s}};
    std::vector<std::vector<Tensor<1, dim>>> f(1);
    f[0].resize(s.n_nodes());
    term.add_nodal_forces(views, time, f);
    Tensor<1, dim> F;
    for (const auto &fa : f[0])
      F += fa;
    return F;
  }

  void
  electrophoresis()
  {
    const auto tria
      = physics_tests::make_mesh<2>("hyper_cube", "0 : 1 : true", 4);
    const MappingQ<2> mapping(1);
    const auto        disc      = make_ball<2>("0.5, 0.5 : 0.1 : false", 2);
    double            perimeter = 0;
    for (const double w : disc->surface_quadrature().weights)
      perimeter += w;
    const double Q = 2.5, q_s = -0.7;
    const auto   volume = make_term<2>("electrophoresis",
                                     "set Solids = A\nset Total charge = 2.5");
    const auto   surface
      = make_term<2>("electrophoresis",
                     "set Solids = all\nset Surface charge density = -0.7");

    physics::ElectricField<2> dc(*tria,
                                 mapping,
                                 physics_tests::field_parameters(
                                   "set Electrodes = 0 : 1, 1 : 0\n"
                                   "set Tolerance = 1e-13"));
    dc.solve();
    volume->set_electric_field(dc);
    surface->set_electric_field(dc);
    const Tensor<1, 2> F_volume  = total_force(*volume, *disc, 0.);
    const Tensor<1, 2> F_surface = total_force(*surface, *disc, 0.);
    ifem_tests::check_close("DC, Total charge: F_x = Q E",
                            F_volume[0],
                            Q,
                            1e-9);
    ifem_tests::check_close("DC, Total charge: F_y", F_volume[1], 0., 1e-9);
    ifem_tests::check_close("DC, Surface charge density: F_x = q_s A_0 E",
                            F_surface[0] / (q_s * perimeter),
                            1.,
                            1e-9);
    ifem_tests::check_close("DC, Surface charge density: F_y",
                            F_surface[1],
                            0.,
                            1e-9);

    const double              f = 50., omega = 2. * M_PI * f;
    physics::ElectricField<2> ac(
      *tria,
      mapping,
      physics_tests::field_parameters(
        "set Mode = ac\nset Frequency = 50\nset Permittivity = 1e-3\n"
        "set Electrodes = 0 : 1 : 30, 1 : 0\nset Tolerance = 1e-13"));
    ac.solve();
    volume->set_electric_field(ac);
    for (const double t : {0., 1.3e-3, 7.1e-3})
      {
        const double E = std::cos(omega * t + M_PI / 6.);
        const auto   F = total_force(*volume, *disc, t);
        ifem_tests::check_close("AC, t = " + std::to_string(t) + ": F_x",
                                F[0],
                                Q * E,
                                1e-9);
        ifem_tests::check_close("AC: F_y", F[1], 0., 1e-9);
      }
  }

  /** A 3d cylinder shell: inner wall 0, outer wall 1, ends 2. */
  std::unique_ptr<parallel::distributed::Triangulation<3>>
  coaxial_mesh(const unsigned int refinements)
  {
    auto tria = std::make_unique<parallel::distributed::Triangulation<3>>(
      MPI_COMM_WORLD);
    GridGenerator::cylinder_shell(*tria, 1., 0.5, 2., 12, 1);
    for (const auto &cell : tria->active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const Point<3> c = face->center();
            if (std::abs(c[2]) < 1e-10 || std::abs(c[2] - 1.) < 1e-10)
              face->set_boundary_id(2);
            else
              face->set_boundary_id(std::hypot(c[0], c[1]) < 1.25 ? 0 : 1);
          }
    tria->refine_global(refinements);
    // finer where the test's sphere sits (r = 1, z = 0.5)
    for (const double radius : {0.3, 0.2})
      {
        for (const auto &cell : tria->active_cell_iterators())
          if (cell->is_locally_owned()
              && cell->center().distance(Point<3>(1., 0., 0.5)) < radius)
            cell->set_refine_flag();
        tria->execute_coarsening_and_refinement();
      }
    return tria;
  }

  void
  dielectrophoresis()
  {
    const double      R1 = 0.5, R2 = 2., V = 1., r0 = 1., a = 0.05;
    const double      L      = std::log(R2 / R1);
    const double      dE2_dr = -2. * V * V / (r0 * r0 * r0 * L * L);
    const auto        tria   = coaxial_mesh(3);
    const MappingQ<3> mapping(2);
    const auto        ball = make_ball<3>("1, 0, 0.5 : 0.05 : false", 1);

    // a latex bead (eps_p = 2.55 eps_0, K_s = 1 nS on a = 0.05 in units
    // where the other lengths are 1) in water; f below the crossover
    const double eps_0 = 8.854e-12, eps_m = 78. * eps_0, sigma_m = 1e-3;
    const double eps_p = 2.55 * eps_0, K_s = 1e-9, sigma_b = 0.;
    const double sigma_p = sigma_b + 2. * K_s / a;
    const double f = 1e4, omega = 2. * M_PI * f;
    const std::complex<double> ep(eps_p, -sigma_p / omega);
    const std::complex<double> em(eps_m, -sigma_m / omega);
    const double               K_ac = ((ep - em) / (ep + 2. * em)).real();
    const double       K_dc = (sigma_p - sigma_m) / (sigma_p + 2. * sigma_m);
    std::ostringstream medium;
    medium << "set Conductivity = " << sigma_m
           << "\nset Permittivity = " << eps_m
           << "\nset Electrodes = 0 : 1, 1 : 0\nset Polynomial degree = 2"
           << "\nset Tolerance = 1e-12\n";
    std::ostringstream bead;
    bead << "set Shape = sphere\nset Radius = " << a
         << "\nset Particle permittivity = " << eps_p
         << "\nset Particle conductivity = " << sigma_b
         << "\nset Surface conductance = " << K_s << "\n";

    // DC: the factor's omega -> 0 limit (no solve needed for it)
    {
      physics::ElectricField<3> dc(*tria,
                                   mapping,
                                   physics_tests::field_parameters(
                                     medium.str()));
      const auto term = make_term<3>("dielectrophoresis", bead.str());
      term->set_electric_field(dc);
      const auto *dep
        = dynamic_cast<const physics::Dielectrophoresis<3> *>(term.get());
      ifem_tests::check("DC: K = (sigma_p - sigma_m) / (sigma_p + 2 sigma_m)",
                        std::abs(dep->factor().real() - K_dc)
                            <= 1e-12 * std::abs(K_dc)
                          && dep->factor().imag() == 0.);
    }
    physics::ElectricField<3> field(
      *tria,
      mapping,
      physics_tests::field_parameters(
        medium.str() + "set Mode = ac\nset Frequency = 1e4\n"));
    field.solve();
    if (physics_tests::is_root())
      std::cout << "coaxial field: " << tria->n_global_active_cells()
                << " cells, " << field.n_dofs() << " DoFs (Q2, AC)"
                << std::endl;
    // amplitude phasors: |E_rms|^2 = |E|^2 / 2 in AC
    const double expected = 2. * M_PI * eps_m * a * a * a * K_ac * 0.5 * dE2_dr;
    for (const std::string distribution : {"centroid", "body"})
      {
        const auto term
          = make_term<3>("dielectrophoresis",
                         bead.str() + "set Distribution = " + distribution);
        term->set_electric_field(field);
        const auto *dep
          = dynamic_cast<const physics::Dielectrophoresis<3> *>(term.get());
        ifem_tests::check("AC: Re{K} of the term = the closed form",
                          std::abs(dep->factor().real() - K_ac)
                            <= 1e-12 * std::abs(K_ac));
        const auto        F     = total_force(*term, *ball, 0.);
        const std::string label = "AC, " + distribution + ": ";
        if (physics_tests::is_root())
          std::cout << label
                    << "F_r / closed form - 1 = " << F[0] / expected - 1.
                    << std::endl;
        ifem_tests::check_close(
          label + "F_r / (2 pi eps_m a^3 Re{K} d|E_rms|^2/dr)",
          F[0] / expected,
          1.,
          1e-2);
        ifem_tests::check_close(label + "F_y / |F|", F[1] / expected, 0., 1e-3);
        ifem_tests::check_close(label + "F_z / |F|", F[2] / expected, 0., 1e-3);
      }
  }

  void
  bad_input()
  {
    const auto refused = [](const std::string &term,
                            const std::string &entries,
                            const std::string &entry) {
      bool ok = false;
      try
        {
          make_term<2>(term, entries);
        }
      catch (const InputError &e)
        {
          const std::string what = e.what();
          if (physics_tests::is_root())
            std::cout << "refused: " << what << std::endl;
          ok = what.find(entry) != std::string::npos;
        }
      ifem_tests::check(term + " with '" + entries + "' is refused naming "
                          + entry,
                        ok);
    };
    refused("dielectrophoresis", "set Radius = 1", "Shape");
    refused("dielectrophoresis", "set Shape = sphere", "Radius");
    refused("dielectrophoresis",
            "set Shape = rod\nset Rod diameter = 1",
            "Rod length");
    refused("dielectrophoresis",
            "set Shape = sphere\nset Radius = 1\nset Rod length = 2",
            "Rod length");
    refused("dielectrophoresis",
            "set Shape = sphere\nset Radius = 1\nset Particle permittivity "
            "= -1",
            "Particle permittivity");
    refused("dielectrophoresis",
            "set Shape = sphere\nset Radius = 1\nset Solids = B",
            "Interactions/dielectrophoresis/Solids");
    refused("electrophoresis", "set Solids = A", "Total charge");
    refused("electrophoresis",
            "set Solids = A, A\nset Total charge = 1",
            "Interactions/electrophoresis/Solids");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  electrophoresis();
  dielectrophoresis();
  bad_input();
  return ifem_tests::exit_code();
}
