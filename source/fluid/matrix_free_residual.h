/**
 * @file
 * `Nonlinear solver/Residual = matrix-free`: the cell terms of the fluid's
 * residual (Galerkin with the BDF time term, SUPG, PSPG, LSIC) evaluated
 * with deal.II's MatrixFree and FEEvaluation, in batches of cells
 * (VectorizedArray: one cell with Debian's deal.II, built without SIMD),
 * instead of FEValues (doc/fluid.md, "The matrix-free residual"). The same weak
 * form as navier_stokes_assemblers.cc, term by term, with tau from the
 * same functions (stabilization.h); the boundary terms, the extra mass,
 * the coupling term and the external nodal force stay with the caller.
 * Internal to the fluid component.
 */
#ifndef ifem_fluid_matrix_free_residual_h
#define ifem_fluid_matrix_free_residual_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

#include "assembly_data.h"

namespace ifem
{
  namespace fluid
  {
    using namespace dealii;

    /**
     * The matrix-free evaluation of the cell terms of the residual on one
     * DoFHandler of the Q1^dim x Q1 element, with the homogeneous
     * constraints of the Newton update (the residual's rows of constrained
     * DoFs are condensed onto their masters or dropped, as
     * AffineConstraints::distribute_local_to_global() does in the FEValues
     * assembly).
     */
    template <int dim>
    class MatrixFreeResidual
    {
    public:
      MatrixFreeResidual(const Mapping<dim>              &mapping,
                         const DoFHandler<dim>           &dof_handler,
                         const AffineConstraints<double> &zero_constraints);
      ~MatrixFreeResidual();

      /** Whether @p zero_constraints constrain the same DoFs as those this
          object was built with (otherwise build a new one). */
      bool
      fits(const AffineConstraints<double> &zero_constraints) const;

      /** Subtracts the cell terms of the residual R at @p fields from
          @p rhs (owned, not ghosted; the caller compresses nothing). */
      void
      subtract_cell_terms(const AssemblyCoefficients    &coef,
                          const AssemblyFields<dim>     &fields,
                          TrilinosWrappers::MPI::Vector &rhs) const;

    private:
      class Implementation;
      std::unique_ptr<Implementation> impl;
    };
  } // namespace fluid
} // namespace ifem

#endif
