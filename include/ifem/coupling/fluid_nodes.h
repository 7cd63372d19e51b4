/**
 * @file
 * The fluid side of the coupling: the Q1 velocity nodes a rank knows, with
 * their nodal volumes, cell sizes and support boxes, and compressed rows of
 * node weights per point.
 */
#ifndef ifem_coupling_fluid_nodes_h
#define ifem_coupling_fluid_nodes_h

#include <ifem/base/periodic_box.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/numerics/rtree.h>

#include <array>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ifem
{
  namespace coupling
  {
    using namespace dealii;

    /**
     * Compressed rows: row I holds the pairs (node[k], value[k]) for
     * start[I] <= k < start[I + 1]. One row per point; the nodes are indices
     * into FluidNodes.
     */
    template <typename Number>
    struct WeightRows
    {
      std::vector<unsigned int> start = {0};
      std::vector<unsigned int> node;
      std::vector<Number>       value;

      /** No rows. */
      void
      clear()
      {
        start.assign(1, 0);
        node.clear();
        value.clear();
      }

      /** Appends (@p j, @p v) to the row being built. */
      void
      add(const unsigned int j, const Number &v)
      {
        node.push_back(j);
        value.push_back(v);
      }

      /** Closes the row being built. */
      void
      end_row()
      {
        start.push_back(node.size());
      }

      unsigned int
      n_rows() const
      {
        return start.size() - 1;
      }
    };

    /**
     * The Q1 velocity nodes x_J of the locally owned and ghost cells of a
     * fluid DoFHandler (vertices, hanging ones included), with what the
     * kernels need of them. The cells around an owned node are all owned or
     * ghost cells (p4est's ghost layer holds every cell that shares a vertex
     * with an owned one), so the volume and the cell size of an owned node
     * are complete without communication.
     */
    template <int dim>
    struct FluidNodes
    {
      /**
       * Collects the nodes of @p dof_handler, whose element must carry dim
       * FE_Q(1) components from @p first_velocity_component on (InputError
       * naming `Coupling` otherwise). With @p support_radius > 0, also the
       * support boxes |x_d - x_Jd| <= support_radius h_Jd of the owned
       * nodes; with a periodic direction in @p periodic_box, also those of
       * the periodic images of the owned nodes whose support reaches into
       * the box (appended after the mesh's nodes, see `original`).
       */
      void
      reinit(const DoFHandler<dim>  &dof_handler,
             const unsigned int      first_velocity_component,
             const double            support_radius,
             const PeriodicBox<dim> &periodic_box = PeriodicBox<dim>());

      unsigned int
      size() const
      {
        return position.size();
      }

      std::vector<Point<dim>> position;
      /** The dim velocity DoFs of each node. */
      std::vector<std::array<types::global_dof_index, dim>> dofs;
      /**
       * dV_J: the lumped share of the cells around the node, the sum of the
       * integrals of its shape function over them (owned nodes only).
       */
      std::vector<double> volume;
      /**
       * h_J per direction: the largest extent of the bounding boxes of the
       * cells around the node (owned nodes only).
       */
      std::vector<Tensor<1, dim>> h;
      std::vector<bool>           owned;
      /**
       * The mesh node each node stands for: itself for the first
       * n_mesh_nodes, the node it translates for a periodic image (which
       * has the same DoFs, volume and size at position + a whole period).
       */
      std::vector<unsigned int> original;
      unsigned int              n_mesh_nodes = 0;
      /** The node of each velocity DoF of the first velocity component. */
      std::unordered_map<types::global_dof_index, unsigned int> node_of_dof;
      /**
       * For each cell vertex and velocity component, the index of the
       * system shape function that sits there.
       */
      std::vector<std::array<unsigned int, dim>> vertex_to_system;
      /** The support boxes of the owned nodes (empty without a radius). */
      RTree<std::pair<BoundingBox<dim>, unsigned int>> support_tree;

    private:
      void
      map_vertices(const FiniteElement<dim> &fe,
                   const unsigned int        first_velocity_component);

      void
      collect(const DoFHandler<dim> &dof_handler);

      void
      add_periodic_images(const PeriodicBox<dim> &box,
                          const double            support_radius);

      void
      build_support_tree(const double support_radius);
    };
  } // namespace coupling
} // namespace ifem

#endif
