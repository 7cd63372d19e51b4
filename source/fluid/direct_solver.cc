#include <ifem/base/exceptions.h>

#include <deal.II/base/timer.h>

#include "direct_solver.h"

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Amesos_Mumps.h>
#include <Epetra_LinearProblem.h>

namespace ifem
{
  namespace fluid
  {
    DirectSolver::DirectSolver(const std::string &type)
        : type(type)
    {}

    DirectSolver::~DirectSolver()
    {
      // the solver refers to the problem
      solver.reset();
      problem.reset();
    }

    void
    DirectSolver::factorize(const TrilinosWrappers::SparseMatrix &matrix_in)
    {
      const Epetra_CrsMatrix &A = matrix_in.trilinos_matrix();
      symbolic_time = numeric_time = 0.;
      const bool same
        = solver && matrix == &A
          && n_nonzeros
               == static_cast<long long>(matrix_in.n_nonzero_elements());
      Timer timer;
      if (!same)
        {
          solver.reset();
          problem = std::make_unique<Epetra_LinearProblem>();
          problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&A));
          solver.reset(Amesos().Create(type.c_str(), *problem));
          AssertThrow(solver, ExcMessage("Amesos cannot create " + type));
          // MUMPS' automatic choice of ordering is PORD in Debian's build
          // (no METIS); on a 3d implicit FSI Jacobian, whose coupling
          // blocks make it locally dense, PORD's analysis took two thirds
          // of the step, and the step is 3 times faster with AMD
          // (doc/benchmarks.md).
          if (auto *mumps = dynamic_cast<Amesos_Mumps *>(solver.get()))
            mumps->SetICNTL(7, 0); // ICNTL(7) = 0: AMD
          const int ierr = solver->SymbolicFactorization();
          AssertThrow(ierr == 0,
                      ExcMessage(type
                                 + ": the symbolic factorization "
                                   "failed (error "
                                 + std::to_string(ierr) + ")"));
          matrix        = &A;
          n_nonzeros    = matrix_in.n_nonzero_elements();
          symbolic_time = timer.wall_time();
        }
      timer.restart();
      const int ierr = solver->NumericFactorization();
      AssertThrow(ierr == 0,
                  ExcMessage(type
                             + ": the numeric factorization failed "
                               "(error "
                             + std::to_string(ierr)
                             + "; a singular Jacobian?)"));
      numeric_time = timer.wall_time();
    }

    void
    DirectSolver::solve(TrilinosWrappers::MPI::Vector       &x,
                        const TrilinosWrappers::MPI::Vector &b)
    {
      AssertThrow(solver, ExcMessage("DirectSolver::solve before factorize"));
      problem->SetLHS(&x.trilinos_vector());
      problem->SetRHS(const_cast<Epetra_MultiVector *>(
        static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
      const int ierr = solver->Solve();
      AssertThrow(ierr == 0,
                  ExcMessage(type + ": the solve failed (error "
                             + std::to_string(ierr) + ")"));
    }
  } // namespace fluid
} // namespace ifem
