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

/* A bridge model marks the pair it computes a bridge for, with the bridge's
 * own normal force (capillary + lubrication, > 0 repulsive, along
 * (x_i - x_j)/|x_i - x_j|); the tally of that same pair (which the pair
 * style makes right after the models, before the next pair) reads and
 * clears the mark: `compute contact/forces ... contacts bridged` counts the
 * pairs that carry a capillary bridge (the impact paper Eq. 11, the capillary
 * bonds), `force liquid` sums the bridge's force alone.  Three stores per
 * bridged pair, kept in agglo_tally.cpp. */
void mark_bridged(int i, int j, double fn);
/* The bridge models that are active: a model enters at its init when it has
 * liquid to model and leaves when it has not or is destroyed (`clear`, a new
 * pair_style), so that `compute contact/forces ... contacts bridged` warns
 * when nothing it could count exists. */
void bridge_model_active(const void *model, bool active);
bool any_bridge_model();
}  // namespace tally
}  // namespace agglo

#endif
