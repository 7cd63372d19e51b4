// Solid::surface_quadrature(): the boundary's Gauss points at the current
// configuration, for the surface force terms.

#include <ifem/solid/solid.h>

#include <deal.II/base/numbers.h>

#include <deal.II/fe/fe_values.h>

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

    template SurfaceQuadrature<2>
    Solid<2>::surface_quadrature() const;
    template SurfaceQuadrature<3>
    Solid<3>::surface_quadrature() const;
  } // namespace solid
} // namespace ifem
