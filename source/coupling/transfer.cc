#include <ifem/base/exceptions.h>
#include <ifem/coupling/transfer.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include <boost/geometry/index/rtree.hpp>

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      namespace bgi = boost::geometry::index;

      template <int dim>
      std::string
      describe_point(const unsigned int index, const Point<dim> &p)
      {
        std::ostringstream s;
        s.precision(10);
        s << "point " << index << " at (";
        for (unsigned int d = 0; d < dim; ++d)
          s << (d > 0 ? ", " : "") << p[d];
        s << ")";
        return s.str();
      }

      // Solves M c = e_1 for the (dim+1)x(dim+1) symmetric moment matrix M.
      // M is scaled to a unit diagonal first: that is a change of the linear
      // basis p(y) -> D p(y), which leaves the shape functions unchanged but
      // makes the pivots comparable whatever the cell size. Returns false
      // if M is singular (a pivot below the tolerance).
      template <int n>
      bool
      solve_moment_system(const double *M_in, std::array<double, n> &c)
      {
        std::array<double, n> s;
        for (unsigned int i = 0; i < n; ++i)
          {
            const double d = M_in[i * n + i];
            if (!(d > 0.) || !std::isfinite(d))
              return false;
            s[i] = 1. / std::sqrt(d);
          }
        double M[n][n], L[n][n];
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            {
              M[i][j] = s[i] * M_in[i * n + j] * s[j];
              L[i][j] = 0.;
            }
        // Cholesky M = L L^T. The scaled M has ones on the diagonal, so a
        // pivot below 1e-10 means a condition number beyond ~1e10: the
        // nodes in the support are (nearly) on a hyperplane.
        for (unsigned int j = 0; j < n; ++j)
          {
            double d = M[j][j];
            for (unsigned int k = 0; k < j; ++k)
              d -= L[j][k] * L[j][k];
            if (!(d > 1e-10))
              return false;
            L[j][j] = std::sqrt(d);
            for (unsigned int i = j + 1; i < n; ++i)
              {
                double v = M[i][j];
                for (unsigned int k = 0; k < j; ++k)
                  v -= L[i][k] * L[j][k];
                L[i][j] = v / L[j][j];
              }
          }
        // Solve for the scaled right-hand side D e_1, then one step of
        // iterative refinement, so that M c = e_1 holds to round-off: the
        // reproduction sum phi = 1, sum phi x = x is exactly this residual.
        auto solve = [&](const std::array<double, n> &b) {
          std::array<double, n> y, x;
          for (unsigned int i = 0; i < n; ++i)
            {
              double v = b[i];
              for (unsigned int k = 0; k < i; ++k)
                v -= L[i][k] * y[k];
              y[i] = v / L[i][i];
            }
          for (int i = n - 1; i >= 0; --i)
            {
              double v = y[i];
              for (unsigned int k = i + 1; k < n; ++k)
                v -= L[k][i] * x[k];
              x[i] = v / L[i][i];
            }
          return x;
        };
        std::array<double, n> b{};
        b[0]                    = s[0];
        std::array<double, n> x = solve(b);
        std::array<double, n> r;
        for (unsigned int i = 0; i < n; ++i)
          {
            r[i] = b[i];
            for (unsigned int j = 0; j < n; ++j)
              r[i] -= M[i][j] * x[j];
          }
        const std::array<double, n> dx = solve(r);
        for (unsigned int i = 0; i < n; ++i)
          c[i] = s[i] * (x[i] + dx[i]);
        return true;
      }
    } // namespace



    Kernel
    kernel_from_name(const std::string &name)
    {
      if (name == "rkpm")
        return Kernel::rkpm;
      if (name == "fe")
        return Kernel::fe;
      if (name == "peskin4")
        return Kernel::peskin4;
      throw InputError("Coupling/Kernel: unknown kernel '" + name
                       + "' (known: rkpm, fe, peskin4)");
    }



    std::string
    kernel_name(const Kernel kernel)
    {
      switch (kernel)
        {
          case Kernel::rkpm:
            return "rkpm";
          case Kernel::fe:
            return "fe";
          case Kernel::peskin4:
            return "peskin4";
        }
      return "";
    }



    double
    cubic_bspline(const double z)
    {
      const double r = std::abs(z);
      if (r < 1.)
        return 2. / 3. - r * r + 0.5 * r * r * r;
      if (r < 2.)
        return (2. - r) * (2. - r) * (2. - r) / 6.;
      return 0.;
    }



    double
    peskin4(const double x)
    {
      const double r = std::abs(x);
      if (r < 1.)
        return (3. - 2. * r + std::sqrt(1. + 4. * r - 4. * r * r)) / 8.;
      if (r < 2.)
        return (5. - 2. * r
                - std::sqrt(std::max(0., -7. + 12. * r - 4. * r * r)))
               / 8.;
      return 0.;
    }



    template <int dim>
    Transfer<dim>::Transfer(const Kernel kernel, const double dilation_factor)
        : kernel(kernel)
        , dilation_factor(dilation_factor)
        , communicator(MPI_COMM_SELF)
    {
      if (!(dilation_factor > 0.))
        throw InputError("Coupling/Dilation factor: must be positive, got "
                         + std::to_string(dilation_factor));
    }



    template <int dim>
    Transfer<dim>::Transfer(const std::string &kernel,
                            const double       dilation_factor)
        : Transfer(kernel_from_name(kernel), dilation_factor)
    {}



    template <int dim>
    Transfer<dim>::Transfer(ParameterHandler &prm)
        : Transfer()
    {
      parse_parameters(prm);
    }



    template <int dim>
    Transfer<dim>::~Transfer()
    {
      tria_listener.disconnect();
    }



    template <int dim>
    void
    Transfer<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Coupling");
      prm.declare_entry(
        "Kernel",
        "rkpm",
        Patterns::Selection("rkpm|fe|peskin4"),
        "The discrete delta function: rkpm (reproducing kernel, cubic "
        "B-spline window, linear correction), fe (the shape functions of the "
        "fluid cell that holds the point), peskin4 (Peskin's 4-point kernel "
        "on the local cell size).");
      prm.declare_entry(
        "Dilation factor",
        "1.2",
        Patterns::Double(0.),
        "rkpm: the dilation a = c h of the window of each fluid node, per "
        "direction, h the largest extent of the cells around the node; the "
        "support is |y_d| < 2 a_d. Below about 0.5 the moment matrix of a "
        "point can become singular.");
      prm.leave_subsection();
    }



    template <int dim>
    void
    Transfer<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Coupling");
      const std::string k = prm.get("Kernel");
      const double      c = prm.get_double("Dilation factor");
      prm.leave_subsection();
      kernel = kernel_from_name(k);
      if (!(c > 0.))
        throw InputError("Coupling/Dilation factor: must be positive, got "
                         + std::to_string(c));
      dilation_factor = c;
      mesh_changed    = true;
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

      // Check the element: dim Q1 components from first_component on.
      const FiniteElement<dim> &fe = dof_handler->get_fe();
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
      // Which system shape function sits at which vertex, for each velocity
      // component: matched by the unit support points, so it does not
      // matter how the FESystem is nested or ordered.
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

      tria_listener.disconnect();
      tria_listener
        = tria.signals.any_change.connect([this]() { mesh_changed = true; });
      mesh_changed = false;
      cache        = std::make_unique<GridTools::Cache<dim>>(tria);

      // The nodes of all owned and ghost cells. The cells around an owned
      // node are all owned or ghost cells (p4est's ghost layer holds every
      // cell that shares a vertex with an owned one), so the lumped volume
      // and the cell size of an owned node are complete without any
      // communication.
      node_position.clear();
      node_dofs.clear();
      node_volume.clear();
      node_h.clear();
      node_owned.clear();
      node_of_dof.clear();
      const IndexSet &owned_dofs = dof_handler->locally_owned_dofs();

      const QGauss<dim> quadrature(2);
      FEValues<dim>     fe_values(StaticMappingQ1<dim>::mapping,
                              fe,
                              quadrature,
                              update_values | update_JxW_values);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler->active_cell_iterators())
        if (!cell->is_artificial())
          {
            cell->get_dof_indices(dofs);
            fe_values.reinit(cell);
            const BoundingBox<dim> box = cell->bounding_box();
            for (unsigned int v = 0; v < GeometryInfo<dim>::vertices_per_cell;
                 ++v)
              {
                const types::global_dof_index d0 = dofs[vertex_to_system[v][0]];
                auto                          it = node_of_dof.find(d0);
                if (it == node_of_dof.end())
                  {
                    it = node_of_dof.emplace(d0, node_position.size()).first;
                    node_position.push_back(cell->vertex(v));
                    std::array<types::global_dof_index, dim> nd;
                    for (unsigned int c = 0; c < dim; ++c)
                      nd[c] = dofs[vertex_to_system[v][c]];
                    node_dofs.push_back(nd);
                    node_volume.push_back(0.);
                    node_h.push_back(Tensor<1, dim>());
                    node_owned.push_back(owned_dofs.is_element(d0));
                  }
                const unsigned int n = it->second;
                if (!node_owned[n])
                  continue;
                // Lumped share: the integral of the node's shape function
                // over the cell (the row sum of the cell mass matrix).
                double share = 0.;
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  share += fe_values.shape_value(vertex_to_system[v][0], q)
                           * fe_values.JxW(q);
                node_volume[n] += share;
                for (unsigned int d = 0; d < dim; ++d)
                  node_h[n][d] = std::max(node_h[n][d], box.side_length(d));
              }
          }

      // The extent of the whole mesh sets the tolerance of the search.
      {
        double extent = 0.;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            extent = std::max(extent, cell->diameter());
        search_tolerance = 1e-10 * Utilities::MPI::max(extent, communicator)
                           * std::pow(2., tria.n_global_levels());
      }

      // The supports of the owned nodes, for the search of the nodes that
      // see a point.
      support_tree = decltype(support_tree)();
      if (kernel != Kernel::fe)
        {
          const double radius
            = (kernel == Kernel::rkpm ? 2. * dilation_factor : 2.);
          std::vector<std::pair<BoundingBox<dim>, unsigned int>> boxes;
          for (unsigned int n = 0; n < node_position.size(); ++n)
            if (node_owned[n])
              {
                Point<dim> lo = node_position[n], hi = node_position[n];
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    lo[d] -= radius * node_h[n][d];
                    hi[d] += radius * node_h[n][d];
                  }
                boxes.emplace_back(BoundingBox<dim>(std::make_pair(lo, hi)), n);
              }
          support_tree = pack_rtree(boxes);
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
          const Point<dim> &p     = points[i];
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
            throw InputError("Coupling: " + describe_point(i, points[i])
                             + " lies outside the fluid domain (no fluid cell "
                               "holds it)");
          if (owner[i] != this_rank)
            point_cell[i] = dof_handler->end();
        }
    }



    template <int dim>
    void
    Transfer<dim>::compute_weights()
    {
      const unsigned int n_points = points.size();
      const unsigned int n_ranks
        = Utilities::MPI::n_mpi_processes(communicator);
      const FiniteElement<dim> &fe = dof_handler->get_fe();
      // vertex v of the cell carries shape function v of FE_Q(1)
      const FiniteElement<dim> &q1      = fe.get_sub_fe(first_component, 1);
      constexpr unsigned int n_vertices = GeometryInfo<dim>::vertices_per_cell;

      // Q1 values and gradients in the cell that holds each owned point,
      // with the Jacobian of the Q1 map of the cell (MappingQ1).
      gradient_start.assign(1, 0);
      gradient_node.clear();
      gradient_value.clear();
      std::vector<unsigned int>            cell_nodes(n_vertices);
      std::vector<double>                  cell_values(n_vertices);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());

      std::vector<unsigned int> fe_start(1, 0), fe_node;
      std::vector<double>       fe_value;
      for (unsigned int i = 0; i < n_points; ++i)
        {
          if (owner[i] == this_rank)
            {
              const auto &cell = point_cell[i];
              cell->get_dof_indices(dofs);
              // The inverse map of a non-affine cell is only iterated to a
              // tolerance; polish it by Newton steps on the Q1 map so that
              // sum_J N_J(xi) x_J = x holds to round-off (the reproduction
              // property of fe); affine cells need no step.
              Point<dim>    &xi = point_unit[i];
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
                  const Tensor<1, dim> residual = points[i] - x;
                  if (residual.norm()
                      <= 1e-15 * (points[i].norm() + cell->diameter()))
                    break;
                  xi += invert(jacobian) * residual;
                  jacobian = Tensor<2, dim>();
                  for (unsigned int v = 0; v < n_vertices; ++v)
                    jacobian
                      += outer_product(cell->vertex(v), q1.shape_grad(v, xi));
                }
              const Tensor<2, dim> inverse_transpose
                = transpose(invert(jacobian));
              for (unsigned int v = 0; v < n_vertices; ++v)
                {
                  const auto it
                    = node_of_dof.find(dofs[vertex_to_system[v][0]]);
                  Assert(it != node_of_dof.end(), ExcInternalError());
                  gradient_node.push_back(it->second);
                  gradient_value.push_back(inverse_transpose
                                           * q1.shape_grad(v, xi));
                  fe_node.push_back(it->second);
                  fe_value.push_back(q1.shape_value(v, xi));
                }
            }
          gradient_start.push_back(gradient_node.size());
          fe_start.push_back(fe_node.size());
        }

      if (kernel == Kernel::fe)
        {
          weight_start.swap(fe_start);
          weight_node.swap(fe_node);
          weight_value.swap(fe_value);
        }
      else
        {
          // The owned nodes whose support holds each point, with the window
          // times the nodal volume.
          weight_start.assign(1, 0);
          weight_node.clear();
          weight_value.clear();
          constexpr unsigned int n = dim + 1;
          std::vector<double> moments(kernel == Kernel::rkpm ? n_points * n * n
                                                             : 0,
                                      0.);
          std::vector<std::pair<BoundingBox<dim>, unsigned int>> hits;
          for (unsigned int i = 0; i < n_points; ++i)
            {
              const Point<dim> &x = points[i];
              hits.clear();
              support_tree.query(bgi::intersects(x), std::back_inserter(hits));
              for (const auto &h : hits)
                {
                  const unsigned int   J      = h.second;
                  const Tensor<1, dim> y      = node_position[J] - x;
                  double               window = node_volume[J];
                  for (unsigned int d = 0; d < dim; ++d)
                    {
                      const double a
                        = (kernel == Kernel::rkpm ? dilation_factor : 1.)
                          * node_h[J][d];
                      window
                        *= (kernel == Kernel::rkpm ? cubic_bspline(y[d] / a)
                                                   : peskin4(y[d] / a))
                           / a;
                    }
                  if (window == 0.)
                    continue;
                  weight_node.push_back(J);
                  weight_value.push_back(window);
                  if (kernel == Kernel::rkpm)
                    {
                      double *M = &moments[i * n * n];
                      double  p[n];
                      p[0] = 1.;
                      for (unsigned int d = 0; d < dim; ++d)
                        p[d + 1] = y[d];
                      for (unsigned int a = 0; a < n; ++a)
                        for (unsigned int b = 0; b < n; ++b)
                          M[a * n + b] += p[a] * p[b] * window;
                    }
                }
              weight_start.push_back(weight_node.size());
            }

          if (kernel == Kernel::rkpm)
            {
              // The moment matrix sums over all nodes, on every rank: the
              // weights are then the same whatever the partition.
              if (n_ranks > 1)
                MPI_Allreduce(MPI_IN_PLACE,
                              moments.data(),
                              moments.size(),
                              MPI_DOUBLE,
                              MPI_SUM,
                              communicator);
              unsigned int first_singular = n_points;
              for (unsigned int i = 0; i < n_points; ++i)
                {
                  std::array<double, n> c;
                  if (!solve_moment_system<n>(&moments[i * n * n], c))
                    {
                      first_singular = std::min(first_singular, i);
                      continue;
                    }
                  for (unsigned int k = weight_start[i];
                       k < weight_start[i + 1];
                       ++k)
                    {
                      const Tensor<1, dim> y
                        = node_position[weight_node[k]] - points[i];
                      double cp = c[0];
                      for (unsigned int d = 0; d < dim; ++d)
                        cp += c[d + 1] * y[d];
                      weight_value[k] *= cp;
                    }
                }
              first_singular
                = Utilities::MPI::min(first_singular, communicator);
              if (first_singular < n_points)
                {
                  std::ostringstream s;
                  s << "Coupling: the moment matrix of "
                    << describe_point(first_singular, points[first_singular])
                    << " is singular: too few fluid nodes in the support of "
                       "its window; raise 'Coupling/Dilation factor' (now "
                    << dilation_factor << ")";
                  throw InputError(s.str());
                }
            }
        }

      // The nodes that the rows refer to, for gathering fluid values once.
      std::vector<bool> used(node_position.size(), false);
      for (const unsigned int J : weight_node)
        used[J] = true;
      for (const unsigned int J : gradient_node)
        used[J] = true;
      used_nodes.clear();
      for (unsigned int J = 0; J < used.size(); ++J)
        if (used[J])
          used_nodes.push_back(J);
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
      node_values.resize(node_position.size());
      for (const unsigned int J : used_nodes)
        for (unsigned int c = 0; c < dim; ++c)
          node_values[J][c] = fluid_vector(node_dofs[J][c]);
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
        for (unsigned int k = weight_start[i]; k < weight_start[i + 1]; ++k)
          for (unsigned int c = 0; c < dim; ++c)
            sums[i * dim + c]
              += weight_value[k] * node_values[weight_node[k]][c];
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
        for (unsigned int k = gradient_start[i]; k < gradient_start[i + 1]; ++k)
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              sums[(i * dim + a) * dim + b]
                += node_values[gradient_node[k]][a] * gradient_value[k][b];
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
      indices.reserve(used_nodes.size() * dim);
      for (const unsigned int J : used_nodes)
        for (unsigned int c = 0; c < dim; ++c)
          indices.push_back(node_dofs[J][c]);
      local.reinit(indices.size());
      unsigned int k = 0;
      for (const unsigned int J : used_nodes)
        for (unsigned int c = 0; c < dim; ++c, ++k)
          local[k] = node_values[J][c];
      // Hanging nodes pass their force to their masters; Dirichlet DoFs
      // drop it (the wall takes it).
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
      std::vector<Tensor<1, dim>> node_values(node_position.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int k = weight_start[i]; k < weight_start[i + 1]; ++k)
          node_values[weight_node[k]] += weight_value[k] * point_forces[i];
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
      std::vector<Tensor<1, dim>> node_values(node_position.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int k = weight_start[i]; k < weight_start[i + 1]; ++k)
          for (unsigned int c = 0; c < dim; ++c)
            node_values[weight_node[k]][c] += weight_value[k] * point_values[i];
      add_node_values(node_values, fluid_vector);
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
    Kernel
    Transfer<dim>::get_kernel() const
    {
      return kernel;
    }



    template <int dim>
    double
    Transfer<dim>::get_dilation_factor() const
    {
      return dilation_factor;
    }



    template <int dim>
    std::vector<std::pair<Point<dim>, double>>
    Transfer<dim>::local_weights(const unsigned int point) const
    {
      AssertIndexRange(point, points.size());
      std::vector<std::pair<Point<dim>, double>> result;
      for (unsigned int k = weight_start[point]; k < weight_start[point + 1];
           ++k)
        result.emplace_back(node_position[weight_node[k]], weight_value[k]);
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
      keys.reserve(weight_node.size() * (dim + 1));
      values.reserve(weight_node.size());
      for (unsigned int p = 0; p < points.size(); ++p)
        for (unsigned int k = weight_start[p]; k < weight_start[p + 1]; ++k)
          {
            keys.push_back(p);
            for (unsigned int c = 0; c < dim; ++c)
              keys.push_back(node_dofs[weight_node[k]][c]);
            values.push_back(weight_value[k]);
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
      return weight_node.size();
    }



    template class Transfer<2>;
    template class Transfer<3>;
  } // namespace coupling
} // namespace ifem
