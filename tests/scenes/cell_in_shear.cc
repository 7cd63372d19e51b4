// A deformable cell in simple shear (prm/cell_in_shear.prm, 2d, and
// prm/cell_in_shear_3d.prm): a nearly incompressible neo-Hookean disc or
// sphere midway between walls moving at -+U_0. Against small-deformation
// theory for an elastic particle in Stokes flow: the Taylor deformation
// D = (L - B) / (L + B) -> Ca in 2d and (5/4) Ca in 3d, Ca = mu gammadot /
// G, and the long axis at 45 degrees to the flow (Goddard & Miller, J.
// Fluid Mech. 28 (1967) 657; doc/blood_scenes.md, section 1).
//   cell_in_shear PRM [--rtol R] [--angle-tol A] [--expect D:RTOL]
//                     [--set ...]
// runs the .prm and takes D and the inclination as their means over the
// last quarter of the run (the columns cell_taylor_deformation and
// cell_inclination); checks D within R (relative, default 0.05) of the
// theory, the inclination within A degrees (default 3) of 45, a steady
// state (D over the last quarter within 2 % of its mean), the area or
// volume kept to 1 %; each `--expect D:RTOL` checks D against the set-up's
// own value. Ca is read back from the parameters: mu, the cell's shear
// modulus, and gammadot from the wall velocities and the box height.
#include <ifem/base/parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  /** The first component of a Dirichlet velocity "ux; uy[; uz]". */
  double
  wall_velocity(ParameterHandler &prm, const std::string &condition)
  {
    prm.enter_subsection("Boundary conditions");
    prm.enter_subsection(condition);
    const std::string v = prm.get("Velocity");
    prm.leave_subsection();
    prm.leave_subsection();
    return Utilities::string_to_double(Utilities::split_string_list(v, ';')[0]);
  }

  double
  mean_of_last_quarter(const std::vector<double> &v, double &spread)
  {
    const unsigned int first
      = v.size() - std::max<std::size_t>(1, v.size() / 4);
    double mean = 0;
    for (unsigned int k = first; k < v.size(); ++k)
      mean += v[k];
    mean /= v.size() - first;
    spread = 0;
    for (unsigned int k = first; k < v.size(); ++k)
      spread = std::max(spread, std::abs(v[k] - mean));
    return mean;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    {
      std::cerr << "usage: cell_in_shear PRM [--rtol R] [--angle-tol A] "
                   "[--expect D:RTOL] [--set ...]"
                << std::endl;
      return 1;
    }
  const auto   options = ifem_tests::parse_options(argc, argv);
  const double rtol
    = options["--rtol"].empty() ? 0.05 : std::stod(options["--rtol"][0]);
  const double     angle_tol = options["--angle-tol"].empty()
                                 ? 3.
                                 : std::stod(options["--angle-tol"][0]);
  ParameterHandler prm;
  const auto       c
    = ifem_tests::run_prm_file(argv[1], options.overrides, true, &prm);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0 || c.empty())
    return ifem_tests::exit_code();

  const int dim = prm.get_integer("Dimension");
  prm.enter_subsection("Physical properties");
  const double mu = prm.get_double("Viscosity");
  prm.leave_subsection();
  prm.enter_subsection("cell");
  prm.enter_subsection("Solid");
  const double G = prm.get_double("Shear modulus");
  prm.leave_subsection();
  prm.leave_subsection();
  const double gammadot = (wall_velocity(prm, "Boundary condition 2")
                           - wall_velocity(prm, "Boundary condition 1"))
                          / ifem_tests::box_height(prm);
  const double Ca     = mu * gammadot / G;
  const double theory = (dim == 2 ? 1. : 1.25) * Ca;

  double       D_spread, angle_spread;
  const double D
    = mean_of_last_quarter(ifem_tests::csv_column(c, "cell_taylor_deformation"),
                           D_spread);
  const double angle
    = mean_of_last_quarter(ifem_tests::csv_column(c, "cell_inclination"),
                           angle_spread);
  double dV = 0;
  for (const double v : ifem_tests::csv_column(c, "cell_volume_change"))
    dV = std::max(dV, std::abs(v));
  const double strain = gammadot * c.at("time").back();
  std::cout << std::setprecision(4) << dim << "d, Ca = " << Ca
            << ", gammadot t = " << strain << ": D = " << D << " (+- "
            << D_spread << "), theory " << theory << ", relative difference "
            << D / theory - 1 << "; inclination " << angle << " (+- "
            << angle_spread << ") degrees; max |dV/V| " << dV << std::endl;
  ifem_tests::check_close("D / theory", D / theory, 1., rtol);
  ifem_tests::check_close("inclination (degrees)", angle, 45., angle_tol);
  ifem_tests::check_close("steady D (spread / D)", D_spread / D, 0, 0.02);
  ifem_tests::check_close("area / volume kept", dV, 0, 1e-2);
  for (const auto &e : options["--expect"])
    {
      const auto   parts    = Utilities::split_string_list(e, ':');
      const double expected = std::stod(parts[0]), tol = std::stod(parts[1]);
      ifem_tests::check_close("D / own value", D / expected, 1., tol);
    }
  return ifem_tests::exit_code();
}
