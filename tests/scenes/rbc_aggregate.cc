// A four-cell aggregate in shear (prm/rbc_aggregate_shear.prm, 2d; the
// paper's Fig. 12): four Evans-Fung red blood cells start as a rouleau
// between walls moving at -+U_0, with the Morse potential between them.
//   rbc_aggregate PRM [--rate R] [--strain S] [--strain-step s]
//                     [--clusters N] [--min-clusters N] [--window-from W]
//                     [--every e] [--potential-only 1] [--set ...]
// checks first that the .prm's pair potential is the membrane potential of
// Zhang, Johnson & Popel (J. Biomech. 41 (2008) 47): for a flat membrane
// at the gap g the pair energy integrated along the other membrane,
// E(g) = int (phi(sqrt(s^2 + g^2)) - phi(r_c)) ds, |s| < sqrt(r_c^2 - g^2),
// must have its minimum at their r_0 = 0.49 um with their depth D_Z = 3e-3
// pN/um (both to 1e-3); with --potential-only that is all. Then it runs
// the scene at the shear rate R (1/s; the walls at -+R H / 2) to the
// strain R t = S (default 6) with the time step min(s / R, the .prm's) (s
// default 1/40), prints the column rbc_clusters every e of strain (default
// 0.5) and checks it over the strain window [W, S] (W default S: the last
// value): `--clusters N` exactly N at every step of the window,
// `--min-clusters N` at least N at some step of it (a split rouleau may
// close up again while its cells slide along each other).
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  /** Zhang, Johnson & Popel's membrane potential: r_0 (um), D_Z (pN/um). */
  constexpr double zjp_gap   = 0.49;
  constexpr double zjp_depth = 3e-3;

  struct Morse
  {
    double D, r0, beta, rc;

    double
    phi(const double r) const
    {
      const double e = std::exp(beta * (r0 - r));
      return D * (e * e - 2 * e);
    }

    /** E(g): 3-point Gauss on 4000 panels of |s| < sqrt(r_c^2 - g^2). */
    double
    flat_energy(const double g) const
    {
      const unsigned int n = 4000;
      const double       S = std::sqrt(rc * rc - g * g), h = 2 * S / n;
      const double       x[3]  = {-std::sqrt(0.6), 0., std::sqrt(0.6)};
      const double       w[3]  = {5. / 9, 8. / 9, 5. / 9};
      const double       shift = phi(rc);
      double             sum   = 0;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int q = 0; q < 3; ++q)
          {
            const double s = -S + h * (i + (x[q] + 1) / 2);
            sum += w[q] * h / 2 * (phi(std::sqrt(s * s + g * g)) - shift);
          }
      return sum;
    }

    /** The gap of least E, by golden section on [0.05, r_c / 2]. */
    double
    flat_minimum() const
    {
      const double ratio = (std::sqrt(5.) - 1) / 2;
      double       a = 0.05, b = rc / 2;
      while (b - a > 1e-7)
        {
          const double c = b - ratio * (b - a), d = a + ratio * (b - a);
          if (flat_energy(c) < flat_energy(d))
            b = d;
          else
            a = c;
        }
      return (a + b) / 2;
    }
  };

  Morse
  read_morse(ParameterHandler &prm)
  {
    prm.enter_subsection("Interactions");
    prm.enter_subsection("morse");
    const Morse m{prm.get_double("Surface energy"),
                  prm.get_double("Zero force length"),
                  prm.get_double("Scaling factor"),
                  prm.get_double("Cut-off radius")};
    prm.leave_subsection();
    prm.leave_subsection();
    return m;
  }

  using ifem_tests::box_height;
  using ifem_tests::option;
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    {
      std::cerr << "usage: rbc_aggregate PRM [--rate R] [--strain S] "
                   "[--strain-step s] [--clusters N] [--min-clusters N] "
                   "[--window-from W] [--every e] [--set ...]"
                << std::endl;
      return 1;
    }
  const bool   root    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  auto         options = ifem_tests::parse_options(argc, argv);
  const double strain  = option(options, "--strain", 6.);
  const double strain_step = option(options, "--strain-step", 1. / 40);
  const double every       = option(options, "--every", 0.5);

  // The .prm as the run would read it, for the potential, H and dt.
  ParameterHandler given;
  ifem_tests::read_fsi_parameters(argv[1], options.overrides, given);

  const Morse  morse = read_morse(given);
  const double g_min = morse.flat_minimum();
  const double depth = -morse.flat_energy(g_min);
  if (root)
    std::cout << std::setprecision(5)
              << "flat membranes: E minimal at g = " << g_min
              << " um (Zhang et al. " << zjp_gap << "), depth " << depth
              << " pN/um (" << zjp_depth << ")" << std::endl;
  ifem_tests::check_close("minimum gap (um)", g_min, zjp_gap, 1e-3 * zjp_gap);
  ifem_tests::check_close("depth / D_Z", depth / zjp_depth, 1., 1e-3);
  // the two profiles, for doc/blood_scenes.md
  const Morse zjp{zjp_depth, zjp_gap, morse.beta, morse.rc};
  if (root)
    std::cout << "ifem's morse with r0 = " << zjp_gap
              << ": E minimal at g = " << zjp.flat_minimum() << " um"
              << std::endl;
  if (root)
    for (const double g : {0.3, 0.4, 0.6, 0.8, 1.0, 1.5})
      std::cout << "g = " << g
                << ": E / D_Z = " << morse.flat_energy(g) / zjp_depth
                << ", phi_Z / D_Z = " << zjp.phi(g) / zjp_depth << std::endl;
  if (!options["--potential-only"].empty())
    return ifem_tests::exit_code();

  given.enter_subsection("Time stepping");
  const double prm_dt = given.get_double("Time step");
  given.leave_subsection();
  const double rate  = option(options, "--rate", 0.25);
  const double H     = box_height(given);
  const double U0    = rate * H / 2;
  const double dt    = std::min(prm_dt, strain_step / rate);
  const auto   shear = ifem_tests::shear_overrides(U0, dt, strain / rate);
  options.overrides.insert(options.overrides.end(), shear.begin(), shear.end());
  if (root)
    std::cout << "gammadot = " << rate << " 1/s, U_0 = " << U0
              << " um/s, dt = " << dt << " s, to gammadot t = " << strain
              << std::endl;

  const auto c = ifem_tests::run_prm_file(argv[1], options.overrides, true);
  if (!root || c.empty())
    return ifem_tests::exit_code();

  const auto &time     = ifem_tests::csv_column(c, "time");
  const auto &clusters = ifem_tests::csv_column(c, "rbc_clusters");
  double      next     = 0;
  for (unsigned int k = 0; k < time.size(); ++k)
    if (rate * time[k] >= next - 1e-9 || k + 1 == time.size())
      {
        std::cout << "gammadot t = " << std::setw(6) << rate * time[k]
                  << "  t = " << std::setw(8) << time[k]
                  << "  clusters = " << clusters[k] << std::endl;
        next += every;
      }
  const double final_strain = rate * time.back();
  ifem_tests::check_close("final strain",
                          final_strain,
                          strain,
                          1e-6 + 0.01 * strain);
  const double window = option(options, "--window-from", strain);
  double       fewest = 1e300, most = 0;
  for (unsigned int k = 0; k < time.size(); ++k)
    if (rate * time[k] >= window - 1e-9 || k + 1 == time.size())
      {
        fewest = std::min(fewest, clusters[k]);
        most   = std::max(most, clusters[k]);
      }
  std::cout << "clusters over gammadot t in [" << window << ", " << final_strain
            << "]: " << fewest << " to " << most << std::endl;
  for (const auto &n : options["--clusters"])
    ifem_tests::check("exactly " + n + " clusters over the window ("
                        + std::to_string(int(fewest)) + " to "
                        + std::to_string(int(most)) + ")",
                      fewest == std::stod(n) && most == std::stod(n));
  for (const auto &n : options["--min-clusters"])
    ifem_tests::check("at least " + n + " clusters in the window (at most "
                        + std::to_string(int(most)) + ")",
                      most >= std::stod(n));
  return ifem_tests::exit_code();
}
