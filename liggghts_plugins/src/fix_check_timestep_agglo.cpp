#include <mpi.h>
#include "fix_check_timestep_agglo.h"

#include "agglo_parse.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fix_insert_stream.h"  // must precede pair_gran_base.h (as in agglo_register.cpp)
#include "granular_pair_style.h"
#include "contact_models.h"
#include "agglo_combinations.h"  // the project's models (their timestepLimits)

#include "agglo_limits_stock.h"
#include "agglo_restart_settings.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_bond_bpm.h"
#include "fix_property_global.h"
#include "fix_stokes_flow.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
const char *CALLER = "fix check/timestep/agglo";

// each contact model's limits, by the name its style gives it (the stock ones: agglo_limits_stock.h)
typedef void (*LimitsOf)(const agglo::limits::Deck &, const agglo::limits::Pair &, const agglo::limits::Add &);
struct ModelLimits {
  const char *name;
  LimitsOf limits;
};
const ModelLimits NORMAL_LIMITS[] = {
    {"hertz", &agglo::limits::hertzHookeLimits},
    {"hooke", &agglo::limits::hertzHookeLimits},
    {"hooke/stiffness", &agglo::limits::hookeStiffnessLimits},
#define NORMAL_MODEL(ID, NAME, CONST) {#NAME, &LIGGGHTS::ContactModels::NormalModel<LIGGGHTS::ContactModels::ID>::timestepLimits},
#include "agglo_style_normal_model.h"
#undef NORMAL_MODEL
};
const ModelLimits COHESION_LIMITS[] = {
#define COHESION_MODEL(ID, NAME, CONST) \
  {#NAME, &LIGGGHTS::ContactModels::CohesionModel<LIGGGHTS::ContactModels::ID>::timestepLimits},
#include "agglo_style_cohesion_model.h"
#undef COHESION_MODEL
};

template <size_t N>
LimitsOf limitsOf(const ModelLimits (&table)[N], const std::string &name) {
  for (size_t k = 0; k < N; ++k)
    if (name == table[k].name) return table[k].limits;
  return 0;
}

std::string typePair(int i, int j) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "types %d-%d", i, j);
  return buf;
}
}  // namespace

FixCheckTimestepAgglo::FixCheckTimestepAgglo(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), fraction_(0.2), vmax_(-1.), error_(true) {
  char msg[256];
  for (int a = 3; a < narg; a += 2) {
    if (a + 1 >= narg) {
      std::snprintf(msg, sizeof msg, "%s: keyword %s needs a value", CALLER, arg[a]);
      error->all(FLERR, msg);
    }
    if (agglo::repeatsKeyword(arg, 3, a)) {
      std::snprintf(msg, sizeof msg, "%s: keyword %s is given twice", CALLER, arg[a]);
      error->all(FLERR, msg);
    }
    if (std::strcmp(arg[a], "fraction") == 0) {
      if (!agglo::parseFinite(arg[a + 1], fraction_)) fraction_ = -1.;
      if (!(fraction_ > 0. && fraction_ <= 1.)) {
        std::snprintf(msg, sizeof msg, "%s: fraction %s is not allowed (a number, 0 < fraction <= 1)", CALLER,
                      arg[a + 1]);
        error->all(FLERR, msg);
      }
    } else if (std::strcmp(arg[a], "error") == 0) {
      if (std::strcmp(arg[a + 1], "yes") && std::strcmp(arg[a + 1], "no")) {
        std::snprintf(msg, sizeof msg, "%s: error %s is not allowed (yes or no)", CALLER, arg[a + 1]);
        error->all(FLERR, msg);
      }
      error_ = std::strcmp(arg[a + 1], "yes") == 0;
    } else if (std::strcmp(arg[a], "vmax") == 0) {
      if (!agglo::parseFinite(arg[a + 1], vmax_)) vmax_ = -1.;
      if (!(vmax_ > 0.)) {
        std::snprintf(msg, sizeof msg, "%s: vmax %s is not allowed (a finite speed > 0 m/s)", CALLER, arg[a + 1]);
        error->all(FLERR, msg);
      }
    } else {
      std::snprintf(msg, sizeof msg, "%s: unknown keyword %s (allowed: fraction, error, vmax)", CALLER, arg[a]);
      error->all(FLERR, msg);
    }
  }
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
  values_[0] = values_[1] = values_[2] = 0.;
}

int FixCheckTimestepAgglo::setmask() { return 0; }

void FixCheckTimestepAgglo::add(const std::string &mechanism, const std::string &where, double dt, bool resolution) {
  if (!(dt > 0.) || !std::isfinite(dt)) return;
  Limit l;
  l.mechanism = mechanism;
  l.where = where;
  l.dt = dt;
  l.resolution = resolution;
  limits_.push_back(l);
}

void FixCheckTimestepAgglo::collect() {
  limits_.clear();
  const int ntypes = atom->ntypes;
  const int nlocal = atom->nlocal;
  // the smallest sphere and the lightest mass of each type in the group
  std::vector<double> rmin(ntypes + 1, HUGE_VAL), mmin(ntypes + 1, HUGE_VAL), rho(ntypes + 1, HUGE_VAL);
  double vloc = 0.;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int t = atom->type[i];
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
    const double r = atom->radius ? atom->radius[i] : 0.;
    rmin[t] = std::min(rmin[t], r);
    mmin[t] = std::min(mmin[t], m);
    if (r > 0.) rho[t] = std::min(rho[t], m / (4. / 3. * M_PI * r * r * r));
    const double *v = atom->v[i];
    vloc = std::max(vloc, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  std::vector<double> buf(ntypes + 1);
  MPI_Allreduce(&rmin[0], &buf[0], ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  rmin = buf;
  MPI_Allreduce(&mmin[0], &buf[0], ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  mmin = buf;
  MPI_Allreduce(&rho[0], &buf[0], ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  rho = buf;
  double vall = 0.;
  MPI_Allreduce(&vloc, &vall, 1, MPI_DOUBLE, MPI_MAX, world);
  const double vimpact = vmax_ >= 0. ? vmax_ : 2. * vall;
  std::vector<char> present(ntypes + 1, 0);
  for (int t = 1; t <= ntypes; ++t) present[t] = rmin[t] < HUGE_VAL && mmin[t] > 0.;

  // properties: NULL when the deck does not define them
  const int nt = ntypes;
  Modify *mod = modify;
  const auto prop = [mod](const char *name, const char *kind, int n1, int n2) {
    return static_cast<FixPropertyGlobal *>(mod->find_fix_property(name, "property/global", kind, n1, n2, CALLER, false));
  };
  agglo::limits::Deck d;
  d.vimpact = vimpact;
  d.E = prop("youngsModulus", "peratomtype", nt, 0);
  d.nu = prop("poissonsRatio", "peratomtype", nt, 0);
  d.rest = prop("coefficientRestitution", "peratomtypepair", nt, nt);
  d.kn = prop("kn", "peratomtypepair", nt, nt);
  d.kt = prop("kt", "peratomtypepair", nt, nt);
  d.gtabs = prop("gammat_abs", "peratomtypepair", nt, nt);
  d.gt = prop("gammat", "peratomtypepair", nt, nt);
  d.gnabs = prop("gamman_abs", "peratomtypepair", nt, nt);
  d.gn = prop("gamman", "peratomtypepair", nt, nt);
  d.vchar = prop("characteristicVelocity", "scalar", 0, 0);
  d.softA = prop("softcorePrefactor", "peratomtypepair", nt, nt);
  d.gamma = prop("surfaceTension", "scalar", 0, 0);
  d.theta = prop("bridgeContactAngle", "scalar", 0, 0);
  d.vb = prop("bridgeVolume", "scalar", 0, 0);
  d.eta = prop("fluidViscosity", "scalar", 0, 0);
  d.delta0 = prop("lubricationRoughness", "scalar", 0, 0);
  d.cdecay = prop("capillaryDecayPrefactor", "scalar", 0, 0);
  d.wet = prop("wetTypes", "peratomtype", nt, 0);
  d.hamS = prop("hamakerConstant", "scalar", 0, 0);
  d.hamP = d.hamS ? 0 : prop("hamakerConstant", "peratomtypepair", nt, nt);
  d.h0 = prop("vdwMinSeparation", "scalar", 0, 0);

  // the pair style's models, from its arguments
  Pair *pair = force->pair_match("gran", 0);
  const std::vector<std::string> *args = pair ? agglo::restart::settings_of(pair) : 0;
  if (args)
    for (size_t a = 0; a + 1 < args->size(); ++a) {
      const std::string &k = (*args)[a], &v = (*args)[a + 1];
      if (k == "model") d.normal = v;
      if (k == "cohesion") d.cohesion = v;
      if (k == "lubrication") d.lubrication = v;
      if (k == "absolute_damping") d.absolute = (v == "on" || v == "yes");
      if (k == "tangential") d.tangential = v;
      if (k == "tangential_damping") d.tdamping = !(v == "off" || v == "no");
      if (k == "ktToKnUser") d.kt27 = (v == "on" || v == "yes");
    }
  // the models carry their limits (agglo_limits.h)
  const LimitsOf normalLimits = limitsOf(NORMAL_LIMITS, d.normal);
  const LimitsOf cohesionLimits = limitsOf(COHESION_LIMITS, d.cohesion);

  for (int i = 1; i <= ntypes; ++i) {
    if (!present[i]) continue;
    if (rho[i] < HUGE_VAL) {
      char w[64];
      std::snprintf(w, sizeof w, "type %d", i);
      add("Rayleigh time (resolution)", w, agglo::limits::rayleighTime(d, i, rmin[i], rho[i]), true);
    }
    for (int j = i; j <= ntypes; ++j) {
      if (!present[j]) continue;
      agglo::limits::Pair p;
      p.i = i;
      p.j = j;
      p.ri = rmin[i];
      p.rj = rmin[j];
      p.ms = mmin[i] * mmin[j] / (mmin[i] + mmin[j]);
      p.Rs = p.ri * p.rj / (p.ri + p.rj);
      p.sticks = d.tangential.compare(0, 7, "history") == 0;
      const std::string where = typePair(i, j);
      const agglo::limits::Add addHere = [this, &where](const std::string &mechanism, double dt, bool resolution) {
        add(mechanism, where, dt, resolution);
      };
      if (normalLimits) normalLimits(d, p, addHere);
      if (cohesionLimits) cohesionLimits(d, p, addHere);
    }
  }
  // fixes
  for (int f = 0; f < modify->nfix; ++f) {
    Fix *fix = modify->fix[f];
    if (std::strcmp(fix->style, "stokes/flow") == 0) {
      FixStokesFlow *s = static_cast<FixStokesFlow *>(fix);
      if (s->explicitDrag() && s->relaxTimeMin() > 0.) add("drag explicit 2 m/(k pi eta R)", std::string("fix ") + fix->id, 2. * s->relaxTimeMin());
    } else if (std::strcmp(fix->style, "bond/bpm") == 0) {
      const double w2 = static_cast<FixBondBPM *>(fix)->omegaSquaredBound();
      if (w2 > 0.) add("bonds (sum of bond eigenvalues)", std::string("fix ") + fix->id, 2. / std::sqrt(w2));
    }
  }
}

void FixCheckTimestepAgglo::setup(int) {
  collect();
  const double dt = update->dt;
  int lim = -1;
  for (size_t k = 0; k < limits_.size(); ++k)
    if (lim < 0 || limits_[k].dt < limits_[lim].dt) lim = static_cast<int>(k);
  values_[0] = lim >= 0 ? fraction_ * limits_[lim].dt : 0.;
  values_[1] = lim >= 0 ? dt / limits_[lim].dt : 0.;
  values_[2] = lim >= 0 ? limits_[lim].dt : 0.;
  if (comm->me == 0) {
    FILE *out[2] = {screen, logfile};
    for (int o = 0; o < 2; ++o) {
      if (!out[o]) continue;
      std::fprintf(out[o], "%s %s: dt = %g s\n", CALLER, id, dt);
      std::fprintf(out[o], "  %-46s %-12s %12s %9s\n", "mechanism", "where", "limit [s]", "dt/limit");
      for (size_t k = 0; k < limits_.size(); ++k)
        std::fprintf(out[o], "  %-46s %-12s %12.4g %9.3g%s\n", limits_[k].mechanism.c_str(), limits_[k].where.c_str(),
                     limits_[k].dt, dt / limits_[k].dt, static_cast<int>(k) == lim ? "  <- limiting" : "");
      if (lim < 0)
        std::fprintf(out[o], "  no mechanism with a time-step limit found\n");
      else
        std::fprintf(out[o], "  limiting: %s (%s); recommended dt <= %g x limit = %.4g s\n",
                     limits_[lim].mechanism.c_str(), limits_[lim].where.c_str(), fraction_, values_[0]);
    }
  }
  if (lim < 0) return;
  char msg[512];
  // error mode: dt above any stability limit stops the run, naming the lowest
  // such limit (resolution rows, such as the Rayleigh time, only warn)
  int worst = -1;
  for (size_t k = 0; k < limits_.size(); ++k)
    if (!limits_[k].resolution && dt > limits_[k].dt && (worst < 0 || limits_[k].dt < limits_[worst].dt))
      worst = static_cast<int>(k);
  if (error_ && worst >= 0) {
    const Limit &W = limits_[worst];
    std::snprintf(msg, sizeof msg, "%s: dt = %g s is above the stability limit of %s (%s): %g s; recommended %g s",
                  CALLER, dt, W.mechanism.c_str(), W.where.c_str(), W.dt, values_[0]);
    error->all(FLERR, msg);
  }
  const Limit &L = limits_[lim];
  if (dt > L.dt) {
    std::snprintf(msg, sizeof msg, "%s: dt = %g s is above the limit of %s (%s): %g s; recommended %g s", CALLER, dt,
                  L.mechanism.c_str(), L.where.c_str(), L.dt, values_[0]);
    if (comm->me == 0) error->warning(FLERR, msg);
  } else if (dt > values_[0]) {
    std::snprintf(msg, sizeof msg, "%s: dt = %g s is %.3g of the limit of %s (%s), above the fraction %g; recommended %g s",
                  CALLER, dt, dt / L.dt, L.mechanism.c_str(), L.where.c_str(), fraction_, values_[0]);
    if (comm->me == 0) error->warning(FLERR, msg);
  }
}

double FixCheckTimestepAgglo::compute_vector(int n) { return n >= 0 && n < 3 ? values_[n] : 0.; }
