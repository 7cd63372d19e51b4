// Shared by the interaction-term tests: a solid and the `Interactions`
// terms made from .prm text, as a driver makes them from a file.
#ifndef ifem_tests_physics_prm_text_h
#define ifem_tests_physics_prm_text_h

#include <ifem/base/parameters.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace physics_tests
{
  /** A solid from the text of its `Mesh` and `Solid` subsections. */
  template <int dim>
  std::unique_ptr<ifem::solid::Solid<dim>>
  solid_from_text(const std::string &text, const MPI_Comm comm = MPI_COMM_WORLD)
  {
    dealii::ParameterHandler prm;
    ifem::solid::Solid<dim>::declare_parameters(prm);
    ifem::parse_parameters(prm, text, "test", {});
    ifem::solid::SolidParameters<dim> p;
    p.parse_parameters(prm);
    return std::make_unique<ifem::solid::Solid<dim>>(p, comm);
  }

  /** The one interaction term @p term with the `set` lines @p entries in
      its subsection, between the solids @p solids. */
  template <int dim>
  std::unique_ptr<ifem::physics::InteractionTerm<dim>>
  term_from_text(const std::string              &term,
                 const std::string              &entries,
                 const std::vector<std::string> &solids)
  {
    const std::string text = "subsection Interactions\n set Terms = " + term
                             + "\n subsection " + term + "\n" + entries
                             + "\n end\nend\n";
    dealii::ParameterHandler prm;
    ifem::physics::InteractionParameters::declare_parameters(prm, text);
    ifem::parse_parameters(prm, text, "test", {});
    ifem::physics::InteractionParameters p;
    p.parse_parameters(prm);
    auto terms = p.create_terms<dim>(prm, solids);
    return std::move(terms.front());
  }
} // namespace physics_tests

#endif
