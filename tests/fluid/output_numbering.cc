// copy_to_numbering(): the fluid's fields in another numbering of the same
// DoFs (NavierStokes::write_output() writes the velocity-first numbering of
// Preconditioner = block, pcd or simple through it on more than one rank).
// On a distributed mesh with hanging nodes, 2d and 3d: a Q1^dim x Q1
// function interpolated in the velocity-first numbering and copied to the
// numbering of distribute_dofs() equals the same function interpolated
// there, at every locally relevant DoF (exactly: the copy moves values);
// and back again.
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;

namespace
{
  /** A smooth field, different in every component. */
  template <int dim>
  class Field : public Function<dim>
  {
  public:
    Field()
        : Function<dim>(dim + 1)
    {}

    double
    value(const Point<dim> &p, const unsigned int c) const override
    {
      return std::sin(1. + c + 3. * p[0]) * std::cos(2. * p[1] - c)
             + (dim == 3 ? p[dim - 1] * (c + 1) : 0.);
    }
  };

  /** The largest |a - b| over the locally relevant DoFs of @p dofs. */
  template <int dim>
  double
  largest_difference(const DoFHandler<dim>               &dofs,
                     const TrilinosWrappers::MPI::Vector &a,
                     const TrilinosWrappers::MPI::Vector &b)
  {
    double largest = 0;
    for (const auto i : DoFTools::extract_locally_relevant_dofs(dofs))
      largest = std::max(largest, std::abs(a[i] - b[i]));
    return Utilities::MPI::max(largest, dofs.get_communicator());
  }

  template <int dim>
  void
  test()
  {
    const MPI_Comm                            comm = MPI_COMM_WORLD;
    parallel::distributed::Triangulation<dim> tria(comm);
    GridGenerator::hyper_cube(tria);
    tria.refine_global(3);
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] < 0.3)
        cell->set_refine_flag();
    tria.execute_coarsening_and_refinement();

    const FESystem<dim> fe(FE_Q<dim>(1), dim, FE_Q<dim>(1), 1);
    DoFHandler<dim>     velocity_first(tria), standard(tria);
    velocity_first.distribute_dofs(fe);
    std::vector<unsigned int> blocks(dim + 1, 0);
    blocks[dim] = 1;
    DoFRenumbering::component_wise(velocity_first, blocks);
    standard.distribute_dofs(fe);

    const MappingQ1<dim> mapping;
    const Field<dim>     field;
    const auto           u_block
      = ifem_tests::interpolate_ghosted(mapping, velocity_first, field);
    const auto u_standard
      = ifem_tests::interpolate_ghosted(mapping, standard, field);

    const auto copy
      = ifem::fluid::copy_to_numbering(velocity_first, u_block, standard);
    const double forth = largest_difference(standard, copy, u_standard);
    const auto   back
      = ifem::fluid::copy_to_numbering(standard, u_standard, velocity_first);
    const double backward = largest_difference(velocity_first, back, u_block);
    // the numberings differ (else the test would prove nothing)
    bool differ = false;
    for (const auto &cell : velocity_first.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          std::vector<types::global_dof_index> a(fe.n_dofs_per_cell()),
            b(fe.n_dofs_per_cell());
          cell->get_dof_indices(a);
          typename DoFHandler<dim>::active_cell_iterator(&tria,
                                                         cell->level(),
                                                         cell->index(),
                                                         &standard)
            ->get_dof_indices(b);
          differ = differ || a != b;
        }
    differ = Utilities::MPI::logical_or(differ, comm);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << dim << "d, " << standard.n_dofs()
                << " DoFs: copy - interpolant " << forth << ", back "
                << backward << std::endl;
    ifem_tests::check("the numberings differ", differ);
    ifem_tests::check_close("copy to the standard numbering", forth, 0., 0.);
    ifem_tests::check_close("copy back", backward, 0., 0.);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>();
  test<3>();
  return ifem_tests::exit_code();
}
