#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/stabilization.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      // A dim-component function widened to dim + 1 components (the last,
      // the pressure, zero) as interpolate_boundary_values() wants it.
      template <int dim>
      std::unique_ptr<Function<dim>>
      velocity_function(const std::string &expr, const std::string &name)
      {
        std::string e = expr;
        if (e.empty())
          for (unsigned int d = 0; d < dim; ++d)
            e += d == 0 ? "0" : "; 0";
        // Parsed for its own count first so that the message names dim.
        make_function<dim>(e, dim, name);
        return make_function<dim>(e + "; 0", dim + 1, name);
      }

      // Zeroes the pressure entries of v (locally owned DoFs): an external
      // force or an extra mass acts on the velocity only.
      template <int dim>
      void
      zero_pressure_entries(const DoFHandler<dim>         &dof_handler,
                            const IndexSet                &owned_dofs,
                            TrilinosWrappers::MPI::Vector &v)
      {
        const auto                          &fe = dof_handler.get_fe();
        std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(indices);
              for (unsigned int k = 0; k < indices.size(); ++k)
                if (fe.system_to_component_index(k).first == dim
                    && owned_dofs.is_element(indices[k]))
                  v[indices[k]] = 0;
            }
        v.compress(VectorOperation::insert);
      }

      using TauDerivative = NavierStokesParameters::TauDerivative;

      /** The constants of one assembly: material, BDF and stabilization
          choices. */
      struct Coefficients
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
        TauDerivative tau_derivative;
        bool          differentiate_tau;
        /** The external nodal force's density enters r_M. */
        bool force_density;
      };

      /** The fields an assembly evaluates on a cell (null: not needed). */
      template <int dim>
      struct Fields
      {
        const TrilinosWrappers::MPI::Vector *evaluation_point;
        const TrilinosWrappers::MPI::Vector *stabilization_point;
        const TrilinosWrappers::MPI::Vector *old_solution;
        const TrilinosWrappers::MPI::Vector *older_solution;
        const TrilinosWrappers::MPI::Vector *force_density;
        const Function<dim>                 *body_force;
      };

      /**
       * The cell-local scratch of the assembly: FEValues, the fields at
       * the quadrature points and the shape functions at one quadrature
       * point.
       */
      template <int dim>
      struct CellScratch
      {
        CellScratch(const Mapping<dim>        &mapping,
                    const FiniteElement<dim>  &fe,
                    const Quadrature<dim>     &quadrature,
                    const Quadrature<dim - 1> &face_quadrature)
            : fe_values(mapping,
                        fe,
                        quadrature,
                        update_values | update_gradients | update_hessians
                          | update_quadrature_points | update_JxW_values)
            , fe_face_values(mapping,
                             fe,
                             face_quadrature,
                             update_values | update_normal_vectors
                               | update_quadrature_points | update_JxW_values)
            , n_q(quadrature.size())
            , dofs_per_cell(fe.n_dofs_per_cell())
            , u(n_q)
            , u_old(n_q)
            , u_older(n_q)
            , u_stab(n_q)
            , grad_u(n_q)
            , lap_u(n_q)
            , p(n_q)
            , grad_p(n_q)
            , force_values(n_q, Vector<double>(dim + 1))
            , density_values(n_q)
            , phi_u(dofs_per_cell)
            , grad_phi_u(dofs_per_cell)
            , div_phi_u(dofs_per_cell)
            , lap_phi_u(dofs_per_cell)
            , phi_p(dofs_per_cell)
            , grad_phi_p(dofs_per_cell)
            , supg_test(dofs_per_cell)
            , d_convection(dofs_per_cell)
            , dr_m(dofs_per_cell)
        {
          for (unsigned int k = 0; k < dofs_per_cell; ++k)
            if (fe.system_to_component_index(k).first == dim)
              pressure_shapes.push_back(k);
        }

        /** The fields at the quadrature points of @p cell. */
        void
        reinit(const typename DoFHandler<dim>::active_cell_iterator &cell,
               const Fields<dim>                                    &fields)
        {
          fe_values.reinit(cell);
          const auto &v = fe_values[velocities];
          v.get_function_values(*fields.evaluation_point, u);
          v.get_function_gradients(*fields.evaluation_point, grad_u);
          v.get_function_laplacians(*fields.evaluation_point, lap_u);
          fe_values[pressure].get_function_values(*fields.evaluation_point, p);
          fe_values[pressure].get_function_gradients(*fields.evaluation_point,
                                                     grad_p);
          v.get_function_values(*fields.stabilization_point, u_stab);
          if (fields.old_solution)
            {
              v.get_function_values(*fields.old_solution, u_old);
              v.get_function_values(*fields.older_solution, u_older);
            }
          if (fields.body_force)
            fields.body_force->vector_value_list(
              fe_values.get_quadrature_points(),
              force_values);
          if (fields.force_density)
            v.get_function_values(*fields.force_density, density_values);
          has_body_force = fields.body_force != nullptr;
          diameter       = cell->diameter();
        }

        /** The shape functions at quadrature point @p q, and the gradients
            of the scalar Q1 functions (the pressure's). */
        void
        reinit_shape_functions(const unsigned int q)
        {
          const auto &v = fe_values[velocities];
          for (unsigned int k = 0; k < dofs_per_cell; ++k)
            {
              phi_u[k]                  = v.value(k, q);
              grad_phi_u[k]             = v.gradient(k, q);
              div_phi_u[k]              = v.divergence(k, q);
              const Tensor<3, dim> hess = v.hessian(k, q);
              for (unsigned int c = 0; c < dim; ++c)
                lap_phi_u[k][c] = trace(hess[c]);
              phi_p[k]      = fe_values[pressure].value(k, q);
              grad_phi_p[k] = fe_values[pressure].gradient(k, q);
            }
          scalar_grads.clear();
          for (const unsigned int k : pressure_shapes)
            scalar_grads.push_back(grad_phi_p[k]);
        }

        const FEValuesExtractors::Vector velocities{0};
        const FEValuesExtractors::Scalar pressure{dim};
        FEValues<dim>                    fe_values;
        FEFaceValues<dim>                fe_face_values;
        const unsigned int               n_q;
        const unsigned int               dofs_per_cell;
        std::vector<unsigned int>        pressure_shapes;
        double                           diameter       = 0;
        bool                             has_body_force = false;

        // the fields at the quadrature points
        std::vector<Tensor<1, dim>> u, u_old, u_older, u_stab;
        std::vector<Tensor<2, dim>> grad_u;
        std::vector<Tensor<1, dim>> lap_u;
        std::vector<double>         p;
        std::vector<Tensor<1, dim>> grad_p;
        std::vector<Vector<double>> force_values;
        std::vector<Tensor<1, dim>> density_values;

        // the shape functions at one quadrature point
        std::vector<Tensor<1, dim>> phi_u;
        std::vector<Tensor<2, dim>> grad_phi_u;
        std::vector<double>         div_phi_u;
        std::vector<Tensor<1, dim>> lap_phi_u;
        std::vector<double>         phi_p;
        std::vector<Tensor<1, dim>> grad_phi_p;
        std::vector<Tensor<1, dim>> scalar_grads;
        /** (u.grad) phi_u, rho (a_0 phi_u + (u.grad) phi_u + (phi_u.grad)
            u) and the strong residual r_M linearized in direction phi. */
        std::vector<Tensor<1, dim>> supg_test, d_convection, dr_m;
      };
      /** The state, tau and the strong residual at one quadrature point. */
      template <int dim>
      struct PointData
      {
        Tensor<1, dim> u, u_t, advection, f, r_m;
        Tensor<2, dim> grad_u;
        double         p, div_u;
        /** tau_SUPG/PSPG, the three stabilization parameters as used (0
            for a term switched off) and their derivatives in u. */
        double         tau, tau_s, tau_p, tau_c;
        Tensor<1, dim> dtau_du, dtau_c_du;
      };

      /**
       * d tau / du and d tau_LSIC / du at the stabilization state u_s (the
       * evaluation point) with tau = tau_SUPG(u_s). `full`: with S = sum_a
       * |u.grad N_a| the element length is h = 2|u|/S, so tau_SUPG^-2 =
       * (2/dt)^2 + S^2 + D^2 with D = nu S^2/|u|^2, and tau_LSIC/rho =
       * |u|^2/S (Re_h > 3) or |u|^4/(3 nu S^2) (Re_h <= 3); S is piecewise
       * linear in u. Its derivative grows like 1/|u| where the flow stops
       * (walls) and jumps where u.grad N_a changes sign, which stalls
       * Newton in transient runs; `magnitude` keeps h fixed and
       * differentiates through |u| only, which is smooth and gives the
       * fast convergence.
       */
      template <int dim>
      void
      tau_derivatives(const Coefficients                &coef,
                      const Tensor<1, dim>              &u_s,
                      const double                       h,
                      const double                       tau,
                      const std::vector<Tensor<1, dim>> &scalar_grads,
                      Tensor<1, dim>                    &dtau_du,
                      Tensor<1, dim>                    &dtau_c_du)
      {
        const double rho    = coef.rho;
        const double nu     = coef.nu;
        const double u_norm = u_s.norm();
        const double n2     = u_norm * u_norm;
        if (coef.tau_derivative == TauDerivative::full)
          {
            Tensor<1, dim> g;
            double         S = 0;
            for (const auto &grad_N : scalar_grads)
              {
                const double c = u_s * grad_N;
                S += std::abs(c);
                g += (c > 0 ? 1. : (c < 0 ? -1. : 0.)) * grad_N;
              }
            // c nu / h^2 = (c / 4) nu S^2 / |u|^2
            const double         nu_c = 0.25 * coef.tau_viscous_constant * nu;
            const double         D    = nu_c * S * S / n2;
            const Tensor<1, dim> dD
              = nu_c * (2. * S / n2 * g - 2. * S * S / (n2 * n2) * u_s);
            dtau_du = -0.5 * tau * tau * tau * (2. * S * g + 2. * D * dD);
            if (n2 / (nu * S) > 3.)
              dtau_c_du = rho * (2. / S * u_s - n2 / (S * S) * g);
            else
              dtau_c_du
                = rho / (3. * nu)
                  * (4. * n2 / (S * S) * u_s - 2. * n2 * n2 / (S * S * S) * g);
          }
        else
          {
            // h fixed: tau^-2 = ... + 4|u|^2/h^2 + ...,
            // tau_LSIC/rho = h|u|/2 or h^2|u|^2/(12 nu).
            dtau_du = -0.5 * tau * tau * tau * 8. / (h * h) * u_s;
            if (u_norm * h / (2. * nu) > 3.)
              dtau_c_du = rho * h / (2. * u_norm) * u_s;
            else
              dtau_c_du = rho * h * h / (6. * nu) * u_s;
          }
        if (!coef.supg && !coef.pspg)
          dtau_du = 0;
        if (!coef.lsic)
          dtau_c_du = 0;
        dtau_c_du *= coef.lsic_factor;
      }

      /** The state, tau (from the stabilization state) and the strong
          momentum residual r_M at quadrature point @p q. */
      template <int dim>
      void
      evaluate_point(const Coefficients     &coef,
                     const CellScratch<dim> &s,
                     const unsigned int      q,
                     PointData<dim>         &pt)
      {
        pt.u      = s.u[q];
        pt.grad_u = s.grad_u[q];
        pt.p      = s.p[q];

        // The element length in the flow direction from the scalar Q1
        // shape functions.
        const Tensor<1, dim> &u_s    = s.u_stab[q];
        const double          u_norm = u_s.norm();
        const double h = flow_direction_length(u_s, s.scalar_grads, s.diameter);
        pt.tau         = tau_supg(u_norm,
                          h,
                          coef.nu,
                          coef.dt_tau,
                          coef.tau_viscous_constant);
        pt.tau_s       = coef.supg ? pt.tau : 0.;
        pt.tau_p       = coef.pspg ? pt.tau : 0.;
        pt.tau_c       = coef.lsic ? coef.lsic_factor * coef.rho
                                 * tau_lsic(u_norm, h, coef.nu)
                                   : 0.;
        pt.dtau_du     = Tensor<1, dim>();
        pt.dtau_c_du   = Tensor<1, dim>();
        // zero where h falls back to the diameter
        if (coef.differentiate_tau && h != s.diameter)
          tau_derivatives(coef,
                          u_s,
                          h,
                          pt.tau,
                          s.scalar_grads,
                          pt.dtau_du,
                          pt.dtau_c_du);

        pt.f = Tensor<1, dim>();
        if (s.has_body_force)
          for (unsigned int d = 0; d < dim; ++d)
            pt.f[d] = s.force_values[q][d];
        pt.u_t       = coef.transient ? coef.a0 * s.u[q] + coef.a1 * s.u_old[q]
                                    + coef.a2 * s.u_older[q]
                                      : Tensor<1, dim>();
        pt.advection = s.grad_u[q] * s.u[q];
        pt.div_u     = trace(s.grad_u[q]);
        // The strong momentum residual r_M; it contains the external nodal
        // force as a density (the Galerkin term keeps the nodal force
        // itself), so that a force balanced by a pressure gradient leaves
        // r_M = 0 and PSPG does not turn it into a divergence.
        pt.r_m
          = coef.rho * (pt.u_t + pt.advection) - coef.mu * s.lap_u[q]
            + s.grad_p[q] - pt.f
            - (coef.force_density ? s.density_values[q] : Tensor<1, dim>());
      }

      /**
       * @name The terms of the residual and the Jacobian
       *
       * Each adds its part of the residual of test function i (and of the
       * Jacobian entry (i, j)) at one quadrature point to @p r (@p a), in a
       * fixed order: Galerkin with the time term, SUPG, PSPG, LSIC, the
       * d tau/du block.
       */
      /** @{ */

      /** (rho du/dt + rho u.grad u - f, v) + (mu grad u, grad v)
          - (p, div v) + (q, div u) */
      template <int dim>
      void
      galerkin_residual(const Coefficients     &coef,
                        const PointData<dim>   &pt,
                        const CellScratch<dim> &s,
                        const unsigned int      i,
                        double                 &r)
      {
        r += (coef.rho * (pt.u_t + pt.advection) - pt.f) * s.phi_u[i];
        r += coef.mu * scalar_product(pt.grad_u, s.grad_phi_u[i]);
        r -= pt.p * s.div_phi_u[i];
        r += s.phi_p[i] * pt.div_u;
      }

      template <int dim>
      void
      galerkin_jacobian(const Coefficients     &coef,
                        const CellScratch<dim> &s,
                        const unsigned int      i,
                        const unsigned int      j,
                        double                 &a)
      {
        a += s.d_convection[j] * s.phi_u[i];
        a += coef.mu * scalar_product(s.grad_phi_u[j], s.grad_phi_u[i]);
        a -= s.phi_p[j] * s.div_phi_u[i];
        a += s.phi_p[i] * s.div_phi_u[j];
      }

      /** (tau (u.grad) v, r_M) */
      template <int dim>
      void
      supg_residual(const PointData<dim>   &pt,
                    const CellScratch<dim> &s,
                    const unsigned int      i,
                    double                 &r)
      {
        r += pt.tau_s * s.supg_test[i] * pt.r_m;
      }

      /** The test function (u.grad)v depends on u too. */
      template <int dim>
      void
      supg_jacobian(const PointData<dim>   &pt,
                    const CellScratch<dim> &s,
                    const unsigned int      i,
                    const unsigned int      j,
                    double                 &a)
      {
        a += pt.tau_s
             * (s.supg_test[i] * s.dr_m[j]
                + (s.grad_phi_u[i] * s.phi_u[j]) * pt.r_m);
      }

      /** (tau/rho grad q, r_M) */
      template <int dim>
      void
      pspg_residual(const Coefficients     &coef,
                    const PointData<dim>   &pt,
                    const CellScratch<dim> &s,
                    const unsigned int      i,
                    double                 &r)
      {
        r += pt.tau_p / coef.rho * s.grad_phi_p[i] * pt.r_m;
      }

      template <int dim>
      void
      pspg_jacobian(const Coefficients     &coef,
                    const PointData<dim>   &pt,
                    const CellScratch<dim> &s,
                    const unsigned int      i,
                    const unsigned int      j,
                    double                 &a)
      {
        a += pt.tau_p / coef.rho * s.grad_phi_p[i] * s.dr_m[j];
      }

      /** (rho tau_LSIC div u, div v) */
      template <int dim>
      void
      lsic_residual(const PointData<dim>   &pt,
                    const CellScratch<dim> &s,
                    const unsigned int      i,
                    double                 &r)
      {
        r += pt.tau_c * pt.div_u * s.div_phi_u[i];
      }

      template <int dim>
      void
      lsic_jacobian(const PointData<dim>   &pt,
                    const CellScratch<dim> &s,
                    const unsigned int      i,
                    const unsigned int      j,
                    double                 &a)
      {
        a += pt.tau_c * s.div_phi_u[j] * s.div_phi_u[i];
      }

      /** The terms of d tau_LSIC/du and d tau_SUPG/du (zero unless
          Coefficients::differentiate_tau). */
      template <int dim>
      void
      tau_derivative_jacobian(const Coefficients     &coef,
                              const PointData<dim>   &pt,
                              const CellScratch<dim> &s,
                              const unsigned int      i,
                              const unsigned int      j,
                              double                 &a)
      {
        a += (pt.dtau_c_du * s.phi_u[j]) * pt.div_u * s.div_phi_u[i];
        const double dtau = pt.dtau_du * s.phi_u[j];
        if (dtau != 0.)
          a += dtau
               * ((coef.supg ? s.supg_test[i] * pt.r_m : 0.)
                  + (coef.pspg ? s.grad_phi_p[i] * pt.r_m / coef.rho : 0.));
      }
      /** @} */

      /** The cell terms of residual (into @p cell_rhs, as -R) and, if
          @p assemble_matrix, Jacobian of the cell in @p s. */
      template <int dim>
      void
      assemble_cell_terms(const Coefficients &coef,
                          CellScratch<dim>   &s,
                          const bool          assemble_matrix,
                          FullMatrix<double> &cell_matrix,
                          Vector<double>     &cell_rhs)
      {
        PointData<dim> pt;
        for (unsigned int q = 0; q < s.n_q; ++q)
          {
            const double JxW = s.fe_values.JxW(q);
            s.reinit_shape_functions(q);
            evaluate_point(coef, s, q, pt);
            for (unsigned int k = 0; k < s.dofs_per_cell; ++k)
              s.supg_test[k] = s.grad_phi_u[k] * pt.u;
            if (assemble_matrix)
              for (unsigned int k = 0; k < s.dofs_per_cell; ++k)
                {
                  s.d_convection[k]
                    = coef.rho
                      * (coef.a0 * s.phi_u[k] + s.grad_phi_u[k] * pt.u
                         + pt.grad_u * s.phi_u[k]);
                  s.dr_m[k] = s.d_convection[k] - coef.mu * s.lap_phi_u[k]
                              + s.grad_phi_p[k];
                }

            for (unsigned int i = 0; i < s.dofs_per_cell; ++i)
              {
                double r = 0;
                galerkin_residual(coef, pt, s, i, r);
                supg_residual(pt, s, i, r);
                pspg_residual(coef, pt, s, i, r);
                lsic_residual(pt, s, i, r);
                cell_rhs(i) -= r * JxW;

                if (!assemble_matrix)
                  continue;
                for (unsigned int j = 0; j < s.dofs_per_cell; ++j)
                  {
                    double a = 0;
                    galerkin_jacobian(coef, s, i, j, a);
                    supg_jacobian(pt, s, i, j, a);
                    pspg_jacobian(coef, pt, s, i, j, a);
                    lsic_jacobian(pt, s, i, j, a);
                    tau_derivative_jacobian(coef, pt, s, i, j, a);
                    cell_matrix(i, j) += a * JxW;
                  }
              }
          }
      }

      /** Traction and pressure boundaries: - (t, v)_Gamma into
          @p cell_rhs. */
      template <int dim>
      void
      assemble_boundary_terms(
        const typename DoFHandler<dim>::active_cell_iterator &cell,
        const std::vector<BoundaryCondition>                 &conditions,
        const std::vector<std::unique_ptr<Function<dim>>>    &functions,
        CellScratch<dim>                                     &s,
        Vector<double>                                       &cell_rhs)
      {
        using T                    = BoundaryCondition::Type;
        FEFaceValues<dim> &fe_face = s.fe_face_values;
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            for (unsigned int b = 0; b < conditions.size(); ++b)
              {
                const auto &bc = conditions[b];
                if ((bc.type != T::traction && bc.type != T::pressure)
                    || std::find(bc.ids.begin(),
                                 bc.ids.end(),
                                 face->boundary_id())
                         == bc.ids.end())
                  continue;
                fe_face.reinit(cell, face);
                for (unsigned int q = 0; q < fe_face.n_quadrature_points; ++q)
                  {
                    const Point<dim> &x = fe_face.quadrature_point(q);
                    Tensor<1, dim>    t;
                    if (bc.type == T::pressure)
                      t = -functions[b]->value(x) * fe_face.normal_vector(q);
                    else
                      for (unsigned int d = 0; d < dim; ++d)
                        t[d] = functions[b]->value(x, d);
                    for (unsigned int i = 0; i < s.dofs_per_cell; ++i)
                      cell_rhs(i) += t * fe_face[s.velocities].value(i, q)
                                     * fe_face.JxW(q);
                  }
              }
      }
    } // namespace

    template <int dim>
    NavierStokes<dim>::NavierStokes(const MPI_Comm                comm,
                                    const NavierStokesParameters &parameters)
        : comm(comm)
        , params(parameters)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
        , timer(comm, pcout, TimerOutput::never, TimerOutput::wall_times)
        // p4est balances the mesh 2:1 itself; deal.II's smoothing on top of
        // it only needs the vertex level difference.
        , triangulation(comm,
                        Triangulation<dim>::limit_level_difference_at_vertices)
        , mapping(parameters.mapping_degree)
        , fe(FE_Q<dim>(1), dim, FE_Q<dim>(1), 1)
        , dof_handler(triangulation)
    {
      // One function object per boundary condition, in the order of the
      // parameters; the types without a function get a null entry.
      for (const auto &bc : params.boundary_conditions)
        {
          using T = BoundaryCondition::Type;
          if (bc.type == T::dirichlet)
            boundary_functions.push_back(
              velocity_function<dim>(bc.vector_function, bc.name + "Velocity"));
          else if (bc.type == T::traction)
            boundary_functions.push_back(
              make_function<dim>(bc.vector_function.empty()
                                   ? (dim == 2 ? "0;0" : "0;0;0")
                                   : bc.vector_function,
                                 dim,
                                 bc.name + "Traction"));
          else if (bc.type == T::pressure)
            boundary_functions.push_back(
              make_function<dim>(bc.pressure_function,
                                 1,
                                 bc.name + "Pressure"));
          else
            boundary_functions.push_back(nullptr);
        }
      if (!params.body_force.empty())
        body_force
          = make_function<dim>(params.body_force, dim, "Body force/Force");
      if (!params.pressure_point.empty())
        pressure_value = make_function<dim>(params.pressure_value,
                                            1,
                                            "Pressure reference/Value");
    }

    template <int dim>
    NavierStokes<dim>::~NavierStokes()
    {
      dof_handler.clear();
    }

    template <int dim>
    void
    NavierStokes<dim>::make_coarse_mesh()
    {
      // p4est needs the periodic pairs on the coarse mesh, so the mesh is
      // created unrefined and refined in make_mesh().
      MeshParameters coarse         = params.mesh;
      coarse.global_refinements     = 0;
      coarse.local_refinement_boxes = {};
      create_mesh(triangulation, coarse);

      std::vector<
        GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>>
        pairs;
      for (const auto &bc : params.boundary_conditions)
        if (bc.type == BoundaryCondition::Type::periodic)
          GridTools::collect_periodic_faces(triangulation,
                                            bc.ids[0],
                                            bc.periodic_id,
                                            bc.periodic_direction,
                                            pairs);
      if (!pairs.empty())
        triangulation.add_periodicity(pairs);

      const std::vector<types::boundary_id> existing
        = triangulation.get_boundary_ids();
      for (const auto &bc : params.boundary_conditions)
        {
          std::vector<types::boundary_id> ids = bc.ids;
          if (bc.type == BoundaryCondition::Type::periodic)
            ids.push_back(bc.periodic_id);
          for (const auto id : ids)
            if (std::find(existing.begin(), existing.end(), id)
                == existing.end())
              throw InputError(bc.name
                               + "Boundary ids: the mesh has no "
                                 "boundary id "
                               + std::to_string(id));
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::make_mesh()
    {
      TimerOutput::Scope scope(timer, "mesh");
      make_coarse_mesh();
      triangulation.refine_global(params.mesh.global_refinements);
      for (const auto &box : params.mesh.local_refinement_boxes)
        {
          if (box.lower.size() != dim)
            throw InputError("Mesh/Local refinement boxes: a box of "
                             "dimension "
                             + std::to_string(box.lower.size()) + " in "
                             + std::to_string(dim) + "d");
          for (unsigned int level = 0; level < box.levels; ++level)
            {
              for (const auto &cell : triangulation.active_cell_iterators())
                if (cell->is_locally_owned())
                  {
                    const Point<dim> c      = cell->center();
                    bool             inside = true;
                    for (unsigned int d = 0; d < dim; ++d)
                      inside = inside && c[d] >= box.lower[d]
                               && c[d] <= box.upper[d];
                    if (inside)
                      cell->set_refine_flag();
                  }
              triangulation.execute_coarsening_and_refinement();
            }
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::setup_dofs()
    {
      TimerOutput::Scope scope(timer, "setup");
      dof_handler.distribute_dofs(fe);
      owned_dofs    = dof_handler.locally_owned_dofs();
      relevant_dofs = DoFTools::extract_locally_relevant_dofs(dof_handler);

      periodic_dof_faces.clear();
      for (const auto &bc : params.boundary_conditions)
        if (bc.type == BoundaryCondition::Type::periodic)
          GridTools::collect_periodic_faces(dof_handler,
                                            bc.ids[0],
                                            bc.periodic_id,
                                            bc.periodic_direction,
                                            periodic_dof_faces);

      make_constraints(current_time);

      // The DoF numbering changes: a coupling term's groups are stale. The
      // solvers of the old matrix go before it (see
      // update_coupling_sparsity()).
      coupling_term.reset();
      direct_solver.reset();
      preconditioner.reset();
      make_sparsity_pattern();
      system_rhs.reinit(owned_dofs, comm);
      solution.reinit(owned_dofs, relevant_dofs, comm);
      old_solution.reinit(owned_dofs, relevant_dofs, comm);
      older_solution.reinit(owned_dofs, relevant_dofs, comm);
      time_derivative.reinit(owned_dofs, relevant_dofs, comm);
      has_external_force = false;
      has_extra_mass     = false;
      jacobian_valid     = false;
      resolvable         = false;
      lumped_mass.clear();
      direct_solver.reset();
      preconditioner.reset();
    }

    template <int dim>
    void
    NavierStokes<dim>::make_sparsity_pattern()
    {
      if (!coupling_term)
        {
          pattern_groups.clear();
          coupling_constraints.clear();
          coupling_state.clear();
          DynamicSparsityPattern dsp(relevant_dofs);
          DoFTools::make_sparsity_pattern(dof_handler,
                                          dsp,
                                          zero_constraints,
                                          false);
          SparsityTools::distribute_sparsity_pattern(dsp,
                                                     owned_dofs,
                                                     comm,
                                                     relevant_dofs);
          system_matrix.reinit(owned_dofs, owned_dofs, dsp, comm);
          return;
        }

      // 1. The groups of all ranks, on every rank: a block may be returned
      //    by any rank, which then writes into the rows of its DoFs.
      const std::vector<std::vector<types::global_dof_index>> groups
        = gather_coupling_groups(*coupling_term);
      IndexSet group_dofs(dof_handler.n_dofs());
      for (const auto &g : groups)
        group_dofs.add_indices(g.begin(), g.end());
      group_dofs.compress();
      pattern_groups = groups;

      // 2. The zero constraints of the group DoFs that are not locally
      //    relevant come from their owners (who know them completely):
      //    [dof, n, master_1, weight_1, ..., master_n, weight_n] as doubles
      //    (DoF indices are exact in a double up to 2^53).
      std::vector<double> own_lines;
      for (const auto i : group_dofs)
        if (owned_dofs.is_element(i) && zero_constraints.is_constrained(i))
          {
            const auto *entries = zero_constraints.get_constraint_entries(i);
            own_lines.push_back(i);
            own_lines.push_back(entries ? entries->size() : 0);
            if (entries)
              for (const auto &e : *entries)
                {
                  own_lines.push_back(e.first);
                  own_lines.push_back(e.second);
                }
          }
      const auto all_lines = Utilities::MPI::all_gather(comm, own_lines);
      IndexSet   stored    = relevant_dofs;
      stored.add_indices(group_dofs);
      for (const auto &l : all_lines)
        for (std::size_t k = 0; k < l.size(); k += 2 + 2 * l[k + 1])
          for (unsigned int e = 0; e < l[k + 1]; ++e)
            stored.add_index(
              static_cast<types::global_dof_index>(l[k + 2 + 2 * e]));
      stored.compress();
      coupling_constraints.clear();
      coupling_constraints.reinit(stored);
      for (const auto &line : zero_constraints.get_lines())
        {
          coupling_constraints.add_line(line.index);
          coupling_constraints.add_entries(line.index, line.entries);
        }
      for (const auto &l : all_lines)
        for (std::size_t k = 0; k < l.size(); k += 2 + 2 * l[k + 1])
          {
            const auto i = static_cast<types::global_dof_index>(l[k]);
            if (coupling_constraints.is_constrained(i))
              continue;
            coupling_constraints.add_line(i);
            for (unsigned int e = 0; e < l[k + 1]; ++e)
              coupling_constraints.add_entry(
                i,
                static_cast<types::global_dof_index>(l[k + 2 + 2 * e]),
                l[k + 3 + 2 * e]);
          }
      coupling_constraints.close();

      // 3. The pattern: the cell couplings plus all pairs of every group,
      //    condensed. Its rows are every row this rank may write into (the
      //    group DoFs and their masters too), so that the matrix gets them
      //    as non-local rows and distribute_sparsity_pattern sends them to
      //    their owners.
      DynamicSparsityPattern dsp(stored.size(), stored.size(), stored);
      DoFTools::make_sparsity_pattern(dof_handler,
                                      dsp,
                                      zero_constraints,
                                      false);
      for (const auto &g : groups)
        coupling_constraints.add_entries_local_to_global(g, dsp, false);
      SparsityTools::distribute_sparsity_pattern(dsp, owned_dofs, comm, stored);
      system_matrix.reinit(owned_dofs, owned_dofs, dsp, comm);

      IndexSet ghosts = relevant_dofs;
      ghosts.add_indices(group_dofs);
      ghosts.compress();
      coupling_state.reinit(owned_dofs, ghosts, comm);
    }

    template <int dim>
    void
    NavierStokes<dim>::set_coupling_term(
      std::shared_ptr<CouplingTerm<dim>> term)
    {
      if (!term && !coupling_term)
        return;
      if (params.jacobian_reuse > 0. && params.jacobian_reuse_over_coupling)
        {
          // A lagged Jacobian: the pattern (a superset is harmless: its
          // extra entries stay zero), the matrix and its factorization are
          // kept when the new groups fit the pattern's.
          if (!term)
            {
              coupling_term.reset();
              return;
            }
          if (!pattern_groups.empty())
            {
              const auto groups = gather_coupling_groups(*term);
              bool       fit    = groups.size() == pattern_groups.size();
              for (std::size_t k = 0; fit && k < groups.size(); ++k)
                fit = std::includes(pattern_groups[k].begin(),
                                    pattern_groups[k].end(),
                                    groups[k].begin(),
                                    groups[k].end());
              // (every rank has all groups: the same decision everywhere)
              if (fit)
                {
                  coupling_term = term;
                  return;
                }
            }
        }
      coupling_term = term;
      update_coupling_sparsity();
    }

    template <int dim>
    std::vector<std::vector<types::global_dof_index>>
    NavierStokes<dim>::gather_coupling_groups(
      const CouplingTerm<dim> &term) const
    {
      std::vector<types::global_dof_index> flat;
      for (const auto &g : term.coupling_groups())
        {
          flat.push_back(g.size());
          for (const auto i : g)
            {
              AssertThrow(i < dof_handler.n_dofs(),
                          ExcMessage("CouplingTerm::coupling_groups: DoF "
                                     + std::to_string(i) + " >= n_dofs "
                                     + std::to_string(dof_handler.n_dofs())));
              flat.push_back(i);
            }
        }
      const auto all_flat = Utilities::MPI::all_gather(comm, flat);
      std::vector<std::vector<types::global_dof_index>> groups;
      for (const auto &f : all_flat)
        for (std::size_t k = 0; k < f.size(); k += 1 + f[k])
          {
            groups.emplace_back(f.begin() + k + 1, f.begin() + k + 1 + f[k]);
            auto &sorted = groups.back();
            std::sort(sorted.begin(), sorted.end());
            sorted.erase(std::unique(sorted.begin(), sorted.end()),
                         sorted.end());
          }
      return groups;
    }

    template <int dim>
    void
    NavierStokes<dim>::update_coupling_sparsity()
    {
      TimerOutput::Scope scope(timer, "setup");
      // A new matrix: the kept factorization or preconditioner belongs to
      // the old one. Released first: Amesos_Mumps' destructor touches the
      // matrix it factored (a segmentation fault after reinit()).
      jacobian_valid = false;
      direct_solver.reset();
      preconditioner.reset();
      make_sparsity_pattern();
    }

    template <int dim>
    void
    NavierStokes<dim>::assemble_coupling_term(
      const TrilinosWrappers::MPI::Vector &evaluation_point,
      const bool                           assemble_matrix)
    {
      // The state on every group DoF, whichever rank owns it (through an
      // owned vector: between two ghosted layouts, operator= would copy the
      // layout instead of importing).
      TrilinosWrappers::MPI::Vector owned_point(owned_dofs, comm);
      owned_point    = evaluation_point;
      coupling_state = owned_point;
      std::vector<CouplingBlock> blocks;
      coupling_term->blocks(coupling_state, assemble_matrix, blocks);
      FullMatrix<double> minus_jacobian;
      for (const auto &b : blocks)
        {
          AssertThrow(b.force.size() == b.dofs.size(),
                      ExcMessage("CouplingBlock: force has "
                                 + std::to_string(b.force.size())
                                 + " entries for "
                                 + std::to_string(b.dofs.size()) + " DoFs"));
          if (assemble_matrix && b.jacobian.m() > 0)
            {
              AssertThrow(b.jacobian.m() == b.dofs.size()
                            && b.jacobian.n() == b.dofs.size(),
                          ExcMessage("CouplingBlock: jacobian is not "
                                     "dofs x dofs"));
              minus_jacobian = b.jacobian;
              minus_jacobian *= -1.;
              coupling_constraints.distribute_local_to_global(minus_jacobian,
                                                              b.force,
                                                              b.dofs,
                                                              system_matrix,
                                                              system_rhs);
            }
          else
            coupling_constraints.distribute_local_to_global(b.force,
                                                            b.dofs,
                                                            system_rhs);
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::make_constraints(const double t)
    {
      using T = BoundaryCondition::Type;
      const FEValuesExtractors::Vector velocities(0);
      const ComponentMask velocity_mask = fe.component_mask(velocities);

      for (const bool homogeneous : {false, true})
        {
          AffineConstraints<double> &c
            = homogeneous ? zero_constraints : constraints;
          c.clear();
          c.reinit(relevant_dofs);
          DoFTools::make_hanging_node_constraints(dof_handler, c);
          if (!periodic_dof_faces.empty())
            DoFTools::make_periodicity_constraints<dim, dim>(periodic_dof_faces,
                                                             c);
          // No-slip first: a DoF already constrained keeps its first
          // constraint, so walls win over an inflow profile at corners.
          for (const auto &bc : params.boundary_conditions)
            if (bc.type == T::noslip)
              for (const auto id : bc.ids)
                VectorTools::interpolate_boundary_values(
                  mapping,
                  dof_handler,
                  id,
                  Functions::ZeroFunction<dim>(dim + 1),
                  c,
                  velocity_mask);
          for (unsigned int i = 0; i < params.boundary_conditions.size(); ++i)
            {
              const auto &bc = params.boundary_conditions[i];
              if (bc.type != T::dirichlet)
                continue;
              boundary_functions[i]->set_time(t);
              for (const auto id : bc.ids)
                {
                  if (homogeneous)
                    VectorTools::interpolate_boundary_values(
                      mapping,
                      dof_handler,
                      id,
                      Functions::ZeroFunction<dim>(dim + 1),
                      c,
                      velocity_mask);
                  else
                    VectorTools::interpolate_boundary_values(
                      mapping,
                      dof_handler,
                      id,
                      *boundary_functions[i],
                      c,
                      velocity_mask);
                }
            }
          std::set<types::boundary_id> slip_ids;
          for (const auto &bc : params.boundary_conditions)
            if (bc.type == T::slip)
              slip_ids.insert(bc.ids.begin(), bc.ids.end());
          if (!slip_ids.empty())
            VectorTools::compute_no_normal_flux_constraints(dof_handler,
                                                            0,
                                                            slip_ids,
                                                            c,
                                                            mapping);

          if (!params.pressure_point.empty())
            {
              Point<dim> p;
              for (unsigned int d = 0; d < dim; ++d)
                p[d] = params.pressure_point[d];
              double value = 0;
              if (!homogeneous)
                {
                  pressure_value->set_time(t);
                  value = pressure_value->value(p);
                }
              // The pressure DoF at the point; if it is a periodic slave
              // (i = j), its master j is pinned instead, which pins both
              // (pinning nothing left p undetermined: a singular matrix).
              // The DoF is shared by all ranks, so that every rank that
              // sees it pins it, also one that sees only the master.
              bool                    found  = false;
              types::global_dof_index target = numbers::invalid_dof_index;
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (!cell->is_artificial())
                  for (const unsigned int v : cell->vertex_indices())
                    if (cell->vertex(v).distance(p) < 1e-8 * cell->diameter())
                      {
                        types::global_dof_index i
                          = cell->vertex_dof_index(v, dim);
                        found = true;
                        for (unsigned int k = 0; k < dim && c.is_constrained(i);
                             ++k)
                          {
                            const auto *entries = c.get_constraint_entries(i);
                            if (entries == nullptr || entries->size() != 1
                                || (*entries)[0].second != 1.
                                || c.get_inhomogeneity(i) != 0.)
                              break;
                            i = (*entries)[0].first;
                          }
                        target = std::min(target, i);
                      }
              target = Utilities::MPI::min(target, comm);
              if (Utilities::MPI::max(found ? 1 : 0, comm) == 0)
                {
                  std::ostringstream os;
                  os << p;
                  throw InputError("Pressure reference/Point = (" + os.str()
                                   + ") is not a vertex of the mesh");
                }
              bool pinned = false;
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (!cell->is_artificial())
                  for (const unsigned int v : cell->vertex_indices())
                    if (cell->vertex_dof_index(v, dim) == target
                        && c.can_store_line(target))
                      {
                        if (!c.is_constrained(target))
                          {
                            c.add_line(target);
                            c.set_inhomogeneity(target, value);
                          }
                        pinned = pinned
                                 || (c.get_constraint_entries(target)->empty()
                                     && c.get_inhomogeneity(target) == value);
                      }
              if (Utilities::MPI::max(pinned ? 1 : 0, comm) == 0)
                {
                  std::ostringstream os;
                  os << p;
                  throw InputError("Pressure reference/Point = (" + os.str()
                                   + "): the pressure there is already "
                                     "constrained (a hanging node?); choose "
                                     "another vertex");
                }
            }
          c.close();
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::setup()
    {
      current_time = 0;
      current_step = 0;
      setup_dofs();

      std::string v = params.initial_velocity;
      if (v.empty())
        for (unsigned int d = 0; d < dim; ++d)
          v += d == 0 ? "0" : "; 0";
      const auto initial = make_function<dim>(v + ";" + params.initial_pressure,
                                              dim + 1,
                                              "Initial condition");
      set_initial_condition(*initial);
    }

    template <int dim>
    void
    NavierStokes<dim>::set_initial_condition(const Function<dim> &initial)
    {
      TrilinosWrappers::MPI::Vector owned(owned_dofs, comm);
      VectorTools::interpolate(mapping, dof_handler, initial, owned);
      constraints.distribute(owned);
      solution        = owned;
      old_solution    = owned;
      older_solution  = owned;
      time_derivative = 0;
    }

    template <int dim>
    void
    NavierStokes<dim>::assemble(
      const TrilinosWrappers::MPI::Vector &evaluation_point,
      const bool                           assemble_matrix,
      const TrilinosWrappers::MPI::Vector *stabilization_point)
    {
      TimerOutput::Scope scope(timer,
                               assemble_matrix ? "assemble Jacobian"
                                               : "assemble residual");
      Timer              assembly_timer;
      if (assemble_matrix)
        {
          system_matrix = 0;
          // A matrix assembled from outside newton() is not the one the
          // kept factorization belongs to.
          jacobian_valid = false;
        }
      system_rhs = 0;

      Coefficients coef;
      coef.rho         = params.density;
      coef.mu          = params.viscosity;
      coef.nu          = coef.mu / coef.rho;
      coef.transient   = bdf[0] != 0.;
      coef.dt_tau      = coef.transient && params.tau_time_term ? bdf_dt : 0.;
      coef.a0          = coef.transient ? bdf[0] / bdf_dt : 0.;
      coef.a1          = coef.transient ? bdf[1] / bdf_dt : 0.;
      coef.a2          = coef.transient ? bdf[2] / bdf_dt : 0.;
      coef.supg        = params.supg;
      coef.pspg        = params.pspg;
      coef.lsic        = params.lsic;
      coef.lsic_factor = params.lsic_factor;
      coef.tau_viscous_constant = params.tau_viscous_constant;
      coef.tau_derivative
        = freeze_tau ? TauDerivative::none
          : params.tau_derivative != TauDerivative::automatic
            ? params.tau_derivative
            : (coef.transient ? TauDerivative::magnitude : TauDerivative::full);
      coef.differentiate_tau = assemble_matrix && stabilization_point == nullptr
                               && coef.tau_derivative != TauDerivative::none;
      // The external nodal force as a density (nodal force over lumped
      // mass), for the strong residual of SUPG/PSPG only.
      coef.force_density = has_external_force && params.force_in_residual;

      Fields<dim> fields;
      fields.evaluation_point = &evaluation_point;
      fields.stabilization_point
        = stabilization_point ? stabilization_point : &evaluation_point;
      fields.old_solution   = coef.transient ? &old_solution : nullptr;
      fields.older_solution = coef.transient ? &older_solution : nullptr;
      fields.force_density
        = coef.force_density ? &external_force_density : nullptr;
      fields.body_force = body_force.get();

      if (body_force)
        body_force->set_time(current_time);
      for (unsigned int i = 0; i < params.boundary_conditions.size(); ++i)
        if (boundary_functions[i])
          boundary_functions[i]->set_time(current_time);

      CellScratch<dim> scratch(mapping, fe, QGauss<dim>(2), QGauss<dim - 1>(2));
      const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
      FullMatrix<double> cell_matrix(dofs_per_cell, dofs_per_cell);
      Vector<double>     cell_rhs(dofs_per_cell);
      std::vector<types::global_dof_index> dof_indices(dofs_per_cell);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            scratch.reinit(cell, fields);
            cell_matrix = 0;
            cell_rhs    = 0;
            assemble_cell_terms(coef,
                                scratch,
                                assemble_matrix,
                                cell_matrix,
                                cell_rhs);
            assemble_boundary_terms(cell,
                                    params.boundary_conditions,
                                    boundary_functions,
                                    scratch,
                                    cell_rhs);
            cell->get_dof_indices(dof_indices);
            if (assemble_matrix)
              zero_constraints.distribute_local_to_global(cell_matrix,
                                                          cell_rhs,
                                                          dof_indices,
                                                          system_matrix,
                                                          system_rhs);
            else
              zero_constraints.distribute_local_to_global(cell_rhs,
                                                          dof_indices,
                                                          system_rhs);
          }

      if (has_extra_mass && coef.transient)
        assemble_extra_mass(evaluation_point, assemble_matrix);

      const double cells_time = assembly_timer.wall_time();
      if (coupling_term)
        assemble_coupling_term(evaluation_point, assemble_matrix);

      if (assemble_matrix)
        system_matrix.compress(VectorOperation::add);
      if (params.verbose && assemble_matrix)
        pcout << "    assembly: cells " << cells_time << " s, coupling "
              << assembly_timer.wall_time() - cells_time << " s" << std::endl;
      system_rhs.compress(VectorOperation::add);
      if (has_external_force)
        system_rhs += external_force;
    }

    template <int dim>
    void
    NavierStokes<dim>::assemble_extra_mass(
      const TrilinosWrappers::MPI::Vector &evaluation_point,
      const bool                           assemble_matrix)
    {
      // A 1 x 1 "cell" per DoF, so that a constrained DoF's term is
      // condensed onto its masters exactly as the cell terms are (the
      // sparsity pattern couples the masters of one DoF: they belong to the
      // same cell).
      const double                         a0 = bdf[0] / bdf_dt;
      const double                         a1 = bdf[1] / bdf_dt;
      const double                         a2 = bdf[2] / bdf_dt;
      FullMatrix<double>                   one_matrix(1, 1);
      Vector<double>                       one_rhs(1);
      std::vector<types::global_dof_index> one(1);
      for (const auto i : owned_dofs)
        {
          const double m = extra_mass[i];
          if (m == 0.)
            continue;
          one[0]     = i;
          one_rhs(0) = -m
                       * (a0 * evaluation_point[i] + a1 * old_solution[i]
                          + a2 * older_solution[i]);
          one_matrix(0, 0) = m * a0;
          if (assemble_matrix)
            zero_constraints.distribute_local_to_global(one_matrix,
                                                        one_rhs,
                                                        one,
                                                        system_matrix,
                                                        system_rhs);
          else
            zero_constraints.distribute_local_to_global(one_rhs,
                                                        one,
                                                        system_rhs);
        }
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
          // An inexact Newton step is still a descent direction most of
          // the time; the line search and the Newton test decide.
          pcout << "    (GMRES did not reach its tolerance in "
                << control.last_step() << " iterations)" << std::endl;
        }
      return control.last_step();
    }

    template <int dim>
    SolveInfo
    NavierStokes<dim>::newton(const std::string &what)
    {
      SolveInfo                     info;
      TrilinosWrappers::MPI::Vector present(owned_dofs, comm);
      TrilinosWrappers::MPI::Vector update(owned_dofs, comm);
      TrilinosWrappers::MPI::Vector trial(owned_dofs, comm);
      TrilinosWrappers::MPI::Vector ghosted(owned_dofs, relevant_dofs, comm);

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

          double alpha         = 1.;
          double new_residual  = 0;
          double best_alpha    = 0.;
          double best_residual = std::numeric_limits<double>::infinity();
          for (unsigned int ls = 0;; ++ls)
            {
              trial = present;
              trial.add(alpha, update);
              ghosted = trial;
              assemble(ghosted, false, stab);
              new_residual = system_rhs.l2_norm();
              if (new_residual < best_residual)
                {
                  best_residual = new_residual;
                  best_alpha    = alpha;
                }
              if (!params.line_search
                  || new_residual < (1. - 1e-4 * alpha) * residual || ls >= 8)
                break;
              alpha *= 0.5;
            }
          if (params.line_search
              && !(new_residual < (1. - 1e-4 * alpha) * residual))
            {
              // No sufficient decrease in 8 halvings: never accept an
              // increase of the residual. Keep the best trial if it still
              // decreases it; an old Jacobian is replaced below; with a
              // fresh one the step is hopeless.
              if (best_residual < residual)
                {
                  if (best_alpha != alpha)
                    {
                      alpha = best_alpha;
                      trial = present;
                      trial.add(alpha, update);
                      ghosted = trial;
                      assemble(ghosted, false, stab);
                      new_residual = system_rhs.l2_norm();
                    }
                }
              else if (fresh_jacobian && !freeze_tau
                       && params.tau_derivative
                            != NavierStokesParameters::TauDerivative::none)
                {
                  // Far from the solution the d tau / d u terms can spoil
                  // the direction: through the flow-direction length
                  // h = 2|u| / sum |u.grad N|, tau and its derivative vary
                  // like 1/|u|^2 where the flow starts from rest. One step
                  // with tau frozen (a Picard step in tau), then the exact
                  // Jacobian again.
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
              else if (fresh_jacobian)
                {
                  std::ostringstream os;
                  os << what << ": the Newton line search found no decrease "
                     << "of the residual " << residual << " in 8 halvings "
                     << "of the step (smallest " << best_residual
                     << " at step length " << best_alpha << ", Newton "
                     << "iteration " << info.newton_iterations + 1
                     << "). The Jacobian does not fit the residual or the "
                        "state is too far from a solution: try a smaller "
                        "time step or a ramp of the boundary data.";
                  throw SolverFailure(os.str());
                }
            }
          ++info.newton_iterations;
          if (reuse)
            {
              // An old Jacobian that does not give a descent is replaced
              // before the step is taken.
              if (!fresh_jacobian && !(new_residual < residual))
                {
                  need_jacobian = true;
                  if (params.verbose)
                    pcout << "    Newton " << info.newton_iterations
                          << ": old Jacobian rejected (residual "
                          << new_residual << ")" << std::endl;
                  continue;
                }
              need_jacobian
                = alpha < 1. || new_residual > params.jacobian_reuse * residual;
            }
          freeze_tau = false;
          present    = trial;
          solution   = present;
          residual   = new_residual;
          if (params.verbose)
            pcout << "    Newton " << info.newton_iterations << ": residual "
                  << residual << ", step " << alpha << std::endl;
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

    template <int dim>
    void
    NavierStokes<dim>::refine_flagged_cells()
    {
      TimerOutput::Scope scope(timer, "refine");
      parallel::distributed::SolutionTransfer<dim,
                                              TrilinosWrappers::MPI::Vector>
                                                         transfer(dof_handler);
      std::vector<const TrilinosWrappers::MPI::Vector *> in
        = {&solution, &old_solution, &older_solution, &time_derivative};
      triangulation.prepare_coarsening_and_refinement();
      transfer.prepare_for_coarsening_and_refinement(in);
      triangulation.execute_coarsening_and_refinement();
      // The old vectors were packed during the refinement; setup_dofs()
      // may now reset them.
      setup_dofs();
      std::vector<TrilinosWrappers::MPI::Vector> out(
        4,
        TrilinosWrappers::MPI::Vector(owned_dofs, comm));
      std::vector<TrilinosWrappers::MPI::Vector *> out_ptr
        = {&out[0], &out[1], &out[2], &out[3]};
      transfer.interpolate(out_ptr);
      // Only the hanging node and periodicity constraints are made to hold:
      // zero_constraints would also zero u^n, u^{n-1} and du/dt at the
      // Dirichlet DoFs (an inflow), a wrong old state for the next BDF2 step.
      AffineConstraints<double> hanging(relevant_dofs);
      DoFTools::make_hanging_node_constraints(dof_handler, hanging);
      if (!periodic_dof_faces.empty())
        DoFTools::make_periodicity_constraints<dim, dim>(periodic_dof_faces,
                                                         hanging);
      hanging.close();
      for (auto &v : out)
        hanging.distribute(v);
      constraints.distribute(out[0]);
      solution        = out[0];
      old_solution    = out[1];
      older_solution  = out[2];
      time_derivative = out[3];
    }

    template <int dim>
    void
    NavierStokes<dim>::save(const std::string &prefix) const
    {
      TimerOutput::Scope scope(timer, "checkpoint");
      parallel::distributed::SolutionTransfer<dim,
                                              TrilinosWrappers::MPI::Vector>
        transfer(dof_handler);
      const std::vector<const TrilinosWrappers::MPI::Vector *> in
        = {&solution, &old_solution, &older_solution, &time_derivative};
      transfer.prepare_for_serialization(in);
      triangulation.save(prefix + ".mesh");
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream out(prefix + ".state");
          out << std::setprecision(17);
          out << "ifem-fluid-checkpoint 1\n"
              << "dim " << dim << "\n"
              << "time " << current_time << "\n"
              << "step " << current_step << "\n"
              << "dt " << params.time.dt << "\n"
              << "bdf " << bdf[0] << ' ' << bdf[1] << ' ' << bdf[2] << "\n"
              << "bdf_dt " << bdf_dt << "\n"
              << "cells " << triangulation.n_global_active_cells() << "\n"
              << "dofs " << dof_handler.n_dofs() << "\n";
          out.flush();
          if (!out)
            throw InputError("cannot write the checkpoint file '" + prefix
                             + ".state'");
        }
      MPI_Barrier(comm);
    }

    template <int dim>
    void
    NavierStokes<dim>::load(const std::string &prefix, const bool allow_new_dt)
    {
      TimerOutput::Scope scope(timer, "checkpoint");
      const std::string  state_file = prefix + ".state";
      std::ifstream      in(state_file);
      if (!in)
        throw InputError("cannot read the checkpoint file '" + state_file
                         + "' (Output/Restart needs a run with Output/"
                           "Checkpoint interval > 0 in the same Output "
                           "directory)");
      std::map<std::string, std::vector<double>> entries;
      std::string                                line;
      std::getline(in, line);
      if (line.rfind("ifem-fluid-checkpoint", 0) != 0)
        throw InputError("'" + state_file + "' is not a fluid checkpoint");
      while (std::getline(in, line))
        {
          std::istringstream ls(line);
          std::string        key;
          ls >> key;
          double v;
          while (ls >> v)
            entries[key].push_back(v);
        }
      for (const std::string key :
           {"dim", "time", "step", "dt", "bdf", "bdf_dt", "cells", "dofs"})
        if (entries[key].empty() || (key == "bdf" && entries[key].size() != 3))
          throw InputError("'" + state_file + "': the entry '" + key
                           + "' is missing");
      if (entries["dim"][0] != dim)
        throw InputError("'" + state_file + "' is a checkpoint of a "
                         + std::to_string(int(entries["dim"][0]))
                         + "d fluid, this is " + std::to_string(dim) + "d");
      const double dt = entries["dt"][0];
      if (!allow_new_dt && std::abs(dt - params.time.dt) > 1e-12 * dt)
        {
          std::ostringstream os;
          os << std::setprecision(17)
             << "Time stepping/Time step = " << params.time.dt
             << " differs from the dt = " << dt << " of the checkpoint '"
             << state_file << "' (this driver keeps the checkpoint's step)";
          throw InputError(os.str());
        }

      dof_handler.clear();
      triangulation.clear();
      make_coarse_mesh();
      triangulation.load(prefix + ".mesh");
      if (triangulation.n_global_active_cells() != entries["cells"][0])
        throw InputError("'" + prefix
                         + ".mesh' does not fit the Mesh parameters (the "
                           "coarse mesh differs)");

      current_time = entries["time"][0];
      current_step = static_cast<unsigned int>(entries["step"][0]);
      bdf    = {{entries["bdf"][0], entries["bdf"][1], entries["bdf"][2]}};
      bdf_dt = entries["bdf_dt"][0];
      setup_dofs();
      AssertThrow(dof_handler.n_dofs() == entries["dofs"][0],
                  ExcMessage("checkpoint: the number of DoFs differs"));

      parallel::distributed::SolutionTransfer<dim,
                                              TrilinosWrappers::MPI::Vector>
                                                 transfer(dof_handler);
      std::vector<TrilinosWrappers::MPI::Vector> out(
        4,
        TrilinosWrappers::MPI::Vector(owned_dofs, comm));
      std::vector<TrilinosWrappers::MPI::Vector *> out_ptr
        = {&out[0], &out[1], &out[2], &out[3]};
      transfer.deserialize(out_ptr);
      // The saved vectors satisfied the constraints; they are taken as they
      // are, so that the next step starts from bit-identical data.
      solution        = out[0];
      old_solution    = out[1];
      older_solution  = out[2];
      time_derivative = out[3];
    }

    template <int dim>
    void
    NavierStokes<dim>::set_external_force(
      const TrilinosWrappers::MPI::Vector &force)
    {
      external_force.reinit(owned_dofs, comm);
      TrilinosWrappers::MPI::Vector f(owned_dofs, comm);
      f = force;
      zero_pressure_entries(dof_handler, owned_dofs, f);
      // Condense: forces on constrained DoFs move to their masters (which
      // may live on another rank), Dirichlet rows carry none. Each DoF is
      // handled by its owner only, so every force is counted once.
      std::vector<types::global_dof_index> one(1);
      Vector<double>                       value(1);
      for (const auto i : owned_dofs)
        {
          one[0]   = i;
          value[0] = f[i];
          if (value[0] != 0.)
            zero_constraints.distribute_local_to_global(value,
                                                        one,
                                                        external_force);
        }
      external_force.compress(VectorOperation::add);
      has_external_force = true;

      if (params.force_in_residual)
        {
          // d_J = f_J / m_J with the lumped mass m_J = int phi_J of the
          // velocity DoFs (computed once per mesh); for a force f_J = int
          // phi_J g of a constant g, d = g exactly, hanging nodes included.
          if (lumped_mass.size() == 0)
            {
              lumped_mass.reinit(owned_dofs, comm);
              const QGauss<dim>                    quadrature(2);
              FEValues<dim>                        fv(mapping,
                               fe,
                               quadrature,
                               update_values | update_JxW_values);
              std::vector<types::global_dof_index> indices(
                fe.n_dofs_per_cell());
              Vector<double> local(fe.n_dofs_per_cell());
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (cell->is_locally_owned())
                  {
                    fv.reinit(cell);
                    local = 0;
                    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                      if (fe.system_to_component_index(i).first < dim)
                        for (unsigned int q = 0; q < quadrature.size(); ++q)
                          local(i) += fv.shape_value(i, q) * fv.JxW(q);
                    cell->get_dof_indices(indices);
                    lumped_mass.add(indices, local);
                  }
              lumped_mass.compress(VectorOperation::add);
            }
          TrilinosWrappers::MPI::Vector d(owned_dofs, comm);
          for (const auto i : owned_dofs)
            if (lumped_mass[i] > 0)
              d[i] = f[i] / lumped_mass[i];
          d.compress(VectorOperation::insert);
          external_force_density.reinit(owned_dofs, relevant_dofs, comm);
          external_force_density = d;
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::clear_external_force()
    {
      has_external_force = false;
    }

    template <int dim>
    void
    NavierStokes<dim>::set_extra_mass(const TrilinosWrappers::MPI::Vector &m)
    {
      if (m.size() == 0 || m.linfty_norm() == 0.)
        {
          if (has_extra_mass)
            jacobian_valid = false;
          has_extra_mass = false;
          extra_mass.clear();
          return;
        }
      extra_mass.reinit(owned_dofs, comm);
      extra_mass = m;
      zero_pressure_entries(dof_handler, owned_dofs, extra_mass);
      has_extra_mass = extra_mass.linfty_norm() != 0.;
      // The Jacobian contains the extra mass (a lagged one may do, see
      // `Jacobian reuse over coupling`).
      if (!(params.jacobian_reuse > 0. && params.jacobian_reuse_over_coupling))
        jacobian_valid = false;
    }

    template <int dim>
    void
    NavierStokes<dim>::set_body_force(std::shared_ptr<Function<dim>> force)
    {
      if (force && force->n_components != dim && force->n_components != dim + 1)
        throw InputError("NavierStokes::set_body_force: the function has "
                         + std::to_string(force->n_components)
                         + " components, expected " + std::to_string(dim));
      body_force = force;
    }

    template <int dim>
    void
    NavierStokes<dim>::write_output(const std::string &directory,
                                    const unsigned int index,
                                    PVDRecord         &record) const
    {
      TimerOutput::Scope       scope(timer, "output");
      std::vector<std::string> names(dim, "velocity");
      names.emplace_back("pressure");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim,
          DataComponentInterpretation::component_is_part_of_vector);
      interpretation.push_back(
        DataComponentInterpretation::component_is_scalar);

      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      data_out.add_data_vector(solution,
                               names,
                               DataOut<dim>::type_dof_data,
                               interpretation);
      Vector<float> subdomain(triangulation.n_active_cells());
      for (unsigned int i = 0; i < subdomain.size(); ++i)
        subdomain(i) = triangulation.locally_owned_subdomain();
      data_out.add_data_vector(subdomain, "subdomain");
      data_out.build_patches(mapping);
      // The output contract names the files solution-NNNN.pvtu with one
      // solution-NNNN.R.vtu per rank.
      const std::string base = "solution-" + Utilities::int_to_string(index, 4);
      const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      {
        std::ofstream out(directory + "/" + base + "."
                          + Utilities::int_to_string(rank, 4) + ".vtu");
        data_out.write_vtu(out);
      }
      const std::string name = base + ".pvtu";
      if (rank == 0)
        {
          std::vector<std::string> pieces;
          for (unsigned int r = 0; r < n_ranks; ++r)
            pieces.push_back(base + "." + Utilities::int_to_string(r, 4)
                             + ".vtu");
          std::ofstream out(directory + "/" + name);
          data_out.write_pvtu_record(out, pieces);
        }
      record.add(current_time, name);
    }

    template <int dim>
    parallel::distributed::Triangulation<dim> &
    NavierStokes<dim>::get_triangulation()
    {
      return triangulation;
    }
    template <int dim>
    const parallel::distributed::Triangulation<dim> &
    NavierStokes<dim>::get_triangulation() const
    {
      return triangulation;
    }
    template <int dim>
    const DoFHandler<dim> &
    NavierStokes<dim>::get_dof_handler() const
    {
      return dof_handler;
    }
    template <int dim>
    const FESystem<dim> &
    NavierStokes<dim>::get_fe() const
    {
      return fe;
    }
    template <int dim>
    const Mapping<dim> &
    NavierStokes<dim>::get_mapping() const
    {
      return mapping;
    }
    template <int dim>
    const AffineConstraints<double> &
    NavierStokes<dim>::get_constraints() const
    {
      return constraints;
    }
    template <int dim>
    const AffineConstraints<double> &
    NavierStokes<dim>::get_zero_constraints() const
    {
      return zero_constraints;
    }
    template <int dim>
    const IndexSet &
    NavierStokes<dim>::locally_owned_dofs() const
    {
      return owned_dofs;
    }
    template <int dim>
    const IndexSet &
    NavierStokes<dim>::locally_relevant_dofs() const
    {
      return relevant_dofs;
    }
    template <int dim>
    const TrilinosWrappers::MPI::Vector &
    NavierStokes<dim>::get_solution() const
    {
      return solution;
    }
    template <int dim>
    const TrilinosWrappers::MPI::Vector &
    NavierStokes<dim>::get_time_derivative() const
    {
      return time_derivative;
    }
    template <int dim>
    void
    NavierStokes<dim>::set_solution(const TrilinosWrappers::MPI::Vector &s)
    {
      TrilinosWrappers::MPI::Vector owned(owned_dofs, comm);
      owned    = s;
      solution = owned;
    }
    template <int dim>
    void
    NavierStokes<dim>::set_old_solutions(
      const TrilinosWrappers::MPI::Vector &old_s,
      const TrilinosWrappers::MPI::Vector &older_s)
    {
      TrilinosWrappers::MPI::Vector owned(owned_dofs, comm);
      owned          = old_s;
      old_solution   = owned;
      owned          = older_s;
      older_solution = owned;
    }
    template <int dim>
    void
    NavierStokes<dim>::set_time_discretization(const std::array<double, 3> &b,
                                               const double                 dt)
    {
      bdf    = b;
      bdf_dt = dt;
    }
    template <int dim>
    double
    NavierStokes<dim>::time() const
    {
      return current_time;
    }
    template <int dim>
    unsigned int
    NavierStokes<dim>::step_number() const
    {
      return current_step;
    }
    template <int dim>
    double
    NavierStokes<dim>::density() const
    {
      return params.density;
    }
    template <int dim>
    double
    NavierStokes<dim>::viscosity() const
    {
      return params.viscosity;
    }
    template <int dim>
    const NavierStokesParameters &
    NavierStokes<dim>::get_parameters() const
    {
      return params;
    }
    template <int dim>
    TimerOutput &
    NavierStokes<dim>::get_timer()
    {
      return timer;
    }
    template <int dim>
    const TrilinosWrappers::SparseMatrix &
    NavierStokes<dim>::get_system_matrix() const
    {
      return system_matrix;
    }
    template <int dim>
    const TrilinosWrappers::MPI::Vector &
    NavierStokes<dim>::get_system_rhs() const
    {
      return system_rhs;
    }

    template class NavierStokes<2>;
    template class NavierStokes<3>;
  } // namespace fluid
} // namespace ifem
