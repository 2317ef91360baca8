#include <mpi.h>
#include "fix_check_timestep_agglo.h"

#include "agglo_parse.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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

// the explicit (velocity Verlet) limit of a damped linear oscillator
double dampedLimit(double m, double k, double zeta) {
  if (!(m > 0.) || !(k > 0.)) return HUGE_VAL;
  return 2. * std::sqrt(m / k) * (std::sqrt(1. + zeta * zeta) - zeta);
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
  FixPropertyGlobal *E = prop("youngsModulus", "peratomtype", nt, 0);
  FixPropertyGlobal *nu = prop("poissonsRatio", "peratomtype", nt, 0);
  FixPropertyGlobal *rest = prop("coefficientRestitution", "peratomtypepair", nt, nt);
  FixPropertyGlobal *kn = prop("kn", "peratomtypepair", nt, nt);
  FixPropertyGlobal *ktp = prop("kt", "peratomtypepair", nt, nt);
  FixPropertyGlobal *gtabs = prop("gammat_abs", "peratomtypepair", nt, nt);
  FixPropertyGlobal *gt = prop("gammat", "peratomtypepair", nt, nt);
  FixPropertyGlobal *gnabs = prop("gamman_abs", "peratomtypepair", nt, nt);
  FixPropertyGlobal *gn = prop("gamman", "peratomtypepair", nt, nt);
  FixPropertyGlobal *vchar = prop("characteristicVelocity", "scalar", 0, 0);
  FixPropertyGlobal *softA = prop("softcorePrefactor", "peratomtypepair", nt, nt);
  FixPropertyGlobal *gamma = prop("surfaceTension", "scalar", 0, 0);
  FixPropertyGlobal *theta = prop("bridgeContactAngle", "scalar", 0, 0);
  FixPropertyGlobal *vb = prop("bridgeVolume", "scalar", 0, 0);
  FixPropertyGlobal *eta = prop("fluidViscosity", "scalar", 0, 0);
  FixPropertyGlobal *delta0 = prop("lubricationRoughness", "scalar", 0, 0);
  FixPropertyGlobal *cdecay = prop("capillaryDecayPrefactor", "scalar", 0, 0);
  FixPropertyGlobal *wet = prop("wetTypes", "peratomtype", nt, 0);
  FixPropertyGlobal *hamS = prop("hamakerConstant", "scalar", 0, 0);
  FixPropertyGlobal *hamP =
      hamS ? 0 : prop("hamakerConstant", "peratomtypepair", nt, nt);
  FixPropertyGlobal *h0 = prop("vdwMinSeparation", "scalar", 0, 0);

  // the pair style's models, from its arguments
  std::string normal, tangential = "no_history", cohesion = "off", lubrication = "explicit";
  bool absolute = false, tdamping = true, kt27 = false;
  Pair *pair = force->pair_match("gran", 0);
  const std::vector<std::string> *args = pair ? agglo::restart::settings_of(pair) : 0;
  if (args)
    for (size_t a = 0; a + 1 < args->size(); ++a) {
      const std::string &k = (*args)[a], &v = (*args)[a + 1];
      if (k == "model") normal = v;
      if (k == "cohesion") cohesion = v;
      if (k == "lubrication") lubrication = v;
      if (k == "absolute_damping") absolute = (v == "on" || v == "yes");
      if (k == "tangential") tangential = v;
      if (k == "tangential_damping") tdamping = !(v == "off" || v == "no");
      if (k == "ktToKnUser") kt27 = (v == "on" || v == "yes");
    }

  for (int i = 1; i <= ntypes; ++i) {
    if (!present[i]) continue;
    if (E && nu && rho[i] < HUGE_VAL) {
      const double G = E->compute_vector(i - 1) / (2. * (1. + nu->compute_vector(i - 1)));
      const double tR = M_PI * rmin[i] * std::sqrt(rho[i] / G) / (0.1631 * nu->compute_vector(i - 1) + 0.8766);
      char w[64];
      std::snprintf(w, sizeof w, "type %d", i);
      if (normal == "hertz" || normal == "hooke") add("Rayleigh time (resolution)", w, tR, true);
    }
    for (int j = i; j <= ntypes; ++j) {
      if (!present[j]) continue;
      const double ri = rmin[i], rj = rmin[j];
      const double ms = mmin[i] * mmin[j] / (mmin[i] + mmin[j]);
      const double Rs = ri * rj / (ri + rj);
      const std::string where = typePair(i, j);
      // the tangential spring-dashpot at a sticking contact acts on the
      // relative velocity of the contact points, whose mass includes the
      // rotation of both spheres (I = 2/5 m R^2): m_t = m* / (1 + 5/2)
      const bool sticks = tangential.compare(0, 7, "history") == 0;
      const double mt = ms / 3.5;
      const auto tangentialLimit = [mt](double k, double c) {
        return k > 0. ? dampedLimit(mt, k, c / (2. * std::sqrt(k * mt))) : (c > 0. ? 2. * mt / c : HUGE_VAL);
      };
      // contact
      if ((normal == "hertz" || normal == "hooke") && E && nu) {
        const double Ei = E->compute_vector(i - 1), Ej = E->compute_vector(j - 1);
        const double ni = nu->compute_vector(i - 1), nj = nu->compute_vector(j - 1);
        const double Es = 1. / ((1. - ni * ni) / Ei + (1. - nj * nj) / Ej);
        double zeta = 0.;
        if (rest) {
          const double e = rest->compute_array(i - 1, j - 1);
          const double b = e > 0. ? std::fabs(std::log(e)) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI) : 1.;
          zeta = normal == "hertz" ? std::sqrt(5. / 6.) * b : b;
        }
        if (normal == "hertz" && vimpact > 0.) {
          const double dmax = std::pow(15. * ms * vimpact * vimpact / (16. * Es * std::sqrt(Rs)), 0.4);
          const double k = 2. * Es * std::sqrt(Rs * dmax);
          char m[96];
          std::snprintf(m, sizeof m, "contact hertz (impact %.3g m/s)", vimpact);
          add(m, where, dampedLimit(ms, k, zeta));
          if (sticks) {
            // St = 8 G* sqrt(R* delta), gamma_t = 2 sqrt(5/6) beta sqrt(St m*)
            const double Gs = 1. / (2. * (2. - ni) * (1. + ni) / Ei + 2. * (2. - nj) * (1. + nj) / Ej);
            const double St = 8. * Gs * std::sqrt(Rs * dmax);
            std::snprintf(m, sizeof m, "contact hertz tangential (impact %.3g m/s)", vimpact);
            add(m, where, tangentialLimit(St, tdamping ? 2. * zeta * std::sqrt(St * ms) : 0.));
          }
        } else if (normal == "hooke" && vchar) {
          const double V = vchar->compute_scalar();
          const double k = 16. / 15. * std::sqrt(Rs) * Es * std::pow(15. * ms * V * V / (16. * std::sqrt(Rs) * Es), 0.2);
          add("contact hooke", where, dampedLimit(ms, k, zeta));
          if (sticks)  // kt = kn (2/7 kn with ktToKnUser), gamma_t = gamma_n
            add("contact hooke tangential", where,
                tangentialLimit(kt27 ? k * 2. / 7. : k, tdamping ? 2. * zeta * std::sqrt(k * ms) : 0.));
        }
      }
      if (normal == "hooke/stiffness" && kn) {
        const double k = kn->compute_array(i - 1, j - 1);
        double c = 0.;
        if (absolute && gnabs) c = gnabs->compute_array(i - 1, j - 1);
        if (!absolute && gn) c = gn->compute_array(i - 1, j - 1) * ms;
        add("contact hooke/stiffness", where, dampedLimit(ms, k, c / (2. * std::sqrt(k * ms))));
        if (sticks && ktp) {
          double ct = 0.;
          if (tdamping && absolute && gtabs) ct = gtabs->compute_array(i - 1, j - 1);
          if (tdamping && !absolute && gt) ct = gt->compute_array(i - 1, j - 1) * ms;
          add("contact hooke/stiffness tangential", where, tangentialLimit(ktp->compute_array(i - 1, j - 1), ct));
        }
      }
      if (normal == "softcore" && softA && cohesion == "constant/capillary" && gamma) {
        const double A = softA->compute_array(i - 1, j - 1);
        const double F0 = 2. * M_PI * gamma->compute_scalar() * std::sqrt(ri * rj);
        const double d = (F0 / (1.5 * A)) * (F0 / (1.5 * A));
        add("softcore (overlap of the capillary balance)", where, dampedLimit(ms, 0.75 * A / std::sqrt(d), 0.));
      }
      // liquid bridges
      const bool wetpair = wet ? (wet->compute_vector(i - 1) != 0. && wet->compute_vector(j - 1) != 0.) : true;
      if (cohesion == "richefeu/capillary/viscous" && wetpair) {
        if (eta && delta0 && lubrication == "explicit" && eta->compute_scalar() > 0.) {
          const double c = 1.5 * M_PI * eta->compute_scalar() * ri * rj / delta0->compute_scalar();
          add("lubrication explicit (contact)", where, 2. * ms / c);
        }
        if (gamma && vb && gamma->compute_scalar() > 0.) {
          const double th = theta ? theta->compute_scalar() : 0.;
          const double kappa = 2. * M_PI * gamma->compute_scalar() * std::cos(th);
          const double Rp = 2. * ri * rj / (ri + rj), ratio = std::max(ri / rj, rj / ri);
          const double c = cdecay ? cdecay->compute_scalar() : 0.9;
          const double lambda = c * std::sqrt(vb->compute_scalar()) / std::sqrt(ratio * Rp);
          add("capillary gradient (contact)", where, dampedLimit(ms, kappa * std::sqrt(ri * rj) / lambda, 0.), true);
        }
      }
      if (cohesion == "hamaker" && h0 && (hamS || hamP)) {
        const double A = hamS ? hamS->compute_scalar() : hamP->compute_array(i - 1, j - 1);
        const double h = h0->compute_scalar();
        if (A > 0.) add("van der Waals gradient (h0)", where, dampedLimit(ms, A * ri * rj / (3. * (ri + rj) * h * h * h), 0.), true);
      }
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
