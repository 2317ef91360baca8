/* ----------------------------------------------------------------------
   agglo: cohesion model constant/capillary for LIGGGHTS 3.8

   The minimal capillary model of seed 002 (Herminghaus): a bridge forms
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
    if (is_wall_) {
      if (comm->me == 0)
        error->warning(FLERR, "cohesion model constant/capillary: walls are dry, a wall/gran with this model gets "
                              "the plain contact only");
      return;
    }
    const double sigma = scalarProperty("surfaceTension", "sigma, surface tension [N/m]", 0., true, ">= 0");
    sstar_ = scalarProperty("bridgeRuptureDistance", "s*, surface gap at which a bridge breaks [m]", 0., false,
                            "> 0");
    twopisigma_ = 2. * M_PI * sigma;
    readWetTypes();
    ensureCountsFix();
    bool any_wet = false;
    for (size_t t = 1; t < wet_.size(); ++t) any_wet = any_wet || wet_[t];
    active_ = any_wet && twopisigma_ > 0.;
    if (!active_) return;
    const double rmin = minWetRadius();
    if (rmin > 0.)
      neighbor->register_contact_dist_factor(1. + 1.1 * sstar_ / (2. * rmin));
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
    const double rinv = 1. / r;
    const double en[3] = {scdata.delta[0] * rinv, scdata.delta[1] * rinv, scdata.delta[2] * rinv};
    scdata.has_force_update = true;
    addForce(F, en, i_forces, j_forces);
  }

 private:
  static const char *caller() { return "cohesion model constant/capillary"; }

  inline void addForce(double Fn, const double *en, ForceData &i_forces, ForceData &j_forces) const {
    const double fx = Fn * en[0], fy = Fn * en[1], fz = Fn * en[2];
    i_forces.delta_F[0] += fx;
    i_forces.delta_F[1] += fy;
    i_forces.delta_F[2] += fz;
    j_forces.delta_F[0] -= fx;
    j_forces.delta_F[1] -= fy;
    j_forces.delta_F[2] -= fz;
  }

  // the same per-atom counters as richefeu/capillary/viscous (compute bridges/atom)
  void ensureCountsFix() {
    Fix *existing = modify->find_fix_id("agglo_bridge_counts");
    fix_counts_ = existing && std::strcmp(existing->style, "property/atom") == 0
                      ? static_cast<FixPropertyAtom *>(existing)
                      : 0;
    if (!fix_counts_) {
      const char *fixarg[11] = {"agglo_bridge_counts", "all", "property/atom", "agglo_bridge_counts", "vector",
                                "yes", "yes", "no", "0", "0", "0"};
      fix_counts_ = modify->add_fix_property_atom(11, const_cast<char **>(fixarg), caller());
      fix_counts_->just_created = 0;
    }
  }
  inline void countBridge(int i, int j) {
    if (!fix_counts_) return;
    double **c = fix_counts_->array_atom;
    if (i < atom->nlocal) c[i][0] += 1.;
    if (j < atom->nlocal) c[j][0] += 1.;
  }
  inline void countLost(int i, int j) {
    if (!fix_counts_) return;
    double **c = fix_counts_->array_atom;
    if (i < atom->nlocal) c[i][1] += 1.;
    if (j < atom->nlocal) c[j][1] += 1.;
  }

  double scalarProperty(const char *name, const char *meaning, double lo, bool lo_incl, const char *allowed) {
    FixPropertyGlobal *fix = static_cast<FixPropertyGlobal *>(
        modify->find_fix_property(name, "property/global", "scalar", 0, 0, caller(), false));
    char msg[512];
    if (!fix) {
      snprintf(msg, sizeof msg,
               "%s needs 'fix ID all property/global %s scalar <value>' (%s, allowed %s); no such fix is defined",
               caller(), name, meaning, allowed);
      error->all(FLERR, msg);
    }
    const double value = fix->compute_scalar();
    const bool ok = (lo_incl ? value >= lo : value > lo) && !std::isinf(value) && value == value;
    if (!ok) {
      snprintf(msg, sizeof msg, "%s: property %s = %g is not allowed (%s must be %s)", caller(), name, value, meaning,
               allowed);
      error->all(FLERR, msg);
    }
    return value;
  }

  void readWetTypes() {
    const int ntypes = atom->ntypes;
    wet_.assign(ntypes + 1, 1);
    wet_[0] = 0;
    FixPropertyGlobal *fix = static_cast<FixPropertyGlobal *>(
        modify->find_fix_property("wetTypes", "property/global", "peratomtype", 0, 0, caller(), false));
    if (!fix) return;
    char msg[512];
    if (fix->size_vector != ntypes) {
      snprintf(msg, sizeof msg, "%s: property wetTypes has %d values, but there are %d atom types", caller(),
               fix->size_vector, ntypes);
      error->all(FLERR, msg);
    }
    for (int t = 1; t <= ntypes; ++t) {
      const double w = fix->compute_vector(t - 1);
      if (w != 0. && w != 1.) {
        snprintf(msg, sizeof msg, "%s: property wetTypes value %g for atom type %d is not allowed (0 = dry, 1 = wet)",
                 caller(), w, t);
        error->all(FLERR, msg);
      }
      wet_[t] = w == 1.;
    }
  }

  double minWetRadius() const {
    double rmin = HUGE_VAL;
    for (int k = 0; k < atom->nlocal; ++k)
      if (wet_[atom->type[k]] && atom->radius[k] < rmin) rmin = atom->radius[k];
    double all = rmin;
    MPI_Allreduce(&rmin, &all, 1, MPI_DOUBLE, MPI_MIN, world);
    return all < HUGE_VAL ? all : 0.;
  }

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
