// FSIProblem's checkpoint: checkpoint.fsi beside the fluid's checkpoint
// files (NavierStokes::save / load).

#include <ifem/base/exceptions.h>
#include <ifem/base/statistics.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numeric>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      template <int dim>
      std::vector<unsigned int>
      rank_independent_node_order(
        const solid::Solid<dim>                    &solid,
        const std::vector<types::global_dof_index> &dof_order)
      {
        const auto               &node_dofs = solid.node_dof_indices();
        std::vector<unsigned int> nodes(node_dofs.size());
        std::iota(nodes.begin(), nodes.end(), 0u);
        std::sort(nodes.begin(),
                  nodes.end(),
                  [&](const unsigned int a, const unsigned int b) {
                    return dof_order[node_dofs[a][0]]
                           < dof_order[node_dofs[b][0]];
                  });
        return nodes;
      }
    } // namespace

    template <int dim>
    void
    FSIProblem<dim>::save_checkpoint()
    {
      TimerOutput::Scope scope(timer, "checkpoint");
      const std::string  prefix = output.file("checkpoint");
      // The solids' state first, under a temporary name, moved into place
      // after the fluid's: a run stopped while writing leaves the previous
      // checkpoint's .fsi file or none, never one of another step.
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream out(prefix + ".fsi.tmp");
          out << std::setprecision(17);
          out << "step " << ns->step_number() << "\n"
              << "rows " << statistics->n_rows() << "\n"
              << "outputs " << n_output_files << " " << last_output_step << "\n"
              << "base_level " << base_level << "\n"
              << "solids " << solids.size() << "\n";
          for (const auto &sp : solids)
            {
              const SolidData &sd = *sp;
              const auto      &u  = sd.solid->displacement();
              // The solids' DoFs are numbered by subdomain (parallel::
              // shared): write them, and the nodes, in the solid's
              // rank-independent order, so that another number of ranks
              // can continue the run.
              const auto dof_order = sd.solid->rank_independent_dof_order();
              const auto node_order
                = rank_independent_node_order(*sd.solid, dof_order);
              out << sd.name << " " << u.size() << " " << sd.v.size() << "\n";
              for (const auto *vec : {&u, &sd.u_old})
                {
                  std::vector<double> w(vec->size());
                  for (unsigned int i = 0; i < vec->size(); ++i)
                    w[dof_order[i]] = (*vec)[i];
                  for (const double x : w)
                    out << x << "\n";
                }
              for (const auto *vs : {&sd.v, &sd.v_old})
                for (const unsigned int n : node_order)
                  for (unsigned int d = 0; d < dim; ++d)
                    out << (*vs)[n][d] << "\n";
              for (unsigned int d = 0; d < dim; ++d)
                out << sd.velocity_integral[d] << "\n";
            }
          out << "end\n"
              << "ranks " << Utilities::MPI::n_mpi_processes(comm) << "\n"
              << "order rank-independent\n";
          // a block per interaction term with its state
          if (!interaction_terms.empty())
            {
              out << "terms " << interaction_terms.size() << "\n";
              for (const auto &term : interaction_terms)
                {
                  out << "term " << term->name() << "\n";
                  term->save(out);
                  out << "\nend_term\n";
                }
            }
          // the random state of each solid's re-entry
          for (const auto &sd : solids)
            if (sd->re_entry)
              {
                out << "re-entry " << sd->name << " ";
                sd->re_entry->save(out);
              }
          AssertThrow(out,
                      ExcMessage("fsi: cannot write " + prefix + ".fsi.tmp"));
        }
      ns->save(prefix);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::filesystem::rename(prefix + ".fsi.tmp", prefix + ".fsi");
      MPI_Barrier(comm);
    }

    template <int dim>
    void
    FSIProblem<dim>::load_solids(const std::string &filename)
    {
      std::ifstream in(filename);
      if (!in)
        throw InputError("Output/Restart: cannot read '" + filename
                         + "' (a run with Output/Checkpoint interval > 0 in "
                           "the same Output directory writes it)");
      const auto bad = [&filename](const std::string &what) {
        return InputError("Output/Restart: '" + filename + "': " + what);
      };
      std::string  key;
      unsigned int step = 0, rows = 0, n = 0;
      in >> key >> step;
      if (key != "step" || step != ns->step_number())
        throw bad("its step " + std::to_string(step)
                  + " is not the fluid checkpoint's "
                  + std::to_string(ns->step_number()));
      in >> key >> rows >> key >> n_output_files >> last_output_step >> key
        >> base_level >> key >> n;
      if (!in || n != solids.size())
        throw bad("it holds " + std::to_string(n) + " solids, FSI/Solids "
                  + std::to_string(solids.size()));
      // Each solid's numbers as written; their layout is known only at the
      // end of the file.
      std::vector<std::vector<double>> written(solids.size());
      for (unsigned int s = 0; s < solids.size(); ++s)
        {
          const SolidData &sd = *solids[s];
          std::string      name;
          unsigned int     n_u = 0, n_v = 0;
          in >> name >> n_u >> n_v;
          const unsigned int n_dofs = sd.solid->displacement().size();
          if (name != sd.name || n_u != n_dofs || n_v != sd.v.size())
            throw bad("solid '" + name + "' (" + std::to_string(n_u)
                      + " DoFs) does not match solid '" + sd.name + "' ("
                      + std::to_string(n_dofs) + " DoFs)");
          written[s].resize(2 * n_u + (2 * n_v + 1) * dim);
          for (double &x : written[s])
            in >> x;
        }
      in >> key;
      if (!in || key != "end")
        throw bad("it is incomplete");
      // The oldest files end at "end", the next ones at "ranks N"; both are
      // in the writing run's DoF order and layout.
      unsigned int n_ranks = 0;
      std::string  order;
      if (in >> key >> n_ranks && key == "ranks")
        in >> key >> order;
      const bool rank_independent
        = key == "order" && order == "rank-independent";
      if (!rank_independent && n_ranks != 0
          && n_ranks != Utilities::MPI::n_mpi_processes(comm))
        throw bad("it was written on " + std::to_string(n_ranks)
                  + " rank(s) without the line 'order rank-independent': "
                    "the solids' vectors are in that run's DoF order, so "
                    "restart it on "
                  + std::to_string(n_ranks) + " rank(s), not "
                  + std::to_string(Utilities::MPI::n_mpi_processes(comm)));
      if (!interaction_terms.empty())
        {
          unsigned int n_terms = 0;
          if (!(in >> key >> n_terms) || key != "terms"
              || n_terms != interaction_terms.size())
            throw bad("it does not hold the state of the "
                      + std::to_string(interaction_terms.size())
                      + " Interactions/Terms");
          for (const auto &term : interaction_terms)
            {
              std::string name;
              in >> key >> name;
              if (key != "term" || name != term->name())
                throw bad("the interaction term '" + name
                          + "' is not the Interactions/Terms entry '"
                          + term->name() + "'");
              term->load(in);
              in >> key;
              if (!in || key != "end_term")
                throw bad("the state of the interaction term '" + term->name()
                          + "' is incomplete");
            }
        }
      for (const auto &sd : solids)
        if (sd->re_entry)
          {
            std::string name;
            if (!(in >> key >> name) || key != "re-entry" || name != sd->name)
              throw bad("it does not hold the re-entry state of solid '"
                        + sd->name + "'");
            sd->re_entry->load(in);
          }
      for (unsigned int s = 0; s < solids.size(); ++s)
        {
          SolidData         &sd  = *solids[s];
          const unsigned int n_u = sd.solid->displacement().size();
          const unsigned int n_v = sd.v.size();
          // Where each field starts: u, u_old, v, v_old, velocity_integral
          // (rank-independent files) or u, v, v_old, velocity_integral,
          // u_old (older ones).
          const std::size_t u_at
            = 0,
            u_old_at = rank_independent ? n_u : n_u + (2 * n_v + 1) * dim,
            v_at     = rank_independent ? 2 * n_u : n_u,
            v_old_at = v_at + n_v * dim, vi_at = v_old_at + n_v * dim;
          const double                        *w = written[s].data();
          std::vector<types::global_dof_index> dof_order(n_u);
          std::vector<unsigned int>            node_order(n_v);
          std::iota(dof_order.begin(), dof_order.end(), 0);
          std::iota(node_order.begin(), node_order.end(), 0u);
          if (rank_independent)
            {
              dof_order  = sd.solid->rank_independent_dof_order();
              node_order = rank_independent_node_order(*sd.solid, dof_order);
            }
          Vector<double> u(n_u);
          sd.u_old.reinit(n_u);
          for (unsigned int i = 0; i < n_u; ++i)
            {
              u[i]        = w[u_at + dof_order[i]];
              sd.u_old[i] = w[u_old_at + dof_order[i]];
            }
          for (unsigned int c = 0; c < n_v; ++c)
            for (unsigned int d = 0; d < dim; ++d)
              {
                sd.v[node_order[c]][d]     = w[v_at + c * dim + d];
                sd.v_old[node_order[c]][d] = w[v_old_at + c * dim + d];
              }
          for (unsigned int d = 0; d < dim; ++d)
            sd.velocity_integral[d] = w[vi_at + d];
          sd.solid->set_displacement(u);
          sd.solid->set_nodal_velocities(sd.v);
        }
      locate_solids();
      // keep the rows up to the checkpoint, drop those a run written past
      // it may have left
      statistics->read(output.file("statistics.csv"));
      statistics->truncate(rows);
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
