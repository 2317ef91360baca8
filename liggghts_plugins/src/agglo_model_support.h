/* agglo: pieces every project cohesion model needs, in one place.
 *
 * - addNormalForce: a force along the line of centres, +Fn on i, -Fn on j;
 * - scalarProperty: a 'fix property/global NAME scalar' with its range
 *   checked, errors naming the property, its value and what is allowed;
 * - readTypeFlags: a 'peratomtype' 0/1 flag per atom type (wetTypes);
 * - minRadiusOfTypes: the smallest radius of the flagged types (all ranks),
 *   for the contact-distance factor;
 * - bridgeCountsFix / countPair: the per-atom bridge counters read by
 *   compute bridges/atom ([0] now, [1] lost, [2] previous step).
 */
#ifndef AGGLO_MODEL_SUPPORT_H
#define AGGLO_MODEL_SUPPORT_H

// a per-pair function called from two places that the compiler would
// otherwise keep out of line (a call with eight arguments per bridge)
#if defined(__GNUC__)
#define AGGLO_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define AGGLO_ALWAYS_INLINE inline
#endif
// the rare branches of a per-pair function, kept out of the pair loop so that
// its common path stays small enough to be inlined whole
#if defined(__GNUC__)
#define AGGLO_COLD __attribute__((noinline, cold))
#else
#define AGGLO_COLD
#endif

#include <mpi.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "atom.h"
#include "contact_models.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "lammps.h"
#include "modify.h"
#include "output.h"
#include "comm.h"
#include "agglo_access.h"

namespace agglo {

/* A deck that keeps LIGGGHTS' default `thermo_modify lost ignore` loses the
 * atoms of an unstable run without a word (they leave a fixed box and the
 * run ends "fine"): one warning per LAMMPS instance, from the first project
 * model or fix that initialises, saying how to switch it. */
inline void warnLostAtoms(LAMMPS_NS::LAMMPS *lmp, const char *caller) {
  static LAMMPS_NS::LAMMPS *warned = 0;
  if (warned == lmp || agglo::access::lost_is_error(lmp->output)) return;
  warned = lmp;
  if (lmp->comm->me != 0) return;
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "%s: atoms that leave the box are dropped without an error (LIGGGHTS' default thermo_modify lost "
                "ignore), so an unstable run can end without a word; add 'thermo_modify lost error' after the "
                "thermo_style line",
                caller);
  lmp->error->warning(FLERR, msg);
}

inline void addNormalForce(double Fn, const double *en, LIGGGHTS::ContactModels::ForceData &i_forces,
                           LIGGGHTS::ContactModels::ForceData &j_forces) {
  const double fx = Fn * en[0], fy = Fn * en[1], fz = Fn * en[2];
  i_forces.delta_F[0] += fx;
  i_forces.delta_F[1] += fy;
  i_forces.delta_F[2] += fz;
  j_forces.delta_F[0] -= fx;
  j_forces.delta_F[1] -= fy;
  j_forces.delta_F[2] -= fz;
}

/* A 'fix property/global NAME' in a style other than the one a model reads
 * is not found by stock LIGGGHTS' lookup, so a model would take its default
 * or stop with "no such fix": name the style given and the one required.
 * wanted: "scalar", "vector" (also peratomtype) or "matrix" (also peratomtypepair). */
inline void requireStyle(LAMMPS_NS::LAMMPS *lmp, const char *caller, const char *name, const char *wanted) {
  static const char *const kinds[3] = {"scalar", "vector", "matrix"};
  static const char *const shown[3] = {"a scalar", "a vector (vector or peratomtype)",
                                       "a matrix (matrix or peratomtypepair)"};
  for (int k = 0; k < 3; ++k) {
    if (std::strcmp(kinds[k], wanted) == 0) continue;
    if (lmp->modify->find_fix_property(name, "property/global", kinds[k], 0, 0, caller, false)) {
      char msg[512];
      const char *need = std::strcmp(wanted, "scalar") == 0
                             ? "scalar"
                             : (std::strcmp(wanted, "vector") == 0 ? "vector or peratomtype" : "matrix or peratomtypepair");
      snprintf(msg, sizeof msg, "%s: property %s is given as %s, but must be given as '%s' (fix ID all property/global %s %s ...)",
               caller, name, shown[k], need, name, need);
      lmp->error->all(FLERR, msg);
    }
  }
}

/* value of 'fix ID all property/global NAME scalar V', checked against
 * lo (inclusive or not) and hi (inclusive or not); NaN is never allowed */
inline double scalarProperty(LAMMPS_NS::LAMMPS *lmp, const char *caller, const char *name, const char *meaning,
                             double lo, double hi, bool lo_incl, bool hi_incl, const char *allowed) {
  LAMMPS_NS::FixPropertyGlobal *fix = static_cast<LAMMPS_NS::FixPropertyGlobal *>(
      lmp->modify->find_fix_property(name, "property/global", "scalar", 0, 0, caller, false));
  char msg[512];
  if (!fix) {
    requireStyle(lmp, caller, name, "scalar");
    snprintf(msg, sizeof msg,
             "%s needs 'fix ID all property/global %s scalar <value>' (%s, allowed %s); no such fix is defined", caller,
             name, meaning, allowed);
    lmp->error->all(FLERR, msg);
  }
  const double value = fix->compute_scalar();
  const bool ok = (lo_incl ? value >= lo : value > lo) && (hi_incl ? value <= hi : value < hi) && value == value;
  if (!ok) {
    snprintf(msg, sizeof msg, "%s: property %s = %g is not allowed (%s must be %s)", caller, name, value, meaning,
             allowed);
    lmp->error->all(FLERR, msg);
  }
  return value;
}

/* 0/1 flag per atom type from 'fix property/global NAME peratomtype ...'
 * (index = type, [0] unused); without the fix: an error when required,
 * else every type flagged 1 */
inline std::vector<char> readTypeFlags(LAMMPS_NS::LAMMPS *lmp, const char *caller, const char *name, bool required) {
  char msg[512];
  const int ntypes = lmp->atom->ntypes;
  std::vector<char> flags(ntypes + 1, 1);
  flags[0] = 0;
  LAMMPS_NS::FixPropertyGlobal *fix = static_cast<LAMMPS_NS::FixPropertyGlobal *>(
      lmp->modify->find_fix_property(name, "property/global", "peratomtype", 0, 0, caller, false));
  if (!fix) {
    requireStyle(lmp, caller, name, "vector");
    if (!required) return flags;
    snprintf(msg, sizeof msg,
             "%s needs 'fix ID all property/global %s peratomtype <w1> ... <w%d>' (one 0/1 flag per atom type, 1 = "
             "wet); no such fix is defined",
             caller, name, ntypes);
    lmp->error->all(FLERR, msg);
  }
  if (fix->size_vector != ntypes) {
    snprintf(msg, sizeof msg, "%s: property %s has %d values, but there are %d atom types (need one 0/1 flag per type)",
             caller, name, fix->size_vector, ntypes);
    lmp->error->all(FLERR, msg);
  }
  for (int t = 1; t <= ntypes; ++t) {
    const double w = fix->compute_vector(t - 1);
    if (w != 0. && w != 1.) {
      snprintf(msg, sizeof msg, "%s: property %s value %g for atom type %d is not allowed (must be 0 = dry or 1 = wet)",
               caller, name, w, t);
      lmp->error->all(FLERR, msg);
    }
    flags[t] = w == 1.;
  }
  return flags;
}

/* largest radius of the atoms whose type is flagged, over all ranks; 0 if none */
inline double maxRadiusOfTypes(LAMMPS_NS::LAMMPS *lmp, const std::vector<char> &flagged) {
  double rmax = 0.;
  LAMMPS_NS::Atom *atom = lmp->atom;
  for (int k = 0; k < atom->nlocal; ++k)
    if (flagged[atom->type[k]] && atom->radius[k] > rmax) rmax = atom->radius[k];
  double all = rmax;
  MPI_Allreduce(&rmax, &all, 1, MPI_DOUBLE, MPI_MAX, lmp->world);
  return all;
}

/* A length of a model that physics bounds by the particles (a rupture distance, a cut-off, a
 * roughness): an error naming the property, its value, the length it sets and the bound. */
inline void requireLengthBelow(LAMMPS_NS::LAMMPS *lmp, const char *caller, const char *name, double value,
                               const char *length, double L, const char *bound, double B) {
  if (!(L > B)) return;
  char msg[640];
  snprintf(msg, sizeof msg, "%s: property %s = %g is not allowed: %s = %g m exceeds %s = %g m", caller, name, value,
           length, L, bound, B);
  lmp->error->all(FLERR, msg);
}

/* smallest radius of the atoms whose type is flagged, over all ranks; 0 if none */
inline double minRadiusOfTypes(LAMMPS_NS::LAMMPS *lmp, const std::vector<char> &flagged) {
  double rmin = HUGE_VAL;
  LAMMPS_NS::Atom *atom = lmp->atom;
  for (int k = 0; k < atom->nlocal; ++k)
    if (flagged[atom->type[k]] && atom->radius[k] < rmin) rmin = atom->radius[k];
  double all = rmin;
  MPI_Allreduce(&rmin, &all, 1, MPI_DOUBLE, MPI_MIN, lmp->world);
  return all < HUGE_VAL ? all : 0.;
}

/* the per-atom counters [bridges now, lost since start, bridges at the
 * previous step]; they migrate with the atoms and go into restart files.
 * When the fix is (re)created after read_restart, LIGGGHTS restores its
 * values from the restart file. */
inline LAMMPS_NS::FixPropertyAtom *bridgeCountsFix(LAMMPS_NS::LAMMPS *lmp, const char *caller) {
  LAMMPS_NS::Fix *existing = lmp->modify->find_fix_id("agglo_bridge_counts");
  LAMMPS_NS::FixPropertyAtom *fix = existing && std::strcmp(existing->style, "property/atom") == 0
                                        ? static_cast<LAMMPS_NS::FixPropertyAtom *>(existing)
                                        : 0;
  if (!fix) {
    const char *fixarg[11] = {"agglo_bridge_counts", "all", "property/atom", "agglo_bridge_counts", "vector",
                              "yes", "yes", "no", "0", "0", "0"};
    fix = lmp->modify->add_fix_property_atom(11, const_cast<char **>(fixarg), caller);
    // the counters start at 0 anyway; without this the first run's setup
    // would reset them after the setup force pass has filled them
    fix->just_created = 0;
  }
  return fix;
}

/* When the per-atom bridge counts are made (compute_bridges_atom.cpp): a
 * model that counts only where they are read asks whether a compute
 * bridges/atom will be invoked at a step (the steps its outputs announce,
 * LAMMPS' addstep/matchstep), and marks the steps it did not count, so that
 * the compute refuses to report counts of another step. */
namespace bridges {
bool wanted_at(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::bigint step);
void counted_at(LAMMPS_NS::bigint step);
void skipped_at(LAMMPS_NS::bigint step);
// the step of the last pass that skipped the counts, if no later pass of that step counted them (else -1)
LAMMPS_NS::bigint stale_step();
}  // namespace bridges

/* one more count in column col for each local atom of the pair (newton off:
 * a pair with a ghost j is computed on both ranks, each counts its own atom) */
inline void countPair(LAMMPS_NS::FixPropertyAtom *fix, int col, int i, int j, int nlocal) {
  double **c = fix->array_atom;
  if (i < nlocal) c[i][col] += 1.;
  if (j < nlocal) c[j][col] += 1.;
}

}  // namespace agglo

#endif
