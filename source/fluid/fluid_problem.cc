#include <ifem/base/exceptions.h>
#include <ifem/base/field_series.h>
#include <ifem/base/functions.h>
#include <ifem/base/statistics.h>
#include <ifem/fluid/fluid_problem.h>
#include <ifem/fluid/monitors.h>

#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <iomanip>
#include <iostream>

namespace ifem
{
  namespace fluid
  {
    template <int dim>
    void
    FluidProblem<dim>::declare_parameters(ParameterHandler &prm)
    {
      NavierStokesParameters::declare_parameters(prm);
      OutputParameters::declare_parameters(prm, "output-fluid");
      CheckpointParameters::declare_parameters(
        prm,
        "mesh, solution, the old solutions of BDF2, time and step");
      Monitors<dim>::declare_parameters(prm);
    }

    template <int dim>
    FluidProblem<dim>::FluidProblem(ParameterHandler &prm)
        : prm(prm)
    {
      params.parse_parameters(prm, dim);
      for (const auto &bc : params.boundary_conditions)
        if (bc.type == BoundaryCondition::Type::electro_osmotic)
          throw InputError(bc.name
                           + "Type = electro-osmotic: the slip comes from "
                             "the electric field of Problem type = fsi "
                             "(subsection Electric field)");
      output.parse_parameters(prm);
      checkpointing.parse_parameters(prm);
      if ((checkpointing.restart || checkpointing.interval > 0)
          && params.time.is_steady())
        throw InputError("Output/Restart and Output/Checkpoint interval need "
                         "a transient Time stepping/Scheme (bdf1 or bdf2)");
      monitors = std::make_unique<Monitors<dim>>();
      monitors->parse_parameters(prm);
      ns = std::make_unique<NavierStokes<dim>>(MPI_COMM_WORLD, params);
    }

    template <int dim>
    FluidProblem<dim>::~FluidProblem() = default;

    template <int dim>
    NavierStokes<dim> &
    FluidProblem<dim>::solver()
    {
      return *ns;
    }

    template <int dim>
    void
    FluidProblem<dim>::record_step(const SolveInfo &info,
                                   const double     wall_time)
    {
      statistics->add_value("time", ns->time());
      statistics->add_value("step", ns->step_number());
      statistics->add_value("newton_iterations", info.newton_iterations);
      statistics->add_value("linear_iterations", info.linear_iterations);
      statistics->add_value("wall_time", wall_time);
      monitors->evaluate(ns->get_mapping(),
                         ns->get_dof_handler(),
                         ns->get_solution(),
                         params.time.is_steady() ? nullptr
                                                 : &ns->get_time_derivative(),
                         ns->density(),
                         ns->viscosity(),
                         *statistics);
      statistics->end_row();

      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "step " << std::setw(5) << ns->step_number()
                  << "  t = " << std::setw(10) << std::setprecision(6)
                  << ns->time() << "  Newton " << std::setw(2)
                  << info.newton_iterations << "  GMRES " << std::setw(4)
                  << info.linear_iterations << "  |R| " << std::setprecision(3)
                  << std::scientific << info.final_residual << std::defaultfloat
                  << "  wall " << std::setprecision(3) << wall_time << " s"
                  << std::endl;
    }

    template <int dim>
    void
    FluidProblem<dim>::run()
    {
      const MPI_Comm comm = MPI_COMM_WORLD;
      Timer          total_timer(comm, true);
      output.create_directory();
      write_parameters(prm, output.file("parameters.prm"));
      statistics
        = std::make_unique<Statistics>(comm, output.file("statistics.csv"));
      FieldSeries       record(output, "solution");
      const std::string checkpoint = output.file("checkpoint");

      if (checkpointing.restart)
        {
          // The fluid alone may continue with another Time step (variable-
          // step BDF2 across the change): a limit cycle reached at one dt
          // is then the start of a run at a finer one.
          ns->load(checkpoint, true);
          // Keep the rows up to the checkpoint (one per step), drop those a
          // run written past it may have left.
          statistics->read(output.file("statistics.csv"));
          statistics->truncate(ns->step_number());
          // The field files written so far stay in the series, at the
          // times of their rows (the dt may have changed at a restart).
          std::map<unsigned int, double> step_time = {{0, 0.}};
          for (unsigned int r = 0; r < statistics->n_rows(); ++r)
            step_time[static_cast<unsigned int>(statistics->value(r, "step"))]
              = statistics->value(r, "time");
          if (output.write_fields && output.interval > 0)
            for (unsigned int s = 0; s <= ns->step_number();
                 s += output.interval)
              record.add_existing("solution-" + Utilities::int_to_string(s, 4),
                                  step_time.count(s) ? step_time[s]
                                                     : s * params.time.dt);
          if (Utilities::MPI::this_mpi_process(comm) == 0)
            std::cout << "restart from '" << checkpoint << "' at step "
                      << ns->step_number() << ", t = " << ns->time()
                      << std::endl;
        }
      else
        {
          ns->make_mesh();
          ns->setup();
        }
      // A probe outside the domain is bad input: stop before the solve.
      monitors->check_points(ns->get_mapping(), ns->get_dof_handler());
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::cout << "fluid " << dim
                  << "d: " << ns->get_triangulation().n_global_active_cells()
                  << " cells, " << ns->get_dof_handler().n_dofs() << " DoFs, "
                  << Utilities::MPI::n_mpi_processes(comm) << " rank(s)"
                  << std::endl;

      const auto write_fields = [&](const unsigned int index) {
        if (output.write_fields)
          ns->write_output(output.directory, index, record);
      };

      if (params.time.is_steady())
        {
          Timer     step_timer(comm, true);
          SolveInfo info;
          try
            {
              info = ns->solve_steady();
            }
          catch (const SolverFailure &)
            {
              write_fields(0);
              throw;
            }
          record_step(info, step_timer.wall_time());
          write_fields(0);
        }
      else
        {
          // By time, not by a step count: a restart may change dt.
          const double end_time = params.time.end_time;
          const double eps      = 1e-8 * params.time.dt;
          if (output.interval > 0 && !checkpointing.restart)
            write_fields(0);
          while (ns->time() < end_time - eps)
            {
              const unsigned int step = ns->step_number() + 1;
              Timer              step_timer(comm, true);
              SolveInfo          info;
              try
                {
                  info = ns->advance();
                }
              catch (const SolverFailure &)
                {
                  write_fields(ns->step_number());
                  throw;
                }
              record_step(info, step_timer.wall_time());
              if ((output.interval > 0 && step % output.interval == 0)
                  || (output.interval == 0 && ns->time() >= end_time - eps))
                write_fields(step);
              if (checkpointing.interval > 0
                  && step % checkpointing.interval == 0)
                ns->save(checkpoint);
            }
        }

      monitors->write_line_probes(ns->get_mapping(),
                                  ns->get_dof_handler(),
                                  ns->get_solution(),
                                  output.directory);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::cout << "total wall time " << total_timer.wall_time() << " s"
                  << std::endl;
      ns->get_timer().print_summary();
    }

    template class FluidProblem<2>;
    template class FluidProblem<3>;

    IFEM_REGISTER_PROBLEM(
      "fluid",
      "stabilized Q1Q1 incompressible Navier-Stokes (steady, "
      "BDF1, BDF2)",
      FluidProblem)
  } // namespace fluid
} // namespace ifem
