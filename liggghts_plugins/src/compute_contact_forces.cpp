#include <mpi.h>
#include "compute_contact_forces.h"

#include "agglo_parse.h"
#include "agglo_tally.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;

ComputeContactForces::ComputeContactForces(LAMMPS *lmp, int &iarg, int narg, char **arg)
    : Compute(lmp, iarg, narg, arg), select_(TOUCHING), force_(TOTAL), part_(BOTH), pair_(0), pass_step_(-1) {
  // keyword value pairs, each at most once, each value one of a list
  struct Keyword {
    const char *name;
    int *target;
    const char *const *values;
    int nvalues;
    const char *help;
  };
  static const char *const contacts[] = {"touching", "all", "bridged"};
  static const char *const forces[] = {"total", "liquid"};
  static const char *const parts[] = {"both", "compressive", "tensile"};
  Keyword keywords[] = {
      {"contacts", &select_, contacts, 3,
       "touching: overlapping spheres only, all: every pair with a force, bridged: the pairs with a capillary bridge"},
      {"force", &force_, forces, 2,
       "total: the pair's whole force, liquid: the capillary bridge's own force (capillary + lubrication)"},
      {"part", &part_, parts, 3,
       "both: every pair counted, compressive: pairs with f_n > 0 only, tensile: pairs with f_n < 0 only"},
  };
  const int nkeywords = sizeof(keywords) / sizeof(keywords[0]);
  char msg[400];
  const int first = iarg;
  while (iarg < narg) {
    int k = 0;
    while (k < nkeywords && std::strcmp(arg[iarg], keywords[k].name) != 0) ++k;
    if (k == nkeywords) {
      std::snprintf(msg, sizeof(msg),
                    "compute contact/forces: unknown keyword '%s' (allowed: contacts touching|all|bridged, "
                    "force total|liquid, part both|compressive|tensile)",
                    arg[iarg]);
      error->all(FLERR, msg);
    }
    const Keyword &kw = keywords[k];
    if (agglo::repeatsKeyword(arg, first, iarg)) {
      std::snprintf(msg, sizeof(msg), "compute contact/forces: keyword '%s' is given twice", kw.name);
      error->all(FLERR, msg);
    }
    if (iarg + 1 >= narg) {
      std::snprintf(msg, sizeof(msg), "compute contact/forces: keyword '%s' needs a value (%s)", kw.name, kw.help);
      error->all(FLERR, msg);
    }
    int v = 0;
    while (v < kw.nvalues && std::strcmp(arg[iarg + 1], kw.values[v]) != 0) ++v;
    if (v == kw.nvalues) {
      std::snprintf(msg, sizeof(msg), "compute contact/forces: %s '%s' is not allowed (%s)", kw.name, arg[iarg + 1],
                    kw.help);
      error->all(FLERR, msg);
    }
    *kw.target = v;
    iarg += 2;
  }
  vector_flag = 1;
  size_vector = NV;
  extvector = -1;
  for (int k = 0; k < NV; ++k) extlist_[k] = 1;
  extlist_[1] = extlist_[2] = extlist_[3] = extlist_[11] = 0;  // the means
  extlist = extlist_;
  vector = values_;
  timeflag = 1;  // matchstep: the virial is computed on the steps the compute is wanted
  pressflag = 1;
  for (int k = 0; k < NV; ++k) sums_[k] = values_[k] = 0.;
  agglo::tally::add(this);
}

ComputeContactForces::~ComputeContactForces() {
  agglo::tally::remove(this);
  extlist = 0;  // not owned by Compute
}

void ComputeContactForces::init() {
  pair_ = force->pair_match("gran", 0);
  if (!pair_)
    error->all(FLERR, "compute contact/forces: needs pair_style gran (it reads the pair forces of its force pass)");
  if (!atom->radius_flag) error->all(FLERR, "compute contact/forces: needs atoms with a radius (atom_style granular)");
  if ((select_ == BRIDGED || force_ == LIQUID) && !agglo::tally::any_bridge_model() && comm->me == 0)
    error->warning(FLERR, "compute contact/forces: contacts bridged or force liquid, but no bridge model is active (cohesion "
                          "richefeu/capillary/viscous with wet types and gamma_s or eta > 0, or constant/capillary "
                          "with wet types and sigma > 0): it counts no pair");
}

void ComputeContactForces::begin_pass(const void *pair) {
  if (pair != pair_) return;
  pass_step_ = update->ntimestep;
  for (int k = 0; k < NV; ++k) sums_[k] = 0.;
}

void ComputeContactForces::add_pair(const void *pair, int i, int j, int nlocal, int newton_pair, double fx,
                                    double fy, double fz, double delx, double dely, double delz,
                                    bool bridged, double liquid_fn) {
  if (pair != pair_) return;
  const int *mask = atom->mask;
  if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) return;
  const double l = std::sqrt(delx * delx + dely * dely + delz * delz);
  if (l <= 0.) return;
  if (select_ == TOUCHING && l >= atom->radius[i] + atom->radius[j]) return;
  if (select_ == BRIDGED && !bridged) return;
  // force liquid: the bridge's own normal force; a pair without a bridge has none
  if (force_ == LIQUID && !bridged) return;
  const double nx = delx / l, ny = dely / l, nz = delz / l;
  if (force_ == LIQUID) {
    fx = liquid_fn * nx;
    fy = liquid_fn * ny;
    fz = liquid_fn * nz;
  }
  const double fn = fx * nx + fy * ny + fz * nz;
  if ((part_ == COMPRESSIVE && !(fn > 0.)) || (part_ == TENSILE && !(fn < 0.))) return;
  // newton off: a pair with a ghost is computed on both ranks, each counts half
  const double w = (newton_pair || j < nlocal) ? 1. : 0.5;
  const double tx = fx - fn * nx, ty = fy - fn * ny, tz = fz - fn * nz;
  sums_[0] += w;
  sums_[1] += w * fn;
  sums_[2] += w * std::sqrt(tx * tx + ty * ty + tz * tz);
  sums_[3] += w * l;
  sums_[4] += w * fn * l;
  sums_[5] += w * delx * fx;
  sums_[6] += w * dely * fy;
  sums_[7] += w * delz * fz;
  sums_[8] += w * delx * fy;
  sums_[9] += w * delx * fz;
  sums_[10] += w * dely * fz;
  // relative normal speed (v_i - v_j).n with the velocities the force pass sees (half a step
  // ahead of the positions in velocity Verlet): zero for any rigid motion of the pair
  const double *vi = atom->v[i], *vj = atom->v[j];
  sums_[11] += w * std::fabs((vi[0] - vj[0]) * nx + (vi[1] - vj[1]) * ny + (vi[2] - vj[2]) * nz);
}

void ComputeContactForces::compute_vector() {
  invoked_vector = update->ntimestep;
  if (pass_step_ != update->ntimestep) {
    char msg[320];
    std::snprintf(msg, sizeof(msg),
                  "compute %s contact/forces: no force pass with the virial on step " BIGINT_FORMAT
                  " (last on " BIGINT_FORMAT "); use the compute through thermo, fix print or fix ave/time, "
                  "which request it for their steps",
                  id, update->ntimestep, pass_step_);
    error->all(FLERR, msg);
  }
  double all[NV];
  MPI_Allreduce(sums_, all, NV, MPI_DOUBLE, MPI_SUM, world);
  values_[0] = all[0];
  for (int k = 1; k < 4; ++k) values_[k] = all[0] > 0. ? all[k] / all[0] : 0.;
  for (int k = 4; k < 11; ++k) values_[k] = all[k];
  values_[11] = all[0] > 0. ? all[11] / all[0] : 0.;
}
