/**
 * @file
 * The direct solver of `Linear solver/Method = direct`: an Amesos solver
 * that keeps its symbolic factorization (the ordering) while the matrix's
 * sparsity pattern stays, so that a Newton step with a new Jacobian on the
 * same pattern pays only the numeric factorization. Internal to the fluid
 * component.
 */
#ifndef ifem_fluid_direct_solver_h
#define ifem_fluid_direct_solver_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>

class Amesos_BaseSolver;
class Epetra_LinearProblem;

namespace ifem
{
  namespace fluid
  {
    using namespace dealii;

    class DirectSolver
    {
    public:
      /** @p type: an Amesos solver name, e.g. `Amesos_Klu`, `Amesos_Mumps`. */
      explicit DirectSolver(const std::string &type);
      ~DirectSolver();

      /**
       * Factorizes @p matrix. The symbolic factorization of the previous
       * call is kept if @p matrix is the same object with the same number
       * of nonzeros (its pattern is fixed after compress(); a reinit()
       * makes a new Epetra matrix); otherwise it is redone.
       */
      void
      factorize(const TrilinosWrappers::SparseMatrix &matrix);

      /** x = A^-1 b with the last factorization. */
      void
      solve(TrilinosWrappers::MPI::Vector       &x,
            const TrilinosWrappers::MPI::Vector &b);

      /** Wall seconds of the last factorize(): symbolic (0 if kept) and
          numeric. */
      double symbolic_time = 0., numeric_time = 0.;

    private:
      const std::string                     type;
      std::unique_ptr<Epetra_LinearProblem> problem;
      std::unique_ptr<Amesos_BaseSolver>    solver;
      const void                           *matrix     = nullptr;
      long long                             n_nonzeros = -1;
    };
  } // namespace fluid
} // namespace ifem

#endif
