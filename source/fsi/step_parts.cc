// The parts the coupling schemes (solver_schemes.cc) are made of: the FSI
// force of Eq. 13a, spreading (13b), interpolation (13e), the position
// update and its checks.

#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/implicit_elasticity.h>
#include <ifem/physics/force_term.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <sstream>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    template <int dim>
    std::vector<Tensor<1, dim>>
    FSIProblem<dim>::lagged_acceleration(const SolidData &s) const
    {
      const double                dt = fluid_params.time.dt;
      std::vector<Tensor<1, dim>> acc(s.v.size());
      for (unsigned int n = 0; n < acc.size(); ++n)
        acc[n] = (s.v[n] - s.v_old[n]) / dt;
      return acc;
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    FSIProblem<dim>::excess_acceleration(const SolidData &s) const
    {
      // A solid lighter than the fluid keeps the lagged inertia: its
      // negative excess mass in the fluid's mass term would leave the
      // fictitious fluid with (nearly) no mass (the fluid's Newton fails at
      // rho_s = 0.1 rho_f).
      if (s.solid->density() < ns->density())
        return lagged_acceleration(s);
      std::vector<Tensor<1, dim>> acc(s.v.size());
      if (params.excess_convection)
        {
          // The spread excess mass multiplies the Eulerian du/dt at fixed
          // fluid nodes; the solid's material acceleration adds
          // (v . grad) v. Here as the change of the interpolated v^n
          // between x^{n-1} and x^n, so that it cancels the momentum the
          // moving mass would otherwise create (tests/fsi/momentum.cc).
          // Without it a flapping flag's inertia misses a part that grows
          // with the amplitude squared (doc/fsi_scenes.md, FSI2).
          const double                dt = fluid_params.time.dt;
          std::vector<Tensor<1, dim>> v_here;
          s.nodes->interpolate(ns->get_solution(), v_here);
          for (unsigned int n = 0; n < acc.size(); ++n)
            for (unsigned int d = 0; d < dim; ++d)
              if (!s.fixed()[n][d])
                acc[n][d] = (v_here[n][d] - s.v[n][d]) / dt;
        }
      return acc;
    }

    template <int dim>
    void
    FSIProblem<dim>::compute_fsi_force(SolidData                         &s,
                                       const std::vector<Tensor<1, dim>> &acc)
    {
      const unsigned int n_q = s.solid->quadrature().size();
      TimerOutput::Scope scope(timer, "coupling: gradient at solid points");
      s.qpoints->reinit(ns->get_dof_handler(),
                        ns->get_zero_constraints(),
                        s.solid->quadrature_positions(),
                        0);
      std::vector<Tensor<2, dim>> grad;
      s.qpoints->interpolate_gradient(ns->get_solution(), grad);
      const auto grad_v
        = [&grad, n_q](const unsigned int cell,
                       const unsigned int q,
                       const Point<dim> &) { return grad[cell * n_q + q]; };

      // f_ext beyond gravity: the solid's own surface loads (`Traction
      // boundaries`, `Pressure boundaries`) and the physics terms
      std::vector<Tensor<1, dim>> extra;
      if (s.solid->has_surface_loads())
        extra = s.solid->surface_load_nodal_forces(ns->time());
      if (!s.terms.empty())
        {
          extra.resize(s.v.size());
          const auto                     x = s.solid->current_positions();
          const physics::SolidState<dim> state{s.solid->reference_positions(),
                                               x,
                                               s.v,
                                               ns->time(),
                                               static_cast<unsigned int>(
                                                 &s - solids.front().get())};
          for (const auto &term : s.terms)
            term->add_nodal_forces(state, extra);
        }
      if (!s.interaction_force.empty())
        {
          extra.resize(s.v.size());
          for (unsigned int n = 0; n < extra.size(); ++n)
            extra[n] += s.interaction_force[n];
        }
      TimerOutput::Scope         solid_scope(timer, "solid: FSI force (13a)");
      const solid::FSIForce<dim> f = s.solid->fsi_force(ns->density(),
                                                        ns->viscosity(),
                                                        gravity,
                                                        acc,
                                                        grad_v,
                                                        extra);
      // The force on a held component is the support's reaction (at a
      // clamped end: the elastic stress that holds the flag to the
      // cylinder). Spread, it would push the fluid next to the clamp with
      // the load the support carries; it belongs to the support.
      s.force         = f.total;
      s.support_force = Tensor<1, dim>();
      for (unsigned int n = 0; n < s.force.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          if (s.fixed()[n][d])
            {
              s.support_force[d] += s.force[n][d];
              s.force[n][d] = 0.;
            }
    }

    namespace
    {
      /** What the interaction terms see of the solids, and its storage. */
      template <int dim>
      struct SolidViews
      {
        std::vector<solid::SurfaceQuadrature<dim>> surfaces;
        std::vector<std::vector<Point<dim>>>       positions;
        std::vector<std::vector<Tensor<1, dim>>>   velocities;
        std::vector<physics::SolidView<dim>>       views;

        template <typename SolidDataList>
        explicit SolidViews(const SolidDataList &solids)
        {
          for (const auto &s : solids)
            {
              surfaces.push_back(s->solid->surface_quadrature());
              positions.push_back(s->solid->current_positions());
              velocities.push_back(s->solid->nodal_velocities());
            }
          for (unsigned int i = 0; i < solids.size(); ++i)
            views.push_back({solids[i]->name,
                             positions[i],
                             velocities[i],
                             surfaces[i],
                             solids[i]->solid.get()});
        }
      };
    } // namespace

    template <int dim>
    void
    FSIProblem<dim>::compute_interaction_forces()
    {
      if (interaction_terms.empty())
        return;
      TimerOutput::Scope    scope(timer, "physics: interaction terms");
      const SolidViews<dim> views(solids);
      std::vector<std::vector<Tensor<1, dim>>> forces;
      for (const auto &s : solids)
        forces.emplace_back(s->solid->n_nodes());
      for (unsigned int t = 0; t < interaction_terms.size(); ++t)
        interaction_energies[t]
          = interaction_terms[t]->add_nodal_forces(views.views,
                                                   ns->time(),
                                                   forces);
      for (unsigned int i = 0; i < solids.size(); ++i)
        solids[i]->interaction_force = std::move(forces[i]);
    }

    template <int dim>
    void
    FSIProblem<dim>::end_interaction_step()
    {
      if (interaction_terms.empty())
        return;
      const SolidViews<dim> views(solids);
      for (auto &term : interaction_terms)
        term->end_time_step(views.views, ns->time());
    }

    template <int dim>
    TrilinosWrappers::MPI::Vector
    FSIProblem<dim>::spread_forces()
    {
      TimerOutput::Scope            scope(timer, "coupling: spread (13b)");
      TrilinosWrappers::MPI::Vector total(ns->locally_owned_dofs(), comm);
      for (auto &s : solids)
        {
          s->spread.reinit(ns->locally_owned_dofs(), comm);
          s->nodes->spread(s->force, s->spread);
          total += s->spread;
        }
      return total;
    }

    template <int dim>
    void
    FSIProblem<dim>::apply_masses()
    {
      TimerOutput::Scope            scope(timer, "coupling: spread mass");
      TrilinosWrappers::MPI::Vector total(ns->locally_owned_dofs(), comm);
      for (auto &s : solids)
        {
          s->spread_mass.reinit(ns->locally_owned_dofs(), comm);
          s->nodes->spread_scalar(s->lumped_mass, s->spread_mass);
          total += s->spread_mass;
        }
      ns->set_extra_mass(total);
    }

    template <int dim>
    void
    FSIProblem<dim>::record_excess_inertia()
    {
      // for the statistics' force columns
      const auto &dudt = ns->get_time_derivative();
      for (auto &s : solids)
        for (unsigned int d = 0; d < dim; ++d)
          {
            double sum = 0;
            for (const auto i : component_dofs[d])
              sum -= s->spread_mass[i] * dudt[i];
            s->implicit_inertia[d] = Utilities::MPI::sum(sum, comm);
          }
    }

    template <int dim>
    std::vector<std::vector<Tensor<1, dim>>>
    FSIProblem<dim>::interpolate_velocities()
    {
      std::vector<std::vector<Tensor<1, dim>>> v(solids.size());
      {
        TimerOutput::Scope scope(timer, "coupling: interpolate (13e)");
        for (unsigned int i = 0; i < solids.size(); ++i)
          {
            solids[i]->nodes->interpolate(ns->get_solution(), v[i]);
            for (unsigned int n = 0; n < v[i].size(); ++n)
              for (unsigned int d = 0; d < dim; ++d)
                if (solids[i]->fixed()[n][d])
                  v[i][n][d] = 0.;
            if (solids[i]->rigid)
              project_rigid(*solids[i], v[i]);
          }
      }
      for (unsigned int i = 0; i < solids.size(); ++i)
        check_velocities(*solids[i], v[i]);
      return v;
    }

    template <int dim>
    void
    FSIProblem<dim>::average_with_predictor(
      std::vector<std::vector<Tensor<1, dim>>> &v)
    {
      // For a rotating solid the Euler update grows the area by
      // (1 + w^2 dt^2) per step; Heun's by 1 + w^4 dt^4 / 4.
      move_solids(v);
      const auto v_predicted = interpolate_velocities();
      for (unsigned int i = 0; i < solids.size(); ++i)
        for (unsigned int n = 0; n < v[i].size(); ++n)
          v[i][n] = 0.5 * (v[i][n] + v_predicted[i][n]);
    }

    template <int dim>
    void
    FSIProblem<dim>::compute_power(
      const std::vector<std::vector<Tensor<1, dim>>> &v)
    {
      // Eq. 13b is the transpose of 13e at the same positions: both agree
      // where no force lands on a wall
      TrilinosWrappers::MPI::Vector u_owned(ns->locally_owned_dofs(), comm);
      u_owned = ns->get_solution();
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          auto &s       = *solids[i];
          s.power_fluid = s.spread * u_owned;
          s.power_solid = 0;
          for (unsigned int n = 0; n < s.force.size(); ++n)
            s.power_solid += s.force[n] * v[i][n];
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::move_solids(
      const std::vector<std::vector<Tensor<1, dim>>> &v)
    {
      const double dt = fluid_params.time.dt;
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          SolidData &s = *solids[i];
          if (s.rigid)
            move_rigid(s, v[i]);
          else if (params.scheme == CouplingScheme::implicit)
            // the rule the force used: d_base + c I u
            s.solid->set_displacement(elastic_term->displacement(i, v[i]));
          else
            {
              // x^{n+1} = x^n + dt v (Eq. 13e); held components stay
              Vector<double> u = s.u_start;
              for (unsigned int n = 0; n < s.node_dofs().size(); ++n)
                for (unsigned int d = 0; d < dim; ++d)
                  if (!s.fixed()[n][d])
                    u[s.node_dofs()[n][d]] += dt * v[i][n][d];
              s.solid->set_displacement(u);
            }
          if (!s.rigid)
            s.solid->set_nodal_velocities(v[i]);
          const double jmin = s.solid->min_jacobian();
          if (!(jmin > 0))
            throw SolverFailure("an element of solid '" + s.name
                                + "' inverts (min J = " + std::to_string(jmin)
                                + ")");
        }
      try
        {
          locate_solids();
        }
      catch (const InputError &e)
        {
          throw SolverFailure(std::string("a solid left the fluid domain: ")
                              + e.what());
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::restore_solids()
    {
      for (auto &s : solids)
        {
          s->solid->set_displacement(s->u_start);
          s->solid->set_nodal_velocities(s->v);
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::locate_solids()
    {
      TimerOutput::Scope scope(timer, "coupling: locate solid nodes");
      for (auto &s : solids)
        s->nodes->reinit(ns->get_dof_handler(),
                         ns->get_zero_constraints(),
                         s->solid->current_positions(),
                         0);
    }

    template <int dim>
    void
    FSIProblem<dim>::check_velocities(
      const SolidData                   &s,
      const std::vector<Tensor<1, dim>> &v) const
    {
      for (unsigned int n = 0; n < v.size(); ++n)
        {
          const double speed = v[n].norm();
          if (!std::isfinite(speed) || speed > params.max_velocity)
            {
              std::ostringstream os;
              os << "the velocity of solid '" << s.name << "' at node " << n
                 << " (reference "
                 << point_string(s.solid->reference_positions()[n]) << ") is "
                 << speed;
              if (std::isfinite(speed))
                os << " > FSI/Maximum velocity = "
                   << std::to_string(params.max_velocity);
              os << ": the coupling has blown up";
              throw SolverFailure(os.str());
            }
        }
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
