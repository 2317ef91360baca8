/* The pair forces of the force pass, handed to the computes that want them
 * (compute contact/forces): agglo_tally_interpose.cpp interposes
 * LAMMPS_NS::Pair::ev_setup and Pair::ev_tally_xyz of libliggghts and
 * calls these after the originals.  With no compute registered the cost is
 * one test of an empty list per virial tally. */
#ifndef AGGLO_TALLY_H
#define AGGLO_TALLY_H

namespace LAMMPS_NS {
class ComputeContactForces;
}

namespace agglo {
namespace tally {
void add(LAMMPS_NS::ComputeContactForces *c);
void remove(LAMMPS_NS::ComputeContactForces *c);
bool any();
void begin_pass(const void *pair, int vflag);
void pair(const void *pair, int i, int j, int nlocal, int newton_pair, double fx, double fy, double fz, double delx,
          double dely, double delz);
}  // namespace tally
}  // namespace agglo

#endif
