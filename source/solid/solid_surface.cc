// Solid::surface_quadrature(): the boundary's Gauss points at the current
// configuration, for the surface force terms; Solid::enclosed_volume(): the
// volume a closed part of the boundary encloses.

#include <ifem/base/exceptions.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/numbers.h>

#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace ifem
{
  namespace solid
  {
    template <int dim>
    SurfaceQuadrature<dim>
    Solid<dim>::surface_quadrature() const
    {
      SurfaceQuadrature<dim>    s;
      const unsigned int        invalid = numbers::invalid_unsigned_int;
      std::vector<unsigned int> node_of_dof(dof_handler.n_dofs(), invalid);
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        node_of_dof[node_dofs[n][0]] = n;
      const std::vector<Point<dim>> x = current_positions();

      FEFaceValues<dim>                    fe_face(fe,
                                face_quadrature_formula,
                                update_values | update_gradients
                                  | update_normal_vectors | update_JxW_values);
      const FEValuesExtractors::Vector     disp(0);
      const unsigned int                   n_q = face_quadrature_formula.size();
      std::vector<Tensor<2, dim>>          grad_u(n_q);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      std::vector<unsigned int>            local;
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              fe_face.reinit(cell, f);
              cell->get_dof_indices(cell_dofs);
              fe_face[disp].get_function_gradients(u, grad_u);
              // the x-component DoFs with support on the face stand for
              // their nodes
              local.clear();
              std::vector<unsigned int> nodes;
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                if (fe.system_to_component_index(i).first == 0
                    && fe.has_support_on_face(i, f))
                  {
                    local.push_back(i);
                    nodes.push_back(node_of_dof[cell_dofs[i]]);
                  }
              const unsigned int face = s.face_nodes.size();
              s.face_nodes.push_back(nodes);
              s.face_boundary_ids.push_back(cell->face(f)->boundary_id());
              for (unsigned int q = 0; q < n_q; ++q)
                {
                  std::vector<double> N(local.size());
                  Point<dim>          xq;
                  for (unsigned int k = 0; k < local.size(); ++k)
                    {
                      N[k] = fe_face.shape_value(local[k], q);
                      for (unsigned int d = 0; d < dim; ++d)
                        xq[d] += N[k] * x[nodes[k]][d];
                    }
                  Tensor<2, dim> F = grad_u[q];
                  for (unsigned int d = 0; d < dim; ++d)
                    F[d][d] += 1.;
                  const Tensor<1, dim> n
                    = transpose(invert(F)) * fe_face.normal_vector(q);
                  s.points.push_back(xq);
                  s.normals.push_back(n / n.norm());
                  s.weights.push_back(fe_face.JxW(q));
                  s.point_face.push_back(face);
                  s.shape_values.push_back(std::move(N));
                }
            }
      return s;
    }

    namespace
    {
      /**
       * int x . n da and int n da over the faces of @p ids (n the solid's
       * outward normal); @p at_point, if given, sees each Gauss point's
       * n da with its face values and cell.
       */
      template <int dim>
      std::pair<double, Tensor<1, dim>>
      enclosing_integrals(const DoFHandler<dim>                 &dof_handler,
                          const Quadrature<dim - 1>             &quadrature,
                          const Vector<double>                  &u,
                          const std::vector<types::boundary_id> &ids,
                          const bool                             current,
                          double                                &area,
                          const std::function<void(
                            const typename DoFHandler<dim>::cell_iterator &,
                            const FEFaceValues<dim> &,
                            const unsigned int,
                            const Tensor<1, dim> &)>            &at_point
                          = {})
      {
        FEFaceValues<dim>                fe_face(dof_handler.get_fe(),
                                  quadrature,
                                  update_values | update_gradients
                                    | update_normal_vectors
                                    | update_quadrature_points
                                    | update_JxW_values);
        const FEValuesExtractors::Vector disp(0);
        std::vector<Tensor<1, dim>>      u_q(quadrature.size());
        std::vector<Tensor<2, dim>>      grad_u(quadrature.size());
        double                           x_dot_n = 0;
        Tensor<1, dim>                   n_sum;
        area = 0;
        for (const auto &cell : dof_handler.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary()
                && std::find(ids.begin(),
                             ids.end(),
                             cell->face(f)->boundary_id())
                     != ids.end())
              {
                fe_face.reinit(cell, f);
                fe_face[disp].get_function_values(u, u_q);
                fe_face[disp].get_function_gradients(u, grad_u);
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  {
                    Tensor<2, dim> F;
                    Point<dim>     x = fe_face.quadrature_point(q);
                    if (current)
                      {
                        F = grad_u[q];
                        x += u_q[q];
                      }
                    for (unsigned int d = 0; d < dim; ++d)
                      F[d][d] += 1.;
                    // Nanson: n da = J F^-T N dA_0
                    const Tensor<1, dim> n_da
                      = determinant(F) * transpose(invert(F))
                        * fe_face.normal_vector(q) * fe_face.JxW(q);
                    x_dot_n += x * n_da;
                    n_sum += n_da;
                    area += n_da.norm();
                    if (at_point)
                      at_point(cell, fe_face, q, n_da);
                  }
              }
        return {x_dot_n, n_sum};
      }
    } // namespace

    template <int dim>
    double
    Solid<dim>::enclosed_volume(const bool current) const
    {
      return current ? enclosed_volume(u) : reference_enclosed_volume;
    }

    template <int dim>
    double
    Solid<dim>::enclosed_volume(const Vector<double> &d) const
    {
      const auto &ids = parameters.enclosed_volume_boundaries;
      if (ids.empty())
        return 0.;
      double     area      = 0;
      const auto integrals = enclosing_integrals(dof_handler,
                                                 face_quadrature_formula,
                                                 d,
                                                 ids,
                                                 true,
                                                 area);
      // the solid's normal points into a cavity and out of its outer
      // surface: the sign tells which the faces are
      return std::abs(integrals.first) / dim;
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::enclosed_volume_gradient() const
    {
      return enclosed_volume_gradient(u);
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::enclosed_volume_gradient(const Vector<double> &d) const
    {
      std::vector<Tensor<1, dim>> gradient(node_dofs.size());
      const auto                 &ids = parameters.enclosed_volume_boundaries;
      if (ids.empty())
        return gradient;
      const unsigned int        invalid = numbers::invalid_unsigned_int;
      std::vector<unsigned int> node_of_dof(dof_handler.n_dofs(), invalid);
      for (unsigned int n = 0; n < node_dofs.size(); ++n)
        node_of_dof[node_dofs[n][0]] = n;
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      double                               area = 0;
      // dV = -+int dx . n da over the faces (a cavity's normal is -n, an
      // outer surface's +n), and dx = sum_a N_a dx_a on the surface
      const auto integrals = enclosing_integrals<dim>(
        dof_handler,
        face_quadrature_formula,
        d,
        ids,
        true,
        area,
        [&](const typename DoFHandler<dim>::cell_iterator &cell,
            const FEFaceValues<dim>                       &fe_face,
            const unsigned int                             q,
            const Tensor<1, dim>                          &n_da) {
          cell->get_dof_indices(cell_dofs);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            if (fe.system_to_component_index(i).first == 0)
              {
                const double N = fe_face.shape_value(i, q);
                if (N != 0.)
                  gradient[node_of_dof[cell_dofs[i]]] -= N * n_da;
              }
        });
      if (integrals.first > 0)
        for (auto &g : gradient)
          g = -g;
      return gradient;
    }

    template <int dim>
    void
    Solid<dim>::check_enclosed_volume_boundaries() const
    {
      const auto &ids = parameters.enclosed_volume_boundaries;
      if (ids.empty())
        return;
      double            area      = 0;
      const auto        integrals = enclosing_integrals(dof_handler,
                                                 face_quadrature_formula,
                                                 u,
                                                 ids,
                                                 false,
                                                 area);
      const std::string entry     = "Solid/Enclosed volume boundaries";
      if (area == 0)
        throw InputError(entry
                         + ": the solid mesh has no boundary face "
                           "with these ids");
      // a closed surface has int n da = 0 exactly (its faces are the
      // FE's straight or bilinear patches)
      if (integrals.second.norm() > 1e-10 * area)
        throw InputError(entry
                         + ": the faces do not close a volume "
                           "(int n da = "
                         + std::to_string(integrals.second.norm())
                         + " over an area " + std::to_string(area) + ")");
      if (integrals.first == 0)
        throw InputError(entry + ": the faces enclose no volume");
    }

    template double
    Solid<2>::enclosed_volume(const bool) const;
    template double
    Solid<3>::enclosed_volume(const bool) const;
    template std::vector<Tensor<1, 2>>
    Solid<2>::enclosed_volume_gradient() const;
    template std::vector<Tensor<1, 3>>
    Solid<3>::enclosed_volume_gradient() const;
    template double
    Solid<2>::enclosed_volume(const Vector<double> &) const;
    template double
    Solid<3>::enclosed_volume(const Vector<double> &) const;
    template std::vector<Tensor<1, 2>>
    Solid<2>::enclosed_volume_gradient(const Vector<double> &) const;
    template std::vector<Tensor<1, 3>>
    Solid<3>::enclosed_volume_gradient(const Vector<double> &) const;
    template void
    Solid<2>::check_enclosed_volume_boundaries() const;
    template void
    Solid<3>::check_enclosed_volume_boundaries() const;

    template SurfaceQuadrature<2>
    Solid<2>::surface_quadrature() const;
    template SurfaceQuadrature<3>
    Solid<3>::surface_quadrature() const;
  } // namespace solid
} // namespace ifem
