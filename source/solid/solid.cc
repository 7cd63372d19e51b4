#include <ifem/base/exceptions.h>
#include <ifem/base/field_series.h>
#include <ifem/base/functions.h>
#include <ifem/base/statistics.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "solid_internal.h"

namespace ifem
{
  namespace solid
  {
    namespace
    {
      template <int dim>
      SolidParameters<dim>
      parsed_parameters(ParameterHandler &prm)
      {
        SolidParameters<dim> parameters;
        parameters.parse_parameters(prm);
        return parameters;
      }
    } // namespace

    template <int dim>
    void
    Solid<dim>::declare_parameters(ParameterHandler &prm)
    {
      SolidParameters<dim>::declare_parameters(prm);
    }

    template <int dim>
    std::vector<typename Solid<dim>::BoundaryFunction>
    Solid<dim>::make_boundary_functions(
      const std::vector<typename SolidParameters<dim>::BoundaryItem> &items,
      const unsigned int                                              n_comp,
      const std::string                                              &entry)
    {
      std::vector<BoundaryFunction> list;
      for (const auto &item : items)
        list.push_back({item.id,
                        make_function<dim>(item.expressions, n_comp, entry),
                        item.mask});
      return list;
    }

    template <int dim>
    Solid<dim>::Solid(const SolidParameters<dim> &params, const MPI_Comm comm)
        : comm(comm)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
        , parameters(params)
        , triangulation(comm,
                        Triangulation<dim>::none,
                        false,
                        parallel::shared::Triangulation<dim>::partition_zorder)
        , fe(FE_Q<dim>(params.degree), dim)
        , quadrature_formula(params.degree + 1)
        , face_quadrature_formula(params.degree + 1)
        , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
    {
      wall_start = MPI_Wtime();
      material   = create_material<dim>(parameters.material);
      gravity    = make_function<dim>(parameters.gravity, dim, "Solid/Gravity");
      initial_displacement = make_function<dim>(parameters.initial_displacement,
                                                dim,
                                                "Solid/Initial displacement");
      initial_velocity     = make_function<dim>(parameters.initial_velocity,
                                            dim,
                                            "Solid/Initial velocity");
      dirichlet            = make_boundary_functions(parameters.dirichlet,
                                          dim,
                                          "Solid/Dirichlet boundaries");
      traction             = make_boundary_functions(parameters.traction,
                                         dim,
                                         "Solid/Traction boundaries");
      pressure             = make_boundary_functions(parameters.pressure,
                                         1,
                                         "Solid/Pressure boundaries");

      newmark_beta  = parameters.beta;
      newmark_gamma = parameters.gamma;
      if (parameters.scheme == "generalized-alpha")
        {
          const double r = parameters.spectral_radius;
          alpha_m        = (2. * r - 1.) / (r + 1.);
          alpha_f        = r / (r + 1.);
          newmark_gamma  = 0.5 - alpha_m + alpha_f;
          newmark_beta
            = 0.25 * (1. - alpha_m + alpha_f) * (1. - alpha_m + alpha_f);
        }

      create_mesh(triangulation, parameters.mesh);
      if (!parameters.mesh_transformation.empty())
        {
          const auto map = make_function<dim>(parameters.mesh_transformation,
                                              dim,
                                              "Solid/Mesh transformation");
          GridTools::transform(
            [&map](const Point<dim> &p) {
              Point<dim> q;
              for (unsigned int d = 0; d < dim; ++d)
                q[d] = map->value(p, d);
              return q;
            },
            triangulation);
        }
      for (const auto &placement : parameters.placement)
        placement.apply(triangulation);
      setup_system();
      find_clamped_components();
      check_monitor_points();
      check_enclosed_volume_boundaries();
      reference_enclosed_volume = enclosed_volume(Vector<double>(u.size()));
    }

    template <int dim>
    Solid<dim>::Solid(ParameterHandler &prm, const MPI_Comm comm)
        : Solid(parsed_parameters<dim>(prm), comm)
    {
      this->prm = &prm;
    }

    template <int dim>
    Solid<dim>::~Solid() = default;

    template <int dim>
    void
    Solid<dim>::check_monitor_points() const
    {
      for (const auto &m : parameters.monitor_points)
        {
          // deal.II throws, or returns an invalid iterator, for a point
          // outside the mesh
          bool found = false;
          try
            {
              const auto cp = GridTools::find_active_cell_around_point(
                StaticMappingQ1<dim>::mapping,
                dof_handler,
                m.point);
              found
                = cp.first.state() == IteratorState::valid
                  && GeometryInfo<dim>::is_inside_unit_cell(cp.second, 1e-8);
            }
          catch (...)
            {}
          if (!found)
            throw InputError("Solid/Monitor points: '" + m.name + "' at "
                             + point_string(m.point)
                             + " is outside the solid mesh");
        }
    }

    template <int dim>
    void
    Solid<dim>::setup_system()
    {
      dof_handler.reinit(triangulation);
      dof_handler.distribute_dofs(fe);
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dof_handler,
                                              locally_relevant_dofs);

      hanging_node_constraints.clear();
      DoFTools::make_hanging_node_constraints(dof_handler,
                                              hanging_node_constraints);
      hanging_node_constraints.close();

      newton_constraints.clear();
      DoFTools::make_hanging_node_constraints(dof_handler, newton_constraints);
      for (const auto &d : dirichlet)
        VectorTools::interpolate_boundary_values(dof_handler,
                                                 d.id,
                                                 Functions::ZeroFunction<dim>(
                                                   dim),
                                                 newton_constraints,
                                                 d.mask);
      newton_constraints.close();

      DynamicSparsityPattern dsp(locally_relevant_dofs);
      DoFTools::make_sparsity_pattern(dof_handler,
                                      dsp,
                                      newton_constraints,
                                      false);
      SparsityTools::distribute_sparsity_pattern(dsp,
                                                 locally_owned_dofs,
                                                 comm,
                                                 locally_relevant_dofs);
      system_matrix.reinit(locally_owned_dofs, locally_owned_dofs, dsp, comm);
      system_rhs.reinit(locally_owned_dofs, comm);

      const unsigned int n = dof_handler.n_dofs();
      for (auto *vec : {&u, &v, &a, &u_old, &v_old, &a_old, &v_fsi_previous})
        vec->reinit(n);

      const ComponentMask all(dim, true);
      DoFTools::extract_constant_modes(dof_handler, all, constant_modes);
      setup_nodes();

      pcout << "solid: " << triangulation.n_active_cells() << " cells, "
            << dof_handler.n_dofs() << " DoFs (Q" << parameters.degree << ", "
            << material->name() << ", " << dim << "d)" << std::endl;
    }

    template <int dim>
    void
    Solid<dim>::setup_nodes()
    {
      // The nodes: support points, with the DoF of each component. Every
      // rank knows every cell (parallel::shared, no artificial cells).
      const unsigned int      n = dof_handler.n_dofs();
      std::vector<int>        node_of_dof(n, -1);
      std::vector<Point<dim>> point_of_dof(n);
      std::vector<std::array<types::global_dof_index, dim>> dofs_of_x(n);
      FEValues<dim>                                         fe_values(fe,
                              Quadrature<dim>(fe.get_unit_support_points()),
                              update_quadrature_points);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(cell_dofs);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            if (fe.system_to_component_index(i).first == 0)
              {
                const unsigned int base
                  = fe.system_to_component_index(i).second;
                const auto g    = cell_dofs[i];
                point_of_dof[g] = fe_values.quadrature_point(i);
                for (unsigned int j = 0; j < fe.n_dofs_per_cell(); ++j)
                  if (fe.system_to_component_index(j).second == base)
                    dofs_of_x[g][fe.system_to_component_index(j).first]
                      = cell_dofs[j];
                node_of_dof[g] = 1;
              }
        }
      node_points.clear();
      node_dofs.clear();
      for (unsigned int g = 0; g < n; ++g)
        if (node_of_dof[g] == 1)
          {
            node_points.push_back(point_of_dof[g]);
            node_dofs.push_back(dofs_of_x[g]);
          }
    }

    template <int dim>
    void
    Solid<dim>::solve_static()
    {
      Timer        timer;
      double       lambda = 0., dlambda = 1. / parameters.load_steps;
      unsigned int halvings = 0, step = 0;
      while (lambda < 1. - 1e-12)
        {
          const double target = std::min(1., lambda + dlambda);
          u_old               = u;
          apply_dirichlet(target, 1.);
          std::string why;
          if (newton(target, 1., false, 0., why))
            {
              lambda = target;
              ++step;
              pcout << "  load step " << step << ": load factor " << lambda
                    << ", " << last_newton_iterations << " Newton, "
                    << last_linear_iterations << " linear iterations"
                    << std::endl;
              if (statistics)
                {
                  record_statistics(step, lambda);
                  if (parameters.output.write_fields
                      && ((parameters.output.interval > 0
                           && step % parameters.output.interval == 0)
                          || lambda >= 1. - 1e-12))
                    write_output(step, lambda);
                }
              continue;
            }
          u = u_old;
          if (halvings >= parameters.max_step_halvings)
            {
              if (statistics && parameters.output.write_fields)
                write_output(step, lambda);
              throw SolverFailure(
                "solid: load step " + std::to_string(step + 1)
                + " (load factor " + std::to_string(lambda) + " -> "
                + std::to_string(target) + ") failed after "
                + std::to_string(halvings) + " step halvings: " + why
                + ". The last converged state (load factor "
                + std::to_string(lambda)
                + ") is written; try more Solid/Time integration/Load steps");
            }
          ++halvings;
          dlambda *= 0.5;
          pcout << "  load step " << step + 1 << " failed (" << why
                << "); halving the load increment to " << dlambda << std::endl;
        }
    }

    template <int dim>
    void
    Solid<dim>::initialize_dynamics()
    {
      set_initial_state();
      initialize_acceleration();
    }

    template <int dim>
    void
    Solid<dim>::set_initial_state()
    {
      current_time = 0;
      // interpolate() fills the DoFs of locally owned cells only: do it on
      // the distributed vector and gather.
      TrilinosWrappers::MPI::Vector tmp(locally_owned_dofs, comm);
      VectorTools::interpolate(dof_handler, *initial_displacement, tmp);
      u = Vector<double>(tmp);
      VectorTools::interpolate(dof_handler, *initial_velocity, tmp);
      v = Vector<double>(tmp);
      apply_dirichlet(1., 0.);
      hanging_node_constraints.distribute(v);
      for (const auto &line : newton_constraints.get_lines())
        if (line.entries.empty())
          v[line.index] = 0; // fixed Dirichlet DoFs do not move
    }

    template <int dim>
    void
    Solid<dim>::initialize_acceleration(
      const std::vector<Tensor<1, dim>> &extra_forces)
    {
      const Vector<double> f = extra_forces.empty()
                                 ? Vector<double>()
                                 : nodal_to_dof_vector(extra_forces);
      // M a0 = f_ext - f_int(u0)
      try
        {
          assemble(true,
                   1.,
                   0.,
                   1.,
                   nullptr,
                   false,
                   extra_forces.empty() ? nullptr : &f);
        }
      catch (const internal::InvertedElement &e)
        {
          throw InputError("Solid/Initial displacement inverts an element: "
                           + e.where);
        }
      solve_linear(a);
    }

    template <int dim>
    void
    Solid<dim>::do_time_step(const double dt_step)
    {
      begin_time_step(dt_step);
      std::string why;
      if (!newton(1., step_time, true, dt_step, why))
        {
          restore_time_step();
          throw SolverFailure("solid: time step at t = "
                              + std::to_string(step_time) + " failed: " + why
                              + "; try a smaller Solid/Time integration/Time "
                                "step");
        }
      end_time_step();
    }

    template <int dim>
    void
    Solid<dim>::newmark_kinematics()
    {
      const double c_mass = 1. / (newmark_beta * step_dt * step_dt);
      for (unsigned int i = 0; i < u.size(); ++i)
        {
          a[i] = c_mass * (u[i] - u_old[i] - step_dt * v_old[i])
                 - (1. / (2. * newmark_beta) - 1.) * a_old[i];
          v[i] = v_old[i]
                 + step_dt
                     * ((1. - newmark_gamma) * a_old[i] + newmark_gamma * a[i]);
        }
    }

    template <int dim>
    void
    Solid<dim>::begin_time_step(const double dt_step)
    {
      u_old                  = u;
      v_old                  = v;
      a_old                  = a;
      step_dt                = dt_step;
      step_time              = current_time + dt_step;
      last_newton_iterations = last_linear_iterations = 0;
      // predictor: constant velocity, Dirichlet values at t^{n+1}
      u.add(dt_step, v_old);
      apply_dirichlet(1., step_time);
      newmark_kinematics();
    }

    template <int dim>
    double
    Solid<dim>::assemble_time_step(
      const std::vector<Tensor<1, dim>> &extra_forces)
    {
      AssertThrow(alpha_m == 0. && alpha_f == 0.,
                  ExcMessage("Solid::assemble_time_step needs Solid/Time "
                             "integration/Scheme = newmark"));
      const Vector<double> f = extra_forces.empty()
                                 ? Vector<double>()
                                 : nodal_to_dof_vector(extra_forces);
      try
        {
          return assemble(true,
                          1.,
                          step_time,
                          1. / (newmark_beta * step_dt * step_dt),
                          &a,
                          true,
                          extra_forces.empty() ? nullptr : &f);
        }
      catch (const internal::InvertedElement &e)
        {
          throw SolverFailure("inverted element in " + e.where);
        }
    }

    template <int dim>
    bool
    Solid<dim>::newton_update()
    {
      Vector<double> du(u.size());
      last_linear_iterations += solve_linear(du);
      u += du;
      newmark_kinematics();
      return du.l2_norm() <= parameters.newton_relative_tolerance * u.l2_norm();
    }

    template <int dim>
    void
    Solid<dim>::end_time_step()
    {
      newmark_kinematics();
      current_time = step_time;
    }

    template <int dim>
    void
    Solid<dim>::restore_time_step()
    {
      u = u_old;
      v = v_old;
      a = a_old;
    }

    template <int dim>
    double
    Solid<dim>::time() const
    {
      return current_time;
    }

    template <int dim>
    void
    Solid<dim>::record_statistics(const unsigned int step, const double time)
    {
      statistics->add_value("time", time);
      statistics->add_value("step", step);
      statistics->add_value("newton_iterations", last_newton_iterations);
      statistics->add_value("linear_iterations", last_linear_iterations);
      statistics->add_value("wall_time", MPI_Wtime() - wall_start);
      const char *names[3] = {"_ux", "_uy", "_uz"};
      for (const auto &m : parameters.monitor_points)
        {
          const Tensor<1, dim> d = point_displacement(m.point);
          for (unsigned int c = 0; c < dim; ++c)
            statistics->add_value(m.name + names[c], d[c]);
        }
      if (!parameters.enclosed_volume_boundaries.empty())
        {
          const double V = enclosed_volume(), V0 = enclosed_volume(false);
          statistics->add_value("enclosed_volume", V);
          statistics->add_value("enclosed_volume_change", (V - V0) / V0);
        }
      if (parameters.scheme != "static")
        {
          const double k = kinetic_energy(), w = strain_energy();
          statistics->add_value("kinetic_energy", k);
          statistics->add_value("strain_energy", w);
          statistics->add_value("total_energy", k + w);
        }
      statistics->end_row();
    }

    template <int dim>
    void
    Solid<dim>::run()
    {
      parameters.output.create_directory();
      if (prm)
        write_parameters(*prm, parameters.output.file("parameters.prm"));
      else if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream out(parameters.output.file("parameters.prm"));
          out << parameters.parameter_text;
          if (!out)
            throw InputError("cannot write '"
                             + parameters.output.file("parameters.prm") + "'");
        }
      statistics = std::make_unique<Statistics>(comm,
                                                parameters.output.file(
                                                  "statistics.csv"));
      series = std::make_unique<FieldSeries>(parameters.output, "solid", comm);
      if (parameters.output.write_fields)
        write_output(0, 0.);

      if (parameters.scheme == "static")
        {
          // the unloaded state is row 0 (and the last good state if the
          // first load step fails)
          last_newton_iterations = last_linear_iterations = 0;
          record_statistics(0, 0.);
          solve_static();
        }
      else
        {
          initialize_dynamics();
          last_newton_iterations = last_linear_iterations = 0;
          record_statistics(0, 0.);
          const unsigned int n_steps = static_cast<unsigned int>(
            std::ceil(parameters.end_time / parameters.time_step - 1e-8));
          for (unsigned int step = 1; step <= n_steps; ++step)
            {
              try
                {
                  do_time_step(std::min(parameters.time_step,
                                        parameters.end_time - current_time));
                }
              catch (const SolverFailure &)
                {
                  if (parameters.output.write_fields)
                    write_output(step - 1, current_time);
                  throw;
                }
              record_statistics(step, current_time);
              if (parameters.output.write_fields
                  && ((parameters.output.interval > 0
                       && step % parameters.output.interval == 0)
                      || (parameters.output.interval == 0 && step == n_steps)))
                write_output(step, current_time);
            }
        }
      std::ostringstream os;
      for (const auto &m : parameters.monitor_points)
        {
          const Tensor<1, dim> d = point_displacement(m.point);
          os << "  " << m.name << ": u = " << std::setprecision(8) << d << "\n";
        }
      pcout << "solid: done in " << MPI_Wtime() - wall_start << " s\n"
            << os.str() << std::flush;
      timer.print_summary();
    }

    template <int dim>
    Tensor<1, dim>
    Solid<dim>::point_displacement(const Point<dim> &p) const
    {
      const auto cp = GridTools::find_active_cell_around_point(
        StaticMappingQ1<dim>::mapping,
        dof_handler,
        p);
      const Quadrature<dim> q(
        GeometryInfo<dim>::project_to_unit_cell(cp.second));
      FEValues<dim> fv(fe, q, update_values);
      fv.reinit(cp.first);
      std::vector<Tensor<1, dim>> val(1);
      fv[FEValuesExtractors::Vector(0)].get_function_values(u, val);
      return val[0];
    }

    template <int dim>
    double
    Solid<dim>::strain_energy() const
    {
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>> F(quadrature_formula.size());
      std::vector<double>         J(quadrature_formula.size());
      double                      w = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            deformation(fv, u, F, J);
            for (unsigned int q = 0; q < F.size(); ++q)
              w += material->energy(symmetrize(transpose(F[q]) * F[q]))
                   * fv.JxW(q);
          }
      return Utilities::MPI::sum(w, comm);
    }

    template <int dim>
    double
    Solid<dim>::kinetic_energy() const
    {
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_values | update_JxW_values);
      std::vector<Tensor<1, dim>> vel(quadrature_formula.size());
      double                      k = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_values(v, vel);
            for (unsigned int q = 0; q < vel.size(); ++q)
              k += 0.5 * parameters.density * (vel[q] * vel[q]) * fv.JxW(q);
          }
      return Utilities::MPI::sum(k, comm);
    }

    template <int dim>
    double
    Solid<dim>::reference_volume() const
    {
      return GridTools::volume(triangulation);
    }

    template <int dim>
    std::pair<double, double>
    Solid<dim>::displacement_errors(const Function<dim> &exact) const
    {
      const QGauss<dim>           q(parameters.degree + 3);
      FEValues<dim>               fv(fe,
                       q,
                       update_values | update_gradients
                         | update_quadrature_points | update_JxW_values);
      std::vector<Tensor<1, dim>> val(q.size());
      std::vector<Tensor<2, dim>> grad(q.size());
      double                      l2 = 0, h1 = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_values(u, val);
            fv[FEValuesExtractors::Vector(0)].get_function_gradients(u, grad);
            for (unsigned int k = 0; k < q.size(); ++k)
              for (unsigned int c = 0; c < dim; ++c)
                {
                  const double e
                    = val[k][c] - exact.value(fv.quadrature_point(k), c);
                  const Tensor<1, dim> ge
                    = grad[k][c] - exact.gradient(fv.quadrature_point(k), c);
                  l2 += e * e * fv.JxW(k);
                  h1 += ge * ge * fv.JxW(k);
                }
          }
      return {std::sqrt(Utilities::MPI::sum(l2, comm)),
              std::sqrt(Utilities::MPI::sum(h1, comm))};
    }

    template <int dim>
    void
    Solid<dim>::set_gravity(std::unique_ptr<Function<dim>> g)
    {
      AssertThrow(g && g->n_components == dim,
                  ExcMessage(
                    "Solid::set_gravity needs a dim-component function"));
      gravity = std::move(g);
    }

    template <int dim>
    double
    Solid<dim>::density() const
    {
      return parameters.density;
    }

    template <int dim>
    const SolidParameters<dim> &
    Solid<dim>::get_parameters() const
    {
      return parameters;
    }

    template <int dim>
    const std::vector<typename SolidParameters<dim>::MonitorPoint> &
    Solid<dim>::monitor_points() const
    {
      return parameters.monitor_points;
    }

    template <int dim>
    const DoFHandler<dim> &
    Solid<dim>::get_dof_handler() const
    {
      return dof_handler;
    }

    template <int dim>
    const Vector<double> &
    Solid<dim>::displacement() const
    {
      return u;
    }

    template <int dim>
    void
    Solid<dim>::set_displacement(const Vector<double> &new_u)
    {
      AssertThrow(new_u.size() == u.size(),
                  ExcDimensionMismatch(new_u.size(), u.size()));
      u = new_u;
    }

    template <int dim>
    const Quadrature<dim> &
    Solid<dim>::quadrature() const
    {
      return quadrature_formula;
    }

    template <int dim>
    void
    Solid<dim>::write_output(const unsigned int step, const double time)
    {
      // the last good state may already be on disk (a failure right after
      // an output): do not record it twice
      if (n_outputs > 0 && step == last_output_step && time == last_output_time)
        return;
      if (!series)
        {
          parameters.output.create_directory();
          series
            = std::make_unique<FieldSeries>(parameters.output, "solid", comm);
        }
      TimerOutput::Scope scope(timer, "output");
      // cell averages of the Cauchy stress and of J
      const unsigned int          n_cells = triangulation.n_active_cells();
      const unsigned int          n_sigma = dim * (dim + 1) / 2;
      std::vector<Vector<double>> sigma(n_sigma, Vector<double>(n_cells));
      Vector<double>              J_cell(n_cells), subdomain(n_cells);
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>> F(quadrature_formula.size());
      std::vector<double>         J(quadrature_formula.size());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            deformation(fv, u, F, J);
            SymmetricTensor<2, dim> s;
            double                  Jsum = 0, vol = 0;
            for (unsigned int q = 0; q < F.size(); ++q)
              {
                if (J[q] > 0)
                  {
                    const Tensor<2, dim> S
                      = material->stress(symmetrize(transpose(F[q]) * F[q]));
                    s += symmetrize(F[q] * S * transpose(F[q])) / J[q]
                         * fv.JxW(q);
                  }
                Jsum += J[q] * fv.JxW(q);
                vol += fv.JxW(q);
              }
            const unsigned int c = cell->active_cell_index();
            unsigned int       k = 0;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i; j < dim; ++j)
                sigma[k++][c] = s[i][j] / vol;
            J_cell[c]    = Jsum / vol;
            subdomain[c] = cell->subdomain_id();
          }
      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      std::vector<std::string> names(dim, "displacement");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim,
          DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(u,
                               names,
                               DataOut<dim>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(v,
                               std::vector<std::string>(dim, "velocity"),
                               DataOut<dim>::type_dof_data,
                               interpretation);
      const char  *xyz = "xyz";
      unsigned int k   = 0;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          data_out.add_data_vector(sigma[k++],
                                   std::string("stress_") + xyz[i] + xyz[j],
                                   DataOut<dim>::type_cell_data);
      data_out.add_data_vector(J_cell, "J", DataOut<dim>::type_cell_data);
      data_out.add_data_vector(subdomain,
                               "subdomain",
                               DataOut<dim>::type_cell_data);
      data_out.build_patches(parameters.degree);

      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
      const std::string  base    = "solid-" + Utilities::int_to_string(step, 4);
      if (series->hdf5())
        series->write_hdf5(data_out, base, time);
      else if (n_ranks == 1)
        {
          std::ofstream out(parameters.output.file(base + ".vtu"));
          data_out.write_vtu(out);
          series->add(time, base + ".vtu");
        }
      else
        {
          const std::string piece
            = base + "." + Utilities::int_to_string(rank, 4) + ".vtu";
          std::ofstream out(parameters.output.file(piece));
          data_out.write_vtu(out);
          if (rank == 0)
            {
              std::vector<std::string> pieces;
              for (unsigned int r = 0; r < n_ranks; ++r)
                pieces.push_back(base + "." + Utilities::int_to_string(r, 4)
                                 + ".vtu");
              std::ofstream pout(parameters.output.file(base + ".pvtu"));
              data_out.write_pvtu_record(pout, pieces);
            }
          series->add(time, base + ".pvtu");
        }
      ++n_outputs;
      last_output_step = step;
      last_output_time = time;
    }

    template <int dim>
    void
    Solid<dim>::continue_output(const unsigned int step, const double time)
    {
      if (!series)
        {
          parameters.output.create_directory();
          series
            = std::make_unique<FieldSeries>(parameters.output, "solid", comm);
        }
      if (series->add_existing("solid-" + Utilities::int_to_string(step, 4),
                               time))
        {
          ++n_outputs;
          last_output_step = step;
          last_output_time = time;
        }
    }

    template class Solid<2>;
    template class Solid<3>;

  } // namespace solid
} // namespace ifem
