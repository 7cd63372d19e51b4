// The surface pair potentials (morse, lennard-jones, spring) through
// periodic boundaries (InteractionTerm::set_periodic_box): two discs on
// opposite sides of a periodic boundary (along x; and across the corner of
// a doubly periodic box) get the same energy and nodal forces as the same
// pair inside the box at the same separation, to round-off (1e-12 relative
// to max |f_a|), also with one disc several periods away; without the box
// they do not interact. A disc whose period is barely wider than itself
// meets its own images (A:A): its energy and forces, minus those without
// the box, are the pair energy and the sum of the pair's forces of the
// disc and a copy translated by one period.
#include <ifem/base/parameters.h>
#include <ifem/base/periodic_box.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "../tests.h"

using namespace dealii;
using namespace ifem;

namespace
{
  std::unique_ptr<solid::Solid<2>>
  make_disc(const Point<2> &centre, const double r)
  {
    std::ostringstream t;
    t.precision(17);
    t << "subsection Mesh\n set Grid generator = hyper_ball\n"
      << " set Grid arguments = " << centre[0] << ", " << centre[1] << " : "
      << r << " : false\n set Global refinements = 2\nend\n";
    ParameterHandler prm;
    solid::Solid<2>::declare_parameters(prm);
    ifem::parse_parameters(prm, t.str(), "test", {});
    solid::SolidParameters<2> p;
    p.parse_parameters(prm);
    return std::make_unique<solid::Solid<2>>(p);
  }

  std::unique_ptr<physics::InteractionTerm<2>>
  make_term(const std::string &term, const std::string &entries)
  {
    const std::string text = "subsection Interactions\n set Terms = " + term
                             + "\n subsection " + term + "\n" + entries
                             + "\n end\nend\n";
    ParameterHandler prm;
    physics::InteractionParameters::declare_parameters(prm, text);
    ifem::parse_parameters(prm, text, "test", {});
    physics::InteractionParameters p;
    p.parse_parameters(prm);
    auto terms = p.create_terms<2>(prm, {"A", "B"});
    return std::move(terms.front());
  }

  /** Phi_h and the nodal forces of @p term on @p solids. */
  double
  evaluate(const physics::InteractionTerm<2>      &term,
           const std::vector<solid::Solid<2> *>   &solids,
           std::vector<std::vector<Tensor<1, 2>>> &forces)
  {
    const std::vector<std::string>           names = {"A", "B"};
    std::vector<solid::SurfaceQuadrature<2>> surfaces;
    std::vector<std::vector<Point<2>>>       x;
    std::vector<std::vector<Tensor<1, 2>>>   v;
    for (const auto *s : solids)
      {
        surfaces.push_back(s->surface_quadrature());
        x.push_back(s->current_positions());
        v.emplace_back(s->n_nodes());
      }
    std::vector<physics::SolidView<2>> views;
    forces.clear();
    for (unsigned int i = 0; i < solids.size(); ++i)
      {
        views.push_back({names[i], x[i], v[i], surfaces[i]});
        forces.emplace_back(solids[i]->n_nodes());
      }
    return term.add_nodal_forces(views, 0., forces);
  }

  double
  max_force(const std::vector<std::vector<Tensor<1, 2>>> &f)
  {
    double m = 0;
    for (const auto &fs : f)
      for (const auto &fa : fs)
        m = std::max(m, fa.norm());
    return m;
  }

  double
  max_difference(const std::vector<std::vector<Tensor<1, 2>>> &f,
                 const std::vector<std::vector<Tensor<1, 2>>> &g)
  {
    double m = 0;
    for (unsigned int i = 0; i < f.size(); ++i)
      for (unsigned int a = 0; a < f[i].size(); ++a)
        m = std::max(m, (f[i][a] - g[i][a]).norm());
    return m;
  }

  PeriodicBox<2>
  unit_box(const bool x, const bool y, const double width = 1.)
  {
    PeriodicBox<2> box;
    box.lower       = Point<2>(0, 0);
    box.upper       = Point<2>(width, 1);
    box.periodic[0] = x;
    box.periodic[1] = y;
    return box;
  }

  const std::vector<std::pair<std::string, std::string>> terms
    = {{"morse",
        " set Surface energy = 1\n set Zero force length = 0.03\n"
        " set Scaling factor = 40\n set Cut-off radius = 0.08"},
       {"lennard-jones",
        " set Well depth = 0.001\n set Length = 0.03\n"
        " set Cut-off radius = 0.08"},
       {"spring",
        " set Stiffness = 1\n set Rest length = 0.03\n"
        " set Cut-off radius = 0.08"}};

  /** A pair inside the box against the same pair through its boundary. */
  void
  test_pair(const std::string    &name,
            const std::string    &entries,
            const PeriodicBox<2> &box,
            const Point<2>       &a_in,
            const Point<2>       &b_in,
            const Point<2>       &a_across,
            const Point<2>       &b_across,
            const std::string    &what)
  {
    const double r    = 0.1;
    auto         term = make_term(name, " set Pairs = A:B\n" + entries);
    auto         a    = make_disc(a_in, r);
    auto         b    = make_disc(b_in, r);
    auto         a2   = make_disc(a_across, r);
    auto         b2   = make_disc(b_across, r);
    std::vector<std::vector<Tensor<1, 2>>> f_in, f_across, f_none;
    term->set_periodic_box(box);
    const double e_in     = evaluate(*term, {a.get(), b.get()}, f_in);
    const double e_across = evaluate(*term, {a2.get(), b2.get()}, f_across);
    const double scale    = max_force(f_in);
    ifem_tests::check(name + ", " + what + ": the pair interacts",
                      scale > 0 && e_in != 0);
    ifem_tests::check_close(name + ", " + what + ": energy",
                            e_across,
                            e_in,
                            1e-12 * std::abs(e_in));
    ifem_tests::check_close(name + ", " + what + ": nodal forces",
                            max_difference(f_across, f_in) / scale,
                            0,
                            1e-12);
    std::cout << name << ", " << what << ": energy " << e_in
              << ", relative energy difference "
              << std::abs(e_across - e_in) / std::abs(e_in)
              << ", force difference / max |f| "
              << max_difference(f_across, f_in) / scale << std::endl;
    term->set_periodic_box(PeriodicBox<2>());
    const double e_none = evaluate(*term, {a2.get(), b2.get()}, f_none);
    ifem_tests::check(name + ", " + what + ": no interaction without the box",
                      e_none == 0 && max_force(f_none) == 0);
  }

  /** A:A with the images against A:B with a copy one period away. */
  void
  test_self(const std::string &name, const std::string &entries)
  {
    const double width = 0.25;
    const auto   box   = unit_box(true, false, width);
    auto         self  = make_term(name, " set Pairs = A:A\n" + entries);
    auto         pair  = make_term(name, " set Pairs = A:B\n" + entries);
    auto         a     = make_disc(Point<2>(0.12, 0.5), 0.1);
    auto         b     = make_disc(Point<2>(0.12 + width, 0.5), 0.1);
    std::vector<std::vector<Tensor<1, 2>>> f_self, f_plain, f_pair;
    const double e_plain = evaluate(*self, {a.get()}, f_plain);
    self->set_periodic_box(box);
    const double e_self = evaluate(*self, {a.get()}, f_self);
    const double e_pair = evaluate(*pair, {a.get(), b.get()}, f_pair);
    const double scale  = max_force(f_pair);
    ifem_tests::check(name + ", self images: the pair interacts", scale > 0);
    ifem_tests::check_close(name + ", self images: energy",
                            e_self - e_plain,
                            e_pair,
                            1e-12 * std::abs(e_pair));
    double error = 0;
    for (unsigned int n = 0; n < f_self[0].size(); ++n)
      error = std::max(
        error,
        (f_self[0][n] - f_plain[0][n] - f_pair[0][n] - f_pair[1][n]).norm());
    std::cout << name << ", self images: pair energy " << e_pair
              << ", force difference / max |f| " << error / scale << std::endl;
    ifem_tests::check_close(name + ", self images: nodal forces",
                            error / scale,
                            0,
                            1e-12);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const auto &[name, entries] : terms)
    {
      test_pair(name,
                entries,
                unit_box(true, false),
                Point<2>(0.4, 0.5),
                Point<2>(0.65, 0.5),
                Point<2>(0.875, 0.5),
                Point<2>(0.125, 0.5),
                "through x = 0");
      test_pair(name,
                entries,
                unit_box(true, false),
                Point<2>(0.4, 0.5),
                Point<2>(0.65, 0.5),
                Point<2>(0.875, 0.5),
                Point<2>(3.125, 0.5),
                "three periods away");
      test_pair(name,
                entries,
                unit_box(true, true),
                Point<2>(0.4, 0.4),
                Point<2>(0.58, 0.58),
                Point<2>(0.91, 0.9),
                Point<2>(0.09, 0.08),
                "through the corner");
      test_self(name, entries);
    }
  std::cout << "done" << std::endl;
  return ifem_tests::exit_code();
}
