/**
 * @file
 * The random stress of fluctuating hydrodynamics (Landau-Lifshitz, as
 * Sharma and Patankar use it for the Brownian motion of immersed rigid
 * particles): a symmetric traceless stress S, independent at every
 * quadrature point and in every time step, added to the fluid's stress
 * (doc/brownian.md).
 */
#ifndef ifem_fluid_brownian_stress_h
#define ifem_fluid_brownian_stress_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>

#include <deal.II/grid/cell_id.h>

#include <cstdint>
#include <random>
#include <vector>

namespace ifem
{
  namespace fluid
  {
    using namespace dealii;

    /**
     * `Brownian motion`: the temperature T, Boltzmann's constant k_B and the
     * seed of the random stress. With T = 0 (the default) nothing is
     * assembled.
     */
    struct BrownianParameters
    {
      /** `Temperature` T (in the unit k_B refers to; K for the default). */
      double temperature = 0.;
      /** `Boltzmann constant` k_B, in the energy unit of the scene per
          unit of T (1.380649e-23 J/K for SI). */
      double boltzmann_constant = 1.380649e-23;
      /** `Seed`: the random stress depends only on the seed, the time step
          number and the cell's CellId. */
      std::uint64_t seed = 0;

      /** k_B T > 0: the stress is assembled. */
      bool
      active() const
      {
        return temperature > 0.;
      }

      /** Declares the subsection `Brownian motion` at the current level. */
      static void
      declare_parameters(ParameterHandler &prm);
      /** Reads it: a negative temperature, a negative Boltzmann constant
          and a positive temperature without a `Seed` are InputErrors
          naming the entry. */
      void
      parse_parameters(ParameterHandler &prm);
    };

    /**
     * A symmetric traceless tensor with the covariance
     *   <A_ij A_kl> = d_ik d_jl + d_il d_jk - (2/dim) d_ij d_kl,
     * drawn from @p generator: (W + W^T)/sqrt(2) with W of iid N(0, 1)
     * entries, minus its trace's part.
     */
    template <int dim>
    SymmetricTensor<2, dim>
    standard_random_stress(std::mt19937_64 &generator);

    /**
     * The random stresses of the cell @p cell in time step @p step, one per
     * quadrature point q: the standard_random_stress() times sqrt(2 k_B T
     * mu / (dV_q dt)) with dV_q = @p volumes[q], the quadrature weight times
     * |J| (doc/brownian.md: so that the noise's covariance is the assembled
     * viscous matrix, hourglass modes included). They come from one
     * std::mt19937_64 per cell, seeded (std::seed_seq) with the `Seed`,
     * @p step and @p cell, so that they are the same on any number of
     * ranks, in every Newton iteration and re-solve of the step, and after a
     * restart. @p stresses is resized to volumes.size().
     */
    template <int dim>
    void
    brownian_stresses(const BrownianParameters             &parameters,
                      const double                          viscosity,
                      const std::vector<double>            &volumes,
                      const double                          dt,
                      const unsigned int                    step,
                      const CellId                         &cell,
                      std::vector<SymmetricTensor<2, dim>> &stresses);
  } // namespace fluid
} // namespace ifem

#endif
