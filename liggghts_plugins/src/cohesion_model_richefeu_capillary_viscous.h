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
#include <cfloat>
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
  /* The pair's one history value `bridge` (restart layout 2; layout 1 had
   * three: state, last potential, last lubrication force).  Its sign says
   * whether the pair has a bridge (one comparison per pair and step):
   *   0            unseen (a new neighbour pair),
   *   +inf         no bridge (never had one under `initial`, or ruptured),
   *   -inf         a bridge without a stored potential (explicit lubrication,
   *                no lubrication, or a bridge not yet through an updating pass),
   *   finite < 0   a bridge under `lubrication stable`: phi(gap) - phi_top of
   *                its gap at the last updating pass (phi_top: see
   *                connectToProperties; 0, the potential itself, unless a
   *                rupture distance reaches a unit of length). */
  static double noBridge() { return HUGE_VAL; }
  static double bridgeNoPotential() { return -HUGE_VAL; }

  CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb)
      : CohesionModelBase(lmp, hsetup, cmb),
        is_wall_(cmb->is_wall()),
        formation_(FORM_INITIAL),
        lubrication_(LUB_EXPLICIT),
        hist_offset_(-1),
        active_(false),
        active_all_wet_(false),
        do_cap_(false),
        do_lub_(false),
        cap_explicit_(false),
        formed_(false),
        pass_updates_(false),
        count_(false),
        tally_(false),
        extras_(false),
        last_ri_(-1.), last_rj_(-1.), inv_lambda_(0.),
        gamma_(0.), theta_(0.), vb_(0.), eta_(0.), delta0_(0.), cdecay_(0.9),
        kappa_(0.), drupt_(0.), lam_pref_(0.), lub_pref_(0.), log_delta0_(0.), inv_dt_(0.), kR_(0.), cprime_(0.),
        counts_(0), counts0_(0), dt_(0.), phi_top_(0.), nlocal_(0), nbridges_(0), fix_counts_(0) {}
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

  void postSettings(IContactHistorySetup *hsetup, ContactModelBase *) {
    if (is_wall_) return;
    // one value, symmetric in i, j (newton flag "0"); registered here, after
    // the tangential model's, so that its offset follows the settings (the
    // restart reader rebuilds the pair style through settings() as well)
    if (hist_offset_ < 0) hist_offset_ = hsetup->add_history_value("bridge", "0");
    ensureCountsFix();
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
    // every potential of a bridge (gap <= d_rupt) is below phi(d_rupt):
    // kept as it is (negative) while d_rupt + delta0 is below half a unit of
    // length, else shifted below 0
    phi_top_ = drupt_ + delta0_ < 0.5 ? 0. : std::log(drupt_ + delta0_) + 1.;
    do_cap_ = kappa_ > 0.;
    do_lub_ = eta_ > 0.;
    cap_explicit_ = do_cap_ && do_lub_ && lubrication_ == LUB_EXPLICIT;
    bool any_wet = false;
    bool all_wet = true;
    for (size_t t = 1; t < wet_.size(); ++t) {
      any_wet = any_wet || wet_[t];
      all_wet = all_wet && wet_[t];
    }
    active_ = any_wet && (do_cap_ || do_lub_);
    active_all_wet_ = active_ && all_wet;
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
    count_ = false;
    extras_ = false;
    if (!active_ || !fix_counts_) return;
    // the bridge's own force for compute contact/forces, only while one exists
    tally_ = agglo::tally::any();
    extras_ = tally_;
    double **counts = fix_counts_->array_atom;
    const int nlocal = atom->nlocal;
    counts_ = counts;  // for countActive and inverseLubricationMass: fixed within a pass
    counts0_ = counts ? counts[0] : 0;
    nlocal_ = nlocal;
    dt_ = update->dt;
    const bool stable = do_lub_ && lubrication_ == LUB_STABLE;
    // the bridges of each particle are counted where something reads them:
    // the stable bound at every step, compute bridges/atom at the steps its
    // outputs announce, and every pass that does not update history (the
    // setup of a run, whose output comes before any announcement)
    count_ = stable || !pass_updates_ || agglo::bridges::wanted_at(lmp, update->ntimestep);
    if (!count_) {
      agglo::bridges::skipped_at(update->ntimestep);
      return;
    }
    agglo::bridges::counted_at(update->ntimestep);
    extras_ = true;
    // the pass counts into n_ (an integer increment per bridge and atom),
    // endPass hands the counts to the per-atom array
    n_.assign(nlocal, 0);
    nbridges_ = n_.empty() ? 0 : &n_[0];
    if (stable) {
      // column 2: the weight max(n, 1)/m of the bridges n a particle had at
      // the previous step, once per particle and pass instead of a mass
      // lookup and three divisions per bridge (see inverseLubricationMass)
      const double *rmass = atom->rmass;
      const double *mass = atom->mass;
      const int *type = atom->type;
      for (int k = 0; k < nlocal; ++k) {
        const double n = counts[k][0] > 1. ? counts[k][0] : 1.;
        counts[k][2] = n / (rmass ? rmass[k] : mass[type[k]]);
      }
      fix_counts_->do_forward_comm();
      inv_dt_ = 1. / update->dt;
    } else {
      for (int k = 0; k < nlocal; ++k) counts[k][2] = counts[k][0];
    }
  }

  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {
    if (is_wall_) return;
    if (pass_updates_) formed_ = true;
    if (count_) {
      double **counts = fix_counts_->array_atom;
      const int n = std::min(nlocal_, static_cast<int>(n_.size()));
      for (int k = 0; k < n; ++k) counts[k][0] = n_[k];
    }
  }

  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

  // inlined into the pair loop (per touching and per close pair: a call's cost
  // is a fair part of a bridge's); the touching pair's gap is negative
  AGGLO_ALWAYS_INLINE void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    // one test where the model is active and every type is wet (active_: never on a wall)
    if (!active_all_wet_ && (!active_ || !wet_[sidata.itype] || !wet_[sidata.jtype])) return;
    double *const hist = sidata.contact_history;
    if (!(hist[hist_offset_] < 0.) && !newBridge(hist, -sidata.deltan, true)) return;
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;
    const double Fn = touchingForce(sidata.deltan, sidata.vn, sidata.radi, sidata.radj, sidata.i, sidata.j, hist);
    if (extras_) {
      if (count_) countActive(sidata.i, sidata.j);
      if (tally_) agglo::tally::mark_bridged(sidata.i, sidata.j, Fn);  // for compute contact/forces
    }
    addForce(Fn, sidata.en, i_forces, j_forces);
  }

  AGGLO_ALWAYS_INLINE void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces) {
    if (!active_all_wet_ && (!active_ || !wet_[scdata.itype] || !wet_[scdata.jtype])) return;
    double *const hist = scdata.contact_history;
    const double h = hist[hist_offset_];
    // keep the history of every wet pair that has a state: a bridge must
    // persist, and under `initial` a pair known to have no bridge must not
    // look new after a restart
    if (h > 0.) {  // most close pairs: no bridge, and none forms apart
      if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
      return;
    }
    const double r = std::sqrt(scdata.rsq);
    const double gap = r - scdata.radsum;
    const bool bridged = h < 0. ? keptBridge(hist, gap, scdata.i, scdata.j) : newBridge(hist, gap, false);
    if (scdata.contact_flags && hist[hist_offset_] != 0.) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
    if (!bridged) return;

    const int i = scdata.i, j = scdata.j;
    const double rinv = 1. / r;
    const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
    double **v = atom->v;
    const double vn = (v[i][0] - v[j][0]) * en[0] + (v[i][1] - v[j][1]) * en[1] + (v[i][2] - v[j][2]) * en[2];
    const double Fn = pairForce<false>(gap, -vn, scdata.radi, scdata.radj, i, j, hist);
    if (extras_) {
      if (count_) countActive(i, j);
      if (tally_) agglo::tally::mark_bridged(i, j, Fn);  // for compute contact/forces
    }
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

  /* Bridge bookkeeping of one wet pair, returning whether it carries a
   * bridge in this pass; transitions are stored only by passes that update
   * history (not by the setup pass or a compute pair/gran/local pass).  A
   * bridge (history < 0) apart from its partner ruptures beyond d_rupt (a
   * touching one is always kept: d_rupt >= 0 > gap). */
  AGGLO_ALWAYS_INLINE bool keptBridge(double *hist, double gap, int i, int j) {
    if (gap <= drupt_) return true;
    if (pass_updates_) {
      hist[hist_offset_] = noBridge();
      countLost(i, j);
    }
    return false;
  }
  /* A pair without a bridge (history 0 or +inf): contact: a bridge forms at
   * every touch; initial: only on the first updating pass of this model,
   * for a pair not seen before. */
  AGGLO_COLD bool newBridge(double *hist, double gap, bool touching) {
    double &h = hist[hist_offset_];
    const bool form = formation_ == FORM_CONTACT ? touching : (h == 0. && !formed_ && gap <= drupt_);
    if (form) {
      if (pass_updates_) h = bridgeNoPotential();
      return true;
    }
    if (pass_updates_ && h == 0.) h = noBridge();
    return false;
  }


  /* Potential of the lubrication law: phi' = 1/(max(d,0)+delta0). The impulse
   * of the force over a displacement d0 -> d1 is c' (phi(d0) - phi(d1)). */
  inline double phi(double gap) const { return gap > 0. ? std::log(gap + delta0_) : log_delta0_ + gap / delta0_; }

  /* The radii's part of both laws, computed again only when the radii
   * change from the last pair (mono- and bidisperse packings): kappa R,
   * 1/lambda and c' = 1.5 pi eta R^2. */
  AGGLO_COLD void radiiChanged(double ri, double rj) {
    last_ri_ = ri;
    last_rj_ = rj;
    const double R2 = ri * rj;
    const double Rp = 2. * R2 / (ri + rj);
    const double ratio = ri > rj ? ri / rj : rj / ri;
    kR_ = kappa_ * std::sqrt(R2);
    inv_lambda_ = std::sqrt(ratio * Rp) / lam_pref_;
    cprime_ = lub_pref_ * R2;
  }

  /* Stable lubrication in a pass that does not update history (the setup of
   * a run, compute pair/gran/local): a bridge with a stored potential gets
   * the exact relaxation of the present speed at the present gap (bounded
   * by m |v|, as the stepping pass is), a new one its first impulse. */
  AGGLO_COLD double notUpdatingImpulse(bool has_last, double cprime, double gap, double vclose, double inv_m,
                                       double dt) const {
    if (has_last) return relaxImpulse(cprime, gap, vclose, inv_m, dt);
    return firstImpulse(cprime, gap, phi(gap), vclose, inv_m, dt);
  }

  /* Stable lubrication, first pass of a bridge.  A pass that does not
   * update history (the setup pass that meets an `initial` bridge) leaves
   * the bridge to the first one that does: its force only drives the first
   * half kick, and where the first step at the release speed would pass
   * the law's rest gap, it leaves the speed that lands on it (the next pass
   * stops the pair there); returned as an impulse over dt/2.  An `initial`
   * bridge exists from the release: the first updating pass is at the end
   * of the first step, whose displacement vclose dt (the half-step speed
   * the drift used) it pays for, so that m v + c' phi(gap) keeps its value
   * at the release.  A bridge formed at contact has no displacement inside
   * it yet; this step's is paid for by the next pass. */
  AGGLO_COLD double firstImpulse(double cprime, double gap, double phig, double vclose, double inv_m, double dt) const {
    // (a pass that does not update history comes here from notUpdatingImpulse)
    if (!pass_updates_)
      return formation_ == FORM_INITIAL && !formed_ ? 2. * landingImpulse(0., cprime, gap, phig, vclose, inv_m, dt)
                                                    : 0.;
    if (formation_ != FORM_INITIAL) return 0.;
    double J = cprime * (phi(gap + vclose * dt) - phig);
    if (std::fabs(J) * inv_m > std::fabs(vclose)) J = vclose / inv_m;
    return J;
  }

  /* The force of a touching bridge (overlap deltan > 0, normal speed vn > 0
   * apart).  Capillary and explicit lubrication, the common case, in one
   * expression: -kappa R + c' (-vn)/delta0, the same operations as
   * pairForce's (to the bit). */
  AGGLO_ALWAYS_INLINE double touchingForce(double deltan, double vn, double ri, double rj, int i, int j, double *hist) {
    if (ri != last_ri_ || rj != last_rj_) radiiChanged(ri, rj);
    if (cap_explicit_) return -kR_ - cprime_ * vn / delta0_;
    return pairForce<true>(-deltan, -vn, ri, rj, i, j, hist);
  }

  /* normal force of a bridge (capillary + lubrication), > 0 repulsive;
   * Touching: the pair overlaps (gap < 0) */
  template <bool Touching>
  AGGLO_ALWAYS_INLINE double pairForce(double gap, double vclose, double ri, double rj, int i, int j, double *hist) {
    if (ri != last_ri_ || rj != last_rj_) radiiChanged(ri, rj);
    double F = 0.;
    if (do_cap_) F = (Touching || gap < 0.) ? -kR_ : -(kR_ * std::exp(-gap * inv_lambda_));
    if (!do_lub_) return F;
    const double cprime = cprime_;
    // explicit: the law at the pass's speed (a pass that does not update
    // history, the setup of a run or compute pair/gran/local, sees the
    // full-step speed, as stock LIGGGHTS' contact damping does; the first
    // step after read_restart takes the forces of the file instead)
    if (lubrication_ == LUB_EXPLICIT) return F + cprime * vclose / ((!Touching && gap > 0. ? gap : 0.) + delta0_);
    const double dt = dt_;
    const double inv_m = inverseLubricationMass(i, j);
    const double last = hist[hist_offset_];  // phi(last gap) - phi_top, or bridgeNoPotential()
    // (0 too in a pass that does not update history: a bridge not yet stored)
    if (!pass_updates_)
      return F + notUpdatingImpulse(last < 0. && last != bridgeNoPotential(), cprime, gap, vclose, inv_m, dt) * inv_dt_;
    const bool has_last = last != bridgeNoPotential();
    double J;  // impulse over this step, > 0 repulsive
    // the history keeps phi of the last gap: one logarithm per step apart,
    // none touching
    const double phig = Touching ? log_delta0_ + gap / delta0_ : phi(gap);
    if (has_last) {
      // exact impulse of the law along the displacement of the last step
      J = cprime * ((last + phi_top_) - phig);
      // a viscous force never drives the relative motion and never
      // reverses it within one step (|J| <= m |v|)
      if (J * vclose <= 0.)
        J = relaxImpulse(cprime, gap, vclose, inv_m, dt);
      else if (std::fabs(J) * inv_m > std::fabs(vclose))
        J = vclose / inv_m;
    } else {
      J = firstImpulse(cprime, gap, phig, vclose, inv_m, dt);  // first pass of a bridge
    }
    J = landingImpulse(J, cprime, gap, phig, vclose, inv_m, dt);
    hist[hist_offset_] = phig - phi_top_;
    return F + J * inv_dt_;
  }

  /* Inverse of the mass that bounds the stable lubrication impulse of a
   * pair: 1/mu = n_i/m_i + n_j/m_j, n = bridges of the particle at the
   * previous step (>= 1; the weights n/m are set per particle by beginPass).
   * For an isolated pair mu is the reduced mass m*; with n bridges per
   * particle the impulses of all its bridges together cannot reverse its
   * motion (row sums of the damping matrix stay below 2/dt). */
  inline double inverseLubricationMass(int i, int j) const { return counts0_[3 * i + 2] + counts0_[3 * j + 2]; }

  /* Keep the next step from carrying the pair past the gap at which the law
   * stops it: with the speed v - J/m the pair moves (v - J/m) dt; if that
   * passes the rest gap phi(d_rest) = phi(d) - (v - J/m) m/c', the impulse
   * instead leaves the speed that lands on it (the next pass, bounded by
   * m |v|, then stops the pair there).  For an isolated pair the rest gap is
   * then exact at any dt.  The law's impulse over the next displacement is
   * at most c' |dd| / (max(d_min, 0) + delta0): below the momentum m |v| when
   * c' dt < m (max(d_min, 0) + delta0), so the usual case costs no exp/log. */
  AGGLO_ALWAYS_INLINE double landingImpulse(double J, double cprime, double gap, double phig, double vclose,
                                            double inv_m, double dt) const {
    // the bound below with d_min <= 0: the usual case decided by one product
    if (cprime * dt * inv_m < delta0_) return J;
    return landingImpulseNear(J, cprime, gap, phig, vclose, inv_m, dt);
  }
  AGGLO_COLD double landingImpulseNear(double J, double cprime, double gap, double phig, double vclose, double inv_m,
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
    ++nbridges_[i];
    if (j < nlocal_) ++nbridges_[j];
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
  int hist_offset_;  // the pair's `bridge` value (see noBridge)
  bool active_;
  bool active_all_wet_;  // active_ and every atom type wet: no type test per pair
  bool do_cap_, do_lub_;
  bool cap_explicit_;  // do_cap_ && do_lub_ && lubrication explicit (touchingForce)
  bool formed_;        // the `initial` bridges have been created
  bool pass_updates_;  // the current pass stores history
  bool count_;         // the current pass counts each particle's bridges
  bool tally_;         // a compute contact/forces wants each bridge's force
  bool extras_;        // count_ || tally_
  // the laws' part of the last pair's radii (see radiiChanged)
  double last_ri_, last_rj_, inv_lambda_;
  double gamma_, theta_, vb_, eta_, delta0_, cdecay_;
  double kappa_, drupt_, lam_pref_, lub_pref_, log_delta0_;
  double inv_dt_;    // 1/dt of the pass (stable lubrication)
  double kR_, cprime_;  // kappa R and c' of the last pair's radii
  double **counts_;  // the bridge counters and nlocal of the pass (beginPass)
  double *counts0_;  // their first row: the rows of a LAMMPS per-atom array are contiguous, 3 columns
  double dt_;        // the pass's time step
  double phi_top_;   // subtracted from the stored potentials (see noBridge)
  int nlocal_;
  std::vector<int> n_;  // bridges of each local atom, counted in the pass (count_)
  int *nbridges_;       // n_'s data
  std::vector<char> wet_;
  FixPropertyAtom *fix_counts_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // COHESION_MODEL_RICHEFEU_CAPILLARY_VISCOUS_H_
#endif  // COHESION_MODEL
