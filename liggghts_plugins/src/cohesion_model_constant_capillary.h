/* ----------------------------------------------------------------------
   agglo: cohesion model constant/capillary for LIGGGHTS 3.8

   The minimal capillary model of the rafts paper (Herminghaus): a bridge forms
   when two wet particles touch and pulls them together with the constant
   force
     F = -2 pi sigma sqrt(Ri Rj)
   along the line of centres until their surface gap exceeds s*; then it is
   gone until they touch again.  See docs/models/constant_capillary.md.

   Properties (fix property/global):
     surfaceTension          sigma [N/m] scalar, >= 0 (0: no force)
     bridgeRuptureDistance   s* [m]      scalar, > 0
     wetTypes                peratomtype 0/1 (optional; default: all wet)
   History: one value per pair (bridge present), so bridges survive
   neighbour-list rebuilds, migration and restart files (fix contacthistory).
   Per-atom bridge counts go to compute bridges/atom (as for
   richefeu/capillary/viscous).
------------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_CONSTANT_CAPILLARY,constant/capillary,50)
#else

#ifndef COHESION_MODEL_CONSTANT_CAPILLARY_H_
#define COHESION_MODEL_CONSTANT_CAPILLARY_H_

#include <mpi.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "atom.h"
#include "cohesion_model_base.h"
#include "comm.h"
#include "contact_models.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "modify.h"
#include "neighbor.h"

#include "agglo_model_support.h"
#include "agglo_limits.h"
#include "agglo_tally.h"

namespace LIGGGHTS {
namespace ContactModels {

static const int COHESION_CONSTANT_CAPILLARY = 50;

template <>
class CohesionModel<COHESION_CONSTANT_CAPILLARY> : public CohesionModelBase {
 public:
  CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb)
      : CohesionModelBase(lmp, hsetup, cmb), is_wall_(cmb->is_wall()), state_offset_(-1), active_(false),
        twopisigma_(0.), sstar_(0.), fix_counts_(0) {
    if (!is_wall_) state_offset_ = hsetup->add_history_value("bridge_constant", "0");
  }
  ~CohesionModel() { agglo::tally::bridge_model_active(this, false); }

  // fix check/timestep/agglo: a constant force sets no limit of its own; the softcore contact's
  // limit at the capillary balance is the softcore model's (normal_model_softcore.h)
  static void timestepLimits(const agglo::limits::Deck &, const agglo::limits::Pair &, const agglo::limits::Add &) {}

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {
    if (!is_wall_) ensureCountsFix();
  }
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {
    if (is_wall_ || !active_ || !fix_counts_) return;
    double **counts = fix_counts_->array_atom;
    for (int k = 0; k < atom->nlocal; ++k) counts[k][0] = 0.;
  }

  void connectToProperties(PropertyRegistry &) {
    agglo::warnLostAtoms(lmp, "cohesion model constant/capillary");
    if (is_wall_) {
      if (comm->me == 0)
        error->warning(FLERR, "cohesion model constant/capillary: walls are dry, a wall/gran with this model gets "
                              "the plain contact only");
      return;
    }
    const double sigma = agglo::scalarProperty(lmp, caller(), "surfaceTension", "sigma, surface tension [N/m]", 0.,
                                               1e3, true, true, "in [0, 1e3] N/m (no liquid exceeds about 2.5 N/m)");
    sstar_ = agglo::scalarProperty(lmp, caller(), "bridgeRuptureDistance",
                                   "s*, surface gap at which a bridge breaks [m]", 0., HUGE_VAL, false, false, "> 0");
    twopisigma_ = 2. * M_PI * sigma;
    readWetTypes();
    ensureCountsFix();
    bool any_wet = false;
    for (size_t t = 1; t < wet_.size(); ++t) any_wet = any_wet || wet_[t];
    active_ = any_wet && twopisigma_ > 0.;
    agglo::tally::bridge_model_active(this, active_);  // compute contact/forces ... contacts bridged
    if (!active_) return;
    const double rmin = minWetRadius();
    if (rmin > 0.) {
      agglo::requireLengthBelow(lmp, caller(), "bridgeRuptureDistance", sstar_, "s*", sstar_,
                                "the largest wet particle's diameter", 2. * agglo::maxRadiusOfTypes(lmp, wet_));
      neighbor->register_contact_dist_factor(1. + 1.1 * sstar_ / (2. * rmin));
    }
    else if (comm->me == 0)
      error->warning(FLERR, "cohesion model constant/capillary: no wet particle exists yet, so the contact range is "
                            "not extended to s*; create the particles before the first run");
  }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    if (is_wall_ || !active_ || !wet_[sidata.itype] || !wet_[sidata.jtype]) return;
    // touching: a bridge exists (formed now if it did not)
    if (sidata.computeflag && sidata.shearupdate) sidata.contact_history[state_offset_] = 1.;
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;
    countBridge(sidata.i, sidata.j);
    const double F = -twopisigma_ * std::sqrt(sidata.radi * sidata.radj);
    agglo::tally::mark_bridged(sidata.i, sidata.j, F);  // for compute contact/forces ... contacts bridged
    addForce(F, sidata.en, i_forces, j_forces);
  }

  void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces) {
    if (is_wall_ || !active_ || !wet_[scdata.itype] || !wet_[scdata.jtype]) return;
    double &state = scdata.contact_history[state_offset_];
    if (state < 0.5) return;
    const double r = std::sqrt(scdata.rsq);
    const double gap = r - scdata.radsum;
    if (gap > sstar_) {
      if (scdata.computeflag && scdata.shearupdate) {
        state = 0.;
        countLost(scdata.i, scdata.j);
      }
      return;
    }
    if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
    countBridge(scdata.i, scdata.j);
    const double F = -twopisigma_ * std::sqrt(scdata.radi * scdata.radj);
    agglo::tally::mark_bridged(scdata.i, scdata.j, F);  // for compute contact/forces ... contacts bridged
    const double rinv = 1. / r;
    const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
    scdata.has_force_update = true;
    addForce(F, en, i_forces, j_forces);
  }

 private:
  static const char *caller() { return "cohesion model constant/capillary"; }

  inline void addForce(double Fn, const double *en, ForceData &i_forces, ForceData &j_forces) const {
    agglo::addNormalForce(Fn, en, i_forces, j_forces);
  }
  // the same per-atom counters as richefeu/capillary/viscous (compute bridges/atom)
  void ensureCountsFix() { fix_counts_ = agglo::bridgeCountsFix(lmp, caller()); }
  inline void countBridge(int i, int j) { agglo::countPair(fix_counts_, 0, i, j, atom->nlocal); }
  inline void countLost(int i, int j) { agglo::countPair(fix_counts_, 1, i, j, atom->nlocal); }
  // optional: without wetTypes every type is wet
  void readWetTypes() { wet_ = agglo::readTypeFlags(lmp, caller(), "wetTypes", false); }
  double minWetRadius() const { return agglo::minRadiusOfTypes(lmp, wet_); }

  const bool is_wall_;
  int state_offset_;
  bool active_;
  double twopisigma_, sstar_;
  std::vector<char> wet_;
  FixPropertyAtom *fix_counts_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // COHESION_MODEL_CONSTANT_CAPILLARY_H_
#endif  // COHESION_MODEL
