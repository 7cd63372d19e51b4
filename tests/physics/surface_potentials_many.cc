// Many solids under one surface pair potential (doc/physics.md, the tree):
// ten discs (copies of one Q2 mesh, each rotated and displaced at random)
// on a 4 x 3 lattice with gaps below the cut-off.
// - `Pairs = all` (one rtree over all surface points) gives the same
//   forces and energy as the per-pair search (a tree per solid, each point
//   of A querying B's) and as the sum of 45 terms of one pair each, to
//   round-off (1e-13 of the largest nodal force);
// - `Pairs = disc:disc` (the name of the copies) is `all`, and
//   `disc:disc_3` pairs every other copy with disc_3;
// - two terms of one type by labels (`near:morse, far:morse`), each with
//   its subsection; an error in one names its label's subsection.
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/physics/surface_potentials.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace ifem;

namespace
{
  const unsigned int n_discs = 10;

  std::vector<std::string>
  disc_names()
  {
    std::vector<std::string> n;
    for (unsigned int k = 1; k <= n_discs; ++k)
      n.push_back("disc_" + std::to_string(k));
    return n;
  }

  std::vector<std::unique_ptr<solid::Solid<2>>>
  make_discs()
  {
    const std::string text = "subsection Mesh\n set Grid generator = "
                             "hyper_ball\n set Grid arguments = 0, 0 : 0.1 : "
                             "false\n set Global refinements = 1\nend\n"
                             "subsection Solid\n set Finite element degree = "
                             "2\nend\n";
    ParameterHandler  prm;
    solid::Solid<2>::declare_parameters(prm);
    ifem::parse_parameters(prm, text, "test", {});
    solid::SolidParameters<2> p;
    p.parse_parameters(prm);
    std::mt19937                                  random(5);
    std::uniform_real_distribution<double>        u(-1., 1.);
    std::vector<std::unique_ptr<solid::Solid<2>>> discs;
    for (unsigned int k = 0; k < n_discs; ++k)
      {
        auto                q = p;
        solid::Placement<2> place;
        place.position  = Point<2>(0.24 * (k % 4) + 0.01 * u(random),
                                  0.24 * (k / 4) + 0.01 * u(random));
        place.angles[0] = 3. * u(random);
        q.placement     = {place};
        discs.push_back(std::make_unique<solid::Solid<2>>(q));
        // a random displacement, so that no two surfaces are alike
        Vector<double> d(discs.back()->displacement().size());
        for (auto &x : d)
          x = 0.005 * u(random);
        discs.back()->set_displacement(d);
      }
    return discs;
  }

  std::vector<std::unique_ptr<physics::InteractionTerm<2>>>
  make_terms(const std::string &terms, const std::string &sections)
  {
    const std::string text = "subsection Interactions\n set Terms = " + terms
                             + "\n" + sections + "end\n";
    ParameterHandler prm;
    physics::InteractionParameters::declare_parameters(prm, text);
    ifem::parse_parameters(prm, text, "test", {});
    physics::InteractionParameters p;
    p.parse_parameters(prm);
    return p.create_terms<2>(prm, disc_names());
  }

  std::string
  morse(const std::string &label, const std::string &pairs)
  {
    return " subsection " + label + "\n  set Pairs = " + pairs
           + "\n  set Surface energy = 1\n  set Zero force length = 0.02\n"
             "  set Scaling factor = 30\n  set Cut-off radius = 0.1\n end\n";
  }

  struct Views
  {
    explicit Views(const std::vector<std::unique_ptr<solid::Solid<2>>> &s)
    {
      for (const auto &d : s)
        {
          surfaces.push_back(d->surface_quadrature());
          x.push_back(d->current_positions());
          v.emplace_back(d->n_nodes());
        }
      for (unsigned int i = 0; i < s.size(); ++i)
        views.push_back({names[i], x[i], v[i], surfaces[i]});
    }
    std::vector<std::string>                 names = disc_names();
    std::vector<solid::SurfaceQuadrature<2>> surfaces;
    std::vector<std::vector<Point<2>>>       x;
    std::vector<std::vector<Tensor<1, 2>>>   v;
    std::vector<physics::SolidView<2>>       views;
  };

  using Forces = std::vector<std::vector<Tensor<1, 2>>>;

  Forces
  zero_forces(const Views &v)
  {
    Forces f;
    for (const auto &x : v.x)
      f.emplace_back(x.size());
    return f;
  }

  /** max |f - g| and max |f|. */
  std::pair<double, double>
  difference(const Forces &f, const Forces &g)
  {
    double diff = 0, size = 0;
    for (unsigned int s = 0; s < f.size(); ++s)
      for (unsigned int a = 0; a < f[s].size(); ++a)
        {
          diff = std::max(diff, (f[s][a] - g[s][a]).norm());
          size = std::max(size, f[s][a].norm());
        }
    return {diff, size};
  }

  void
  test_one_tree()
  {
    const auto  discs = make_discs();
    const Views views(discs);

    const auto   all   = make_terms("morse", morse("morse", "all"));
    Forces       f_all = zero_forces(views);
    const double e_all = all.front()->add_nodal_forces(views.views, 0., f_all);
    const auto  &potential
      = dynamic_cast<const physics::SurfacePairPotential<2> &>(*all.front());
    Forces       f_pair = zero_forces(views);
    const double e_pair
      = potential.add_nodal_forces_per_pair(views.views, f_pair);

    // the sum of one term per pair
    std::string  list, sections;
    unsigned int n_pairs = 0;
    for (unsigned int a = 1; a <= n_discs; ++a)
      for (unsigned int b = a + 1; b <= n_discs; ++b, ++n_pairs)
        {
          const std::string label = "p" + std::to_string(n_pairs);
          list += (list.empty() ? "" : ", ") + label + ":morse";
          sections += morse(label,
                            "disc_" + std::to_string(a) + ":disc_"
                              + std::to_string(b));
        }
    const auto each  = make_terms(list, sections);
    Forces     f_sum = zero_forces(views);
    double     e_sum = 0;
    for (const auto &t : each)
      e_sum += t->add_nodal_forces(views.views, 0., f_sum);

    const auto   group   = make_terms("morse", morse("morse", "disc:disc"));
    Forces       f_group = zero_forces(views);
    const double e_group
      = group.front()->add_nodal_forces(views.views, 0., f_group);

    const auto [d_pair, size]  = difference(f_all, f_pair);
    const auto   d_sum         = difference(f_all, f_sum).first;
    const auto   d_group       = difference(f_all, f_group).first;
    unsigned int n_interacting = 0;
    for (const auto &t : each)
      {
        Forces f = zero_forces(views);
        if (t->add_nodal_forces(views.views, 0., f) != 0.)
          ++n_interacting;
      }
    std::cout << "10 discs, " << n_pairs << " pairs, " << n_interacting
              << " within the cut-off; energy " << e_all << "; max |f| " << size
              << std::endl;
    std::cout << "one tree vs per pair: |dE|/|E| "
              << std::abs(e_all - e_pair) / std::abs(e_all)
              << ", max |df| / max |f| " << d_pair / size << std::endl;
    std::cout << "one tree vs 45 one-pair terms: |dE|/|E| "
              << std::abs(e_all - e_sum) / std::abs(e_all)
              << ", max |df| / max |f| " << d_sum / size << std::endl;
    ifem_tests::check("pairs interact", n_interacting >= 12 && size > 0);
    ifem_tests::check("per pair: energy",
                      std::abs(e_all - e_pair) <= 1e-13 * std::abs(e_all));
    ifem_tests::check("per pair: forces", d_pair <= 1e-13 * size);
    ifem_tests::check("sum of pairs: energy",
                      std::abs(e_all - e_sum) <= 1e-13 * std::abs(e_all));
    ifem_tests::check("sum of pairs: forces", d_sum <= 1e-13 * size);
    ifem_tests::check("disc:disc is all", e_group == e_all && d_group == 0.);

    // disc:disc_3: the nine pairs with disc_3
    const auto  with3 = make_terms("morse", morse("morse", "disc:disc_3"));
    const auto &p3
      = dynamic_cast<const physics::SurfacePairPotential<2> &>(*with3.front());
    bool ok = p3.pairs().size() == n_discs - 1;
    for (const auto &[a, b] : p3.pairs())
      ok = ok && (a == 2 || b == 2) && a != b;
    std::cout << "disc:disc_3: " << p3.pairs().size() << " pairs" << std::endl;
    ifem_tests::check("disc:disc_3 pairs each copy with disc_3", ok);
  }

  void
  test_labels()
  {
    const auto terms
      = make_terms("near:morse, far:morse",
                   morse("near", "disc_1:disc_2") + morse("far", "disc:disc"));
    const auto &near
      = dynamic_cast<const physics::SurfacePairPotential<2> &>(*terms[0]);
    const auto &far
      = dynamic_cast<const physics::SurfacePairPotential<2> &>(*terms[1]);
    std::cout << "near:morse, far:morse: " << near.pairs().size() << " and "
              << far.pairs().size() << " pairs" << std::endl;
    ifem_tests::check("two morse terms by labels",
                      terms.size() == 2 && near.pairs().size() == 1
                        && far.pairs().size() == 45);
    const auto refused = [](const std::string &terms,
                            const std::string &sections,
                            const std::string &expected) {
      std::string what;
      try
        {
          make_terms(terms, sections);
        }
      catch (const InputError &e)
        {
          what = e.what();
        }
      std::cout << "refused: " << what << std::endl;
      ifem_tests::check("'" + terms + "' refused naming " + expected,
                        what.find(expected) != std::string::npos);
    };
    std::string bad = morse("far", "disc:disc");
    bad.replace(bad.find("Cut-off radius = 0.1"), 20, "Cut-off radius = 0.01");
    refused("near:morse, far:morse",
            morse("near", "all") + bad,
            "Interactions/far/Cut-off radius");
    refused("morse, morse", morse("morse", "all"), "'morse' is named twice");
    refused("a:morse, a:spring", morse("a", "all"), "'a' is named twice");
    refused("morse", morse("morse", "rbc:rbc"), "'rbc' is not one of");
    refused("morse",
            morse("morse", "disc:disc, disc_1:disc_2"),
            "is named twice");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test_one_tree();
  test_labels();
  return ifem_tests::exit_code();
}
