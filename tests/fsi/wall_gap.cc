// The wall potential in the FSI driver: a stiff disc (radius R = 0.15,
// shear modulus 1e4) in viscous fluid (mu = 0.5, Re ~ 0.1), pushed toward
// a wall by FSI/Gravity (200, on rho_s - rho_f = 1), comes to rest at the
// gap where the wall's force balances its weight W = (rho_s - rho_f) g A_0
// (A_0 the disc mesh's reference area). The wall is `spring` with the rest
// length at the cut-off r_c = 0.3: the force per reference area
// k (r_c - g) along the unit vector from the wall. The expected gap is
// computed independently of the term's code: the force on the circle of
// radius R,
//   F(c) = int k (r_c - g(theta)) n(theta) R dtheta (g < r_c),
// by the midpoint rule (2e4 points); k is chosen so that F_y = W at the
// gap delta* = 0.2 (bisection on F_y(delta) = W gives it back). The disc
// starts at gap 0.32, above the cut-off; implicit coupling, dt = 0.04,
// 40 steps.
// - channel: the unit square, 32 x 32 cells, periodic in x, no-slip at
//   y = 0 and 1, the wall the bottom (id 2; g = y, n = e_y);
// - circle: the unit disc (hyper_ball, 3 refinements and FSI/Refinement
//   levels near solids = 2 every 5 steps, so the wall term gets the
//   refined boundary), the wall its boundary (g = 1 - |x|, n = -x/|x|),
//   pushed radially.
// The gap is above the kernel's reach (2 c h ~ 0.08), so no force is
// spread onto the walls' constrained DoFs. Asserted: the disc came toward
// the wall and stopped (its centre moved by < 1e-3 delta* over the last
// 10 steps); the gap of its centre within 1.5 % of delta*; the wall's
// force on the final surface (the solid's own surface quadrature) within
// 3 % of W; the centre on the symmetry line to 2e-3 of the motion (1
// rank: 3e-6 and 1e-7; 2 ranks: 1e-8 and 1.2e-4, the partition's round-off
// through the Newton tolerance 1e-8 and the refinement). Measured: channel
// gap 0.1984 (-0.8 %), force 1.020 W; circle 0.1986 (-0.7 %), 1.014 W.
// The force exceeds W by the IFEM coupling's error at the kernel's
// scale, which falls with h (1.065 W on a 16 x 16 channel, gap -2.2 %);
// the disc's polygon (32 faces: its points up to 7e-4 inside the circle,
// the perimeter 0.16 % short) and its compression under the load
// (the lowest point 1.3e-3 above the centre minus R) add a few 1e-3.
#include <ifem/fsi/fsi_problem.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  struct Case
  {
    std::string name;
    double      radius, cutoff, gap, start_gap;
    /** g and n of a point x (the wall's distance and direction). */
    std::function<double(const Point<2> &, Tensor<1, 2> &)> wall;
    /** The centre of the disc at gap delta (on the y axis / at x 0.5). */
    std::function<Point<2>(double)> centre;
    std::string                     fluid_text;
  };

  /** F_y / k of the spring wall on the circle of radius R at @p c. */
  double
  unit_force(const Case &c, const Point<2> &centre)
  {
    const unsigned int n = 20000;
    double             f = 0;
    for (unsigned int i = 0; i < n; ++i)
      {
        const double   theta = 2. * M_PI * (i + 0.5) / n;
        const Point<2> x
          = centre + c.radius * Point<2>(std::cos(theta), std::sin(theta));
        Tensor<1, 2> normal;
        const double g = c.wall(x, normal);
        if (g < c.cutoff)
          f += (c.cutoff - g) * normal[1] * c.radius * 2. * M_PI / n;
      }
    return f;
  }

  /** The gap where k F_y = W, by bisection on (0, r_c). */
  double
  balance_gap(const Case &c, const double k, const double weight)
  {
    double lo = 1e-6, hi = c.cutoff;
    for (unsigned int i = 0; i < 60; ++i)
      {
        const double mid = 0.5 * (lo + hi);
        if (k * unit_force(c, c.centre(mid)) > weight)
          lo = mid;
        else
          hi = mid;
      }
    return 0.5 * (lo + hi);
  }

  Case
  channel()
  {
    Case c{"channel", 0.15, 0.3, 0.2, 0.32, {}, {}, {}};
    c.wall = [](const Point<2> &x, Tensor<1, 2> &n) {
      n = Tensor<1, 2>({0., 1.});
      return x[1];
    };
    c.centre = [r = c.radius](const double d) { return Point<2>(0.5, d + r); };
    c.fluid_text
      = R"(
subsection Mesh
  set Grid generator = hyper_cube
  set Grid arguments = 0 : 1 : true
  set Global refinements = 5
end
subsection Boundary conditions
  subsection Boundary condition 0
    set Boundary ids = 0
    set Type = periodic
    set Periodic boundary id = 1
    set Periodic direction = 0
  end
  subsection Boundary condition 1
    set Boundary ids = 2, 3
    set Type = noslip
  end
end
)"
        + ifem_tests::box_solver_output_text("0.5, 0.96875",
                                             "output-wall-gap-channel",
                                             "A");
    return c;
  }

  Case
  circle()
  {
    Case c{"circle", 0.15, 0.3, 0.2, 0.32, {}, {}, {}};
    c.wall = [](const Point<2> &x, Tensor<1, 2> &n) {
      n = -x / x.norm();
      return 1. - x.norm();
    };
    c.centre
      = [r = c.radius](const double d) { return Point<2>(0., -(1. - d - r)); };
    c.fluid_text = R"(
subsection Mesh
  set Grid generator = hyper_ball
  set Grid arguments = 0, 0 : 1 : false
  set Global refinements = 3
end
subsection Boundary conditions
  subsection Boundary condition 0
    set Boundary ids = 0
    set Type = noslip
  end
end
)" + ifem_tests::box_solver_output_text("0, 0", "output-wall-gap-circle", "A");
    return c;
  }

  const double viscosity = 0.5, gravity = 200, dt = 0.04, end_time = 1.6;

  std::string
  text(const Case &c, const double k)
  {
    const Point<2>     x0 = c.centre(c.start_gap);
    std::ostringstream t;
    t << std::setprecision(17) << R"(
set Problem type = fsi
set Dimension = 2
subsection Physical properties
  set Density = 1
  set Viscosity = )"
      << viscosity << R"(
end
subsection Time stepping
  set Scheme = bdf1
  set Time step = )"
      << dt << R"(
  set End time = )"
      << end_time << "\nend\n"
      << c.fluid_text << R"(
subsection A
  subsection Mesh
    set Grid generator = hyper_ball
    set Grid arguments = )"
      << x0[0] << ", " << x0[1] << " : " << c.radius << R"( : false
    set Global refinements = 3
  end
  subsection Solid
    set Material = neo-Hookean
    set Shear modulus = 1e4
    set Poisson ratio = 0.3
    set Density = 2
  end
end
subsection Interactions
  set Terms = wall
  subsection wall
    set Boundary ids = )"
      << (c.name == "channel" ? "2" : "0") << R"(
    set Potential = spring
    set Stiffness = )"
      << k << "\n    set Cut-off radius = " << c.cutoff << "\n  end\nend\n";
    return t.str();
  }

  void
  run(const Case &c)
  {
    // W with the disc mesh's area: a solid built alone from the same text
    double area;
    {
      ParameterHandler prm;
      auto problem = ifem_tests::make_fsi_problem<2>(prm, text(c, 1.), {});
      area         = problem->get_solid(0).reference_volume();
    }
    const double weight = gravity * area; // rho_s - rho_f = 1
    const double k      = weight / unit_force(c, c.centre(c.gap));
    const double check  = balance_gap(c, k, weight);

    ParameterHandler prm;
    const auto       problem = ifem_tests::run_quietly<2>(
      prm,
      text(c, k),
      {{"FSI/Coupling scheme", "implicit"},
             {"Nonlinear solver/Tolerance", "1e-8"},
             {"Stabilization/Tau state", "extrapolated"},
             {"FSI/Gravity", "0, " + std::to_string(-gravity)},
             {"FSI/Refinement levels near solids", c.name == "circle" ? "2" : "0"},
             {"FSI/Refinement interval", "5"}});
    // the wall's force on the final surface, by the solid's own quadrature
    double wall_force = 0, lowest = 1e9;
    {
      const auto q = problem->get_solid(0).surface_quadrature();
      for (unsigned int p = 0; p < q.size(); ++p)
        {
          Tensor<1, 2> normal;
          const double g = c.wall(q.points[p], normal);
          lowest         = std::min(lowest, g);
          if (g < c.cutoff)
            wall_force += k * (c.cutoff - g) * normal[1] * q.weights[p];
        }
    }
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    std::cout << "wall force on the final surface " << wall_force
              << ", lowest surface point gap " << lowest << std::endl;
    auto columns = ifem_tests::read_csv(
      (c.name == "channel" ? std::string("output-wall-gap-channel")
                           : std::string("output-wall-gap-circle"))
      + "/statistics.csv");
    const auto &x      = columns["A_x"];
    const auto &y      = columns["A_y"];
    const auto  n      = y.size();
    const auto  gap_of = [&](const double cx, const double cy) {
      return c.name == "channel" ? cy - c.radius
                                  : 1. - Point<2>(cx, cy).norm() - c.radius;
    };
    const double gap    = gap_of(x[n - 1], y[n - 1]);
    const double gap_0  = gap_of(x[0], y[0]);
    const double motion = std::abs(gap - gap_of(x[n - 11], y[n - 11]));
    const double x_mid  = c.name == "channel" ? 0.5 : 0.;
    double       x_off  = 0;
    for (const double xi : x)
      x_off = std::max(x_off, std::abs(xi - x_mid));
    std::cout << c.name << ": W = " << weight << ", k = " << k
              << ", expected gap " << c.gap << " (bisection " << check
              << "), gap " << gap_0 << " -> " << gap << " in " << n - 1
              << " steps, last 10 steps moved " << motion
              << ", |x - x_mid| <= " << x_off << std::endl;
    ifem_tests::check(c.name + ": the disc came toward the wall",
                      gap_0 - gap > 0.5 * (c.start_gap - c.gap));
    ifem_tests::check(c.name + ": at rest (last 10 steps < 1e-3 delta*)",
                      motion < 1e-3 * c.gap);
    ifem_tests::check_close(c.name + ": the gap where the wall balances W",
                            gap,
                            c.gap,
                            1.5e-2 * c.gap);
    ifem_tests::check_close(c.name
                              + ": the wall's force on the final surface "
                                "balances W",
                            wall_force,
                            weight,
                            3e-2 * weight);
    ifem_tests::check_close(c.name + ": on the symmetry line",
                            x_off,
                            0.,
                            2e-3 * (c.start_gap - c.gap));
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                which = argc > 1 ? argv[1] : "channel";
  try
    {
      run(which == "circle" ? circle() : channel());
    }
  catch (const std::exception &e)
    {
      std::cerr << "exception: " << e.what() << std::endl;
      return 2;
    }
  return ifem_tests::exit_code();
}
