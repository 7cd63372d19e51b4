/**
 * @file
 * The solid's elastic force at the end of the time step inside the fluid's
 * Newton solve (`FSI/Coupling scheme = implicit`): a
 * fluid::CouplingTerm whose force is F(u) = S^T (-f_int(d(u))) with
 * d(u) = d_base + c I u and whose Jacobian is -c S^T K(d) I, assembled as
 * one dense block W_e^T K_e W_e per solid element.
 */
#ifndef ifem_fsi_implicit_elasticity_h
#define ifem_fsi_implicit_elasticity_h

#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/types.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ifem
{
  namespace solid
  {
    template <int dim>
    class Solid;
  }
  namespace coupling
  {
    template <int dim>
    class Transfer;
  }

  namespace fsi
  {
    using namespace dealii;

    /**
     * The implicit elastic coupling term of one time step.
     *
     * For every solid added with add_solid(): its nodes' kernel weights
     * onto the fluid velocity DoFs at the lagged positions x^n (operator I,
     * interpolation; S = I^T spreads), a base displacement d_base and a
     * factor c (the BDF position rule d^{n+1} = d_base + c I u^{n+1}:
     * BDF1 d_base = d^n, c = dt; BDF2 d_base = (4 d^n - d^{n-1}) / 3,
     * c = 2 dt / 3). Components held by a Dirichlet boundary of the solid
     * keep d_base and get no force (the support takes it).
     *
     * Per solid element e (on the rank that owns the cell of the solid's
     * parallel::shared mesh), with W_e the weights of the element's free
     * DoFs onto the union of their fluid DoFs:
     *   force    = -W_e^T f_e(d_e(u)),  d_e(u) = d_base,e + c W_e u,
     *   jacobian = -c W_e^T K_e(d_e(u)) W_e,
     * f_e, K_e from solid::Solid::elastic_cell_terms(). The sum of the
     * blocks' forces is Transfer::spread() of -f_int(d(u)) (P_s only).
     *
     * An element inverted at the iterate (J <= 0 at a quadrature point)
     * leaves that point out; inverted() reports it (the driver's check of
     * the accepted positions stops the run).
     *
     * A solid added with a volume stiffness k > 0 (a penalty
     * k (V - V_0)^2 / (2 V_0) on the volume its `Solid/Enclosed volume
     * boundaries` enclose, physics::VolumeConstraint) gets one more block
     * on the first rank, over the fluid DoFs of the cavity's nodes N:
     *   force    = -k (V(d(u)) - V_0) / V_0 W_N^T g(d(u)),
     *   jacobian = U V^T, U = -c k / V_0 W_N^T g, V = W_N^T g
     * with g = dV/dx at the iterate (solid::Solid::enclosed_volume_
     * gradient()); the rank-one part is low-rank (no pattern entries), and
     * the Jacobian leaves out the term in (V - V_0) d^2V/dx^2, small while
     * the constraint holds.
     */
    template <int dim>
    class ImplicitElasticity : public fluid::CouplingTerm<dim>
    {
    public:
      /** Removes all solids (before the next step's add_solid()). */
      void
      clear();

      /**
       * Adds @p solid with its transfer @p nodes at the positions x^n (its
       * weights are gathered from all ranks: collective), the held
       * components @p fixed (per node), the base displacement @p base (a
       * complete DoF vector of the solid), the factor @p c and the
       * stiffness k of a volume penalty (0: none).
       */
      void
      add_solid(const solid::Solid<dim>                  &solid,
                const coupling::Transfer<dim>            &nodes,
                const std::vector<std::array<bool, dim>> &fixed,
                const Vector<double>                     &base,
                const double                              c,
                const double volume_stiffness = 0.);

      /** One group per locally owned solid element: its fluid DoFs. */
      std::vector<std::vector<types::global_dof_index>>
      coupling_groups() const override;

      void
      blocks(const TrilinosWrappers::MPI::Vector               &u,
             const bool                                         jacobian,
             const std::function<void(fluid::CouplingBlock &)> &add) override;

      /**
       * d(u) = d_base + c I u of solid @p i (a complete DoF vector), from
       * the nodal velocities @p v (node order of the solid, e.g. the
       * interpolated fluid velocity at x^n): the position rule of the
       * force, for the update after the solve.
       */
      Vector<double>
      displacement(const unsigned int                 i,
                   const std::vector<Tensor<1, dim>> &v) const;

      /** Whether the last blocks() met an inverted element, and where. */
      const std::string &
      inverted() const;

    private:
      struct CellData
      {
        /** The solid cell. */
        typename DoFHandler<dim>::active_cell_iterator it;
        /** The solid DoFs of the cell (get_dof_indices order). */
        std::vector<types::global_dof_index> solid_dofs;
        /** The fluid DoFs of the block. */
        std::vector<types::global_dof_index> fluid_dofs;
        /** W_e: rows = cell DoFs (zero for held ones), cols = fluid_dofs. */
        FullMatrix<double> W;
        /** Whether each cell DoF is free. */
        std::vector<bool> free;
      };
      /** The volume penalty's data of one solid (on the first rank). */
      struct VolumeData
      {
        double k = 0, V0 = 0;
        /** The fluid DoFs of the cavity's nodes (free components). */
        std::vector<types::global_dof_index> fluid_dofs;
        /** Per cavity node: node index, and (column per component,
            weight) of its free components (column invalid if held). */
        std::vector<std::pair<
          unsigned int,
          std::vector<std::pair<std::array<unsigned int, dim>, double>>>>
          nodes;
      };
      struct SolidEntry
      {
        const solid::Solid<dim> *solid = nullptr;
        Vector<double>           base;
        double                   c = 0;
        /** Per node: (fluid velocity DoFs, weight) over all ranks. */
        std::vector<std::vector<
          std::pair<std::array<types::global_dof_index, dim>, double>>>
                                           weights;
        std::vector<std::array<bool, dim>> fixed;
        std::vector<CellData>              cells;
        /** Scratch: the displacement at the iterate. */
        Vector<double> d;
        /** Present if the solid has a volume stiffness. */
        std::unique_ptr<VolumeData> volume;
      };

      /** Sets up the volume block's data of @p e. */
      void
      setup_volume(SolidEntry &e, const double k) const;

      /** The volume block of @p s at the iterate @p u. */
      void
                              volume_block(const SolidEntry                                  &s,
                                           const TrilinosWrappers::MPI::Vector               &u,
                                           const bool                                         jacobian,
                                           const std::function<void(fluid::CouplingBlock &)> &add);
      std::vector<SolidEntry> solids;
      std::string             inverted_message;
    };
  } // namespace fsi
} // namespace ifem

#endif
