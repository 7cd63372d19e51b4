/**
 * @file
 * The potentials phi(r) of the surface force terms, each with its
 * derivative: the one definition that the surface pair potentials
 * (surface_potentials.h) and the wall potential (wall_potential.h) use.
 */
#ifndef ifem_physics_potential_laws_h
#define ifem_physics_potential_laws_h

#include <cmath>

namespace ifem
{
  namespace physics
  {
    /** phi(r) = D_e [e^{2 beta (r0 - r)} - 2 e^{beta (r0 - r)}] (Eq. 20). */
    struct MorseLaw
    {
      double D_e, beta, r0;

      double
      phi(const double r) const
      {
        const double e = std::exp(beta * (r0 - r));
        return D_e * (e * e - 2. * e);
      }

      double
      dphi(const double r) const
      {
        const double e = std::exp(beta * (r0 - r));
        return -2. * D_e * beta * (e * e - e);
      }
    };

    /** phi(r) = 4 epsilon [(sigma/r)^12 - (sigma/r)^6]. */
    struct LennardJonesLaw
    {
      double epsilon, sigma;

      double
      phi(const double r) const
      {
        const double s6 = std::pow(sigma / r, 6);
        return 4. * epsilon * (s6 * s6 - s6);
      }

      double
      dphi(const double r) const
      {
        const double s6 = std::pow(sigma / r, 6);
        return -24. * epsilon * (2. * s6 * s6 - s6) / r;
      }
    };

    /** phi(r) = k (r - lambda)^2 / 2. */
    struct SpringLaw
    {
      double k, lambda;

      double
      phi(const double r) const
      {
        return 0.5 * k * (r - lambda) * (r - lambda);
      }

      double
      dphi(const double r) const
      {
        return k * (r - lambda);
      }
    };
  } // namespace physics
} // namespace ifem

#endif
