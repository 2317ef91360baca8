/* Interposes LAMMPS_NS::Pair::ev_setup(int, int) and
 * Pair::ev_tally_xyz(int, int, int, int, double x8) of libliggghts: the
 * granular pair styles call them in the force pass that the integrator uses
 * (pair_gran_base.h: ev_setup at the start when a virial is wanted, then
 * ev_tally_xyz with the total pair force and x_i - x_j of every pair with a
 * force), so compute contact/forces sees exactly the forces that move the
 * particles.  The originals run first, unchanged.  Like agglo_interpose.cpp,
 * this file must not include pair.h (the extern "C" definitions carry the
 * members' mangled names). */
#include "agglo_original.h"
#include "agglo_plugin.h"
#include "agglo_tally.h"

namespace {
using agglo::original;
typedef void (*EvSetupFn)(void *, int, int);
typedef void (*EvTallyXyzFn)(void *, int, int, int, int, double, double, double, double, double, double, double,
                             double);
}  // namespace

extern "C" {

AGGLO_API void _ZN9LAMMPS_NS4Pair8ev_setupEii(void *self, int eflag, int vflag) {
  static EvSetupFn f = original<EvSetupFn>("_ZN9LAMMPS_NS4Pair8ev_setupEii");
  f(self, eflag, vflag);
  if (agglo::tally::any()) agglo::tally::begin_pass(self, vflag);
}

AGGLO_API void _ZN9LAMMPS_NS4Pair12ev_tally_xyzEiiiidddddddd(void *self, int i, int j, int nlocal, int newton_pair,
                                                              double evdwl, double ecoul, double fx, double fy,
                                                              double fz, double delx, double dely, double delz) {
  static EvTallyXyzFn f = original<EvTallyXyzFn>("_ZN9LAMMPS_NS4Pair12ev_tally_xyzEiiiidddddddd");
  f(self, i, j, nlocal, newton_pair, evdwl, ecoul, fx, fy, fz, delx, dely, delz);
  if (agglo::tally::any()) agglo::tally::pair(self, i, j, nlocal, newton_pair, fx, fy, fz, delx, dely, delz);
}
}
