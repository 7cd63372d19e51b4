// The cell terms of the fluid's residual by MatrixFree (doc/fluid.md, "The
// matrix-free residual"): the weak form of navier_stokes_assemblers.cc's
// galerkin_residual, supg_residual, pspg_residual and lsic_residual, with
// the test functions' values and gradients collected per quadrature point.
#include <ifem/fluid/stabilization.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/vectorization.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/read_write_vector.h>
#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>

#include "matrix_free_residual.h"

#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include <Epetra_BlockMap.h>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      /** The DoFs @p constraints hold, sorted. */
      std::vector<types::global_dof_index>
      constrained_dofs(const AffineConstraints<double> &constraints)
      {
        std::vector<types::global_dof_index> lines;
        for (const auto &line : constraints.get_lines())
          lines.push_back(line.index);
        std::sort(lines.begin(), lines.end());
        return lines;
      }
    } // namespace

    template <int dim>
    class MatrixFreeResidual<dim>::Implementation
    {
    public:
      using VA       = VectorizedArray<double>;
      using LAVector = LinearAlgebra::distributed::Vector<double>;
      /** Q1: 2^dim shape functions, 2^dim Gauss points. */
      static constexpr unsigned int n_shapes = 1u << dim;

      Implementation(const Mapping<dim>              &mapping,
                     const DoFHandler<dim>           &dof_handler,
                     const AffineConstraints<double> &zero_constraints);

      void
      subtract_cell_terms(const AssemblyCoefficients    &coef,
                          const AssemblyFields<dim>     &fields,
                          TrilinosWrappers::MPI::Vector &rhs);

      std::vector<types::global_dof_index> constrained;

    private:
      /** @p src (ghosted or not) into @p dst, ghosts updated. */
      void
      import(const TrilinosWrappers::MPI::Vector &src, LAVector &dst);

      /** tau_SUPG (into @p tau) and rho tau_LSIC (@p tau_c) at quadrature
          point @p q of the current batch from the stabilization state
          @p u_s, lane by lane with the functions of stabilization.h. */
      void
      tau_at_point(const AssemblyCoefficients &coef,
                   const unsigned int          batch,
                   const unsigned int          q,
                   const Tensor<2, dim, VA>   &inverse_jacobian_transpose,
                   const Tensor<1, dim, VA>   &u_s,
                   VA                         &tau,
                   VA                         &tau_c) const;

      MatrixFree<dim, double> matrix_free;
      /** The gradients of the Q1 shape functions on the reference cell at
          the Gauss points (MatrixFree's lexicographic order). */
      std::vector<std::array<Tensor<1, dim>, n_shapes>> reference_gradients;
      /** cell->diameter() of each cell batch's lanes (1 on empty lanes). */
      std::vector<VA> diameters;
      LAVector        u, u_stab, u_old, u_older, density, dst;
      /** tau_at_point()'s buffer: the Q1 gradients at one point. */
      mutable std::vector<Tensor<1, dim>> real_gradients
        = std::vector<Tensor<1, dim>>(n_shapes);
      /** Per Trilinos map: the local index of each owned DoF in it. */
      std::map<const void *, std::vector<int>> local_indices;
    };

    template <int dim>
    MatrixFreeResidual<dim>::Implementation::Implementation(
      const Mapping<dim>              &mapping,
      const DoFHandler<dim>           &dof_handler,
      const AffineConstraints<double> &zero_constraints)
        : constrained(constrained_dofs(zero_constraints))
    {
      typename MatrixFree<dim, double>::AdditionalData data;
      data.tasks_parallel_scheme
        = MatrixFree<dim, double>::AdditionalData::none;
      // hessians: the viscous term of the strong residual on curved cells
      data.mapping_update_flags = update_values | update_gradients
                                  | update_JxW_values | update_quadrature_points
                                  | update_hessians;
      matrix_free.reinit(mapping,
                         dof_handler,
                         zero_constraints,
                         QGauss<1>(2),
                         data);
      for (LAVector *v : {&u, &u_stab, &u_old, &u_older, &density, &dst})
        matrix_free.initialize_dof_vector(*v);

      const FE_Q<dim>   q1(1);
      const QGauss<dim> gauss(2);
      reference_gradients.resize(gauss.size());
      for (unsigned int q = 0; q < gauss.size(); ++q)
        for (unsigned int a = 0; a < n_shapes; ++a)
          reference_gradients[q][a] = q1.shape_grad(a, gauss.point(q));

      diameters.assign(matrix_free.n_cell_batches(), VA(1.));
      for (unsigned int b = 0; b < matrix_free.n_cell_batches(); ++b)
        for (unsigned int v = 0;
             v < matrix_free.n_active_entries_per_cell_batch(b);
             ++v)
          diameters[b][v] = matrix_free.get_cell_iterator(b, v)->diameter();
    }

    template <int dim>
    void
    MatrixFreeResidual<dim>::Implementation::import(
      const TrilinosWrappers::MPI::Vector &src,
      LAVector                            &dst)
    {
      // Element by element through the local indices of src's map (a
      // ghosted Trilinos vector cannot be imported into a ReadWriteVector),
      // kept per map and checked on every use, since a map's storage may be
      // reused by another one.
      const Epetra_BlockMap &map = src.trilinos_vector().Map();
      const IndexSet   &owned    = dst.get_partitioner()->locally_owned_range();
      std::vector<int> &lids     = local_indices[map.DataPtr()];
      bool              valid    = lids.size() == owned.n_elements();
      if (valid)
        {
          unsigned int k = 0;
          for (const auto i : owned)
            if (lids[k] < 0
                || map.GID64(lids[k++]) != static_cast<long long>(i))
              {
                valid = false;
                break;
              }
        }
      if (!valid)
        {
          lids.clear();
          for (const auto i : owned)
            lids.push_back(map.LID(static_cast<long long>(i)));
          AssertThrow(std::find(lids.begin(), lids.end(), -1) == lids.end(),
                      ExcMessage("the fluid vector does not hold the owned "
                                 "DoFs of the matrix-free residual"));
        }
      const double *values = src.trilinos_vector()[0];
      for (unsigned int k = 0; k < lids.size(); ++k)
        dst.local_element(k) = values[lids[k]];
      dst.update_ghost_values();
    }

    template <int dim>
    void
    MatrixFreeResidual<dim>::Implementation::tau_at_point(
      const AssemblyCoefficients &coef,
      const unsigned int          batch,
      const unsigned int          q,
      const Tensor<2, dim, VA>   &inverse_jacobian_transpose,
      const Tensor<1, dim, VA>   &u_s,
      VA                         &tau,
      VA                         &tau_c) const
    {
      std::vector<Tensor<1, dim>> &gradients = real_gradients;
      tau                                    = 0.;
      tau_c                                  = 0.;
      for (unsigned int v = 0;
           v < matrix_free.n_active_entries_per_cell_batch(batch);
           ++v)
        {
          Tensor<1, dim> us;
          Tensor<2, dim> jit;
          for (unsigned int i = 0; i < dim; ++i)
            {
              us[i] = u_s[i][v];
              for (unsigned int j = 0; j < dim; ++j)
                jit[i][j] = inverse_jacobian_transpose[i][j][v];
            }
          for (unsigned int a = 0; a < n_shapes; ++a)
            gradients[a] = jit * reference_gradients[q][a];
          const double u_norm = us.norm();
          const double h
            = flow_direction_length(us, gradients, diameters[batch][v]);
          tau[v]   = tau_supg(u_norm,
                            h,
                            coef.nu,
                            coef.dt_tau,
                            coef.tau_viscous_constant);
          tau_c[v] = coef.lsic ? coef.lsic_factor * coef.rho
                                   * tau_lsic(u_norm, h, coef.nu)
                               : 0.;
        }
    }

    template <int dim>
    void
    MatrixFreeResidual<dim>::Implementation::subtract_cell_terms(
      const AssemblyCoefficients    &coef,
      const AssemblyFields<dim>     &fields,
      TrilinosWrappers::MPI::Vector &rhs)
    {
      const bool own_stab
        = fields.stabilization_point != fields.evaluation_point;
      import(*fields.evaluation_point, u);
      if (own_stab)
        import(*fields.stabilization_point, u_stab);
      if (coef.transient)
        {
          import(*fields.old_solution, u_old);
          import(*fields.older_solution, u_older);
        }
      if (coef.force_density)
        import(*fields.force_density, density);

      using EF = EvaluationFlags::EvaluationFlags;
      FEEvaluation<dim, 1, 2, dim, double> velocity(matrix_free, 0, 0, 0);
      FEEvaluation<dim, 1, 2, dim, double> other(matrix_free, 0, 0, 0);
      FEEvaluation<dim, 1, 2, 1, double>   pressure(matrix_free, 0, 0, dim);
      const unsigned int                   n_q = velocity.n_q_points;
      std::vector<Tensor<1, dim, VA>>      u_s(n_q), u_t(n_q), f_d(n_q);

      // the values of @p vector at the batch's quadrature points
      const auto values_of
        = [&](const LAVector &vector, std::vector<Tensor<1, dim, VA>> &values) {
            other.read_dof_values_plain(vector);
            other.evaluate(EF::values);
            for (unsigned int q = 0; q < n_q; ++q)
              values[q] = other.get_value(q);
          };

      dst = 0.;
      for (unsigned int b = 0; b < matrix_free.n_cell_batches(); ++b)
        {
          velocity.reinit(b);
          other.reinit(b);
          pressure.reinit(b);
          velocity.read_dof_values_plain(u);
          velocity.evaluate(EF::values | EF::gradients | EF::hessians);
          pressure.read_dof_values_plain(u);
          pressure.evaluate(EF::values | EF::gradients);
          if (own_stab)
            values_of(u_stab, u_s);
          else
            for (unsigned int q = 0; q < n_q; ++q)
              u_s[q] = velocity.get_value(q);
          if (coef.transient)
            {
              values_of(u_old, u_t);
              values_of(u_older, f_d);
              for (unsigned int q = 0; q < n_q; ++q)
                u_t[q] = coef.a0 * velocity.get_value(q) + coef.a1 * u_t[q]
                         + coef.a2 * f_d[q];
            }
          else
            std::fill(u_t.begin(), u_t.end(), Tensor<1, dim, VA>());
          if (coef.force_density)
            values_of(density, f_d);
          else
            std::fill(f_d.begin(), f_d.end(), Tensor<1, dim, VA>());

          for (unsigned int q = 0; q < n_q; ++q)
            {
              const Tensor<1, dim, VA> uq     = velocity.get_value(q);
              const Tensor<2, dim, VA> grad   = velocity.get_gradient(q);
              const auto               hess   = velocity.get_hessian(q);
              const VA                 p      = pressure.get_value(q);
              const Tensor<1, dim, VA> grad_p = pressure.get_gradient(q);

              Tensor<1, dim, VA> f, laplacian;
              for (unsigned int c = 0; c < dim; ++c)
                laplacian[c] = trace(hess[c]);
              if (fields.body_force)
                {
                  const Point<dim, VA> x = velocity.quadrature_point(q);
                  for (unsigned int v = 0;
                       v < matrix_free.n_active_entries_per_cell_batch(b);
                       ++v)
                    {
                      Point<dim> xv;
                      for (unsigned int d = 0; d < dim; ++d)
                        xv[d] = x[d][v];
                      for (unsigned int d = 0; d < dim; ++d)
                        f[d][v] = fields.body_force->value(xv, d);
                    }
                }
              const Tensor<1, dim, VA> inertia
                = coef.rho * (u_t[q] + grad * uq);
              const VA                 div_u = trace(grad);
              const Tensor<1, dim, VA> r_m
                = inertia - coef.mu * laplacian + grad_p - f - f_d[q];

              VA tau, tau_c;
              tau_at_point(coef,
                           b,
                           q,
                           velocity.inverse_jacobian(q),
                           u_s[q],
                           tau,
                           tau_c);
              const VA tau_s = coef.supg ? tau : VA(0.);
              const VA tau_p = coef.pspg ? tau : VA(0.);

              // (rho (u_t + u.grad u) - f, v), (mu grad u - p I + tau_c div
              // u I + tau_s r_M (x) u, grad v): Galerkin, LSIC and SUPG's
              // tau (u.grad v) . r_M
              Tensor<2, dim, VA> flux = coef.mu * grad;
              for (unsigned int i = 0; i < dim; ++i)
                {
                  flux[i][i] += tau_c * div_u - p;
                  for (unsigned int j = 0; j < dim; ++j)
                    flux[i][j] += tau_s * r_m[i] * uq[j];
                }
              velocity.submit_value(inertia - f, q);
              velocity.submit_gradient(flux, q);
              // (q, div u) + (tau/rho grad q, r_M)
              pressure.submit_value(div_u, q);
              pressure.submit_gradient(tau_p / coef.rho * r_m, q);
            }
          velocity.integrate(EF::values | EF::gradients);
          velocity.distribute_local_to_global(dst);
          pressure.integrate(EF::values | EF::gradients);
          pressure.distribute_local_to_global(dst);
        }
      dst.compress(VectorOperation::add);
      dst *= -1.;

      LinearAlgebra::ReadWriteVector<double> owned(
        dst.locally_owned_elements());
      owned.import(dst, VectorOperation::insert);
      rhs.import(owned, VectorOperation::add);
    }

    template <int dim>
    MatrixFreeResidual<dim>::MatrixFreeResidual(
      const Mapping<dim>              &mapping,
      const DoFHandler<dim>           &dof_handler,
      const AffineConstraints<double> &zero_constraints)
        : impl(std::make_unique<Implementation>(mapping,
                                                dof_handler,
                                                zero_constraints))
    {}

    template <int dim>
    MatrixFreeResidual<dim>::~MatrixFreeResidual() = default;

    template <int dim>
    bool
    MatrixFreeResidual<dim>::fits(
      const AffineConstraints<double> &zero_constraints) const
    {
      return constrained_dofs(zero_constraints) == impl->constrained;
    }

    template <int dim>
    void
    MatrixFreeResidual<dim>::subtract_cell_terms(
      const AssemblyCoefficients    &coef,
      const AssemblyFields<dim>     &fields,
      TrilinosWrappers::MPI::Vector &rhs) const
    {
      impl->subtract_cell_terms(coef, fields, rhs);
    }

    template class MatrixFreeResidual<2>;
    template class MatrixFreeResidual<3>;
  } // namespace fluid
} // namespace ifem
