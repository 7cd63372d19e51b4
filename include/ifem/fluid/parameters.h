/**
 * @file
 * The .prm entries of the fluid solver: physical properties, boundary
 * conditions by boundary id, body force, initial condition, stabilization,
 * nonlinear and linear solver.
 */
#ifndef ifem_fluid_parameters_h
#define ifem_fluid_parameters_h

#include <ifem/base/mesh.h>
#include <ifem/base/time_stepping.h>
#include <ifem/fluid/brownian_stress.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <string>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    using namespace dealii;

    /**
     * One boundary condition: a type and the boundary ids it applies to.
     * Boundary ids that no condition names are do-nothing boundaries (the
     * natural condition mu grad(u) n - p n = 0 of the weak form).
     */
    struct BoundaryCondition
    {
      enum class Type
      {
        /** u = 0 */
        noslip,
        /** u = g(x, t), `Velocity` (a muparser function per component) */
        dirichlet,
        /** u . n = 0, free tangential velocity */
        slip,
        /** the natural condition: nothing is added */
        do_nothing,
        /** mu grad(u) n - p n = t(x, t), `Traction` (dim components) */
        traction,
        /** mu grad(u) n - p n = -P(x, t) n, `Pressure` (one component);
            P may be time-periodic, e.g. `1 + 0.1*sin(2*pi*t)` */
        pressure,
        /** the ids are identified with `Periodic boundary id` by a
            translation along `Periodic direction` */
        periodic,
        /** u = u_b, a velocity handed in by the driver
            (NavierStokes::set_boundary_velocity): the FSI driver's
            electro-osmotic slip -eps zeta E_t / mu of the electric field
            (doc/electrokinetics.md); zero until set */
        electro_osmotic
      };

      Type                            type = Type::do_nothing;
      std::vector<types::boundary_id> ids;
      /** `;`-separated expressions in x, y, (z), t: the velocity or the
          traction vector; empty means zero. */
      std::string vector_function;
      /** An expression in x, y, (z), t: the pressure of Type::pressure. */
      std::string pressure_function = "0";
      /** The partner of a periodic pair and the direction of translation. */
      types::boundary_id periodic_id        = 0;
      unsigned int       periodic_direction = 0;
      /** `Zeta potential` of Type::electro_osmotic (the wall's zeta,
          in the units of the electric field's potential). */
      double zeta_potential = 0.;
      /** The entry's name in the .prm, for error messages. */
      std::string name;
    };

    /**
     * All parameters of a NavierStokes solver. A researcher who builds a
     * solver in code fills this struct directly; a driver reads it from a
     * ParameterHandler with declare_parameters() and parse_parameters().
     */
    struct NavierStokesParameters
    {
      /** `Physical properties/Density` rho and `Viscosity` mu (dynamic). */
      double density   = 1.;
      double viscosity = 1e-2;

      TimeStepping   time;
      MeshParameters mesh;
      /** `Mesh/Mapping degree`: the polynomial degree of the geometry
          (2 follows curved boundaries such as the DFG cylinder better). */
      unsigned int mapping_degree = 1;

      std::vector<BoundaryCondition> boundary_conditions;

      /**
       * `Pressure reference/Point`: a mesh vertex where the pressure is
       * fixed to `Value` (a function of x and t). Needed when the velocity
       * is prescribed on the whole boundary; empty means none.
       */
      std::vector<double> pressure_point;
      std::string         pressure_value = "0";

      /** `Body force/Force`: a force per unit volume, dim expressions. */
      std::string body_force;
      /** `Initial condition/Velocity` and `Pressure`. */
      std::string initial_velocity;
      std::string initial_pressure = "0";

      /** `Stabilization`: which terms to use. */
      bool supg = true;
      bool pspg = true;
      bool lsic = true;
      /** `Stabilization/Tau time term`: whether tau_SUPG/PSPG contains the
          (2/dt)^2 term in a time step. Without it tau is the steady one,
          which avoids the small-dt degradation of PSPG (tau -> dt/2 -> 0
          weakens the pressure stabilization). */
      bool tau_time_term = true;
      /** `Stabilization/Tau viscous constant` c: the viscous term of
          tau_SUPG/PSPG is (c nu/h^2)^2 (design.md: c = 4). */
      double tau_viscous_constant = 4.;
      /** `Stabilization/LSIC factor`: multiplies tau_LSIC. */
      double lsic_factor = 1.;
      /** `Stabilization/Force in strong residual`: the external nodal force
          (NavierStokes::set_external_force) enters r_M of SUPG/PSPG as a
          density (nodal force / lumped mass). */
      bool force_in_residual = true;
      /** `Brownian motion`: the random stress of fluctuating hydrodynamics
          (off at temperature 0). */
      BrownianParameters brownian;
      /** `Stabilization/Tau derivative`: how much of d tau/du (SUPG, PSPG,
          LSIC) the Jacobian contains: none; magnitude (through |u| with the
          element length fixed: smooth); full (also through
          the flow-direction length: the exact derivative, but non-smooth
          where the flow stops or turns); automatic (full for a steady
          solve, where it gives quadratic convergence; magnitude in time,
          where full stalls Newton). */
      enum class TauDerivative
      {
        none,
        magnitude,
        full,
        automatic
      };
      TauDerivative tau_derivative = TauDerivative::automatic;
      /** `Stabilization/Tau state = extrapolated`: in a time step, tau and
          the element length come from 2 u^n - u^{n-1} (u^n in the first
          step) instead of the new iterate: fixed during the step, so the
          Jacobian is exact and Newton converges quadratically. */
      bool tau_extrapolated = false;

      /** `Nonlinear solver` */
      double       newton_tolerance          = 1e-9;
      double       newton_relative_tolerance = 0.;
      unsigned int newton_max_iterations     = 20;
      bool         line_search               = true;
      /** `Nonlinear solver/Jacobian reuse`: 0 assembles the Jacobian in
          every Newton iteration; r in (0, 1) keeps it (and its
          factorization or preconditioner) over iterations and time steps
          while each iteration reduces the residual by at least r. */
      double jacobian_reuse = 0.;
      /** `Nonlinear solver/Jacobian reuse over coupling`: with
          jacobian_reuse > 0, a kept Jacobian survives a new coupling term
          that fits the kept sparsity pattern, the removal of the term and
          a new extra mass (a lagged Jacobian; the residual is current). */
      bool jacobian_reuse_over_coupling = false;
      /** `Nonlinear solver/Residual`: the residual's cell terms by FEValues
          (assembled, with the Jacobian's code) or by MatrixFree and
          FEEvaluation (matrix-free; not with
          `Brownian motion`). The Jacobian is assembled either way. */
      bool matrix_free_residual = false;

      /** `Linear solver` */
      enum class LinearSolver
      {
        gmres,
        direct
      };
      /** `Linear solver/Preconditioner`: ilu and amg act on the monolithic
          Jacobian (GMRES); block and pcd are FGMRES with the block
          upper-triangular preconditioner [A B; 0 S]: A^-1 by ML AMG on the
          velocity block, S^-1 by the Cahouet-Chabard approximation
          a L_p^-1 + M_w^-1 (block), a = rho a_0/dt, L_p the pressure
          Laplacian, M_w the pressure mass weighted by 1/(mu + rho
          tau_LSIC), or by that plus the pressure convection M_p^-1 K_p
          A_p^-1 (pcd; doc/fluid.md, "Block preconditioner"), or by C - B'
          diag(A)^-1 B assembled from the Jacobian's own blocks (simple,
          the SIMPLE approximation). The DoFs are then numbered velocity
          first, pressure second. */
      enum class Preconditioner
      {
        ilu,
        amg,
        block,
        pcd,
        simple
      };
      /** Whether the preconditioner is one of the block ones (block, pcd,
          simple: FGMRES, the DoFs numbered velocity first). */
      bool
      block_preconditioned() const
      {
        return linear_solver == LinearSolver::gmres
               && (preconditioner == Preconditioner::block
                   || preconditioner == Preconditioner::pcd
                   || preconditioner == Preconditioner::simple);
      }
      /** `Linear solver/Operator = matrix-free`: GMRES multiplies by the
          finite difference of the residual, (R(u + e v) - R(u)) / e,
          instead of the assembled Jacobian, which then only gives the
          preconditioner (gmres only; no coupling term). */
      bool           matrix_free_operator  = false;
      LinearSolver   linear_solver         = LinearSolver::gmres;
      Preconditioner preconditioner        = Preconditioner::ilu;
      double         linear_tolerance      = 1e-6;
      unsigned int   linear_max_iterations = 1000;
      unsigned int   gmres_restart         = 200;
      unsigned int   ilu_fill              = 1;
      std::string    direct_solver_type    = "Amesos_Klu";
      bool           verbose               = false;

      /** Number of `Boundary condition N` subsections declared. */
      static constexpr unsigned int max_boundary_conditions = 8;

      /**
       * Declares all subsections above (and `Mesh`, `Time stepping`) at the
       * current level of @p prm. The defaults are dimension independent, so
       * one declaration serves 2d and 3d.
       */
      static void
      declare_parameters(ParameterHandler &prm);

      /**
       * Reads and validates the entries for dimension @p dim: every
       * function is parsed once here, so a bad expression is an InputError
       * naming its entry before any work is done.
       */
      void
      parse_parameters(ParameterHandler  &prm,
                       const unsigned int dim,
                       const std::string &base_directory = "");
    };
  } // namespace fluid
} // namespace ifem

#endif
