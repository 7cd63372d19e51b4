/**
 * @file
 * The block preconditioner of `Linear solver/Preconditioner = block | pcd |
 * simple` (doc/fluid.md, "Block preconditioner"): FGMRES's right
 * preconditioner
 * for the Jacobian with the DoFs numbered velocity first, and its Schur
 * complement approximations. Internal to the fluid component.
 */
#ifndef ifem_fluid_block_preconditioner_h
#define ifem_fluid_block_preconditioner_h

#include <ifem/fluid/parameters.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    using namespace dealii;

    /**
     * An approximation of S^-1, the inverse of the pressure Schur
     * complement S = C - B' A^-1 B of the Jacobian [A B; B' C], on vectors
     * of the pressure block (numbered from 0).
     */
    class SchurApproximation
    {
    public:
      virtual ~SchurApproximation() = default;
      virtual void
      vmult(TrilinosWrappers::MPI::Vector       &dst,
            const TrilinosWrappers::MPI::Vector &src) const = 0;
    };

    /** A half-open range [begin, end) of global DoF indices. */
    struct BlockRange
    {
      types::global_dof_index begin, end;
    };

    /**
     * The block @p rows x @p columns of @p source (DoFs numbered
     * block-wise, @p owned the rank's rows) as a matrix of its own, rows
     * and columns numbered from 0; the zeros of the pattern are left out,
     * the diagonal of a diagonal block is kept.
     */
    void
    extract_block(const TrilinosWrappers::SparseMatrix &source,
                  const IndexSet                       &owned,
                  const BlockRange                     &rows,
                  const BlockRange                     &columns,
                  const MPI_Comm                        comm,
                  TrilinosWrappers::SparseMatrix       &block);

    /**
     * The SIMPLE approximation S ~ C - B' diag(A)^-1 B (`simple`,
     * simple_schur.cc) of the Jacobian @p jacobian with the velocity DoFs
     * @p velocity and the pressure DoFs @p pressure, from its velocity
     * block @p velocity_block.
     */
    std::unique_ptr<SchurApproximation>
    make_simple_schur(const TrilinosWrappers::SparseMatrix &jacobian,
                      const TrilinosWrappers::SparseMatrix &velocity_block,
                      const IndexSet                       &owned,
                      const BlockRange                     &velocity,
                      const BlockRange                     &pressure,
                      const MPI_Comm                        comm);

    /**
     * The block upper-triangular preconditioner P = [A B; 0 S] of the
     * Jacobian J = [A B; B' C] (velocity first), applied with FGMRES:
     * P^-1 r = (A^-1 (r_u - B z_p), z_p), z_p = S^-1 r_p. A^-1 is one ML
     * AMG V-cycle on the velocity block (constant modes per component);
     * S^-1 is the Cahouet-Chabard approximation (`block`) or the pressure
     * convection-diffusion one (`pcd`), block_preconditioner.cc, or
     * SIMPLE's (`simple`), simple_schur.cc.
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
      ~BlockSchurPreconditioner();

      void
      vmult(TrilinosWrappers::MPI::Vector       &dst,
            const TrilinosWrappers::MPI::Vector &src) const;

    private:
      const TrilinosWrappers::SparseMatrix &jacobian;
      std::size_t                           n_owned_velocity = 0;
      TrilinosWrappers::SparseMatrix        velocity_block;
      TrilinosWrappers::PreconditionAMG     velocity_amg;
      std::unique_ptr<SchurApproximation>   schur;
      mutable TrilinosWrappers::MPI::Vector r_u, z_u, r_p, z_p, full,
        full_product;
    };
    /**
     * The ML AMG settings of the fluid's preconditioners (the monolithic
     * Jacobian of `Preconditioner = amg` and the velocity block of
     * `block` and `pcd`): non-elliptic, one V-cycle, two ILU sweeps, KLU
     * on the coarse level, and @p constant_modes (DoFTools::
     * extract_constant_modes() of the components it acts on).
     */
    inline TrilinosWrappers::PreconditionAMG::AdditionalData
    fluid_amg_data(const std::vector<std::vector<bool>> &constant_modes)
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = false;
      data.higher_order_elements = false;
      data.n_cycles              = 1;
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 1e-4;
      data.smoother_type         = "ILU";
      data.coarse_type           = "Amesos-KLU";
      data.constant_modes        = constant_modes;
      return data;
    }
  } // namespace fluid
} // namespace ifem

#endif
