// FSIProblem's statistics.csv row and progress line, and the momentum of
// the IFEM continuum.

#include <ifem/base/statistics.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/monitors.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/fe/fe_values.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      /**
       * Taylor's deformation D = (L - B) / (L + B) and the inclination (in
       * degrees from the x axis toward y, in (-90, 90]) of the long axis of
       * the ellipse with the same second moment in the x-y plane as the
       * body: the points @p x with weights @p w about @p centre. L / B is
       * the square root of the ratio of the moment's eigenvalues.
       */
      template <int dim>
      std::pair<double, double>
      taylor_deformation(const std::vector<Point<dim>> &x,
                         const std::vector<double>     &w,
                         const Tensor<1, dim>          &centre)
      {
        double Ixx = 0, Iyy = 0, Ixy = 0;
        for (unsigned int q = 0; q < x.size(); ++q)
          {
            const double dx = x[q][0] - centre[0], dy = x[q][1] - centre[1];
            Ixx += w[q] * dx * dx;
            Iyy += w[q] * dy * dy;
            Ixy += w[q] * dx * dy;
          }
        const double mean = (Ixx + Iyy) / 2;
        const double dev  = std::hypot((Ixx - Iyy) / 2, Ixy);
        const double L    = std::sqrt(mean + dev);
        const double B    = std::sqrt(std::max(mean - dev, 0.));
        const double angle
          = 0.5 * std::atan2(2 * Ixy, Ixx - Iyy) * 180. / numbers::PI;
        return {(L - B) / (L + B), angle};
      }
    } // namespace

    template <int dim>
    Tensor<1, dim>
    FSIProblem<dim>::fluid_momentum() const
    {
      const auto                 &dh = ns->get_dof_handler();
      const QGauss<dim>           quad(3);
      FEValues<dim>               fv(ns->get_mapping(),
                       dh.get_fe(),
                       quad,
                       update_values | update_JxW_values);
      std::vector<Tensor<1, dim>> u(quad.size());
      Tensor<1, dim>              m;
      for (const auto &cell : dh.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)]
              .get_function_values(ns->get_solution(), u);
            for (unsigned int q = 0; q < quad.size(); ++q)
              m += u[q] * fv.JxW(q);
          }
      return Utilities::MPI::sum(m, comm) * ns->density();
    }

    template <int dim>
    Tensor<1, dim>
    FSIProblem<dim>::solid_excess_momentum(const unsigned int i) const
    {
      const SolidData &s = *solids[i];
      // every rank holds the whole solid: no communication needed
      const Tensor<1, dim> m = s.solid->velocity_integral(s.v);
      return (s.solid->density() - ns->density()) * m;
    }

    template <int dim>
    Tensor<1, dim>
    FSIProblem<dim>::total_momentum() const
    {
      Tensor<1, dim> m = fluid_momentum();
      for (unsigned int i = 0; i < solids.size(); ++i)
        m += solid_excess_momentum(i);
      return m;
    }

    template <int dim>
    Tensor<1, dim>
    FSIProblem<dim>::record_solid_statistics(SolidData &s)
    {
      Statistics                      &st        = *statistics;
      const char                      *xyz       = "xyz";
      const solid::SolidIntegrals<dim> integrals = s.solid->integrals(s.v);
      const double                     V0        = integrals.reference_volume;
      const double                     V         = integrals.volume;
      const Tensor<1, dim>            &centre    = integrals.centroid;
      const Tensor<1, dim>            &mean_v    = integrals.mean_velocity;
      const double                     kinetic   = integrals.kinetic_energy;
      const std::string               &N         = s.name;
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(N + "_" + xyz[d], centre[d]);
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(N + "_v" + xyz[d], mean_v[d]);
      st.add_value(N + "_volume", V);
      st.add_value(N + "_volume_change", (V - s.volume_0) / s.volume_0);
      if (!s.solid->get_parameters().enclosed_volume_boundaries.empty())
        {
          const double Vc  = s.solid->enclosed_volume();
          const double Vc0 = s.solid->enclosed_volume(false);
          st.add_value(N + "_enclosed_volume", Vc);
          st.add_value(N + "_enclosed_volume_change", (Vc - Vc0) / Vc0);
        }
      // the mass moment (reference measure), as the centroid's
      const auto [D, angle]
        = taylor_deformation(s.solid->quadrature_positions(),
                             s.solid->quadrature_weights(),
                             centre);
      st.add_value(N + "_taylor_deformation", D);
      st.add_value(N + "_inclination", angle);

      Tensor<1, dim> F_fluid, f_solid;
      for (unsigned int d = 0; d < dim; ++d)
        {
          double sum = 0;
          for (const auto i : component_dofs[d])
            sum += s.spread[i];
          F_fluid[d] = Utilities::MPI::sum(sum, comm);
        }
      for (const auto &f : s.force)
        f_solid += f;
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(N + "_force_" + xyz[d], F_fluid[d]);
      st.add_value(N + "_force_balance", (F_fluid - f_solid).norm());
      // The force of the (real) fluid on the solid. The fictitious fluid
      // inside the solid obeys rho_f dv/dt = div sigma_f + f_FSI, so the
      // fluid outside pushes on the solid with
      //   rho_f d/dt int v dOmega - (the solid's force on the fluid),
      // where the latter is the spread force on the free fluid DoFs.
      // The spread force on Dirichlet DoFs is a force of the solid on
      // the wall directly, not through the fluid; the force on held
      // components is the support's (not spread at all).
      const Tensor<1, dim> v_int = mean_v * V0;
      if (ns->step_number() == 0)
        s.velocity_integral = v_int;
      const double dt = ns->step_number() > 0 ? fluid_params.time.dt : 1.;
      // semi-implicit: the solid's force on the fluid includes the
      // inertia the extra mass put into the fluid's mass term
      const Tensor<1, dim> fluid_on_solid
        = ns->density() / dt * (v_int - s.velocity_integral) - F_fluid
          - (params.spreads_mass() && ns->step_number() > 0 ? s.implicit_inertia
                                                            : Tensor<1, dim>());
      s.velocity_integral = v_int;
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(N + "_fluid_force_" + xyz[d], fluid_on_solid[d]);
      if (s.solid->has_clamped_components())
        for (unsigned int d = 0; d < dim; ++d)
          st.add_value(N + "_support_force_" + xyz[d], s.support_force[d]);
      st.add_value(N + "_power", s.power_solid);
      st.add_value(N + "_power_mismatch",
                   std::abs(s.power_fluid - s.power_solid));
      st.add_value(N + "_kinetic_energy", kinetic);
      st.add_value(N + "_strain_energy", s.solid->strain_energy());
      if (s.rigid)
        record_rigid_statistics(s);
      for (const auto &m : s.solid->monitor_points())
        {
          const Tensor<1, dim> u = s.solid->point_displacement(m.point);
          for (unsigned int d = 0; d < dim; ++d)
            st.add_value(m.name + "_u" + xyz[d], u[d]);
        }
      return fluid_on_solid;
    }

    template <int dim>
    void
    FSIProblem<dim>::record_statistics(const StepResult &result,
                                       const double      wall)
    {
      TimerOutput::Scope scope(timer, "statistics and monitors");
      Statistics        &st = *statistics;
      st.add_value("time", ns->time());
      st.add_value("step", ns->step_number());
      st.add_value("newton_iterations", result.newton_iterations);
      st.add_value("linear_iterations", result.linear_iterations);
      st.add_value("coupling_iterations", result.coupling_iterations);
      st.add_value("wall_time", wall);
      monitors->evaluate(ns->get_mapping(),
                         ns->get_dof_handler(),
                         ns->get_solution(),
                         ns->step_number() > 0 ? &time_derivative : nullptr,
                         ns->density(),
                         ns->viscosity(),
                         st);
      const char *xyz      = "xyz";
      const auto  momentum = total_momentum();
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(std::string("momentum_") + xyz[d], momentum[d]);
      std::vector<Tensor<1, dim>> fluid_force(solids.size());

      for (unsigned int i = 0; i < solids.size(); ++i)
        if (solids[i]->group < 0
            || copy_groups[solids[i]->group].per_cell_statistics)
          fluid_force[i] = record_solid_statistics(*solids[i]);
      for (const auto &group : copy_groups)
        record_group_statistics(group);
      if (!force_solids.empty())
        {
          // drag and lift of the body made of the force boundaries and the
          // Force solids: the monitors' wall force plus the fluid's force on
          // those solids (replacing the monitors' columns)
          Tensor<1, dim> F
            = monitors->compute_force(ns->get_mapping(),
                                      ns->get_dof_handler(),
                                      ns->get_solution(),
                                      ns->step_number() > 0 ? &time_derivative
                                                            : nullptr,
                                      ns->density(),
                                      ns->viscosity());
          for (const unsigned int i : force_solids)
            F += fluid_force[i];
          const char *names[3]             = {"drag", "lift", "lift_z"};
          const char *coefficient_names[3] = {"cD", "cL", "cL_z"};
          for (unsigned int d = 0; d < dim; ++d)
            {
              st.add_value(names[d], F[d]);
              st.add_value(coefficient_names[d], coefficient_scale * F[d]);
            }
        }
      for (unsigned int t = 0; t < interaction_terms.size(); ++t)
        if (interaction_terms[t]->has_energy())
          st.add_value(interaction_params.labels[t] + "_energy",
                       interaction_energies[t]);
      st.end_row();
      check_near_contacts();

      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::cout << "step " << std::setw(5) << ns->step_number()
                    << "  t = " << std::setw(9) << std::setprecision(5)
                    << ns->time() << "  Newton " << std::setw(2)
                    << result.newton_iterations << "  GMRES " << std::setw(4)
                    << result.linear_iterations;
          if (params.scheme == CouplingScheme::subiterated)
            std::cout << "  coupling " << std::setw(2)
                      << result.coupling_iterations;
          for (const auto &s : solids)
            if (s->group < 0)
              std::cout << "  " << s->name << " (" << std::setprecision(5)
                        << st.last_value(s->name + "_x") << ", "
                        << st.last_value(s->name + "_y") << ") dV/V "
                        << std::setprecision(2) << std::scientific
                        << st.last_value(s->name + "_volume_change")
                        << std::defaultfloat;
          for (const auto &g : copy_groups)
            std::cout << "  " << g.name << " x" << g.size << " ("
                      << std::setprecision(5) << st.last_value(g.name + "_x")
                      << ", " << st.last_value(g.name + "_y") << ") max dV/V "
                      << std::setprecision(2) << std::scientific
                      << st.last_value(g.name + "_max_volume_change")
                      << std::defaultfloat << " clusters "
                      << std::lround(st.last_value(g.name + "_clusters"));
          std::cout << "  wall " << std::setprecision(3) << wall << " s"
                    << std::endl;
        }
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
