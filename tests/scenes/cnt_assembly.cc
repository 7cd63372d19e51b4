// The nanotube assembly (prm/cnt_assembly_*.prm; the paper's Section 3.8,
// Fig. 26; doc/electrokinetics.md, "The nanotube assembly"):
//   cnt_assembly AC.prm DC.prm [--distance d] [--min-order S]
//                [--electrodes "6;7"] [--set ...]
// runs the AC scene and then the DC scene (the --set entries apply to
// both) and after every step records, from the rods' current nodes and
// the field at their centroids, the order parameter S of the rods' axes
// against the local field direction and the fractions of rods bridging
// the electrodes (nodes within d of both) and deposited (within d of
// exactly one): physics::order_parameter(), physics::rod_contacts().
// They are written to rods_ac.csv and rods_dc.csv in the runs' output
// directories and printed, the rods' centroids and axes per step to
// rods_ac_axes.csv and rods_dc_axes.csv. Checks, on the last row: S of the AC
// run above
// --min-order (default 0.8; AC aligns the rods along the field), and the
// deposited fraction of the DC run above the AC run's (DC carries the charged
// rods onto an electrode surface).
#include <ifem/base/parameters.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/physics/electric_field.h>
#include <ifem/physics/rod_monitors.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../fsi/common.h"
#include "../tests.h"

using namespace dealii;

namespace
{
  struct Row
  {
    double time, order, bridging, deposited;
    /** Per rod: the centroid of its nodes and its principal axis. */
    std::vector<Point<3>>     centroids;
    std::vector<Tensor<1, 3>> axes;
  };

  /** The monitors of the rods (all solids) at the current state. */
  Row
  record(ifem::fsi::FSIProblem<3>                  &problem,
         const ifem::physics::ElectrodeSurfaces<3> &electrodes,
         const double                               distance)
  {
    std::vector<std::vector<Point<3>>> rods;
    std::vector<Point<3>>              centroids;
    std::vector<Tensor<1, 3>>          axes;
    for (unsigned int i = 0; i < problem.n_solids(); ++i)
      {
        rods.push_back(problem.get_solid(i).current_positions());
        Point<3> c;
        for (const auto &x : rods.back())
          c += x / static_cast<double>(rods.back().size());
        centroids.push_back(c);
        axes.push_back(ifem::physics::principal_axis(rods.back()));
      }
    const auto values = problem.get_electric_field()->evaluate(centroids);
    std::vector<Tensor<1, 3>> directions;
    for (const auto &v : values)
      directions.push_back(
        ifem::physics::field_direction(v.E_star_re, v.E_star_im));
    const auto contacts
      = ifem::physics::rod_contacts(rods, electrodes, distance);
    return {problem.time(),
            ifem::physics::order_parameter(axes, directions),
            contacts.bridging_fraction,
            contacts.deposited_fraction,
            centroids,
            axes};
  }

  std::vector<Row>
  run(const std::string                                  &filename,
      const ifem_tests::Overrides                        &overrides,
      const std::vector<std::vector<types::boundary_id>> &electrode_ids,
      const double                                        distance,
      const std::string                                  &csv_name)
  {
    std::ifstream      in(filename);
    std::ostringstream text;
    text << in.rdbuf();
    ParameterHandler prm;
    auto problem = ifem_tests::make_fsi_problem<3>(prm, text.str(), overrides);
    prm.enter_subsection("Time stepping");
    const double end_time = prm.get_double("End time");
    const double dt       = prm.get_double("Time step");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    const std::string directory = prm.get("Output directory");
    prm.leave_subsection();

    problem->setup();
    const ifem::physics::ElectrodeSurfaces<3> electrodes(
      problem->get_fluid().get_triangulation(),
      electrode_ids);
    std::vector<Row> rows{record(*problem, electrodes, distance)};
    while (problem->time() < end_time - 1e-6 * dt)
      {
        problem->do_time_step();
        rows.push_back(record(*problem, electrodes, distance));
      }
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::ofstream out(directory + "/" + csv_name);
        out << "time,order_parameter,bridging_fraction,deposited_fraction\n"
            << std::setprecision(8);
        for (const auto &r : rows)
          out << r.time << ',' << r.order << ',' << r.bridging << ','
              << r.deposited << '\n';
        // the rods' centroids and axes per step, for the pictures
        std::ofstream rods(directory + "/"
                           + csv_name.substr(0, csv_name.size() - 4)
                           + "_axes.csv");
        rods << "time,rod,cx,cy,cz,nx,ny,nz\n" << std::setprecision(8);
        for (const auto &r : rows)
          for (unsigned int k = 0; k < r.axes.size(); ++k)
            rods << r.time << ',' << k << ',' << r.centroids[k][0] << ','
                 << r.centroids[k][1] << ',' << r.centroids[k][2] << ','
                 << r.axes[k][0] << ',' << r.axes[k][1] << ',' << r.axes[k][2]
                 << '\n';
      }
    return rows;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 3)
    {
      std::cerr << "usage: cnt_assembly AC.prm DC.prm [--distance d] "
                   "[--min-order S] [--electrodes \"6;7\"] [--set ...]"
                << std::endl;
      return 1;
    }
  // parse_options reads from argv[2]: shift by one for the second .prm
  const auto options = ifem_tests::parse_options(argc - 1, argv + 1);
  const auto get     = [&](const std::string &key, const double d) {
    const auto v = options[key];
    return v.empty() ? d : std::stod(v.back());
  };
  const double distance  = get("--distance", 0.3);
  const double min_order = get("--min-order", 0.8);
  std::vector<std::vector<types::boundary_id>> electrodes;
  const auto                                   e = options["--electrodes"];
  for (const auto &item :
       Utilities::split_string_list(e.empty() ? "6;7" : e.back(), ';'))
    {
      electrodes.emplace_back();
      for (const int id :
           Utilities::string_to_int(Utilities::split_string_list(item, ',')))
        electrodes.back().push_back(static_cast<types::boundary_id>(id));
    }

  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::vector<std::vector<Row>> results;
  for (const std::string mode : {"ac", "dc"})
    {
      const std::string file = mode == "ac" ? argv[1] : argv[2];
      results.push_back(run(file,
                            options.overrides,
                            electrodes,
                            distance,
                            "rods_" + mode + ".csv"));
      if (root)
        {
          std::cout << file
                    << "\n  t            S        bridging  deposited\n";
          for (const auto &r : results.back())
            std::cout << "  " << std::setw(11) << r.time << "  " << std::setw(8)
                      << r.order << "  " << std::setw(8) << r.bridging << "  "
                      << std::setw(8) << r.deposited << std::endl;
        }
    }
  const Row &ac = results[0].back(), &dc = results[1].back();
  ifem_tests::check("AC: S = " + std::to_string(ac.order) + " above "
                      + std::to_string(min_order)
                      + " at t = " + std::to_string(ac.time),
                    ac.order > min_order);
  ifem_tests::check("DC deposited " + std::to_string(dc.deposited)
                      + " above AC deposited " + std::to_string(ac.deposited),
                    dc.deposited > ac.deposited);
  return ifem_tests::exit_code();
}
