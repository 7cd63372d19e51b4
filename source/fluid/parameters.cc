#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/fluid/parameters.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include <Amesos.h>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      // Parses a function once for its dimension so that a bad expression is
      // reported with its entry before any work.
      void
      check_function(const std::string &expr,
                     const unsigned int n_components,
                     const unsigned int dim,
                     const std::string &name)
      {
        if (dim == 2)
          make_function<2>(expr, n_components, name);
        else
          make_function<3>(expr, n_components, name);
      }

      // `Zeta potential`: a finite number with Type = electro-osmotic,
      // empty with every other type.
      double
      parse_zeta_potential(const std::string &text,
                           const std::string &type,
                           const std::string &name)
      {
        const std::string value = Utilities::trim(text);
        if (type != "electro-osmotic")
          {
            if (!value.empty())
              throw InputError(name + " = " + value + ": set, but Type is '"
                               + type
                               + "' (only electro-osmotic walls have a zeta "
                                 "potential); remove the entry");
            return 0.;
          }
        if (value.empty())
          throw InputError(name + ": needed with Type = electro-osmotic");
        double zeta = 0.;
        try
          {
            std::size_t end = 0;
            zeta            = std::stod(value, &end);
            if (end != value.size())
              throw std::invalid_argument(value);
          }
        catch (const std::exception &)
          {
            throw InputError(name + " = '" + value + "' is not a number");
          }
        if (!std::isfinite(zeta))
          throw InputError(name + " = '" + value + "' is not finite");
        return zeta;
      }

      void
      declare_boundary_conditions(ParameterHandler  &prm,
                                  const unsigned int max_boundary_conditions)
      {
        prm.enter_subsection("Boundary conditions");
        for (unsigned int i = 0; i < max_boundary_conditions; ++i)
          {
            prm.enter_subsection("Boundary condition " + std::to_string(i));
            prm.declare_entry("Boundary ids",
                              "",
                              Patterns::List(Patterns::Integer(0, 254)),
                              "Comma-separated boundary ids this condition "
                              "applies to (empty: the condition is unused).");
            prm.declare_entry(
              "Type",
              "do-nothing",
              Patterns::Selection(
                "noslip|dirichlet|slip|do-nothing|traction|pressure|periodic|"
                "electro-osmotic"),
              "noslip: u = 0; dirichlet: u = Velocity; slip: u.n = 0; "
              "do-nothing: mu grad(u) n - p n = 0; traction: mu grad(u) n - "
              "p n = Traction; pressure: mu grad(u) n - p n = -Pressure n; "
              "periodic: identified with Periodic boundary id; "
              "electro-osmotic: u = -eps Zeta potential E_t / mu, the "
              "Helmholtz-Smoluchowski slip of the FSI driver's Electric "
              "field.");
            prm.declare_entry("Velocity",
                              "",
                              Patterns::Anything(),
                              "Dirichlet velocity, dim ';'-separated "
                              "expressions in x, y, (z), t (empty: zero).");
            prm.declare_entry("Traction",
                              "",
                              Patterns::Anything(),
                              "Traction vector, dim ';'-separated expressions "
                              "in x, y, (z), t (empty: zero).");
            prm.declare_entry("Pressure",
                              "0",
                              Patterns::Anything(),
                              "Pressure P(x, t) of the 'pressure' type, e.g. a "
                              "time-periodic 1 + 0.5*sin(2*pi*t).");
            prm.declare_entry("Zeta potential",
                              "",
                              Patterns::Anything(),
                              "The wall's zeta potential of Type = "
                              "electro-osmotic (the potential's units, e.g. "
                              "V); needed there, refused elsewhere.");
            prm.declare_entry("Periodic boundary id",
                              "0",
                              Patterns::Integer(0, 254),
                              "The partner boundary of a periodic pair.");
            prm.declare_entry("Periodic direction",
                              "0",
                              Patterns::Integer(0, 2),
                              "The coordinate direction of the periodic "
                              "translation.");
            prm.leave_subsection();
          }
        prm.leave_subsection();
      }

      void
      declare_stabilization(ParameterHandler &prm)
      {
        prm.enter_subsection("Stabilization");
        prm.declare_entry("SUPG", "true", Patterns::Bool(), "");
        prm.declare_entry("PSPG",
                          "true",
                          Patterns::Bool(),
                          "Without PSPG, Q1Q1 is not inf-sup stable.");
        prm.declare_entry("LSIC", "true", Patterns::Bool(), "");
        prm.declare_entry("Tau time term",
                          "true",
                          Patterns::Bool(),
                          "Whether tau_SUPG/PSPG contains (2/dt)^2 in a time "
                          "step (false: the steady tau).");
        prm.declare_entry("Tau viscous constant",
                          "4",
                          Patterns::Double(0.),
                          "c in the viscous term (c nu/h^2)^2 of tau_SUPG/PSPG "
                          "(4: design.md; 12: lethe's 9 (4 nu/h^2)^2).");
        prm.declare_entry("LSIC factor",
                          "1",
                          Patterns::Double(0.),
                          "Multiplies tau_LSIC (residual and Jacobian).");
        prm.declare_entry(
          "Force in strong residual",
          "true",
          Patterns::Bool(),
          "Whether the external nodal force (the spread FSI "
          "force) enters the strong momentum residual of "
          "SUPG/PSPG as a density (nodal force / lumped mass); "
          "without it PSPG turns a force balanced by a pressure "
          "gradient into a spurious divergence.");
        prm.declare_entry("Tau derivative",
                          "automatic",
                          Patterns::Selection("none|magnitude|full|automatic"),
                          "How d tau/du (SUPG, PSPG, LSIC) enters the Newton "
                          "Jacobian: none; magnitude (through |u|, element "
                          "length fixed; smooth); full (exact, also through "
                          "the flow-direction length; non-smooth where the "
                          "flow stops); automatic: full when steady, magnitude "
                          "in time.");
        prm.declare_entry(
          "Tau state",
          "current",
          Patterns::Selection("current|extrapolated"),
          "The velocity tau and the element length are computed from in a "
          "time step: current (the new iterate u^{n+1}; Newton then needs "
          "d tau/du, see Tau derivative) or extrapolated (2 u^n - u^{n-1}, "
          "u^n in the first step: tau is fixed during the step, the Jacobian "
          "exact and the residual smooth, an O(dt^2) change of the scheme). "
          "Steady solves always use current.");
        prm.leave_subsection();
      }

      void
      declare_solvers(ParameterHandler &prm)
      {
        prm.enter_subsection("Nonlinear solver");
        prm.declare_entry("Tolerance",
                          "1e-9",
                          Patterns::Double(0.),
                          "Newton stops when the l2 norm of the residual is "
                          "below this ...");
        prm.declare_entry("Relative tolerance",
                          "0",
                          Patterns::Double(0., 1.),
                          "... or below this times the first residual of the "
                          "step.");
        prm.declare_entry("Max iterations", "20", Patterns::Integer(1), "");
        prm.declare_entry("Line search",
                          "true",
                          Patterns::Bool(),
                          "Backtracking (halving) line search on the residual "
                          "norm.");
        prm.declare_entry(
          "Jacobian reuse",
          "0",
          Patterns::Double(0., 1.),
          "0: a new Jacobian in every Newton iteration. r in (0, 1): keep the "
          "Jacobian, with its factorization or preconditioner, over Newton "
          "iterations and time steps as long as every iteration reduces the "
          "residual at least by the factor r (and the step needs no line "
          "search); a new one when not, when the BDF coefficients change, or "
          "after a mesh change.");
        prm.declare_entry(
          "Jacobian reuse over coupling",
          "false",
          Patterns::Bool(),
          "With Jacobian reuse > 0: a kept Jacobian (and its factorization or "
          "preconditioner) also survives a new coupling term whose groups lie "
          "inside those of the kept sparsity pattern (removing the term keeps "
          "pattern and Jacobian) and a new extra mass, i.e. it may come from "
          "an earlier time step's coupling (FSI/Coupling scheme = implicit). "
          "The residual always has the current term; the contraction test of "
          "Jacobian reuse decides when a new Jacobian is assembled. For a "
          "nearly static coupling (Turek-Hron FSI1) the lagged Jacobian saves "
          "the factorization of every step.");
        prm.declare_entry(
          "Residual",
          "assembled",
          Patterns::Selection("assembled|matrix-free"),
          "How the residual's cell terms are evaluated: assembled (FEValues, "
          "the Jacobian's code) or matrix-free (deal.II's MatrixFree with "
          "FEEvaluation; the same weak form, faster: doc/benchmarks.md). The "
          "Jacobian is assembled either way. matrix-free is refused with "
          "Brownian motion.");
        prm.leave_subsection();

        prm.enter_subsection("Linear solver");
        prm.declare_entry("Method",
                          "gmres",
                          Patterns::Selection("gmres|direct"),
                          "gmres (preconditioned) or direct (Amesos).");
        prm.declare_entry(
          "Operator",
          "assembled",
          Patterns::Selection("assembled|matrix-free"),
          "The Newton matrix in GMRES's products: assembled (the sparse "
          "Jacobian) or matrix-free (J v = (R(u + e v) - R(u)) / e, a finite "
          "difference of the residual, e = 1e-8 (1 + |u|) / |v|, tau from "
          "the stabilization state or frozen at the present iterate: the "
          "Jacobian of the present iterate, while the preconditioner comes "
          "from the assembled, possibly kept, Jacobian). "
          "matrix-free needs Method = gmres and no coupling term (FSI/Coupling "
          "scheme = implicit is refused).");
        prm.declare_entry("Preconditioner",
                          "ilu",
                          Patterns::Selection("ilu|amg|block|pcd|simple"),
                          "Trilinos Ifpack ILU or ML AMG of the monolithic "
                          "Jacobian (GMRES), or block: FGMRES with a block "
                          "triangular preconditioner (ML AMG on the velocity "
                          "block, a Cahouet-Chabard Schur complement "
                          "approximation for the pressure; the DoFs are "
                          "numbered velocity first), or pcd: the same with "
                          "the pressure convection-diffusion Schur "
                          "approximation (Cahouet-Chabard plus the "
                          "convection, p = 0 at the inflow in its "
                          "Laplacian), for convection-dominated flow, or "
                          "simple: the same with the Schur approximation C - "
                          "B' diag(A)^-1 B assembled from the Jacobian's own "
                          "blocks (SIMPLE; fewest iterations on DFG 2D-2).");
        prm.declare_entry("Tolerance",
                          "1e-6",
                          Patterns::Double(0., 1.),
                          "GMRES stops at this residual relative to the "
                          "right-hand side.");
        prm.declare_entry("Max iterations", "1000", Patterns::Integer(1), "");
        prm.declare_entry("GMRES restart", "200", Patterns::Integer(10), "");
        prm.declare_entry("ILU fill", "1", Patterns::Integer(0, 10), "");
        prm.declare_entry("Direct solver",
                          "Amesos_Klu",
                          Patterns::Selection(
                            "Amesos_Klu|Amesos_Mumps|Amesos_Umfpack|"
                            "Amesos_Superludist"),
                          "The Amesos solver of Method = direct.");
        prm.declare_entry("Verbose",
                          "false",
                          Patterns::Bool(),
                          "Print every Newton iteration.");
        prm.leave_subsection();
      }

      std::vector<BoundaryCondition>
      parse_boundary_conditions(ParameterHandler &prm, const unsigned int dim)
      {
        std::vector<BoundaryCondition> boundary_conditions;
        std::set<types::boundary_id>   used_ids;
        prm.enter_subsection("Boundary conditions");
        for (unsigned int i = 0;
             i < NavierStokesParameters::max_boundary_conditions;
             ++i)
          {
            const std::string sub  = "Boundary condition " + std::to_string(i);
            const std::string path = "Boundary conditions/" + sub + "/";
            prm.enter_subsection(sub);
            BoundaryCondition bc;
            bc.name = path;
            for (const auto &s :
                 Utilities::split_string_list(prm.get("Boundary ids")))
              bc.ids.push_back(Utilities::string_to_int(s));
            const std::string type = prm.get("Type");
            using T                = BoundaryCondition::Type;
            bc.type                = type == "noslip"      ? T::noslip
                                     : type == "dirichlet" ? T::dirichlet
                                     : type == "slip"      ? T::slip
                                     : type == "traction"  ? T::traction
                                     : type == "pressure"  ? T::pressure
                                     : type == "periodic"  ? T::periodic
                                                           : T::do_nothing;
            if (type == "electro-osmotic")
              bc.type = T::electro_osmotic;
            if (bc.type == T::dirichlet)
              bc.vector_function = prm.get("Velocity");
            if (bc.type == T::traction)
              bc.vector_function = prm.get("Traction");
            bc.pressure_function  = prm.get("Pressure");
            bc.periodic_id        = prm.get_integer("Periodic boundary id");
            bc.periodic_direction = prm.get_integer("Periodic direction");

            const std::string zeta = prm.get("Zeta potential");
            prm.leave_subsection();
            try
              {
                bc.zeta_potential
                  = parse_zeta_potential(zeta, type, path + "Zeta potential");
              }
            catch (...)
              {
                prm.leave_subsection();
                throw;
              }

            if (bc.ids.empty())
              {
                if (type != "do-nothing")
                  {
                    prm.leave_subsection();
                    throw InputError(path
                                     + "Boundary ids is empty, but the "
                                       "Type is '"
                                     + type + "'");
                  }
                continue;
              }
            for (const auto id : bc.ids)
              if (!used_ids.insert(id).second)
                {
                  prm.leave_subsection();
                  throw InputError(path + "Boundary ids: boundary id "
                                   + std::to_string(id)
                                   + " has more than one boundary condition");
                }
            if (bc.type == T::periodic)
              {
                if (bc.periodic_direction >= dim)
                  {
                    prm.leave_subsection();
                    throw InputError(path + "Periodic direction "
                                     + std::to_string(bc.periodic_direction)
                                     + " is not a direction in "
                                     + std::to_string(dim) + "d");
                  }
                if (bc.ids.size() != 1)
                  {
                    prm.leave_subsection();
                    throw InputError(path
                                     + "Boundary ids: a periodic pair "
                                       "names exactly one id");
                  }
                if (!used_ids.insert(bc.periodic_id).second)
                  {
                    prm.leave_subsection();
                    throw InputError(path + "Periodic boundary id "
                                     + std::to_string(bc.periodic_id)
                                     + " has more than one boundary condition");
                  }
              }
            try
              {
                if (!bc.vector_function.empty())
                  check_function(
                    bc.vector_function,
                    dim,
                    dim,
                    path + (bc.type == T::dirichlet ? "Velocity" : "Traction"));
                if (bc.type == T::pressure)
                  check_function(bc.pressure_function,
                                 1,
                                 dim,
                                 path + "Pressure");
              }
            catch (...)
              {
                prm.leave_subsection();
                throw;
              }
            boundary_conditions.push_back(bc);
          }
        prm.leave_subsection();
        return boundary_conditions;
      }

      void
      parse_stabilization(ParameterHandler &prm, NavierStokesParameters &p)
      {
        using TauDerivative = NavierStokesParameters::TauDerivative;
        prm.enter_subsection("Stabilization");
        p.supg                 = prm.get_bool("SUPG");
        p.pspg                 = prm.get_bool("PSPG");
        p.lsic                 = prm.get_bool("LSIC");
        p.tau_time_term        = prm.get_bool("Tau time term");
        p.tau_viscous_constant = prm.get_double("Tau viscous constant");
        p.lsic_factor          = prm.get_double("LSIC factor");
        p.force_in_residual    = prm.get_bool("Force in strong residual");
        {
          const std::string td = prm.get("Tau derivative");
          p.tau_derivative     = td == "none"        ? TauDerivative::none
                                 : td == "full"      ? TauDerivative::full
                                 : td == "magnitude" ? TauDerivative::magnitude
                                                     : TauDerivative::automatic;
        }
        p.tau_extrapolated = prm.get("Tau state") == "extrapolated";
        prm.leave_subsection();
      }

      void
      parse_solvers(ParameterHandler &prm, NavierStokesParameters &p)
      {
        using LinearSolver   = NavierStokesParameters::LinearSolver;
        using Preconditioner = NavierStokesParameters::Preconditioner;
        prm.enter_subsection("Nonlinear solver");
        p.newton_tolerance          = prm.get_double("Tolerance");
        p.newton_relative_tolerance = prm.get_double("Relative tolerance");
        p.newton_max_iterations     = prm.get_integer("Max iterations");
        p.line_search               = prm.get_bool("Line search");
        p.jacobian_reuse            = prm.get_double("Jacobian reuse");
        if (p.jacobian_reuse >= 1.)
          throw InputError("Nonlinear solver/Jacobian reuse must be below 1");
        p.jacobian_reuse_over_coupling
          = prm.get_bool("Jacobian reuse over coupling");
        p.matrix_free_residual = prm.get("Residual") == "matrix-free";
        prm.leave_subsection();

        prm.enter_subsection("Linear solver");
        p.linear_solver = prm.get("Method") == "direct" ? LinearSolver::direct
                                                        : LinearSolver::gmres;
        p.matrix_free_operator = prm.get("Operator") == "matrix-free";
        if (p.matrix_free_operator && p.linear_solver == LinearSolver::direct)
          throw InputError("Linear solver/Operator = matrix-free needs Linear "
                           "solver/Method = gmres (a direct solver takes the "
                           "assembled matrix)");
        const std::string preconditioner = prm.get("Preconditioner");
        p.preconditioner        = preconditioner == "amg" ? Preconditioner::amg
                                  : preconditioner == "block" ? Preconditioner::block
                                  : preconditioner == "pcd" ? Preconditioner::pcd
                                  : preconditioner == "simple" ? Preconditioner::simple
                                                               : Preconditioner::ilu;
        p.linear_tolerance      = prm.get_double("Tolerance");
        p.linear_max_iterations = prm.get_integer("Max iterations");
        p.gmres_restart         = prm.get_integer("GMRES restart");
        p.ilu_fill              = prm.get_integer("ILU fill");
        p.direct_solver_type    = prm.get("Direct solver");
        // The Selection lists what Amesos can offer; which solvers this
        // Trilinos was built with is known only at run time.
        if (!Amesos().Query(p.direct_solver_type))
          throw InputError("Linear solver/Direct solver = "
                           + p.direct_solver_type
                           + ": this Trilinos has no such Amesos solver "
                             "(Amesos_Klu is always there)");
        p.verbose = prm.get_bool("Verbose");
        prm.leave_subsection();
      }
    } // namespace

    void
    NavierStokesParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Physical properties");
      prm.declare_entry("Density",
                        "1",
                        Patterns::Double(0.),
                        "Fluid density rho.");
      prm.declare_entry("Viscosity",
                        "0.01",
                        Patterns::Double(0.),
                        "Dynamic viscosity mu (the kinematic viscosity is "
                        "mu/rho).");
      prm.leave_subsection();

      TimeStepping::declare_parameters(prm);

      prm.enter_subsection("Mesh");
      MeshParameters::declare_parameters(prm);
      prm.declare_entry("Mapping degree",
                        "1",
                        Patterns::Integer(1, 4),
                        "Polynomial degree of the mapping of the cells (2 "
                        "follows curved boundaries more closely).");
      prm.leave_subsection();

      declare_boundary_conditions(prm, max_boundary_conditions);

      prm.enter_subsection("Pressure reference");
      prm.declare_entry("Point",
                        "",
                        Patterns::Anything(),
                        "A mesh vertex 'x, y[, z]' where the pressure is "
                        "fixed (needed if the velocity is prescribed on the "
                        "whole boundary); empty: none.");
      prm.declare_entry("Value",
                        "0",
                        Patterns::Anything(),
                        "The pressure there, a function of x, y, (z), t.");
      prm.leave_subsection();

      prm.enter_subsection("Body force");
      prm.declare_entry("Force",
                        "",
                        Patterns::Anything(),
                        "Force per unit volume, dim ';'-separated "
                        "expressions in x, y, (z), t (empty: none).");
      prm.leave_subsection();

      prm.enter_subsection("Initial condition");
      prm.declare_entry("Velocity",
                        "",
                        Patterns::Anything(),
                        "dim ';'-separated expressions (empty: zero).");
      prm.declare_entry("Pressure", "0", Patterns::Anything(), "");
      prm.leave_subsection();

      BrownianParameters::declare_parameters(prm);
      declare_stabilization(prm);
      declare_solvers(prm);
    }

    void
    NavierStokesParameters::parse_parameters(ParameterHandler  &prm,
                                             const unsigned int dim,
                                             const std::string &base_directory)
    {
      prm.enter_subsection("Physical properties");
      density   = prm.get_double("Density");
      viscosity = prm.get_double("Viscosity");
      prm.leave_subsection();
      if (!(density > 0))
        throw InputError("Physical properties/Density must be positive");
      if (!(viscosity > 0))
        throw InputError("Physical properties/Viscosity must be positive");

      time.parse_parameters(prm);

      prm.enter_subsection("Mesh");
      mesh.parse_parameters(prm, base_directory);
      mapping_degree = prm.get_integer("Mapping degree");
      prm.leave_subsection();

      boundary_conditions = parse_boundary_conditions(prm, dim);

      prm.enter_subsection("Pressure reference");
      {
        const std::string p = prm.get("Point");
        pressure_value      = prm.get("Value");
        prm.leave_subsection();
        pressure_point.clear();
        if (!p.empty())
          {
            try
              {
                pressure_point = Utilities::string_to_double(
                  Utilities::split_string_list(p, ','));
              }
            catch (...)
              {
                throw InputError("Pressure reference/Point = '" + p
                                 + "' is not a list of numbers");
              }
            if (pressure_point.size() != dim)
              throw InputError("Pressure reference/Point = '" + p
                               + "' must have " + std::to_string(dim)
                               + " coordinates");
            check_function(pressure_value, 1, dim, "Pressure reference/Value");
          }
      }

      prm.enter_subsection("Body force");
      body_force = prm.get("Force");
      prm.leave_subsection();
      if (!body_force.empty())
        check_function(body_force, dim, dim, "Body force/Force");

      prm.enter_subsection("Initial condition");
      initial_velocity = prm.get("Velocity");
      initial_pressure = prm.get("Pressure");
      prm.leave_subsection();
      if (!initial_velocity.empty())
        check_function(initial_velocity,
                       dim,
                       dim,
                       "Initial condition/Velocity");
      check_function(initial_pressure, 1, dim, "Initial condition/Pressure");

      brownian.parse_parameters(prm);
      if (brownian.active() && time.scheme == TimeStepping::Scheme::steady)
        throw InputError("Brownian motion/Temperature > 0 needs a transient "
                         "Time stepping/Scheme");
      parse_stabilization(prm, *this);
      parse_solvers(prm, *this);
      if (matrix_free_residual && brownian.active())
        throw InputError("Nonlinear solver/Residual = matrix-free does not "
                         "evaluate the random stress of Brownian motion: use "
                         "Residual = assembled, or Brownian motion/"
                         "Temperature = 0");
    }
  } // namespace fluid
} // namespace ifem
