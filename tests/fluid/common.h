// Set-up shared by the fluid monitor tests: Monitors from a list of entries
// of the "Monitors" section, and a field interpolated into a ghosted vector
// (what the driver hands the monitors).
#ifndef ifem_tests_fluid_common_h
#define ifem_tests_fluid_common_h

#include <ifem/fluid/monitors.h>

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <string>
#include <utility>
#include <vector>

namespace ifem_tests
{
  template <int dim>
  ifem::fluid::Monitors<dim>
  make_monitors(const std::vector<std::pair<std::string, std::string>> &entries)
  {
    dealii::ParameterHandler prm;
    ifem::fluid::Monitors<dim>::declare_parameters(prm);
    prm.enter_subsection("Monitors");
    for (const auto &[entry, value] : entries)
      prm.set(entry, value);
    prm.leave_subsection();
    ifem::fluid::Monitors<dim> monitors;
    monitors.parse_parameters(prm);
    return monitors;
  }

  template <int dim>
  dealii::TrilinosWrappers::MPI::Vector
  interpolate_ghosted(const dealii::Mapping<dim>    &mapping,
                      const dealii::DoFHandler<dim> &dof_handler,
                      const dealii::Function<dim>   &function)
  {
    dealii::IndexSet relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    const MPI_Comm                        comm = dof_handler.get_communicator();
    dealii::TrilinosWrappers::MPI::Vector owned(
      dof_handler.locally_owned_dofs(),
      comm);
    dealii::VectorTools::interpolate(mapping, dof_handler, function, owned);
    dealii::TrilinosWrappers::MPI::Vector
      ghosted(dof_handler.locally_owned_dofs(), relevant, comm);
    ghosted = owned;
    return ghosted;
  }
} // namespace ifem_tests

#endif
