// NavierStokes: Newton with its line search, the linear solvers, the
// steady solve and the time step (advance, resolve).
#include <ifem/base/exceptions.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "block_preconditioner.h"
#include "direct_solver.h"

namespace ifem
{
  namespace fluid
  {
    namespace
    {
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

      /**
       * The Newton matrix of the Krylov solvers: the sparse matrix plus a
       * coupling term's low-rank part, sum_c u_c v_c^T (the preconditioner
       * is built from the sparse matrix alone: the r modes cost GMRES a few
       * iterations).
       */
      struct LowRankOperator
      {
        const TrilinosWrappers::SparseMatrix             &matrix;
        const std::vector<TrilinosWrappers::MPI::Vector> &u;
        const std::vector<TrilinosWrappers::MPI::Vector> &v;

        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const
        {
          matrix.vmult(dst, src);
          for (unsigned int c = 0; c < u.size(); ++c)
            dst.add(v[c] * src, u[c]);
        }
      };

      /** A Newton matrix given by its product (`Linear solver/Operator`). */
      struct ProductOperator
      {
        std::function<void(TrilinosWrappers::MPI::Vector &,
                           const TrilinosWrappers::MPI::Vector &)>
          product;

        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const
        {
          product(dst, src);
        }
      };
    } // namespace

    template <int dim>
    void
    NavierStokes<dim>::apply_woodbury(TrilinosWrappers::MPI::Vector &update,
                                      const bool new_factorization)
    {
      // (A + U V^T)^-1 b = y - Z (1 + V^T Z)^-1 V^T y with y = A^-1 b and
      // Z = A^-1 U, Z and the capacitance's inverse kept with the
      // factorization
      const unsigned int r = low_rank_u.size();
      if (new_factorization || low_rank_z.size() != r)
        {
          low_rank_z.resize(r);
          for (unsigned int c = 0; c < r; ++c)
            {
              low_rank_z[c].reinit(owned_dofs, comm);
              direct_solver->solve(low_rank_z[c], low_rank_u[c]);
            }
          FullMatrix<double> capacitance(r, r);
          for (unsigned int i = 0; i < r; ++i)
            for (unsigned int j = 0; j < r; ++j)
              capacitance(i, j)
                = (i == j ? 1. : 0.) + low_rank_v[i] * low_rank_z[j];
          low_rank_capacitance.reinit(r, r);
          low_rank_capacitance.invert(capacitance);
        }
      Vector<double> t(r), s(r);
      for (unsigned int i = 0; i < r; ++i)
        t(i) = low_rank_v[i] * update;
      low_rank_capacitance.vmult(s, t);
      for (unsigned int c = 0; c < r; ++c)
        update.add(-s(c), low_rank_z[c]);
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
          // only the forward and backward substitution; a new Jacobian on
          // the same pattern keeps the symbolic factorization.
          const bool factorize = new_matrix || !direct_solver;
          if (factorize)
            {
              if (!direct_solver)
                direct_solver
                  = std::make_shared<DirectSolver>(params.direct_solver_type);
              direct_solver->factorize(system_matrix);
              if (params.verbose)
                pcout << "    direct: " << system_matrix.m() << " rows, nnz "
                      << system_matrix.n_nonzero_elements()
                      << ", factorization " << direct_solver->symbolic_time
                      << " s symbolic + " << direct_solver->numeric_time
                      << " s numeric" << std::endl;
            }
          Timer substitution;
          direct_solver->solve(update, rhs);
          if (!low_rank_u.empty())
            apply_woodbury(update, factorize);
          if (params.verbose)
            pcout << "    direct: solve " << substitution.wall_time() << " s"
                  << std::endl;
          return 0;
        }

      SolverControl control(params.linear_max_iterations,
                            std::max(params.linear_tolerance * rhs.l2_norm(),
                                     1e-15));
      control.enable_history_data();

      // The Newton matrix of the Krylov solve: the assembled one (with the
      // coupling term's low-rank part), or the residual's finite
      // difference at the present state (`solution`), which assemble()
      // overwrites system_rhs for: GMRES gets a copy of the right-hand side.
      // (the work vectors only then)
      TrilinosWrappers::MPI::Vector rhs_copy, direction, shifted,
        shifted_ghosted;
      const TrilinosWrappers::MPI::Vector &b
        = params.matrix_free_operator ? (rhs_copy = rhs) : rhs;
      ProductOperator                      newton_matrix;
      std::vector<types::global_dof_index> constrained_rows;
      if (params.matrix_free_operator)
        {
          direction.reinit(owned_dofs, comm);
          shifted.reinit(owned_dofs, comm);
          shifted_ghosted.reinit(owned_dofs, relevant_dofs, comm);
          for (const auto i : owned_dofs)
            if (zero_constraints.is_constrained(i))
              constrained_rows.push_back(i);
          shifted             = solution; // (a ghosted vector has no norm)
          const double u_norm = shifted.l2_norm();
          // tau and the element length from the stabilization state, or
          // frozen at the present iterate: the product is then linear in v
          // (through the flow-direction length, d tau/du jumps where u.grad
          // N_a changes sign and grows like 1/|u| where the flow stops,
          // which took DFG 3D-1Z's steady Newton to a line search without
          // descent and doubled its BDF2 iterations)
          const TrilinosWrappers::MPI::Vector *stab
            = use_stabilization_state ? &stabilization_state : &solution;
          newton_matrix.product
            = [&, u_norm, stab](TrilinosWrappers::MPI::Vector       &dst,
                                const TrilinosWrappers::MPI::Vector &src) {
                const double v_norm = src.l2_norm();
                if (v_norm == 0.)
                  {
                    dst = 0;
                    return;
                  }
                // the step of Knoll & Keyes (2004), a state that satisfies the
                // constraints
                const double e = 1e-8 * (1. + u_norm) / v_norm;
                direction      = src;
                zero_constraints.distribute(direction);
                shifted = solution;
                shifted.add(e, direction);
                shifted_ghosted = shifted;
                assemble(shifted_ghosted, false, stab);
                dst = b;
                dst -= system_rhs;
                dst *= 1. / e;
                // the rows the residual leaves out: the assembled matrix's
                // diagonal there, as the condensed Jacobian has it
                for (const auto i : constrained_rows)
                  dst[i] = system_matrix.diag_element(i) * src[i];
                dst.compress(VectorOperation::insert);
              };
        }
      else
        newton_matrix.product
          = [this](TrilinosWrappers::MPI::Vector       &dst,
                   const TrilinosWrappers::MPI::Vector &src) {
              LowRankOperator{system_matrix, low_rank_u, low_rank_v}.vmult(dst,
                                                                           src);
            };
      if (params.block_preconditioned())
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
              fgmres.solve(newton_matrix, update, b, *block_preconditioner);
            }
          catch (const SolverControl::NoConvergence &)
            {
              throw_linear_failure(
                params.preconditioner
                    == NavierStokesParameters::Preconditioner::pcd
                  ? "FGMRES with the block preconditioner (pcd)"
                : params.preconditioner
                    == NavierStokesParameters::Preconditioner::simple
                  ? "FGMRES with the block preconditioner (simple)"
                  : "FGMRES with the block preconditioner",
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
              std::vector<std::vector<bool>> constant_modes;
              DoFTools::extract_constant_modes(dof_handler,
                                               ComponentMask(dim + 1, true),
                                               constant_modes);
              amg->initialize(system_matrix, fluid_amg_data(constant_modes));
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
          gmres.solve(newton_matrix, update, b, *preconditioner);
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
  template void NavierStokes<dim>::apply_woodbury(                              \
    TrilinosWrappers::MPI::Vector &,                                            \
    const bool);                                                                \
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
