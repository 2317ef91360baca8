#include <mpi.h>
#include "fix_stokes_flow.h"

#include "agglo_model_support.h"
#include "agglo_parse.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

int axis_of(const char *text) {
  if (!std::strcmp(text, "x")) return 0;
  if (!std::strcmp(text, "y")) return 1;
  if (!std::strcmp(text, "z")) return 2;
  return -1;
}

const char *axis_name(int a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }

/* 1 - exp(-h) and (1 - exp(-h))/h, accurate for small h (h >= 0) */
inline void relax_factors(double h, double &one_minus_e, double &g) {
  if (h < 1e-12) {
    one_minus_e = h;
    g = 1.;
  } else {
    one_minus_e = -std::expm1(-h);
    g = one_minus_e / h;
  }
}

}  // namespace

FixStokesFlow::FixStokesFlow(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), k_(6.), kr_(8.), origin_(0.), inertia_(0.4), torque_(true), flow_(0), grad_(1),
      vort_(2), vort_sign_(-1.), integrate_(EXPLICIT), dtv_(0.), dtf_(0.), tau_min_(0.) {
  char msg[512];
  if (!atom->sphere_flag || !atom->rmass || !atom->radius || !atom->omega || !atom->torque)
    error->all(FLERR, "fix stokes/flow needs finite-size spheres with mass (atom_style granular or sphere)");
  bool have_eta = false, have_gdot = false;
  eta_.ivar = gdot_.ivar = -1;
  int iarg = 3;
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (agglo::repeatsKeyword(arg, 3, iarg)) {
      snprintf(msg, sizeof msg, "fix stokes/flow: keyword '%s' is given twice", key);
      error->all(FLERR, msg);
    }
    if (iarg + 1 >= narg) {
      snprintf(msg, sizeof msg, "fix stokes/flow: keyword '%s' needs a value", key);
      error->all(FLERR, msg);
    }
    const char *val = arg[iarg + 1];
    if (!std::strcmp(key, "eta")) {
      parseParam(eta_, key, val);
      have_eta = true;
    } else if (!std::strcmp(key, "gdot")) {
      parseParam(gdot_, key, val);
      have_gdot = true;
    } else if (!std::strcmp(key, "k") || !std::strcmp(key, "kr") || !std::strcmp(key, "inertia")) {
      char *end = 0;
      const double x = std::strtod(val, &end);
      if (end == val || *end || !(x > 0.) || std::isinf(x)) {
        snprintf(msg, sizeof msg, "fix stokes/flow: %s = %s is not allowed (must be a number > 0)", key, val);
        error->all(FLERR, msg);
      }
      if (!std::strcmp(key, "k"))
        k_ = x;
      else if (!std::strcmp(key, "kr"))
        kr_ = x;
      else
        inertia_ = x;
    } else if (!std::strcmp(key, "origin")) {
      char *end = 0;
      origin_ = std::strtod(val, &end);
      if (end == val || *end || !std::isfinite(origin_)) {
        snprintf(msg, sizeof msg, "fix stokes/flow: origin = %s is not allowed (must be a number, a length)", val);
        error->all(FLERR, msg);
      }
    } else if (!std::strcmp(key, "torque")) {
      if (!std::strcmp(val, "yes"))
        torque_ = true;
      else if (!std::strcmp(val, "no"))
        torque_ = false;
      else {
        snprintf(msg, sizeof msg, "fix stokes/flow: torque = %s is not allowed (yes or no)", val);
        error->all(FLERR, msg);
      }
    } else if (!std::strcmp(key, "flow") || !std::strcmp(key, "gradient")) {
      const int a = axis_of(val);
      if (a < 0) {
        snprintf(msg, sizeof msg, "fix stokes/flow: %s axis '%s' is not allowed (x, y or z)", key, val);
        error->all(FLERR, msg);
      }
      if (!std::strcmp(key, "flow"))
        flow_ = a;
      else
        grad_ = a;
    } else if (!std::strcmp(key, "integrate")) {
      if (!std::strcmp(val, "explicit"))
        integrate_ = EXPLICIT;
      else if (!std::strcmp(val, "exact"))
        integrate_ = EXACT;
      else {
        snprintf(msg, sizeof msg, "fix stokes/flow: integrate = %s is not allowed (explicit or exact)", val);
        error->all(FLERR, msg);
      }
    } else {
      snprintf(msg, sizeof msg,
               "fix stokes/flow: unknown keyword '%s' (known: eta gdot k torque kr flow gradient origin integrate "
               "inertia)",
               key);
      error->all(FLERR, msg);
    }
    iarg += 2;
  }
  if (!have_eta || !have_gdot)
    error->all(FLERR, "fix stokes/flow needs 'eta <viscosity>' and 'gdot <shear rate>' (numbers or v_name)");
  if (flow_ == grad_) {
    snprintf(msg, sizeof msg, "fix stokes/flow: flow and gradient axes are both %s (they must differ)",
             axis_name(flow_));
    error->all(FLERR, msg);
  }
  if (eta_.ivar < 0 && eta_.value < 0.) {
    snprintf(msg, sizeof msg, "fix stokes/flow: eta = %g is not allowed (viscosity must be >= 0 Pa s)", eta_.value);
    error->all(FLERR, msg);
  }
  // vorticity axis: Omega = (gdot/2) e_g x e_f
  vort_ = 3 - flow_ - grad_;
  // e_g x e_f = +e_v for a cyclic (g, f, v), -e_v otherwise
  vort_sign_ = ((grad_ + 1) % 3 == flow_) ? 1. : -1.;
  if (domain->dimension == 2 && (flow_ == 2 || grad_ == 2))
    error->all(FLERR, "fix stokes/flow: in 2D the flow and gradient axes must be x and y");
  if (integrate_ == EXACT) time_integrate = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 0;
}

void FixStokesFlow::parseParam(Param &p, const char *keyword, const char *text) {
  p.ivar = -1;
  p.var.clear();
  if (!std::strncmp(text, "v_", 2)) {
    p.var = text + 2;
    p.value = 0.;
    return;
  }
  char *end = 0;
  p.value = std::strtod(text, &end);
  if (end == text || *end || !std::isfinite(p.value)) {
    char msg[512];
    snprintf(msg, sizeof msg, "fix stokes/flow: %s = %s is not allowed (a number or v_name of an equal-style variable)",
             keyword, text);
    error->all(FLERR, msg);
  }
}

int FixStokesFlow::setmask() {
  int mask = 0;
  if (integrate_ == EXPLICIT)
    mask |= POST_FORCE;
  else
    mask |= INITIAL_INTEGRATE | FINAL_INTEGRATE;
  return mask;
}

void FixStokesFlow::init() {
  agglo::warnLostAtoms(lmp, "fix stokes/flow");
  char msg[640];
  Param *params[2] = {&eta_, &gdot_};
  const char *names[2] = {"eta", "gdot"};
  for (int k = 0; k < 2; ++k) {
    Param &p = *params[k];
    if (p.var.empty()) continue;
    p.ivar = input->variable->find(const_cast<char *>(p.var.c_str()));
    if (p.ivar < 0) {
      snprintf(msg, sizeof msg, "fix stokes/flow: %s = v_%s names no variable", names[k], p.var.c_str());
      error->all(FLERR, msg);
    }
    if (!input->variable->equalstyle(p.ivar)) {
      snprintf(msg, sizeof msg, "fix stokes/flow: %s = v_%s is not an equal-style variable", names[k], p.var.c_str());
      error->all(FLERR, msg);
    }
  }
  dtv_ = update->dt;
  dtf_ = 0.5 * update->dt;
  double eta, gdot;
  currentParams(eta, gdot);
  tau_min_ = minRelaxTime(eta);
  if (integrate_ == EXACT) {
    // nobody else may integrate these atoms
    int clash = 0;
    const char *other = 0;
    for (int f = 0; f < modify->nfix; ++f) {
      Fix *fix = modify->fix[f];
      if (fix == this || !fix->time_integrate) continue;
      int local = 0;
      for (int i = 0; i < atom->nlocal; ++i)
        if ((atom->mask[i] & groupbit) && (atom->mask[i] & fix->groupbit)) local = 1;
      int any = 0;
      MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, world);
      if (any) {
        clash = 1;
        other = fix->style;
        break;
      }
    }
    if (clash) {
      snprintf(msg, sizeof msg,
               "fix stokes/flow %s with integrate exact integrates its atoms itself, but fix %s integrates some of "
               "them too: unfix it for this group, or use integrate explicit",
               id, other);
      error->all(FLERR, msg);
    }
  } else if (tau_min_ > 0. && update->dt >= 2. * tau_min_) {
    snprintf(msg, sizeof msg,
             "fix stokes/flow %s: explicit drag is unstable at dt = %g s >= 2 m/(k pi eta R) = %g s (smallest "
             "particle); use 'integrate exact' or dt < %g s",
             id, update->dt, 2. * tau_min_, 2. * tau_min_);
    error->all(FLERR, msg);
  }
}

double FixStokesFlow::evaluate(Param &p, const char *keyword, bool check_sign) {
  if (p.ivar < 0) return p.value;
  const double x = input->variable->compute_equal(p.ivar);
  if (!std::isfinite(x) || (check_sign && x < 0.)) {
    char msg[512];
    snprintf(msg, sizeof msg, "fix stokes/flow: %s = v_%s = %g at step " BIGINT_FORMAT " is not allowed (%s)", keyword,
             p.var.c_str(), x, update->ntimestep, check_sign ? "must be >= 0" : "must be finite");
    error->all(FLERR, msg);
  }
  return x;
}

void FixStokesFlow::currentParams(double &eta, double &gdot) {
  eta = evaluate(eta_, "eta", true);
  gdot = evaluate(gdot_, "gdot", false);
}

double FixStokesFlow::minRelaxTime(double eta) {
  double tmin = HUGE_VAL;
  if (eta > 0.)
    for (int i = 0; i < atom->nlocal; ++i)
      if (atom->mask[i] & groupbit) {
        const double t = atom->rmass[i] / (k_ * M_PI * eta * atom->radius[i]);
        if (t < tmin) tmin = t;
      }
  double all = tmin;
  MPI_Allreduce(&tmin, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return all < HUGE_VAL ? all : 0.;
}

void FixStokesFlow::setup(int vflag) {
  if (integrate_ == EXPLICIT) post_force(vflag);
}

void FixStokesFlow::post_force(int) {
  double eta, gdot;
  currentParams(eta, gdot);
  if (eta == 0.) return;
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double cpref = k_ * M_PI * eta, rpref = kr_ * M_PI * eta;
  const double spin = vort_sign_ * 0.5 * gdot;
  const int fa = flow_, ga = grad_, va = vort_;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double R = radius[i];
    const double c = cpref * R;
    const double u = gdot * (x[i][ga] - origin_);
    f[i][0] -= c * v[i][0];
    f[i][1] -= c * v[i][1];
    f[i][2] -= c * v[i][2];
    f[i][fa] += c * u;
    if (torque_) {
      const double cr = rpref * R * R * R;
      torque[i][0] -= cr * omega[i][0];
      torque[i][1] -= cr * omega[i][1];
      torque[i][2] -= cr * omega[i][2];
      torque[i][va] += cr * spin;
    }
  }
}

/* Factors of the exact step over h = dt/tau of m dv/dt = c (u - v) + f with
 * u = gdot (y - origin) along the flow and f frozen (see docs/models/stokes_flow.md):
 *   e1 = 1 - e^-h, p2 = h - e1, p3 = h^2/2 - p2, q3 = h (1 + e^-h) - 2 e1,
 *   r2 = e1 - h e^-h; series below h = 1e-2 (they cancel to O(h^2), O(h^3)). */
struct StepFactors {
  double E, e1, p2, p3, q3, r2;
};

inline StepFactors step_factors(double h) {
  StepFactors s;
  if (h < 1e-2) {
    const double h2 = h * h, h3 = h2 * h;
    s.p2 = h2 * (1. / 2 - h / 6 + h2 / 24 - h3 / 120 + h2 * h2 / 720 - h2 * h3 / 5040);
    s.p3 = h3 * (1. / 6 - h / 24 + h2 / 120 - h3 / 720 + h2 * h2 / 5040);
    s.q3 = h3 * (1. / 6 - h / 12 + h2 / 40 - h3 / 180 + h2 * h2 / 1008);
    s.r2 = h2 * (1. / 2 - h / 3 + h2 / 8 - h3 / 30 + h2 * h2 / 144 - h2 * h3 / 840);
    s.e1 = h - s.p2;
    s.E = 1. - s.e1;
  } else {
    s.e1 = -std::expm1(-h);
    s.E = 1. - s.e1;
    s.p2 = h - s.e1;
    s.p3 = 0.5 * h * h - s.p2;
    s.q3 = h * (1. + s.E) - 2. * s.e1;
    s.r2 = s.e1 - h * s.E;
  }
  return s;
}

/* tau = m/(c' R) and the step factors of the last (R, m): recomputed only when
 * they change from one atom to the next (mono- and bidisperse packings) */
struct StepCache {
  double R = -1., m = -1., tau = 0.;
  StepFactors s{};
  void at(double R_, double m_, double cpref, double dt) {
    if (R_ == R && m_ == m) return;
    R = R_;
    m = m_;
    const double c = cpref * R;
    tau = c > 0. ? m / c : HUGE_VAL;
    s = step_factors(c > 0. ? dt / tau : 0.);
  }
};

/* The spin's half kick, the exact solution of I dw/dt = c_r (Omega - w) + T
 * over dt/2 for frozen Omega, T:  w <- w + (1 - e^-h)(Omega - w) + (dt/2I) g(h) T. */
void FixStokesFlow::spinHalfKick(double eta, double gdot) {
  if (!torque_) {
    double **omega = atom->omega, **torque = atom->torque;
    const double *radius = atom->radius, *rmass = atom->rmass;
    const int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; ++i)
      if (mask[i] & groupbit) {
        const double I = inertia_ * rmass[i] * radius[i] * radius[i];
        for (int d = 0; d < 3; ++d) omega[i][d] += dtf_ * torque[i][d] / I;
      }
    return;
  }
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double rpref = kr_ * M_PI * eta;
  const double spin = vort_sign_ * 0.5 * gdot;
  const int va = vort_;
  double lastR = -1., lastm = -1., ar = 0., rkick = 0.;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double R = radius[i], m = rmass[i];
    if (R != lastR || m != lastm) {
      double g;
      const double I = inertia_ * m * R * R;
      relax_factors(dtf_ * rpref * R * R * R / I, ar, g);
      rkick = dtf_ * g / I;
      lastR = R;
      lastm = m;
    }
    double w[3] = {0., 0., 0.};
    w[va] = spin;
    for (int d = 0; d < 3; ++d) omega[i][d] += ar * (w[d] - omega[i][d]) + rkick * torque[i][d];
  }
}

/* The translation over the whole step, exact for the frozen force f of the
 * last pass and the linear flow (the gradient-direction motion feeds the flow
 * the sphere sees); the velocity keeps only half of f's response, R(f)/2, and
 * final_integrate adds half the response to the new force: positions take f
 * at the step's start, velocities the mean of the forces at both ends, and a
 * free sphere, or one under a constant force, moves exactly at any dt. */
void FixStokesFlow::translate(double eta, double gdot) {
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double cpref = k_ * M_PI * eta, dt = dtv_;
  const int fa = flow_, ga = grad_, va = vort_;
  StepCache cache;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass[i];
    cache.at(radius[i], m, cpref, dt);
    const double tau = cache.tau;
    const StepFactors &s = cache.s;
    if (!(tau < HUGE_VAL)) {  // no drag: velocity Verlet's drift and half kick
      for (int d = 0; d < 3; ++d) {
        v[i][d] += dtf_ * f[i][d] / m;
        x[i][d] += dt * v[i][d];
      }
      continue;
    }
    const double y0 = x[i][ga] - origin_, vy0 = v[i][ga], vx0 = v[i][fa];
    const double ax = f[i][fa] / m, ay = f[i][ga] / m;
    for (const int d : {ga, va}) {  // no flow along the gradient and the vorticity
      const double a = f[i][d] / m, vinf = a * tau, b = v[i][d] - vinf;
      x[i][d] += vinf * dt + b * tau * s.e1;
      v[i][d] = vinf + b * s.E - 0.5 * a * tau * s.e1;
    }
    const double vinf_y = ay * tau, by = vy0 - vinf_y, t2 = tau * tau;
    x[i][fa] += vx0 * tau * s.e1 + ax * t2 * s.p2 + gdot * (y0 * tau * s.p2 + vinf_y * t2 * s.p3 + by * t2 * s.q3);
    const double vx = s.E * vx0 + ax * tau * s.e1 + gdot * (y0 * s.e1 + vinf_y * tau * s.p2 + by * tau * s.r2);
    v[i][fa] = vx - 0.5 * (ax * tau * s.e1 + gdot * ay * t2 * s.q3);
  }
}

/* The second half of the force's response over the step, for the force of this pass. */
void FixStokesFlow::forceHalfResponse(double eta, double gdot) {
  double **v = atom->v, **f = atom->f;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double cpref = k_ * M_PI * eta, dt = dtv_;
  const int fa = flow_, ga = grad_, va = vort_;
  StepCache cache;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass[i];
    cache.at(radius[i], m, cpref, dt);
    const double tau = cache.tau;
    const StepFactors &s = cache.s;
    if (!(tau < HUGE_VAL)) {
      for (int d = 0; d < 3; ++d) v[i][d] += dtf_ * f[i][d] / m;
      continue;
    }
    const double ax = f[i][fa] / m, ay = f[i][ga] / m, az = f[i][va] / m;
    v[i][ga] += 0.5 * ay * tau * s.e1;
    v[i][va] += 0.5 * az * tau * s.e1;
    v[i][fa] += 0.5 * (ax * tau * s.e1 + gdot * ay * tau * tau * s.q3);
  }
}

void FixStokesFlow::initial_integrate(int) {
  double eta, gdot;
  currentParams(eta, gdot);
  spinHalfKick(eta, gdot);
  translate(eta, gdot);
}

void FixStokesFlow::final_integrate() {
  double eta, gdot;
  currentParams(eta, gdot);
  spinHalfKick(eta, gdot);
  forceHalfResponse(eta, gdot);
}

double FixStokesFlow::compute_vector(int n) {
  if (n == 0) return tau_min_;
  return tau_min_ > 0. ? update->dt / tau_min_ : 0.;
}
