// NavierStokes: the residual and the Jacobian, term by term.
#include <ifem/fluid/brownian_stress.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/stabilization.h>

#include "assembly_data.h"
#include "matrix_free_residual.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <cmath>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      using TauDerivative = NavierStokesParameters::TauDerivative;

      using Coefficients = AssemblyCoefficients;
      template <int dim>
      using Fields = AssemblyFields<dim>;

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
            , local(dofs_per_cell)
        {
          for (unsigned int k = 0; k < dofs_per_cell; ++k)
            {
              component.push_back(fe.system_to_component_index(k).first);
              if (component.back() == dim)
                pressure_shapes.push_back(k);
            }
        }

        /**
         * The fields at the quadrature points of @p cell. Each vector's
         * cell values are read once (a ghosted Trilinos vector looks every
         * index up) and evaluated from there.
         */
        void
        reinit(const typename DoFHandler<dim>::active_cell_iterator &cell,
               const Fields<dim>                                    &fields)
        {
          fe_values.reinit(cell);
          const auto &v  = fe_values[velocities];
          const auto &pv = fe_values[pressure];
          cell->get_dof_values(*fields.evaluation_point,
                               local.begin(),
                               local.end());
          v.get_function_values_from_local_dof_values(local, u);
          v.get_function_gradients_from_local_dof_values(local, grad_u);
          v.get_function_laplacians_from_local_dof_values(local, lap_u);
          pv.get_function_values_from_local_dof_values(local, p);
          pv.get_function_gradients_from_local_dof_values(local, grad_p);
          if (fields.stabilization_point != fields.evaluation_point)
            {
              cell->get_dof_values(*fields.stabilization_point,
                                   local.begin(),
                                   local.end());
              v.get_function_values_from_local_dof_values(local, u_stab);
            }
          else
            u_stab = u;
          if (fields.old_solution)
            {
              cell->get_dof_values(*fields.old_solution,
                                   local.begin(),
                                   local.end());
              v.get_function_values_from_local_dof_values(local, u_old);
              cell->get_dof_values(*fields.older_solution,
                                   local.begin(),
                                   local.end());
              v.get_function_values_from_local_dof_values(local, u_older);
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

        /** The shape functions at quadrature point @p q (their Laplacians
            only @p with_laplacians: the Jacobian's), and the gradients of
            the scalar Q1 functions (the pressure's). */
        void
        reinit_shape_functions(const unsigned int q, const bool with_laplacians)
        {
          const auto &v = fe_values[velocities];
          for (unsigned int k = 0; k < dofs_per_cell; ++k)
            {
              phi_u[k]      = v.value(k, q);
              grad_phi_u[k] = v.gradient(k, q);
              div_phi_u[k]  = v.divergence(k, q);
              if (with_laplacians)
                {
                  const Tensor<3, dim> hess = v.hessian(k, q);
                  for (unsigned int c = 0; c < dim; ++c)
                    lap_phi_u[k][c] = trace(hess[c]);
                }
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
        /** The one nonzero component of each shape function. */
        std::vector<unsigned int> component;
        std::vector<unsigned int> pressure_shapes;
        double                    diameter       = 0;
        bool                      has_body_force = false;

        // the fields at the quadrature points
        std::vector<Tensor<1, dim>> u, u_old, u_older, u_stab;
        std::vector<Tensor<2, dim>> grad_u;
        std::vector<Tensor<1, dim>> lap_u;
        std::vector<double>         p;
        std::vector<Tensor<1, dim>> grad_p;
        std::vector<Vector<double>> force_values;
        std::vector<Tensor<1, dim>> density_values;
        // the random stress (`Brownian motion`) and its dV_q = JxW
        std::vector<double>                  brownian_volumes;
        std::vector<SymmetricTensor<2, dim>> brownian_stresses;

        // the shape functions at one quadrature point
        std::vector<Tensor<1, dim>> phi_u;
        std::vector<Tensor<2, dim>> grad_phi_u;
        std::vector<double>         div_phi_u;
        std::vector<Tensor<1, dim>> lap_phi_u;
        std::vector<double>         phi_p;
        std::vector<Tensor<1, dim>> grad_phi_p;
        std::vector<Tensor<1, dim>> scalar_grads;
        /** (u.grad) phi_u and rho (a_0 phi_u + (u.grad) phi_u +
            (phi_u.grad) u). */
        std::vector<Tensor<1, dim>> supg_test, d_convection;
        /** One vector's values on the cell. */
        std::vector<double> local;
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
       * Row i of the Jacobian at one quadrature point as the factors of the
       * trial quantities of column j: J_ij = convection . dc_j + strong .
       * (grad psi_j - mu lap phi_j) + value . phi_j + divergence div phi_j
       * + pressure psi_j + gradient : grad phi_j, with dc_j = rho (a_0
       * phi_j + (u.grad) phi_j + (phi_j.grad) u) the linearized inertia and
       * psi_j the pressure shape function. A shape function of the Q1^dim x
       * Q1 system has one nonzero component, which the pairing uses.
       */
      template <int dim>
      struct TestSide
      {
        Tensor<1, dim> convection, strong, value;
        Tensor<2, dim> gradient;
        double         divergence = 0, pressure = 0;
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
       * Each adds its part of the residual of test function i at one
       * quadrature point to @p r, and its part of the Jacobian's row i to
       * the test side @p t (TestSide: what row i pairs with each trial
       * quantity of column j), in a fixed order: Galerkin with the time
       * term, SUPG, PSPG, LSIC, the d tau/du block.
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
                        TestSide<dim>          &t)
      {
        t.convection += s.phi_u[i];
        t.gradient += coef.mu * s.grad_phi_u[i];
        t.pressure -= s.div_phi_u[i];
        t.divergence += s.phi_p[i];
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
                    TestSide<dim>          &t)
      {
        t.convection += pt.tau_s * s.supg_test[i];
        t.strong += pt.tau_s * s.supg_test[i];
        t.value += pt.tau_s * (pt.r_m * s.grad_phi_u[i]);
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
                    TestSide<dim>          &t)
      {
        t.convection += pt.tau_p / coef.rho * s.grad_phi_p[i];
        t.strong += pt.tau_p / coef.rho * s.grad_phi_p[i];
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
                    TestSide<dim>          &t)
      {
        t.divergence += pt.tau_c * s.div_phi_u[i];
      }

      /** The terms of d tau_LSIC/du and d tau_SUPG/du (zero unless
          Coefficients::differentiate_tau). */
      template <int dim>
      void
      tau_derivative_jacobian(const Coefficients     &coef,
                              const PointData<dim>   &pt,
                              const CellScratch<dim> &s,
                              const unsigned int      i,
                              TestSide<dim>          &t)
      {
        t.value += pt.div_u * s.div_phi_u[i] * pt.dtau_c_du;
        t.value += ((coef.supg ? s.supg_test[i] * pt.r_m : 0.)
                    + (coef.pspg ? s.grad_phi_p[i] * pt.r_m / coef.rho : 0.))
                   * pt.dtau_du;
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
            s.reinit_shape_functions(q, assemble_matrix);
            evaluate_point(coef, s, q, pt);
            for (unsigned int k = 0; k < s.dofs_per_cell; ++k)
              s.supg_test[k] = s.grad_phi_u[k] * pt.u;
            if (assemble_matrix)
              for (unsigned int k = 0; k < s.dofs_per_cell; ++k)
                s.d_convection[k]
                  = coef.rho
                    * (coef.a0 * s.phi_u[k] + s.grad_phi_u[k] * pt.u
                       + pt.grad_u * s.phi_u[k]);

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
                TestSide<dim> t;
                galerkin_jacobian(coef, s, i, t);
                supg_jacobian(pt, s, i, t);
                pspg_jacobian(coef, pt, s, i, t);
                lsic_jacobian(pt, s, i, t);
                if (coef.differentiate_tau)
                  tau_derivative_jacobian(coef, pt, s, i, t);
                for (unsigned int j = 0; j < s.dofs_per_cell; ++j)
                  {
                    const unsigned int c = s.component[j];
                    const double       a
                      = c < dim ? t.convection * s.d_convection[j]
                                    - coef.mu * t.strong[c] * s.lap_phi_u[j][c]
                                    + t.value[c] * s.phi_u[j][c]
                                    + t.divergence * s.div_phi_u[j]
                                    + t.gradient[c] * s.grad_phi_u[j][c]
                                : t.strong * s.grad_phi_p[j]
                                    + t.pressure * s.phi_p[j];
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

      /** The random stresses S_q of the cell in @p s in time step @p step,
          one per quadrature point (doc/brownian.md): their term (S, grad v)
          of the residual, into @p cell_rhs as -R. S is white in space, a
          distribution whose divergence has no pointwise value, so it has no
          part in the strong residual r_M of SUPG/PSPG. */
      template <int dim>
      void
      assemble_brownian_stress(
        const BrownianParameters                             &parameters,
        const Coefficients                                   &coef,
        const double                                          dt,
        const unsigned int                                    step,
        const typename DoFHandler<dim>::active_cell_iterator &cell,
        CellScratch<dim>                                     &s,
        Vector<double>                                       &cell_rhs)
      {
        s.brownian_volumes.resize(s.n_q);
        for (unsigned int q = 0; q < s.n_q; ++q)
          s.brownian_volumes[q] = s.fe_values.JxW(q);
        brownian_stresses<dim>(parameters,
                               coef.mu,
                               s.brownian_volumes,
                               dt,
                               step,
                               cell->id(),
                               s.brownian_stresses);
        const auto &v = s.fe_values[s.velocities];
        for (unsigned int q = 0; q < s.n_q; ++q)
          {
            const Tensor<2, dim> stress(s.brownian_stresses[q]);
            for (unsigned int i = 0; i < s.dofs_per_cell; ++i)
              cell_rhs(i) -= scalar_product(stress, v.gradient(i, q))
                             * s.fe_values.JxW(q);
          }
      }
    } // namespace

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

      const bool brownian = params.brownian.active() && coef.transient;

      if (params.matrix_free_residual && !assemble_matrix)
        {
          if (!matrix_free_residual
              || !matrix_free_residual->fits(zero_constraints))
            matrix_free_residual =
              std::make_shared<MatrixFreeResidual<dim>>(mapping,
                                                        dof_handler,
                                                        zero_constraints);
          matrix_free_residual->subtract_cell_terms(coef, fields, system_rhs);
          assemble_boundary_residual();
        }
      else
        assemble_cells(coef, fields, assemble_matrix, brownian);

      if (has_extra_mass && coef.transient)
        assemble_extra_mass(evaluation_point, assemble_matrix);

      const double cells_time = assembly_timer.wall_time();
      if (coupling_term)
        assemble_coupling_term(evaluation_point, assemble_matrix);
      else if (assemble_matrix)
        {
          low_rank_u.clear();
          low_rank_v.clear();
          low_rank_z.clear();
        }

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
    NavierStokes<dim>::assemble_cells(const AssemblyCoefficients &coef,
                                      const AssemblyFields<dim>  &fields,
                                      const bool assemble_matrix,
                                      const bool brownian)
    {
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
            if (brownian)
              assemble_brownian_stress(params.brownian,
                                       coef,
                                       bdf_dt,
                                       current_step,
                                       cell,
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

    }

    template <int dim>
    void
    NavierStokes<dim>::assemble_boundary_residual()
    {
      using T = BoundaryCondition::Type;
      if (std::none_of(params.boundary_conditions.begin(),
                       params.boundary_conditions.end(),
                       [](const BoundaryCondition &bc) {
                         return bc.type == T::traction
                                || bc.type == T::pressure;
                       }))
        return;
      CellScratch<dim> scratch(mapping, fe, QGauss<dim>(2), QGauss<dim - 1>(2));
      Vector<double>                       cell_rhs(fe.n_dofs_per_cell());
      std::vector<types::global_dof_index> dof_indices(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->at_boundary())
          {
            cell_rhs = 0;
            assemble_boundary_terms(cell,
                                    params.boundary_conditions,
                                    boundary_functions,
                                    scratch,
                                    cell_rhs);
            cell->get_dof_indices(dof_indices);
            zero_constraints.distribute_local_to_global(cell_rhs,
                                                        dof_indices,
                                                        system_rhs);
          }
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

#define IFEM_INSTANTIATE(dim)                           \
  template void NavierStokes<dim>::assemble(            \
    const TrilinosWrappers::MPI::Vector &,              \
    const bool,                                         \
    const TrilinosWrappers::MPI::Vector *);             \
  template void NavierStokes<dim>::assemble_extra_mass( \
    const TrilinosWrappers::MPI::Vector &,              \
    const bool);                                        \
  template void NavierStokes<dim>::assemble_cells(      \
    const AssemblyCoefficients &,                       \
    const AssemblyFields<dim> &,                        \
    const bool,                                         \
    const bool);                                        \
  template void NavierStokes<dim>::assemble_boundary_residual();

    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace fluid
} // namespace ifem
