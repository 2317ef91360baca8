/* ----------------------------------------------------------------------
   agglo: cohesion model hamaker for LIGGGHTS 3.8

   Van der Waals attraction of two spheres (Hamaker, sphere-sphere limit for
   gaps small against the radii), the shear-fragmentation paper; see docs/models/hamaker.md.

   Pair i, j with radii Ri, Rj and surface gap d (negative when overlapping):
     h = max(d, h0)
     F = -A Ri Rj / (6 (Ri + Rj) h^2)   for d <= h_c, 0 beyond
   along the line of centres (negative = attractive).  While the particles
   touch or overlap (d <= h0) the force is its maximum
     F_max = A Ri Rj / (6 (Ri + Rj) h0^2)   (= A a / (12 h0^2) for Ri = Rj = a).

   Properties (fix property/global):
     hamakerConstant       A  [J]  scalar (> 0), or peratomtypepair (>= 0;
                                   0 switches the attraction off for that
                                   pair of types)
     vdwMinSeparation      h0 [m]  scalar, > 0
     vdwCutoffSeparation   h_c [m] scalar, > h0
   The truncation F(h_c)/F(h0) = (h0/h_c)^2 is printed; above 1 % a warning.
   Pairs of types with A = 0 return after one table lookup; when every A is
   0 the model is inactive and the neighbour range is not extended.
   No history: the force depends on the present positions only, so it is
   the same after read_restart, after migration and under any rank count.
------------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_HAMAKER,hamaker,49)
#else

#ifndef COHESION_MODEL_HAMAKER_H_
#define COHESION_MODEL_HAMAKER_H_

#include <mpi.h>
#include <cmath>
#include <cstdio>
#include <vector>

#include "atom.h"
#include "cohesion_model_base.h"
#include "comm.h"
#include "contact_models.h"
#include "error.h"
#include "fix_property_global.h"
#include "modify.h"
#include "neighbor.h"

#include "agglo_model_support.h"
#include "agglo_limits.h"

namespace LIGGGHTS {
namespace ContactModels {

static const int COHESION_HAMAKER = 49;

template <>
class CohesionModel<COHESION_HAMAKER> : public CohesionModelBase {
 public:
  // fix check/timestep/agglo: the van der Waals force's gradient at the minimum separation h0
  static void timestepLimits(const agglo::limits::Deck &d, const agglo::limits::Pair &p,
                             const agglo::limits::Add &add) {
    if (!d.h0 || !(d.hamS || d.hamP)) return;
    const double A = d.hamS ? d.hamS->compute_scalar() : d.hamP->compute_array(p.i - 1, p.j - 1);
    const double h = d.h0->compute_scalar();
    if (A > 0.)
      add("van der Waals gradient (h0)",
          agglo::limits::dampedLimit(p.ms, A * p.ri * p.rj / (3. * (p.ri + p.rj) * h * h * h), 0.), true);
  }

  CohesionModel(LAMMPS *lmp, IContactHistorySetup *, class ContactModelBase *cmb)
      : CohesionModelBase(lmp, 0, cmb), is_wall_(cmb->is_wall()), active_(false), ntypes_(0), h0_(0.), hc_(0.),
        inv_h0sq_(0.) {}

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

  void connectToProperties(PropertyRegistry &) {
    agglo::warnLostAtoms(lmp, "cohesion model hamaker");
    if (is_wall_) {
      if (comm->me == 0)
        error->warning(FLERR, "cohesion model hamaker: walls do not attract, a wall/gran with this model gets the "
                              "plain contact only");
      return;
    }
    readHamaker();
    h0_ = scalarProperty("vdwMinSeparation", "h0, minimum surface separation of the van der Waals law [m]", 0.,
                         "> 0");
    hc_ = scalarProperty("vdwCutoffSeparation", "h_c, surface gap beyond which the attraction is zero [m]", 0.,
                         "> 0");
    if (!(hc_ > h0_)) {
      char msg[512];
      snprintf(msg, sizeof msg,
               "cohesion model hamaker: property vdwCutoffSeparation = %g is not allowed (h_c must be > "
               "vdwMinSeparation h0 = %g)",
               hc_, h0_);
      error->all(FLERR, msg);
    }
    inv_h0sq_ = 1. / (h0_ * h0_);
    active_ = false;
    for (size_t k = 0; k < a_.size(); ++k) active_ = active_ || a_[k] > 0.;
    if (!active_) {
      if (comm->me == 0)
        error->warning(FLERR, "cohesion model hamaker: hamakerConstant is 0 for every pair of types, no attraction");
      return;
    }
    // surfacesClose must run out to h_c for the smallest attracting pair
    const double rmin = minAttractingRadius();
    if (rmin > 0.) {
      // h << R is the law's range of validity (Hamaker's sphere-sphere limit)
      const std::vector<char> every_type(ntypes_ + 1, 1);
      agglo::requireLengthBelow(lmp, caller(), "vdwCutoffSeparation", hc_, "h_c", hc_,
                                "the largest particle's diameter", 2. * agglo::maxRadiusOfTypes(lmp, every_type));
      agglo::requireLengthBelow(lmp, caller(), "vdwMinSeparation", h0_, "h0", h0_, "the smallest attracting "
                                "particle's radius", rmin);
      neighbor->register_contact_dist_factor(1. + 1.001 * hc_ / (2. * rmin));
    }
    else if (comm->me == 0)
      error->warning(FLERR, "cohesion model hamaker: no attracting particle exists yet, so the contact range is not "
                            "extended to vdwCutoffSeparation; create the particles before the first run (or set "
                            "neigh_modify contact_distance_factor)");
    if (comm->me == 0) {
      const double trunc = (h0_ / hc_) * (h0_ / hc_);
      char msg[512];
      snprintf(msg, sizeof msg,
               "cohesion model hamaker: h0 = %g m, h_c = %g m, truncation F(h_c)/F_max = %.3g%s\n", h0_, hc_, trunc,
               rmin > 0. ? "" : " (no particles yet)");
      if (screen) fputs(msg, screen);
      if (logfile) fputs(msg, logfile);
      if (trunc > 0.01) {
        snprintf(msg, sizeof msg,
                 "cohesion model hamaker: the attraction is cut off at F(h_c)/F_max = %.3g > 1 %%; raise "
                 "vdwCutoffSeparation to >= 10 h0 = %g m for a negligible truncation",
                 trunc, 10. * h0_);
        error->warning(FLERR, msg);
      }
    }
  }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    if (is_wall_ || !active_) return;
    const double A = a_[sidata.itype * (ntypes_ + 1) + sidata.jtype];
    if (A == 0.) return;
    // touching: h = h0 (the gap is below h0 whatever the overlap)
    const double ri = sidata.radi, rj = sidata.radj;
    const double Fn = -A * ri * rj / (6. * (ri + rj)) * inv_h0sq_;
    addForce(Fn, sidata.en, i_forces, j_forces);
  }

  void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces) {
    if (is_wall_ || !active_) return;
    const double A = a_[scdata.itype * (ntypes_ + 1) + scdata.jtype];
    if (A == 0.) return;
    const double r = std::sqrt(scdata.rsq);
    const double gap = r - scdata.radsum;
    if (gap > hc_) return;
    const double h = gap > h0_ ? gap : h0_;
    const double ri = scdata.radi, rj = scdata.radj;
    const double Fn = -A * ri * rj / (6. * (ri + rj) * h * h);
    const double rinv = 1. / r;
    const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
    scdata.has_force_update = true;
    addForce(Fn, en, i_forces, j_forces);
  }

 private:
  static const char *caller() { return "cohesion model hamaker"; }
  static constexpr double kMaxHamaker = 1e-16;  // J, 100x the largest measured Hamaker constant

  inline void addForce(double Fn, const double *en, ForceData &i_forces, ForceData &j_forces) const {
    agglo::addNormalForce(Fn, en, i_forces, j_forces);
  }

  /* A per pair of types, flattened (ntypes+1)^2, index itype*(ntypes+1)+jtype */
  void readHamaker() {
    char msg[640];
    ntypes_ = atom->ntypes;
    a_.assign((ntypes_ + 1) * (ntypes_ + 1), 0.);
    Fix *any = modify->find_fix_property("hamakerConstant", "property/global", "peratomtypepair", ntypes_, ntypes_,
                                         caller(), false);
    if (any) {
      FixPropertyGlobal *fix = static_cast<FixPropertyGlobal *>(any);
      for (int i = 1; i <= ntypes_; ++i)
        for (int j = 1; j <= ntypes_; ++j) {
          const double A = fix->compute_array(i - 1, j - 1);
          if (!(A >= 0. && A <= kMaxHamaker)) {
            snprintf(msg, sizeof msg,
                     "%s: property hamakerConstant = %g for atom types %d %d is not allowed (A must be in [0, 1e-16] "
                     "J in the peratomtypepair form, 0 = no attraction between these types; measured Hamaker "
                     "constants lie within 1e-21 to 1e-18 J)",
                     caller(), A, i, j);
            error->all(FLERR, msg);
          }
          a_[i * (ntypes_ + 1) + j] = A;
        }
      return;
    }
    FixPropertyGlobal *fix = static_cast<FixPropertyGlobal *>(
        modify->find_fix_property("hamakerConstant", "property/global", "scalar", 0, 0, caller(), false));
    if (!fix) {
      snprintf(msg, sizeof msg,
               "%s needs 'fix ID all property/global hamakerConstant scalar <A>' (Hamaker constant [J], > 0) or "
               "'... hamakerConstant peratomtypepair %d <A11> <A12> ...' (>= 0); no such fix is defined",
               caller(), ntypes_);
      error->all(FLERR, msg);
    }
    const double A = fix->compute_scalar();
    if (!(A > 0. && A <= kMaxHamaker)) {
      snprintf(msg, sizeof msg,
               "%s: property hamakerConstant = %g is not allowed (the Hamaker constant A must be in (0, 1e-16] J: "
               "measured ones lie within 1e-21 to 1e-18 J; to switch the attraction off between some types give "
               "it as peratomtypepair with 0 entries)",
               caller(), A);
      error->all(FLERR, msg);
    }
    for (size_t k = 0; k < a_.size(); ++k) a_[k] = A;
  }

  double scalarProperty(const char *name, const char *meaning, double lo, const char *allowed) {
    return agglo::scalarProperty(lmp, caller(), name, meaning, lo, HUGE_VAL, false, false, allowed);
  }

  double minAttractingRadius() const {
    std::vector<char> attracts(ntypes_ + 1, 0);
    for (int i = 1; i <= ntypes_; ++i)
      for (int j = 1; j <= ntypes_; ++j) attracts[i] = attracts[i] || a_[i * (ntypes_ + 1) + j] > 0.;
    return agglo::minRadiusOfTypes(lmp, attracts);
  }

  const bool is_wall_;
  bool active_;
  int ntypes_;
  double h0_, hc_, inv_h0sq_;
  std::vector<double> a_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // COHESION_MODEL_HAMAKER_H_
#endif  // COHESION_MODEL
