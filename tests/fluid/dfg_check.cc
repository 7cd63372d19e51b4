// Runs a DFG cylinder .prm through the fluid driver (as `ifem FILE.prm`
// does) and checks the statistics.csv it wrote against the published values
// (Schaefer & Turek 1996, FEATFLOW; ../shared/reference-values.md).
//   dfg_check 2d1 FILE.prm REL_CD REL_CL REL_DP [Section/entry=value ...]
//     the last row: |cD/cD_ref - 1| <= REL_CD etc.
//   dfg_check 2d2 FILE.prm T_FROM [Section/entry=value ...]
//     over t >= T_FROM: max cD, max cL and the Strouhal number
//     St = f D / Ubar (f from the upward zero crossings of cL - mean)
//     inside the 1996 bands.
//   dfg_check 3d1z FILE.prm [Section/entry=value ...]
//     the last row: cD, cL and dp inside the 1996 bands of 3D-1Z.
#include <ifem/base/parameters.h>
#include <ifem/fluid/fluid_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <iomanip>
#include <iostream>

#include "../tests.h"

using namespace dealii;

using ifem_tests::read_csv;

template <int dim>
void
run(const std::string                                      &file,
    const std::vector<std::pair<std::string, std::string>> &overrides)
{
  ParameterHandler prm;
  ifem::declare_top_level_parameters(prm);
  ifem::fluid::FluidProblem<dim>::declare_parameters(prm);
  ifem::parse_parameters(prm, ifem::read_file(file), file, overrides);
  ifem::fluid::FluidProblem<dim> problem(prm);
  // The driver's progress lines and timings go to a log, so that stdout
  // holds only the values compared with the stored output.
  std::ofstream   log("driver.log");
  std::streambuf *stdout_buffer = std::cout.rdbuf(log.rdbuf());
  problem.run();
  std::cout.rdbuf(stdout_buffer);
}



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (argc < 3)
    return 1;
  const std::string mode           = argv[1];
  const int         first_override = mode == "2d1" ? 6 : mode == "3d1z" ? 3 : 4;
  if (argc < first_override)
    return 1;
  std::vector<std::pair<std::string, std::string>> overrides
    = {{"Output/Output directory", "results"}};
  for (int i = first_override; i < argc; ++i)
    {
      const std::string a  = argv[i];
      const auto        eq = a.find('=');
      overrides.emplace_back(a.substr(0, eq), a.substr(eq + 1));
    }
  if (mode == "3d1z")
    run<3>(argv[2], overrides);
  else
    run<2>(argv[2], overrides);
  if (!root)
    return 0;
  auto stats = read_csv("results/statistics.csv");
  std::cout << std::setprecision(8);

  if (mode == "3d1z")
    {
      // Schaefer & Turek 1996, 3D-1Z: the acceptable ranges of the paper
      // (reference values cD 6.18533, cL 0.009401, dp 0.1710).
      const double cD = stats["cD"].back(), cL = stats["cL"].back(),
                   dp = stats["dp"].back();
      std::cout << "cD = " << cD << "\ncL = " << cL << "\ndp = " << dp
                << std::endl;
      std::cerr << "relative errors: cD " << cD / 6.18533 - 1 << ", cL "
                << cL / 0.009401 - 1 << ", dp " << dp / 0.1710 - 1 << std::endl;
      ifem_tests::check("cD in [6.05, 6.25]", cD >= 6.05 && cD <= 6.25);
      ifem_tests::check("cL in [0.008, 0.010]", cL >= 0.008 && cL <= 0.010);
      ifem_tests::check("dp in [0.165, 0.175]", dp >= 0.165 && dp <= 0.175);
    }
  else if (mode == "2d1")
    {
      const double cD = stats["cD"].back(), cL = stats["cL"].back(),
                   dp     = stats["dp"].back();
      const double cD_ref = 5.57953523384, cL_ref = 0.010618948146,
                   dp_ref = 0.11752016697;
      std::cout << "cD = " << cD << "\ncL = " << cL << "\ndp = " << dp
                << std::endl;
      std::cerr << "relative errors: cD " << cD / cD_ref - 1 << ", cL "
                << cL / cL_ref - 1 << ", dp " << dp / dp_ref - 1 << std::endl;
      ifem_tests::check_close("cD / cD_FEATFLOW",
                              cD / cD_ref,
                              1.,
                              std::stod(argv[3]));
      ifem_tests::check_close("cL / cL_FEATFLOW",
                              cL / cL_ref,
                              1.,
                              std::stod(argv[4]));
      ifem_tests::check_close("dp / dp_FEATFLOW",
                              dp / dp_ref,
                              1.,
                              std::stod(argv[5]));
    }
  else
    {
      const double t_from = std::stod(argv[3]);
      const auto  &t      = stats["time"];
      const auto  &cD     = stats["cD"];
      const auto  &cL     = stats["cL"];
      double       cD_max = -1e300, cL_max = -1e300, mean = 0;
      unsigned int n = 0;
      for (unsigned int i = 0; i < t.size(); ++i)
        if (t[i] >= t_from)
          {
            cD_max = std::max(cD_max, cD[i]);
            cL_max = std::max(cL_max, cL[i]);
            mean += cL[i];
            ++n;
          }
      mean /= n;
      // Upward zero crossings of cL - mean, linearly interpolated.
      std::vector<double> crossings;
      for (unsigned int i = 1; i < t.size(); ++i)
        if (t[i - 1] >= t_from && cL[i - 1] - mean < 0 && cL[i] - mean >= 0)
          crossings.push_back(t[i - 1]
                              + (t[i] - t[i - 1]) * (mean - cL[i - 1])
                                  / (cL[i] - cL[i - 1]));
      double st = 0;
      if (crossings.size() >= 2)
        {
          const double period
            = (crossings.back() - crossings.front()) / (crossings.size() - 1);
          st = 0.1 / period / 1.0; // f D / Ubar, D = 0.1, Ubar = 1
        }
      std::cout << "periods analysed: "
                << (crossings.size() > 0 ? crossings.size() - 1 : 0)
                << "\ncD_max = " << cD_max << "\ncL_max = " << cL_max
                << "\nSt = " << st << std::endl;
      ifem_tests::check("cD_max in [3.22, 3.24]",
                        cD_max >= 3.22 && cD_max <= 3.24);
      ifem_tests::check("cL_max in [0.99, 1.01]",
                        cL_max >= 0.99 && cL_max <= 1.01);
      ifem_tests::check("St in [0.295, 0.305]", st >= 0.295 && st <= 0.305);
    }
  return ifem_tests::exit_code();
}
