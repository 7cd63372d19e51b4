#include <ifem/base/exceptions.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/numerics/rtree.h>

#include <algorithm>
#include <iterator>
#include <limits>

namespace ifem
{
  namespace solid
  {
    template <int dim>
    std::vector<types::global_dof_index>
    Solid<dim>::rank_independent_dof_order() const
    {
      const auto                           invalid = numbers::invalid_dof_index;
      std::vector<types::global_dof_index> order(dof_handler.n_dofs(), invalid);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      types::global_dof_index              next = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(cell_dofs);
          for (const auto g : cell_dofs)
            if (order[g] == invalid)
              order[g] = next++;
        }
      AssertThrow(next == order.size(),
                  ExcMessage("solid: a DoF belongs to no cell"));
      return order;
    }

    template <int dim>
    unsigned int
    Solid<dim>::n_nodes() const
    {
      return node_points.size();
    }

    template <int dim>
    const std::vector<Point<dim>> &
    Solid<dim>::reference_positions() const
    {
      return node_points;
    }

    template <int dim>
    const std::vector<std::array<types::global_dof_index, dim>> &
    Solid<dim>::node_dof_indices() const
    {
      return node_dofs;
    }

    template <int dim>
    std::vector<Point<dim>>
    Solid<dim>::current_positions() const
    {
      std::vector<Point<dim>> x(node_points);
      for (unsigned int n = 0; n < x.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          x[n][d] += u[node_dofs[n][d]];
      return x;
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::nodal_velocities() const
    {
      return dof_to_nodal(v);
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::nodal_accelerations() const
    {
      return dof_to_nodal(a);
    }

    template <int dim>
    void
    Solid<dim>::set_nodal_velocities(const std::vector<Tensor<1, dim>> &w)
    {
      if (w.size() != node_points.size())
        throw InputError("Solid::set_nodal_velocities: "
                         + std::to_string(w.size()) + " velocities for "
                         + std::to_string(node_points.size()) + " nodes");
      v = nodal_to_dof_vector(w);
      // hanging nodes follow their masters, so the FE field stays conforming
      hanging_node_constraints.distribute(v);
    }

    template <int dim>
    void
    Solid<dim>::advance_positions(const double dt_step)
    {
      u.add(dt_step, v);
      for (unsigned int i = 0; i < v.size(); ++i)
        a[i] = (v[i] - v_fsi_previous[i]) / dt_step;
      v_fsi_previous = v;
      current_time += dt_step;
    }

    template <int dim>
    FSIForce<dim>
    Solid<dim>::fsi_force(const double                       rho_f,
                          const double                       mu_f,
                          const Tensor<1, dim>              &g,
                          const std::vector<Tensor<1, dim>> &accelerations,
                          const VelocityGradient            &grad_v,
                          const std::vector<Tensor<1, dim>> &extra) const
    {
      const unsigned int n_nodes_total = node_points.size();
      if (accelerations.size() != n_nodes_total
          || (!extra.empty() && extra.size() != n_nodes_total))
        throw InputError("Solid::fsi_force: the accelerations and extra "
                         "forces need one entry per solid node ("
                         + std::to_string(n_nodes_total) + ")");
      // nodal accelerations as a DoF vector, to evaluate a_h at q points
      const Vector<double> acc = nodal_to_dof_vector(accelerations);

      const double   drho = parameters.density - rho_f;
      Vector<double> f_inert(u.size()), f_int(u.size()), f_ext(u.size());
      FEValues<dim>  fv(fe,
                       quadrature_formula,
                       update_values | update_gradients
                         | update_quadrature_points | update_JxW_values);
      const FEValuesExtractors::Vector     disp(0);
      const unsigned int                   n_dofs = fe.n_dofs_per_cell();
      const unsigned int                   n_q    = quadrature_formula.size();
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::vector<Tensor<2, dim>>          F_q(n_q);
      std::vector<double>                  J_q(n_q);
      std::vector<Tensor<1, dim>>          u_q(n_q), a_q(n_q);
      std::string                          inverted;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            cell->get_dof_indices(dofs);
            deformation(fv, u, F_q, J_q);
            fv[disp].get_function_values(u, u_q);
            fv[disp].get_function_values(acc, a_q);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Tensor<2, dim> &F = F_q[q];
                const double          J = J_q[q];
                if (!(J > 0))
                  {
                    // all ranks must leave together: report after the loop
                    if (inverted.empty())
                      inverted
                        = "solid: inverted element (J = " + std::to_string(J)
                          + ") in cell " + cell->id().to_string() + " at "
                          + point_string(cell->center())
                          + " at t = " + std::to_string(current_time);
                    continue;
                  }
                Tensor<2, dim> P = F
                                   * Tensor<2, dim>(material->stress(
                                     symmetrize(transpose(F) * F)));
                if (grad_v)
                  {
                    const Point<dim>     x = fv.quadrature_point(q) + u_q[q];
                    const Tensor<2, dim> L
                      = grad_v(cell->active_cell_index(), q, x);
                    const Tensor<2, dim> sigma_f = mu_f * (L + transpose(L));
                    P -= J * sigma_f * transpose(invert(F));
                  }
                const double JxW = fv.JxW(q);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    const Tensor<1, dim> Ni = fv[disp].value(i, q);
                    f_inert(dofs[i]) += drho * (a_q[q] * Ni) * JxW;
                    f_int(dofs[i])
                      += scalar_product(P, fv[disp].gradient(i, q)) * JxW;
                    f_ext(dofs[i]) += drho * (g * Ni) * JxW;
                  }
              }
          }
      for (const auto &msg : Utilities::MPI::all_gather(comm, inverted))
        if (!msg.empty())
          throw SolverFailure(msg);
      Utilities::MPI::sum(f_inert, comm, f_inert);
      Utilities::MPI::sum(f_int, comm, f_int);
      Utilities::MPI::sum(f_ext, comm, f_ext);

      FSIForce<dim> r;
      for (auto *w : {&r.inertial, &r.internal, &r.external, &r.total})
        w->resize(n_nodes_total);
      for (unsigned int n = 0; n < n_nodes_total; ++n)
        for (unsigned int d = 0; d < dim; ++d)
          {
            const auto i     = node_dofs[n][d];
            r.inertial[n][d] = f_inert(i);
            r.internal[n][d] = f_int(i);
            r.external[n][d] = f_ext(i) + (extra.empty() ? 0. : extra[n][d]);
            r.total[n][d]
              = -r.inertial[n][d] - r.internal[n][d] + r.external[n][d];
          }
      return r;
    }

    template <int dim>
    double
    Solid<dim>::elastic_cell_terms(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const Vector<double>                                 &displacement,
      Vector<double>                                       &force,
      FullMatrix<double>                                   *tangent) const
    {
      if (!cell_terms_values)
        cell_terms_values
          = std::make_unique<FEValues<dim>>(fe,
                                            quadrature_formula,
                                            update_gradients
                                              | update_JxW_values);
      FEValues<dim> &fv = *cell_terms_values;
      fv.reinit(cell);
      const FEValuesExtractors::Vector     disp(0);
      const unsigned int                   n_dofs = fe.n_dofs_per_cell();
      const unsigned int                   n_q    = quadrature_formula.size();
      std::vector<Tensor<2, dim>>          F_q(n_q), Grad(n_dofs);
      std::vector<double>                  J_q(n_q);
      std::vector<SymmetricTensor<2, dim>> FtG(n_dofs), CFtG(n_dofs);
      deformation(fv, displacement, F_q, J_q);
      force.reinit(n_dofs);
      if (tangent)
        tangent->reinit(n_dofs, n_dofs);
      double jmin = std::numeric_limits<double>::max();
      for (unsigned int q = 0; q < n_q; ++q)
        {
          const Tensor<2, dim> &F = F_q[q];
          const double          J = J_q[q];
          jmin                    = std::min(jmin, J);
          if (!(J > 0))
            continue;
          const SymmetricTensor<2, dim> C   = symmetrize(transpose(F) * F);
          const auto                    st  = material->stress_and_tangent(C);
          const Tensor<2, dim>          S   = st.S;
          const Tensor<2, dim>          P   = F * S;
          const double                  JxW = fv.JxW(q);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              Grad[i] = fv[disp].gradient(i, q);
              force(i) += scalar_product(P, Grad[i]) * JxW;
              if (tangent)
                {
                  FtG[i]  = symmetrize(transpose(F) * Grad[i]);
                  CFtG[i] = st.tangent * FtG[i];
                }
            }
          // as in assemble(): a shape function has one nonzero component,
          // so the geometric term only couples equal components
          if (tangent)
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                const unsigned int   ci = fe.system_to_component_index(i).first;
                const Tensor<1, dim> SgradNi = S * Grad[i][ci];
                for (unsigned int j = 0; j < n_dofs; ++j)
                  {
                    double k = CFtG[i] * FtG[j];
                    if (fe.system_to_component_index(j).first == ci)
                      k += SgradNi * Grad[j][ci];
                    (*tangent)(i, j) += k * JxW;
                  }
              }
        }
      return jmin;
    }

    template <int dim>
    double
    Solid<dim>::elastic_nodal_force(const Vector<double>        &d,
                                    std::vector<Tensor<1, dim>> &f) const
    {
      Vector<double>                       f_all(dof_handler.n_dofs()), f_e;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      double jmin = std::numeric_limits<double>::max();
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          jmin = std::min(jmin, elastic_cell_terms(cell, d, f_e, nullptr));
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            f_all[dofs[i]] += f_e[i];
        }
      f = dof_to_nodal(f_all);
      return jmin;
    }

    template <int dim>
    std::vector<Point<dim>>
    Solid<dim>::quadrature_positions() const
    {
      const unsigned int          n_q = quadrature_formula.size();
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_values | update_quadrature_points);
      std::vector<Tensor<1, dim>> uq(n_q);
      std::vector<Point<dim>>     x(triangulation.n_active_cells() * n_q);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fv.reinit(cell);
          fv[FEValuesExtractors::Vector(0)].get_function_values(u, uq);
          for (unsigned int q = 0; q < n_q; ++q)
            x[cell->active_cell_index() * n_q + q]
              = fv.quadrature_point(q) + uq[q];
        }
      return x;
    }

    template <int dim>
    std::vector<bool>
    Solid<dim>::contains(const std::vector<Point<dim>> &x) const
    {
      namespace bgi = boost::geometry::index;
      const MappingQEulerian<dim, Vector<double>> mapping(fe.degree,
                                                          dof_handler,
                                                          u);
      std::vector<typename DoFHandler<dim>::active_cell_iterator> cells;
      std::vector<BoundingBox<dim>>                               boxes;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          const auto       v = mapping.get_vertices(cell);
          BoundingBox<dim> box(std::vector<Point<dim>>(v.begin(), v.end()));
          // a curved (degree > 1) cell bulges past its vertices' box
          const auto corners = box.get_boundary_points();
          box.extend(0.25 * corners.first.distance(corners.second));
          cells.push_back(cell);
          boxes.push_back(box);
        }
      const auto        tree = pack_rtree_of_indices(boxes);
      std::vector<bool> inside(x.size(), false);
      for (unsigned int i = 0; i < x.size(); ++i)
        {
          std::vector<unsigned int> found;
          tree.query(bgi::intersects(BoundingBox<dim>({x[i], x[i]})),
                     std::back_inserter(found));
          for (const unsigned int c : found)
            {
              try
                {
                  const Point<dim> xi
                    = mapping.transform_real_to_unit_cell(cells[c], x[i]);
                  if (GeometryInfo<dim>::is_inside_unit_cell(xi, 1e-10))
                    {
                      inside[i] = true;
                      break;
                    }
                }
              catch (const typename Mapping<dim>::ExcTransformationFailed &)
                {
                  // the point is far outside this cell
                }
            }
        }
      return inside;
    }

    template <int dim>
    std::vector<double>
    Solid<dim>::quadrature_weights() const
    {
      const unsigned int  n_q = quadrature_formula.size();
      FEValues<dim>       fv(fe, quadrature_formula, update_JxW_values);
      std::vector<double> w(triangulation.n_active_cells() * n_q);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fv.reinit(cell);
          for (unsigned int q = 0; q < n_q; ++q)
            w[cell->active_cell_index() * n_q + q] = fv.JxW(q);
        }
      return w;
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::body_force_nodal_forces(
      const std::vector<Tensor<1, dim>> &density) const
    {
      const unsigned int n_q = quadrature_formula.size();
      AssertDimension(density.size(), triangulation.n_active_cells() * n_q);
      FEValues<dim>                        fv(fe,
                       quadrature_formula,
                       update_values | update_JxW_values);
      Vector<double>                       f_all(dof_handler.n_dofs());
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fv.reinit(cell);
          cell->get_dof_indices(dofs);
          const unsigned int first = cell->active_cell_index() * n_q;
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              const unsigned int c = fe.system_to_component_index(i).first;
              double             f = 0;
              for (unsigned int q = 0; q < n_q; ++q)
                f += fv.shape_value(i, q) * density[first + q][c] * fv.JxW(q);
              f_all[dofs[i]] += f;
            }
        }
      return dof_to_nodal(f_all);
    }

    template <int dim>
    double
    Solid<dim>::min_jacobian() const
    {
      return min_jacobian(u);
    }

    template <int dim>
    double
    Solid<dim>::min_jacobian(const Vector<double> &d) const
    {
      FEValues<dim>               fv(fe, quadrature_formula, update_gradients);
      std::vector<Tensor<2, dim>> F;
      std::vector<double>         J;
      double                      jmin = std::numeric_limits<double>::max();
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fv.reinit(cell);
          deformation(fv, d, F, J);
          for (const double j : J)
            jmin = std::min(jmin, j);
        }
      return jmin;
    }

    template <int dim>
    void
    Solid<dim>::find_clamped_components()
    {
      // node of each x DoF; a node's components are held where a face of
      // a Dirichlet boundary's id carries the node
      std::vector<int> node_of_x_dof(dof_handler.n_dofs(), -1);
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        node_of_x_dof[node_dofs[n][0]] = n;
      std::array<bool, dim> free;
      free.fill(false);
      clamped.assign(node_dofs.size(), free);
      any_clamped = false;
      std::vector<types::global_dof_index> cd(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            for (const auto &item : parameters.dirichlet)
              if (cell->face(f)->boundary_id() == item.id)
                {
                  cell->get_dof_indices(cd);
                  for (unsigned int i = 0; i < cd.size(); ++i)
                    if (fe.system_to_component_index(i).first == 0
                        && fe.has_support_on_face(i, f))
                      for (unsigned int d = 0; d < dim; ++d)
                        if (item.mask[d])
                          {
                            clamped[node_of_x_dof[cd[i]]][d] = true;
                            any_clamped                      = true;
                          }
                }
    }

    template <int dim>
    const std::vector<std::array<bool, dim>> &
    Solid<dim>::clamped_components() const
    {
      return clamped;
    }

    template <int dim>
    bool
    Solid<dim>::has_clamped_components() const
    {
      return any_clamped;
    }

    template <int dim>
    std::vector<double>
    Solid<dim>::lumped_mass() const
    {
      FEValues<dim>                        fv(fe,
                       quadrature_formula,
                       update_values | update_JxW_values);
      Vector<double>                       row_sum(dof_handler.n_dofs());
      std::vector<types::global_dof_index> cd(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fv.reinit(cell);
          cell->get_dof_indices(cd);
          for (unsigned int i = 0; i < cd.size(); ++i)
            for (unsigned int q = 0; q < quadrature_formula.size(); ++q)
              row_sum[cd[i]] += fv.shape_value(i, q) * fv.JxW(q);
        }
      std::vector<double> m(node_dofs.size());
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        m[n] = row_sum[node_dofs[n][0]];
      return m;
    }

    template <int dim>
    Vector<double>
    Solid<dim>::nodal_to_dof_vector(
      const std::vector<Tensor<1, dim>> &values) const
    {
      AssertDimension(values.size(), node_dofs.size());
      Vector<double> w(dof_handler.n_dofs());
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          w[node_dofs[n][d]] = values[n][d];
      return w;
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::dof_to_nodal(const Vector<double> &values) const
    {
      std::vector<Tensor<1, dim>> w(node_dofs.size());
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          w[n][d] = values[node_dofs[n][d]];
      return w;
    }

    template <int dim>
    Tensor<1, dim>
    Solid<dim>::velocity_integral(
      const std::vector<Tensor<1, dim>> &velocities) const
    {
      const Vector<double>        w = nodal_to_dof_vector(velocities);
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_values | update_JxW_values);
      std::vector<Tensor<1, dim>> vq(quadrature_formula.size());
      Tensor<1, dim>              m;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fv.reinit(cell);
          fv[FEValuesExtractors::Vector(0)].get_function_values(w, vq);
          for (unsigned int q = 0; q < vq.size(); ++q)
            m += vq[q] * fv.JxW(q);
        }
      return m;
    }

    template <int dim>
    SolidIntegrals<dim>
    Solid<dim>::integrals(const std::vector<Tensor<1, dim>> &velocities) const
    {
      const Vector<double>        w   = nodal_to_dof_vector(velocities);
      const unsigned int          n_q = quadrature_formula.size();
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_values | update_gradients
                         | update_quadrature_points | update_JxW_values);
      std::vector<Tensor<1, dim>> uq(n_q), vq(n_q);
      std::vector<Tensor<2, dim>> F;
      std::vector<double>         J;
      SolidIntegrals<dim>         r;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fv.reinit(cell);
          fv[FEValuesExtractors::Vector(0)].get_function_values(u, uq);
          deformation(fv, u, F, J);
          fv[FEValuesExtractors::Vector(0)].get_function_values(w, vq);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const double JxW = fv.JxW(q);
              r.reference_volume += JxW;
              r.volume += J[q] * JxW;
              r.centroid += (fv.quadrature_point(q) + uq[q]) * JxW;
              r.mean_velocity += vq[q] * JxW;
              r.kinetic_energy
                += 0.5 * parameters.density * (vq[q] * vq[q]) * JxW;
            }
        }
      r.centroid /= r.reference_volume;
      r.mean_velocity /= r.reference_volume;
      return r;
    }

    template <int dim>
    bool
    Solid<dim>::has_surface_loads() const
    {
      return !traction.empty() || !pressure.empty();
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::surface_load_nodal_forces(const double time) const
    {
      if (!has_surface_loads())
        return std::vector<Tensor<1, dim>>(node_dofs.size());
      // the boundary terms of the residual at load factor 1: cell_rhs is
      // f_ext of the faces there
      FEFaceValues<dim>  fe_face(fe,
                                face_quadrature_formula,
                                update_values | update_gradients
                                  | update_quadrature_points | update_JxW_values
                                  | update_normal_vectors);
      const unsigned int n_dofs = fe.n_dofs_per_cell();
      FullMatrix<double> no_matrix;
      Vector<double>     cell_f(n_dofs), f_all(dof_handler.n_dofs());
      std::vector<types::global_dof_index> dofs(n_dofs);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->at_boundary())
          {
            cell_f = 0;
            assemble_boundary(cell,
                              fe_face,
                              false,
                              false,
                              1.,
                              time,
                              no_matrix,
                              cell_f);
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < n_dofs; ++i)
              f_all[dofs[i]] += cell_f[i];
          }
      return dof_to_nodal(f_all);
    }

#define IFEM_SOLID_INSTANTIATE(dim)                                           \
  template std::vector<types::global_dof_index>                               \
                        Solid<dim>::rank_independent_dof_order() const;       \
  template unsigned int Solid<dim>::n_nodes() const;                          \
  template const std::vector<Point<dim>> &Solid<dim>::reference_positions()   \
    const;                                                                    \
  template const std::vector<std::array<types::global_dof_index, dim>>        \
                                      &Solid<dim>::node_dof_indices() const;  \
  template std::vector<Point<dim>>     Solid<dim>::current_positions() const; \
  template std::vector<Tensor<1, dim>> Solid<dim>::nodal_velocities() const;  \
  template std::vector<Tensor<1, dim>> Solid<dim>::nodal_accelerations()      \
    const;                                                                    \
  template void Solid<dim>::set_nodal_velocities(                             \
    const std::vector<Tensor<1, dim>> &);                                     \
  template void          Solid<dim>::advance_positions(const double);         \
  template FSIForce<dim> Solid<dim>::fsi_force(                               \
    const double,                                                             \
    const double,                                                             \
    const Tensor<1, dim> &,                                                   \
    const std::vector<Tensor<1, dim>> &,                                      \
    const VelocityGradient &,                                                 \
    const std::vector<Tensor<1, dim>> &) const;                               \
  template double Solid<dim>::elastic_cell_terms(                             \
    const typename DoFHandler<dim>::active_cell_iterator &,                   \
    const Vector<double> &,                                                   \
    Vector<double> &,                                                         \
    FullMatrix<double> *) const;                                              \
  template double Solid<dim>::elastic_nodal_force(                            \
    const Vector<double> &,                                                   \
    std::vector<Tensor<1, dim>> &) const;                                     \
  template std::vector<Point<dim>> Solid<dim>::quadrature_positions() const;  \
  template std::vector<double>     Solid<dim>::quadrature_weights() const;    \
  template std::vector<bool>       Solid<dim>::contains(                      \
    const std::vector<Point<dim>> &) const;                             \
  template std::vector<Tensor<1, dim>> Solid<dim>::body_force_nodal_forces(   \
    const std::vector<Tensor<1, dim>> &) const;                               \
  template double Solid<dim>::min_jacobian() const;                           \
  template double Solid<dim>::min_jacobian(const Vector<double> &) const;     \
  template void   Solid<dim>::find_clamped_components();                      \
  template const std::vector<std::array<bool, dim>>                           \
                              &Solid<dim>::clamped_components() const;        \
  template bool                Solid<dim>::has_clamped_components() const;    \
  template std::vector<double> Solid<dim>::lumped_mass() const;               \
  template Vector<double>      Solid<dim>::nodal_to_dof_vector(               \
    const std::vector<Tensor<1, dim>> &) const;                          \
  template Tensor<1, dim> Solid<dim>::velocity_integral(                      \
    const std::vector<Tensor<1, dim>> &) const;                               \
  template SolidIntegrals<dim> Solid<dim>::integrals(                         \
    const std::vector<Tensor<1, dim>> &) const;                               \
  template bool                        Solid<dim>::has_surface_loads() const; \
  template std::vector<Tensor<1, dim>> Solid<dim>::surface_load_nodal_forces( \
    const double) const;

    IFEM_SOLID_INSTANTIATE(2)
    IFEM_SOLID_INSTANTIATE(3)
#undef IFEM_SOLID_INSTANTIATE
  } // namespace solid
} // namespace ifem
