// The driver of `Problem type = solid`: one or several solids and the
// interaction terms between them, integrated together with Newmark.

#include <ifem/base/exceptions.h>
#include <ifem/base/statistics.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/solid/solid.h>
#include <ifem/solid_problem/solid_problem.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      // Top-level subsections a solid may not be named after: its
      // subsection would merge with theirs.
      const std::set<std::string> reserved_names
        = {"Mesh", "Output", "Solid", "Interactions", "Solid problem"};

      void
      declare_solids_entry(ParameterHandler &prm)
      {
        prm.enter_subsection("Solid problem");
        prm.declare_entry("Solids",
                          "",
                          Patterns::Anything(),
                          "Comma-separated names of the solids; each NAME "
                          "has a subsection NAME with its Mesh and Solid "
                          "entries, and the top-level Output holds the "
                          "run's output. Empty: one solid (named solid) "
                          "from the top-level Mesh, Solid and Output.");
        prm.leave_subsection();
      }

      std::vector<std::string>
      names_in_list(const std::string &list)
      {
        std::vector<std::string> names;
        for (const auto &n : Utilities::split_string_list(list, ','))
          if (!n.empty())
            names.push_back(n);
        return names;
      }

      std::vector<std::string>
      solid_names_in_text(const std::string &text)
      {
        ParameterHandler peek;
        declare_solids_entry(peek);
        try
          {
            peek.parse_input_from_string(text, "", true);
          }
        catch (...)
          {
            // a syntax error is reported by the strict second pass
          }
        peek.enter_subsection("Solid problem");
        const std::string list = peek.get("Solids");
        peek.leave_subsection();
        return names_in_list(list);
      }

      std::string
      number(const double x)
      {
        std::ostringstream os;
        os << std::setprecision(10) << x;
        return os.str();
      }
    } // namespace

    template <int dim>
    void
    SolidProblem<dim>::declare_parameters(ParameterHandler  &prm,
                                          const std::string &prm_text)
    {
      declare_solids_entry(prm);
      physics::InteractionParameters::declare_parameters(prm, prm_text);
      const auto names = solid_names_in_text(prm_text);
      if (names.empty())
        {
          SolidParameters<dim>::declare_parameters(prm);
          return;
        }
      OutputParameters::declare_parameters(prm, "output-solid");
      for (const auto &name : names)
        {
          if (reserved_names.count(name))
            throw InputError("Solid problem/Solids: '" + name
                             + "' is the name of a top-level subsection; "
                               "choose another name for the solid");
          prm.enter_subsection(name);
          SolidParameters<dim>::declare_parameters(prm);
          prm.leave_subsection();
        }
    }

    template <int dim>
    SolidProblem<dim>::SolidProblem(ParameterHandler &prm)
        : prm(prm)
        , comm(MPI_COMM_WORLD)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    {
      wall_start = MPI_Wtime();
      prm.enter_subsection("Solid problem");
      names = names_in_list(prm.get("Solids"));
      prm.leave_subsection();
      for (unsigned int i = 0; i < names.size(); ++i)
        for (unsigned int j = 0; j < i; ++j)
          if (names[i] == names[j])
            throw InputError("Solid problem/Solids: '" + names[i]
                             + "' is named twice");

      coupled = !names.empty();
      if (names.empty())
        {
          solids.push_back(std::make_unique<Solid<dim>>(prm, comm));
          names  = {"solid"};
          output = solids[0]->get_parameters().output;
        }
      else
        {
          output.parse_parameters(prm);
          for (const auto &name : names)
            {
              try
                {
                  prm.enter_subsection(name);
                }
              catch (...)
                {
                  throw InputError("Solid problem/Solids: no subsection '"
                                   + name
                                   + "' was declared (a --set of Solid "
                                     "problem/Solids cannot add solids; name "
                                     "them in the file)");
                }
              SolidParameters<dim> parameters;
              try
                {
                  parameters.parse_parameters(prm);
                }
              catch (const InputError &e)
                {
                  prm.leave_subsection();
                  throw InputError(name + "/" + e.what());
                }
              prm.leave_subsection();
              for (const auto &entry : parameters.set_entries_unused_in_fsi())
                if (entry.rfind("Output/", 0) == 0)
                  throw InputError(name + "/" + entry
                                   + ": the top-level Output decides the "
                                     "output of every solid; remove the "
                                     "entry");
              // each solid's field files go into a folder of the output
              parameters.output.directory    = output.file(name);
              parameters.output.interval     = output.interval;
              parameters.output.write_fields = output.write_fields;
              try
                {
                  solids.push_back(
                    std::make_unique<Solid<dim>>(parameters, comm));
                }
              catch (const InputError &e)
                {
                  throw InputError(name + "/" + e.what());
                }
            }
        }

      physics::InteractionParameters interactions;
      interactions.parse_parameters(prm);
      terms      = interactions.create_terms<dim>(prm, names);
      term_names = interactions.terms;
      term_energies.assign(terms.size(), 0.);
      coupled = coupled || !terms.empty();
      if (!coupled)
        return;
      // The coupled run: every solid steps with the same Newmark rule.
      const auto prefix = [&](const unsigned int s) {
        return solids.size() > 1 ? names[s] + "/" : std::string();
      };
      const SolidParameters<dim> &first = solids[0]->get_parameters();
      if (first.scheme != "newmark")
        throw InputError(prefix(0)
                         + "Solid/Time integration/Scheme = " + first.scheme
                         + ": a solid problem with Interactions/Terms or Solid "
                           "problem/Solids needs newmark");
      for (unsigned int s = 1; s < solids.size(); ++s)
        {
          const SolidParameters<dim> &p       = solids[s]->get_parameters();
          const auto                  differs = [&](const std::string &entry,
                                   const std::string &a,
                                   const std::string &b) {
            if (a != b)
              throw InputError(names[s] + "/Solid/Time integration/" + entry
                               + " = " + a + " differs from " + names[0] + "'s "
                               + b + ": all solids step together");
          };
          differs("Scheme", p.scheme, first.scheme);
          differs("Time step", number(p.time_step), number(first.time_step));
          differs("End time", number(p.end_time), number(first.end_time));
          differs("Beta", number(p.beta), number(first.beta));
          differs("Gamma", number(p.gamma), number(first.gamma));
        }
      time_step = first.time_step;
      end_time  = first.end_time;
      for (const auto &s : solids)
        max_newton_iterations
          = std::max(max_newton_iterations,
                     s->get_parameters().max_newton_iterations);
    }

    template <int dim>
    SolidProblem<dim>::~SolidProblem() = default;

    template <int dim>
    unsigned int
    SolidProblem<dim>::n_solids() const
    {
      return solids.size();
    }

    template <int dim>
    Solid<dim> &
    SolidProblem<dim>::get_solid(const unsigned int i)
    {
      AssertIndexRange(i, solids.size());
      return *solids[i];
    }

    template <int dim>
    const std::string &
    SolidProblem<dim>::solid_name(const unsigned int i) const
    {
      AssertIndexRange(i, names.size());
      return names[i];
    }

    template <int dim>
    double
    SolidProblem<dim>::potential_energy() const
    {
      double e = 0;
      for (const double t : term_energies)
        e += t;
      return e;
    }

    template <int dim>
    std::vector<std::vector<Tensor<1, dim>>>
    SolidProblem<dim>::evaluate_terms(const double time)
    {
      std::vector<std::vector<Tensor<1, dim>>> forces(solids.size());
      if (terms.empty())
        return forces;
      const unsigned int                       n = solids.size();
      std::vector<std::vector<Point<dim>>>     x(n);
      std::vector<std::vector<Tensor<1, dim>>> v(n);
      std::vector<SurfaceQuadrature<dim>>      surfaces(n);
      std::vector<physics::SolidView<dim>>     views;
      for (unsigned int s = 0; s < n; ++s)
        {
          x[s]        = solids[s]->current_positions();
          v[s]        = solids[s]->nodal_velocities();
          surfaces[s] = solids[s]->surface_quadrature();
          forces[s].assign(solids[s]->n_nodes(), Tensor<1, dim>());
        }
      for (unsigned int s = 0; s < n; ++s)
        views.push_back({names[s], x[s], v[s], surfaces[s]});
      for (unsigned int t = 0; t < terms.size(); ++t)
        term_energies[t] = terms[t]->add_nodal_forces(views, time, forces);
      return forces;
    }

    template <int dim>
    void
    SolidProblem<dim>::end_term_step(const double time)
    {
      if (terms.empty())
        return;
      const unsigned int                       n = solids.size();
      std::vector<std::vector<Point<dim>>>     x(n);
      std::vector<std::vector<Tensor<1, dim>>> v(n);
      std::vector<SurfaceQuadrature<dim>>      surfaces(n);
      std::vector<physics::SolidView<dim>>     views;
      for (unsigned int s = 0; s < n; ++s)
        {
          x[s]        = solids[s]->current_positions();
          v[s]        = solids[s]->nodal_velocities();
          surfaces[s] = solids[s]->surface_quadrature();
        }
      for (unsigned int s = 0; s < n; ++s)
        views.push_back({names[s], x[s], v[s], surfaces[s]});
      for (auto &term : terms)
        term->end_time_step(views, time);
    }

    template <int dim>
    void
    SolidProblem<dim>::initialize()
    {
      for (auto &s : solids)
        s->set_initial_state();
      const auto forces = evaluate_terms(0.);
      for (unsigned int s = 0; s < solids.size(); ++s)
        solids[s]->initialize_acceleration(forces[s]);
    }

    template <int dim>
    void
    SolidProblem<dim>::do_time_step(const double dt)
    {
      const unsigned int n = solids.size();
      const double       t = solids[0]->time() + dt;
      for (auto &s : solids)
        s->begin_time_step(dt);
      std::vector<double> res0(n, -1.);
      std::vector<bool>   negligible(n, false);
      std::ostringstream  history;
      history << std::setprecision(2);
      try
        {
          for (unsigned int it = 0;; ++it)
            {
              // the terms at the iterate: a fixed point in them
              const auto forces    = evaluate_terms(t);
              bool       converged = true;
              for (unsigned int s = 0; s < n; ++s)
                {
                  const double res = solids[s]->assemble_time_step(forces[s]);
                  if (!std::isfinite(res))
                    throw SolverFailure("the residual of " + names[s]
                                        + " is not finite");
                  if (res0[s] < 0)
                    res0[s] = res;
                  const SolidParameters<dim> &p = solids[s]->get_parameters();
                  converged
                    = converged
                      && (negligible[s] || res <= p.newton_absolute_tolerance
                          || (it > 0
                              && res <= p.newton_relative_tolerance * res0[s]));
                  history << (s == 0 ? " " : "/") << res;
                }
              if (converged)
                {
                  last_newton_iterations = it;
                  break;
                }
              if (it == max_newton_iterations)
                throw SolverFailure("Newton did not converge in "
                                    + std::to_string(max_newton_iterations)
                                    + " iterations (residuals" + history.str()
                                    + ")");
              for (unsigned int s = 0; s < n; ++s)
                negligible[s] = solids[s]->newton_update() && it > 0;
            }
        }
      catch (const SolverFailure &e)
        {
          for (auto &s : solids)
            s->restore_time_step();
          throw SolverFailure("solid: time step at t = " + number(t)
                              + " failed: " + e.what()
                              + "; try a smaller Solid/Time integration/Time "
                                "step");
        }
      last_linear_iterations = 0;
      for (auto &s : solids)
        {
          last_linear_iterations += s->last_linear_iterations;
          s->end_time_step();
        }
      end_term_step(t);
    }

    template <int dim>
    void
    SolidProblem<dim>::record_statistics(const unsigned int step,
                                         const double       time)
    {
      Statistics &st  = *statistics;
      const char *xyz = "xyz";
      st.add_value("time", time);
      st.add_value("step", step);
      st.add_value("newton_iterations", last_newton_iterations);
      st.add_value("linear_iterations", last_linear_iterations);
      st.add_value("wall_time", MPI_Wtime() - wall_start);
      double kinetic = 0, strain = 0;
      for (unsigned int s = 0; s < solids.size(); ++s)
        {
          const Solid<dim>         &solid = *solids[s];
          const std::string        &N     = names[s];
          const SolidIntegrals<dim> integrals
            = solid.integrals(solid.nodal_velocities());
          const double w = solid.strain_energy();
          for (unsigned int d = 0; d < dim; ++d)
            st.add_value(N + "_" + xyz[d], integrals.centroid[d]);
          for (unsigned int d = 0; d < dim; ++d)
            st.add_value(N + "_v" + xyz[d], integrals.mean_velocity[d]);
          st.add_value(N + "_kinetic_energy", integrals.kinetic_energy);
          st.add_value(N + "_strain_energy", w);
          if (!solid.get_parameters().enclosed_volume_boundaries.empty())
            {
              const double Vc  = solid.enclosed_volume();
              const double Vc0 = solid.enclosed_volume(false);
              st.add_value(N + "_enclosed_volume", Vc);
              st.add_value(N + "_enclosed_volume_change", (Vc - Vc0) / Vc0);
            }
          for (const auto &m : solid.monitor_points())
            {
              const Tensor<1, dim> u = solid.point_displacement(m.point);
              for (unsigned int d = 0; d < dim; ++d)
                st.add_value(m.name + "_u" + xyz[d], u[d]);
            }
          kinetic += integrals.kinetic_energy;
          strain += w;
        }
      for (unsigned int t = 0; t < terms.size(); ++t)
        st.add_value(term_names[t] + "_energy", term_energies[t]);
      const double potential = potential_energy();
      st.add_value("kinetic_energy", kinetic);
      st.add_value("strain_energy", strain);
      st.add_value("potential_energy", potential);
      st.add_value("total_energy", kinetic + strain + potential);
      st.end_row();
    }

    template <int dim>
    void
    SolidProblem<dim>::write_output(const unsigned int step, const double time)
    {
      for (auto &s : solids)
        s->write_output(step, time);
    }

    template <int dim>
    void
    SolidProblem<dim>::run()
    {
      if (!coupled)
        solids[0]->run();
      else
        run_dynamics();
    }

    template <int dim>
    void
    SolidProblem<dim>::run_dynamics()
    {
      output.create_directory();
      write_parameters(prm, output.file("parameters.prm"));
      statistics
        = std::make_unique<Statistics>(comm, output.file("statistics.csv"));
      pcout << "solid problem: " << solids.size() << " solid(s), "
            << terms.size()
            << " interaction term(s), Newmark dt = " << time_step
            << " to t = " << end_time << std::endl;
      initialize();
      last_newton_iterations = last_linear_iterations = 0;
      record_statistics(0, 0.);
      if (output.write_fields)
        write_output(0, 0.);
      const unsigned int n_steps
        = static_cast<unsigned int>(std::ceil(end_time / time_step - 1e-8));
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          const double t = solids[0]->time();
          try
            {
              do_time_step(std::min(time_step, end_time - t));
            }
          catch (const SolverFailure &)
            {
              if (output.write_fields)
                write_output(step - 1, t);
              throw;
            }
          const double now = solids[0]->time();
          record_statistics(step, now);
          pcout << "  step " << step << ": t = " << now << ", "
                << last_newton_iterations << " Newton, "
                << last_linear_iterations
                << " linear iterations, E = " << std::setprecision(10)
                << statistics->last_value("total_energy")
                << std::setprecision(6) << std::endl;
          if (output.write_fields
              && ((output.interval > 0 && step % output.interval == 0)
                  || (output.interval == 0 && step == n_steps)))
            write_output(step, now);
        }
      pcout << "solid problem: done in " << MPI_Wtime() - wall_start << " s"
            << std::endl;
    }

    template class SolidProblem<2>;
    template class SolidProblem<3>;

    IFEM_REGISTER_PROBLEM_WITH_TEXT("solid",
                                    "total-Lagrangian hyperelastic solids "
                                    "(statics, Newmark dynamics) and the "
                                    "interaction terms between them",
                                    SolidProblem)
  } // namespace solid
} // namespace ifem
