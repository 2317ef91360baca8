#include "agglo_tally.h"

#include "compute_contact_forces.h"

#include <algorithm>
#include <vector>

namespace {
std::vector<LAMMPS_NS::ComputeContactForces *> &registry() {
  static std::vector<LAMMPS_NS::ComputeContactForces *> r;
  return r;
}
// the pair a bridge model marked last in this pass, and its bridge's own normal force
int bridged_i = -1, bridged_j = -1;
double bridged_fn = 0.;
std::vector<const void *> &bridge_models() {
  static std::vector<const void *> m;
  return m;
}
}  // namespace

namespace agglo {
namespace tally {
void mark_bridged(int i, int j, double fn) {
  bridged_i = i;
  bridged_j = j;
  bridged_fn = fn;
}
void bridge_model_active(const void *model, bool active) {
  std::vector<const void *> &m = bridge_models();
  m.erase(std::remove(m.begin(), m.end(), model), m.end());
  if (active) m.push_back(model);
}
bool any_bridge_model() { return !bridge_models().empty(); }
void add(LAMMPS_NS::ComputeContactForces *c) { registry().push_back(c); }
void remove(LAMMPS_NS::ComputeContactForces *c) {
  std::vector<LAMMPS_NS::ComputeContactForces *> &r = registry();
  r.erase(std::remove(r.begin(), r.end(), c), r.end());
}
bool any() { return !registry().empty(); }
void begin_pass(const void *p, int vflag) {
  bridged_i = bridged_j = -1;  // no mark from a pass without tallies carries over
  if (!vflag) return;
  std::vector<LAMMPS_NS::ComputeContactForces *> &r = registry();
  for (size_t k = 0; k < r.size(); ++k) r[k]->begin_pass(p);
}
void pair(const void *p, int i, int j, int nlocal, int newton_pair, double fx, double fy, double fz, double delx,
          double dely, double delz) {
  const bool bridged = (i == bridged_i && j == bridged_j);
  const double liquid_fn = bridged ? bridged_fn : 0.;
  bridged_i = bridged_j = -1;
  std::vector<LAMMPS_NS::ComputeContactForces *> &r = registry();
  for (size_t k = 0; k < r.size(); ++k)
    r[k]->add_pair(p, i, j, nlocal, newton_pair, fx, fy, fz, delx, dely, delz, bridged, liquid_fn);
}
}  // namespace tally
}  // namespace agglo
