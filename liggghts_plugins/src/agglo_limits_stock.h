/* The time-step limits of LIGGGHTS' own contact models (hertz, hooke,
 * hooke/stiffness), in the form of agglo_limits.h: the project's models carry
 * theirs in their headers. */
#ifndef AGGLO_LIMITS_STOCK_H
#define AGGLO_LIMITS_STOCK_H

#include <cstdio>

#include "agglo_limits.h"

namespace agglo {
namespace limits {

// hertz and hooke: the contact at the impact overlap (hertz) or at the characteristic velocity (hooke)
inline void hertzHookeLimits(const Deck &d, const Pair &p, const Add &add) {
  if (!d.E || !d.nu) return;
  const double Ei = d.E->compute_vector(p.i - 1), Ej = d.E->compute_vector(p.j - 1);
  const double ni = d.nu->compute_vector(p.i - 1), nj = d.nu->compute_vector(p.j - 1);
  const double Es = 1. / ((1. - ni * ni) / Ei + (1. - nj * nj) / Ej);
  double zeta = 0.;
  if (d.rest) {
    const double e = d.rest->compute_array(p.i - 1, p.j - 1);
    const double b = e > 0. ? std::fabs(std::log(e)) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI) : 1.;
    zeta = d.normal == "hertz" ? std::sqrt(5. / 6.) * b : b;
  }
  const double ms = p.ms, Rs = p.Rs;
  char m[96];
  if (d.normal == "hertz" && d.vimpact > 0.) {
    const double dmax = std::pow(15. * ms * d.vimpact * d.vimpact / (16. * Es * std::sqrt(Rs)), 0.4);
    const double k = 2. * Es * std::sqrt(Rs * dmax);
    std::snprintf(m, sizeof m, "contact hertz (impact %.3g m/s)", d.vimpact);
    add(m, dampedLimit(ms, k, zeta), false);
    if (p.sticks) {
      // St = 8 G* sqrt(R* delta), gamma_t = 2 sqrt(5/6) beta sqrt(St m*)
      const double Gs = 1. / (2. * (2. - ni) * (1. + ni) / Ei + 2. * (2. - nj) * (1. + nj) / Ej);
      const double St = 8. * Gs * std::sqrt(Rs * dmax);
      std::snprintf(m, sizeof m, "contact hertz tangential (impact %.3g m/s)", d.vimpact);
      add(m, p.tangentialLimit(St, d.tdamping ? 2. * zeta * std::sqrt(St * ms) : 0.), false);
    }
  } else if (d.normal == "hooke" && d.vchar) {
    const double V = d.vchar->compute_scalar();
    const double k = 16. / 15. * std::sqrt(Rs) * Es * std::pow(15. * ms * V * V / (16. * std::sqrt(Rs) * Es), 0.2);
    add("contact hooke", dampedLimit(ms, k, zeta), false);
    if (p.sticks)  // kt = kn (2/7 kn with ktToKnUser), gamma_t = gamma_n
      add("contact hooke tangential",
          p.tangentialLimit(d.kt27 ? k * 2. / 7. : k, d.tdamping ? 2. * zeta * std::sqrt(k * ms) : 0.), false);
  }
}

// hooke/stiffness: k_n, k_t and the damping coefficients as given
inline void hookeStiffnessLimits(const Deck &d, const Pair &p, const Add &add) {
  if (!d.kn) return;
  const int a = p.i - 1, b = p.j - 1;
  const double k = d.kn->compute_array(a, b), ms = p.ms;
  double c = 0.;
  if (d.absolute && d.gnabs) c = d.gnabs->compute_array(a, b);
  if (!d.absolute && d.gn) c = d.gn->compute_array(a, b) * ms;
  add("contact hooke/stiffness", dampedLimit(ms, k, c / (2. * std::sqrt(k * ms))), false);
  if (p.sticks && d.kt) {
    double ct = 0.;
    if (d.tdamping && d.absolute && d.gtabs) ct = d.gtabs->compute_array(a, b);
    if (d.tdamping && !d.absolute && d.gt) ct = d.gt->compute_array(a, b) * ms;
    add("contact hooke/stiffness tangential", p.tangentialLimit(d.kt->compute_array(a, b), ct), false);
  }
}

// the Rayleigh time of one type (hertz, hooke: the resolution of elastic waves)
inline double rayleighTime(const Deck &d, int type, double rmin, double rho) {
  if (!d.E || !d.nu || !(d.normal == "hertz" || d.normal == "hooke")) return HUGE_VAL;
  const double G = d.E->compute_vector(type - 1) / (2. * (1. + d.nu->compute_vector(type - 1)));
  return M_PI * rmin * std::sqrt(rho / G) / (0.1631 * d.nu->compute_vector(type - 1) + 0.8766);
}

}  // namespace limits
}  // namespace agglo

#endif
