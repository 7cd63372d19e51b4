// Set-up shared by the fluid tests: Monitors from a list of entries of the
// "Monitors" section, a field interpolated into a ghosted vector (what the
// driver hands the monitors), and the pieces of the solver parameters that
// the operator tests fill in code (a unit box with a refinement box, the
// boundary conditions).
#ifndef ifem_tests_fluid_common_h
#define ifem_tests_fluid_common_h

#include <ifem/base/mesh.h>
#include <ifem/fluid/monitors.h>
#include <ifem/fluid/parameters.h>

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

  /**
   * The unit square or cube [0, 1]^dim (colorized: boundary ids 0 to
   * 2 dim - 1, if @p colorize), @p refinements times refined, and once
   * more in the box [0, @p box]^dim.
   */
  template <int dim>
  void
  set_unit_box_mesh(ifem::MeshParameters &mesh,
                    const unsigned int    refinements,
                    const double          box,
                    const bool            colorize)
  {
    mesh.grid_generator     = "hyper_cube";
    mesh.grid_arguments     = colorize ? "0 : 1 : true" : "0 : 1 : false";
    mesh.global_refinements = refinements;
    ifem::MeshParameters::Box refined;
    refined.lower               = std::vector<double>(dim, 0.);
    refined.upper               = std::vector<double>(dim, box);
    refined.levels              = 1;
    mesh.local_refinement_boxes = {refined};
  }

  /** A boundary condition of @p type on @p ids, named @p name ("wall/")
      in its error messages. */
  inline ifem::fluid::BoundaryCondition
  make_boundary_condition(const ifem::fluid::BoundaryCondition::Type     type,
                          const std::vector<dealii::types::boundary_id> &ids,
                          const std::string                             &name)
  {
    ifem::fluid::BoundaryCondition bc;
    bc.type = type;
    bc.ids  = ids;
    bc.name = name;
    return bc;
  }

  /**
   * The colorized unit box's channel: no-slip on boundary 0, the velocity
   * @p inflow (`;`-separated components) on boundary 2, the pressure
   * @p outflow on boundary 1.
   */
  inline std::vector<ifem::fluid::BoundaryCondition>
  wall_inflow_outflow(const std::string &inflow, const std::string &outflow)
  {
    using Type = ifem::fluid::BoundaryCondition::Type;
    auto wall  = make_boundary_condition(Type::noslip, {0}, "wall/");
    auto in    = make_boundary_condition(Type::dirichlet, {2}, "inflow/");
    in.vector_function = inflow;
    auto out = make_boundary_condition(Type::pressure, {1}, "outflow/");
    out.pressure_function = outflow;
    return {wall, in, out};
  }
} // namespace ifem_tests

#endif
