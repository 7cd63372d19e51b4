#include <ifem/base/exceptions.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "solid_internal.h"

namespace ifem
{
  namespace solid
  {
    namespace
    {
      // deal.II's exceptions carry their message in print_info(); what()
      // adds a stack trace the user does not need.
      std::string
      short_message(const std::exception &e)
      {
        if (const auto *d = dynamic_cast<const ExceptionBase *>(&e))
          {
            std::ostringstream os;
            d->print_info(os);
            return Utilities::trim(os.str());
          }
        return e.what();
      }
    } // namespace

    template <int dim>
    void
    Solid<dim>::deformation(const FEValues<dim>         &fe_values,
                            const Vector<double>        &d,
                            std::vector<Tensor<2, dim>> &F,
                            std::vector<double>         &J)
    {
      F.resize(fe_values.n_quadrature_points);
      J.resize(fe_values.n_quadrature_points);
      fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(d, F);
      for (unsigned int q = 0; q < F.size(); ++q)
        {
          for (unsigned int c = 0; c < dim; ++c)
            F[q][c][c] += 1.;
          J[q] = determinant(F[q]);
        }
    }

    template <int dim>
    double
    Solid<dim>::assemble(const bool            matrix,
                         const double          load,
                         const double          time,
                         const double          mass_coefficient,
                         const Vector<double> *acceleration,
                         const bool            stiffness,
                         const Vector<double> *extra_force)
    {
      TimerOutput::Scope scope(timer, "assembly");
      if (matrix)
        system_matrix = 0;
      system_rhs = 0;

      const UpdateFlags flags = update_values | update_gradients
                                | update_quadrature_points | update_JxW_values;
      FEValues<dim>      fe_values(fe, quadrature_formula, flags);
      FEFaceValues<dim>  fe_face(fe,
                                face_quadrature_formula,
                                flags | update_normal_vectors);
      const unsigned int n_dofs = fe.n_dofs_per_cell();
      FullMatrix<double> cell_matrix(n_dofs, n_dofs);
      Vector<double>     cell_rhs(n_dofs);
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::string                          inverted;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          cell->get_dof_indices(dofs);
          cell_matrix = 0;
          cell_rhs    = 0;
          assemble_cell(cell,
                        fe_values,
                        matrix,
                        load,
                        time,
                        mass_coefficient,
                        acceleration,
                        stiffness,
                        cell_matrix,
                        cell_rhs,
                        inverted);
          if (cell->at_boundary() && (!traction.empty() || !pressure.empty()))
            assemble_boundary(cell,
                              fe_face,
                              matrix,
                              stiffness,
                              load,
                              time,
                              cell_matrix,
                              cell_rhs);
          if (matrix)
            newton_constraints.distribute_local_to_global(cell_matrix,
                                                          cell_rhs,
                                                          dofs,
                                                          system_matrix,
                                                          system_rhs);
          else
            newton_constraints.distribute_local_to_global(cell_rhs,
                                                          dofs,
                                                          system_rhs);
        }
      if (extra_force)
        {
          // nodal forces: each owned DoF once, through the constraints
          std::vector<types::global_dof_index> owned;
          locally_owned_dofs.fill_index_vector(owned);
          Vector<double> values(owned.size());
          for (unsigned int i = 0; i < owned.size(); ++i)
            values[i] = (*extra_force)[owned[i]];
          newton_constraints.distribute_local_to_global(values,
                                                        owned,
                                                        system_rhs);
        }
      if (matrix)
        system_matrix.compress(VectorOperation::add);
      system_rhs.compress(VectorOperation::add);

      // J <= 0 on one rank: every rank must leave together.
      const auto all = Utilities::MPI::all_gather(comm, inverted);
      for (const auto &s : all)
        if (!s.empty())
          throw internal::InvertedElement{s};
      return system_rhs.l2_norm();
    }

    template <int dim>
    void
    Solid<dim>::assemble_cell(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      FEValues<dim>                                        &fe_values,
      const bool                                            matrix,
      const double                                          load,
      const double                                          time,
      const double                                          mass_coefficient,
      const Vector<double>                                 *acceleration,
      const bool                                            stiffness,
      FullMatrix<double>                                   &cell_matrix,
      Vector<double>                                       &cell_rhs,
      std::string                                          &inverted) const
    {
      const FEValuesExtractors::Vector     disp(0);
      const unsigned int                   n_dofs = fe.n_dofs_per_cell();
      const unsigned int                   n_q    = quadrature_formula.size();
      const double                         rho    = parameters.density;
      std::vector<Tensor<2, dim>>          F(n_q);
      std::vector<double>                  J(n_q);
      std::vector<Tensor<1, dim>>          acc(n_q);
      std::vector<Tensor<2, dim>>          Grad(n_dofs);
      std::vector<Tensor<1, dim>>          N(n_dofs);
      std::vector<SymmetricTensor<2, dim>> FtG(n_dofs), CFtG(n_dofs);
      Vector<double>                       g_value(dim);
      std::vector<unsigned int>            component(n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
        component[i] = fe.system_to_component_index(i).first;

      fe_values.reinit(cell);
      deformation(fe_values, u, F, J);
      if (acceleration)
        fe_values[disp].get_function_values(*acceleration, acc);
      for (unsigned int q = 0; q < n_q; ++q)
        {
          if (!(J[q] > 0))
            {
              if (inverted.empty())
                inverted = "cell " + cell->id().to_string() + " at "
                           + point_string(cell->center())
                           + " (J = " + std::to_string(J[q]) + ")";
              continue;
            }
          const SymmetricTensor<2, dim> C  = symmetrize(transpose(F[q]) * F[q]);
          const auto                    st = material->stress_and_tangent(C);
          const Tensor<2, dim>          S  = st.S;
          const Tensor<2, dim>          P  = F[q] * S;
          const double                  JxW = fe_values.JxW(q);
          gravity->set_time(time);
          gravity->vector_value(fe_values.quadrature_point(q), g_value);
          Tensor<1, dim> body;
          for (unsigned int d = 0; d < dim; ++d)
            body[d] = load * rho * g_value[d];
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              Grad[i]  = fe_values[disp].gradient(i, q);
              N[i]     = fe_values[disp].value(i, q);
              FtG[i]   = symmetrize(transpose(F[q]) * Grad[i]);
              CFtG[i]  = st.tangent * FtG[i];
              double r = scalar_product(P, Grad[i]) - body * N[i];
              if (acceleration)
                r += rho * (acc[q] * N[i]);
              cell_rhs(i) -= r * JxW;
            }
          // The volume tangent is symmetric: fill the lower half. A shape
          // function of the FESystem has one nonzero component, so the
          // geometric and mass terms only couple equal components.
          if (matrix)
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                const unsigned int   ci      = component[i];
                const Tensor<1, dim> SgradNi = S * Grad[i][ci];
                for (unsigned int j = 0; j <= i; ++j)
                  {
                    double k = 0;
                    if (stiffness)
                      k += CFtG[i] * FtG[j];
                    if (component[j] == ci)
                      {
                        if (stiffness)
                          k += SgradNi * Grad[j][ci];
                        k += mass_coefficient * rho * N[i][ci] * N[j][ci];
                      }
                    cell_matrix(i, j) += k * JxW;
                  }
              }
        }
      if (matrix)
        for (unsigned int i = 0; i < n_dofs; ++i)
          for (unsigned int j = i + 1; j < n_dofs; ++j)
            cell_matrix(i, j) = cell_matrix(j, i);
    }

    template <int dim>
    void
    Solid<dim>::assemble_boundary(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      FEFaceValues<dim>                                    &fe_face,
      const bool                                            matrix,
      const bool                                            stiffness,
      const double                                          load,
      const double                                          time,
      FullMatrix<double>                                   &cell_matrix,
      Vector<double>                                       &cell_rhs) const
    {
      const FEValuesExtractors::Vector disp(0);
      const unsigned int               n_dofs = fe.n_dofs_per_cell();
      Vector<double>                   t_value(dim);
      for (const auto f : cell->face_indices())
        {
          if (!cell->face(f)->at_boundary())
            continue;
          const auto id = cell->face(f)->boundary_id();
          for (const auto &t : traction)
            if (t.id == id)
              {
                fe_face.reinit(cell, f);
                t.function->set_time(time);
                for (unsigned int q = 0; q < fe_face.n_quadrature_points; ++q)
                  {
                    t.function->vector_value(fe_face.quadrature_point(q),
                                             t_value);
                    Tensor<1, dim> tt;
                    for (unsigned int d = 0; d < dim; ++d)
                      tt[d] = load * t_value[d];
                    for (unsigned int i = 0; i < n_dofs; ++i)
                      cell_rhs(i)
                        += tt * fe_face[disp].value(i, q) * fe_face.JxW(q);
                  }
              }
          for (const auto &p : pressure)
            if (p.id == id)
              {
                fe_face.reinit(cell, f);
                p.function->set_time(time);
                std::vector<Tensor<2, dim>> grad_uf(
                  fe_face.n_quadrature_points);
                fe_face[disp].get_function_gradients(u, grad_uf);
                for (unsigned int q = 0; q < fe_face.n_quadrature_points; ++q)
                  {
                    const double pv
                      = load * p.function->value(fe_face.quadrature_point(q));
                    Tensor<2, dim> F = grad_uf[q];
                    for (unsigned int c = 0; c < dim; ++c)
                      F[c][c] += 1.;
                    const double J = determinant(F);
                    if (!(J > 0))
                      continue; // reported by the cell loop
                    const Tensor<2, dim> FinvT = transpose(invert(F));
                    const Tensor<1, dim> N0    = fe_face.normal_vector(q);
                    // t da = -p J F^-T N dA (Nanson)
                    const Tensor<1, dim> cofN = J * FinvT * N0;
                    for (unsigned int i = 0; i < n_dofs; ++i)
                      {
                        const Tensor<1, dim> Ni = fe_face[disp].value(i, q);
                        cell_rhs(i) -= pv * (Ni * cofN) * fe_face.JxW(q);
                        if (matrix && stiffness)
                          for (unsigned int j = 0; j < n_dofs; ++j)
                            {
                              const Tensor<2, dim> dF
                                = fe_face[disp].gradient(j, q);
                              // d(J F^-T)[dF] = J ((F^-T : dF) F^-T -
                              // F^-T dF^T F^-T)
                              const Tensor<2, dim> dcof
                                = J
                                  * (scalar_product(FinvT, dF) * FinvT
                                     - FinvT * transpose(dF) * FinvT);
                              // R = f_int - f_ext, f_ext = -p cof N
                              cell_matrix(i, j)
                                += pv * (Ni * (dcof * N0)) * fe_face.JxW(q);
                            }
                      }
                  }
              }
        }
    }
    template <int dim>
    unsigned int
    Solid<dim>::solve_linear(Vector<double> &du)
    {
      TimerOutput::Scope            scope(timer, "linear solver");
      TrilinosWrappers::MPI::Vector x(locally_owned_dofs, comm);
      unsigned int                  its = 0;
      if (parameters.linear_solver == "direct")
        {
          SolverControl                  control(1, 0);
          TrilinosWrappers::SolverDirect solver(
            control,
            TrilinosWrappers::SolverDirect::AdditionalData(
              false,
              parameters.direct_solver_type));
          solver.solve(system_matrix, x, system_rhs);
          its = 1;
        }
      else
        {
          TrilinosWrappers::PreconditionAMG                 amg;
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic              = true;
          data.higher_order_elements = parameters.degree > 1;
          data.constant_modes        = constant_modes;
          data.smoother_sweeps       = 2;
          data.aggregation_threshold = 0.02;
          amg.initialize(system_matrix, data);
          SolverControl control(5000,
                                std::max(parameters.linear_tolerance
                                           * system_rhs.l2_norm(),
                                         1e-300));
          try
            {
              if (parameters.linear_solver == "cg")
                {
                  TrilinosWrappers::SolverCG solver(control);
                  solver.solve(system_matrix, x, system_rhs, amg);
                }
              else
                {
                  TrilinosWrappers::SolverGMRES solver(
                    control,
                    TrilinosWrappers::SolverGMRES::AdditionalData(false, 200));
                  solver.solve(system_matrix, x, system_rhs, amg);
                }
            }
          catch (const std::exception &e)
            {
              throw SolverFailure(
                "solid: the linear solver (" + parameters.linear_solver
                + " + AMG) failed after " + std::to_string(control.last_step())
                + " iterations (" + short_message(e)
                + "); try Solid/Solver/Linear solver = "
                  "direct");
            }
          its = control.last_step();
        }
      du = Vector<double>(x); // gathers the complete vector on every rank
      newton_constraints.distribute(du);
      return its;
    }

    template <int dim>
    void
    Solid<dim>::apply_dirichlet(const double load, const double time)
    {
      for (const auto &d : dirichlet)
        {
          d.function->set_time(time);
          std::map<types::global_dof_index, double> values;
          VectorTools::interpolate_boundary_values(dof_handler,
                                                   d.id,
                                                   *d.function,
                                                   values,
                                                   d.mask);
          for (const auto &[dof, value] : values)
            u[dof] = load * value;
        }
      hanging_node_constraints.distribute(u);
    }

    template <int dim>
    bool
    Solid<dim>::newton(const double load,
                       const double time,
                       const bool   newmark,
                       const double dt_step,
                       std::string &why)
    {
      last_newton_iterations = 0;
      last_linear_iterations = 0;
      const double c_mass
        = newmark ? 1. / (newmark_beta * dt_step * dt_step) : 0.;
      // generalized-alpha: the balance at u_{n+1-af}, a_{n+1-am}, t_{n+1-af};
      // the tangent with respect to u_{n+1} is (1 - af) times the one
      // assembled at u_{n+1-af} with the mass scaled by (1 - am) / (1 - af).
      const double   am = newmark ? alpha_m : 0., af = newmark ? alpha_f : 0.;
      Vector<double> u_new, a_alpha;
      double         res0 = -1;
      Vector<double> du(u.size());
      std::ostringstream history;
      history << std::setprecision(2);
      for (unsigned int it = 0; it <= parameters.max_newton_iterations; ++it)
        {
          if (newmark)
            {
              // a_{n+1} from the Newmark displacement update
              for (unsigned int i = 0; i < u.size(); ++i)
                a[i] = c_mass * (u[i] - u_old[i] - dt_step * v_old[i])
                       - (1. / (2. * newmark_beta) - 1.) * a_old[i];
            }
          double res;
          if (newmark)
            {
              a_alpha = a;
              a_alpha.sadd(1. - am, am, a_old);
              u_new = u;
              u.sadd(1. - af, af, u_old);
            }
          try
            {
              res = assemble(true,
                             load,
                             time - af * dt_step,
                             c_mass * (1. - am) / (1. - af),
                             newmark ? &a_alpha : nullptr);
            }
          catch (const internal::InvertedElement &e)
            {
              if (newmark)
                u = u_new;
              why = "inverted element in " + e.where;
              return false;
            }
          if (newmark)
            u = u_new;
          if (res0 < 0)
            res0 = res;
          if (!std::isfinite(res))
            {
              why = "the residual is not finite";
              return false;
            }
          if (res <= parameters.newton_absolute_tolerance
              || (it > 0 && res <= parameters.newton_relative_tolerance * res0))
            {
              last_newton_iterations = it;
              return true;
            }
          history << " " << res;
          if (it == parameters.max_newton_iterations)
            break;
          last_linear_iterations += solve_linear(du);
          u.add(1. / (1. - af), du);
          // Near round-off the residual stalls at a floor set by the
          // stiffness; an update that is negligible against u is converged.
          if (it > 0
              && du.l2_norm()
                   <= parameters.newton_relative_tolerance * u.l2_norm())
            {
              last_newton_iterations = it + 1;
              return true;
            }
        }
      std::ostringstream os;
      os << "Newton did not converge in " << parameters.max_newton_iterations
         << " iterations (residuals" << history.str() << ")";
      why = os.str();
      return false;
    }

#define IFEM_SOLID_INSTANTIATE(dim)                                              \
  template void   Solid<dim>::deformation(const FEValues<dim> &,                 \
                                        const Vector<double> &,                \
                                        std::vector<Tensor<2, dim>> &,         \
                                        std::vector<double> &);                \
  template double Solid<dim>::assemble(const bool,                               \
                                       const double,                             \
                                       const double,                             \
                                       const double,                             \
                                       const Vector<double> *,                   \
                                       const bool,                               \
                                       const Vector<double> *);                  \
  template void   Solid<dim>::assemble_cell(                                     \
    const typename DoFHandler<dim>::active_cell_iterator &,                    \
    FEValues<dim> &,                                                           \
    const bool,                                                                \
    const double,                                                              \
    const double,                                                              \
    const double,                                                              \
    const Vector<double> *,                                                    \
    const bool,                                                                \
    FullMatrix<double> &,                                                      \
    Vector<double> &,                                                          \
    std::string &) const;                                                      \
  template void Solid<dim>::assemble_boundary(                                   \
    const typename DoFHandler<dim>::active_cell_iterator &,                      \
    FEFaceValues<dim> &,                                                         \
    const bool,                                                                  \
    const bool,                                                                  \
    const double,                                                                \
    const double,                                                                \
    FullMatrix<double> &,                                                        \
    Vector<double> &) const;                                                     \
  template unsigned int Solid<dim>::solve_linear(Vector<double> &);              \
  template void         Solid<dim>::apply_dirichlet(const double, const double); \
  template bool         Solid<dim>::newton(const double,                         \
                                   const double,                         \
                                   const bool,                           \
                                   const double,                         \
                                   std::string &);

    IFEM_SOLID_INSTANTIATE(2)
    IFEM_SOLID_INSTANTIATE(3)
#undef IFEM_SOLID_INSTANTIATE
  } // namespace solid
} // namespace ifem
