// NavierStokes: mesh refinement with solution transfer, checkpoint and
// restart, field output.
#include <ifem/base/exceptions.h>
#include <ifem/base/field_series.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/numerics/data_out.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace ifem
{
  namespace fluid
  {
    template <int dim>
    TrilinosWrappers::MPI::Vector
    copy_to_numbering(const DoFHandler<dim>               &from_dofs,
                      const TrilinosWrappers::MPI::Vector &from,
                      const DoFHandler<dim>               &to_dofs)
    {
      const MPI_Comm                comm  = from_dofs.get_communicator();
      const IndexSet               &owned = to_dofs.locally_owned_dofs();
      TrilinosWrappers::MPI::Vector owned_values(owned, comm);
      const unsigned int            n = from_dofs.get_fe().n_dofs_per_cell();
      std::vector<types::global_dof_index> from_indices(n), to_indices(n);
      // every locally owned DoF lies on a locally owned cell
      for (const auto &cell : from_dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(from_indices);
            const typename DoFHandler<dim>::active_cell_iterator other(
              &to_dofs.get_triangulation(),
              cell->level(),
              cell->index(),
              &to_dofs);
            other->get_dof_indices(to_indices);
            for (unsigned int i = 0; i < n; ++i)
              if (owned.is_element(to_indices[i]))
                owned_values[to_indices[i]] = from[from_indices[i]];
          }
      owned_values.compress(VectorOperation::insert);
      TrilinosWrappers::MPI::Vector
        ghosted(owned, DoFTools::extract_locally_relevant_dofs(to_dofs), comm);
      ghosted = owned_values;
      return ghosted;
    }

    template <int dim>
    void
    NavierStokes<dim>::refine_flagged_cells()
    {
      TimerOutput::Scope scope(timer, "refine");
      parallel::distributed::SolutionTransfer<dim,
                                              TrilinosWrappers::MPI::Vector>
                                                         transfer(dof_handler);
      std::vector<const TrilinosWrappers::MPI::Vector *> in
        = {&solution, &old_solution, &older_solution, &time_derivative};
      triangulation.prepare_coarsening_and_refinement();
      transfer.prepare_for_coarsening_and_refinement(in);
      triangulation.execute_coarsening_and_refinement();
      // The old vectors were packed during the refinement; setup_dofs()
      // may now reset them.
      setup_dofs();
      std::vector<TrilinosWrappers::MPI::Vector> out(
        4,
        TrilinosWrappers::MPI::Vector(owned_dofs, comm));
      std::vector<TrilinosWrappers::MPI::Vector *> out_ptr
        = {&out[0], &out[1], &out[2], &out[3]};
      transfer.interpolate(out_ptr);
      // Only the hanging node and periodicity constraints are made to hold:
      // zero_constraints would also zero u^n, u^{n-1} and du/dt at the
      // Dirichlet DoFs (an inflow), a wrong old state for the next BDF2 step.
      AffineConstraints<double> hanging(relevant_dofs);
      DoFTools::make_hanging_node_constraints(dof_handler, hanging);
      if (!periodic_dof_faces.empty())
        DoFTools::make_periodicity_constraints<dim, dim>(periodic_dof_faces,
                                                         hanging);
      hanging.close();
      for (auto &v : out)
        hanging.distribute(v);
      constraints.distribute(out[0]);
      solution        = out[0];
      old_solution    = out[1];
      older_solution  = out[2];
      time_derivative = out[3];
    }

    template <int dim>
    void
    NavierStokes<dim>::save(const std::string &prefix) const
    {
      TimerOutput::Scope scope(timer, "checkpoint");
      parallel::distributed::SolutionTransfer<dim,
                                              TrilinosWrappers::MPI::Vector>
        transfer(dof_handler);
      const std::vector<const TrilinosWrappers::MPI::Vector *> in
        = {&solution, &old_solution, &older_solution, &time_derivative};
      transfer.prepare_for_serialization(in);
      triangulation.save(prefix + ".mesh");
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream out(prefix + ".state");
          out << std::setprecision(17);
          out << "ifem-fluid-checkpoint 1\n"
              << "dim " << dim << "\n"
              << "time " << current_time << "\n"
              << "step " << current_step << "\n"
              << "dt " << params.time.dt << "\n"
              << "bdf " << bdf[0] << ' ' << bdf[1] << ' ' << bdf[2] << "\n"
              << "bdf_dt " << bdf_dt << "\n"
              << "cells " << triangulation.n_global_active_cells() << "\n"
              << "dofs " << dof_handler.n_dofs() << "\n";
          out.flush();
          if (!out)
            throw InputError("cannot write the checkpoint file '" + prefix
                             + ".state'");
        }
      MPI_Barrier(comm);
    }

    template <int dim>
    void
    NavierStokes<dim>::load(const std::string &prefix, const bool allow_new_dt)
    {
      TimerOutput::Scope scope(timer, "checkpoint");
      const std::string  state_file = prefix + ".state";
      std::ifstream      in(state_file);
      if (!in)
        throw InputError("cannot read the checkpoint file '" + state_file
                         + "' (Output/Restart needs a run with Output/"
                           "Checkpoint interval > 0 in the same Output "
                           "directory)");
      std::map<std::string, std::vector<double>> entries;
      std::string                                line;
      std::getline(in, line);
      if (line.rfind("ifem-fluid-checkpoint", 0) != 0)
        throw InputError("'" + state_file + "' is not a fluid checkpoint");
      while (std::getline(in, line))
        {
          std::istringstream ls(line);
          std::string        key;
          ls >> key;
          double v;
          while (ls >> v)
            entries[key].push_back(v);
        }
      for (const std::string key :
           {"dim", "time", "step", "dt", "bdf", "bdf_dt", "cells", "dofs"})
        if (entries[key].empty() || (key == "bdf" && entries[key].size() != 3))
          throw InputError("'" + state_file + "': the entry '" + key
                           + "' is missing");
      if (entries["dim"][0] != dim)
        throw InputError("'" + state_file + "' is a checkpoint of a "
                         + std::to_string(int(entries["dim"][0]))
                         + "d fluid, this is " + std::to_string(dim) + "d");
      const double dt = entries["dt"][0];
      if (!allow_new_dt && std::abs(dt - params.time.dt) > 1e-12 * dt)
        {
          std::ostringstream os;
          os << std::setprecision(17)
             << "Time stepping/Time step = " << params.time.dt
             << " differs from the dt = " << dt << " of the checkpoint '"
             << state_file << "' (this driver keeps the checkpoint's step)";
          throw InputError(os.str());
        }

      dof_handler.clear();
      triangulation.clear();
      make_coarse_mesh();
      triangulation.load(prefix + ".mesh");
      if (triangulation.n_global_active_cells() != entries["cells"][0])
        throw InputError("'" + prefix
                         + ".mesh' does not fit the Mesh parameters (the "
                           "coarse mesh differs)");

      current_time = entries["time"][0];
      current_step = static_cast<unsigned int>(entries["step"][0]);
      bdf    = {{entries["bdf"][0], entries["bdf"][1], entries["bdf"][2]}};
      bdf_dt = entries["bdf_dt"][0];
      setup_dofs();
      AssertThrow(dof_handler.n_dofs() == entries["dofs"][0],
                  ExcMessage("checkpoint: the number of DoFs differs"));

      parallel::distributed::SolutionTransfer<dim,
                                              TrilinosWrappers::MPI::Vector>
                                                 transfer(dof_handler);
      std::vector<TrilinosWrappers::MPI::Vector> out(
        4,
        TrilinosWrappers::MPI::Vector(owned_dofs, comm));
      std::vector<TrilinosWrappers::MPI::Vector *> out_ptr
        = {&out[0], &out[1], &out[2], &out[3]};
      transfer.deserialize(out_ptr);
      // The saved vectors satisfied the constraints; they are taken as they
      // are, so that the next step starts from bit-identical data.
      solution        = out[0];
      old_solution    = out[1];
      older_solution  = out[2];
      time_derivative = out[3];
    }

    template <int dim>
    void
    NavierStokes<dim>::write_output(const std::string &directory,
                                    const unsigned int index,
                                    FieldSeries       &series) const
    {
      TimerOutput::Scope scope(timer, "output");
      // With the velocity-first numbering each rank owns two ranges of
      // DoFs, on which deal.II 9.4's DataOut hangs on more than one rank
      // (both ranks inside the Partitioner's index-owner consensus of
      // add_data_vector: doc/fluid.md, "Block preconditioner"). The fields
      // are written from a copy in distribute_dofs()' own numbering, one
      // range per rank.
      DoFHandler<dim>               standard_dofs;
      TrilinosWrappers::MPI::Vector standard_solution;
      const bool                    copy = params.block_preconditioned()
                        && Utilities::MPI::n_mpi_processes(comm) > 1;
      if (copy)
        {
          standard_dofs.reinit(triangulation);
          standard_dofs.distribute_dofs(fe);
          standard_solution
            = copy_to_numbering(dof_handler, solution, standard_dofs);
        }
      std::vector<std::string> names(dim, "velocity");
      names.emplace_back("pressure");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim,
          DataComponentInterpretation::component_is_part_of_vector);
      interpretation.push_back(
        DataComponentInterpretation::component_is_scalar);

      DataOut<dim> data_out;
      data_out.attach_dof_handler(copy ? standard_dofs : dof_handler);
      data_out.add_data_vector(copy ? standard_solution : solution,
                               names,
                               DataOut<dim>::type_dof_data,
                               interpretation);
      Vector<float> subdomain(triangulation.n_active_cells());
      for (unsigned int i = 0; i < subdomain.size(); ++i)
        subdomain(i) = triangulation.locally_owned_subdomain();
      data_out.add_data_vector(subdomain, "subdomain");
      data_out.build_patches(mapping);
      // The output contract names the files solution-NNNN.pvtu with one
      // solution-NNNN.R.vtu per rank, or solution-NNNN.h5.
      const std::string base = "solution-" + Utilities::int_to_string(index, 4);
      if (series.hdf5())
        {
          series.write_hdf5(data_out, base, current_time);
          return;
        }
      const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      {
        std::ofstream out(directory + "/" + base + "."
                          + Utilities::int_to_string(rank, 4) + ".vtu");
        data_out.write_vtu(out);
      }
      const std::string name = base + ".pvtu";
      if (rank == 0)
        {
          std::vector<std::string> pieces;
          for (unsigned int r = 0; r < n_ranks; ++r)
            pieces.push_back(base + "." + Utilities::int_to_string(r, 4)
                             + ".vtu");
          std::ofstream out(directory + "/" + name);
          data_out.write_pvtu_record(out, pieces);
        }
      series.add(current_time, name);
    }

#define IFEM_INSTANTIATE(dim)                                             \
  template TrilinosWrappers::MPI::Vector copy_to_numbering(               \
    const DoFHandler<dim> &,                                              \
    const TrilinosWrappers::MPI::Vector &,                                \
    const DoFHandler<dim> &);                                             \
  template void NavierStokes<dim>::refine_flagged_cells();                \
  template void NavierStokes<dim>::save(const std::string &) const;       \
  template void NavierStokes<dim>::load(const std::string &, const bool); \
  template void NavierStokes<dim>::write_output(const std::string &,      \
                                                const unsigned int,       \
                                                FieldSeries &) const;

    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace fluid
} // namespace ifem
