// The cost of a surface pair potential over many solids (doc/benchmarks.md,
// "Many cells"): N copies of a disc (R = 0.1, Q1, 2 refinements: 16
// boundary faces, 32 surface points) on a square lattice with gaps of
// 0.02 below the cut-off 0.05, morse with `Pairs = all`. Per N: the wall
// time of one evaluation with one tree over all surface points
// (add_nodal_forces) and pair by pair with a tree per solid
// (add_nodal_forces_per_pair), and of the N surface quadratures the driver
// builds per evaluation (Solid::surface_quadrature()). The two searches
// must agree (1e-12); the times decide nothing.
// Run: build/tests/physics/test_physics_pair_search_benchmark [N ...]
#include <ifem/base/parameters.h>
#include <ifem/physics/surface_potentials.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace ifem;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::vector<unsigned int>        counts = {1, 10, 100, 1000};
  if (argc > 1)
    {
      counts.clear();
      for (int i = 1; i < argc; ++i)
        counts.push_back(std::stoi(argv[i]));
    }
  const std::string solid_text
    = "subsection Mesh\n set Grid generator = hyper_ball\n set Grid "
      "arguments = 0, 0 : 0.1 : false\n set Global refinements = 2\nend\n";
  ParameterHandler solid_prm;
  solid::Solid<2>::declare_parameters(solid_prm);
  ifem::parse_parameters(solid_prm, solid_text, "benchmark", {});
  solid::SolidParameters<2> sp;
  sp.parse_parameters(solid_prm);
  const solid::Solid<2> disc(sp);

  const unsigned int n_max = *std::max_element(counts.begin(), counts.end());
  std::vector<std::string> names;
  for (unsigned int k = 1; k <= n_max; ++k)
    names.push_back("disc_" + std::to_string(k));

  const std::string text = "subsection Interactions\n set Terms = morse\n "
                           "subsection morse\n  set Pairs = all\n  set "
                           "Surface energy = 1\n  set Zero force length = "
                           "0.01\n  set Scaling factor = 30\n  set Cut-off "
                           "radius = 0.05\n end\nend\n";

  std::cout << "cells | surface points | one tree (s) | per pair (s) | "
               "surface quadratures (s) | max |f1 - f2| / max |f|"
            << std::endl;
  for (const unsigned int n : counts)
    {
      std::vector<std::string> these(names.begin(), names.begin() + n);
      ParameterHandler         prm;
      physics::InteractionParameters::declare_parameters(prm, text);
      ifem::parse_parameters(prm, text, "benchmark", {});
      physics::InteractionParameters ip;
      ip.parse_parameters(prm);
      const auto  terms = ip.create_terms<2>(prm, these);
      const auto &term
        = dynamic_cast<const physics::SurfacePairPotential<2> &>(*terms[0]);

      // the copies on a lattice, 0.22 apart
      const unsigned int side = std::ceil(std::sqrt(double(n)));
      std::vector<solid::SurfaceQuadrature<2>> surfaces;
      std::vector<std::vector<Point<2>>>       x;
      std::vector<std::vector<Tensor<1, 2>>>   v;
      const auto                               s0 = disc.surface_quadrature();
      const auto                               x0 = disc.current_positions();
      for (unsigned int k = 0; k < n; ++k)
        {
          const Tensor<1, 2> shift({0.22 * (k % side), 0.22 * (k / side)});
          surfaces.push_back(s0);
          for (auto &p : surfaces.back().points)
            p += shift;
          x.push_back(x0);
          for (auto &p : x.back())
            p += shift;
          v.emplace_back(x0.size());
        }
      std::vector<physics::SolidView<2>> views;
      for (unsigned int k = 0; k < n; ++k)
        views.push_back({these[k], x[k], v[k], surfaces[k]});

      const auto zero = [&]() {
        std::vector<std::vector<Tensor<1, 2>>> f;
        for (unsigned int k = 0; k < n; ++k)
          f.emplace_back(x0.size());
        return f;
      };
      auto         f1 = zero(), f2 = zero();
      unsigned int repeats = std::max(1u, 2000u / std::max(n, 1u));
      Timer        timer;
      for (unsigned int r = 0; r < repeats; ++r)
        {
          f1 = zero();
          term.add_nodal_forces(views, 0., f1);
        }
      const double t_tree = timer.wall_time() / repeats;
      timer.restart();
      const unsigned int pair_repeats = n >= 1000 ? 1 : repeats;
      for (unsigned int r = 0; r < pair_repeats; ++r)
        {
          f2 = zero();
          term.add_nodal_forces_per_pair(views, f2);
        }
      const double t_pair = timer.wall_time() / pair_repeats;
      timer.restart();
      for (unsigned int k = 0; k < n; ++k)
        disc.surface_quadrature();
      const double t_quadrature = timer.wall_time();
      double       diff = 0, size = 0;
      for (unsigned int k = 0; k < n; ++k)
        for (unsigned int a = 0; a < f1[k].size(); ++a)
          {
            diff = std::max(diff, (f1[k][a] - f2[k][a]).norm());
            size = std::max(size, f1[k][a].norm());
          }
      std::cout << std::setprecision(3) << n << " | " << n * s0.size() << " | "
                << t_tree << " | " << t_pair << " | " << t_quadrature << " | "
                << (size > 0 ? diff / size : 0.) << std::endl;
      ifem_tests::check("the searches agree", diff <= 1e-12 * size);
    }
  return ifem_tests::exit_code();
}
