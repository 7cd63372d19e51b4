// Bad `Monitors` input stops with an ifem::InputError that names the entry
// and the item at fault (parse_parameters), or the probe and the point
// outside the domain (check_points, evaluate, write_line_probes; on every
// rank, so a parallel run does not hang). Good input with every monitor off
// adds no column.
#include <ifem/base/exceptions.h>
#include <ifem/base/statistics.h>
#include <ifem/fluid/monitors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <map>

#include "../tests.h"

using namespace dealii;

namespace
{
  std::ostream *out = &std::cout;

  ifem::fluid::Monitors<2>
  parse(const std::map<std::string, std::string> &entries)
  {
    ParameterHandler prm;
    ifem::fluid::Monitors<2>::declare_parameters(prm);
    prm.enter_subsection("Monitors");
    for (const auto &[entry, value] : entries)
      prm.set(entry, value);
    prm.leave_subsection();
    ifem::fluid::Monitors<2> monitors;
    monitors.parse_parameters(prm);
    return monitors;
  }

  // Runs @p f, which must throw an InputError whose message contains every
  // string of @p expected.
  void
  expect_input_error(const std::string              &what,
                     const std::function<void()>    &f,
                     const std::vector<std::string> &expected)
  {
    try
      {
        f();
        ifem_tests::check(what + ": no InputError", false);
      }
    catch (const ifem::InputError &e)
      {
        const std::string message = e.what();
        *out << what << " -> " << message << "\n";
        for (const auto &s : expected)
          ifem_tests::check(what + ": the message '" + message + "' names '" + s
                              + "'",
                            message.find(s) != std::string::npos);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool   root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::ostream null_stream(nullptr);
  if (!root)
    out = &null_stream;

  // malformed items
  const std::vector<std::tuple<std::string, std::string, std::string>> bad = {
    {"Point probes", "a: 0.5,0.5,0.5", "item 'a: 0.5,0.5,0.5'"},
    {"Point probes", "good: 0.1,0.1; a 0.5,0.5", "item 'a 0.5,0.5'"},
    {"Point probes", "a: 0.5,x", "coordinate 'x'"},
    {"Point probes", "a b: 0.5,0.5", "name 'a b'"},
    {"Point probes", ": 0.5,0.5", "item ': 0.5,0.5'"},
    {"Point probes", "a: 0.5,0.5; a: 0.2,0.2", "repeats the name 'a'"},
    {"Line probes", "l: 0,0 : 1,1", "item 'l: 0,0 : 1,1'"},
    {"Line probes", "l: 0,0 : 1,1 : 1", "'1' where the number of points"},
    {"Line probes", "l: 0,0 : 1,1 : 2.5", "'2.5' where the number of points"},
    {"Line probes", "l: 0,0 : 1 : 3", "item 'l: 0,0 : 1 : 3'"},
    {"Pressure difference points", "0.1,0.1", "'0.1,0.1'"},
    {"Pressure difference points", "0.1,0.1 ; 0.2", "item '0.2'"},
    {"Force boundary ids", "1,x", "item 'x'"},
    {"Force boundary ids", "1,,2", "item ''"},
    {"Force boundary ids", "-1", "item '-1'"},
    {"Force boundary ids", "3, 3", "item '3' is given twice"},
    {"Reference area", "abc", "'abc'"},
    {"Reference area", "-1", "'-1'"}};
  for (const auto &[entry, value, expected] : bad)
    expect_input_error(entry + " = " + value,
                       [&, entry = entry, value = value]() {
                         parse({{entry, value}});
                       },
                       {"Monitors/" + entry, expected});
  expect_input_error(
    "Reference velocity = 0 with a force",
    []() {
      parse({{"Force boundary ids", "0"}, {"Reference velocity", "0"}});
    },
    {"Monitors/Reference velocity"});

  // points outside the unit square
  parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
  GridGenerator::hyper_cube(tria, 0, 1, true);
  tria.refine_global(3);
  const FESystem<2> fe(FE_Q<2>(1), 2, FE_Q<2>(1), 1);
  DoFHandler<2>     dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  const MappingQ<2> mapping(1);
  IndexSet          relevant;
  DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
  TrilinosWrappers::MPI::Vector solution(dof_handler.locally_owned_dofs(),
                                         relevant,
                                         MPI_COMM_WORLD);
  ifem::Statistics              stats(MPI_COMM_WORLD, "statistics.csv");

  const auto probes
    = parse({{"Point probes", "inside: 0.5,0.5; outside: 1.5,0.25"}});
  expect_input_error(
    "point probe outside, check_points",
    [&]() { probes.check_points(mapping, dof_handler); },
    {"Monitors/Point probes", "probe 'outside'", "(1.5, 0.25)", "outside"});
  expect_input_error(
    "point probe outside, evaluate",
    [&]() {
      probes.evaluate(mapping, dof_handler, solution, nullptr, 1, 1, stats);
    },
    {"Monitors/Point probes", "probe 'outside'", "(1.5, 0.25)"});

  const auto dp
    = parse({{"Pressure difference points", "0.5,0.5 ; 0.5,-0.01"}});
  expect_input_error(
    "pressure point outside",
    [&]() {
      dp.evaluate(mapping, dof_handler, solution, nullptr, 1, 1, stats);
    },
    {"Monitors/Pressure difference points", "point 2", "(0.5, -0.01)"});

  const auto line = parse({{"Line probes", "cut: 0,0.5 : 1.2,0.5 : 5"}});
  expect_input_error("line probe outside, check_points",
                     [&]() { line.check_points(mapping, dof_handler); },
                     {"Monitors/Line probes", "probe 'cut'", "(1.2, 0.5)"});
  expect_input_error(
    "line probe outside, write_line_probes",
    [&]() { line.write_line_probes(mapping, dof_handler, solution, "."); },
    {"Monitors/Line probes", "probe 'cut'", "(1.2, 0.5)"});

  // a force boundary id the mesh does not have (the unit square has 0..3)
  const auto no_id = parse({{"Force boundary ids", "0, 7"}});
  expect_input_error("force boundary id not in the mesh, check_points",
                     [&]() { no_id.check_points(mapping, dof_handler); },
                     {"Monitors/Force boundary ids", "id 7"});
  expect_input_error(
    "force boundary id not in the mesh, evaluate",
    [&]() {
      no_id.evaluate(mapping, dof_handler, solution, nullptr, 1, 1, stats);
    },
    {"Monitors/Force boundary ids", "id 7"});

  // points on the boundary are inside; nothing on: no columns
  const auto boundary = parse({{"Point probes", "corner: 1,1; edge: 0,0.3"},
                               {"Line probes", "diagonal: 0,0 : 1,1 : 3"}});
  boundary.check_points(mapping, dof_handler);
  const auto off = parse({});
  off.evaluate(mapping, dof_handler, solution, nullptr, 1, 1, stats);
  stats.add_value("time", 0);
  stats.end_row();
  ifem_tests::check("no monitor on: no drag column",
                    std::isnan(stats.last_value("drag"))
                      && std::isnan(stats.last_value("dp")));
  *out << "points on the boundary are inside; no monitor, no column\n";
  return ifem_tests::exit_code();
}
