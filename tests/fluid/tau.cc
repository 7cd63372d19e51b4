// The stabilization parameters against values computed by hand from the
// formulas of design.md (section 3, "Fluid").
#include <ifem/fluid/stabilization.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dealii;
using namespace ifem::fluid;
using ifem_tests::check_close;

int
main()
{
  // |u| = 2, h = 0.1, nu = 0.01, dt = 0.05:
  // (2/dt)^2 = 1600, (2|u|/h)^2 = 40^2 = 1600, (4 nu/h^2)^2 = 4^2 = 16,
  // tau = 3216^(-1/2) = 0.017633...
  check_close("tau_supg transient",
              tau_supg(2., 0.1, 0.01, 0.05),
              1. / std::sqrt(3216.),
              1e-15);
  std::cout << "tau_supg(2, 0.1, 0.01, 0.05) = "
            << tau_supg(2., 0.1, 0.01, 0.05)
            << " (hand: 1/sqrt(3216) = 0.0176336)" << std::endl;
  check_close("tau_supg transient, digits",
              tau_supg(2., 0.1, 0.01, 0.05),
              0.0176336,
              1e-7);
  // Steady: 1600 + 16 = 1616.
  check_close("tau_supg steady",
              tau_supg(2., 0.1, 0.01, 0.),
              1. / std::sqrt(1616.),
              1e-15);
  // No flow, steady: the diffusive limit h^2 / (4 nu) = 0.01 / 0.04 = 0.25.
  check_close("tau_supg diffusive limit",
              tau_supg(0., 0.1, 0.01, 0.),
              0.25,
              1e-15);
  // nu, not mu, enters: rho = 1000, mu = 1 is nu = 1e-3 -> (4e-3/1e-2)^2 =
  // 0.16; |u| = 1: (20)^2 = 400; dt = 0.1: 400. tau = 800.16^(-1/2).
  check_close("tau_supg with nu = mu/rho",
              tau_supg(1., 0.1, 1. / 1000., 0.1),
              1. / std::sqrt(800.16),
              1e-15);

  // The viscous constant c of `Tau viscous constant` (c nu/h^2)^2: c = 12
  // in the steady case above: 1600 + 12^2 = 1744.
  check_close("tau_supg with c_nu = 12",
              tau_supg(2., 0.1, 0.01, 0., 12.),
              1. / std::sqrt(1744.),
              1e-15);

  // LSIC: Re_h = |u| h / (2 nu).
  // |u| = 2, h = 0.1, nu = 0.01: Re_h = 10 > 3, z = 1: 0.5 * 0.1 * 2 = 0.1.
  check_close("tau_lsic advective", tau_lsic(2., 0.1, 0.01), 0.1, 1e-15);
  // |u| = 0.1, h = 0.1, nu = 0.01: Re_h = 0.5, z = 1/6:
  // 0.5 * 0.1 * 0.1 / 6 = 8.3333e-4.
  check_close("tau_lsic diffusive",
              tau_lsic(0.1, 0.1, 0.01),
              0.01 / 12.,
              1e-15);
  // Re_h = 3 exactly: z = 1 from both branches (continuity):
  // |u| = 0.6, h = 0.1, nu = 0.01 -> 0.5 * 0.1 * 0.6 = 0.03.
  check_close("tau_lsic at Re_h = 3", tau_lsic(0.6, 0.1, 0.01), 0.03, 1e-15);

  // Flow-direction length from the Q1 shape function gradients at the
  // centre of a cell. Unit square: grad N = (+-1/2, +-1/2).
  std::vector<Tensor<1, 2>> g(4);
  g[0] = Tensor<1, 2>({-0.5, -0.5});
  g[1] = Tensor<1, 2>({0.5, -0.5});
  g[2] = Tensor<1, 2>({-0.5, 0.5});
  g[3] = Tensor<1, 2>({0.5, 0.5});
  // u along x: sum |u.grad N| = 4 * 0.5 = 2, h = 2 * 1 / 2 = 1.
  check_close("h along x, unit square",
              flow_direction_length(Tensor<1, 2>({3., 0.}), g, std::sqrt(2.)),
              1.,
              1e-15);
  // u along the diagonal: sum = 2 / sqrt(2) = sqrt(2), h = 2/sqrt(2) =
  // sqrt(2), the diagonal.
  check_close("h along the diagonal",
              flow_direction_length(Tensor<1, 2>({1., 1.}), g, 1.),
              std::sqrt(2.),
              1e-14);
  // A 2 x 1 cell: the x-gradients halve; along x: sum = 4 * 0.25 = 1, h = 2.
  for (auto &t : g)
    t[0] *= 0.5;
  check_close("h along x, 2 x 1 cell",
              flow_direction_length(Tensor<1, 2>({0.5, 0.}), g, std::sqrt(5.)),
              2.,
              1e-15);
  // Along y in the same cell: h = 1.
  check_close("h along y, 2 x 1 cell",
              flow_direction_length(Tensor<1, 2>({0., -0.2}), g, std::sqrt(5.)),
              1.,
              1e-15);
  // No flow: the fallback, the cell diameter.
  check_close("h without flow",
              flow_direction_length(Tensor<1, 2>(), g, std::sqrt(5.)),
              std::sqrt(5.),
              0.);
  // 3d unit cube, u along z: 8 gradients with |dN/dz| = 1/4: sum = 2, h = 1.
  std::vector<Tensor<1, 3>> g3;
  for (unsigned int i = 0; i < 8; ++i)
    g3.push_back(Tensor<1, 3>({(i & 1 ? 0.25 : -0.25),
                               (i & 2 ? 0.25 : -0.25),
                               (i & 4 ? 0.25 : -0.25)}));
  check_close("h along z, unit cube",
              flow_direction_length(Tensor<1, 3>({0., 0., 2.}),
                                    g3,
                                    std::sqrt(3.)),
              1.,
              1e-15);

  std::cout << "tau checks done" << std::endl;
  return ifem_tests::exit_code();
}
