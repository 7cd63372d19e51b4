// Rigid-body projection, the exact rigid position update and the rigidity
// constraint term (include/ifem/fsi/rigid_motion.h).
#include <ifem/coupling/transfer.h>
#include <ifem/fsi/rigid_motion.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <map>
#include <random>

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      /** omega x r (2d: omega_z e_z x r). */
      template <int dim>
      Tensor<1, dim>
      rotation_velocity(const Tensor<1, RigidVelocity<dim>::n_rotations> &omega,
                        const Tensor<1, dim>                             &r)
      {
        Tensor<1, dim> v;
        if constexpr (dim == 2)
          {
            v[0] = -omega[0] * r[1];
            v[1] = omega[0] * r[0];
          }
        else
          v = cross_product_3d(omega, r);
        return v;
      }

      /**
       * The rigid modes at the node offsets r_a from the centroid: the dim
       * translations e_d, then the rotations (2d: e_z x r; 3d: e_k x r),
       * as phi[mode](a, d).
       */
      template <int dim>
      double
      mode_value(const unsigned int    mode,
                 const Tensor<1, dim> &r,
                 const unsigned int    d)
      {
        if (mode < dim)
          return mode == d ? 1. : 0.;
        Tensor<1, RigidVelocity<dim>::n_rotations> e;
        e[mode - dim] = 1.;
        return rotation_velocity<dim>(e, r)[d];
      }
    } // namespace

    template <int dim>
    Tensor<1, dim>
    RigidVelocity<dim>::at(const Point<dim> &x) const
    {
      return velocity + rotation_velocity<dim>(omega, x - centroid);
    }

    template <int dim>
    RigidVelocity<dim>
    rigid_projection(const std::vector<Point<dim>>     &x,
                     const std::vector<Tensor<1, dim>> &v,
                     const std::vector<double>         &w)
    {
      AssertDimension(x.size(), v.size());
      AssertDimension(x.size(), w.size());
      RigidVelocity<dim> rv;
      double             mass = 0;
      Tensor<1, dim>     c;
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          mass += w[a];
          c += w[a] * x[a];
          rv.velocity += w[a] * v[a];
        }
      rv.centroid = Point<dim>(c / mass);
      rv.velocity /= mass;
      if constexpr (dim == 2)
        {
          double L = 0, J = 0;
          for (unsigned int a = 0; a < x.size(); ++a)
            {
              const Tensor<1, dim> r = x[a] - rv.centroid;
              L += w[a] * (r[0] * v[a][1] - r[1] * v[a][0]);
              J += w[a] * r.norm_square();
            }
          rv.omega[0] = L / J;
        }
      else
        {
          Tensor<1, 3> L;
          Tensor<2, 3> J;
          for (unsigned int a = 0; a < x.size(); ++a)
            {
              const Tensor<1, dim> r = x[a] - rv.centroid;
              L += w[a] * cross_product_3d(r, v[a]);
              J += w[a]
                   * (r.norm_square() * unit_symmetric_tensor<3>()
                      - outer_product(r, r));
            }
          rv.omega = invert(J) * L;
        }
      return rv;
    }

    template <int dim>
    std::vector<Point<dim>>
    rigid_move(const std::vector<Point<dim>> &x,
               const RigidVelocity<dim>      &rv,
               const double                   dt)
    {
      std::vector<Point<dim>> y(x.size());
      const Point<dim>        c_new = rv.centroid + dt * rv.velocity;
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          const Tensor<1, dim> r = x[a] - rv.centroid;
          Tensor<1, dim>       Rr;
          if constexpr (dim == 2)
            {
              const double t = dt * rv.omega[0];
              Rr[0]          = std::cos(t) * r[0] - std::sin(t) * r[1];
              Rr[1]          = std::sin(t) * r[0] + std::cos(t) * r[1];
            }
          else
            {
              const double t = dt * rv.omega.norm();
              if (t == 0.)
                Rr = r;
              else
                {
                  const Tensor<1, 3> k = rv.omega / rv.omega.norm();
                  Rr = std::cos(t) * r + std::sin(t) * cross_product_3d(k, r)
                       + (1. - std::cos(t)) * (k * r) * k;
                }
            }
          y[a] = c_new + Rr;
        }
      return y;
    }

    double
    rigid_penalty_coefficient(const double       beta,
                              const double       density,
                              const double       viscosity,
                              const double       dt,
                              const double       volume,
                              const unsigned int n_nodes,
                              const unsigned int dim)
    {
      const double l = std::pow(volume / n_nodes, 1. / dim);
      return beta * (density / dt + viscosity / (l * l));
    }

    template <int dim>
    void
    RigidConstraint<dim>::clear()
    {
      entries.clear();
      n_solids = 0;
    }

    template <int dim>
    bool
    RigidConstraint<dim>::empty() const
    {
      return n_solids == 0;
    }

    template <int dim>
    void
    RigidConstraint<dim>::add_solid(const coupling::Transfer<dim>    &nodes,
                                    const std::vector<Point<dim>>    &x,
                                    const std::vector<double>        &w,
                                    const double                      kappa,
                                    const double                      kT,
                                    const double                      dt,
                                    const std::vector<std::uint32_t> &seed)
    {
      is_root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
      ++n_solids;
      const auto weights = nodes.gather_dof_weights();
      AssertDimension(weights.size(), x.size());
      AssertDimension(w.size(), x.size());
      // rank 0 returns the blocks: the others only took part in the gather
      if (!is_root)
        return;

      // the columns: every fluid DoF a node's kernel touches
      std::map<types::global_dof_index, unsigned int> column;
      for (const auto &node : weights)
        for (const auto &p : node)
          for (unsigned int d = 0; d < dim; ++d)
            column.emplace(p.first[d], 0);
      Entry e;
      for (auto &p : column)
        {
          p.second = e.dofs.size();
          e.dofs.push_back(p.first);
        }
      const unsigned int n = e.dofs.size();
      e.node_weights.resize(x.size());
      e.k.resize(x.size());
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          e.k[a] = kappa * w[a];
          for (const auto &p : weights[a])
            {
              std::array<unsigned int, dim> local;
              for (unsigned int d = 0; d < dim; ++d)
                local[d] = column[p.first[d]];
              e.node_weights[a].emplace_back(local, p.second);
            }
        }

      // G = Phi^T W Phi is diagonal in the modes about the centroid up to
      // the 3d inertia block
      constexpr unsigned int n_modes = dim + RigidVelocity<dim>::n_rotations;
      double                 mass    = 0;
      Tensor<1, dim>         c;
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          mass += w[a];
          c += w[a] * x[a];
        }
      c /= mass;
      FullMatrix<double> G(n_modes, n_modes);
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          const Tensor<1, dim> r = x[a] - Point<dim>(c);
          for (unsigned int i = 0; i < n_modes; ++i)
            for (unsigned int j = 0; j < n_modes; ++j)
              for (unsigned int d = 0; d < dim; ++d)
                G(i, j)
                  += w[a] * mode_value<dim>(i, r, d) * mode_value<dim>(j, r, d);
        }
      FullMatrix<double> G_inv(n_modes, n_modes);
      G_inv.invert(G);

      // the low-rank part kappa C G^-1 C^T with C = I^T W Phi
      e.modes_v.reinit(n, n_modes);
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          const Tensor<1, dim> r = x[a] - Point<dim>(c);
          for (const auto &[local, phi] : e.node_weights[a])
            for (unsigned int d = 0; d < dim; ++d)
              for (unsigned int m = 0; m < n_modes; ++m)
                e.modes_v(local[d], m) += w[a] * phi * mode_value<dim>(m, r, d);
        }
      e.modes_u.reinit(n, n_modes);
      e.modes_v.mmult(e.modes_u, G_inv);
      e.modes_u *= kappa;
      if (kT > 0)
        {
          // eta_a = sqrt(2 kT k_a / dt) xi_a, then (1 - P^T) eta = eta - W
          // Phi G^-1 Phi^T eta, spread by S = I^T
          std::seed_seq                    seq(seed.begin(), seed.end());
          std::mt19937_64                  generator(seq);
          std::normal_distribution<double> normal;
          std::vector<Tensor<1, dim>>      eta(x.size());
          Vector<double>                   moments(n_modes), gamma(n_modes);
          for (unsigned int a = 0; a < x.size(); ++a)
            {
              const Tensor<1, dim> r = x[a] - Point<dim>(c);
              for (unsigned int d = 0; d < dim; ++d)
                {
                  eta[a][d]
                    = std::sqrt(2 * kT * kappa * w[a] / dt) * normal(generator);
                  for (unsigned int m = 0; m < n_modes; ++m)
                    moments(m) += mode_value<dim>(m, r, d) * eta[a][d];
                }
            }
          G_inv.vmult(gamma, moments);
          e.fluctuation.reinit(n);
          for (unsigned int a = 0; a < x.size(); ++a)
            {
              const Tensor<1, dim> r = x[a] - Point<dim>(c);
              for (unsigned int d = 0; d < dim; ++d)
                {
                  double f = eta[a][d];
                  for (unsigned int m = 0; m < n_modes; ++m)
                    f -= w[a] * mode_value<dim>(m, r, d) * gamma(m);
                  for (const auto &[local, phi] : e.node_weights[a])
                    e.fluctuation(local[d]) += phi * f;
                }
            }
        }
      entries.push_back(std::move(e));
    }

    template <int dim>
    std::vector<types::global_dof_index>
    RigidConstraint<dim>::Entry::node_dofs(const unsigned int a,
                                           const unsigned int d) const
    {
      std::vector<types::global_dof_index> g;
      for (const auto &[local, phi] : node_weights[a])
        g.push_back(dofs[local[d]]);
      return g;
    }

    template <int dim>
    std::vector<std::vector<types::global_dof_index>>
    RigidConstraint<dim>::coupling_groups() const
    {
      std::vector<std::vector<types::global_dof_index>> groups;
      if (is_root)
        for (const auto &e : entries)
          for (unsigned int a = 0; a < e.node_weights.size(); ++a)
            for (unsigned int d = 0; d < dim; ++d)
              groups.push_back(e.node_dofs(a, d));
      return groups;
    }

    template <int dim>
    void
    RigidConstraint<dim>::blocks(
      const TrilinosWrappers::MPI::Vector               &u,
      const bool                                         jacobian,
      const std::function<void(fluid::CouplingBlock &)> &add)
    {
      if (!is_root)
        return;
      for (const auto &e : entries)
        {
          // F = -sum_a k_a I_a^T I_a u + kappa C G^-1 C^T u (+ fluctuation)
          fluid::CouplingBlock b;
          b.dofs = e.dofs;
          Vector<double> u_e(e.dofs.size());
          for (unsigned int k = 0; k < e.dofs.size(); ++k)
            u_e(k) = u(e.dofs[k]);
          b.force.reinit(e.dofs.size());
          for (unsigned int a = 0; a < e.node_weights.size(); ++a)
            for (unsigned int d = 0; d < dim; ++d)
              {
                double v = 0;
                for (const auto &[local, phi] : e.node_weights[a])
                  v += phi * u_e(local[d]);
                for (const auto &[local, phi] : e.node_weights[a])
                  b.force(local[d]) -= e.k[a] * phi * v;
              }
          Vector<double> moments(e.modes_v.n());
          e.modes_v.Tvmult(moments, u_e);
          e.modes_u.vmult_add(b.force, moments);
          if (e.fluctuation.size() > 0)
            b.force += e.fluctuation;
          if (jacobian)
            {
              b.low_rank_u = e.modes_u;
              b.low_rank_v = e.modes_v;
            }
          add(b);
          if (!jacobian)
            continue;
          // the sparse part, one block per node and component: -k_a phi_p
          // phi_q
          for (unsigned int a = 0; a < e.node_weights.size(); ++a)
            for (unsigned int d = 0; d < dim; ++d)
              {
                const auto          &nw = e.node_weights[a];
                fluid::CouplingBlock node;
                node.dofs = e.node_dofs(a, d);
                node.force.reinit(nw.size());
                node.jacobian.reinit(nw.size(), nw.size());
                for (unsigned int p = 0; p < nw.size(); ++p)
                  for (unsigned int q = 0; q < nw.size(); ++q)
                    node.jacobian(p, q) = -e.k[a] * nw[p].second * nw[q].second;
                add(node);
              }
        }
    }

    template struct RigidVelocity<2>;
    template struct RigidVelocity<3>;
    template RigidVelocity<2>
    rigid_projection(const std::vector<Point<2>> &,
                     const std::vector<Tensor<1, 2>> &,
                     const std::vector<double> &);
    template RigidVelocity<3>
    rigid_projection(const std::vector<Point<3>> &,
                     const std::vector<Tensor<1, 3>> &,
                     const std::vector<double> &);
    template std::vector<Point<2>>
    rigid_move(const std::vector<Point<2>> &,
               const RigidVelocity<2> &,
               const double);
    template std::vector<Point<3>>
    rigid_move(const std::vector<Point<3>> &,
               const RigidVelocity<3> &,
               const double);
    template class RigidConstraint<2>;
    template class RigidConstraint<3>;
  } // namespace fsi
} // namespace ifem
