// The flux monitor (`Monitors/Flux boundaries`, doc/monitors.md): columns
// flux_NAME = int u . n ds over named sets of boundary ids.
//
// 1. Plane Poiseuille flow u = (4 U y (H - y) / H^2, 0) in [0, L] x [0, H]
//    (ids 0 inlet, 1 outlet, 2 bottom, 3 top) interpolated on rows of
//    height h = H / 2^n. Its flow rate is Q = 2 U H / 3. The Q1 interpolant
//    is piecewise linear in y, so its flux is the trapezoidal rule of u:
//    Q (1 - h^2 / H^2) exactly (1e-12), order 2; Q2 interpolates u
//    exactly: Q. The inlet's flux is -Q (n points out of the fluid), the
//    walls' zero, the whole boundary's zero (u_h is divergence free).
// 2. A uniform stream u = (1, 0) through the contraction 60, 12 : 3 : 28,
//    32, 6 (Grid generator = contraction): inlet -12, outlet +12, the
//    curved walls and the whole boundary 0 (1e-12).
// 3. An item that is not 'NAME: ids', a repeated name, no ids, and an id no
//    boundary face carries are refused by name.
// Run on 1 and 2 ranks.
#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>
#include <ifem/base/statistics.h>
#include <ifem/fluid/monitors.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  constexpr double L = 2., H = 1., U = 1.5;

  const std::vector<std::pair<std::string, std::string>> entries
    = {{"Flux boundaries", "in: 0; out: 1; walls: 2, 3; all: 0, 1, 2, 3"}};

  /** The four fluxes of @p solution. */
  std::map<std::string, double>
  fluxes(const DoFHandler<2>                 &dof_handler,
         const TrilinosWrappers::MPI::Vector &solution)
  {
    const auto        monitors = ifem_tests::make_monitors<2>(entries);
    const MappingQ<2> mapping(1);
    monitors.check_points(mapping, dof_handler);
    ifem::Statistics stats(MPI_COMM_WORLD, "statistics.csv");
    monitors.evaluate(mapping, dof_handler, solution, nullptr, 1, 1, stats);
    stats.end_row();
    std::map<std::string, double> f;
    for (const std::string name : {"in", "out", "walls", "all"})
      f[name] = stats.last_value("flux_" + name);
    return f;
  }

  void
  check_poiseuille(std::ostream &out)
  {
    const FunctionFromFunctionObjects<2> poiseuille(
      {[](const Point<2> &x) { return 4. * U * x[1] * (H - x[1]) / (H * H); },
       [](const Point<2> &) { return 0.; },
       [](const Point<2> &) { return 0.; }});
    const double Q = 2. * U * H / 3.;
    out << "Poiseuille, Q = " << Q << "\n degree h flux_out flux_in error\n";
    for (const unsigned int degree : {1, 2})
      for (unsigned int n = 2; n <= 5; ++n)
        {
          const double                            h = H / std::pow(2., n);
          parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
          GridGenerator::subdivided_hyper_rectangle(tria,
                                                    {2, 1},
                                                    Point<2>(0, 0),
                                                    Point<2>(L, H),
                                                    true);
          tria.refine_global(n);
          const FESystem<2> fe(FE_Q<2>(degree), 2, FE_Q<2>(degree), 1);
          DoFHandler<2>     dof_handler(tria);
          dof_handler.distribute_dofs(fe);
          auto         f        = fluxes(dof_handler,
                          ifem_tests::interpolate_ghosted(MappingQ<2>(1),
                                                          dof_handler,
                                                          poiseuille));
          const double expected = degree == 1 ? Q * (1 - h * h / (H * H)) : Q;
          out << " " << degree << " " << h << " " << f["out"] << " " << f["in"]
              << " " << f["out"] - expected << "\n";
          const std::string at = " (Q" + std::to_string(degree)
                                 + ", h = " + std::to_string(h) + ")";
          ifem_tests::check_close("outlet flux" + at,
                                  f["out"],
                                  expected,
                                  1e-12);
          ifem_tests::check_close("inlet flux" + at, f["in"], -expected, 1e-12);
          ifem_tests::check_close("walls' flux" + at, f["walls"], 0, 1e-12);
          ifem_tests::check_close("boundary's flux" + at, f["all"], 0, 1e-12);
        }
  }

  void
  check_contraction(std::ostream &out)
  {
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    ifem::MeshParameters                    params;
    params.grid_generator     = "contraction";
    params.grid_arguments     = "60, 12 : 3 : 28, 32, 6 : 30, 6";
    params.global_refinements = 1;
    ifem::create_mesh(tria, params);
    const FESystem<2> fe(FE_Q<2>(1), 2, FE_Q<2>(1), 1);
    DoFHandler<2>     dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    auto f
      = fluxes(dof_handler,
               ifem_tests::interpolate_ghosted(MappingQ<2>(1),
                                               dof_handler,
                                               Functions::ConstantFunction<2>(
                                                 {1., 0., 0.})));
    out << "contraction, u = (1, 0): in " << f["in"] << ", out " << f["out"]
        << ", walls " << f["walls"] << ", all " << f["all"] << "\n";
    ifem_tests::check_close("contraction inlet flux", f["in"], -12, 1e-12);
    ifem_tests::check_close("contraction outlet flux", f["out"], 12, 1e-12);
    ifem_tests::check_close("contraction walls' flux", f["walls"], 0, 1e-12);
    ifem_tests::check_close("contraction boundary's flux", f["all"], 0, 1e-12);
  }

  void
  check_refused(std::ostream &out)
  {
    for (const auto &[value, message] :
         std::vector<std::pair<std::string, std::string>>{
           {"in 0", "is not 'NAME: id, id, ...'"},
           {"in: 0; in: 1", "repeats the name 'in'"},
           {"in: ", "has no boundary id"},
           {"in: 0, x", "is not a boundary id"}})
      {
        bool refused = false;
        try
          {
            ifem_tests::make_monitors<2>({{"Flux boundaries", value}});
          }
        catch (const ifem::InputError &e)
          {
            refused = std::string(e.what()).find(message) != std::string::npos
                      && std::string(e.what()).find("Flux boundaries")
                           != std::string::npos;
            out << "refused '" << value << "': " << e.what() << "\n";
          }
        ifem_tests::check("refused: " + value, refused);
      }
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    GridGenerator::hyper_cube(tria, 0, 1, true);
    tria.refine_global(2);
    const FESystem<2> fe(FE_Q<2>(1), 2, FE_Q<2>(1), 1);
    DoFHandler<2>     dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    bool refused = false;
    try
      {
        ifem_tests::make_monitors<2>({{"Flux boundaries", "x: 7"}})
          .check_points(MappingQ<2>(1), dof_handler);
      }
    catch (const ifem::InputError &e)
      {
        refused = std::string(e.what()).find("no boundary face with id 7")
                  != std::string::npos;
        out << "refused id 7: " << e.what() << "\n";
      }
    ifem_tests::check("refused: an id without faces", refused);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool    root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::ostream  null_stream(nullptr);
  std::ostream &out = root ? std::cout : null_stream;
  out << std::setprecision(12);
  check_poiseuille(out);
  check_contraction(out);
  check_refused(out);
  return ifem_tests::exit_code();
}
