// The block preconditioner of the fluid's Jacobian and its Schur
// complement approximations (block_preconditioner.h): Cahouet-Chabard
// (`Preconditioner = block`) and the pressure convection-diffusion
// approximation (`Preconditioner = pcd`); SIMPLE's is in simple_schur.cc.
#include <ifem/fluid/stabilization.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_index_access.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include "block_preconditioner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    void
    extract_block(const TrilinosWrappers::SparseMatrix &source,
                  const IndexSet                       &owned,
                  const BlockRange                     &rows,
                  const BlockRange                     &columns,
                  const MPI_Comm                        comm,
                  TrilinosWrappers::SparseMatrix       &block)
    {
      const IndexSet row_set    = owned.get_view(rows.begin, rows.end);
      const IndexSet column_set = owned.get_view(columns.begin, columns.end);
      const bool     diagonal   = rows.begin == columns.begin;
      std::vector<std::vector<types::global_dof_index>> entry_columns(
        row_set.n_elements());
      std::vector<std::vector<double>>  values(row_set.n_elements());
      TrilinosWrappers::SparsityPattern pattern(row_set, column_set, comm);
      // Epetra's local rows are the owned rows in ascending order, as the
      // elements of `row_set`. (deal.II's row iterators step onto the next
      // global row, which another rank may own.)
      const Epetra_CrsMatrix &matrix = source.trilinos_matrix();
      unsigned int            k      = 0;
      for (int local = 0; local < matrix.NumMyRows(); ++local)
        {
          const types::global_dof_index row
            = TrilinosWrappers::global_row_index(matrix, local);
          if (row < rows.begin || row >= rows.end)
            continue;
          int     n_entries = 0;
          double *entries   = nullptr;
          int    *indices   = nullptr;
          matrix.ExtractMyRowView(local, n_entries, entries, indices);
          for (int e = 0; e < n_entries; ++e)
            {
              const types::global_dof_index column
                = TrilinosWrappers::global_column_index(matrix, indices[e]);
              if (column >= columns.begin && column < columns.end
                  && (entries[e] != 0. || (diagonal && column == row)))
                {
                  entry_columns[k].push_back(column - columns.begin);
                  values[k].push_back(entries[e]);
                }
            }
          pattern.add_entries(row - rows.begin,
                              entry_columns[k].begin(),
                              entry_columns[k].end());
          ++k;
        }
      AssertThrow(k == row_set.n_elements(), ExcInternalError());
      pattern.compress();
      block.reinit(pattern);
      k = 0;
      for (const auto r : row_set)
        {
          block.set(r,
                    entry_columns[k].size(),
                    entry_columns[k].data(),
                    values[k].data(),
                    false);
          ++k;
        }
      block.compress(VectorOperation::insert);
    }


    namespace
    {
      /**
       * The mass that keeps a pressure Laplacian regular without a pressure
       * Dirichlet condition: 1e-2 / diam^2 of the mesh's bounding box, well
       * below the Laplacian's first nonzero eigenvalue.
       */
      template <int dim>
      double
      regularization_mass(const DoFHandler<dim> &dofs)
      {
        const MPI_Comm comm = dofs.get_communicator();
        Point<dim>     lower, upper;
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] = std::numeric_limits<double>::max();
            upper[d] = -std::numeric_limits<double>::max();
          }
        for (const auto &cell : dofs.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lower[d] = std::min(lower[d], cell->vertex(v)[d]);
                  upper[d] = std::max(upper[d], cell->vertex(v)[d]);
                }
        double diameter2 = 0.;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const double extent = Utilities::MPI::max(upper[d], comm)
                                  + Utilities::MPI::max(-lower[d], comm);
            diameter2 += extent * extent;
          }
        return 1e-2 / diameter2;
      }

      /**
       * @p constraints with the pressure DoFs of the inflow boundary set to
       * zero: the boundary faces through which @p state (ghosted) flows in,
       * int u.n < 0. Walls, lids and symmetry planes carry u.n = 0 and stay
       * out. All cells that are not artificial are visited, so that a DoF
       * on a partition boundary is constrained on every rank that sees it.
       */
      template <int dim>
      AffineConstraints<double>
      inflow_pressure_constraints(const DoFHandler<dim>           &dofs,
                                  const Mapping<dim>              &mapping,
                                  const AffineConstraints<double> &constraints,
                                  const TrilinosWrappers::MPI::Vector &state)
      {
        const IndexSet relevant = DoFTools::extract_locally_relevant_dofs(dofs);
        AffineConstraints<double>        dirichlet(relevant);
        const FiniteElement<dim>        &fe = dofs.get_fe();
        const QGauss<dim - 1>            quadrature(2);
        FEFaceValues<dim>                fe_values(mapping,
                                    fe,
                                    quadrature,
                                    update_values | update_normal_vectors
                                      | update_JxW_values);
        const FEValuesExtractors::Vector velocities(0);
        std::vector<Tensor<1, dim>>      u(quadrature.size());
        const auto add = [&](const types::global_dof_index i) {
          if (!constraints.is_constrained(i) && !dirichlet.is_constrained(i))
            dirichlet.add_line(i);
        };
        for (const auto &cell : dofs.active_cell_iterators())
          if (!cell->is_artificial() && cell->at_boundary())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  fe_values.reinit(cell, f);
                  fe_values[velocities].get_function_values(state, u);
                  double flux = 0., size = 0.;
                  for (unsigned int q = 0; q < quadrature.size(); ++q)
                    {
                      flux
                        += u[q] * fe_values.normal_vector(q) * fe_values.JxW(q);
                      size += u[q].norm() * fe_values.JxW(q);
                    }
                  if (flux < -1e-8 * size)
                    for (const unsigned int v : cell->face(f)->vertex_indices())
                      add(cell->face(f)->vertex_dof_index(v, dim));
                }
        dirichlet.close();
        dirichlet.merge(constraints,
                        AffineConstraints<double>::left_object_wins,
                        true);
        return dirichlet;
      }

      /** The pressure operators of the Schur approximations, each on the
          pressure block (numbered from 0). */
      struct PressureOperators
      {
        /** L_w: the Laplacian weighted by 1 + a tau_PSPG/rho (plus the
            regularization mass); M_w: the lumped mass weighted by
            1/(mu + rho tau_LSIC). */
        TrilinosWrappers::SparseMatrix weighted_laplace, weighted_mass;
        /** pcd only: A_p, the Laplacian with p = 0 at the inflow (plus the
            regularization mass); K_p = (rho u.grad p, q); M_p the lumped
            mass. */
        TrilinosWrappers::SparseMatrix laplace, convection, mass;
        /** pcd only: the owned inflow DoFs, positions in the block. */
        std::vector<unsigned int> inflow;
      };

      /** What assemble_pressure_operators() computes beyond L_w, M_w. */
      struct PressureOptions
      {
        bool   convection = false;
        double transient  = 0.;
        double tau_dt     = 0.;
      };

      template <int dim>
      PressureOperators
      assemble_pressure_operators(const DoFHandler<dim>           &dofs,
                                  const Mapping<dim>              &mapping,
                                  const AffineConstraints<double> &constraints,
                                  const TrilinosWrappers::MPI::Vector  &state,
                                  const NavierStokesParameters         &params,
                                  const TrilinosWrappers::SparseMatrix &pattern,
                                  const types::global_dof_index n_velocity,
                                  const PressureOptions        &options)
      {
        const MPI_Comm  comm           = dofs.get_communicator();
        const IndexSet &owned          = dofs.locally_owned_dofs();
        const double    regularization = regularization_mass(dofs);
        const AffineConstraints<double> inflow
          = options.convection
              ? inflow_pressure_constraints(dofs, mapping, constraints, state)
              : AffineConstraints<double>();

        // Full-size matrices with the Jacobian's pattern, whose pressure
        // blocks are then copied out.
        std::vector<TrilinosWrappers::SparseMatrix> full(
          options.convection ? 5 : 2);
        for (auto &m : full)
          {
            m.reinit(pattern);
            m = 0.;
          }
        const FiniteElement<dim>        &fe = dofs.get_fe();
        const QGauss<dim>                quadrature(fe.degree + 1);
        FEValues<dim>                    fe_values(mapping,
                                fe,
                                quadrature,
                                update_values | update_gradients
                                  | update_JxW_values);
        const FEValuesExtractors::Vector velocities(0);
        const unsigned int               n = fe.n_dofs_per_cell();
        std::vector<unsigned int>        p_dofs;
        for (unsigned int i = 0; i < n; ++i)
          if (fe.system_to_component_index(i).first == dim)
            p_dofs.push_back(i);
        std::vector<FullMatrix<double>>      cell(full.size(),
                                             FullMatrix<double>(n, n));
        std::vector<types::global_dof_index> indices(n);
        std::vector<Tensor<1, dim>>          u(quadrature.size());
        std::vector<double> phi(p_dofs.size()), advection(p_dofs.size());
        std::vector<Tensor<1, dim>> grad(p_dofs.size());
        const double                nu  = params.viscosity / params.density;
        const double                rho = params.density;
        for (const auto &c : dofs.active_cell_iterators())
          if (c->is_locally_owned())
            {
              fe_values.reinit(c);
              fe_values[velocities].get_function_values(state, u);
              for (auto &m : cell)
                m = 0;
              const double h = c->diameter() / std::sqrt(double(dim));
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                {
                  const double unorm = u[q].norm();
                  const double gamma = params.lsic ? params.lsic_factor * rho
                                                       * tau_lsic(unorm, h, nu)
                                                   : 0.;
                  const double tau   = params.pspg
                                         ? tau_supg(unorm,
                                                  h,
                                                  nu,
                                                  options.tau_dt,
                                                  params.tau_viscous_constant)
                                         : 0.;
                  const double w     = fe_values.JxW(q);
                  const double wl    = w * (1. + options.transient * tau / rho);
                  for (unsigned int k = 0; k < p_dofs.size(); ++k)
                    {
                      phi[k]       = fe_values.shape_value(p_dofs[k], q);
                      grad[k]      = fe_values.shape_grad(p_dofs[k], q);
                      advection[k] = u[q] * grad[k];
                    }
                  for (unsigned int a = 0; a < p_dofs.size(); ++a)
                    {
                      const unsigned int i = p_dofs[a];
                      for (unsigned int b = 0; b < p_dofs.size(); ++b)
                        {
                          const unsigned int j  = p_dofs[b];
                          const double       gg = grad[a] * grad[b];
                          const double mm = regularization * phi[a] * phi[b];
                          cell[0](i, j) += (gg * wl + mm * w);
                          if (!options.convection)
                            continue;
                          cell[2](i, j) += (gg + mm) * w;
                          cell[3](i, j) += rho * advection[b] * phi[a] * w;
                        }
                      // lumped: the pressure shape functions sum to 1
                      cell[1](i, i) += phi[a] * w / (params.viscosity + gamma);
                      if (options.convection)
                        cell[4](i, i) += phi[a] * w;
                    }
                }
              c->get_dof_indices(indices);
              for (unsigned int m = 0; m < full.size(); ++m)
                {
                  // A_p with p = 0 at the inflow
                  (m == 2 ? inflow : constraints)
                    .distribute_local_to_global(cell[m], indices, full[m]);
                }
            }
        for (auto &m : full)
          m.compress(VectorOperation::add);

        PressureOperators               operators;
        const types::global_dof_index   n_all = dofs.n_dofs();
        TrilinosWrappers::SparseMatrix *blocks[5]
          = {&operators.weighted_laplace,
             &operators.weighted_mass,
             &operators.laplace,
             &operators.convection,
             &operators.mass};
        for (unsigned int m = 0; m < full.size(); ++m)
          extract_block(full[m],
                        owned,
                        {n_velocity, n_all},
                        {n_velocity, n_all},
                        comm,
                        *blocks[m]);
        const IndexSet owned_p = owned.get_view(n_velocity, n_all);
        for (const auto g : owned_p)
          if (inflow.is_constrained(g + n_velocity)
              && !constraints.is_constrained(g + n_velocity))
            operators.inflow.push_back(owned_p.index_within_set(g));
        return operators;
      }

      /**
       * Cahouet-Chabard: with A ~ a M + mu K, a = rho a_0/dt, S^-1 ~ a
       * L_w^-1 + M_w^-1, where the viscosity is mu + rho tau_LSIC
       * (grad-div stabilization acts on div u as a viscosity does) in the
       * weighted pressure mass M_w, lumped (row sums; the diagonal of the
       * consistent Q1 mass, (2/3)^dim of them, would overweight mu M_w^-1
       * against the transient part: 1.51 against 1.24 growth per
       * refinement in the BDF2 cavity of tests/fluid/block_preconditioner.cc),
       * and L_w by an AMG V-cycle. L_w is the pressure Laplacian weighted by
       * 1 + a tau/rho (plus a small mass, as an outflow leaves it
       * singular): the PSPG block C = (tau/rho grad p, grad q) adds to B'
       * (aM)^-1 B ~ L_p / a, so that S ~ (1/a + tau/rho) L_p where the time
       * term dominates.
       */
      class CahouetChabard : public SchurApproximation
      {
      public:
        CahouetChabard(PressureOperators &operators, const double transient)
            : transient(transient)
            , weighted_laplace(std::move(operators.weighted_laplace))
            , weighted_mass(std::move(operators.weighted_mass))
        {
          if (transient > 0.)
            {
              TrilinosWrappers::PreconditionAMG::AdditionalData data;
              data.elliptic    = true;
              data.n_cycles    = 1;
              data.coarse_type = "Amesos-KLU";
              laplace_amg.initialize(weighted_laplace, data);
            }
          mass_jacobi.initialize(weighted_mass);
        }

        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const override
        {
          mass_jacobi.vmult(dst, src);
          if (transient > 0.)
            {
              if (tmp.size() != src.size())
                tmp.reinit(src, true);
              laplace_amg.vmult(tmp, src);
              dst.add(transient, tmp);
            }
        }

      private:
        const double                          transient;
        TrilinosWrappers::SparseMatrix        weighted_laplace, weighted_mass;
        TrilinosWrappers::PreconditionAMG     laplace_amg;
        TrilinosWrappers::PreconditionJacobi  mass_jacobi;
        mutable TrilinosWrappers::MPI::Vector tmp;
      };

      /**
       * Pressure convection-diffusion (Kay, Loghin, Wathen 2002; Elman,
       * Silvester, Wathen 2014, section 9.2), in the order S^-1 ~ M_p^-1
       * F_p A_p^-1 with F_p = a M_p + (mu + rho tau_LSIC) A_p + K_p:
       *   S^-1 ~ a A_p^-1 + (mu + rho tau_LSIC) M_p^-1 + M_p^-1 K_p A_p^-1.
       * The first two terms are the Cahouet-Chabard approximation (with
       * its PSPG weight and lumped masses); the third is the convection
       * that it leaves out, K_p = (rho u.grad p, q) at the Newton state. In
       * K_p A_p^-1 the Laplacian A_p carries p = 0 on the inflow boundary
       * and Neumann conditions elsewhere (Elman, Tuminaro 2009; FENaPack's
       * BRM1): with the velocity prescribed there, S acts like a Dirichlet
       * operator at the inflow, and the diffusion of F_p and A_p cancel
       * exactly, so that F_p needs no boundary term of its own.
       */
      class PressureConvectionDiffusion : public SchurApproximation
      {
      public:
        PressureConvectionDiffusion(PressureOperators &operators,
                                    const double       transient)
            : cahouet_chabard(operators, transient)
            , laplace(std::move(operators.laplace))
            , convection(std::move(operators.convection))
            , inflow(std::move(operators.inflow))
        {
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic    = true;
          data.n_cycles    = 1;
          data.coarse_type = "Amesos-KLU";
          laplace_amg.initialize(laplace, data);
          const TrilinosWrappers::SparseMatrix &mass = operators.mass;
          inverse_mass.reinit(mass.locally_owned_range_indices(),
                              mass.get_mpi_communicator());
          for (const auto r : mass.locally_owned_range_indices())
            inverse_mass(r) = 1. / mass.diag_element(r);
          inverse_mass.compress(VectorOperation::insert);
        }

        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const override
        {
          cahouet_chabard.vmult(dst, src);
          if (r.size() != src.size())
            {
              r.reinit(src, true);
              t.reinit(src, true);
              s.reinit(src, true);
            }
          r = src;
          for (const unsigned int i : inflow)
            r.begin()[i] = 0.;
          laplace_amg.vmult(t, r);
          for (const unsigned int i : inflow)
            t.begin()[i] = 0.;
          convection.vmult(s, t);
          s.scale(inverse_mass);
          dst += s;
        }

      private:
        CahouetChabard                        cahouet_chabard;
        TrilinosWrappers::SparseMatrix        laplace, convection;
        const std::vector<unsigned int>       inflow;
        TrilinosWrappers::PreconditionAMG     laplace_amg;
        TrilinosWrappers::MPI::Vector         inverse_mass;
        mutable TrilinosWrappers::MPI::Vector r, t, s;
      };
    } // namespace

    template <int dim>
    BlockSchurPreconditioner<dim>::BlockSchurPreconditioner(
      const TrilinosWrappers::SparseMatrix &jacobian,
      const DoFHandler<dim>                &dofs,
      const Mapping<dim>                   &mapping,
      const AffineConstraints<double>      &constraints,
      const TrilinosWrappers::MPI::Vector  &state,
      const NavierStokesParameters         &params,
      const double                          transient_coefficient,
      const double                          tau_dt)
        : jacobian(jacobian)
    {
      const MPI_Comm            comm  = dofs.get_communicator();
      const IndexSet           &owned = dofs.locally_owned_dofs();
      std::vector<unsigned int> velocity_pressure(dim + 1, 0);
      velocity_pressure[dim] = 1;
      const std::vector<types::global_dof_index> per_block
        = DoFTools::count_dofs_per_fe_component(dofs, false, velocity_pressure);
      const types::global_dof_index n_velocity = per_block[0];
      const types::global_dof_index n_all      = dofs.n_dofs();
      n_owned_velocity = owned.get_view(0, n_velocity).n_elements();

      extract_block(jacobian,
                    owned,
                    {0, n_velocity},
                    {0, n_velocity},
                    comm,
                    velocity_block);
      {
        const FEValuesExtractors::Vector velocities(0);
        std::vector<std::vector<bool>>   modes;
        DoFTools::extract_constant_modes(dofs,
                                         dofs.get_fe().component_mask(
                                           velocities),
                                         modes);
        // Three ILU sweeps instead of the monolithic AMG's two: on DFG
        // 2D-2 at level 4 (56k velocity DoFs) they halve the FGMRES
        // iterations (134.6 to 64.5 per Newton step with `simple`; 47.6
        // with an exact velocity solve), below it they change nothing.
        TrilinosWrappers::PreconditionAMG::AdditionalData data
          = fluid_amg_data(modes);
        data.smoother_sweeps = 3;
        velocity_amg.initialize(velocity_block, data);
      }

      if (params.preconditioner
          == NavierStokesParameters::Preconditioner::simple)
        schur = make_simple_schur(jacobian,
                                  velocity_block,
                                  owned,
                                  {0, n_velocity},
                                  {n_velocity, n_all},
                                  comm);
      else
        {
          PressureOptions options;
          options.transient  = transient_coefficient;
          options.tau_dt     = tau_dt;
          options.convection = params.preconditioner
                               == NavierStokesParameters::Preconditioner::pcd;
          PressureOperators operators = assemble_pressure_operators(dofs,
                                                                    mapping,
                                                                    constraints,
                                                                    state,
                                                                    params,
                                                                    jacobian,
                                                                    n_velocity,
                                                                    options);
          if (options.convection)
            schur = std::make_unique<PressureConvectionDiffusion>(
              operators,
              transient_coefficient);
          else
            schur = std::make_unique<CahouetChabard>(operators,
                                                     transient_coefficient);
        }

      const IndexSet owned_u = owned.get_view(0, n_velocity);
      const IndexSet owned_p = owned.get_view(n_velocity, n_all);
      r_u.reinit(owned_u, comm);
      z_u.reinit(owned_u, comm);
      r_p.reinit(owned_p, comm);
      z_p.reinit(owned_p, comm);
      full.reinit(owned, comm);
      full_product.reinit(owned, comm);
    }

    template <int dim>
    BlockSchurPreconditioner<dim>::~BlockSchurPreconditioner() = default;

    template <int dim>
    void
    BlockSchurPreconditioner<dim>::vmult(
      TrilinosWrappers::MPI::Vector       &dst,
      const TrilinosWrappers::MPI::Vector &src) const
    {
      // The local elements: the owned velocity DoFs first, then the owned
      // pressure DoFs, each ascending as in the block vectors.
      std::copy(src.begin(), src.begin() + n_owned_velocity, r_u.begin());
      std::copy(src.begin() + n_owned_velocity, src.end(), r_p.begin());

      schur->vmult(z_p, r_p);

      full = 0.;
      std::copy(z_p.begin(), z_p.end(), full.begin() + n_owned_velocity);
      jacobian.vmult(full_product, full);
      for (std::size_t i = 0; i < n_owned_velocity; ++i)
        r_u.begin()[i] -= full_product.begin()[i];
      velocity_amg.vmult(z_u, r_u);

      std::copy(z_u.begin(), z_u.end(), dst.begin());
      std::copy(z_p.begin(), z_p.end(), dst.begin() + n_owned_velocity);
    }

    template class BlockSchurPreconditioner<2>;
    template class BlockSchurPreconditioner<3>;
  } // namespace fluid
} // namespace ifem
