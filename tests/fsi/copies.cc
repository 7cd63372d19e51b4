// Copies of one solid (`NAME/Copies`, doc/fsi.md) in a closed box of
// still fluid (tests/fsi/copies.prm):
// - by list: a 0.2 x 0.1 rectangle at three positions and angles (0,
//   pi/2, 0.5) gives the solids rect_1..3, each with its centroid at its
//   position and area 0.02 (1e-12), and the extents of the rotated
//   rectangle (0.1 x 0.2; 0.2 cos 0.5 + 0.1 sin 0.5);
// - the aggregates: the suspension centroid is the mean of the positions
//   (equal areas) and the volume changes are 0 at step 0; the per-cell
//   columns only with `Statistics per cell`;
// - clusters of four discs (R = 0.1) with gaps 0.01, 0.14 and 0.26 or
//   more: 3 clusters at `Cluster distance` 0.02, 2 at 0.2;
// - the near-contact warning: the discs 0.01 apart (less than one solid
//   cell) give one warning for that pair in three rows, none with a morse
//   term between the copies (`Pairs = disc:disc`);
// - a packing to 0.3 of the box with a seed: ceil(0.3 / |disc|) copies,
//   no two bounding circles closer than 2R, all nodes in the box; the
//   centroids and first nodes are printed (the stored output is the same
//   for 1 and 2 ranks);
// - a packing of a 0.2 x 0.1 rectangle to 0.35 with `Packing overlap =
//   shape` (margin 0.02): all ceil(0.35 / 0.02) copies placed, no node of
//   one inside another (each copy's frame from its nodes' second moment),
//   nodes of two copies at least the margin apart, and denser than the
//   bounding circles allow (some of them meet).
#include <ifem/base/statistics.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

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
  std::string prm_text;

  using Problem = ifem::fsi::FSIProblem<2>;

  std::unique_ptr<Problem>
  make(ParameterHandler &prm, const ifem_tests::Overrides &overrides)
  {
    std::ostringstream sink;
    std::streambuf    *console = std::cout.rdbuf(sink.rdbuf());
    auto problem = ifem_tests::make_fsi_problem<2>(prm, prm_text, overrides);
    std::cout.rdbuf(console);
    return problem;
  }

  ifem::solid::SolidIntegrals<2>
  integrals(Problem &p, const unsigned int i)
  {
    auto &s = p.get_solid(i);
    return s.integrals(std::vector<Tensor<1, 2>>(s.n_nodes()));
  }

  void
  test_list()
  {
    ParameterHandler prm;
    auto             p
      = make(prm,
             {{"disc/Mesh/Grid generator", "hyper_rectangle"},
              {"disc/Mesh/Grid arguments", "-0.1, -0.05 : 0.1, 0.05 : false"},
              {"disc/Mesh/Global refinements", "2"},
              {"disc/Copies/Angles", "0; 1.5707963267948966; 0.5"}});
    const double positions[3][2] = {{0.3, 0.3}, {0.7, 0.3}, {0.5, 0.7}};
    bool         names           = p->n_solids() == 3;
    double       centroid_error = 0, area_error = 0;
    std::array<double, 3> width, height;
    for (unsigned int i = 0; i < p->n_solids() && i < 3; ++i)
      {
        names = names && p->solid_name(i) == "disc_" + std::to_string(i + 1);
        const auto in  = integrals(*p, i);
        centroid_error = std::max({centroid_error,
                                   std::abs(in.centroid[0] - positions[i][0]),
                                   std::abs(in.centroid[1] - positions[i][1])});
        area_error     = std::max(area_error, std::abs(in.volume - 0.02));
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
        for (const auto &x : p->get_solid(i).reference_positions())
          {
            x0 = std::min(x0, x[0]);
            x1 = std::max(x1, x[0]);
            y0 = std::min(y0, x[1]);
            y1 = std::max(y1, x[1]);
          }
        width[i]  = x1 - x0;
        height[i] = y1 - y0;
      }
    std::cout << "list: " << p->n_solids() << " copies, centroid error "
              << ifem_tests::zero_roundoff(centroid_error, 1e-13)
              << ", area error " << ifem_tests::zero_roundoff(area_error, 1e-13)
              << ", extents " << width[1] << " x " << height[1] << ", "
              << width[2] << std::endl;
    ifem_tests::check("names disc_1..3", names);
    ifem_tests::check("centroids at the positions", centroid_error < 1e-12);
    ifem_tests::check("areas 0.02", area_error < 1e-12);
    ifem_tests::check_close("rotated by pi/2: width", width[1], 0.1, 1e-12);
    ifem_tests::check_close("rotated by pi/2: height", height[1], 0.2, 1e-12);
    ifem_tests::check_close("rotated by 0.5: width",
                            width[2],
                            0.2 * std::cos(0.5) + 0.1 * std::sin(0.5),
                            1e-12);
  }

  /** Four discs, run to step 2; the statistics. */
  std::map<std::string, std::vector<double>>
  run_clusters(const std::string &distance,
               const std::string &terms,
               const std::string &output,
               unsigned int      &n_warnings,
               bool              &warned_pair)
  {
    ifem_tests::Overrides o
      = {{"disc/Copies/Positions", "0.2, 0.3; 0.41, 0.3; 0.75, 0.3; 0.5, 0.75"},
         {"disc/Copies/Cluster distance", distance},
         {"Output/Output directory", output}};
    std::string text = prm_text;
    if (!terms.empty())
      text += "subsection Interactions\n set Terms = morse\n subsection "
              "morse\n  set Pairs = disc:disc\n  set Surface energy = 0.01\n"
              "  set Zero force length = 0.01\n  set Scaling factor = 30\n"
              "  set Cut-off radius = 0.05\n end\nend\n";
    ParameterHandler   prm;
    std::ostringstream sink;
    std::streambuf    *console = std::cout.rdbuf(sink.rdbuf());
    std::streambuf    *errors  = std::cerr.rdbuf(sink.rdbuf());
    auto               p       = ifem_tests::make_fsi_problem<2>(prm, text, o);
    p->run();
    std::cout.rdbuf(console);
    std::cerr.rdbuf(errors);
    // rank 0 writes statistics.csv
    MPI_Barrier(MPI_COMM_WORLD);
    const auto &w = p->near_contact_warnings();
    n_warnings    = w.size();
    warned_pair   = w.size() == 1 && w[0].first == 0 && w[0].second == 1;
    const std::string log     = sink.str();
    unsigned int      printed = 0;
    for (size_t at = log.find("fsi: warning"); at != std::string::npos;
         at        = log.find("fsi: warning", at + 1))
      ++printed;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      ifem_tests::check("the warning printed once per warned pair",
                        printed == w.size()
                          && (w.empty()
                              || log.find("'disc_1' and 'disc_2'")
                                   != std::string::npos));
    return ifem_tests::read_csv(output + "/statistics.csv");
  }

  void
  test_clusters_and_warning()
  {
    unsigned int n_warnings = 0;
    bool         pair       = false;
    auto         c
      = run_clusters("0.02", "", "output-copies-clusters", n_warnings, pair);
    const double mean_x = (0.2 + 0.41 + 0.75 + 0.5) / 4,
                 mean_y = (0.3 * 3 + 0.75) / 4;
    std::cout << "clusters at 0.02: " << c["disc_clusters"].front()
              << "; centroid error "
              << ifem_tests::zero_roundoff(
                   std::max(std::abs(c["disc_x"].front() - mean_x),
                            std::abs(c["disc_y"].front() - mean_y)),
                   1e-13)
              << "; warnings " << n_warnings << std::endl;
    ifem_tests::check("3 rows", c["disc_clusters"].size() == 3);
    ifem_tests::check("3 clusters", c["disc_clusters"].front() == 3);
    ifem_tests::check_close("suspension x", c["disc_x"].front(), mean_x, 1e-12);
    ifem_tests::check_close("suspension y", c["disc_y"].front(), mean_y, 1e-12);
    ifem_tests::check_close("mean dV/V at 0",
                            c["disc_mean_volume_change"].front(),
                            0,
                            1e-14);
    ifem_tests::check_close("max dV/V at 0",
                            c["disc_max_volume_change"].front(),
                            0,
                            1e-14);
    ifem_tests::check("no per-cell columns", c.count("disc_1_x") == 0);
    ifem_tests::check("one warning, for disc_1 and disc_2", pair);

    c = run_clusters("0.2",
                     "morse",
                     "output-copies-clusters-morse",
                     n_warnings,
                     pair);
    std::cout << "clusters at 0.2: " << c["disc_clusters"].front()
              << "; warnings with morse disc:disc " << n_warnings << std::endl;
    ifem_tests::check("2 clusters", c["disc_clusters"].front() == 2);
    ifem_tests::check("no warning with a term", n_warnings == 0);

    ParameterHandler   prm;
    auto               p = make(prm,
                  {{"disc/Copies/Statistics per cell", "true"},
                                 {"Output/Output directory", "output-copies-cells"},
                                 {"Time stepping/End time", "0"}});
    std::ostringstream sink;
    std::streambuf    *console = std::cout.rdbuf(sink.rdbuf());
    p->setup();
    std::cout.rdbuf(console);
    MPI_Barrier(MPI_COMM_WORLD);
    c = ifem_tests::read_csv("output-copies-cells/statistics.csv");
    ifem_tests::check("per-cell columns",
                      c.count("disc_3_volume_change") == 1
                        && c.count("disc_clusters") == 1);
  }

  void
  test_packing()
  {
    ParameterHandler   prm;
    auto               p       = make(prm,
                  {{"disc/Copies/Positions", ""},
                                       {"disc/Copies/Packing fraction", "0.3"},
                                       {"disc/Copies/Seed", "7"}});
    const double       area    = integrals(*p, 0).volume;
    const unsigned int n       = std::ceil(0.3 / area);
    double             closest = 1e9, lo = 1e9, hi = -1e9;
    std::cout << std::setprecision(10) << "packing: " << p->n_solids()
              << " copies of area " << area << " (expected " << n << ")"
              << std::endl;
    for (unsigned int i = 0; i < p->n_solids(); ++i)
      {
        const auto  c = integrals(*p, i).centroid;
        const auto &x = p->get_solid(i).reference_positions();
        for (const auto &y : x)
          for (unsigned int d = 0; d < 2; ++d)
            {
              lo = std::min(lo, y[d]);
              hi = std::max(hi, y[d]);
            }
        for (unsigned int j = 0; j < i; ++j)
          closest = std::min(closest, (integrals(*p, j).centroid - c).norm());
        std::cout << std::setprecision(10) << "  " << p->solid_name(i) << " ("
                  << c[0] << ", " << c[1] << ") first node (" << x[0][0] << ", "
                  << x[0][1] << ")" << std::endl;
      }
    std::cout << std::setprecision(6) << "closest centroids " << closest
              << ", nodes in [" << lo << ", " << hi << "]" << std::endl;
    ifem_tests::check("the count reaches the fraction",
                      p->n_solids() == n && n * area >= 0.3
                        && (n - 1) * area < 0.3);
    ifem_tests::check("no overlap", closest >= 0.2 - 1e-12);
    ifem_tests::check("inside the box", lo >= 0 && hi <= 1);
  }

  /**
   * The long axis of the copy @p i of the rectangle: the eigenvector of the
   * nodes' second moment about their centroid with the larger eigenvalue.
   */
  Tensor<1, 2>
  long_axis(Problem &p, const unsigned int i, const Point<2> &c)
  {
    double xx = 0, xy = 0, yy = 0;
    for (const auto &x : p.get_solid(i).reference_positions())
      {
        xx += (x[0] - c[0]) * (x[0] - c[0]);
        xy += (x[0] - c[0]) * (x[1] - c[1]);
        yy += (x[1] - c[1]) * (x[1] - c[1]);
      }
    const double angle = 0.5 * std::atan2(2 * xy, xx - yy);
    return Tensor<1, 2>({std::cos(angle), std::sin(angle)});
  }

  void
  test_shape_packing()
  {
    // a 0.2 x 0.1 rectangle: its bounding circles (R = 0.1118) jam near
    // 0.55 of the box in circles, 0.28 in rectangles
    ParameterHandler prm;
    auto             p
      = make(prm,
             {{"disc/Mesh/Grid generator", "hyper_rectangle"},
              {"disc/Mesh/Grid arguments", "-0.1, -0.05 : 0.1, 0.05 : false"},
              {"disc/Mesh/Global refinements", "2"},
              {"disc/Copies/Positions", ""},
              {"disc/Copies/Packing fraction", "0.35"},
              {"disc/Copies/Packing overlap", "shape"},
              {"disc/Copies/Packing margin", "0.02"},
              {"disc/Copies/Packing attempts", "20000"},
              {"disc/Copies/Seed", "3"}});
    const unsigned int        n = std::ceil(0.35 / 0.02 - 1e-9);
    std::vector<Point<2>>     centroid;
    std::vector<Tensor<1, 2>> axis;
    for (unsigned int i = 0; i < p->n_solids(); ++i)
      {
        centroid.emplace_back(integrals(*p, i).centroid);
        axis.push_back(long_axis(*p, i, centroid.back()));
      }
    // inside: deeper than 1e-12 in both directions of the other's frame
    unsigned int inside = 0, circles_meet = 0;
    double       closest_nodes = 1e9;
    for (unsigned int i = 0; i < p->n_solids(); ++i)
      for (unsigned int j = 0; j < p->n_solids(); ++j)
        if (i != j)
          {
            if (j < i
                && centroid[i].distance(centroid[j])
                     < 2 * std::hypot(0.1, 0.05))
              ++circles_meet;
            const Tensor<1, 2> normal({-axis[j][1], axis[j][0]});
            for (const auto &x : p->get_solid(i).reference_positions())
              {
                const Tensor<1, 2> r = x - centroid[j];
                if (std::abs(r * axis[j]) < 0.1 - 1e-12
                    && std::abs(r * normal) < 0.05 - 1e-12)
                  ++inside;
                for (const auto &y : p->get_solid(j).reference_positions())
                  closest_nodes = std::min(closest_nodes, x.distance(y));
              }
          }
    std::cout << std::setprecision(6) << "shape packing: " << p->n_solids()
              << " rectangles (expected " << n << "), nodes inside another "
              << inside << ", pairs whose bounding circles meet "
              << circles_meet << ", closest nodes of two copies "
              << closest_nodes << std::endl;
    ifem_tests::check("the count reaches the fraction", p->n_solids() == n);
    ifem_tests::check("no node inside another copy", inside == 0);
    ifem_tests::check("nodes of two copies at least the margin apart",
                      closest_nodes >= 0.02 - 1e-12);
    ifem_tests::check("denser than bounding circles allow", circles_meet > 0);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // the stored output is rank 0's
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    std::cout.rdbuf(nullptr);
  std::ifstream     in(argv[1]);
  std::stringstream s;
  s << in.rdbuf();
  prm_text = s.str();
  test_list();
  test_clusters_and_warning();
  test_packing();
  test_shape_packing();
  return ifem_tests::exit_code();
}
