// SIMPLE's approximation of the fluid Jacobian's pressure Schur complement
// (`Linear solver/Preconditioner = simple`; block_preconditioner.h).
#include <deal.II/base/exceptions.h>

#include <deal.II/lac/trilinos_precondition.h>

#include <cmath>
#include <memory>

#include "block_preconditioner.h"
#include <EpetraExt_MatrixMatrix.h>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      /**
       * S = C - B' A^-1 B ~ C - B' Q^-1 B with Q = |diag(A)|, the SIMPLE
       * approximation (Patankar 1980; Elman, Howle, Shadid, Shuttleworth,
       * Tuminaro, J. Comput. Phys. 227 (2008) 1790, "SIMPLE"), assembled
       * from the Jacobian's own blocks: the SUPG part of B, the PSPG
       * velocity part of B' (with which B' is not -B^T) and the PSPG
       * block C all enter as the Jacobian has them, which the
       * Cahouet-Chabard and PCD approximations, built from pressure
       * Laplacians and masses, do not see. Q^-1 is exact for the time term
       * up to the mass's diagonal; in the viscous limit (h^2 rho/dt << mu)
       * the approximation is not spectrally equivalent to S, so the
       * iterations grow under refinement there. S^-1 is one ML AMG V-cycle
       * on the assembled C - B' Q^-1 B (not symmetric).
       */
      class SimpleSchur : public SchurApproximation
      {
      public:
        SimpleSchur(const TrilinosWrappers::SparseMatrix &jacobian,
                    const TrilinosWrappers::SparseMatrix &velocity,
                    const IndexSet                       &owned,
                    const BlockRange                     &velocity_range,
                    const BlockRange                     &pressure_range,
                    const MPI_Comm                        comm)
        {
          TrilinosWrappers::SparseMatrix gradient, divergence, stabilization,
            product;
          extract_block(jacobian,
                        owned,
                        velocity_range,
                        pressure_range,
                        comm,
                        gradient);
          extract_block(jacobian,
                        owned,
                        pressure_range,
                        velocity_range,
                        comm,
                        divergence);
          extract_block(jacobian,
                        owned,
                        pressure_range,
                        pressure_range,
                        comm,
                        stabilization);

          TrilinosWrappers::MPI::Vector inverse_q(
            velocity.locally_owned_domain_indices(),
            comm);
          for (const auto i : velocity.locally_owned_domain_indices())
            {
              const double d = std::abs(velocity.diag_element(i));
              AssertThrow(d > 0.,
                          ExcMessage("Preconditioner = simple: the velocity "
                                     "block has a zero diagonal entry"));
              inverse_q(i) = 1. / d;
            }
          inverse_q.compress(VectorOperation::insert);

          // B' Q^-1 B, then C - B' Q^-1 B on the union of the patterns
          // (an entry of C may have no counterpart in the product).
          divergence.mmult(product, gradient, inverse_q);
          Epetra_CrsMatrix *sum = nullptr;
          const int         error
            = EpetraExt::MatrixMatrix::Add(stabilization.trilinos_matrix(),
                                           false,
                                           1.,
                                           product.trilinos_matrix(),
                                           false,
                                           -1.,
                                           sum);
          AssertThrow(error == 0 && sum != nullptr,
                      ExcMessage("EpetraExt::MatrixMatrix::Add failed"));
          schur.reset(sum);
          schur->FillComplete(stabilization.trilinos_matrix().DomainMap(),
                              stabilization.trilinos_matrix().RangeMap());
          // ML's default Chebyshev smoother and aggregation threshold 1e-4
          // cost a factor 3.7 in FGMRES iterations on DFG 2D-2 at level 3
          // (41.7 against 11.2 per Newton step at dt 0.001; 9.9 with a
          // direct solve of this matrix). Below 2000 rows ML solves on its
          // coarse level directly, so small meshes do not show it.
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic              = false;
          data.n_cycles              = 1;
          data.smoother_type         = "ILU";
          data.aggregation_threshold = 0.02;
          data.coarse_type           = "Amesos-KLU";
          schur_amg.initialize(*schur, data);
        }

        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const override
        {
          schur_amg.vmult(dst, src);
        }

      private:
        std::unique_ptr<Epetra_CrsMatrix> schur;
        TrilinosWrappers::PreconditionAMG schur_amg;
      };
    } // namespace

    std::unique_ptr<SchurApproximation>
    make_simple_schur(const TrilinosWrappers::SparseMatrix &jacobian,
                      const TrilinosWrappers::SparseMatrix &velocity_block,
                      const IndexSet                       &owned,
                      const BlockRange                     &velocity,
                      const BlockRange                     &pressure,
                      const MPI_Comm                        comm)
    {
      return std::make_unique<SimpleSchur>(jacobian,
                                           velocity_block,
                                           owned,
                                           velocity,
                                           pressure,
                                           comm);
    }
  } // namespace fluid
} // namespace ifem
