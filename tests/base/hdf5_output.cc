// The hdf5 output (Output/Output format = hdf5, FieldSeries::write_hdf5) of
// a known field, in 2d and 3d, on any number of ranks: a Q2 vector field
// and a scalar interpolated from polynomials the Q2 space holds, scaled by
// (1 + t), written at t = 0, 0.25, 0.5 on a globally refined unit cube.
// The patch points and the field values there are dyadic rationals of few
// bits, exact in the single precision in which deal.II's patches hold the
// values, so the closed form is the expectation to 1e-12:
//   - one NAME-NNNN.h5 per step, no .vtu, whatever the number of ranks;
//   - its node coordinates, n_cells (degree + 1)^dim of them, and the values
//     of both fields at them equal the closed form to 1e-12;
//   - NAME.xdmf lists the three steps at their times, each data item an
//     existing data set of the stated dimensions;
//   - a series continued from the files on disk (a restart:
//     FieldSeries::add_existing) writes the same .xdmf text.
#include <ifem/base/field_series.h>
#include <ifem/base/time_stepping.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "../hdf5_files.h"
#include "../tests.h"

using namespace dealii;

namespace
{
  /** u = (1 + t) (x y, x - y[, z^2]), p = (1 + t) (1 + x^2). */
  template <int dim>
  class Field : public Function<dim>
  {
  public:
    explicit Field(const double t)
        : Function<dim>(dim + 1, t)
    {}

    double
    value(const Point<dim> &x, const unsigned int c) const override
    {
      const double s = 1. + this->get_time();
      if (c == 0)
        return s * x[0] * x[1];
      if (c == 1)
        return s * (x[0] - x[1]);
      if (c == dim)
        return s * (1. + x[0] * x[0]);
      return s * x[2] * x[2];
    }
  };

  std::string
  read_text(const std::string &filename)
  {
    std::ifstream      in(filename);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  template <int dim>
  void
  test(const unsigned int refinements)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool     root = Utilities::MPI::this_mpi_process(comm) == 0;
    parallel::distributed::Triangulation<dim> tria(comm);
    GridGenerator::hyper_cube(tria, 0, 1);
    tria.refine_global(refinements);
    const FESystem<dim> fe(FE_Q<dim>(2), dim + 1);
    DoFHandler<dim>     dofs(tria);
    dofs.distribute_dofs(fe);

    ifem::OutputParameters output;
    output.directory = "output-" + std::to_string(dim) + "d";
    output.format    = ifem::OutputParameters::Format::hdf5;
    output.create_directory();
    const std::vector<double> times = {0., 0.25, 0.5};
    const auto write = [&](ifem::FieldSeries &series, const unsigned int step) {
      Vector<double> u(dofs.n_dofs());
      VectorTools::interpolate(dofs, Field<dim>(times[step]), u);
      std::vector<std::string> names(dim, "u");
      names.emplace_back("p");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim,
          DataComponentInterpretation::component_is_part_of_vector);
      interpretation.push_back(
        DataComponentInterpretation::component_is_scalar);
      DataOut<dim> data_out;
      data_out.attach_dof_handler(dofs);
      data_out.add_data_vector(u,
                               names,
                               DataOut<dim>::type_dof_data,
                               interpretation);
      data_out.build_patches(2);
      return series.write_hdf5(data_out,
                               "field-" + Utilities::int_to_string(step, 4),
                               times[step]);
    };
    {
      ifem::FieldSeries series(output, "field", comm);
      for (unsigned int step = 0; step < times.size(); ++step)
        write(series, step);
    }
    std::string original;
    if (root)
      original = read_text(output.file("field.xdmf"));
    {
      // continue from steps 0 and 1 on disk, write step 2 again
      ifem::FieldSeries series(output, "field", comm);
      for (unsigned int step = 0; step < 2; ++step)
        series.add_existing("field-" + Utilities::int_to_string(step, 4),
                            times[step]);
      write(series, 2);
    }
    if (!root)
      return;

    const std::string d = std::to_string(dim) + "d: ";
    ifem_tests::check(d + "one .h5 per step",
                      ifem_tests::files_ending_in(output.directory, ".h5")
                        == std::vector<std::string>{"field-0000.h5",
                                                    "field-0001.h5",
                                                    "field-0002.h5"});
    ifem_tests::check(
      d + "no .vtu",
      ifem_tests::files_ending_in(output.directory, "vtu").empty());
    const std::size_t n_nodes
      = tria.n_global_active_cells() * Utilities::pow(3, dim);
    double max_x = 0, max_u = 0;
    for (unsigned int step = 0; step < times.size(); ++step)
      {
        const std::string h5
          = output.file("field-" + Utilities::int_to_string(step, 4) + ".h5");
        const auto nodes = ifem_tests::read_h5(h5, "nodes");
        const auto u     = ifem_tests::read_h5(h5, "u");
        const auto p     = ifem_tests::read_h5(h5, "p");
        const bool sizes = nodes.n_rows() == n_nodes && nodes.n_columns() == dim
                           && u.n_rows() == n_nodes && u.n_columns() == 3
                           && p.n_rows() == n_nodes && p.n_columns() == 1;
        ifem_tests::check(d + "sizes of step " + std::to_string(step), sizes);
        if (!sizes)
          continue;
        const Field<dim> f(times[step]);
        for (std::size_t i = 0; i < n_nodes; ++i)
          {
            Point<dim> x;
            for (unsigned int c = 0; c < dim; ++c)
              {
                x[c] = nodes(i, c);
                // on the grid of 1/2^(refinements+1)
                const double k = x[c] * (2 << refinements);
                max_x          = std::max(max_x, std::abs(k - std::round(k)));
                max_x          = std::max({max_x, -x[c], x[c] - 1});
              }
            for (unsigned int c = 0; c < 3; ++c)
              max_u
                = std::max(max_u,
                           std::abs(u(i, c) - (c < dim ? f.value(x, c) : 0.)));
            max_u = std::max(max_u, std::abs(p(i, 0) - f.value(x, dim)));
          }
      }
    std::cout << d << n_nodes << " nodes per step" << std::endl;
    std::cerr << d << "max node off the grid " << max_x
              << ", max |value - closed form| " << max_u << std::endl;
    ifem_tests::check_close(d + "nodes on the grid", max_x, 0, 1e-12);
    ifem_tests::check_close(d + "values = closed form", max_u, 0, 1e-12);

    const auto steps  = ifem_tests::read_xdmf(output.file("field.xdmf"));
    bool       listed = steps.size() == times.size();
    for (unsigned int s = 0; listed && s < steps.size(); ++s)
      listed = std::abs(steps[s].time - times[s]) < 1e-12
               && steps[s].items.size() == 4
               && steps[s].items[0].file
                    == "field-" + Utilities::int_to_string(s, 4) + ".h5";
    ifem_tests::check(d + ".xdmf lists the steps at their times", listed);
    ifem_tests::check(d + ".xdmf items are data sets of the h5 files",
                      ifem_tests::xdmf_items_exist(output.directory, steps));
    const bool same = read_text(output.file("field.xdmf")) == original;
    std::cout << d << "xdmf of 3 steps and of the series continued from 2: "
              << (same ? "same" : "DIFFERENT") << std::endl;
    ifem_tests::check(d + "continued series = the original", same);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>(3);
  test<3>(2);
  return ifem_tests::exit_code();
}
