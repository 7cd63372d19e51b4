// NavierStokes: the sparsity pattern and the assembly of a CouplingTerm.
#include <ifem/base/exceptions.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <algorithm>

namespace ifem
{
  namespace fluid
  {
    template <int dim>
    void
    NavierStokes<dim>::make_sparsity_pattern()
    {
      if (!coupling_term)
        {
          pattern_groups.clear();
          coupling_constraints.clear();
          coupling_state.clear();
          DynamicSparsityPattern dsp(relevant_dofs);
          DoFTools::make_sparsity_pattern(dof_handler,
                                          dsp,
                                          zero_constraints,
                                          false);
          SparsityTools::distribute_sparsity_pattern(dsp,
                                                     owned_dofs,
                                                     comm,
                                                     relevant_dofs);
          system_matrix.reinit(owned_dofs, owned_dofs, dsp, comm);
          return;
        }

      // 1. The groups of all ranks, on every rank: a block may be returned
      //    by any rank, which then writes into the rows of its DoFs.
      const std::vector<std::vector<types::global_dof_index>> groups
        = gather_coupling_groups(*coupling_term);
      IndexSet group_dofs(dof_handler.n_dofs());
      for (const auto &g : groups)
        group_dofs.add_indices(g.begin(), g.end());
      group_dofs.compress();
      pattern_groups = groups;

      // 2. The zero constraints of the group DoFs that are not locally
      //    relevant come from their owners (who know them completely):
      //    [dof, n, master_1, weight_1, ..., master_n, weight_n] as doubles
      //    (DoF indices are exact in a double up to 2^53).
      std::vector<double> own_lines;
      for (const auto i : group_dofs)
        if (owned_dofs.is_element(i) && zero_constraints.is_constrained(i))
          {
            const auto *entries = zero_constraints.get_constraint_entries(i);
            own_lines.push_back(i);
            own_lines.push_back(entries ? entries->size() : 0);
            if (entries)
              for (const auto &e : *entries)
                {
                  own_lines.push_back(e.first);
                  own_lines.push_back(e.second);
                }
          }
      const auto all_lines = Utilities::MPI::all_gather(comm, own_lines);
      IndexSet   stored    = relevant_dofs;
      stored.add_indices(group_dofs);
      for (const auto &l : all_lines)
        for (std::size_t k = 0; k < l.size(); k += 2 + 2 * l[k + 1])
          for (unsigned int e = 0; e < l[k + 1]; ++e)
            stored.add_index(
              static_cast<types::global_dof_index>(l[k + 2 + 2 * e]));
      stored.compress();
      coupling_constraints.clear();
      coupling_constraints.reinit(stored);
      for (const auto &line : zero_constraints.get_lines())
        {
          coupling_constraints.add_line(line.index);
          coupling_constraints.add_entries(line.index, line.entries);
        }
      for (const auto &l : all_lines)
        for (std::size_t k = 0; k < l.size(); k += 2 + 2 * l[k + 1])
          {
            const auto i = static_cast<types::global_dof_index>(l[k]);
            if (coupling_constraints.is_constrained(i))
              continue;
            coupling_constraints.add_line(i);
            for (unsigned int e = 0; e < l[k + 1]; ++e)
              coupling_constraints.add_entry(
                i,
                static_cast<types::global_dof_index>(l[k + 2 + 2 * e]),
                l[k + 3 + 2 * e]);
          }
      coupling_constraints.close();

      // 3. The pattern: the cell couplings plus all pairs of every group,
      //    condensed. Its rows are every row this rank may write into (the
      //    group DoFs and their masters too), so that the matrix gets them
      //    as non-local rows and distribute_sparsity_pattern sends them to
      //    their owners.
      DynamicSparsityPattern dsp(stored.size(), stored.size(), stored);
      DoFTools::make_sparsity_pattern(dof_handler,
                                      dsp,
                                      zero_constraints,
                                      false);
      for (const auto &g : groups)
        coupling_constraints.add_entries_local_to_global(g, dsp, false);
      SparsityTools::distribute_sparsity_pattern(dsp, owned_dofs, comm, stored);
      system_matrix.reinit(owned_dofs, owned_dofs, dsp, comm);

      IndexSet ghosts = relevant_dofs;
      ghosts.add_indices(group_dofs);
      ghosts.compress();
      coupling_state.reinit(owned_dofs, ghosts, comm);
    }

    template <int dim>
    void
    NavierStokes<dim>::set_coupling_term(
      std::shared_ptr<CouplingTerm<dim>> term)
    {
      if (!term && !coupling_term)
        return;
      if (term && params.matrix_free_operator)
        throw InputError("Linear solver/Operator = matrix-free does not take "
                         "a coupling term (its blocks would be recomputed in "
                         "every GMRES product): use Operator = assembled "
                         "with FSI/Coupling scheme = implicit");
      if (params.jacobian_reuse > 0. && params.jacobian_reuse_over_coupling)
        {
          // A lagged Jacobian: the pattern (a superset is harmless: its
          // extra entries stay zero), the matrix and its factorization are
          // kept when the new groups fit the pattern's.
          if (!term)
            {
              coupling_term.reset();
              return;
            }
          if (!pattern_groups.empty())
            {
              const auto groups = gather_coupling_groups(*term);
              bool       fit    = groups.size() == pattern_groups.size();
              for (std::size_t k = 0; fit && k < groups.size(); ++k)
                fit = std::includes(pattern_groups[k].begin(),
                                    pattern_groups[k].end(),
                                    groups[k].begin(),
                                    groups[k].end());
              // (every rank has all groups: the same decision everywhere)
              if (fit)
                {
                  coupling_term = term;
                  return;
                }
            }
        }
      coupling_term = term;
      update_coupling_sparsity();
    }

    template <int dim>
    std::vector<std::vector<types::global_dof_index>>
    NavierStokes<dim>::gather_coupling_groups(
      const CouplingTerm<dim> &term) const
    {
      std::vector<types::global_dof_index> flat;
      for (const auto &g : term.coupling_groups())
        {
          flat.push_back(g.size());
          for (const auto i : g)
            {
              AssertThrow(i < dof_handler.n_dofs(),
                          ExcMessage("CouplingTerm::coupling_groups: DoF "
                                     + std::to_string(i) + " >= n_dofs "
                                     + std::to_string(dof_handler.n_dofs())));
              flat.push_back(i);
            }
        }
      const auto all_flat = Utilities::MPI::all_gather(comm, flat);
      std::vector<std::vector<types::global_dof_index>> groups;
      for (const auto &f : all_flat)
        for (std::size_t k = 0; k < f.size(); k += 1 + f[k])
          {
            groups.emplace_back(f.begin() + k + 1, f.begin() + k + 1 + f[k]);
            auto &sorted = groups.back();
            std::sort(sorted.begin(), sorted.end());
            sorted.erase(std::unique(sorted.begin(), sorted.end()),
                         sorted.end());
          }
      return groups;
    }

    template <int dim>
    void
    NavierStokes<dim>::update_coupling_sparsity()
    {
      TimerOutput::Scope scope(timer, "setup");
      // A new matrix: the kept factorization or preconditioner belongs to
      // the old one. Released first: Amesos_Mumps' destructor touches the
      // matrix it factored (a segmentation fault after reinit()).
      jacobian_valid = false;
      direct_solver.reset();
      preconditioner.reset();
      block_preconditioner.reset();
      make_sparsity_pattern();
    }

    template <int dim>
    void
    NavierStokes<dim>::assemble_coupling_term(
      const TrilinosWrappers::MPI::Vector &evaluation_point,
      const bool                           assemble_matrix)
    {
      // The state on every group DoF, whichever rank owns it (through an
      // owned vector: between two ghosted layouts, operator= would copy the
      // layout instead of importing).
      TrilinosWrappers::MPI::Vector owned_point(owned_dofs, comm);
      owned_point    = evaluation_point;
      coupling_state = owned_point;
      // Blocks with a low-rank part are kept for assemble_low_rank(),
      // which numbers the columns of all ranks; only their dofs and
      // low-rank factors are needed there.
      std::vector<CouplingBlock> low_rank_blocks;
      coupling_term->blocks(coupling_state,
                            assemble_matrix,
                            [&](CouplingBlock &b) {
                              distribute_coupling_block(b, assemble_matrix);
                              if (assemble_matrix
                                  && b.low_rank_u.n() + b.low_rank_v.n() > 0)
                                {
                                  CouplingBlock kept;
                                  kept.dofs       = std::move(b.dofs);
                                  kept.low_rank_u = std::move(b.low_rank_u);
                                  kept.low_rank_v = std::move(b.low_rank_v);
                                  low_rank_blocks.push_back(std::move(kept));
                                }
                            });
      if (assemble_matrix)
        assemble_low_rank(low_rank_blocks);
    }

    template <int dim>
    void
    NavierStokes<dim>::distribute_coupling_block(CouplingBlock &b,
                                                 const bool     assemble_matrix)
    {
      AssertThrow(b.force.size() == b.dofs.size(),
                  ExcMessage("CouplingBlock: force has "
                             + std::to_string(b.force.size()) + " entries for "
                             + std::to_string(b.dofs.size()) + " DoFs"));
      if (assemble_matrix && b.jacobian.m() > 0)
        {
          AssertThrow(b.jacobian.m() == b.dofs.size()
                        && b.jacobian.n() == b.dofs.size(),
                      ExcMessage("CouplingBlock: jacobian is not "
                                 "dofs x dofs"));
          b.jacobian *= -1.; // the Newton matrix gets minus d force / d u
          coupling_constraints.distribute_local_to_global(b.jacobian,
                                                          b.force,
                                                          b.dofs,
                                                          system_matrix,
                                                          system_rhs);
        }
      else
        coupling_constraints.distribute_local_to_global(b.force,
                                                        b.dofs,
                                                        system_rhs);
    }

    template <int dim>
    void
    NavierStokes<dim>::assemble_low_rank(
      const std::vector<CouplingBlock> &blocks)
    {
      // Global columns: this rank's blocks' columns after those of the
      // ranks before it, so that every rank holds every column.
      unsigned int n_local = 0;
      for (const auto &b : blocks)
        {
          AssertThrow(b.low_rank_u.n() == b.low_rank_v.n()
                        && (b.low_rank_u.n() == 0
                            || (b.low_rank_u.m() == b.dofs.size()
                                && b.low_rank_v.m() == b.dofs.size())),
                      ExcMessage("CouplingBlock: low_rank_u and low_rank_v "
                                 "are not both dofs x r"));
          n_local += b.low_rank_u.n();
        }
      const auto   counts = Utilities::MPI::all_gather(comm, n_local);
      unsigned int offset = 0, n_total = 0;
      for (unsigned int r = 0; r < counts.size(); ++r)
        {
          if (r == Utilities::MPI::this_mpi_process(comm))
            offset = n_total;
          n_total += counts[r];
        }
      low_rank_z.clear();
      low_rank_u.resize(n_total);
      low_rank_v.resize(n_total);
      for (unsigned int c = 0; c < n_total; ++c)
        {
          low_rank_u[c].reinit(owned_dofs, comm);
          low_rank_v[c].reinit(owned_dofs, comm);
        }
      // The Newton matrix gets minus d force / d u: -U V^T, condensed as
      // C^T (-U) (C^T V)^T with C the zero constraints' expansion.
      Vector<double> column;
      for (const auto &b : blocks)
        for (unsigned int k = 0; k < b.low_rank_u.n(); ++k, ++offset)
          {
            column.reinit(b.dofs.size());
            for (unsigned int i = 0; i < b.dofs.size(); ++i)
              column(i) = -b.low_rank_u(i, k);
            coupling_constraints.distribute_local_to_global(column,
                                                            b.dofs,
                                                            low_rank_u[offset]);
            for (unsigned int i = 0; i < b.dofs.size(); ++i)
              column(i) = b.low_rank_v(i, k);
            coupling_constraints.distribute_local_to_global(column,
                                                            b.dofs,
                                                            low_rank_v[offset]);
          }
      for (unsigned int c = 0; c < n_total; ++c)
        {
          low_rank_u[c].compress(VectorOperation::add);
          low_rank_v[c].compress(VectorOperation::add);
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::jacobian_vmult(
      TrilinosWrappers::MPI::Vector       &dst,
      const TrilinosWrappers::MPI::Vector &src) const
    {
      system_matrix.vmult(dst, src);
      for (unsigned int c = 0; c < low_rank_u.size(); ++c)
        dst.add(low_rank_v[c] * src, low_rank_u[c]);
    }

#define IFEM_INSTANTIATE(dim)                                                 \
  template void NavierStokes<dim>::make_sparsity_pattern();                   \
  template void NavierStokes<dim>::set_coupling_term(                         \
    std::shared_ptr<CouplingTerm<dim>>);                                      \
  template std::vector<std::vector<types::global_dof_index>>                  \
  NavierStokes<dim>::gather_coupling_groups(const CouplingTerm<dim> &) const; \
  template void NavierStokes<dim>::update_coupling_sparsity();                \
  template void NavierStokes<dim>::distribute_coupling_block(CouplingBlock &, \
                                                             const bool);     \
  template void NavierStokes<dim>::assemble_coupling_term(                    \
    const TrilinosWrappers::MPI::Vector &,                                    \
    const bool);                                                              \
  template void NavierStokes<dim>::assemble_low_rank(                         \
    const std::vector<CouplingBlock> &);                                      \
  template void NavierStokes<dim>::jacobian_vmult(                            \
    TrilinosWrappers::MPI::Vector &,                                          \
    const TrilinosWrappers::MPI::Vector &) const;

    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace fluid
} // namespace ifem
