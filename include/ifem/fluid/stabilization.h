/**
 * @file
 * The stabilization parameters of the SUPG/PSPG/LSIC Q1Q1 fluid
 * (design.md, section 3, "Fluid"). They live in their own header so that a
 * unit test can check them against hand-computed values, and so that the
 * assembly and any other user (e.g. a residual-based error indicator) use
 * the same formulas.
 */
#ifndef ifem_fluid_stabilization_h
#define ifem_fluid_stabilization_h

#include <deal.II/base/tensor.h>

#include <cmath>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    using namespace dealii;

    /**
     * tau_SUPG = [ (2/dt)^2 + (2|u|/h)^2 + (4 nu/h^2)^2 ]^(-1/2), with the
     * kinematic viscosity @p nu = mu/rho. A @p dt of zero (or less) means a
     * steady problem: the (2/dt)^2 term is left out. tau_PSPG is the same
     * value. @p c_nu replaces the 4 of the viscous term (design.md's
     * value; 12, i.e. 9 (4 nu/h^2)^2, is the choice of lethe and of
     * Shakib-type inverse estimates for Q1).
     */
    inline double
    tau_supg(const double u_norm,
             const double h,
             const double nu,
             const double dt,
             const double c_nu = 4.)
    {
      const double transient = dt > 0 ? (2. / dt) * (2. / dt) : 0.;
      const double advection = 2. * u_norm / h;
      const double diffusion = c_nu * nu / (h * h);
      const double inv_square
        = transient + advection * advection + diffusion * diffusion;
      return 1. / std::sqrt(inv_square);
    }

    /**
     * tau_LSIC = (h |u| / 2) z with z = Re_h / 3 for Re_h <= 3 and 1
     * otherwise, Re_h = |u| h / (2 nu). It has the units of a kinematic
     * viscosity; the assembly multiplies it by rho.
     */
    inline double
    tau_lsic(const double u_norm, const double h, const double nu)
    {
      const double re_h = u_norm * h / (2. * nu);
      const double z    = re_h <= 3. ? re_h / 3. : 1.;
      return 0.5 * h * u_norm * z;
    }

    /**
     * The element length in the flow direction, h = 2|u| / sum_a |u .
     * grad N_a|, from the gradients @p grad_N of the scalar (Q1) shape
     * functions N_a of the cell at one quadrature point. Where the velocity
     * vanishes (or is orthogonal to all gradients, which cannot happen for a
     * non-degenerate cell) the direction is undefined and the cell diameter
     * @p diameter is used instead.
     */
    template <int dim>
    inline double
    flow_direction_length(const Tensor<1, dim>              &u,
                          const std::vector<Tensor<1, dim>> &grad_N,
                          const double                       diameter)
    {
      const double u_norm = u.norm();
      double       sum    = 0;
      for (const auto &g : grad_N)
        sum += std::abs(u * g);
      // A relative threshold: a velocity that is round-off compared with the
      // cell's scale has no meaningful direction.
      if (u_norm == 0. || sum <= 1e-12 * u_norm / diameter)
        return diameter;
      return 2. * u_norm / sum;
    }
  } // namespace fluid
} // namespace ifem

#endif
