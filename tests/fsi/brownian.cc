// Equipartition of a rigid disc (sphere with `3d`: 16^3, the same radius)
// in fluctuating hydrodynamics (`Brownian
// motion`, doc/brownian.md, "Equipartition"): a neutrally buoyant rigid
// disc (radius 0.15) in a doubly periodic unit box of fluid at rest (32 x
// 32, BDF1, explicit coupling, rho = 1, mu = 1 so that the disc's velocity
// decorrelates within a few steps, dt = 0.01), k_B T = 1e-8 so that the
// disc moves far less than a cell (the system is linear).
//   The expectation is ifem's own discrete one: BDF1 with a noise whose
//   covariance is 2 k_B T K / dt (K the viscous matrix) has the stationary
//   covariance k_B T (M + dt K / 2)^-1, and the random stress conserves the
//   total momentum M_box U, so
//     <V_x^2> = k_B T (1 / m_S - 1 / M_box),
//   where m_S = J / V_1 is the disc's impulse mass of one BDF1 step of
//   dt/2 from rest under a force impulse J on the disc (the disc's mass
//   plus its added mass in the box, measured here by that step).
//   Arguments N [tolerance [mu [3d]]]: N steps; <m_p |V|^2 / dim> against
//     k_B T m_p (1/m_S - 1/M_box) within 4 standard errors (block averages
//     of 100 steps) and the given relative tolerance; a third argument
//     replaces mu.
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  const double dt = 0.01, kT = 1e-8, radius = 0.15;
  double       viscosity = 1.;

  /** "a, a" (2d) or "a, a, a" (3d). */
  std::string
  repeated(const std::string &a, const unsigned int dim)
  {
    return dim == 2 ? a + ", " + a : a + ", " + a + ", " + a;
  }

  /** The periodic box's `Boundary conditions`: periodic in every
      direction (3d: ifem_tests::doubly_periodic_text() plus z). */
  std::string
  periodic_text(const unsigned int dim)
  {
    std::string text = ifem_tests::doubly_periodic_text();
    if (dim == 3)
      text.insert(text.rfind("end"), R"(  subsection Boundary condition 2
    set Boundary ids = 4
    set Type = periodic
    set Periodic boundary id = 5
    set Periodic direction = 2
  end
)");
    return text;
  }

  std::string
  scene_text(const unsigned int dim,
             const std::string &output,
             const double       time_step,
             const double       end_time,
             const double       temperature,
             const std::string &gravity) // empty: none, rho_s = rho_f
  {
    std::ostringstream s;
    s << std::setprecision(17) << R"(
set Problem type = fsi
set Dimension = )"
      << dim << R"(
subsection Physical properties
  set Density = 1
  set Viscosity = )"
      << viscosity << R"(
end
subsection Brownian motion
  set Temperature = )"
      << temperature << R"(
  set Boltzmann constant = 1
  set Seed = 20241218
end
subsection Time stepping
  set Scheme = bdf1
  set Time step = )"
      << time_step << R"(
  set End time = )"
      << end_time << R"(
end
subsection Mesh
  set Grid generator = hyper_cube
  set Grid arguments = 0 : 1 : true
  set Global refinements = )"
      << (dim == 2 ? 5 : 4) << R"(
end
)" << periodic_text(dim)
      << R"(subsection Pressure reference
  set Point = )"
      << repeated("0", dim) << R"(
  set Value = 0
end
subsection Output
  set Output directory = )"
      << output << R"(
  set Write fields = false
end
subsection FSI
  set Solids = disc
  set Rigid solids = disc
  set Coupling scheme = explicit
  set Gravity = )"
      << (gravity.empty() ? repeated("0", dim) : gravity) << R"(
end
subsection Stabilization
  set Tau state = extrapolated
end
subsection Nonlinear solver
  set Tolerance = 1e-14
  set Max iterations = 10
end
subsection Linear solver
  set Method = direct
  set Direct solver = Amesos_Mumps
end
subsection Coupling
  set Kernel = rkpm
  set Dilation factor = 1.2
end
subsection disc
  subsection Mesh
    set Grid generator = hyper_ball
    set Grid arguments = )"
      << repeated("0.5", dim) << " : " << radius << R"( : false
    set Global refinements = )"
      << (dim == 2 ? 3 : 2) << R"(
  end
  subsection Solid
    set Material = neo-Hookean
    set Shear modulus = 100
    set Poisson ratio = 0.3
    set Density = )"
      << (gravity.empty() ? 1 : 2) << R"(
  end
end
)";
    return s.str();
  }

  template <int dim>
  void
  equipartition(const unsigned int n_steps, const double tolerance)
  {
    const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

    // m_S: one step of dt/2 under the force m_p g on the disc: rho_s = 2
    // rho_f and FSI/Gravity g give (rho_s - rho_f) V g, and the explicit
    // scheme's lagged excess inertia is zero in the first step from rest.
    const double g = 1e-3;
    {
      ParameterHandler prm;
      ifem_tests::run_quietly<dim>(
        prm,
        scene_text(dim,
                   "output-brownian-impulse",
                   dt / 2,
                   dt / 2,
                   0.,
                   std::to_string(g) + (dim == 2 ? ", 0" : ", 0, 0")));
    }
    double m_S = 0, m_p = 0;
    if (root)
      {
        auto c = ifem_tests::read_csv("output-brownian-impulse/statistics.csv");
        m_p    = c["disc_volume"].back(); // rho = 1
        const double J = m_p * g * dt / 2;
        m_S            = J / c["disc_vx"].back();
        std::cout << "impulse mass m_S / m_p = " << std::setprecision(4)
                  << m_S / m_p << std::endl;
      }

    {
      ParameterHandler prm;
      ifem_tests::run_quietly<dim>(prm,
                                   scene_text(dim,
                                              "output-brownian-equipartition",
                                              dt,
                                              n_steps * dt,
                                              kT,
                                              ""));
    }
    if (!root)
      return;
    auto c
      = ifem_tests::read_csv("output-brownian-equipartition/statistics.csv");
    const std::vector<std::vector<double>> v
      = {c["disc_vx"], c["disc_vy"], dim == 3 ? c["disc_vz"] : c["disc_vx"]};
    const auto         &vx   = v[0];
    const unsigned int  skip = 100, block = 100;
    std::vector<double> blocks;
    double              sum = 0;
    unsigned int        n   = 0;
    for (unsigned int k = skip; k + block <= vx.size(); k += block)
      {
        double b = 0;
        for (unsigned int j = k; j < k + block; ++j)
          for (unsigned int d = 0; d < dim; ++d)
            b += m_p * v[d][j] * v[d][j] / dim;
        blocks.push_back(b / block / kT);
        sum += b;
        n += block;
      }
    const double mean = sum / n / kT;
    double       var  = 0;
    for (const double b : blocks)
      var += (b - mean) * (b - mean);
    const double se    = std::sqrt(var / (blocks.size() - 1) / blocks.size());
    const double M_box = 1.;
    const double expected = m_p * (1. / m_S - 1. / M_box);
    std::cout << dim << "d, " << n
              << " steps: <m_p V^2> / k_B T = " << std::setprecision(4) << mean
              << " +- " << se << " (standard error), expected " << expected
              << " (k_B T m_p (1/m_S - 1/M_box)); relative "
              << mean / expected - 1 << std::endl;
    ifem_tests::check_close("<m_p V^2> / k_B T", mean, expected, 4 * se);
    ifem_tests::check_close("<m_p V^2> / k_B T (relative)",
                            mean / expected,
                            1.,
                            tolerance);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int               n = argc > 1 ? std::stoi(argv[1]) : 2000;
  const double tolerance             = argc > 2 ? std::stod(argv[2]) : 0.05;
  if (argc > 3)
    viscosity = std::stod(argv[3]);
  if (argc > 4 && std::string(argv[4]) == "3d")
    equipartition<3>(n, tolerance);
  else
    equipartition<2>(n, tolerance);
  return ifem_tests::exit_code();
}
