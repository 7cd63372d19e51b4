/**
 * @file
 * Rigid solids (`FSI/Rigid solids`, doc/fsi.md, "Rigid solids"): the
 * mass-weighted projection of nodal velocities onto rigid-body motion, the
 * exact rigid position update, and the rigidity constraint on the fluid
 * (RigidConstraint, a fluid::CouplingTerm).
 */
#ifndef ifem_fsi_rigid_motion_h
#define ifem_fsi_rigid_motion_h

#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace ifem
{
  namespace coupling
  {
    template <int dim>
    class Transfer;
  }

  namespace fsi
  {
    using namespace dealii;

    /**
     * A rigid-body velocity field v(x) = V + omega x (x - c): the centroid
     * c, its velocity V and the angular velocity omega (2d: the scalar
     * omega_z in omega[0]; 3d: the vector).
     */
    template <int dim>
    struct RigidVelocity
    {
      static constexpr int   n_rotations = dim == 2 ? 1 : 3;
      Point<dim>             centroid;
      Tensor<1, dim>         velocity;
      Tensor<1, n_rotations> omega;

      /** v(x). */
      Tensor<1, dim>
      at(const Point<dim> &x) const;
    };

    /**
     * The rigid field nearest to the nodal velocities @p v at the nodes
     * @p x in the norm sum_a w_a |v_a - v(x_a)|^2 with the nodal masses
     * @p w (positive): c = sum w_a x_a / sum w_a, V = sum w_a v_a / sum
     * w_a, and omega from the angular momentum about c, L = sum w_a r_a x
     * v_a = J omega with the inertia J = sum w_a (|r_a|^2 1 - r_a r_a)
     * (2d: the scalar sum w_a |r_a|^2). It keeps the momentum and the
     * angular momentum of @p v; v - v(x) is W-orthogonal to every rigid
     * field, so its nodal force w_a (v_a - v(x_a)) has no net force and
     * no torque.
     */
    template <int dim>
    RigidVelocity<dim>
    rigid_projection(const std::vector<Point<dim>>     &x,
                     const std::vector<Tensor<1, dim>> &v,
                     const std::vector<double>         &w);

    /**
     * The positions after a time @p dt of rigid motion with @p rv from
     * @p x: c + dt V + R(dt omega) (x - c), R the exact rotation (2d: by
     * the angle dt omega; 3d: Rodrigues' formula about omega / |omega| by
     * dt |omega|). Distances between the nodes are kept to round-off.
     */
    template <int dim>
    std::vector<Point<dim>>
    rigid_move(const std::vector<Point<dim>> &x,
               const RigidVelocity<dim>      &rv,
               const double                   dt);

    /**
     * The rigidity penalty per unit mass and time of a solid of volume
     * @p volume with @p n_nodes nodes: kappa = beta (rho_f / dt + mu /
     * l^2) at the node spacing l = (volume / n_nodes)^(1/dim), i.e. beta
     * (`FSI/Rigid penalty`) times the fluid's own inertia and viscosity
     * at that spacing.
     */
    double
    rigid_penalty_coefficient(const double       beta,
                              const double       density,
                              const double       viscosity,
                              const double       dt,
                              const double       volume,
                              const unsigned int n_nodes,
                              const unsigned int dim);

    /**
     * The rigidity constraint of the rigid solids of one time step: a
     * penalty on the non-rigid part of the fluid velocity interpolated at
     * their nodes, inside the fluid's Newton solve,
     *   F(u) = -S^T K (1 - P) I u,
     * with I the interpolation at the nodes x^n (S = I^T spreads), P the
     * rigid projection (rigid_projection(), linear in the nodal
     * velocities) and K = diag(k_a), k_a = kappa w_a. K (1 - P) = kappa
     * W (1 - P) is symmetric positive semi-definite with the rigid fields
     * as its null space: the force dissipates power, drives the fluid
     * under the solid towards a rigid motion, and has no net force and no
     * torque (with a kernel that reproduces linear fields), so it leaves
     * the solid's momentum to the other forces. F is linear in u; its
     * Jacobian -S^T K I + S^T K P I is a sparse part, one small block per
     * node on the DoFs of its kernel, plus the rigid modes' part of rank
     * dim + rotations per solid, kappa C G^-1 C^T with C = I^T W Phi and
     * G = Phi^T W Phi, handed to the fluid as a low-rank part
     * (fluid::CouplingBlock::low_rank_u), so that the Newton matrix keeps
     * the sparsity of the kernels instead of a dense block on all the
     * solid's DoFs.
     *
     * With `Brownian motion` the penalty dissipates without the random
     * stress balancing it, so add_solid() can give it its own
     * fluctuation (doc/brownian.md, "The rigid penalty's fluctuation"):
     * the force S (1 - P^T) eta with eta_a = sqrt(2 k_B T k_a / dt) xi_a,
     * xi_a independent standard normal vectors, whose covariance is 2
     * k_B T S K (1 - P) I / dt, the penalty's own dissipation; 1 - P^T
     * removes its net force and torque.
     */
    template <int dim>
    class RigidConstraint : public fluid::CouplingTerm<dim>
    {
    public:
      /** Removes all solids (before the next step's add_solid()). */
      void
      clear();

      /**
       * Adds a rigid solid: its transfer @p nodes located at the nodes
       * @p x (collective: the weights are gathered from all ranks), the
       * nodal masses @p w and the penalty @p kappa (per unit mass and
       * time); with @p kT > 0 also the penalty's fluctuation of that
       * temperature energy and the time step @p dt, drawn from a generator
       * seeded with @p seed (the same on every rank count).
       */
      void
      add_solid(const coupling::Transfer<dim>    &nodes,
                const std::vector<Point<dim>>    &x,
                const std::vector<double>        &w,
                const double                      kappa,
                const double                      kT   = 0.,
                const double                      dt   = 1.,
                const std::vector<std::uint32_t> &seed = {});

      /** Whether no solid was added. */
      bool
      empty() const;

      /** One group per node and component of every solid: the fluid DoFs
          of its kernel. */
      std::vector<std::vector<types::global_dof_index>>
      coupling_groups() const override;

      /** The blocks of all solids, on rank 0: per solid one with the force
          on all its DoFs and (@p jacobian) the low-rank part, then one per
          node and component with the sparse part. */
      void
      blocks(const TrilinosWrappers::MPI::Vector               &u,
             const bool                                         jacobian,
             const std::function<void(fluid::CouplingBlock &)> &add) override;

    private:
      struct Entry
      {
        /** Every fluid DoF the solid's nodes' kernels touch. */
        std::vector<types::global_dof_index> dofs;
        /** Per node: the (indices into dofs of the dim components,
            phi) pairs of its kernel. */
        std::vector<
          std::vector<std::pair<std::array<unsigned int, dim>, double>>>
          node_weights;
        /** k_a = kappa w_a. */
        std::vector<double> k;
        /** The rigid modes' part kappa C G^-1 C^T of d F / d u as U V^T:
            U = kappa C G^-1, V = C = I^T W Phi (dofs x modes). */
        FullMatrix<double> modes_u, modes_v;
        /** The penalty's fluctuation on dofs (empty: none). */
        Vector<double> fluctuation;

        /** The global DoFs of component @p d of node @p a's kernel, in
            the order of node_weights[a]. */
        std::vector<types::global_dof_index>
        node_dofs(const unsigned int a, const unsigned int d) const;
      };
      /** The solids' blocks (on rank 0 only). */
      std::vector<Entry> entries;
      unsigned int       n_solids = 0;
      bool               is_root  = true;
    };
  } // namespace fsi
} // namespace ifem

#endif
