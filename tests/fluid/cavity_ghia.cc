// Runs a cavity .prm through the fluid driver (as `ifem FILE.prm` does)
// and checks the line probes it wrote, NAME.csv, against the table of
// Ghia, Ghia & Shin (1982) for Re = 100 (../shared/reference-values.md):
// every point within 0.01. The FE function is linear along a mesh line,
// so the probe values are interpolated linearly between probe points.
// Arguments: the .prm file, then `Section/entry=value` overrides.
#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../tests.h"

using namespace dealii;

using ifem_tests::read_csv;

double
interpolate(const std::vector<double> &s,
            const std::vector<double> &f,
            const double               x)
{
  for (unsigned int i = 0; i + 1 < s.size(); ++i)
    if (x >= s[i] && x <= s[i + 1])
      return f[i] + (f[i + 1] - f[i]) * (x - s[i]) / (s[i + 1] - s[i]);
  return std::numeric_limits<double>::quiet_NaN();
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (argc < 2)
    return 1;
  std::vector<std::pair<std::string, std::string>> overrides
    = {{"Output/Output directory", "results"}};
  for (int i = 2; i < argc; ++i)
    {
      const std::string a  = argv[i];
      const auto        eq = a.find('=');
      overrides.emplace_back(a.substr(0, eq), a.substr(eq + 1));
    }
  {
    ParameterHandler prm;
    ifem::declare_top_level_parameters(prm);
    ifem::fluid::FluidProblem<2>::declare_parameters(prm);
    ifem::parse_parameters(prm, ifem::read_file(argv[1]), argv[1], overrides);
    ifem::fluid::FluidProblem<2> problem(prm);
    problem.run();
  }
  if (!root)
    return 0;

  // Ghia et al. (1982), Re = 100.
  const std::vector<std::array<double, 2>> u_table = {{{0.9766, 0.84123}},
                                                      {{0.8516, 0.23151}},
                                                      {{0.6172, -0.13641}},
                                                      {{0.5000, -0.20581}},
                                                      {{0.2813, -0.15662}},
                                                      {{0.1719, -0.10150}},
                                                      {{0.0547, -0.03717}}};
  const std::vector<std::array<double, 2>> v_table = {{{0.9688, -0.05906}},
                                                      {{0.9063, -0.16914}},
                                                      {{0.8047, -0.24533}},
                                                      {{0.5000, 0.05454}},
                                                      {{0.2344, 0.17527}},
                                                      {{0.1563, 0.16077}},
                                                      {{0.0625, 0.09233}}};
  auto vertical   = read_csv("results/vertical_centerline.csv");
  auto horizontal = read_csv("results/horizontal_centerline.csv");
  std::cout << std::fixed << std::setprecision(5);
  double max_error = 0;
  for (const auto &[y, u_ref] : u_table)
    {
      const double u = interpolate(vertical["y"], vertical["u"], y);
      std::cout << "u(0.5, " << y << ") = " << u << "  Ghia " << u_ref
                << "  error " << u - u_ref << std::endl;
      ifem_tests::check_close("u at y = " + std::to_string(y), u, u_ref, 0.01);
      max_error = std::max(max_error, std::abs(u - u_ref));
    }
  for (const auto &[x, v_ref] : v_table)
    {
      const double v = interpolate(horizontal["x"], horizontal["v"], x);
      std::cout << "v(" << x << ", 0.5) = " << v << "  Ghia " << v_ref
                << "  error " << v - v_ref << std::endl;
      ifem_tests::check_close("v at x = " + std::to_string(x), v, v_ref, 0.01);
      max_error = std::max(max_error, std::abs(v - v_ref));
    }
  std::cout << "max |error| over the Ghia points: " << max_error << std::endl;
  return ifem_tests::exit_code();
}
