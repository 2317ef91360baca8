/* The time-step limits a contact model carries (fix check/timestep/agglo).
 *
 * Each model of the project gives a static
 *   void timestepLimits(const agglo::limits::Deck &, const agglo::limits::Pair &,
 *                       const agglo::limits::Add &)
 * that adds the limits its own law sets for one pair of types; LIGGGHTS' own
 * contact models have theirs in agglo_limits_stock.h.  The advisor finds a
 * model's function by the name the model's style macro gives it, so the
 * name is written once, in the model's header. */
#ifndef AGGLO_LIMITS_H
#define AGGLO_LIMITS_H

#include <cmath>
#include <functional>
#include <string>

#include "fix_property_global.h"

namespace agglo {
namespace limits {

// the explicit (velocity Verlet) limit of a damped linear oscillator
inline double dampedLimit(double m, double k, double zeta) {
  if (!(m > 0.) || !(k > 0.)) return HUGE_VAL;
  return 2. * std::sqrt(m / k) * (std::sqrt(1. + zeta * zeta) - zeta);
}

// the pair style's models and options, and the deck's properties (0 where it does not define them)
struct Deck {
  std::string normal, tangential = "no_history", cohesion = "off", lubrication = "explicit";
  bool absolute = false, tdamping = true, kt27 = false;
  double vimpact = 0.;  // the impact speed Hertz is evaluated at [m/s]
  LAMMPS_NS::FixPropertyGlobal *E = 0, *nu = 0, *rest = 0, *kn = 0, *kt = 0, *gtabs = 0, *gt = 0, *gnabs = 0,
                               *gn = 0, *vchar = 0, *softA = 0, *gamma = 0, *theta = 0, *vb = 0, *eta = 0,
                               *delta0 = 0, *cdecay = 0, *wet = 0, *hamS = 0, *hamP = 0, *h0 = 0;
};

// one pair of types present: the smallest radius of each, the reduced mass of their lightest spheres
struct Pair {
  int i, j;  // types, 1-based
  double ri, rj, ms, Rs;
  bool sticks;  // a tangential spring (tangential history)
  // the tangential spring-dashpot at a sticking contact acts on the relative
  // velocity of the contact points, whose mass includes the rotation of both
  // spheres (I = 2/5 m R^2): m_t = m* / (1 + 5/2)
  double tangentialLimit(double k, double c) const {
    const double mt = ms / 3.5;
    return k > 0. ? dampedLimit(mt, k, c / (2. * std::sqrt(k * mt))) : (c > 0. ? 2. * mt / c : HUGE_VAL);
  }
  bool wet(const Deck &d) const {  // both types wet (every type when the deck names none)
    return d.wet ? (d.wet->compute_vector(i - 1) != 0. && d.wet->compute_vector(j - 1) != 0.) : true;
  }
};

// add(mechanism, limit [s], resolution: a resolution criterion, not a stability bound)
typedef std::function<void(const std::string &, double, bool)> Add;

}  // namespace limits
}  // namespace agglo

#endif
