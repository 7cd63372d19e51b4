// The FSI driver's electric field: the quasi-static potential on the fluid
// mesh for the electrokinetic force terms and the electro-osmotic slip of
// the fluid's walls (doc/electrokinetics.md).

#include <ifem/base/exceptions.h>
#include <ifem/base/field_series.h>
#include <ifem/base/functions.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/physics/electric_field.h>
#include <ifem/physics/electro_osmosis.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_values.h>

#include <algorithm>

#include "solid_data.h"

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
      for (const auto &bc : fluid_params.boundary_conditions)
        if (bc.type == fluid::BoundaryCondition::Type::electro_osmotic)
          {
            if (!declared)
              throw InputError(bc.name
                               + "Type = electro-osmotic: the slip needs "
                                 "the electric field; add subsection "
                                 "Electric field with its electrodes");
            for (const auto id : bc.ids)
              electro_osmotic_zeta[id] = bc.zeta_potential;
          }
      if (declared)
        {
          electric_params
            = std::make_unique<physics::ElectricFieldParameters>();
          electric_params->parse_parameters(prm);
          std::vector<bool> in_a_medium(solid_names.size(), false);
          for (const auto &m : electric_params->solid_media)
            {
              const auto named = physics::solids_named(m.solids, solid_names);
              if (named.empty())
                throw InputError("Electric field/Solid media: '" + m.solids
                                 + "' is not one of FSI/Solids");
              for (const unsigned int i : named)
                {
                  if (in_a_medium[i])
                    throw InputError("Electric field/Solid media: the solid '"
                                     + solid_names[i] + "' is in two items");
                  in_a_medium[i] = true;
                }
              medium_solids.push_back(named);
            }
          if (!electro_osmotic_zeta.empty()
              && !(electric_params->permittivity > 0.))
            throw InputError("Electric field/Permittivity must be positive: "
                             "it is the fluid's eps in the electro-osmotic "
                             "slip -eps zeta E_t / mu of Boundary "
                             "conditions");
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
        = std::make_unique<FieldSeries>(output, "electric_field", comm);
      for (auto &term : interaction_terms)
        if (term->uses_electric_field())
          term->set_electric_field(*electric_field);
    }

    template <int dim>
    void
    FSIProblem<dim>::update_electric_field(const unsigned int step)
    {
      if (!electric_field)
        return;
      // the field is not in the checkpoint: after a restart (and after
      // refinement) it is solved again at once
      if (!electric_field->is_solved() || electric_params->resolve_due(step))
        {
          TimerOutput::Scope scope(timer, "physics: electric field");
          if (!medium_solids.empty())
            set_solid_media();
          electric_field->solve();
        }
      if (electro_osmotic_zeta.empty())
        return;
      // at every step: the fluid drops the values on a new mesh, and an AC
      // slip follows the field in time (at the step's new time level)
      TimerOutput::Scope scope(timer, "physics: electro-osmotic slip");
      TrilinosWrappers::MPI::Vector slip;
      physics::electro_osmotic_slip(*electric_field,
                                    ns->get_dof_handler(),
                                    ns->get_mapping(),
                                    electro_osmotic_zeta,
                                    ns->viscosity(),
                                    ns->time() + fluid_params.time.dt,
                                    slip);
      ns->set_boundary_velocity(slip);
    }

    template <int dim>
    void
    FSIProblem<dim>::set_solid_media()
    {
      const auto &dof_handler = ns->get_dof_handler();
      const auto &fe          = dof_handler.get_fe();
      // the hanging-node and periodicity lines of the fluid's constraints:
      // a Dirichlet wall keeps its nodes' share of the solids' volume
      AffineConstraints<double> geometric;
      geometric.reinit(ns->locally_relevant_dofs());
      for (const auto &line : ns->get_zero_constraints().get_lines())
        if (!line.entries.empty())
          {
            geometric.add_line(line.index);
            geometric.add_entries(line.index, line.entries);
          }
      geometric.close();

      // int N_J in the x-velocity DoF of node J
      TrilinosWrappers::MPI::Vector node_volume(ns->locally_owned_dofs(), comm);
      {
        const QGauss<dim>                    quadrature(fe.degree + 1);
        FEValues<dim>                        fe_values(ns->get_mapping(),
                                fe,
                                quadrature,
                                update_values | update_JxW_values);
        Vector<double>                       cell_volume(fe.n_dofs_per_cell());
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              fe_values.reinit(cell);
              cell_volume = 0.;
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                if (fe.system_to_component_index(i).first == 0)
                  for (unsigned int q = 0; q < quadrature.size(); ++q)
                    cell_volume(i)
                      += fe_values.shape_value(i, q) * fe_values.JxW(q);
              cell->get_dof_indices(dofs);
              geometric.distribute_local_to_global(cell_volume,
                                                   dofs,
                                                   node_volume);
            }
        node_volume.compress(VectorOperation::add);
      }

      // chi_J of each item, and per owned cell its nodes' mean
      const physics::Medium        medium{electric_params->conductivity,
                                   electric_params->permittivity};
      std::vector<physics::Medium> cell_media(
        ns->get_triangulation().n_active_cells(),
        medium);
      std::vector<double>           covered(cell_media.size(), 0.);
      TrilinosWrappers::MPI::Vector chi(ns->locally_owned_dofs(), comm);
      TrilinosWrappers::MPI::Vector chi_ghosted(ns->locally_owned_dofs(),
                                                ns->locally_relevant_dofs(),
                                                comm);
      for (unsigned int k = 0; k < medium_solids.size(); ++k)
        {
          chi = 0.;
          for (const unsigned int i : medium_solids[k])
            {
              const auto             &s = *solids[i]->solid;
              coupling::Transfer<dim> transfer(coupling_params);
              transfer.set_periodic_box(periodic_box);
              transfer.reinit(dof_handler, geometric, s.current_positions(), 0);
              transfer.spread_scalar(s.lumped_mass(), chi);
            }
          for (const auto j : chi.locally_owned_elements())
            if (!geometric.is_constrained(j))
              chi[j] = node_volume[j] > 0. ? chi[j] / node_volume[j] : 0.;
          chi.compress(VectorOperation::insert);
          geometric.distribute(chi);
          chi_ghosted = chi;

          const auto &m = electric_params->solid_media[k];
          std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                cell->get_dof_indices(dofs);
                double       sum = 0;
                unsigned int n   = 0;
                for (unsigned int i = 0; i < dofs.size(); ++i)
                  if (fe.system_to_component_index(i).first == 0)
                    {
                      sum += chi_ghosted[dofs[i]];
                      ++n;
                    }
                const unsigned int c = cell->active_cell_index();
                // the solids of all items cover at most the whole cell
                const double x = std::clamp(sum / n, 0., 1. - covered[c]);
                covered[c] += x;
                cell_media[c].conductivity
                  += x * (m.conductivity - medium.conductivity);
                cell_media[c].permittivity
                  += x * (m.permittivity - medium.permittivity);
              }
        }
      electric_field->set_medium(
        [cell_media](
          const typename Triangulation<dim>::active_cell_iterator &cell) {
          return cell_media[cell->active_cell_index()];
        });
    }

    template <int dim>
    void
    FSIProblem<dim>::write_electric_field(const unsigned int step)
    {
      if (!electric_field)
        return;
      electric_field->write_output(*electric_record,
                                   output.directory,
                                   "electric_field",
                                   step,
                                   ns->time());
    }

    template <int dim>
    const physics::ElectricField<dim> *
    FSIProblem<dim>::get_electric_field() const
    {
      return electric_field.get();
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
