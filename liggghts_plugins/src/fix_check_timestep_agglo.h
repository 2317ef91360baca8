/* fix ID group check/timestep/agglo [fraction 0.2] [error yes|no] [vmax V]
 *
 * Time-step advisor.  At the start of every run it computes the time-step
 * limit of each mechanism present in the deck, prints them (rank 0), names
 * the limiting one and recommends dt = fraction x that limit:
 *   contact hooke/stiffness   (2/w)(sqrt(1+z^2) - z), w^2 = k_n/m_r, z the damping ratio
 *   contact hertz             the same with the Hertz stiffness 2 E_r sqrt(R_r d_max) at the
 *                             overlap of an impact at vmax (Rayleigh time t_R printed, and
 *                             used when vmax = 0)
 *   softcore                  2 sqrt(m_r/k), k = 0.75 A/sqrt(d) at the overlap where the
 *                             repulsion balances the constant capillary force
 *   lubrication explicit      2 m_r/c, c = 1.5 pi eta Ri Rj/delta0 (contact)
 *   capillary (richefeu)      2 sqrt(m_r/k), k = kappa R/lambda (gradient at contact)
 *   van der Waals (hamaker)   2 sqrt(m_r/k), k = A Ri Rj/(3 (Ri+Rj) h0^3)
 *   drag (stokes/flow)        2 m/(k pi eta R), explicit integration only
 *   bonds (bond/bpm)          2/w_max, w_max^2 <= max_i sum of the bond eigenvalues at i
 * with m_r the reduced mass of the lightest spheres of each pair of types
 * present.  dt above `fraction` of the limit: a warning; above the limit
 * itself: an error (`error no`: a warning).  vmax: the impact speed for
 * Hertz (default: twice the largest speed of the group at the start of the
 * run).  Global vector: [1] recommended dt, [2] dt / limit, [3] limit.
 */
#ifdef FIX_CLASS
FixStyle(check/timestep/agglo,FixCheckTimestepAgglo)
#else
#ifndef AGGLO_FIX_CHECK_TIMESTEP_AGGLO_H
#define AGGLO_FIX_CHECK_TIMESTEP_AGGLO_H

#include <string>
#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class FixCheckTimestepAgglo : public Fix {
 public:
  FixCheckTimestepAgglo(class LAMMPS *lmp, int narg, char **arg);
  int setmask();
  void setup(int vflag);
  double compute_vector(int n);

 private:
  struct Limit {
    std::string mechanism, where;
    double dt;
    bool resolution;  // a resolution criterion, not a stability bound
  };
  double fraction_, vmax_;
  bool error_;
  double values_[3];
  std::vector<Limit> limits_;

  void collect();
  void add(const std::string &mechanism, const std::string &where, double dt, bool resolution = false);
};

}  // namespace LAMMPS_NS

#endif
#endif
