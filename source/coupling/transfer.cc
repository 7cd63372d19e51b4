#include <ifem/base/exceptions.h>
#include <ifem/coupling/transfer.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>

#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "describe_point.h"
#include <boost/geometry/index/rtree.hpp>

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      namespace bgi = boost::geometry::index;

      TransferParameters
      parsed(ParameterHandler &prm)
      {
        TransferParameters parameters;
        parameters.parse_parameters(prm);
        return parameters;
      }

      // The inverse map of a non-affine cell is only iterated to a
      // tolerance; polish the unit point @p xi of @p x by Newton steps on
      // the Q1 map so that sum_J N_J(xi) x_J = x holds to round-off (the
      // reproduction property of fe); affine cells need no step. Returns
      // the Jacobian of the Q1 map at the polished point.
      template <int dim, typename CellIterator>
      Tensor<2, dim>
      polish_unit_point(const FiniteElement<dim> &q1,
                        const CellIterator       &cell,
                        const Point<dim>         &x_target,
                        Point<dim>               &xi)
      {
        constexpr unsigned int n_vertices
          = GeometryInfo<dim>::vertices_per_cell;
        Tensor<2, dim> jacobian;
        for (unsigned int it = 0; it < 4; ++it)
          {
            Point<dim> x;
            jacobian = Tensor<2, dim>();
            for (unsigned int v = 0; v < n_vertices; ++v)
              {
                x += q1.shape_value(v, xi) * cell->vertex(v);
                jacobian
                  += outer_product(cell->vertex(v), q1.shape_grad(v, xi));
              }
            const Tensor<1, dim> residual = x_target - x;
            if (residual.norm() <= 1e-15 * (x_target.norm() + cell->diameter()))
              break;
            xi += invert(jacobian) * residual;
            jacobian = Tensor<2, dim>();
            for (unsigned int v = 0; v < n_vertices; ++v)
              jacobian += outer_product(cell->vertex(v), q1.shape_grad(v, xi));
          }
        return jacobian;
      }
    } // namespace



    template <int dim>
    Transfer<dim>::Transfer(const TransferParameters &parameters_in)
        : parameters(parameters_in)
        , communicator(MPI_COMM_SELF)
    {
      parameters.validate();
      kernel = create_kernel<dim>(parameters);
    }



    template <int dim>
    Transfer<dim>::Transfer(const std::string &kernel,
                            const double       dilation_factor)
        : Transfer(TransferParameters{kernel, dilation_factor})
    {}



    template <int dim>
    Transfer<dim>::Transfer(ParameterHandler &prm)
        : Transfer(parsed(prm))
    {}



    template <int dim>
    Transfer<dim>::~Transfer()
    {
      tria_listener.disconnect();
    }



    template <int dim>
    void
    Transfer<dim>::declare_parameters(ParameterHandler &prm)
    {
      TransferParameters::declare_parameters(prm);
    }



    template <int dim>
    void
    Transfer<dim>::parse_parameters(ParameterHandler &prm)
    {
      const TransferParameters new_parameters = parsed(prm);
      kernel       = create_kernel<dim>(new_parameters);
      parameters   = new_parameters;
      mesh_changed = true;
    }



    template <int dim>
    void
    Transfer<dim>::reinit(const DoFHandler<dim>           &dof_handler_in,
                          const AffineConstraints<double> &constraints_in,
                          const std::vector<Point<dim>>   &points_in,
                          const unsigned int first_velocity_component)
    {
      if (mesh_changed || dof_handler != &dof_handler_in
          || mesh_n_dofs != dof_handler_in.n_dofs()
          || first_component != first_velocity_component)
        reinit_mesh(dof_handler_in, constraints_in, first_velocity_component);
      constraints = &constraints_in;
      move_points(points_in);
    }



    template <int dim>
    void
    Transfer<dim>::reinit_mesh(const DoFHandler<dim>           &dof_handler_in,
                               const AffineConstraints<double> &constraints_in,
                               const unsigned int first_velocity_component)
    {
      dof_handler     = &dof_handler_in;
      constraints     = &constraints_in;
      first_component = first_velocity_component;
      mesh_n_dofs     = dof_handler->n_dofs();

      const Triangulation<dim> &tria = dof_handler->get_triangulation();
      communicator                   = tria.get_communicator();
      this_rank = Utilities::MPI::this_mpi_process(communicator);

      nodes.reinit(*dof_handler,
                   first_component,
                   kernel->support_radius(),
                   periodic_box);

      tria_listener.disconnect();
      tria_listener
        = tria.signals.any_change.connect([this]() { mesh_changed = true; });
      mesh_changed = false;
      cache        = std::make_unique<GridTools::Cache<dim>>(tria);

      // The extent of the whole mesh sets the tolerance of the search.
      {
        double extent = 0.;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            extent = std::max(extent, cell->diameter());
        search_tolerance = 1e-10 * Utilities::MPI::max(extent, communicator)
                           * std::pow(2., tria.n_global_levels());
      }

      // A new mesh: the cells of the old points are gone.
      points.clear();
      point_cell.clear();
    }



    template <int dim>
    void
    Transfer<dim>::move_points(const std::vector<Point<dim>> &points_in)
    {
      if (dof_handler == nullptr)
        throw InputError("Coupling: move_points() before reinit_mesh()");
      if (mesh_changed)
        throw InputError("Coupling: the fluid mesh changed since "
                         "reinit_mesh(); call reinit() or reinit_mesh()");
      points = points_in;
      located.resize(points.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        located[i] = periodic_box.wrap(points[i]);
      locate_points();
      compute_weights();
    }



    template <int dim>
    void
    Transfer<dim>::locate_points()
    {
      const unsigned int n_ranks
        = Utilities::MPI::n_mpi_processes(communicator);
      const Mapping<dim> &mapping = cache->get_mapping();
      const auto  &tree = cache->get_locally_owned_cell_bounding_boxes_rtree();
      const double tolerance = 1e-10;

      const bool have_hints = (point_cell.size() == points.size());
      if (!have_hints)
        point_cell.assign(points.size(), dof_handler->end());
      point_unit.resize(points.size());
      owner.assign(points.size(), n_ranks);

      auto contains
        = [&](const typename Triangulation<dim>::active_cell_iterator &cell,
              const Point<dim>                                        &p,
              Point<dim>                                              &unit) {
            try
              {
                unit = mapping.transform_real_to_unit_cell(cell, p);
              }
            catch (const typename Mapping<dim>::ExcTransformationFailed &)
              {
                return false;
              }
            return GeometryInfo<dim>::is_inside_unit_cell(unit, tolerance);
          };

      std::vector<std::pair<BoundingBox<dim>,
                            typename Triangulation<dim>::active_cell_iterator>>
        candidates;
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          const Point<dim> &p     = located[i];
          bool              found = false;
          // The solid moves less than a cell per step: try the old cell
          // first, and only then search the tree.
          if (have_hints && point_cell[i] != dof_handler->end())
            found = contains(point_cell[i], p, point_unit[i]);
          if (!found)
            {
              candidates.clear();
              // a point on the boundary may lie a round-off outside the
              // bounding boxes of the cells: search with a small box
              Point<dim> lo = p, hi = p;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lo[d] -= search_tolerance;
                  hi[d] += search_tolerance;
                }
              tree.query(bgi::intersects(
                           BoundingBox<dim>(std::make_pair(lo, hi))),
                         std::back_inserter(candidates));
              // The tree order depends on the partition; take the cell with
              // the smallest id, so that a point on a face between two cells
              // always goes to the same one.
              std::sort(candidates.begin(),
                        candidates.end(),
                        [](const auto &a, const auto &b) {
                          return a.second->id() < b.second->id();
                        });
              for (const auto &c : candidates)
                if (contains(c.second, p, point_unit[i]))
                  {
                    point_cell[i] =
                      typename DoFHandler<dim>::active_cell_iterator(
                        &dof_handler->get_triangulation(),
                        c.second->level(),
                        c.second->index(),
                        dof_handler);
                    found = true;
                    break;
                  }
            }
          if (found)
            owner[i] = this_rank;
          else
            point_cell[i] = dof_handler->end();
        }

      // Each point goes to the lowest rank that holds it.
      if (n_ranks > 1)
        MPI_Allreduce(MPI_IN_PLACE,
                      owner.data(),
                      owner.size(),
                      MPI_UNSIGNED,
                      MPI_MIN,
                      communicator);
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          if (owner[i] == n_ranks)
            throw InputError("Coupling: "
                             + internal::describe_point(i, points[i])
                             + " lies outside the fluid domain (no fluid cell "
                               "holds it)");
          if (owner[i] != this_rank)
            point_cell[i] = dof_handler->end();
        }
    }



    template <int dim>
    void
    Transfer<dim>::compute_cell_rows(WeightRows<double> &cell_values)
    {
      const FiniteElement<dim> &fe = dof_handler->get_fe();
      // vertex v of the cell carries shape function v of FE_Q(1)
      const FiniteElement<dim> &q1      = fe.get_sub_fe(first_component, 1);
      constexpr unsigned int n_vertices = GeometryInfo<dim>::vertices_per_cell;

      gradient_rows.clear();
      cell_values.clear();
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          if (owner[i] == this_rank)
            {
              const auto &cell = point_cell[i];
              cell->get_dof_indices(dofs);
              Point<dim>          &xi = point_unit[i];
              const Tensor<2, dim> jacobian
                = polish_unit_point(q1, cell, located[i], xi);
              const Tensor<2, dim> inverse_transpose
                = transpose(invert(jacobian));
              for (unsigned int v = 0; v < n_vertices; ++v)
                {
                  const auto it = nodes.node_of_dof.find(
                    dofs[nodes.vertex_to_system[v][0]]);
                  Assert(it != nodes.node_of_dof.end(), ExcInternalError());
                  gradient_rows.add(it->second,
                                    inverse_transpose * q1.shape_grad(v, xi));
                  cell_values.add(it->second, q1.shape_value(v, xi));
                }
            }
          gradient_rows.end_row();
          cell_values.end_row();
        }
    }



    template <int dim>
    void
    Transfer<dim>::compute_weights()
    {
      WeightRows<double> cell_values;
      compute_cell_rows(cell_values);
      kernel->compute_weights(
        KernelData<dim>{nodes, located, cell_values, communicator},
        weights);

      // The nodes that the rows refer to, for gathering fluid values once.
      std::vector<bool> used(nodes.size(), false);
      for (const unsigned int J : weights.node)
        used[J] = true;
      for (const unsigned int J : gradient_rows.node)
        used[J] = true;
      std::vector<bool> used_mesh(nodes.n_mesh_nodes, false);
      used_nodes.clear();
      for (unsigned int J = 0; J < used.size(); ++J)
        if (used[J])
          {
            used_nodes.push_back(J);
            used_mesh[nodes.original[J]] = true;
          }
      used_mesh_nodes.clear();
      for (unsigned int J = 0; J < used_mesh.size(); ++J)
        if (used_mesh[J])
          used_mesh_nodes.push_back(J);
    }



    template <int dim>
    void
    Transfer<dim>::gather_node_values(
      const TrilinosWrappers::MPI::Vector &fluid_vector,
      std::vector<Tensor<1, dim>>         &node_values) const
    {
      AssertThrow(fluid_vector.size() == dof_handler->n_dofs(),
                  ExcDimensionMismatch(fluid_vector.size(),
                                       dof_handler->n_dofs()));
      node_values.resize(nodes.position.size());
      for (const unsigned int J : used_nodes)
        for (unsigned int c = 0; c < dim; ++c)
          node_values[J][c] = fluid_vector(nodes.dofs[J][c]);
    }



    template <int dim>
    void
    Transfer<dim>::interpolate(
      const TrilinosWrappers::MPI::Vector &fluid_vector,
      std::vector<Tensor<1, dim>>         &values) const
    {
      std::vector<Tensor<1, dim>> node_values;
      gather_node_values(fluid_vector, node_values);
      std::vector<double> sums(points.size() * dim, 0.);
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int k = weights.start[i]; k < weights.start[i + 1]; ++k)
          for (unsigned int c = 0; c < dim; ++c)
            sums[i * dim + c]
              += weights.value[k] * node_values[weights.node[k]][c];
      if (Utilities::MPI::n_mpi_processes(communicator) > 1)
        MPI_Allreduce(MPI_IN_PLACE,
                      sums.data(),
                      sums.size(),
                      MPI_DOUBLE,
                      MPI_SUM,
                      communicator);
      values.resize(points.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int c = 0; c < dim; ++c)
          values[i][c] = sums[i * dim + c];
    }



    template <int dim>
    void
    Transfer<dim>::interpolate_gradient(
      const TrilinosWrappers::MPI::Vector &fluid_vector,
      std::vector<Tensor<2, dim>>         &gradients) const
    {
      std::vector<Tensor<1, dim>> node_values;
      gather_node_values(fluid_vector, node_values);
      std::vector<double> sums(points.size() * dim * dim, 0.);
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int k = gradient_rows.start[i];
             k < gradient_rows.start[i + 1];
             ++k)
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              sums[(i * dim + a) * dim + b]
                += node_values[gradient_rows.node[k]][a]
                   * gradient_rows.value[k][b];
      if (Utilities::MPI::n_mpi_processes(communicator) > 1)
        MPI_Allreduce(MPI_IN_PLACE,
                      sums.data(),
                      sums.size(),
                      MPI_DOUBLE,
                      MPI_SUM,
                      communicator);
      gradients.resize(points.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = 0; b < dim; ++b)
            gradients[i][a][b] = sums[(i * dim + a) * dim + b];
    }



    template <int dim>
    void
    Transfer<dim>::add_node_values(
      const std::vector<Tensor<1, dim>> &node_values,
      TrilinosWrappers::MPI::Vector     &fluid_vector) const
    {
      AssertThrow(fluid_vector.size() == dof_handler->n_dofs(),
                  ExcDimensionMismatch(fluid_vector.size(),
                                       dof_handler->n_dofs()));
      AssertThrow(!fluid_vector.has_ghost_elements(),
                  ExcMessage("Coupling: spread() needs a non-ghosted vector"));
      std::vector<types::global_dof_index> indices;
      Vector<double>                       local;
      indices.reserve(used_mesh_nodes.size() * dim);
      for (const unsigned int J : used_mesh_nodes)
        for (unsigned int c = 0; c < dim; ++c)
          indices.push_back(nodes.dofs[J][c]);
      local.reinit(indices.size());
      unsigned int k = 0;
      for (const unsigned int J : used_mesh_nodes)
        for (unsigned int c = 0; c < dim; ++c, ++k)
          local[k] = node_values[J][c];
      // Hanging nodes and periodicity-constrained DoFs pass their force to
      // their masters; Dirichlet DoFs drop it (the wall takes it).
      constraints->distribute_local_to_global(local, indices, fluid_vector);
      fluid_vector.compress(VectorOperation::add);
    }



    template <int dim>
    void
    Transfer<dim>::spread(const std::vector<Tensor<1, dim>> &point_forces,
                          TrilinosWrappers::MPI::Vector     &fluid_vector) const
    {
      AssertThrow(point_forces.size() == points.size(),
                  ExcDimensionMismatch(point_forces.size(), points.size()));
      std::vector<Tensor<1, dim>> node_values(nodes.position.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int k = weights.start[i]; k < weights.start[i + 1]; ++k)
          node_values[nodes.original[weights.node[k]]]
            += weights.value[k] * point_forces[i];
      add_node_values(node_values, fluid_vector);
    }



    template <int dim>
    void
    Transfer<dim>::spread_scalar(
      const std::vector<double>     &point_values,
      TrilinosWrappers::MPI::Vector &fluid_vector) const
    {
      AssertThrow(point_values.size() == points.size(),
                  ExcDimensionMismatch(point_values.size(), points.size()));
      std::vector<Tensor<1, dim>> node_values(nodes.position.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int k = weights.start[i]; k < weights.start[i + 1]; ++k)
          for (unsigned int c = 0; c < dim; ++c)
            node_values[nodes.original[weights.node[k]]][c]
              += weights.value[k] * point_values[i];
      add_node_values(node_values, fluid_vector);
    }



    template <int dim>
    void
    Transfer<dim>::set_periodic_box(const PeriodicBox<dim> &box)
    {
      periodic_box = box;
      mesh_changed = true;
    }



    template <int dim>
    const PeriodicBox<dim> &
    Transfer<dim>::get_periodic_box() const
    {
      return periodic_box;
    }



    template <int dim>
    unsigned int
    Transfer<dim>::n_points() const
    {
      return points.size();
    }



    template <int dim>
    const std::vector<Point<dim>> &
    Transfer<dim>::get_points() const
    {
      return points;
    }



    template <int dim>
    const Kernel<dim> &
    Transfer<dim>::get_kernel() const
    {
      return *kernel;
    }



    template <int dim>
    const TransferParameters &
    Transfer<dim>::get_parameters() const
    {
      return parameters;
    }



    template <int dim>
    double
    Transfer<dim>::get_dilation_factor() const
    {
      return parameters.dilation_factor;
    }



    template <int dim>
    std::vector<std::pair<Point<dim>, double>>
    Transfer<dim>::local_weights(const unsigned int point) const
    {
      AssertIndexRange(point, points.size());
      std::vector<std::pair<Point<dim>, double>> result;
      for (unsigned int k = weights.start[point]; k < weights.start[point + 1];
           ++k)
        result.emplace_back(nodes.position[weights.node[k]]
                              + (points[point] - located[point]),
                            weights.value[k]);
      return result;
    }



    template <int dim>
    std::vector<
      std::vector<std::pair<std::array<types::global_dof_index, dim>, double>>>
    Transfer<dim>::gather_dof_weights() const
    {
      // flat lists on this rank: (point, dim DoFs) and the weights (plain
      // vectors: what Utilities::MPI::all_gather packs without extra
      // serialization headers)
      std::vector<types::global_dof_index> keys;
      std::vector<double>                  values;
      keys.reserve(weights.node.size() * (dim + 1));
      values.reserve(weights.node.size());
      for (unsigned int p = 0; p < points.size(); ++p)
        for (unsigned int k = weights.start[p]; k < weights.start[p + 1]; ++k)
          {
            keys.push_back(p);
            for (unsigned int c = 0; c < dim; ++c)
              keys.push_back(nodes.dofs[weights.node[k]][c]);
            values.push_back(weights.value[k]);
          }
      const auto all_keys   = Utilities::MPI::all_gather(communicator, keys);
      const auto all_values = Utilities::MPI::all_gather(communicator, values);
      std::vector<std::vector<
        std::pair<std::array<types::global_dof_index, dim>, double>>>
        result(points.size());
      for (unsigned int r = 0; r < all_keys.size(); ++r)
        for (unsigned int e = 0; e < all_values[r].size(); ++e)
          {
            std::array<types::global_dof_index, dim> d;
            for (unsigned int c = 0; c < dim; ++c)
              d[c] = all_keys[r][e * (dim + 1) + 1 + c];
            result[all_keys[r][e * (dim + 1)]].emplace_back(d,
                                                            all_values[r][e]);
          }
      return result;
    }



    template <int dim>
    unsigned int
    Transfer<dim>::point_owner(const unsigned int point) const
    {
      AssertIndexRange(point, points.size());
      return owner[point];
    }



    template <int dim>
    std::size_t
    Transfer<dim>::n_local_weights() const
    {
      return weights.node.size();
    }



    template class Transfer<2>;
    template class Transfer<3>;
  } // namespace coupling
} // namespace ifem
