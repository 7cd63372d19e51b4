// Fluctuating hydrodynamics of a rigid particle (`Brownian motion`,
// doc/brownian.md, "Equipartition" and "Diffusion"): a neutrally buoyant
// rigid disc (2d: radius 0.15 in a doubly periodic unit box of 32 x 32
// cells, dt = 0.01) or sphere (`3d`: the same radius, 12^3 cells, dt =
// 0.05) in fluid at rest (BDF1, explicit coupling, rho = 1, mu = 1 so that
// the particle's velocity decorrelates within a few steps), k_B T = 1e-8
// so that it moves far less than a cell (the system is linear).
//   Equipartition: BDF1 with a noise whose covariance is 2 k_B T K / dt (K
//   the viscous matrix) has the stationary covariance k_B T (M + dt K /
//   2)^-1, and the random stress conserves the total momentum M_box U, so
//     <V_x^2> = k_B T (1 / m_S - 1 / M_box),
//   where m_S = J / V_1 is the particle's impulse mass of one BDF1 step of
//   dt/2 from rest under a force impulse J on it (its mass plus its added
//   mass in the box, measured here by that step).
//   The mobility run also prints the rigid penalty's share of the drag's
//   power (doc/brownian.md, "The rigid penalty's fluctuation").
//   Diffusion (3d): the same system's displacement over many steps has the
//   variance 2 k_B T b t per direction for any dt, b = V / F the steady
//   mobility of the particle under a force F relative to the box's mean
//   motion (measured here by a run under gravity), so
//     D = MSD(t) / (2 t) = k_B T b;
//   b is compared with Hasimoto's periodic Stokes drag (printed, with the
//   hydrodynamic radius it implies).
//   Arguments N [tolerance [mu [3d]]]: N steps; <m_p |V|^2 / dim> against
//     k_B T m_p (1/m_S - 1/M_box) within 4 standard errors (block averages
//     of 100 steps) and the given relative tolerance; in 3d also D against
//     k_B T b (lag 10 steps) within 4 standard errors and twice the
//     tolerance; a third argument replaces mu, a fourth (2d or 3d) the
//     dimension, a fifth the time step.
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/rigid_motion.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  const double kT = 1e-8, radius = 0.15;
  double       viscosity = 1.;

  /** The time step: 2d 0.01, 3d 0.05 (both beyond the sphere's
      viscous time radius^2 / nu = 0.0225 in 3d, so that few steps
      decorrelate it). */
  double time_step_override = 0.;

  double
  time_step(const unsigned int dim)
  {
    if (time_step_override > 0)
      return time_step_override;
    return dim == 2 ? 0.01 : 0.05;
  }

  /** "a, a" (2d) or "a, a, a" (3d). */
  std::string
  repeated(const std::string &a, const unsigned int dim)
  {
    return dim == 2 ? a + ", " + a : a + ", " + a + ", " + a;
  }

  /** output-brownian-NAME-2d or -3d (the 2d and the 3d test may run at
      once). */
  std::string
  output_directory(const std::string &name, const unsigned int dim)
  {
    return "output-brownian-" + name + "-" + std::to_string(dim) + "d";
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
)"
      << (dim == 2 ? R"(  set Grid generator = hyper_cube
  set Grid arguments = 0 : 1 : true
  set Global refinements = 5
)"
                   :
                   R"(  set Grid generator = subdivided_hyper_cube
  set Grid arguments = 12 : 0 : 1 : true
)") << R"(end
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
)"
      << (dim == 3
            // the sphere moves a tiny fraction of a cell per step: the
            // Jacobian and its factorization serve over many steps
            ? "  set Relative tolerance = 1e-8\n  set Jacobian reuse = 0.5\n"
              "  set Jacobian reuse over coupling = true\n"
            : "")
      << R"(end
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

  /** The gravity of the impulse and the mobility runs (rho_s = 2 rho_f:
      the force (rho_s - rho_f) V g on the particle). */
  const double g = 1e-3;

  std::string
  gravity_text(const unsigned int dim)
  {
    return std::to_string(g) + (dim == 2 ? ", 0" : ", 0, 0");
  }

  /** Block means (blocks of @p block samples) of @p x: their mean and its
      standard error. */
  std::pair<double, double>
  block_mean(const std::vector<double> &x, const unsigned int block)
  {
    std::vector<double> means;
    for (unsigned int k = 0; k + block <= x.size(); k += block)
      {
        double b = 0;
        for (unsigned int j = k; j < k + block; ++j)
          b += x[j];
        means.push_back(b / block);
      }
    AssertThrow(means.size() > 1, ExcMessage("fewer than two blocks"));
    double mean = 0;
    for (const double b : means)
      mean += b / means.size();
    double var = 0;
    for (const double b : means)
      var += (b - mean) * (b - mean);
    return {mean, std::sqrt(var / (means.size() - 1) / means.size())};
  }

  /** m_S / m_p: one step of dt/2 from rest under the force m_p g (the
      explicit scheme's lagged excess inertia is zero in the first step
      from rest). Returns {m_S, m_p} (on rank 0). */
  template <int dim>
  std::pair<double, double>
  impulse_mass()
  {
    const double     dt = time_step(dim);
    ParameterHandler prm;
    ifem_tests::run_quietly<dim>(prm,
                                 scene_text(dim,
                                            output_directory("impulse", dim),
                                            dt / 2,
                                            dt / 2,
                                            0.,
                                            gravity_text(dim)));
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return {0., 0.};
    auto         c   = ifem_tests::read_csv(output_directory("impulse", dim)
                                  + "/statistics.csv");
    const double m_p = c["disc_volume"].back(); // rho = 1
    const double m_S = m_p * g * dt / 2 / c["disc_vx"].back();
    std::cout << "impulse mass m_S / m_p = " << std::setprecision(4)
              << m_S / m_p << std::endl;
    return {m_S, m_p};
  }

  /** The steady mobility b = V_rel / F_eff of the particle under gravity
      (20 steps from rest, T = 0): the box (mass M = 1 + m_p) accelerates
      as a whole under the net force F = m_p g; relative to its mean
      velocity P / M the particle moves at V_rel under the force F / M
      that a uniform back-force on the box's fluid leaves on it (the
      periodic problem of Hasimoto). On rank 0. */
  template <int dim>
  double
  mobility()
  {
    const double     dt = time_step(dim);
    ParameterHandler prm;
    ifem_tests::run_quietly<dim>(prm,
                                 scene_text(dim,
                                            output_directory("mobility", dim),
                                            dt,
                                            20 * dt,
                                            0.,
                                            gravity_text(dim)));
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return 0.;
    auto         c   = ifem_tests::read_csv(output_directory("mobility", dim)
                                  + "/statistics.csv");
    const double m_p = c["disc_volume"].back(), M = 1. + m_p;
    auto         relative = [&](const unsigned int k) {
      return c["disc_vx"][k] - c["momentum_x"][k] / M;
    };
    const unsigned int last = c["disc_vx"].size() - 1;
    std::cout << "steady relative velocity " << std::setprecision(6)
              << relative(last) << " (the step before " << relative(last - 1)
              << ")" << std::endl;
    // the penalty's share of the drag's power: kappa dev^2 sum w |v|^2
    // against F V_rel (kappa of Rigid penalty 100 on the solid's mesh)
    Triangulation<dim> ball;
    GridGenerator::hyper_ball(ball, Point<dim>(), radius);
    ball.refine_global(dim == 2 ? 3 : 2);
    const double kappa = ifem::fsi::rigid_penalty_coefficient(100.,
                                                              1.,
                                                              viscosity,
                                                              dt,
                                                              m_p,
                                                              ball.n_vertices(),
                                                              dim);
    const double dev   = c["disc_rigid_deviation"][last];
    const double v_lab = c["disc_vx"][last];
    std::cout << "the rigid penalty's share of the drag's power "
              << kappa * dev * dev * m_p * v_lab * v_lab
                   / (m_p * g / M * relative(last))
              << " (rigid deviation " << dev << ")" << std::endl;
    return relative(last) / (m_p * g / M);
  }

  /** Hasimoto's drag of a sphere of radius @p a in a periodic cube of side
      1, mu = viscosity (the series of Zick and Homsy 1982). */
  double
  hasimoto_drag(const double a)
  {
    return 6 * numbers::PI * viscosity * a
           / (1 - 2.837297 * a + 4.19 * a * a * a - 27.4 * std::pow(a, 6));
  }

  /** D = MSD(L dt) / (2 L dt) per direction, block means over blocks of
      @p block steps (the windows inside each block): {mean, standard
      error}. */
  template <int dim>
  std::pair<double, double>
  diffusion(std::map<std::string, std::vector<double>> &c,
            const unsigned int                          lag,
            const unsigned int                          skip,
            const unsigned int                          block)
  {
    const char         *xyz = "xyz";
    const double        dt  = time_step(dim);
    std::vector<double> d2;
    const auto         &x0 = c["disc_x"];
    for (unsigned int k = skip; k + lag < x0.size(); ++k)
      {
        double s = 0;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const auto &x = c[std::string("disc_") + xyz[d]];
            s += (x[k + lag] - x[k]) * (x[k + lag] - x[k]);
          }
        d2.push_back(s / dim / (2 * lag * dt));
      }
    return block_mean(d2, block);
  }

  template <int dim>
  void
  run(const unsigned int n_steps, const double tolerance)
  {
    const bool   root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const double dt   = time_step(dim);
    const auto [m_S, m_p] = impulse_mass<dim>();
    const double b        = mobility<dim>();
    {
      ParameterHandler prm;
      ifem_tests::run_quietly<dim>(prm,
                                   scene_text(dim,
                                              output_directory("equipartition",
                                                               dim),
                                              dt,
                                              n_steps * dt,
                                              kT,
                                              ""));
    }
    if (!root)
      return;
    auto        c = ifem_tests::read_csv(output_directory("equipartition", dim)
                                  + "/statistics.csv");
    const char *xyz          = "xyz";
    const unsigned int  skip = 100, block = 100;
    std::vector<double> e;
    for (unsigned int k = skip; k < c["disc_vx"].size(); ++k)
      {
        double s = 0;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const double v = c[std::string("disc_v") + xyz[d]][k];
            s += m_p * v * v / dim / kT;
          }
        e.push_back(s);
      }
    const auto [mean, se] = block_mean(e, block);
    const double M_box    = 1.;
    const double expected = m_p * (1. / m_S - 1. / M_box);
    std::cout << dim << "d, " << e.size() - e.size() % block
              << " steps: <m_p V^2> / k_B T = " << std::setprecision(4) << mean
              << " +- " << se << " (standard error), expected " << expected
              << " (k_B T m_p (1/m_S - 1/M_box)); relative "
              << mean / expected - 1 << std::endl;
    ifem_tests::check_close("<m_p V^2> / k_B T", mean, expected, 4 * se);
    ifem_tests::check_close("<m_p V^2> / k_B T (relative)",
                            mean / expected,
                            1.,
                            tolerance);
    if (dim != 3)
      return;

    const double zeta     = 1. / b,
                 a_volume = std::cbrt(3 * m_p / (4 * numbers::PI));
    double lo = 0.01, hi = 0.45; // the radius of Hasimoto's drag zeta
    for (unsigned int i = 0; i < 60; ++i)
      (hasimoto_drag((lo + hi) / 2) < zeta ? lo : hi) = (lo + hi) / 2;
    std::cout << "drag 1/b = " << zeta << ", Hasimoto's for a = " << radius
              << ": " << hasimoto_drag(radius) << " (ratio "
              << zeta / hasimoto_drag(radius) << "); hydrodynamic radius " << lo
              << " (the solid's volume "
              << "radius " << a_volume << ")" << std::endl;
    for (const unsigned int lag : {1u, 2u, 5u, 10u, 20u})
      {
        const auto [D, D_se] = diffusion<dim>(c, lag, skip, 2 * block);
        std::cout << "lag " << lag << ": D / (k_B T b) = " << D / (kT * b)
                  << " +- " << D_se / (kT * b) << std::endl;
      }
    // lag 10 steps (0.5 time units): the velocity's correlation has
    // decayed (MSD / (2 t) still rises from lag 1 to 5 by 40 %)
    const unsigned int lag = 10;
    const auto [D, D_se]   = diffusion<dim>(c, lag, skip, 2 * block);
    ifem_tests::check_close("D (lag 10 steps)", D, kT * b, 4 * D_se);
    ifem_tests::check_close("D / (k_B T b)", D / (kT * b), 1., 2 * tolerance);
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
  if (argc > 5)
    time_step_override = std::stod(argv[5]);
  if (argc > 4 && std::string(argv[4]) == "3d")
    run<3>(n, tolerance);
  else
    run<2>(n, tolerance);
  return ifem_tests::exit_code();
}
