// Monitors of rods between electrodes (rod_monitors.h).
#include <ifem/base/exceptions.h>
#include <ifem/physics/rod_monitors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>
#include <limits>

namespace ifem
{
  namespace physics
  {
    namespace
    {
      /** The unit eigenvector of the largest eigenvalue of @p A. */
      template <int dim>
      Tensor<1, dim>
      largest_eigenvector(const SymmetricTensor<2, dim> &A)
      {
        const auto pairs = eigenvectors(A);
        return pairs[0].second / pairs[0].second.norm();
      }

      /** Distance of @p p from the segment [a, b]. */
      template <int dim>
      double
      segment_distance(const Point<dim> &p,
                       const Point<dim> &a,
                       const Point<dim> &b)
      {
        const Tensor<1, dim> ab = b - a;
        const double         L2 = ab * ab;
        const double t = L2 > 0 ? std::clamp(((p - a) * ab) / L2, 0., 1.) : 0.;
        return p.distance(a + t * ab);
      }

      /**
       * Distance of @p p from the triangle (a, b, c): the closest point by
       * the Voronoi regions of its vertices, edges and face (Ericson,
       * Real-Time Collision Detection, 2005, Sec. 5.1.5).
       */
      double
      triangle_distance(const Point<3> &p,
                        const Point<3> &a,
                        const Point<3> &b,
                        const Point<3> &c)
      {
        const Tensor<1, 3> ab = b - a, ac = c - a, ap = p - a;
        const double       d1 = ab * ap, d2 = ac * ap;
        if (d1 <= 0 && d2 <= 0)
          return p.distance(a);
        const Tensor<1, 3> bp = p - b;
        const double       d3 = ab * bp, d4 = ac * bp;
        if (d3 >= 0 && d4 <= d3)
          return p.distance(b);
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0)
          return p.distance(a + d1 / (d1 - d3) * ab);
        const Tensor<1, 3> cp = p - c;
        const double       d5 = ab * cp, d6 = ac * cp;
        if (d6 >= 0 && d5 <= d6)
          return p.distance(c);
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0)
          return p.distance(a + d2 / (d2 - d6) * ac);
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
          return p.distance(b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
        const double denom = 1. / (va + vb + vc);
        return p.distance(a + ab * (vb * denom) + ac * (vc * denom));
      }

      double
      face_distance(const Point<2> &p, const std::vector<Point<2>> &v)
      {
        return segment_distance(p, v[0], v[1]);
      }

      double
      face_distance(const Point<3> &p, const std::vector<Point<3>> &v)
      {
        return std::min(triangle_distance(p, v[0], v[1], v[3]),
                        triangle_distance(p, v[0], v[3], v[2]));
      }
    } // namespace

    template <int dim>
    Tensor<1, dim>
    principal_axis(const std::vector<Point<dim>> &nodes)
    {
      Point<dim> c;
      for (const auto &x : nodes)
        c += x / static_cast<double>(nodes.size());
      SymmetricTensor<2, dim> M;
      for (const auto &x : nodes)
        M += symmetrize(outer_product(x - c, x - c));
      if (nodes.size() < 2 || !(trace(M) > 0))
        throw InputError("principal_axis: fewer than two distinct nodes");
      return largest_eigenvector(M);
    }

    template <int dim>
    Tensor<1, dim>
    field_direction(const Tensor<1, dim> &E_re, const Tensor<1, dim> &E_im)
    {
      const SymmetricTensor<2, dim> M
        = symmetrize(outer_product(E_re, E_re) + outer_product(E_im, E_im));
      if (!(trace(M) > 0))
        return Tensor<1, dim>();
      return largest_eigenvector(M);
    }

    template <int dim>
    double
    order_parameter(const std::vector<Tensor<1, dim>> &axes,
                    const std::vector<Tensor<1, dim>> &directions)
    {
      if (axes.size() != directions.size())
        throw InputError("order_parameter: " + std::to_string(axes.size())
                         + " axes and " + std::to_string(directions.size())
                         + " field directions");
      double       sum = 0;
      unsigned int n   = 0;
      for (unsigned int i = 0; i < axes.size(); ++i)
        if (directions[i].norm() > 0)
          {
            const double c = axes[i] * directions[i];
            sum += (3 * c * c - 1) / 2;
            ++n;
          }
      return n > 0 ? sum / n : 0.;
    }

    template <int dim>
    ElectrodeSurfaces<dim>::ElectrodeSurfaces(
      const Triangulation<dim>                           &triangulation,
      const std::vector<std::vector<types::boundary_id>> &electrodes)
        : faces(electrodes.size())
    {
      const unsigned int n_vertices = GeometryInfo<dim>::vertices_per_face;
      const MPI_Comm     comm       = triangulation.get_communicator();
      for (unsigned int e = 0; e < electrodes.size(); ++e)
        {
          // flat coordinates of the locally owned faces, gathered
          std::vector<double> local;
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned())
              for (const auto &face : cell->face_iterators())
                if (face->at_boundary()
                    && std::find(electrodes[e].begin(),
                                 electrodes[e].end(),
                                 face->boundary_id())
                         != electrodes[e].end())
                  for (unsigned int v = 0; v < n_vertices; ++v)
                    for (unsigned int d = 0; d < dim; ++d)
                      local.push_back(face->vertex(v)[d]);
          for (const auto &part : Utilities::MPI::all_gather(comm, local))
            for (unsigned int i = 0; i < part.size(); i += n_vertices * dim)
              {
                std::vector<Point<dim>> v(n_vertices);
                for (unsigned int k = 0; k < n_vertices; ++k)
                  for (unsigned int d = 0; d < dim; ++d)
                    v[k][d] = part[i + k * dim + d];
                faces[e].push_back(v);
              }
          if (faces[e].empty())
            throw InputError("ElectrodeSurfaces: electrode " + std::to_string(e)
                             + " has no boundary face on the mesh");
        }
    }

    template <int dim>
    unsigned int
    ElectrodeSurfaces<dim>::n_electrodes() const
    {
      return faces.size();
    }

    template <int dim>
    double
    ElectrodeSurfaces<dim>::distance(const unsigned int e,
                                     const Point<dim>  &x) const
    {
      double d = std::numeric_limits<double>::max();
      for (const auto &f : faces[e])
        d = std::min(d, face_distance(x, f));
      return d;
    }

    template <int dim>
    RodContacts
    rod_contacts(const std::vector<std::vector<Point<dim>>> &rods,
                 const ElectrodeSurfaces<dim>               &electrodes,
                 const double                                distance)
    {
      RodContacts result;
      result.n_rods = rods.size();
      for (const auto &rod : rods)
        {
          unsigned int n_touched = 0;
          for (unsigned int e = 0; e < electrodes.n_electrodes(); ++e)
            if (std::any_of(rod.begin(), rod.end(), [&](const Point<dim> &x) {
                  return electrodes.distance(e, x) <= distance;
                }))
              ++n_touched;
          result.n_deposited += (n_touched == 1);
          result.n_bridging += (n_touched >= 2);
        }
      if (result.n_rods > 0)
        {
          result.bridging_fraction
            = static_cast<double>(result.n_bridging) / result.n_rods;
          result.deposited_fraction
            = static_cast<double>(result.n_deposited) / result.n_rods;
        }
      return result;
    }

#define IFEM_INSTANTIATE(dim)                                                   \
  template Tensor<1, dim> principal_axis(const std::vector<Point<dim>> &);      \
  template Tensor<1, dim> field_direction(const Tensor<1, dim> &,               \
                                          const Tensor<1, dim> &);              \
  template double         order_parameter(const std::vector<Tensor<1, dim>> &,  \
                                          const std::vector<Tensor<1, dim>> &); \
  template class ElectrodeSurfaces<dim>;                                        \
  template RodContacts rod_contacts(                                            \
    const std::vector<std::vector<Point<dim>>> &,                               \
    const ElectrodeSurfaces<dim> &,                                             \
    const double);
    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace physics
} // namespace ifem
