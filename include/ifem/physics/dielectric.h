/**
 * @file
 * Dielectrophoresis of small particles (Eq. 16 of the method paper): complex
 * permittivities, Clausius-Mossotti factors, shape factors, the crossover
 * frequency and the time-averaged force. Units: any consistent set (SI in
 * doc/electrokinetics.md); omega is the angular frequency 2 pi f.
 */
#ifndef ifem_physics_dielectric_h
#define ifem_physics_dielectric_h

#include <deal.II/base/tensor.h>

#include <complex>

namespace ifem
{
  namespace physics
  {
    namespace dielectric
    {
      using namespace dealii;

      /**
       * eps* = eps - j sigma / omega. Throws InputError if omega <= 0 (a
       * complex permittivity belongs to an AC field).
       */
      std::complex<double>
      complex_permittivity(const double permittivity,
                           const double conductivity,
                           const double omega);

      /**
       * The Clausius-Mossotti factor of a sphere,
       * K = (eps_p* - eps_m*) / (eps_p* + 2 eps_m*).
       */
      std::complex<double>
      clausius_mossotti_sphere(const std::complex<double> &eps_particle,
                               const std::complex<double> &eps_medium);

      /** The factor of a rod along the field, K_f = (eps_p* - eps_m*) /
          eps_m*. */
      std::complex<double>
      clausius_mossotti_rod(const std::complex<double> &eps_particle,
                            const std::complex<double> &eps_medium);

      /** Gamma = 2 pi a^3 for a sphere of radius @p radius. */
      double
      gamma_sphere(const double radius);

      /** Gamma = pi r^2 l / 6 for a rod of diameter @p diameter (the paper's
          r) and length @p length. */
      double
      gamma_rod(const double diameter, const double length);

      /**
       * The effective conductivity of a particle of radius @p radius with
       * surface conductance @p surface_conductance K_s:
       * sigma_p = sigma_bulk + 2 K_s / a.
       */
      double
      effective_conductivity(const double bulk_conductivity,
                             const double surface_conductance,
                             const double radius);

      /**
       * The crossover frequency f_c (in Hz) of a sphere, where Re{K} = 0:
       * f_c = (1/2pi) sqrt((sigma_p - sigma_m)(sigma_p + 2 sigma_m) /
       * ((eps_m - eps_p)(eps_p + 2 eps_m))). Returns NaN if there is none
       * (the radicand is not positive and finite: Re{K} keeps its sign over
       * all frequencies). Throws InputError for a negative property or
       * eps_p + 2 eps_m = 0.
       */
      double
      crossover_frequency_sphere(const double permittivity_particle,
                                 const double conductivity_particle,
                                 const double permittivity_medium,
                                 const double conductivity_medium);

      /**
       * The crossover frequency of a rod, the root of Re{K_f}:
       * f_c = (1/2pi) sqrt((sigma_p - sigma_m) sigma_m / ((eps_m - eps_p)
       * eps_m)); NaN if there is none, InputError as for the sphere.
       */
      double
      crossover_frequency_rod(const double permittivity_particle,
                              const double conductivity_particle,
                              const double permittivity_medium,
                              const double conductivity_medium);

      /**
       * The time-averaged DEP force <F> = Gamma eps_m Re{K} grad |E_rms|^2
       * (|E_rms|^2 = |E|^2 for DC).
       */
      template <int dim>
      Tensor<1, dim>
      force(const double                gamma,
            const double                permittivity_medium,
            const std::complex<double> &factor,
            const Tensor<1, dim>       &grad_E2_rms)
      {
        return gamma * permittivity_medium * factor.real() * grad_E2_rms;
      }
    } // namespace dielectric
  }   // namespace physics
} // namespace ifem

#endif
