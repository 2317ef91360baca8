/* compute ID group contact/forces [contacts touching|all|bridged] [force total|liquid]
 *                                 [part both|compressive|tensile]
 *
 * Mean normal and tangential force of the particle pairs of the pair style
 * (pair_style gran), taken inside the force pass that the integrator uses:
 * the pair style hands every pair's force to LAMMPS' virial tally
 * (Pair::ev_tally_xyz) on the steps a virial is requested, and this compute
 * requests it on the steps thermo, fix print or fix ave/* ask for it.  A pair
 * counts when both atoms are in the group and, with `contacts touching` (the
 * default), the spheres overlap (|x_i - x_j| < R_i + R_j; liquid bridges at
 * a distance are left out); `contacts all` counts every pair with a force;
 * `contacts bridged` the pairs that carry a capillary bridge of
 * richefeu/capillary/viscous (touching or not: the impact paper Eq. 11's capillary
 * bonds).  `force liquid` takes, in place of the pair's whole force, the
 * normal force of its capillary bridge alone (capillary + lubrication of
 * richefeu/capillary/viscous; pairs without a bridge are left out);
 * `part compressive` (`tensile`) counts only the pairs whose counted force
 * has f_n > 0 (< 0).  Each keyword at most once.
 *
 * Global vector:
 *   [1] N     number of pairs counted (extensive)
 *   [2] <f_n> mean normal force  f.n, n = (x_i - x_j)/|x_i - x_j| (> 0 repulsive)
 *   [3] <f_t> mean magnitude of the tangential force |f - (f.n) n|
 *   [4] <l>   mean centre distance |x_i - x_j|
 *   [5] sum f_n l over the pairs counted (extensive; = sum x.f for an isolated
 *       system with `contacts all`: the trace of the pair virial)
 *   [6..11] W_ab = sum l_a f_b over the pairs counted, ab = xx yy zz xy xz yz
 *       (extensive; l = x_i - x_j, f the force on i: > 0 in compression;
 *       sigma = W / V, with `contacts all` the pair virial's components)
 *   [12] <|v_n|> mean relative normal speed |(v_i - v_j).n| of the pairs counted,
 *       with the velocities of the force pass (half a step after the last
 *       positions' velocities in velocity Verlet); zero for a rigid motion of
 *       the pairs (translation, rotation), so the deformation rate of a
 *       cluster, not its motion as a body (the impact deck's shape at-rest test)
 * The forces are the pair style's total pair force (contact, friction,
 * cohesion, lubrication); walls (fix wall/gran, meshes) are not pairs.
 */
#ifdef COMPUTE_CLASS
ComputeStyle(contact/forces,ComputeContactForces)
#else
#ifndef AGGLO_COMPUTE_CONTACT_FORCES_H
#define AGGLO_COMPUTE_CONTACT_FORCES_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeContactForces : public Compute {
 public:
  ComputeContactForces(class LAMMPS *lmp, int &iarg, int narg, char **arg);
  ~ComputeContactForces();
  void init();
  void compute_vector();

  // called by the interposed Pair::ev_setup / Pair::ev_tally_xyz
  void begin_pass(const void *pair);
  void add_pair(const void *pair, int i, int j, int nlocal, int newton_pair, double fx, double fy, double fz,
                double delx, double dely, double delz, bool bridged, double liquid_fn);

 private:
  enum { TOUCHING, ALL, BRIDGED };    // contacts (the order of the keyword's values)
  enum { TOTAL, LIQUID };             // force
  enum { BOTH, COMPRESSIVE, TENSILE };  // part
  static const int NV = 12;
  int select_, force_, part_;
  const void *pair_;
  bigint pass_step_;
  double sums_[NV];
  double values_[NV];
  int extlist_[NV];
};

}  // namespace LAMMPS_NS

#endif
#endif
