#include <ifem/base/exceptions.h>
#include <ifem/physics/dielectric.h>

#include <cmath>
#include <limits>
#include <string>

namespace ifem
{
  namespace physics
  {
    namespace dielectric
    {
      namespace
      {
        void
        check_properties(const double       eps_p,
                         const double       sigma_p,
                         const double       eps_m,
                         const double       sigma_m,
                         const std::string &function)
        {
          if (eps_p < 0. || sigma_p < 0. || eps_m < 0. || sigma_m < 0.)
            throw InputError("dielectric::" + function
                             + ": permittivities and conductivities must "
                               "not be negative");
          if (eps_p + 2. * eps_m <= 0.)
            throw InputError("dielectric::" + function
                             + ": the permittivities are zero");
        }

        /** sqrt(radicand) / (2 pi), or NaN if the radicand is not positive
            and finite. */
        double
        frequency_from(const double radicand)
        {
          if (!(radicand > 0.) || !std::isfinite(radicand))
            return std::numeric_limits<double>::quiet_NaN();
          return std::sqrt(radicand) / (2. * M_PI);
        }
      } // namespace

      std::complex<double>
      complex_permittivity(const double permittivity,
                           const double conductivity,
                           const double omega)
      {
        if (!(omega > 0.))
          throw InputError("dielectric::complex_permittivity: the angular "
                           "frequency must be positive (got "
                           + std::to_string(omega) + ")");
        return {permittivity, -conductivity / omega};
      }

      std::complex<double>
      clausius_mossotti_sphere(const std::complex<double> &eps_particle,
                               const std::complex<double> &eps_medium)
      {
        return (eps_particle - eps_medium) / (eps_particle + 2. * eps_medium);
      }

      std::complex<double>
      clausius_mossotti_rod(const std::complex<double> &eps_particle,
                            const std::complex<double> &eps_medium)
      {
        return (eps_particle - eps_medium) / eps_medium;
      }

      double
      gamma_sphere(const double radius)
      {
        return 2. * M_PI * radius * radius * radius;
      }

      double
      gamma_rod(const double diameter, const double length)
      {
        return M_PI * diameter * diameter * length / 6.;
      }

      double
      effective_conductivity(const double bulk_conductivity,
                             const double surface_conductance,
                             const double radius)
      {
        if (!(radius > 0.))
          throw InputError("dielectric::effective_conductivity: the radius "
                           "must be positive");
        return bulk_conductivity + 2. * surface_conductance / radius;
      }

      double
      crossover_frequency_sphere(const double permittivity_particle,
                                 const double conductivity_particle,
                                 const double permittivity_medium,
                                 const double conductivity_medium)
      {
        const double eps_p = permittivity_particle,
                     sig_p = conductivity_particle, eps_m = permittivity_medium,
                     sig_m = conductivity_medium;
        check_properties(eps_p,
                         sig_p,
                         eps_m,
                         sig_m,
                         "crossover_frequency_sphere");
        return frequency_from((sig_p - sig_m) * (sig_p + 2. * sig_m)
                              / ((eps_m - eps_p) * (eps_p + 2. * eps_m)));
      }

      double
      crossover_frequency_rod(const double permittivity_particle,
                              const double conductivity_particle,
                              const double permittivity_medium,
                              const double conductivity_medium)
      {
        const double eps_p = permittivity_particle,
                     sig_p = conductivity_particle, eps_m = permittivity_medium,
                     sig_m = conductivity_medium;
        check_properties(eps_p, sig_p, eps_m, sig_m, "crossover_frequency_rod");
        if (!(eps_m > 0.))
          throw InputError("dielectric::crossover_frequency_rod: the medium's "
                           "permittivity must be positive");
        return frequency_from((sig_p - sig_m) * sig_m
                              / ((eps_m - eps_p) * eps_m));
      }
    } // namespace dielectric
  }   // namespace physics
} // namespace ifem
