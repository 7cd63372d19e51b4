/**
 * @file
 * The quadrature of a solid's boundary at its current configuration
 * (solid::Solid::surface_quadrature()): what surface force terms integrate
 * over.
 */
#ifndef ifem_solid_surface_quadrature_h
#define ifem_solid_surface_quadrature_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <vector>

namespace ifem
{
  namespace solid
  {
    using namespace dealii;

    /**
     * The Gauss points of every boundary face of a solid. Point p lies on
     * face point_face[p]; its current position is x_p = sum_a N_a(xi_p) x_a
     * over the nodes a = face_nodes[point_face[p]][k] with the values
     * N_a(xi_p) = shape_values[p][k], so a point force g_p becomes the
     * nodal forces N_a(xi_p) g_p consistently with the solid's FE (and the
     * derivative of x_p by x_a is N_a(xi_p) I).
     */
    template <int dim>
    struct SurfaceQuadrature
    {
      /** x_p at the current displacement. */
      std::vector<Point<dim>> points;
      /** The unit outward normal at x_p in the current configuration. */
      std::vector<Tensor<1, dim>> normals;
      /** The reference area weights JxW_0 (dA_0 of the point). */
      std::vector<double> weights;
      /** The boundary face (index into face_nodes) of each point. */
      std::vector<unsigned int> point_face;
      /**
       * Per boundary face, the solid nodes (node order of
       * Solid::reference_positions()) whose shape functions do not vanish
       * on it.
       */
      std::vector<std::vector<unsigned int>> face_nodes;
      /** The boundary id of each face. */
      std::vector<types::boundary_id> face_boundary_ids;
      /** Per point, N_a(xi_p) for the nodes face_nodes[point_face[p]]. */
      std::vector<std::vector<double>> shape_values;

      /** The number of points. */
      unsigned int
      size() const
      {
        return points.size();
      }
    };
  } // namespace solid
} // namespace ifem

#endif
