/**
 * @file
 * What one assembly of the fluid's residual needs besides the mesh: its
 * constants and the fields it evaluates. Shared by the FEValues assembly
 * (navier_stokes_assemblers.cc) and the matrix-free residual
 * (matrix_free_residual.cc), so that both read the same state. Internal to
 * the fluid component.
 */
#ifndef ifem_fluid_assembly_data_h
#define ifem_fluid_assembly_data_h

#include <ifem/fluid/parameters.h>

#include <deal.II/base/function.h>

#include <deal.II/lac/trilinos_vector.h>

namespace ifem
{
  namespace fluid
  {
    using namespace dealii;

    /** The constants of one assembly: material, BDF and stabilization
        choices. */
    struct AssemblyCoefficients
    {
      double rho, mu, nu;
      bool   transient;
      /** The dt of tau's time term (0: none) and the BDF coefficients
          over dt. */
      double dt_tau, a0, a1, a2;
      bool   supg, pspg, lsic;
      double lsic_factor, tau_viscous_constant;
      /** How d tau/du enters the Jacobian, and whether it does at all
          (only when tau follows the evaluation point). */
      NavierStokesParameters::TauDerivative tau_derivative;
      bool                                  differentiate_tau;
      /** The external nodal force's density enters r_M. */
      bool force_density;
    };

    /** The fields an assembly evaluates on a cell (null: not needed). */
    template <int dim>
    struct AssemblyFields
    {
      const TrilinosWrappers::MPI::Vector *evaluation_point;
      const TrilinosWrappers::MPI::Vector *stabilization_point;
      const TrilinosWrappers::MPI::Vector *old_solution;
      const TrilinosWrappers::MPI::Vector *older_solution;
      const TrilinosWrappers::MPI::Vector *force_density;
      const Function<dim>                 *body_force;
    };
  } // namespace fluid
} // namespace ifem

#endif
