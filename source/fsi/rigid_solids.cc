// FSIProblem's rigid solids (`FSI/Rigid solids`, doc/fsi.md, "Rigid
// solids"): the rigidity constraint in the fluid solve, the projection of
// the interpolated velocity, the exact rigid position update and their
// statistics columns.

#include <ifem/base/statistics.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/rigid_motion.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/timer.h>

#include <cmath>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    template <int dim>
    void
    FSIProblem<dim>::set_rigid_constraint()
    {
      if (params.rigid_solids.empty())
        return;
      TimerOutput::Scope scope(timer, "coupling: rigidity constraint");
      if (!rigid_term)
        rigid_term = std::make_shared<RigidConstraint<dim>>();
      rigid_term->clear();
      const double dt       = fluid_params.time.dt;
      const auto  &brownian = fluid_params.brownian;
      const double kT       = brownian.active()
                                ? brownian.boltzmann_constant * brownian.temperature
                                : 0.;
      // the penalty's fluctuation of step n + 1 and solid i: a stream of
      // its own, apart from the fluid's (seed, step, CellId) streams
      const std::uint32_t step = ns->step_number() + 1;
      for (unsigned int i = 0; i < solids.size(); ++i)
        if (auto &s = solids[i]; s->rigid)
          {
            const double kappa
              = rigid_penalty_coefficient(params.rigid_penalty,
                                          ns->density(),
                                          ns->viscosity(),
                                          dt,
                                          s->solid->reference_volume(),
                                          s->solid->n_nodes(),
                                          dim);
            rigid_term->add_solid(*s->nodes,
                                  s->solid->current_positions(),
                                  s->rigid_weights,
                                  kappa,
                                  kT,
                                  dt,
                                  {static_cast<std::uint32_t>(brownian.seed),
                                   static_cast<std::uint32_t>(brownian.seed
                                                              >> 32),
                                   step,
                                   i,
                                   0x52494744u}); // "RIGD"
          }
      ns->set_coupling_term(rigid_term);
    }

    template <int dim>
    void
    FSIProblem<dim>::project_rigid(SolidData                   &s,
                                   std::vector<Tensor<1, dim>> &v) const
    {
      const auto               x   = s.solid->current_positions();
      const RigidVelocity<dim> rv  = rigid_projection(x, v, s.rigid_weights);
      double                   dev = 0, norm = 0;
      for (unsigned int a = 0; a < v.size(); ++a)
        {
          const Tensor<1, dim> r = rv.at(x[a]);
          dev += s.rigid_weights[a] * (v[a] - r).norm_square();
          norm += s.rigid_weights[a] * v[a].norm_square();
          v[a] = r;
        }
      s.rigid_deviation = norm > 0 ? std::sqrt(dev / norm) : 0.;
    }

    template <int dim>
    void
    FSIProblem<dim>::move_rigid(SolidData                         &s,
                                const std::vector<Tensor<1, dim>> &v)
    {
      // from x^n (s.u_start), whatever configuration a predictor left
      const auto             &X = s.solid->reference_positions();
      std::vector<Point<dim>> x(X.size());
      for (unsigned int a = 0; a < X.size(); ++a)
        for (unsigned int d = 0; d < dim; ++d)
          x[a][d] = X[a][d] + s.u_start[s.node_dofs()[a][d]];
      const RigidVelocity<dim> rv     = rigid_projection(x, v, s.rigid_weights);
      const auto               y      = rigid_move(x, rv, fluid_params.time.dt);
      RigidVelocity<dim>       rv_new = rv;
      rv_new.centroid = rv.centroid + fluid_params.time.dt * rv.velocity;
      Vector<double>              u(s.u_start.size());
      std::vector<Tensor<1, dim>> v_new(y.size());
      for (unsigned int a = 0; a < y.size(); ++a)
        {
          for (unsigned int d = 0; d < dim; ++d)
            u[s.node_dofs()[a][d]] = y[a][d] - X[a][d];
          v_new[a] = rv_new.at(y[a]);
        }
      s.solid->set_displacement(u);
      s.solid->set_nodal_velocities(v_new);
    }

    template <int dim>
    void
    FSIProblem<dim>::record_rigid_statistics(const SolidData &s)
    {
      Statistics              &st  = *statistics;
      const char              *xyz = "xyz";
      const RigidVelocity<dim> rv
        = rigid_projection(s.solid->current_positions(), s.v, s.rigid_weights);
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(s.name + "_rigid_v" + xyz[d], rv.velocity[d]);
      if (dim == 2)
        st.add_value(s.name + "_omega", rv.omega[0]);
      else
        for (unsigned int d = 0; d < RigidVelocity<dim>::n_rotations; ++d)
          st.add_value(s.name + "_omega_" + xyz[d], rv.omega[d]);
      st.add_value(s.name + "_rigid_deviation", s.rigid_deviation);
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
