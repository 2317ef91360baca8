/* fix neighbor/affine: neighbour-list rebuilds decided in the box's own frame.
 *
 * LAMMPS' distance check measures displacements in the laboratory frame and,
 * when the box changes, subtracts the movement of the box's corners from the
 * skin.  Under fix deform (Lees-Edwards shear with remap v, a compressed box)
 * both are large although neighbours move together: the raft deck rebuilt its
 * lists on every step.  This fix measures instead each atom's displacement
 * from the box's affine map of its position at the last build,
 *   delta_i = x_i - (boxlo + H (lambda_i at the build)),
 * and the strain of the box since then, eps = ||H H_build^-1 - 1|| (Frobenius).
 * A pair's separation is then exactly F r_build + delta_i - delta_j, periodic
 * images included (their shift is H n), so no pair outside the lists comes
 * within the force cutoff while 2 max|delta| + eps cutneighmax < skin; the
 * fix forces a rebuild on the first step where that fails.  In a fixed box it
 * is LAMMPS' own check.
 *
 *   fix ID all neighbor/affine
 *   neigh_modify delay 0 every 1000000 check yes
 *
 * The stock check then runs only after 10^6 steps without a rebuild (LIGGGHTS
 * 3.8 ignores forced rebuilds under `once yes`, so that is not the way).
 *
 * It stores nothing in restart files (every run starts with a build).
 */
#ifdef FIX_CLASS

FixStyle(neighbor/affine,FixNeighborAffine)

#else

#ifndef LMP_FIX_AGGLO_NEIGHBOR_AFFINE_H
#define LMP_FIX_AGGLO_NEIGHBOR_AFFINE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixNeighborAffine : public Fix {
 public:
  FixNeighborAffine(class LAMMPS *lmp, int narg, char **arg);
  ~FixNeighborAffine();
  int setmask();
  void init();
  void setup_pre_neighbor();
  void pre_neighbor();
  void post_integrate();
  double compute_scalar();
  double memory_usage();

 private:
  void record();
  double **lambda_;  // fractional coordinates of the local atoms at the last build
  int maxhold_;
  int nhold_;
  double hinv_hold_[6];  // the inverse of the box's shape matrix at the last build (Voigt: xx yy zz yz xz xy)
  bigint forced_;        // rebuilds this fix forced in the run
};

}  // namespace LAMMPS_NS

#endif
#endif
