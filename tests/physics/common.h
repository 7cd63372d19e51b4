// Shared by the electric-field tests: a distributed mesh from Mesh entries
// and the field's parameters from a .prm text.
#ifndef ifem_tests_physics_common_h
#define ifem_tests_physics_common_h

#include <ifem/base/mesh.h>
#include <ifem/physics/electric_field.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria.h>

#include <memory>
#include <string>

namespace physics_tests
{
  using namespace dealii;

  template <int dim>
  std::unique_ptr<parallel::distributed::Triangulation<dim>>
  make_mesh(const std::string &generator,
            const std::string &arguments,
            const unsigned int refinements)
  {
    auto tria = std::make_unique<parallel::distributed::Triangulation<dim>>(
      MPI_COMM_WORLD);
    ifem::MeshParameters mesh;
    mesh.grid_generator     = generator;
    mesh.grid_arguments     = arguments;
    mesh.global_refinements = refinements;
    ifem::create_mesh(*tria, mesh);
    return tria;
  }

  /** The parameters of `subsection Electric field` with @p entries
      (`set X = Y` lines) inside. */
  inline ifem::physics::ElectricFieldParameters
  field_parameters(const std::string &entries)
  {
    ParameterHandler prm;
    ifem::physics::ElectricFieldParameters::declare_parameters(prm);
    prm.parse_input_from_string("subsection Electric field\n" + entries
                                + "\nend\n");
    ifem::physics::ElectricFieldParameters p;
    p.parse_parameters(prm);
    return p;
  }

  inline bool
  is_root()
  {
    return Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }
} // namespace physics_tests

#endif
