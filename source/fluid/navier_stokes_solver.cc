// NavierStokes: Newton with its line search, the linear solvers, the
// steady solve and the time step (advance, resolve).
#include <ifem/base/exceptions.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/stabilization.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_index_access.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      /**
       * The diagonal block [begin, end) x [begin, end) of @p source (DoFs
       * numbered block-wise) as a matrix of its own, numbered from 0; the
       * zeros of the pattern are left out, the diagonal is kept.
       */
      void
      extract_diagonal_block(const TrilinosWrappers::SparseMatrix &source,
                             const IndexSet                       &owned,
                             const types::global_dof_index         begin,
                             const types::global_dof_index         end,
                             const MPI_Comm                        comm,
                             TrilinosWrappers::SparseMatrix       &block)
      {
        const IndexSet rows = owned.get_view(begin, end);
        std::vector<std::vector<types::global_dof_index>> columns(
          rows.n_elements());
        std::vector<std::vector<double>>  values(rows.n_elements());
        TrilinosWrappers::SparsityPattern pattern(rows, rows, comm);
        // Epetra's local rows are the owned rows in ascending order, as
        // the elements of `rows`. (deal.II's row iterators step onto the
        // next global row, which another rank may own.)
        const Epetra_CrsMatrix &matrix = source.trilinos_matrix();
        unsigned int            k      = 0;
        for (int local = 0; local < matrix.NumMyRows(); ++local)
          {
            const types::global_dof_index row
              = TrilinosWrappers::global_row_index(matrix, local);
            if (row < begin || row >= end)
              continue;
            int     n_entries = 0;
            double *entries   = nullptr;
            int    *indices   = nullptr;
            matrix.ExtractMyRowView(local, n_entries, entries, indices);
            for (int e = 0; e < n_entries; ++e)
              {
                const types::global_dof_index column
                  = TrilinosWrappers::global_column_index(matrix, indices[e]);
                if (column >= begin && column < end
                    && (entries[e] != 0. || column == row))
                  {
                    columns[k].push_back(column - begin);
                    values[k].push_back(entries[e]);
                  }
              }
            pattern.add_entries(row - begin,
                                columns[k].begin(),
                                columns[k].end());
            ++k;
          }
        AssertThrow(k == rows.n_elements(), ExcInternalError());
        pattern.compress();
        block.reinit(pattern);
        k = 0;
        for (const auto r : rows)
          {
            block.set(r,
                      columns[k].size(),
                      columns[k].data(),
                      values[k].data(),
                      false);
            ++k;
          }
        block.compress(VectorOperation::insert);
      }

      /**
       * The SolverFailure of a Krylov solve that did not reach its tolerance:
       * the Newton step is not taken, and the message holds the residual
       * history (every tenth iteration and the last) so that a stall, a
       * slow decrease and a breakdown can be told apart.
       */
      [[noreturn]] void
      throw_linear_failure(const std::string   &method,
                           const SolverControl &control)
      {
        std::ostringstream os;
        os << "Linear solver: " << method << " did not reach the tolerance "
           << control.tolerance() << " in " << control.last_step()
           << " iterations (Linear solver/Max iterations = "
           << control.max_steps() << "; the residual was "
           << control.last_value() << "). Residual history:";
        const std::vector<double> &history = control.get_history_data();
        for (std::size_t k = 0; k < history.size(); ++k)
          if (k % 10 == 0 || k + 1 == history.size())
            os << " " << k << ": " << history[k];
        os << ". Try a stronger Linear solver/Preconditioner, more Max "
              "iterations or a smaller time step.";
        throw SolverFailure(os.str());
      }
    } // namespace

    /**
     * The block upper-triangular preconditioner P = [A B; 0 S] of the
     * Jacobian J = [A B; B' C] (velocity first), applied with FGMRES:
     * P^-1 r = (A^-1 (r_u - B z_p), z_p), z_p = S^-1 r_p. A^-1 is one ML
     * AMG V-cycle on the velocity block (constant modes per component).
     * The Schur complement S = C - B' A^-1 B is approximated after Cahouet
     * and Chabard: with A ~ a M + mu K, a = rho a_0/dt, S^-1 ~ a L_w^-1 +
     * mu M_p^-1, where the viscosity is mu + rho tau_LSIC (grad-div
     * stabilization acts on div u as a viscosity does) in a weighted
     * pressure mass M_w, lumped (row sums; the diagonal of the consistent
     * Q1 mass, (2/3)^dim of them, would overweight mu M_w^-1 against the
     * transient part: 1.51 against 1.24 growth per refinement in the BDF2
     * cavity of tests/fluid/block_preconditioner.cc), and L_w by an AMG
     * V-cycle. L_w is the pressure Laplacian weighted by 1 + a tau/rho
     * (plus a small mass, as an outflow leaves it singular): the PSPG block
     * C = (tau/rho grad p, grad q) adds to B' (aM)^-1 B ~ L_p / a, so that
     * S ~ (1/a + tau/rho) L_p where the time term dominates.
     */
    template <int dim>
    class BlockSchurPreconditioner
    {
    public:
      /** Builds the blocks from @p jacobian (kept by reference) and the
          pressure operators at @p state (ghosted); @p transient_coefficient
          is a = rho a_0/dt (0: steady), @p tau_dt the dt of tau_PSPG (0:
          without its time term). */
      BlockSchurPreconditioner(const TrilinosWrappers::SparseMatrix &jacobian,
                               const DoFHandler<dim>                &dofs,
                               const Mapping<dim>                   &mapping,
                               const AffineConstraints<double>     &constraints,
                               const TrilinosWrappers::MPI::Vector &state,
                               const NavierStokesParameters        &params,
                               const double transient_coefficient,
                               const double tau_dt);

      void
      vmult(TrilinosWrappers::MPI::Vector       &dst,
            const TrilinosWrappers::MPI::Vector &src) const;

    private:
      void
      assemble_pressure_operators(const DoFHandler<dim>           &dofs,
                                  const Mapping<dim>              &mapping,
                                  const AffineConstraints<double> &constraints,
                                  const TrilinosWrappers::MPI::Vector &state,
                                  const NavierStokesParameters        &params,
                                  TrilinosWrappers::SparseMatrix      &laplace,
                                  TrilinosWrappers::SparseMatrix &mass) const;

      const TrilinosWrappers::SparseMatrix &jacobian;
      const double                          transient;
      const double                          tau_dt;
      types::global_dof_index               n_velocity       = 0;
      std::size_t                           n_owned_velocity = 0;
      TrilinosWrappers::SparseMatrix        velocity_block;
      TrilinosWrappers::SparseMatrix        pressure_laplace;
      TrilinosWrappers::SparseMatrix        pressure_mass;
      TrilinosWrappers::PreconditionAMG     velocity_amg;
      TrilinosWrappers::PreconditionAMG     laplace_amg;
      TrilinosWrappers::PreconditionJacobi  mass_jacobi;
      mutable TrilinosWrappers::MPI::Vector r_u, z_u, r_p, z_p, t_p, full,
        full_product;
    };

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
        , transient(transient_coefficient)
        , tau_dt(tau_dt)
    {
      const MPI_Comm            comm  = dofs.get_communicator();
      const IndexSet           &owned = dofs.locally_owned_dofs();
      std::vector<unsigned int> velocity_pressure(dim + 1, 0);
      velocity_pressure[dim] = 1;
      const std::vector<types::global_dof_index> per_block
        = DoFTools::count_dofs_per_fe_component(dofs, false, velocity_pressure);
      n_velocity                          = per_block[0];
      const types::global_dof_index n_all = dofs.n_dofs();
      n_owned_velocity = owned.get_view(0, n_velocity).n_elements();

      extract_diagonal_block(jacobian,
                             owned,
                             0,
                             n_velocity,
                             comm,
                             velocity_block);
      {
        const FEValuesExtractors::Vector velocities(0);
        std::vector<std::vector<bool>>   modes;
        DoFTools::extract_constant_modes(dofs,
                                         dofs.get_fe().component_mask(
                                           velocities),
                                         modes);
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = false;
        data.higher_order_elements = false;
        data.n_cycles              = 1;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 1e-4;
        data.smoother_type         = "ILU";
        data.coarse_type           = "Amesos-KLU";
        data.constant_modes        = modes;
        velocity_amg.initialize(velocity_block, data);
      }

      {
        TrilinosWrappers::SparseMatrix laplace, mass;
        laplace.reinit(jacobian);
        mass.reinit(jacobian);
        laplace = 0.;
        mass    = 0.;
        assemble_pressure_operators(dofs,
                                    mapping,
                                    constraints,
                                    state,
                                    params,
                                    laplace,
                                    mass);
        extract_diagonal_block(laplace,
                               owned,
                               n_velocity,
                               n_all,
                               comm,
                               pressure_laplace);
        extract_diagonal_block(mass,
                               owned,
                               n_velocity,
                               n_all,
                               comm,
                               pressure_mass);
      }
      if (transient > 0.)
        {
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic    = true;
          data.n_cycles    = 1;
          data.coarse_type = "Amesos-KLU";
          laplace_amg.initialize(pressure_laplace, data);
        }
      mass_jacobi.initialize(pressure_mass);

      const IndexSet owned_u = owned.get_view(0, n_velocity);
      const IndexSet owned_p = owned.get_view(n_velocity, n_all);
      r_u.reinit(owned_u, comm);
      z_u.reinit(owned_u, comm);
      r_p.reinit(owned_p, comm);
      z_p.reinit(owned_p, comm);
      t_p.reinit(owned_p, comm);
      full.reinit(owned, comm);
      full_product.reinit(owned, comm);
    }

    template <int dim>
    void
    BlockSchurPreconditioner<dim>::assemble_pressure_operators(
      const DoFHandler<dim>               &dofs,
      const Mapping<dim>                  &mapping,
      const AffineConstraints<double>     &constraints,
      const TrilinosWrappers::MPI::Vector &state,
      const NavierStokesParameters        &params,
      TrilinosWrappers::SparseMatrix      &laplace,
      TrilinosWrappers::SparseMatrix      &mass) const
    {
      const MPI_Comm comm = dofs.get_communicator();
      // The mass that keeps L_p regular without a pressure Dirichlet
      // condition: 1e-2 / diam^2, well below L_p's first eigenvalue.
      Point<dim> lower, upper;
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
      const double regularization = 1e-2 / diameter2;

      const FiniteElement<dim>            &fe = dofs.get_fe();
      const QGauss<dim>                    quadrature(fe.degree + 1);
      FEValues<dim>                        fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients
                                | update_JxW_values);
      const FEValuesExtractors::Vector     velocities(0);
      const FEValuesExtractors::Scalar     pressure(dim);
      const unsigned int                   n = fe.n_dofs_per_cell();
      FullMatrix<double>                   cell_laplace(n, n), cell_mass(n, n);
      std::vector<types::global_dof_index> indices(n);
      std::vector<Tensor<1, dim>>          u(quadrature.size());
      const double nu = params.viscosity / params.density;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[velocities].get_function_values(state, u);
            cell_laplace   = 0;
            cell_mass      = 0;
            const double h = cell->diameter() / std::sqrt(double(dim));
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const double gamma = params.lsic
                                       ? params.lsic_factor * params.density
                                           * tau_lsic(u[q].norm(), h, nu)
                                       : 0.;
                const double w     = fe_values.JxW(q);
                const double tau   = params.pspg
                                       ? tau_supg(u[q].norm(),
                                                h,
                                                nu,
                                                tau_dt,
                                                params.tau_viscous_constant)
                                       : 0.;
                const double wl = w * (1. + transient * tau / params.density);
                const double wm = w / (params.viscosity + gamma);
                for (unsigned int i = 0; i < n; ++i)
                  {
                    if (fe.system_to_component_index(i).first != dim)
                      continue;
                    const double phi_i = fe_values[pressure].value(i, q);
                    const Tensor<1, dim> grad_i
                      = fe_values[pressure].gradient(i, q);
                    for (unsigned int j = 0; j < n; ++j)
                      {
                        if (fe.system_to_component_index(j).first != dim)
                          continue;
                        const double phi_j = fe_values[pressure].value(j, q);
                        cell_laplace(i, j)
                          += grad_i * fe_values[pressure].gradient(j, q) * wl
                             + regularization * phi_i * phi_j * w;
                      }
                    // lumped: the pressure shape functions sum to 1
                    cell_mass(i, i) += phi_i * wm;
                  }
              }
            cell->get_dof_indices(indices);
            constraints.distribute_local_to_global(cell_laplace,
                                                   indices,
                                                   laplace);
            constraints.distribute_local_to_global(cell_mass, indices, mass);
          }
      laplace.compress(VectorOperation::add);
      mass.compress(VectorOperation::add);
    }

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

      mass_jacobi.vmult(z_p, r_p);
      if (transient > 0.)
        {
          laplace_amg.vmult(t_p, r_p);
          z_p.add(transient, t_p);
        }

      full = 0.;
      std::copy(z_p.begin(), z_p.end(), full.begin() + n_owned_velocity);
      jacobian.vmult(full_product, full);
      for (std::size_t i = 0; i < n_owned_velocity; ++i)
        r_u.begin()[i] -= full_product.begin()[i];
      velocity_amg.vmult(z_u, r_u);

      std::copy(z_u.begin(), z_u.end(), dst.begin());
      std::copy(z_p.begin(), z_p.end(), dst.begin() + n_owned_velocity);
    }

    template <int dim>
    unsigned int
    NavierStokes<dim>::solve_linear(TrilinosWrappers::MPI::Vector       &update,
                                    const TrilinosWrappers::MPI::Vector &rhs,
                                    const bool new_matrix)
    {
      TimerOutput::Scope scope(timer, "linear solve");
      update   = 0;
      using LS = NavierStokesParameters::LinearSolver;
      if (params.linear_solver == LS::direct)
        {
          // The factorization is kept, so that a reused Jacobian costs
          // only the forward and backward substitution.
          if (new_matrix || !direct_solver)
            {
              direct_solver.reset();
              direct_control = std::make_unique<SolverControl>(1, 0);
              TrilinosWrappers::SolverDirect::AdditionalData data(
                false,
                params.direct_solver_type);
              direct_solver = std::make_unique<TrilinosWrappers::SolverDirect>(
                *direct_control,
                data);
              Timer factorization;
              direct_solver->initialize(system_matrix);
              if (params.verbose)
                pcout << "    direct: " << system_matrix.m() << " rows, nnz "
                      << system_matrix.n_nonzero_elements()
                      << ", factorization " << factorization.wall_time() << " s"
                      << std::endl;
            }
          Timer substitution;
          direct_solver->solve(update, rhs);
          if (params.verbose)
            pcout << "    direct: solve " << substitution.wall_time() << " s"
                  << std::endl;
          return 0;
        }

      SolverControl control(params.linear_max_iterations,
                            std::max(params.linear_tolerance * rhs.l2_norm(),
                                     1e-15));
      control.enable_history_data();
      if (params.preconditioner
          == NavierStokesParameters::Preconditioner::block)
        {
          if (new_matrix || !block_preconditioner)
            {
              block_preconditioner.reset();
              const double a
                = bdf_dt > 0. ? params.density * bdf[0] / bdf_dt : 0.;
              block_preconditioner
                = std::make_shared<BlockSchurPreconditioner<dim>>(
                  system_matrix,
                  dof_handler,
                  mapping,
                  zero_constraints,
                  solution,
                  params,
                  a,
                  bdf_dt > 0. && params.tau_time_term ? bdf_dt : 0.);
            }
          SolverFGMRES<TrilinosWrappers::MPI::Vector> fgmres(
            control,
            typename SolverFGMRES<TrilinosWrappers::MPI::Vector>::
              AdditionalData(params.gmres_restart));
          try
            {
              fgmres.solve(system_matrix, update, rhs, *block_preconditioner);
            }
          catch (const SolverControl::NoConvergence &)
            {
              throw_linear_failure("FGMRES with the block preconditioner",
                                   control);
            }
          return control.last_step();
        }
      SolverGMRES<TrilinosWrappers::MPI::Vector> gmres(
        control,
        typename SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(
          params.gmres_restart));
      if (new_matrix || !preconditioner)
        {
          preconditioner.reset();
          if (params.preconditioner
              == NavierStokesParameters::Preconditioner::amg)
            {
              auto amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
              TrilinosWrappers::PreconditionAMG::AdditionalData data;
              data.elliptic              = false;
              data.higher_order_elements = false;
              data.n_cycles              = 1;
              data.smoother_sweeps       = 2;
              data.aggregation_threshold = 1e-4;
              data.smoother_type         = "ILU";
              data.coarse_type           = "Amesos-KLU";
              std::vector<std::vector<bool>> constant_modes;
              DoFTools::extract_constant_modes(dof_handler,
                                               ComponentMask(dim + 1, true),
                                               constant_modes);
              data.constant_modes = constant_modes;
              amg->initialize(system_matrix, data);
              preconditioner = std::move(amg);
            }
          else
            {
              auto ilu = std::make_unique<TrilinosWrappers::PreconditionILU>();
              TrilinosWrappers::PreconditionILU::AdditionalData
                data(params.ilu_fill, 1e-12, 1.0, 0);
              ilu->initialize(system_matrix, data);
              preconditioner = std::move(ilu);
            }
        }
      try
        {
          gmres.solve(system_matrix, update, rhs, *preconditioner);
        }
      catch (const SolverControl::NoConvergence &)
        {
          throw_linear_failure(
            params.preconditioner == NavierStokesParameters::Preconditioner::amg
              ? "GMRES with AMG"
              : "GMRES with ILU",
            control);
        }
      return control.last_step();
    }

    template <int dim>
    typename NavierStokes<dim>::LineSearch
    NavierStokes<dim>::line_search(const TrilinosWrappers::MPI::Vector &present,
                                   const TrilinosWrappers::MPI::Vector &update,
                                   const double residual,
                                   const TrilinosWrappers::MPI::Vector *stab,
                                   TrilinosWrappers::MPI::Vector       &trial)
    {
      TrilinosWrappers::MPI::Vector ghosted(owned_dofs, relevant_dofs, comm);
      LineSearch                    ls;
      double                        best_alpha = 0.;
      double best_residual = std::numeric_limits<double>::infinity();
      for (unsigned int k = 0;; ++k)
        {
          trial = present;
          trial.add(ls.alpha, update);
          ghosted = trial;
          assemble(ghosted, false, stab);
          ls.residual = system_rhs.l2_norm();
          if (ls.residual < best_residual)
            {
              best_residual = ls.residual;
              best_alpha    = ls.alpha;
            }
          if (!params.line_search
              || ls.residual < (1. - 1e-4 * ls.alpha) * residual || k >= 8)
            break;
          ls.alpha *= 0.5;
        }
      ls.best_alpha    = best_alpha;
      ls.best_residual = best_residual;
      if (params.line_search
          && !(ls.residual < (1. - 1e-4 * ls.alpha) * residual))
        {
          // No sufficient decrease in 8 halvings: never accept an increase
          // of the residual. Keep the best trial if it still decreases it;
          // otherwise the caller decides.
          if (best_residual < residual)
            {
              if (best_alpha != ls.alpha)
                {
                  ls.alpha = best_alpha;
                  trial    = present;
                  trial.add(ls.alpha, update);
                  ghosted = trial;
                  assemble(ghosted, false, stab);
                  ls.residual = system_rhs.l2_norm();
                }
            }
          else
            ls.no_decrease = true;
        }
      return ls;
    }

    template <int dim>
    SolveInfo
    NavierStokes<dim>::newton(const std::string &what)
    {
      SolveInfo                     info;
      TrilinosWrappers::MPI::Vector present(owned_dofs, comm);
      TrilinosWrappers::MPI::Vector update(owned_dofs, comm);
      TrilinosWrappers::MPI::Vector trial(owned_dofs, comm);

      present = solution;
      constraints.distribute(present);
      solution = present;

      // With `Jacobian reuse`, the last Jacobian (and its factorization)
      // is kept while Newton contracts fast enough; it must have been
      // assembled with the present BDF coefficients and mesh.
      const TrilinosWrappers::MPI::Vector *stab
        = use_stabilization_state ? &stabilization_state : nullptr;
      const bool                  reuse   = params.jacobian_reuse > 0.;
      const std::array<double, 4> bdf_now = {{bdf[0], bdf[1], bdf[2], bdf_dt}};
      bool need_jacobian = !reuse || !jacobian_valid || jacobian_bdf != bdf_now;
      assemble(solution, need_jacobian, stab);
      bool fresh = need_jacobian;
      if (need_jacobian)
        {
          jacobian_valid = true;
          jacobian_bdf   = bdf_now;
        }
      // (A rejected old Jacobian below leaves the state, and so `solution`,
      // unchanged; the loop then assembles a new one there.)
      double residual       = system_rhs.l2_norm();
      info.initial_residual = residual;
      const double tolerance
        = std::max(params.newton_tolerance,
                   params.newton_relative_tolerance * residual);
      if (params.verbose)
        pcout << "    Newton 0: residual " << residual << std::endl;

      while (residual > tolerance || !std::isfinite(residual))
        {
          if (info.newton_iterations >= params.newton_max_iterations
              || !std::isfinite(residual))
            {
              std::ostringstream os;
              os << what << ": Newton did not converge in "
                 << info.newton_iterations << " iterations (residual "
                 << residual << ", tolerance " << tolerance
                 << "). Try a smaller time step, a ramp of the boundary "
                    "data, or more Nonlinear solver/Max iterations.";
              throw SolverFailure(os.str());
            }
          if (info.newton_iterations > 0 && need_jacobian && !fresh)
            {
              assemble(solution, true, stab);
              fresh          = true;
              jacobian_valid = true;
            }
          info.linear_iterations += solve_linear(update, system_rhs, fresh);
          zero_constraints.distribute(update);
          const bool fresh_jacobian = fresh;
          fresh                     = false;

          const LineSearch ls
            = line_search(present, update, residual, stab, trial);
          if (ls.no_decrease && fresh_jacobian && !freeze_tau
              && params.tau_derivative
                   != NavierStokesParameters::TauDerivative::none)
            {
              // Far from the solution the d tau / d u terms can spoil the
              // direction: through the flow-direction length h = 2|u| /
              // sum |u.grad N|, tau and its derivative vary like 1/|u|^2
              // where the flow starts from rest. One step with tau frozen
              // (a Picard step in tau), then the exact Jacobian again.
              freeze_tau = true;
              assemble(solution, true, stab);
              fresh          = true;
              jacobian_valid = true;
              if (params.verbose)
                pcout << "    Newton " << info.newton_iterations + 1
                      << ": no descent with d tau/du, one step with tau "
                         "frozen"
                      << std::endl;
              continue;
            }
          if (ls.no_decrease && fresh_jacobian)
            {
              // (an old Jacobian is replaced below)
              std::ostringstream os;
              os << what << ": the Newton line search found no decrease "
                 << "of the residual " << residual << " in 8 halvings "
                 << "of the step (smallest " << ls.best_residual
                 << " at step length " << ls.best_alpha << ", Newton "
                 << "iteration " << info.newton_iterations + 1
                 << "). The Jacobian does not fit the residual or the "
                    "state is too far from a solution: try a smaller "
                    "time step or a ramp of the boundary data.";
              throw SolverFailure(os.str());
            }
          ++info.newton_iterations;
          if (reuse)
            {
              // An old Jacobian that does not give a descent is replaced
              // before the step is taken.
              if (!fresh_jacobian && !(ls.residual < residual))
                {
                  need_jacobian = true;
                  if (params.verbose)
                    pcout << "    Newton " << info.newton_iterations
                          << ": old Jacobian rejected (residual " << ls.residual
                          << ")" << std::endl;
                  continue;
                }
              need_jacobian = ls.alpha < 1.
                              || ls.residual > params.jacobian_reuse * residual;
            }
          freeze_tau = false;
          present    = trial;
          solution   = present;
          residual   = ls.residual;
          if (params.verbose)
            pcout << "    Newton " << info.newton_iterations << ": residual "
                  << residual << ", step " << ls.alpha << std::endl;
        }
      info.final_residual = residual;
      return info;
    }

    template <int dim>
    SolveInfo
    NavierStokes<dim>::solve_steady()
    {
      bdf        = {{0., 0., 0.}};
      bdf_dt     = 0;
      resolvable = false;
      make_constraints(current_time);
      use_stabilization_state = false;
      const SolveInfo info    = newton("steady solve");
      time_derivative         = 0;
      return info;
    }

    template <int dim>
    SolveInfo
    NavierStokes<dim>::advance()
    {
      if (params.time.is_steady())
        throw InputError("Time stepping/Scheme = steady: NavierStokes::"
                         "advance() needs bdf1 or bdf2");
      begin_time_step();
      return solve_time_step(time_step_name());
    }

    template <int dim>
    SolveInfo
    NavierStokes<dim>::resolve()
    {
      AssertThrow(resolvable,
                  ExcMessage("NavierStokes::resolve() needs a time step "
                             "that advance() took (not undone by setup(), "
                             "load(), refine_flagged_cells(), solve_steady() "
                             "or a failed solve)"));
      return solve_time_step(time_step_name() + ", re-solve");
    }

    template <int dim>
    std::string
    NavierStokes<dim>::time_step_name() const
    {
      return "time step " + std::to_string(current_step)
             + " (t = " + Utilities::to_string(current_time) + ")";
    }

    template <int dim>
    void
    NavierStokes<dim>::begin_time_step()
    {
      resolvable                 = false;
      step_start_older_solution  = older_solution;
      step_start_time_derivative = time_derivative;
      step_start_bdf             = bdf;
      step_start_time            = current_time;
      // The size of the last step: it differs from dt only after a
      // restart with another Time step (load(prefix, true)).
      const double dt_last = bdf_dt > 0. ? bdf_dt : params.time.dt;
      step_start_bdf_dt    = dt_last;
      const double w       = params.time.dt / dt_last;
      older_solution       = old_solution;
      old_solution         = solution;
      ++current_step;
      current_time += params.time.dt;
      bdf = params.time.bdf_coefficients(current_step);
      if (bdf[2] != 0. && w != 1.)
        bdf = TimeStepping::bdf2_coefficients(params.time.dt, dt_last);
      bdf_dt = params.time.dt;
      make_constraints(current_time);
      // Start Newton from the linear extrapolation u^n + w (u^n - u^{n-1})
      // (2 u^n - u^{n-1} for equal steps), second-order close to the new
      // solution.
      if (current_step >= 2)
        {
          TrilinosWrappers::MPI::Vector guess(owned_dofs, comm),
            tmp(owned_dofs, comm);
          guess = old_solution;
          guess *= 1. + w;
          tmp = older_solution;
          guess.add(-w, tmp);
          solution = guess;
        }
      use_stabilization_state = params.tau_extrapolated;
      if (use_stabilization_state)
        {
          // The extrapolation: the Newton start above (u^n in step 1). It
          // stays for every solve of this step (resolve()).
          stabilization_state.reinit(owned_dofs, relevant_dofs, comm);
          stabilization_state = current_step >= 2 ? solution : old_solution;
        }
    }

    template <int dim>
    SolveInfo
    NavierStokes<dim>::solve_time_step(const std::string &what)
    {
      try
        {
          const SolveInfo info = newton(what);
          compute_time_derivative();
          resolvable = true;
          return info;
        }
      catch (const SolverFailure &)
        {
          // Back to the last good state, so the caller can write it.
          roll_back_time_step();
          throw;
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::compute_time_derivative()
    {
      TrilinosWrappers::MPI::Vector dudt(owned_dofs, comm),
        tmp(owned_dofs, comm);
      dudt = solution;
      dudt *= bdf[0] / bdf_dt;
      tmp = old_solution;
      dudt.add(bdf[1] / bdf_dt, tmp);
      tmp = older_solution;
      dudt.add(bdf[2] / bdf_dt, tmp);
      time_derivative = dudt;
    }

    template <int dim>
    void
    NavierStokes<dim>::roll_back_time_step()
    {
      resolvable      = false;
      solution        = old_solution;
      old_solution    = older_solution;
      older_solution  = step_start_older_solution;
      time_derivative = step_start_time_derivative;
      bdf             = step_start_bdf;
      bdf_dt          = step_start_bdf_dt;
      --current_step;
      current_time = step_start_time;
      make_constraints(current_time);
    }

#define IFEM_INSTANTIATE(dim)                                                   \
  template class BlockSchurPreconditioner<dim>;                                 \
  template unsigned int NavierStokes<dim>::solve_linear(                        \
    TrilinosWrappers::MPI::Vector &,                                            \
    const TrilinosWrappers::MPI::Vector &,                                      \
    const bool);                                                                \
  template typename NavierStokes<dim>::LineSearch                               \
  NavierStokes<dim>::line_search(const TrilinosWrappers::MPI::Vector &,         \
                                 const TrilinosWrappers::MPI::Vector &,         \
                                 const double,                                  \
                                 const TrilinosWrappers::MPI::Vector *,         \
                                 TrilinosWrappers::MPI::Vector &);              \
  template SolveInfo   NavierStokes<dim>::newton(const std::string &);          \
  template SolveInfo   NavierStokes<dim>::solve_steady();                       \
  template SolveInfo   NavierStokes<dim>::advance();                            \
  template SolveInfo   NavierStokes<dim>::resolve();                            \
  template std::string NavierStokes<dim>::time_step_name() const;               \
  template void        NavierStokes<dim>::begin_time_step();                    \
  template SolveInfo   NavierStokes<dim>::solve_time_step(const std::string &); \
  template void        NavierStokes<dim>::compute_time_derivative();            \
  template void        NavierStokes<dim>::roll_back_time_step();

    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace fluid
} // namespace ifem
