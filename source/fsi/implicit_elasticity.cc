#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fsi/implicit_elasticity.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <map>

namespace ifem
{
  namespace fsi
  {
    template <int dim>
    void
    ImplicitElasticity<dim>::clear()
    {
      solids.clear();
      inverted_message.clear();
    }

    template <int dim>
    void
    ImplicitElasticity<dim>::add_solid(
      const solid::Solid<dim>                  &solid,
      const coupling::Transfer<dim>            &nodes,
      const std::vector<std::array<bool, dim>> &fixed,
      const Vector<double>                     &base,
      const double                              c,
      const double                              volume_stiffness)
    {
      SolidEntry e;
      e.solid   = &solid;
      e.base    = base;
      e.c       = c;
      e.weights = nodes.gather_dof_weights();
      e.fixed   = fixed;
      e.d       = base;

      const auto &node_dofs = solid.node_dof_indices();
      AssertThrow(e.weights.size() == node_dofs.size(),
                  ExcMessage("ImplicitElasticity: the transfer's points are "
                             "not the solid's nodes"));
      // solid DoF -> (node, component)
      std::vector<std::pair<unsigned int, unsigned int>> node_of(
        solid.get_dof_handler().n_dofs());
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          node_of[node_dofs[n][d]] = {n, d};

      const auto        &dh     = solid.get_dof_handler();
      const unsigned int n_dofs = dh.get_fe().n_dofs_per_cell();
      for (const auto &cell : dh.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            CellData cd;
            cd.it = cell;
            cd.solid_dofs.resize(n_dofs);
            cell->get_dof_indices(cd.solid_dofs);
            cd.free.resize(n_dofs);
            // the union of the fluid DoFs that the free cell DoFs weigh
            std::map<types::global_dof_index, unsigned int> column;
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                const auto [n, d] = node_of[cd.solid_dofs[i]];
                cd.free[i]        = !fixed[n][d];
                if (cd.free[i])
                  for (const auto &w : e.weights[n])
                    column.emplace(w.first[d], 0);
              }
            unsigned int k = 0;
            for (auto &p : column)
              {
                p.second = k++;
                cd.fluid_dofs.push_back(p.first);
              }
            cd.W.reinit(n_dofs, cd.fluid_dofs.size());
            for (unsigned int i = 0; i < n_dofs; ++i)
              if (cd.free[i])
                {
                  const auto [n, d] = node_of[cd.solid_dofs[i]];
                  for (const auto &w : e.weights[n])
                    cd.W(i, column[w.first[d]]) += w.second;
                }
            e.cells.push_back(std::move(cd));
          }
      if (volume_stiffness > 0)
        setup_volume(e, volume_stiffness);
      solids.push_back(std::move(e));
    }

    template <int dim>
    void
    ImplicitElasticity<dim>::setup_volume(SolidEntry &e, const double k) const
    {
      const solid::Solid<dim> &solid = *e.solid;
      if (Utilities::MPI::this_mpi_process(
            solid.get_dof_handler().get_triangulation().get_communicator())
          != 0)
        return;
      auto v = std::make_unique<VolumeData>();
      v->k   = k;
      v->V0  = solid.enclosed_volume(false);
      // the cavity's nodes: those the volume depends on
      const auto g0
        = solid.enclosed_volume_gradient(Vector<double>(e.base.size()));
      std::map<types::global_dof_index, unsigned int> column;
      for (unsigned int n = 0; n < g0.size(); ++n)
        if (g0[n].norm() > 0)
          for (unsigned int d = 0; d < dim; ++d)
            if (!e.fixed[n][d])
              for (const auto &w : e.weights[n])
                column.emplace(w.first[d], 0);
      unsigned int i = 0;
      for (auto &p : column)
        {
          p.second = i++;
          v->fluid_dofs.push_back(p.first);
        }
      const unsigned int invalid = numbers::invalid_unsigned_int;
      for (unsigned int n = 0; n < g0.size(); ++n)
        if (g0[n].norm() > 0)
          {
            std::vector<std::pair<std::array<unsigned int, dim>, double>> ws;
            for (const auto &w : e.weights[n])
              {
                std::array<unsigned int, dim> cols;
                for (unsigned int d = 0; d < dim; ++d)
                  cols[d] = e.fixed[n][d] ? invalid : column[w.first[d]];
                ws.emplace_back(cols, w.second);
              }
            v->nodes.emplace_back(n, std::move(ws));
          }
      e.volume = std::move(v);
    }

    template <int dim>
    std::vector<std::vector<types::global_dof_index>>
    ImplicitElasticity<dim>::coupling_groups() const
    {
      std::vector<std::vector<types::global_dof_index>> groups;
      for (const auto &s : solids)
        {
          for (const auto &c : s.cells)
            if (!c.fluid_dofs.empty())
              groups.push_back(c.fluid_dofs);
          // the volume block is read and added on the first rank: its
          // DoFs must be ghosts there (per node: no dense pattern)
          if (s.volume)
            for (const auto &[n, ws] : s.volume->nodes)
              {
                std::vector<types::global_dof_index> g;
                for (const auto &[cols, w] : ws)
                  for (unsigned int d = 0; d < dim; ++d)
                    if (cols[d] != numbers::invalid_unsigned_int)
                      g.push_back(s.volume->fluid_dofs[cols[d]]);
                if (!g.empty())
                  groups.push_back(g);
              }
        }
      return groups;
    }

    template <int dim>
    void
    ImplicitElasticity<dim>::blocks(
      const TrilinosWrappers::MPI::Vector               &u,
      const bool                                         jacobian,
      const std::function<void(fluid::CouplingBlock &)> &add)
    {
      inverted_message.clear();
      Vector<double>       f_e, u_e, v_e;
      FullMatrix<double>   K_e, KW;
      fluid::CouplingBlock b;
      for (auto &s : solids)
        {
          for (const auto &cd : s.cells)
            {
              if (cd.fluid_dofs.empty())
                continue;
              const unsigned int n_cols = cd.fluid_dofs.size();
              u_e.reinit(n_cols);
              for (unsigned int k = 0; k < n_cols; ++k)
                u_e(k) = u(cd.fluid_dofs[k]);
              v_e.reinit(cd.solid_dofs.size());
              cd.W.vmult(v_e, u_e); // I u on the cell's DoFs
              for (unsigned int i = 0; i < cd.solid_dofs.size(); ++i)
                {
                  const auto g = cd.solid_dofs[i];
                  s.d(g)       = s.base(g) + (cd.free[i] ? s.c * v_e(i) : 0.);
                }
              const auto   c = cd.it;
              const double jmin
                = s.solid->elastic_cell_terms(c,
                                              s.d,
                                              f_e,
                                              jacobian ? &K_e : nullptr);
              if (!(jmin > 0) && inverted_message.empty())
                inverted_message = "solid cell at " + point_string(c->center())
                                   + " inverts at a Newton iterate (J = "
                                   + std::to_string(jmin) + ")";

              b.dofs = cd.fluid_dofs;
              b.force.reinit(n_cols);
              cd.W.Tvmult(b.force, f_e);
              b.force *= -1.;
              if (jacobian)
                {
                  // -c W^T K W
                  KW.reinit(K_e.m(), n_cols);
                  K_e.mmult(KW, cd.W);
                  b.jacobian.reinit(n_cols, n_cols);
                  cd.W.Tmmult(b.jacobian, KW);
                  b.jacobian *= -s.c;
                }
              add(b);
            }
          if (s.volume)
            volume_block(s, u, jacobian, add);
        }
    }

    template <int dim>
    void
    ImplicitElasticity<dim>::volume_block(
      const SolidEntry                                  &s,
      const TrilinosWrappers::MPI::Vector               &u,
      const bool                                         jacobian,
      const std::function<void(fluid::CouplingBlock &)> &add)
    {
      const VolumeData  &v         = *s.volume;
      const unsigned int n         = v.fluid_dofs.size();
      const unsigned int invalid   = numbers::invalid_unsigned_int;
      const auto        &node_dofs = s.solid->node_dof_indices();
      Vector<double>     u_e(n);
      for (unsigned int k = 0; k < n; ++k)
        u_e(k) = u(v.fluid_dofs[k]);
      // d(u) on the cavity's nodes (the volume depends on no others)
      Vector<double> d = s.base;
      for (const auto &[a, ws] : v.nodes)
        for (unsigned int c = 0; c < dim; ++c)
          {
            double ia   = 0;
            bool   free = false;
            for (const auto &[cols, w] : ws)
              if (cols[c] != invalid)
                {
                  ia += w * u_e(cols[c]);
                  free = true;
                }
            if (free)
              d(node_dofs[a][c]) += s.c * ia;
          }
      const double   V = s.solid->enclosed_volume(d);
      const auto     g = s.solid->enclosed_volume_gradient(d);
      Vector<double> Wg(n);
      for (const auto &[a, ws] : v.nodes)
        for (const auto &[cols, w] : ws)
          for (unsigned int c = 0; c < dim; ++c)
            if (cols[c] != invalid)
              Wg(cols[c]) += w * g[a][c];

      fluid::CouplingBlock b;
      b.dofs = v.fluid_dofs;
      b.force.reinit(n);
      b.force.add(-v.k * (V - v.V0) / v.V0, Wg);
      if (jacobian)
        {
          b.low_rank_u.reinit(n, 1);
          b.low_rank_v.reinit(n, 1);
          for (unsigned int k = 0; k < n; ++k)
            {
              b.low_rank_u(k, 0) = -s.c * v.k / v.V0 * Wg(k);
              b.low_rank_v(k, 0) = Wg(k);
            }
        }
      add(b);
    }

    template <int dim>
    Vector<double>
    ImplicitElasticity<dim>::displacement(
      const unsigned int                 i,
      const std::vector<Tensor<1, dim>> &v) const
    {
      AssertIndexRange(i, solids.size());
      const SolidEntry &s         = solids[i];
      Vector<double>    d         = s.base;
      const auto       &node_dofs = s.solid->node_dof_indices();
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        for (unsigned int c = 0; c < dim; ++c)
          if (!s.fixed[n][c])
            d[node_dofs[n][c]] += s.c * v[n][c];
      return d;
    }

    template <int dim>
    const std::string &
    ImplicitElasticity<dim>::inverted() const
    {
      return inverted_message;
    }

    template class ImplicitElasticity<2>;
    template class ImplicitElasticity<3>;
  } // namespace fsi
} // namespace ifem
