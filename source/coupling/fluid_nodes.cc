#include <ifem/base/exceptions.h>
#include <ifem/coupling/fluid_nodes.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <algorithm>
#include <string>

namespace ifem
{
  namespace coupling
  {
    template <int dim>
    void
    FluidNodes<dim>::reinit(const DoFHandler<dim>  &dof_handler,
                            const unsigned int      first_velocity_component,
                            const double            support_radius,
                            const PeriodicBox<dim> &periodic_box)
    {
      map_vertices(dof_handler.get_fe(), first_velocity_component);
      collect(dof_handler);
      n_mesh_nodes = position.size();
      original.resize(n_mesh_nodes);
      for (unsigned int n = 0; n < n_mesh_nodes; ++n)
        original[n] = n;
      if (support_radius > 0. && periodic_box.any())
        add_periodic_images(periodic_box, support_radius);
      build_support_tree(support_radius);
    }



    template <int dim>
    void
    FluidNodes<dim>::add_periodic_images(const PeriodicBox<dim> &box,
                                         const double            support_radius)
    {
      // The points are wrapped into the box, so an image matters only if
      // its support reaches into it. The two nodes of a periodic pair (a
      // DoF and its periodicity master) each carry the volume of their own
      // side; the image of one lands on the other, and together they are
      // the node of the continued mesh.
      const auto   shifts    = box.image_shifts();
      const double tolerance = 1e-10;
      for (unsigned int n = 0; n < n_mesh_nodes; ++n)
        if (owned[n])
          for (const auto &s : shifts)
            {
              bool reaches = true;
              for (unsigned int d = 0; d < dim && reaches; ++d)
                {
                  const double x = position[n][d] + s[d];
                  const double r = support_radius * h[n][d]
                                   + tolerance * (box.upper[d] - box.lower[d]);
                  reaches = x + r >= box.lower[d] && x - r <= box.upper[d];
                }
              if (!reaches)
                continue;
              position.push_back(position[n] + s);
              dofs.push_back(dofs[n]);
              volume.push_back(volume[n]);
              h.push_back(h[n]);
              owned.push_back(true);
              original.push_back(n);
            }
    }



    template <int dim>
    void
    FluidNodes<dim>::map_vertices(const FiniteElement<dim> &fe,
                                  const unsigned int        first_component)
    {
      if (first_component + dim > fe.n_components())
        throw InputError("Coupling: the fluid element " + fe.get_name()
                         + " has no " + std::to_string(dim)
                         + " velocity components from component "
                         + std::to_string(first_component) + " on");
      for (unsigned int c = 0; c < dim; ++c)
        {
          const auto &sub = fe.get_sub_fe(first_component + c, 1);
          if (dynamic_cast<const FE_Q<dim> *>(&sub) == nullptr
              || sub.degree != 1)
            throw InputError("Coupling: the velocity components of the fluid "
                             "element "
                             + fe.get_name() + " must be FE_Q(1)");
        }
      // Matched by the unit support points, so it does not matter how the
      // FESystem is nested or ordered.
      constexpr unsigned int n_vertices = GeometryInfo<dim>::vertices_per_cell;
      vertex_to_system.assign(n_vertices, {});
      std::vector<std::array<bool, dim>> seen(n_vertices);
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          const unsigned int c = fe.system_to_component_index(i).first;
          if (c < first_component || c >= first_component + dim)
            continue;
          for (unsigned int v = 0; v < n_vertices; ++v)
            if (fe.unit_support_point(i).distance(
                  GeometryInfo<dim>::unit_cell_vertex(v))
                < 1e-12)
              {
                vertex_to_system[v][c - first_component] = i;
                seen[v][c - first_component]             = true;
              }
        }
      for (unsigned int v = 0; v < n_vertices; ++v)
        for (unsigned int c = 0; c < dim; ++c)
          Assert(seen[v][c], ExcInternalError());
    }



    template <int dim>
    void
    FluidNodes<dim>::collect(const DoFHandler<dim> &dof_handler)
    {
      position.clear();
      dofs.clear();
      volume.clear();
      h.clear();
      owned.clear();
      node_of_dof.clear();
      const IndexSet           &owned_dofs = dof_handler.locally_owned_dofs();
      const FiniteElement<dim> &fe         = dof_handler.get_fe();

      const QGauss<dim> quadrature(2);
      FEValues<dim>     fe_values(StaticMappingQ1<dim>::mapping,
                              fe,
                              quadrature,
                              update_values | update_JxW_values);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          {
            cell->get_dof_indices(cell_dofs);
            fe_values.reinit(cell);
            const BoundingBox<dim> box = cell->bounding_box();
            for (unsigned int v = 0; v < GeometryInfo<dim>::vertices_per_cell;
                 ++v)
              {
                const types::global_dof_index d0
                  = cell_dofs[vertex_to_system[v][0]];
                auto it = node_of_dof.find(d0);
                if (it == node_of_dof.end())
                  {
                    it = node_of_dof.emplace(d0, position.size()).first;
                    position.push_back(cell->vertex(v));
                    std::array<types::global_dof_index, dim> nd;
                    for (unsigned int c = 0; c < dim; ++c)
                      nd[c] = cell_dofs[vertex_to_system[v][c]];
                    dofs.push_back(nd);
                    volume.push_back(0.);
                    h.push_back(Tensor<1, dim>());
                    owned.push_back(owned_dofs.is_element(d0));
                  }
                const unsigned int n = it->second;
                if (!owned[n])
                  continue;
                // Lumped share: the integral of the node's shape function
                // over the cell (the row sum of the cell mass matrix).
                double share = 0.;
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  share += fe_values.shape_value(vertex_to_system[v][0], q)
                           * fe_values.JxW(q);
                volume[n] += share;
                for (unsigned int d = 0; d < dim; ++d)
                  h[n][d] = std::max(h[n][d], box.side_length(d));
              }
          }
    }



    template <int dim>
    void
    FluidNodes<dim>::build_support_tree(const double support_radius)
    {
      support_tree = decltype(support_tree)();
      if (!(support_radius > 0.))
        return;
      std::vector<std::pair<BoundingBox<dim>, unsigned int>> boxes;
      for (unsigned int n = 0; n < position.size(); ++n)
        if (owned[n])
          {
            Point<dim> lo = position[n], hi = position[n];
            for (unsigned int d = 0; d < dim; ++d)
              {
                lo[d] -= support_radius * h[n][d];
                hi[d] += support_radius * h[n][d];
              }
            boxes.emplace_back(BoundingBox<dim>(std::make_pair(lo, hi)), n);
          }
      support_tree = pack_rtree(boxes);
    }



    template struct FluidNodes<2>;
    template struct FluidNodes<3>;
  } // namespace coupling
} // namespace ifem
