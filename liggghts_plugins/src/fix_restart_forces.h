/* fix agglo/restart/forces: the forces of the last step through a restart.
 *
 * The first step after read_restart uses forces from the run's setup pass,
 * computed from the full-step velocities, where the uninterrupted run used
 * the forces of its last force pass (half-step velocities): every
 * velocity-dependent force (contact damping, lubrication, drag) makes the
 * continuation differ.  This fix stores each atom's force and torque in the
 * restart file and, in the setup of the first run after read_restart, puts
 * them back after every other setup contribution (it is the last fix), so
 * the continuation is the uninterrupted run up to round-off.  On the steps a
 * restart file is written during a run (`restart N`), it first brings the
 * contact history's per-atom copy up to date (LIGGGHTS 3.8 refreshes it only
 * on reneighbouring steps, so such files carried stale friction and bridge
 * history).
 *
 * Users do not give it: the plugin adds it (ID agglo_restart_forces, group
 * all) when a `pair_style gran` initialises, in the writing and in the
 * continuing run, so stock-style decks get it.  It costs nothing per step.
 */
#ifdef FIX_CLASS

FixStyle(agglo/restart/forces,FixRestartForces)

#else

#ifndef LMP_FIX_AGGLO_RESTART_FORCES_H
#define LMP_FIX_AGGLO_RESTART_FORCES_H

#include "fix.h"

namespace LAMMPS_NS {

class FixRestartForces : public Fix {
 public:
  FixRestartForces(class LAMMPS *lmp, int narg, char **arg);
  ~FixRestartForces();
  int setmask();
  void setup(int vflag);
  void end_of_step();

  void grow_arrays(int nmax);
  void copy_arrays(int i, int j, int delflag);
  int pack_exchange(int i, double *buf);
  int unpack_exchange(int nlocal, double *buf);
  int pack_restart(int i, double *buf);
  void unpack_restart(int nlocal, int nth);
  int size_restart(int nlocal);
  int maxsize_restart();
  double memory_usage();

 private:
  double **saved_;  // force and torque restored from the restart file, until the first setup
  int *have_;       // 1 where saved_ holds restored values
  bool restored_;   // some atom of this rank got values
};

}  // namespace LAMMPS_NS

#endif
#endif
