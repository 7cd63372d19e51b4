// The dielectric functions against closed forms written out here in real
// arithmetic. A polystyrene-like bead in a dilute electrolyte (SI units):
// eps_p = 2.55 eps_0, sigma_bulk = 0, K_s = 1 nS, a = 1 um, so
// sigma_p = sigma_bulk + 2 K_s / a = 2e-3 S/m; eps_m = 78 eps_0,
// sigma_m = 1e-3 S/m. With eps* = eps - j sigma / omega,
//   K = (A + jB) / (C + jD), A = eps_p - eps_m, B = -(sigma_p - sigma_m)/w,
//   C = eps_p + 2 eps_m, D = -(sigma_p + 2 sigma_m)/w, so
//   Re K = (AC + BD) / (C^2 + D^2), Im K = (BC - AD) / (C^2 + D^2);
// the rod's K_f the same with C = eps_m, D = -sigma_m / w.
// Asserts over f = 10^2 ... 10^10 Hz (81 frequencies) Re and Im of both
// factors to 1e-12; the crossover frequencies of sphere and rod, found by
// bisection on the library's Re K, equal the formulas to 1e-6 (relative);
// no crossover gives NaN; Gamma, sigma_p and the force formula; the DC and
// high-frequency limits of Re K.
#include <ifem/base/exceptions.h>
#include <ifem/physics/dielectric.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>

#include "../tests.h"

using namespace dealii;
using namespace ifem::physics;

const double eps_0 = 8.8541878128e-12;
const double eps_p = 2.55 * eps_0, eps_m = 78. * eps_0;
const double sigma_m = 1e-3, K_s = 1e-9, a = 1e-6, sigma_bulk = 0.;

struct Closed
{
  double re, im;
};

Closed
closed_form(const double A, const double B, const double C, const double D)
{
  const double n = C * C + D * D;
  return {(A * C + B * D) / n, (B * C - A * D) / n};
}

// The root of f in [lo, hi] (f(lo), f(hi) of opposite signs), bisected in
// log f to a relative width of 1e-14.
double
bisect(const std::function<double(double)> &f, double lo, double hi)
{
  const bool lo_positive = f(lo) > 0.;
  while (hi / lo - 1. > 1e-14)
    {
      const double mid                         = std::sqrt(lo * hi);
      ((f(mid) > 0.) == lo_positive ? lo : hi) = mid;
    }
  return std::sqrt(lo * hi);
}

int
main()
{
  using namespace dielectric;
  const double sigma_p = effective_conductivity(sigma_bulk, K_s, a);
  ifem_tests::check_close("sigma_p = sigma_bulk + 2 K_s / a",
                          sigma_p,
                          2e-3,
                          1e-18);

  double max_sphere = 0., max_rod = 0.;
  for (unsigned int k = 0; k <= 80; ++k)
    {
      const double f = std::pow(10., 2. + 0.1 * k), w = 2. * M_PI * f;
      const auto   ep = complex_permittivity(eps_p, sigma_p, w);
      const auto   em = complex_permittivity(eps_m, sigma_m, w);
      ifem_tests::check("eps* = eps - j sigma / omega",
                        ep.real() == eps_p
                          && std::abs(ep.imag() + sigma_p / w)
                               <= 1e-15 * sigma_p / w);
      const auto   K  = clausius_mossotti_sphere(ep, em);
      const auto   Kf = clausius_mossotti_rod(ep, em);
      const double A = eps_p - eps_m, B = -(sigma_p - sigma_m) / w;
      const Closed s
        = closed_form(A, B, eps_p + 2. * eps_m, -(sigma_p + 2. * sigma_m) / w);
      const Closed r = closed_form(A, B, eps_m, -sigma_m / w);
      max_sphere     = std::max(
        {max_sphere, std::abs(K.real() - s.re), std::abs(K.imag() - s.im)});
      max_rod = std::max(
        {max_rod, std::abs(Kf.real() - r.re), std::abs(Kf.imag() - r.im)});
    }
  std::cout << std::scientific << std::setprecision(3)
            << "sweep 1e2 .. 1e10 Hz: max |K - closed form| sphere "
            << max_sphere << ", rod " << max_rod << "\n";
  ifem_tests::check_close("sphere K over the sweep", max_sphere, 0., 1e-12);
  ifem_tests::check_close("rod K_f over the sweep", max_rod, 0., 1e-12);

  // Limits: Re K -> (sigma_p - sigma_m)/(sigma_p + 2 sigma_m) as f -> 0,
  // (eps_p - eps_m)/(eps_p + 2 eps_m) as f -> infinity.
  const auto re_K = [&](const double f) {
    const double w = 2. * M_PI * f;
    return clausius_mossotti_sphere(complex_permittivity(eps_p, sigma_p, w),
                                    complex_permittivity(eps_m, sigma_m, w))
      .real();
  };
  const auto re_Kf = [&](const double f) {
    const double w = 2. * M_PI * f;
    return clausius_mossotti_rod(complex_permittivity(eps_p, sigma_p, w),
                                 complex_permittivity(eps_m, sigma_m, w))
      .real();
  };
  ifem_tests::check_close("Re K at 1 Hz",
                          re_K(1.),
                          (sigma_p - sigma_m) / (sigma_p + 2. * sigma_m),
                          1e-9);
  ifem_tests::check_close("Re K at 1e13 Hz",
                          re_K(1e13),
                          (eps_p - eps_m) / (eps_p + 2. * eps_m),
                          1e-9);

  const double fc = crossover_frequency_sphere(eps_p, sigma_p, eps_m, sigma_m);
  const double fc_bisected = bisect(re_K, 1e2, 1e10);
  const double fc_rod = crossover_frequency_rod(eps_p, sigma_p, eps_m, sigma_m);
  const double fc_rod_bisected = bisect(re_Kf, 1e2, 1e10);
  std::cout << std::setprecision(10) << "crossover sphere: formula " << fc
            << " Hz, root of Re K " << fc_bisected << " Hz\n"
            << "crossover rod:    formula " << fc_rod << " Hz, root of Re K_f "
            << fc_rod_bisected << " Hz\n"
            << std::setprecision(2) << "relative differences "
            << fc_bisected / fc - 1. << ", " << fc_rod_bisected / fc_rod - 1.
            << "\n";
  ifem_tests::check_close("sphere crossover (relative)",
                          fc_bisected / fc - 1.,
                          0.,
                          1e-6);
  ifem_tests::check_close("rod crossover (relative)",
                          fc_rod_bisected / fc_rod - 1.,
                          0.,
                          1e-6);
  ifem_tests::check("a crossover in the sweep", fc > 1e2 && fc < 1e10);

  // A particle more conducting and more polarizable than the medium: Re K
  // > 0 at every frequency, no crossover.
  ifem_tests::check(
    "no crossover: NaN (sphere)",
    std::isnan(crossover_frequency_sphere(100. * eps_0, 1., eps_m, sigma_m)));
  ifem_tests::check(
    "no crossover: NaN (rod)",
    std::isnan(crossover_frequency_rod(100. * eps_0, 1., eps_m, sigma_m)));
  ifem_tests::check(
    "identical media: NaN",
    std::isnan(crossover_frequency_sphere(eps_m, sigma_m, eps_m, sigma_m)));

  ifem_tests::check_close("Gamma sphere / (2 pi a^3)",
                          gamma_sphere(a) / (2. * M_PI * a * a * a),
                          1.,
                          1e-15);
  ifem_tests::check_close("Gamma rod / (pi r^2 l / 6)",
                          gamma_rod(2e-8, 1e-6)
                            / (M_PI * 2e-8 * 2e-8 * 1e-6 / 6.),
                          1.,
                          1e-15);
  const Tensor<1, 3> grad_E2({1e10, -2e10, 3e9});
  const auto         K = clausius_mossotti_sphere(
    complex_permittivity(eps_p, sigma_p, 2. * M_PI * 1e5),
    complex_permittivity(eps_m, sigma_m, 2. * M_PI * 1e5));
  const Tensor<1, 3> F = force(gamma_sphere(a), eps_m, K, grad_E2);
  for (unsigned int d = 0; d < 3; ++d)
    ifem_tests::check_close("DEP force component " + std::to_string(d),
                            F[d],
                            2. * M_PI * a * a * a * eps_m * K.real()
                              * grad_E2[d],
                            1e-15 * std::abs(F[d]));

  bool thrown = false;
  try
    {
      complex_permittivity(eps_m, sigma_m, 0.);
    }
  catch (const ifem::InputError &)
    {
      thrown = true;
    }
  ifem_tests::check("omega = 0: InputError", thrown);
  return ifem_tests::exit_code();
}
