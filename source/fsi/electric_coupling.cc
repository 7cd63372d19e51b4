// The FSI driver's electric field: the quasi-static potential on the fluid
// mesh for the electrokinetic force terms (doc/electrokinetics.md).

#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/physics/electric_field.h>

#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

namespace ifem
{
  namespace fsi
  {
    template <int dim>
    void
    FSIProblem<dim>::parse_electric_field_parameters()
    {
      // declared only where the file has the subsection
      const bool declared = prm.subsection_path_exists({"Electric field"});
      if (declared)
        {
          electric_params
            = std::make_unique<physics::ElectricFieldParameters>();
          electric_params->parse_parameters(prm);
          return;
        }
      for (const auto &term : interaction_terms)
        if (term->uses_electric_field())
          throw InputError("Interactions/Terms: '" + term->name()
                           + "' needs the electric field; add subsection "
                             "Electric field with its electrodes");
    }

    template <int dim>
    void
    FSIProblem<dim>::setup_electric_field()
    {
      if (!electric_params)
        return;
      electric_field
        = std::make_unique<physics::ElectricField<dim>>(ns->get_triangulation(),
                                                        ns->get_mapping(),
                                                        *electric_params);
      electric_record
        = std::make_unique<PVDRecord>(output.file("electric_field.pvd"));
      for (auto &term : interaction_terms)
        if (term->uses_electric_field())
          term->set_electric_field(*electric_field);
      update_electric_field(params.checkpoint.restart ? ns->step_number() + 1
                                                      : 0);
    }

    template <int dim>
    void
    FSIProblem<dim>::update_electric_field(const unsigned int step)
    {
      if (!electric_field)
        return;
      // the field is not in the checkpoint: after a restart (and after
      // refinement) it is solved again at once
      if (electric_field->is_solved() && !electric_params->resolve_due(step))
        return;
      TimerOutput::Scope scope(timer, "physics: electric field");
      electric_field->solve();
    }

    template <int dim>
    void
    FSIProblem<dim>::write_electric_field(const unsigned int step)
    {
      if (!electric_field)
        return;
      const std::string name = electric_field->write_output(output.directory,
                                                            "electric_field",
                                                            step);
      electric_record->add(ns->time(), name);
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
