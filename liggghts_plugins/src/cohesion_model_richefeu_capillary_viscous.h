/* ----------------------------------------------------------------------
   agglo: cohesion model richefeu/capillary/viscous for LIGGGHTS 3.8

   Capillary bridge (exponential law of Richefeu et al., rupture distance
   from the bridge volume, irreversible) plus regularised normal lubrication,
   acting only between wet particles that share a bridge.  Seeds 001 (erosion)
   and 003 (impact); see docs/models/richefeu_capillary_viscous.md.

   Pair i, j with surface gap d (negative when overlapping), radii Ri, Rj:
     R = sqrt(Ri Rj), R' = 2 Ri Rj/(Ri+Rj), r = max(Ri/Rj, Rj/Ri)
     kappa = 2 pi gamma_s cos(theta)
     d_rupt = (1 + theta/2) V_b^(1/3),  lambda = c r^(-1/2) (V_b/R')^(1/2)
     f_c = -kappa R                 (d < 0)
         = -kappa R exp(-d/lambda)  (0 <= d <= d_rupt), 0 beyond
     f_v = 1.5 pi R^2 eta v_n / (max(d,0) + delta0),  v_n > 0 closing
   Both act along the line of centres; positive = repulsive.
------------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_RICHEFEU_CAPILLARY_VISCOUS,richefeu/capillary/viscous,48)
#else

#ifndef COHESION_MODEL_RICHEFEU_CAPILLARY_VISCOUS_H_
#define COHESION_MODEL_RICHEFEU_CAPILLARY_VISCOUS_H_

#include <mpi.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "cohesion_model_base.h"
#include "contact_models.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include "agglo_model_support.h"
#include "agglo_limits.h"
#include "agglo_tally.h"
#include "agglo_settings.h"

namespace LIGGGHTS {
namespace ContactModels {

static const int COHESION_RICHEFEU_CAPILLARY_VISCOUS = 48;

template <>
class CohesionModel<COHESION_RICHEFEU_CAPILLARY_VISCOUS> : public CohesionModelBase {
 public:
  enum { FORM_INITIAL = 0, FORM_CONTACT = 1 };
  enum { LUB_EXPLICIT = 0, LUB_STABLE = 1 };
  // bridge_state history value; STATE_BRIDGE_GAP: a bridge whose
  // bridge_lub_force holds the lubrication force of the last updating pass
  // and, under `lubrication stable`, bridge_gap_prev the potential phi of
  // its gap
  enum { STATE_UNSEEN = 0, STATE_BRIDGE = 1, STATE_NONE = 2, STATE_BRIDGE_GAP = 3 };

  CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb)
      : CohesionModelBase(lmp, hsetup, cmb),
        is_wall_(cmb->is_wall()),
        formation_(FORM_INITIAL),
        lubrication_(LUB_EXPLICIT),
        state_offset_(-1),
        gap_offset_(-1),
        lubforce_offset_(-1),
        active_(false),
        do_cap_(false),
        do_lub_(false),
        formed_(false),
        pass_updates_(false),
        last_ri_(-1.), last_rj_(-1.), cap_R_(0.), inv_lambda_(0.),
        gamma_(0.), theta_(0.), vb_(0.), eta_(0.), delta0_(0.), cdecay_(0.9),
        kappa_(0.), drupt_(0.), lam_pref_(0.), lub_pref_(0.), log_delta0_(0.), inv_dt_(0.), counts_(0), nlocal_(0),
        fix_counts_(0) {
    if (!is_wall_) {
      // both are symmetric in i, j: newton flag "0"
      state_offset_ = hsetup->add_history_value("bridge_state", "0");
      gap_offset_ = hsetup->add_history_value("bridge_gap_prev", "0");
      // the lubrication force of the last updating pass, reported by passes
      // that do not update history (setup, compute pair/gran/local)
      lubforce_offset_ = hsetup->add_history_value("bridge_lub_force", "0");
    }
  }
  ~CohesionModel() { agglo::tally::bridge_model_active(this, false); }

  // fix check/timestep/agglo: explicit lubrication at contact and the capillary force's gradient
  static void timestepLimits(const agglo::limits::Deck &d, const agglo::limits::Pair &p,
                             const agglo::limits::Add &add) {
    if (!p.wet(d)) return;
    if (d.eta && d.delta0 && d.lubrication == "explicit" && d.eta->compute_scalar() > 0.) {
      const double c = 1.5 * M_PI * d.eta->compute_scalar() * p.ri * p.rj / d.delta0->compute_scalar();
      add("lubrication explicit (contact)", 2. * p.ms / c, false);
    }
    if (d.gamma && d.vb && d.gamma->compute_scalar() > 0.) {
      const double th = d.theta ? d.theta->compute_scalar() : 0.;
      const double kappa = 2. * M_PI * d.gamma->compute_scalar() * std::cos(th);
      const double Rp = 2. * p.ri * p.rj / (p.ri + p.rj), ratio = std::max(p.ri / p.rj, p.rj / p.ri);
      const double c = d.cdecay ? d.cdecay->compute_scalar() : 0.9;
      const double lambda = c * std::sqrt(d.vb->compute_scalar()) / std::sqrt(ratio * Rp);
      add("capillary gradient (contact)",
          agglo::limits::dampedLimit(p.ms, kappa * std::sqrt(p.ri * p.rj) / lambda, 0.), true);
    }
  }

  void registerSettings(Settings &settings) {
    agglo::EnumOptions formation;
    formation.push_back(std::make_pair(std::string("initial"), int(FORM_INITIAL)));
    formation.push_back(std::make_pair(std::string("contact"), int(FORM_CONTACT)));
    agglo::registerEnum(settings, "bridge_formation", formation_, formation, "initial");
    agglo::EnumOptions lub;
    lub.push_back(std::make_pair(std::string("explicit"), int(LUB_EXPLICIT)));
    lub.push_back(std::make_pair(std::string("stable"), int(LUB_STABLE)));
    agglo::registerEnum(settings, "lubrication", lubrication_, lub, "explicit");
  }

  void postSettings(IContactHistorySetup *, ContactModelBase *) {
    if (!is_wall_) ensureCountsFix();
  }

  void connectToProperties(PropertyRegistry &) {
    agglo::warnLostAtoms(lmp, "cohesion model richefeu/capillary/viscous");
    if (is_wall_) {
      if (comm->me == 0)
        error->warning(FLERR, "cohesion model richefeu/capillary/viscous: walls are dry, a wall/gran with this "
                              "model gets the plain contact only");
      return;
    }
    // no liquid-vapour surface tension exceeds about 2.5 N/m (molten metals); the impact paper goes to 14.4
    gamma_ = scalarProperty("surfaceTension", "gamma_s, liquid-vapour surface tension [N/m]", 0., 1e3, true, true,
                            "in [0, 1e3] N/m (no liquid exceeds about 2.5 N/m)");
    theta_ = scalarProperty("bridgeContactAngle", "theta, contact angle [rad]", 0., 0.5 * M_PI, true, false,
                            "in [0, pi/2) rad (radians, not degrees)");
    vb_ = scalarProperty("bridgeVolume", "V_b, liquid volume of one bridge [m^3]", 0., HUGE_VAL, false, false, "> 0");
    eta_ = scalarProperty("fluidViscosity", "eta, liquid viscosity [Pa s]", 0., HUGE_VAL, true, false, ">= 0");
    delta0_ = scalarProperty("lubricationRoughness", "delta0, roughness length of the lubrication law [m]", 0.,
                             HUGE_VAL, false, false, "> 0");
    cdecay_ = 0.9;
    agglo::requireStyle(lmp, caller(), "capillaryDecayPrefactor", "scalar");
    if (modify->find_fix_property("capillaryDecayPrefactor", "property/global", "scalar", 0, 0, caller(), false))
      cdecay_ = scalarProperty("capillaryDecayPrefactor", "c, prefactor of the decay length", 0., HUGE_VAL, false,
                               false, "> 0");
    readWetTypes();
    // after read_restart the pair style is rebuilt without postSettings
    ensureCountsFix();

    kappa_ = 2. * M_PI * gamma_ * std::cos(theta_);
    drupt_ = (1. + 0.5 * theta_) * std::cbrt(vb_);
    lam_pref_ = cdecay_ * std::sqrt(vb_);
    last_ri_ = last_rj_ = -1.;  // the cached capillary law of pairForce
    lub_pref_ = 1.5 * M_PI * eta_;
    log_delta0_ = std::log(delta0_);
    do_cap_ = kappa_ > 0.;
    do_lub_ = eta_ > 0.;
    bool any_wet = false;
    for (size_t t = 1; t < wet_.size(); ++t) any_wet = any_wet || wet_[t];
    active_ = any_wet && (do_cap_ || do_lub_);
    agglo::tally::bridge_model_active(this, active_);  // compute contact/forces ... contacts bridged
    if (active_) {
      // a bridge outlives touching: surfacesClose must run out to d_rupt
      // (plus 10 % so that rupture is seen inside the range) for the smallest
      // wet pair; dry scenes and liquid-free settings do not extend the range
      const double rmin = minWetRadius();
      if (rmin > 0.) {
        // a pendular bridge spans a gap smaller than its particles; the roughness is a small fraction of a radius
        agglo::requireLengthBelow(lmp, caller(), "bridgeVolume", vb_, "its rupture distance (1 + theta/2) V_b^(1/3)",
                                  drupt_, "the largest wet particle's diameter",
                                  2. * agglo::maxRadiusOfTypes(lmp, wet_));
        if (do_lub_) {
          agglo::requireLengthBelow(lmp, caller(), "lubricationRoughness", delta0_, "delta0", delta0_,
                                    "the smallest wet particle's radius", rmin);
          if (lubrication_ == LUB_EXPLICIT) warnExplicitLimit();
        }
        neighbor->register_contact_dist_factor(1. + 1.1 * drupt_ / (2. * rmin));
      }
      else if (comm->me == 0)
        error->warning(FLERR, "cohesion model richefeu/capillary/viscous: no wet particle exists yet, so the "
                              "contact range is not extended for bridges; insert the wet particles before the "
                              "first run (or set neigh_modify contact_distance_factor)");
    }
  }

  void beginPass(SurfacesIntersectData &sidata, ForceData &, ForceData &) {
    if (is_wall_) return;
    pass_updates_ = sidata.computeflag && sidata.shearupdate;
    if (!active_ || !fix_counts_) return;
    double **counts = fix_counts_->array_atom;
    const int nlocal = atom->nlocal;
    counts_ = counts;  // for countActive and inverseLubricationMass: fixed within a pass
    nlocal_ = nlocal;
    if (do_lub_ && lubrication_ == LUB_STABLE) {
      // column 2: the weight max(n, 1)/m of the bridges n a particle had at
      // the previous step, once per particle and pass instead of a mass
      // lookup and three divisions per bridge (see inverseLubricationMass)
      const double *rmass = atom->rmass;
      const double *mass = atom->mass;
      const int *type = atom->type;
      for (int k = 0; k < nlocal; ++k) {
        const double n = counts[k][0] > 1. ? counts[k][0] : 1.;
        counts[k][2] = n / (rmass ? rmass[k] : mass[type[k]]);
        counts[k][0] = 0.;
      }
      fix_counts_->do_forward_comm();
      inv_dt_ = 1. / update->dt;
    } else {
      for (int k = 0; k < nlocal; ++k) {
        counts[k][2] = counts[k][0];
        counts[k][0] = 0.;
      }
    }
  }

  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {
    if (!is_wall_ && pass_updates_) formed_ = true;
  }

  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    if (is_wall_ || !active_ || !wet_[sidata.itype] || !wet_[sidata.jtype]) return;
    const bool store = sidata.computeflag && sidata.shearupdate;
    double *const hist = sidata.contact_history;
    const double gap = -sidata.deltan;
    if (!bridgeActive(hist, gap, true, store, sidata.i, sidata.j)) return;
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;
    countActive(sidata.i, sidata.j);
    const double Fn = pairForce(gap, -sidata.vn, sidata.radi, sidata.radj, sidata.i, sidata.j, hist, store);
    agglo::tally::mark_bridged(sidata.i, sidata.j, Fn);  // for compute contact/forces ... contacts bridged
    addForce(Fn, sidata.en, i_forces, j_forces);
  }

  void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces) {
    if (is_wall_ || !active_ || !wet_[scdata.itype] || !wet_[scdata.jtype]) return;
    const bool store = scdata.computeflag && scdata.shearupdate;
    double *const hist = scdata.contact_history;
    const double r = std::sqrt(scdata.rsq);
    const double gap = r - scdata.radsum;
    const bool bridged = bridgeActive(hist, gap, false, store, scdata.i, scdata.j);
    // keep the history of every wet pair that has a state: a bridge must
    // persist, and under `initial` a pair known to have no bridge must not
    // look new after a restart
    if (scdata.contact_flags && stateOf(hist) != STATE_UNSEEN) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
    if (!bridged) return;
    countActive(scdata.i, scdata.j);

    const int i = scdata.i, j = scdata.j;
    const double rinv = 1. / r;
    const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
    double **v = atom->v;
    const double vn = (v[i][0] - v[j][0]) * en[0] + (v[i][1] - v[j][1]) * en[1] + (v[i][2] - v[j][2]) * en[2];
    const double Fn = pairForce(gap, -vn, scdata.radi, scdata.radj, i, j, hist, store);
    agglo::tally::mark_bridged(i, j, Fn);  // for compute contact/forces ... contacts bridged
    scdata.has_force_update = true;
    addForce(Fn, en, i_forces, j_forces);
  }

 private:
  static const char *caller() { return "cohesion model richefeu/capillary/viscous"; }

  /* `lubrication explicit` relaxes a pair's closing speed as v' = (1 - c dt/m_eff) v: unstable
   * beyond dt = 2 m_eff/c, c = 1.5 pi eta R^2/delta0 at contact; the most restrictive pair is
   * a wet sphere with its like of the smallest m/R^2.  A warning before the first step (the
   * run can still be what a test of the scheme wants). */
  void warnExplicitLimit() {
    double q = HUGE_VAL;  // min m/R^2 over the wet atoms
    for (int k = 0; k < atom->nlocal; ++k)
      if (wet_[atom->type[k]] && atom->rmass) {
        const double r = atom->radius[k];
        q = std::min(q, atom->rmass[k] / (r * r));
      }
    double all = q;
    MPI_Allreduce(&q, &all, 1, MPI_DOUBLE, MPI_MIN, world);
    if (!(all < HUGE_VAL)) return;
    const double limit = all * delta0_ / lub_pref_;  // 2 (m/2) delta0 / (1.5 pi eta R^2)
    if (update->dt > limit && comm->me == 0) {
      char msg[512];
      snprintf(msg, sizeof msg,
               "%s: lubrication explicit is unstable at dt = %g s for the wet pairs at contact (fluidViscosity = "
               "%g Pa s, lubricationRoughness = %g m: the limit 2 m*/c is %g s, %.3g times smaller); use "
               "'lubrication stable' or a time step below the limit",
               caller(), update->dt, eta_, delta0_, limit, update->dt / limit);
      error->warning(FLERR, msg);
    }
  }

  // per-atom bridge counters, shared with compute bridges/atom
  void ensureCountsFix() { fix_counts_ = agglo::bridgeCountsFix(lmp, caller()); }

  int stateOf(double *hist) const { return static_cast<int>(hist[state_offset_] + 0.5); }

  /* Bridge bookkeeping of one wet pair; returns whether it carries a bridge
   * in this pass.  State transitions are stored only on passes that update
   * history (not in setup or in a compute pair/gran/local pass). */
  inline bool bridgeActive(double *hist, double gap, bool touching, bool store, int i, int j) {
    double &state = hist[state_offset_];
    const int s = static_cast<int>(state + 0.5);
    if (s == STATE_BRIDGE || s == STATE_BRIDGE_GAP) {
      if (gap <= drupt_) return true;
      if (store) {
        state = STATE_NONE;
        countLost(i, j);
      }
      return false;
    }
    bool form;
    if (formation_ == FORM_CONTACT)
      form = touching;
    else  // initial: only on the first updating pass of this model
      form = (s == STATE_UNSEEN) && !formed_ && gap <= drupt_;
    if (form) {
      if (store) state = STATE_BRIDGE;
      return true;
    }
    if (store && s == STATE_UNSEEN) state = STATE_NONE;
    return false;
  }

  /* Potential of the lubrication law: phi' = 1/(max(d,0)+delta0). The impulse
   * of the force over a displacement d0 -> d1 is c' (phi(d0) - phi(d1)). */
  inline double phi(double gap) const { return gap > 0. ? std::log(gap + delta0_) : log_delta0_ + gap / delta0_; }

  /* normal force of a bridge (capillary + lubrication), > 0 repulsive */
  AGGLO_ALWAYS_INLINE double pairForce(double gap, double vclose, double ri, double rj, int i, int j, double *hist,
                                       bool store) {
    double F = 0.;
    const double R2 = ri * rj;
    if (do_cap_) {
      // R and 1/lambda depend on the radii only: computed again only when
      // they change from the last pair (mono- and bidisperse packings)
      if (ri != last_ri_ || rj != last_rj_) {
        last_ri_ = ri;
        last_rj_ = rj;
        const double Rp = 2. * R2 / (ri + rj);
        const double ratio = ri > rj ? ri / rj : rj / ri;
        cap_R_ = std::sqrt(R2);
        inv_lambda_ = std::sqrt(ratio * Rp) / lam_pref_;
      }
      F -= gap < 0. ? kappa_ * cap_R_ : kappa_ * cap_R_ * std::exp(-gap * inv_lambda_);
    }
    if (do_lub_) {
      const double cprime = lub_pref_ * R2;
      if (lubrication_ == LUB_EXPLICIT) {
        // a pass that does not update history (the setup pass of a run, a
        // compute pair/gran/local) reports the force the integrator used at
        // this step: after a restart the setup pass would otherwise evaluate
        // the law with full-step instead of half-step velocities
        if (!store && stateOf(hist) == STATE_BRIDGE_GAP) return F + hist[lubforce_offset_];
        const double Flub = cprime * vclose / ((gap > 0. ? gap : 0.) + delta0_);
        F += Flub;
        if (store) {
          hist[lubforce_offset_] = Flub;
          hist[state_offset_] = STATE_BRIDGE_GAP;
        }
      } else {
        if (!store && stateOf(hist) == STATE_BRIDGE_GAP) return F + hist[lubforce_offset_];
        const double dt = update->dt;
        const double inv_m = inverseLubricationMass(i, j);
        double J;  // impulse over this step, > 0 repulsive
        // the history keeps phi of the last gap: one logarithm per step
        const double phig = phi(gap);
        if (stateOf(hist) == STATE_BRIDGE_GAP) {
          // exact impulse of the law along the displacement of the last step
          J = cprime * (hist[gap_offset_] - phig);
          // a viscous force never drives the relative motion and never
          // reverses it within one step (|J| <= m |v|)
          if (J * vclose <= 0.)
            J = relaxImpulse(cprime, gap, vclose, inv_m, dt);
          else if (std::fabs(J) * inv_m > std::fabs(vclose))
            J = vclose / inv_m;
        } else {
          // first pass of a bridge.  A pass that does not update history (the
          // setup pass that meets an `initial` bridge) leaves the bridge to
          // the first one that does.  An `initial` bridge exists from the
          // release: that pass is at the end of the first step, whose
          // displacement vclose dt (the half-step speed the drift used) it
          // pays for, so that m v + c' phi(gap) keeps its value at the
          // release.  A bridge formed at contact has no displacement inside
          // it yet; this step's is paid for by the next pass.
          if (!store) {
            // the setup pass at the release of an `initial` bridge: its force
            // only drives the first half kick; where the first step at the
            // release speed would pass the law's rest gap, it leaves the speed
            // that lands on it (the next pass stops the pair there)
            if (formation_ == FORM_INITIAL && !formed_ && stateOf(hist) != STATE_BRIDGE_GAP)
              F += 2. * landingImpulse(0., cprime, gap, phig, vclose, inverseLubricationMass(i, j), dt) * inv_dt_;
            return F;
          }
          J = 0.;
          if (formation_ == FORM_INITIAL) {
            J = cprime * (phi(gap + vclose * dt) - phig);
            if (std::fabs(J) * inv_m > std::fabs(vclose)) J = vclose / inv_m;
          }
        }
        J = landingImpulse(J, cprime, gap, phig, vclose, inv_m, dt);
        const double Flub = J * inv_dt_;
        F += Flub;
        if (store) {
          hist[gap_offset_] = phig;
          hist[lubforce_offset_] = Flub;
          hist[state_offset_] = STATE_BRIDGE_GAP;
        }
      }
    }
    return F;
  }

  /* Inverse of the mass that bounds the stable lubrication impulse of a
   * pair: 1/mu = n_i/m_i + n_j/m_j, n = bridges of the particle at the
   * previous step (>= 1; the weights n/m are set per particle by beginPass).
   * For an isolated pair mu is the reduced mass m*; with n bridges per
   * particle the impulses of all its bridges together cannot reverse its
   * motion (row sums of the damping matrix stay below 2/dt). */
  inline double inverseLubricationMass(int i, int j) const { return counts_[i][2] + counts_[j][2]; }

  /* Keep the next step from carrying the pair past the gap at which the law
   * stops it: with the speed v - J/m the pair moves (v - J/m) dt; if that
   * passes the rest gap phi(d_rest) = phi(d) - (v - J/m) m/c', the impulse
   * instead leaves the speed that lands on it (the next pass, bounded by
   * m |v|, then stops the pair there).  For an isolated pair the rest gap is
   * then exact at any dt.  The law's impulse over the next displacement is
   * at most c' |dd| / (max(d_min, 0) + delta0): below the momentum m |v| when
   * c' dt < m (max(d_min, 0) + delta0), so the usual case costs no exp/log. */
  inline double landingImpulse(double J, double cprime, double gap, double phig, double vclose, double inv_m,
                               double dt) const {
    const double vnext = vclose - J * inv_m;
    if (vnext == 0.) return J;
    const double next = gap - vnext * dt;
    const double dmin = next < gap ? next : gap;
    if (cprime * dt * inv_m < (dmin > 0. ? dmin : 0.) + delta0_) return J;
    const double target = phig - vnext / (inv_m * cprime);
    const double rest = target >= log_delta0_ ? std::exp(target) - delta0_ : delta0_ * (target - log_delta0_);
    if ((vnext > 0. && next < rest) || (vnext < 0. && next > rest)) return (vclose - (gap - rest) / dt) / inv_m;
    return J;
  }

  /* impulse that relaxes v_n of an isolated pair exactly over dt under
   * m* dv/dt = -c v with c frozen at the present gap */
  inline double relaxImpulse(double cprime, double gap, double vclose, double inv_m, double dt) const {
    const double c = cprime / ((gap > 0. ? gap : 0.) + delta0_);
    return vclose * (-std::expm1(-c * dt * inv_m)) / inv_m;
  }

  inline void addForce(double Fn, const double *en, ForceData &i_forces, ForceData &j_forces) const {
    agglo::addNormalForce(Fn, en, i_forces, j_forces);
  }
  inline void countActive(int i, int j) {
    // i is local in the pair loop; j may be a ghost (counted by its owner)
    counts_[i][0] += 1.;
    if (j < nlocal_) counts_[j][0] += 1.;
  }
  inline void countLost(int i, int j) { agglo::countPair(fix_counts_, 1, i, j, atom->nlocal); }

  double scalarProperty(const char *name, const char *meaning, double lo, double hi, bool lo_incl, bool hi_incl,
                        const char *allowed) {
    return agglo::scalarProperty(lmp, caller(), name, meaning, lo, hi, lo_incl, hi_incl, allowed);
  }
  void readWetTypes() { wet_ = agglo::readTypeFlags(lmp, caller(), "wetTypes", true); }
  double minWetRadius() const { return agglo::minRadiusOfTypes(lmp, wet_); }

  const bool is_wall_;
  int formation_;
  int lubrication_;
  int state_offset_, gap_offset_, lubforce_offset_;
  bool active_, do_cap_, do_lub_;
  bool formed_;        // the `initial` bridges have been created
  bool pass_updates_;  // the current pass stores history
  // capillary law of the last pair's radii (see pairForce)
  double last_ri_, last_rj_, cap_R_, inv_lambda_;
  double gamma_, theta_, vb_, eta_, delta0_, cdecay_;
  double kappa_, drupt_, lam_pref_, lub_pref_, log_delta0_;
  double inv_dt_;    // 1/dt of the pass (stable lubrication)
  double **counts_;  // the bridge counters and nlocal of the pass (beginPass)
  int nlocal_;
  std::vector<char> wet_;
  FixPropertyAtom *fix_counts_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // COHESION_MODEL_RICHEFEU_CAPILLARY_VISCOUS_H_
#endif  // COHESION_MODEL
