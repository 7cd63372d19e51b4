// FSIProblem: its parameters, set-up, the time loop and its error boundary.
// The coupling schemes are in solver_schemes.cc, their parts in
// step_parts.cc, statistics in statistics.cc, checkpoints in checkpoint.cc.

#include <ifem/base/exceptions.h>
#include <ifem/base/field_series.h>
#include <ifem/base/functions.h>
#include <ifem/base/statistics.h>
#include <ifem/coupling/parameters.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/monitors.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/copies.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/implicit_elasticity.h>
#include <ifem/physics/electric_field.h>
#include <ifem/physics/force_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <sstream>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      // Top-level subsections a solid may not be named after: its
      // subsection would merge with theirs.
      const std::set<std::string> reserved_names = {"Physical properties",
                                                    "Mesh",
                                                    "Boundary conditions",
                                                    "Pressure reference",
                                                    "Body force",
                                                    "Initial condition",
                                                    "Stabilization",
                                                    "Nonlinear solver",
                                                    "Linear solver",
                                                    "Time stepping",
                                                    "Output",
                                                    "Monitors",
                                                    "Coupling",
                                                    "FSI",
                                                    "Interactions",
                                                    "Electric field"};
    } // namespace

    template <int dim>
    void
    FSIProblem<dim>::declare_parameters(ParameterHandler  &prm,
                                        const std::string &prm_text)
    {
      fluid::NavierStokesParameters::declare_parameters(prm);
      OutputParameters::declare_parameters(prm, "output-fsi");
      fluid::Monitors<dim>::declare_parameters(prm);
      coupling::Transfer<dim>::declare_parameters(prm);
      FSIParameters::declare_parameters(prm);
      physics::InteractionParameters::declare_parameters(prm, prm_text);
      if (has_top_level_subsection(prm_text, "Electric field"))
        physics::ElectricFieldParameters::declare_parameters(prm);
      for (const auto &name : solid_names_in_text(prm_text))
        {
          if (reserved_names.count(name))
            throw InputError("FSI/Solids: '" + name
                             + "' is the name of a top-level subsection; "
                               "choose another name for the solid");
          prm.enter_subsection(name);
          solid::Solid<dim>::declare_parameters(prm);
          prm.enter_subsection("Re-entry");
          ReEntryParameters::declare_parameters(prm);
          prm.leave_subsection();
          CopiesParameters<dim>::declare_parameters(prm);
          prm.leave_subsection();
        }
    }

    template <int dim>
    FSIProblem<dim>::FSIProblem(ParameterHandler &prm)
        : prm(prm)
        , comm(MPI_COMM_WORLD)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
        // rank 0's times: the MPI-aware TimerOutput would print a warning
        // when a failure ends the run by an exception
        , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
    {
      wall_start = MPI_Wtime();
      fluid_params.parse_parameters(prm, dim);
      if (fluid_params.time.is_steady())
        throw InputError("Time stepping/Scheme: an FSI run needs bdf1 or "
                         "bdf2, not steady");
      output.parse_parameters(prm);
      params.parse_parameters(prm, dim);
      for (unsigned int d = 0; d < dim; ++d)
        gravity[d] = params.gravity[d];
      monitors = std::make_unique<fluid::Monitors<dim>>();
      monitors->parse_parameters(prm);
      coupling_params.parse_parameters(prm);

      for (const auto &name : params.solids)
        create_solids(name);
      for (const auto &name : params.force_solids)
        for (const unsigned int i : physics::solids_named(name, solid_names))
          {
            if (solids[i]->group >= 0
                && !copy_groups[solids[i]->group].per_cell_statistics)
              throw InputError("FSI/Force solids: '" + name + "' needs " + name
                               + "/Copies/Statistics per cell = true");
            force_solids.push_back(i);
          }
      if (!force_solids.empty())
        {
          if (monitors->get_force_boundary_ids().empty())
            throw InputError("FSI/Force solids needs Monitors/Force boundary "
                             "ids (the drag and lift columns it adds to)");
          coefficient_scale
            = monitors->force_coefficient_scale(fluid_params.density);
        }
      interaction_params.parse_parameters(prm);
      interaction_terms
        = interaction_params.create_terms<dim>(prm, solid_names);
      interaction_energies.assign(interaction_terms.size(), 0.);
      if (params.scheme == CouplingScheme::implicit)
        for (auto &term : interaction_terms)
          term->set_volume_force_implicit(true);
      parse_electric_field_parameters();
      ns = std::make_unique<fluid::NavierStokes<dim>>(comm, fluid_params);
    }

    template <int dim>
    FSIProblem<dim>::~FSIProblem() = default;

    template <int dim>
    fluid::NavierStokes<dim> &
    FSIProblem<dim>::get_fluid()
    {
      return *ns;
    }

    template <int dim>
    unsigned int
    FSIProblem<dim>::n_solids() const
    {
      return solids.size();
    }

    template <int dim>
    solid::Solid<dim> &
    FSIProblem<dim>::get_solid(const unsigned int i)
    {
      AssertIndexRange(i, solids.size());
      return *solids[i]->solid;
    }

    template <int dim>
    const std::string &
    FSIProblem<dim>::solid_name(const unsigned int i) const
    {
      AssertIndexRange(i, solids.size());
      return solids[i]->name;
    }

    template <int dim>
    const std::vector<Tensor<1, dim>> &
    FSIProblem<dim>::solid_velocities(const unsigned int i) const
    {
      AssertIndexRange(i, solids.size());
      return solids[i]->v;
    }

    template <int dim>
    Statistics &
    FSIProblem<dim>::get_statistics()
    {
      return *statistics;
    }

    template <int dim>
    double
    FSIProblem<dim>::time() const
    {
      return ns->time();
    }

    template <int dim>
    unsigned int
    FSIProblem<dim>::step_number() const
    {
      return ns->step_number();
    }

    template <int dim>
    void
    FSIProblem<dim>::add_force_term(
      const unsigned int                       i,
      std::unique_ptr<physics::ForceTerm<dim>> term)
    {
      AssertIndexRange(i, solids.size());
      solids[i]->terms.push_back(std::move(term));
    }

    template <int dim>
    const std::vector<std::pair<unsigned int, unsigned int>> &
    FSIProblem<dim>::near_contact_warnings() const
    {
      return warned_pairs;
    }

    template <int dim>
    double
    FSIProblem<dim>::interaction_energy(const unsigned int i) const
    {
      AssertIndexRange(i, interaction_energies.size());
      return interaction_energies[i];
    }

    template <int dim>
    void
    FSIProblem<dim>::fail(const std::string &what)
    {
      std::ostringstream os;
      os << "fsi: step " << step_in_progress << " (from t = " << time_n
         << ", dt = " << fluid_params.time.dt
         << ", Coupling scheme = " << coupling_scheme_name(params.scheme)
         << "): " << what << ". ";
      // the two limits of the stability map (doc/fsi.md): added mass
      // (density ratio) and the elastic waves of the explicit internal
      // force (dt below about the solid's node spacing over its wave speed)
      switch (params.scheme)
        {
          case CouplingScheme::explicit_step:
            os << "Try FSI/Coupling scheme = subiterated or semi-implicit "
                  "(stable for large density ratios), implicit (also for "
                  "stiff solids: explicit and semi-implicit need dt below "
                  "about the solid's node spacing over its wave speed "
                  "sqrt((lambda + 2 G) / max(rho_s, rho_f)), see the "
                  "stability map in doc/fsi.md), or a smaller Time "
                  "stepping/Time step.";
            break;
          case CouplingScheme::semi_implicit:
            os << "Try FSI/Coupling scheme = implicit (stiff solids: the "
                  "elastic force is explicit here and needs dt below about "
                  "the solid's node spacing over its wave speed sqrt((lambda "
                  "+ 2 G) / max(rho_s, rho_f)), see the stability map in "
                  "doc/fsi.md), or a smaller Time stepping/Time step.";
            break;
          case CouplingScheme::implicit:
            os << "Try a smaller Time stepping/Time step (the kernel "
                  "positions and the fluid stress are lagged) or a finer "
                  "solid mesh.";
            break;
          case CouplingScheme::subiterated:
            os << "Try a smaller Time stepping/Time step, a smaller "
                  "FSI/Initial relaxation or more FSI/Max sub-iterations.";
            break;
        }
      os << " The output holds the solids' last good configuration (t = "
         << time_n
         << ") and the fluid's present solution (its last good step if "
            "the fluid solve failed).";
      try
        {
          if (output.write_fields && is_set_up)
            write_output();
        }
      catch (...)
        {
          // the failure message matters more than the output
        }
      throw SolverFailure(os.str());
    }

    template <int dim>
    void
    FSIProblem<dim>::setup_fluid_vectors()
    {
      component_dofs.clear();
      for (unsigned int d = 0; d < dim; ++d)
        {
          std::vector<bool> mask(dim + 1, false);
          mask[d] = true;
          component_dofs.push_back(
            DoFTools::extract_dofs(ns->get_dof_handler(), ComponentMask(mask)));
        }
      time_derivative.reinit(ns->locally_owned_dofs(),
                             ns->locally_relevant_dofs(),
                             comm);
      for (auto &s : solids)
        {
          s->spread.reinit(ns->locally_owned_dofs(), comm);
          s->spread_mass.reinit(ns->locally_owned_dofs(), comm);
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::setup_solids()
    {
      for (auto &s : solids)
        {
          // initial displacement (a pre-deformed solid); its velocity is
          // the fluid's
          s->solid->initialize_dynamics();
          s->volume_0 = s->solid->reference_volume();
          if (s->rigid)
            s->rigid_weights = s->solid->lumped_mass();
          s->u_old = s->solid->displacement();
          if (params.spreads_mass())
            {
              const std::vector<double> row_sum = s->solid->lumped_mass();
              const double              drho
                = std::max(s->solid->density() - ns->density(), 0.);
              s->lumped_mass.assign(s->node_dofs().size(), 0.);
              for (unsigned int n = 0; n < s->node_dofs().size(); ++n)
                {
                  bool all_fixed = true;
                  for (unsigned int d = 0; d < dim; ++d)
                    all_fixed = all_fixed && s->fixed()[n][d];
                  // a node held in every component does not move: its mass
                  // is the support's
                  if (!all_fixed)
                    s->lumped_mass[n] = drho * row_sum[n];
                }
            }
          if (!(s->solid->min_jacobian() > 0))
            throw InputError(s->name
                             + "/Solid/Initial displacement inverts "
                               "an element");
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::pass_fluid_mesh_to_terms()
    {
      for (auto &term : interaction_terms)
        term->set_fluid_mesh(ns->get_triangulation(), ns->get_mapping());
    }

    template <int dim>
    void
    FSIProblem<dim>::setup()
    {
      output.create_directory();
      write_parameters(prm, output.file("parameters.prm"));
      statistics
        = std::make_unique<Statistics>(comm, output.file("statistics.csv"));
      fluid_record = std::make_unique<FieldSeries>(output, "solution", comm);

      const std::string checkpoint = output.file("checkpoint");
      if (params.checkpoint.restart)
        ns->load(checkpoint);
      else
        {
          ns->make_mesh();
          ns->setup();
        }
      monitors->check_points(ns->get_mapping(), ns->get_dof_handler());
      setup_electric_field();
      {
        std::vector<std::array<unsigned int, 3>> pairs;
        for (const auto &bc : fluid_params.boundary_conditions)
          if (bc.type == fluid::BoundaryCondition::Type::periodic)
            pairs.push_back(
              {{bc.ids[0], bc.periodic_id, bc.periodic_direction}});
        periodic_box = make_periodic_box(ns->get_triangulation(), pairs);
        for (auto &s : solids)
          {
            s->nodes->set_periodic_box(periodic_box);
            s->qpoints->set_periodic_box(periodic_box);
          }
        for (auto &term : interaction_terms)
          term->set_periodic_box(periodic_box);
        for (auto &s : solids)
          if (s->re_entry_parameters.active())
            s->re_entry
              = std::make_unique<ReEntry<dim>>(s->re_entry_parameters,
                                               s->name,
                                               ns->get_triangulation(),
                                               periodic_box);
      }
      setup_solids();
      if (!params.checkpoint.restart)
        {
          check_initial_overlaps();
          base_level = ns->get_triangulation().n_global_levels() - 1;
        }
      if (params.refinement_levels > 0 && !params.checkpoint.restart)
        {
          // one level per pass; the initial condition is set again on the
          // refined mesh (it may not be representable on the coarse one)
          for (unsigned int l = 0; l < params.refinement_levels; ++l)
            refine_near_solids(false);
          ns->setup();
        }
      pass_fluid_mesh_to_terms();
      setup_fluid_vectors();
      try
        {
          locate_solids();
        }
      catch (const InputError &e)
        {
          throw InputError(std::string("FSI: a solid lies (partly) outside "
                                       "the fluid domain at t = 0: ")
                           + e.what());
        }
      const auto v = interpolate_velocities();
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          auto &s = *solids[i];
          s.v     = v[i];
          s.v_old = v[i]; // no initial acceleration
          s.solid->set_nodal_velocities(s.v);
          s.force.assign(s.v.size(), Tensor<1, dim>());
          s.power_solid = s.power_fluid = 0;
        }
      if (params.checkpoint.restart)
        {
          load_solids(checkpoint + ".fsi");
          time_derivative = ns->get_time_derivative();
        }
      // the solids are in place: they may take part in the field
      update_electric_field(params.checkpoint.restart ? ns->step_number() + 1
                                                      : 0);
      is_set_up = true;

      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::cout << "fsi " << dim << "d: fluid "
                    << ns->get_triangulation().n_global_active_cells()
                    << " cells, " << ns->get_dof_handler().n_dofs()
                    << " DoFs; ";
          for (const auto &s : solids)
            if (s->group < 0)
              std::cout << "solid '" << s->name << "' " << s->solid->n_nodes()
                        << " nodes; ";
          for (const auto &g : copy_groups)
            std::cout << g.size << " copies of '" << g.name << "' (" << g.name
                      << "_1...) of " << solids[g.first]->solid->n_nodes()
                      << " nodes; ";
          std::cout << Utilities::MPI::n_mpi_processes(comm) << " rank(s), "
                    << coupling_scheme_name(params.scheme) << " coupling"
                    << std::endl;
        }
      if (params.checkpoint.restart)
        {
          // the field files written so far stay in the series
          if (output.write_fields && output.interval > 0)
            for (unsigned int k = 0; k <= ns->step_number();
                 k += output.interval)
              {
                const double      t    = k * fluid_params.time.dt;
                const std::string nnnn = Utilities::int_to_string(k, 4);
                fluid_record->add_existing("solution-" + nnnn, t);
                if (electric_record)
                  electric_record->add_existing("electric_field_" + nnnn, t);
                for (auto &s : solids)
                  s->solid->continue_output(k, t);
              }
          if (Utilities::MPI::this_mpi_process(comm) == 0)
            std::cout << "restart from '" << checkpoint << "' at step "
                      << ns->step_number() << ", t = " << ns->time()
                      << std::endl;
          return;
        }
      record_statistics(StepResult{{}, 0, 0, 0}, 0.);
      if (output.write_fields && output.interval > 0)
        write_output();
    }

    template <int dim>
    void
    FSIProblem<dim>::do_time_step()
    {
      Timer step_timer(comm, true);
      step_in_progress = ns->step_number() + 1;
      time_n           = ns->time();
      if (params.refinement_levels > 0 && params.refinement_interval > 0
          && ns->step_number() > 0
          && ns->step_number() % params.refinement_interval == 0)
        refine_near_solids(true);
      for (auto &s : solids)
        s->u_start = s->solid->displacement();
      update_electric_field(step_in_progress);

      // The one error boundary of the step: a failing part throws
      // SolverFailure, the solids go back to x^n, and fail() writes the
      // last good state and reports.
      StepResult result;
      try
        {
          switch (params.scheme)
            {
              case CouplingScheme::explicit_step:
                result = explicit_step();
                break;
              case CouplingScheme::semi_implicit:
                result = semi_implicit_step();
                break;
              case CouplingScheme::implicit:
                result = implicit_step();
                break;
              case CouplingScheme::subiterated:
                result = subiterated_step();
                break;
            }
          move_solids(result.velocities); // x^{n+1}
        }
      catch (const SolverFailure &e)
        {
          restore_solids();
          locate_solids();
          fail(e.what());
        }
      for (auto &s : solids)
        {
          s->u_old = s->u_start;
          s->v_old = s->v;
        }
      // a rigid solid's velocity is its rigid field at x^{n+1}
      for (unsigned int i = 0; i < solids.size(); ++i)
        solids[i]->v = solids[i]->rigid ? solids[i]->solid->nodal_velocities()
                                        : result.velocities[i];
      re_enter_solids();
      end_interaction_step();
      // the fluid time derivative for the monitors' variational force
      time_derivative = ns->get_time_derivative();

      record_statistics(result, step_timer.wall_time());
      const unsigned int step    = ns->step_number();
      const unsigned int n_steps = fluid_params.time.n_steps();
      if (output.write_fields
          && ((output.interval > 0 && step % output.interval == 0)
              || (output.interval == 0 && step == n_steps)))
        write_output();
      if (params.checkpoint.interval > 0
          && step % params.checkpoint.interval == 0)
        save_checkpoint();
    }

    template <int dim>
    void
    FSIProblem<dim>::refine_near_solids(const bool transfer_state)
    {
      TimerOutput::Scope scope(timer, "fluid: refinement near solids");
      auto              &tria   = ns->get_triangulation();
      const unsigned int target = base_level + params.refinement_levels;
      double             c      = 2.;
      if (!solids.empty())
        c = 2. * solids.front()->nodes->get_dilation_factor();
      std::vector<std::vector<Point<dim>>> x;
      std::vector<BoundingBox<dim>>        boxes;
      // across a periodic boundary: the nodes wrapped into the box, and
      // the distance to the nearest image of a node
      const bool periodic = periodic_box.any();
      for (const auto &s : solids)
        {
          x.push_back(s->solid->current_positions());
          for (auto &p : x.back())
            p = periodic_box.wrap(p);
          boxes.emplace_back(x.back());
        }
      const auto distance = [&](const Point<dim> &p, const Point<dim> &c) {
        Tensor<1, dim> d = p - c;
        for (unsigned int k = 0; k < dim; ++k)
          if (periodic_box.periodic[k])
            d[k] -= periodic_box.period(k)
                    * std::round(d[k] / periodic_box.period(k));
        return d.norm();
      };
      // a cell is near a solid if a solid node lies within band kernel
      // radii (of the target level's cell size) plus half the cell
      const auto near = [&](const auto &cell) {
        const double h      = cell->diameter() / std::sqrt(double(dim));
        const double h_fine = h / std::pow(2., double(target) - cell->level());
        const double r
          = params.refinement_band * c * h_fine + 0.5 * cell->diameter();
        const Point<dim> centre = cell->center();
        for (unsigned int i = 0; i < x.size(); ++i)
          {
            BoundingBox<dim> b = boxes[i];
            b.extend(r);
            if (!periodic && !b.point_inside(centre))
              continue;
            for (const auto &p : x[i])
              if (distance(p, centre) < r)
                return true;
          }
        return false;
      };
      bool changed = false;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int level   = cell->level();
            const bool         is_near = near(cell);
            if (is_near && level < target)
              {
                cell->set_refine_flag();
                changed = true;
              }
            else if (!is_near && level > base_level)
              {
                cell->set_coarsen_flag();
                changed = true;
              }
          }
      if (Utilities::MPI::logical_or(changed, comm) == false)
        return;
      if (!transfer_state)
        {
          tria.prepare_coarsening_and_refinement();
          tria.execute_coarsening_and_refinement();
          return; // setup() follows
        }
      ns->refine_flagged_cells(); // transfers u, u^n, u^{n-1}, du/dt
      pass_fluid_mesh_to_terms();
      setup_fluid_vectors();
      time_derivative = ns->get_time_derivative();
      // the transfers notice the new mesh and rebuild their fluid data
      locate_solids();
    }

    template <int dim>
    void
    FSIProblem<dim>::write_output()
    {
      const unsigned int step = ns->step_number();
      if (n_output_files > 0 && step == last_output_step)
        return;
      TimerOutput::Scope scope(timer, "output");
      ns->write_output(output.directory, step, *fluid_record);
      write_electric_field(step);
      for (auto &s : solids)
        s->solid->write_output(step, ns->time());
      ++n_output_files;
      last_output_step = step;
    }

    template <int dim>
    void
    FSIProblem<dim>::run()
    {
      Timer total(comm, true);
      setup();
      const unsigned int n_steps = fluid_params.time.n_steps();
      while (ns->step_number() < n_steps)
        do_time_step();
      monitors->write_line_probes(ns->get_mapping(),
                                  ns->get_dof_handler(),
                                  ns->get_solution(),
                                  output.directory);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::cout << "total wall time " << total.wall_time() << " s"
                  << std::endl;
      timer.print_summary();
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;

    IFEM_REGISTER_PROBLEM_WITH_TEXT(
      "fsi",
      "immersed finite element method: fluid + immersed solids (explicit, "
      "semi-implicit, implicit or sub-iterated coupling)",
      FSIProblem)
  } // namespace fsi
} // namespace ifem
