/* compute ID group bridges/atom
 *
 * Per-atom array with two columns: [1] number of liquid bridges the atom
 * has now, [2] number of its bridges that ruptured since the bridges were
 * created (cumulative, kept in restart files).  Filled by the cohesion model
 * richefeu/capillary/viscous during the force computation.
 */
#ifdef COMPUTE_CLASS
ComputeStyle(bridges/atom,ComputeBridgesAtom)
#else
#ifndef AGGLO_COMPUTE_BRIDGES_ATOM_H
#define AGGLO_COMPUTE_BRIDGES_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeBridgesAtom : public Compute {
 public:
  ComputeBridgesAtom(class LAMMPS *lmp, int &iarg, int narg, char **arg);
  ~ComputeBridgesAtom();
  void init();
  void compute_peratom();
  double memory_usage();

 private:
  int nmax_;
  double **values_;
  class FixPropertyAtom *fix_counts_;
};

}  // namespace LAMMPS_NS

#endif
#endif
