// The coupling schemes of the IFEM step, one function each (Section 2.2 of
// the paper, Eq. 13a-e): solid forces, spreading, fluid solve,
// interpolation. do_time_step() (fsi_problem.cc) calls the one that
// `FSI/Coupling scheme` names and then moves the solids.

#include <ifem/base/exceptions.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/implicit_elasticity.h>

#include <deal.II/base/timer.h>

#include <algorithm>
#include <string>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      template <typename Result>
      void
      add_iterations(Result &result, const fluid::SolveInfo &info)
      {
        result.newton_iterations += info.newton_iterations;
        result.linear_iterations += info.linear_iterations;
      }
    } // namespace

    template <int dim>
    typename FSIProblem<dim>::StepResult
    FSIProblem<dim>::explicit_step()
    {
      StepResult result;
      compute_interaction_forces();
      for (auto &s : solids) // Eq. 13a at x^n with a^n and grad v^n
        compute_fsi_force(*s, lagged_acceleration(*s));
      ns->set_external_force(spread_forces()); // Eq. 13b
      set_rigid_constraint();
      {
        TimerOutput::Scope scope(timer, "fluid: solve (13c-d)");
        add_iterations(result, ns->advance());
      }
      result.velocities = interpolate_velocities(); // Eq. 13e, at x^n
      compute_power(result.velocities);
      if (params.heun_update)
        average_with_predictor(result.velocities);
      return result;
    }

    template <int dim>
    typename FSIProblem<dim>::StepResult
    FSIProblem<dim>::semi_implicit_step()
    {
      StepResult result;
      // Eq. 13a without the excess inertia, which the fluid's mass term
      // carries through the spread excess mass
      compute_interaction_forces();
      for (auto &s : solids)
        compute_fsi_force(*s, excess_acceleration(*s));
      ns->set_external_force(spread_forces()); // Eq. 13b
      apply_masses();
      set_rigid_constraint();
      {
        TimerOutput::Scope scope(timer, "fluid: solve (13c-d)");
        add_iterations(result, ns->advance());
      }
      record_excess_inertia();
      result.velocities = interpolate_velocities(); // Eq. 13e, at x^n
      compute_power(result.velocities);
      if (params.heun_update)
        average_with_predictor(result.velocities);
      return result;
    }

    template <int dim>
    double
    FSIProblem<dim>::volume_stiffness(const unsigned int i) const
    {
      double k = 0;
      for (const auto &term : interaction_terms)
        k += term->enclosed_volume_stiffness(i);
      return k;
    }

    template <int dim>
    typename FSIProblem<dim>::StepResult
    FSIProblem<dim>::implicit_step()
    {
      StepResult result;
      // Eq. 13a as for semi-implicit, with the elastic force at d^n taken
      // out: the fluid's Newton solve adds it at d^{n+1}(u)
      compute_interaction_forces();
      for (auto &s : solids)
        {
          compute_fsi_force(*s, excess_acceleration(*s));
          s->solid->elastic_nodal_force(s->solid->displacement(),
                                        s->elastic_force_n);
          for (unsigned int n = 0; n < s->force.size(); ++n)
            for (unsigned int d = 0; d < dim; ++d)
              if (!s->fixed()[n][d])
                s->force[n][d] += s->elastic_force_n[n][d];
        }
      ns->set_external_force(spread_forces()); // Eq. 13b
      {
        // d^{n+1} = d_base + c I u^{n+1}: (a0 d^{n+1} + a1 d^n +
        // a2 d^{n-1}) / dt = v^{n+1}, the fluid's BDF rule
        TimerOutput::Scope scope(timer, "coupling: implicit blocks");
        const double       dt = fluid_params.time.dt;
        const auto         a
          = fluid_params.time.bdf_coefficients(ns->step_number() + 1);
        if (!elastic_term)
          elastic_term = std::make_shared<ImplicitElasticity<dim>>();
        elastic_term->clear();
        for (unsigned int i = 0; i < solids.size(); ++i)
          {
            const auto           &s    = solids[i];
            const Vector<double> &d_n  = s->solid->displacement();
            Vector<double>        base = d_n;
            for (unsigned int n = 0; n < s->node_dofs().size(); ++n)
              for (unsigned int c = 0; c < dim; ++c)
                if (!s->fixed()[n][c])
                  {
                    const auto g = s->node_dofs()[n][c];
                    base[g]      = -(a[1] * d_n[g] + a[2] * s->u_old[g]) / a[0];
                  }
            elastic_term->add_solid(*s->solid,
                                    *s->nodes,
                                    s->fixed(),
                                    base,
                                    dt / a[0],
                                    volume_stiffness(i));
          }
        ns->set_coupling_term(elastic_term);
      }
      apply_masses();
      {
        TimerOutput::Scope scope(timer, "fluid: solve (13c-d)");
        add_iterations(result, ns->advance());
      }
      record_excess_inertia();
      result.velocities = interpolate_velocities(); // Eq. 13e, at x^n

      // The force the fluid's Newton converged on: the explicit parts plus
      // -f_int(d^{n+1}); the support's share likewise.
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          auto                       &s = *solids[i];
          std::vector<Tensor<1, dim>> f;
          const double                jmin = s.solid->elastic_nodal_force(
            elastic_term->displacement(i, result.velocities[i]),
            f);
          if (!(jmin > 0))
            throw SolverFailure("an element of solid '" + s.name
                                + "' inverts (min J = " + std::to_string(jmin)
                                + ")");
          for (unsigned int n = 0; n < f.size(); ++n)
            for (unsigned int d = 0; d < dim; ++d)
              if (s.fixed()[n][d])
                s.support_force[d] += s.elastic_force_n[n][d] - f[n][d];
              else
                s.force[n][d] -= f[n][d];
          if (const double k = volume_stiffness(i); k > 0)
            {
              // the volume penalty's force at d^{n+1}, as the solve took it
              const auto d1
                = elastic_term->displacement(i, result.velocities[i]);
              const double V0 = s.solid->enclosed_volume(false);
              const double p  = -k * (s.solid->enclosed_volume(d1) - V0) / V0;
              const auto   g  = s.solid->enclosed_volume_gradient(d1);
              for (unsigned int n = 0; n < g.size(); ++n)
                for (unsigned int d = 0; d < dim; ++d)
                  if (!s.fixed()[n][d])
                    s.force[n][d] += p * g[n][d];
            }
        }
      ns->set_coupling_term(nullptr);
      spread_forces(); // at x^n: what the fluid saw
      compute_power(result.velocities);
      return result;
    }

    template <int dim>
    typename FSIProblem<dim>::StepResult
    FSIProblem<dim>::subiterated_step()
    {
      // A fixed point on the solid velocity v^{n+1}: positions
      // x^n + dt v_k, the force there with a = (v_k - v^n) / dt, the fluid
      // step, interpolation; Aitken's relaxation of v_k.
      const double                             dt = fluid_params.time.dt;
      StepResult                               result;
      std::vector<std::vector<Tensor<1, dim>>> v_k(solids.size());
      for (unsigned int i = 0; i < solids.size(); ++i)
        v_k[i] = solids[i]->v;
      std::vector<double> r_old;
      double              omega = params.initial_relaxation;
      for (unsigned int k = 0; k < params.max_subiterations; ++k)
        {
          result.coupling_iterations = k + 1;
          move_solids(v_k);
          compute_interaction_forces();
          for (unsigned int i = 0; i < solids.size(); ++i)
            {
              auto                       &s = *solids[i];
              std::vector<Tensor<1, dim>> acc(s.v.size());
              for (unsigned int n = 0; n < acc.size(); ++n)
                acc[n] = (v_k[i][n] - s.v[n]) / dt;
              compute_fsi_force(s, acc); // Eq. 13a at x^n + dt v_k
            }
          ns->set_external_force(spread_forces()); // Eq. 13b
          {
            TimerOutput::Scope scope(timer, "fluid: solve (13c-d)");
            add_iterations(result, k == 0 ? ns->advance() : ns->resolve());
          }
          result.velocities = interpolate_velocities(); // Eq. 13e

          std::vector<double> r;
          double              r_max = 0, v_max = 0;
          for (unsigned int i = 0; i < solids.size(); ++i)
            for (unsigned int n = 0; n < result.velocities[i].size(); ++n)
              {
                const Tensor<1, dim> d = result.velocities[i][n] - v_k[i][n];
                r_max                  = std::max(r_max, d.norm());
                v_max = std::max(v_max, result.velocities[i][n].norm());
                for (unsigned int c = 0; c < dim; ++c)
                  r.push_back(d[c]);
              }
          if (r_max <= params.subiteration_tolerance * v_max
                         + params.subiteration_absolute_tolerance)
            {
              compute_power(result.velocities);
              return result;
            }
          if (k > 0)
            {
              double num = 0, den = 0;
              for (unsigned int j = 0; j < r.size(); ++j)
                {
                  num += r_old[j] * (r[j] - r_old[j]);
                  den += (r[j] - r_old[j]) * (r[j] - r_old[j]);
                }
              if (den > 0)
                omega = -omega * num / den;
            }
          unsigned int j = 0;
          for (unsigned int i = 0; i < solids.size(); ++i)
            for (unsigned int n = 0; n < v_k[i].size(); ++n)
              for (unsigned int c = 0; c < dim; ++c)
                v_k[i][n][c] += omega * r[j++];
          r_old = r;
        }
      throw SolverFailure("the coupling sub-iterations did not converge in "
                          + std::to_string(params.max_subiterations)
                          + " iterations");
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
