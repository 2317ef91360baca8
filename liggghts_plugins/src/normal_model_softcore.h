/* ----------------------------------------------------------------------
   agglo: normal model softcore for LIGGGHTS 3.8

   Soft-core repulsion of the rafts paper (Eq. 1), after Herminghaus' minimal
   model of wet rafts: for overlap delta = Ri + Rj - r > 0
     F_n = (3 A / 2) sqrt(delta)
   along the line of centres, no damping, no tangential stiffness (the
   seed's particles are frictionless: use tangential no_history, whose force
   -gamma_t v_t is then zero).  Diverging stiffness at zero overlap, which
   Hertz (delta^(3/2)) does not have.

   Property (fix property/global):
     softcorePrefactor  A [N m^-1/2]  peratomtypepair, > 0
   (the rafts paper: A = 100 sigma D^(1/2)).  See docs/models/softcore.md.
------------------------------------------------------------------------- */

#ifdef NORMAL_MODEL
NORMAL_MODEL(SOFTCORE,softcore,48)
#else

#ifndef NORMAL_MODEL_SOFTCORE_H_
#define NORMAL_MODEL_SOFTCORE_H_

#include <cmath>
#include <cstdio>
#include <vector>

#include "atom.h"
#include "contact_models.h"
#include "error.h"
#include "fix_property_global.h"
#include "modify.h"
#include "normal_model_base.h"
#include "agglo_model_support.h"
#include "agglo_limits.h"

namespace LIGGGHTS {
namespace ContactModels {

static const int SOFTCORE = 48;

template <>
class NormalModel<SOFTCORE> : public NormalModelBase {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
      : NormalModelBase(lmp, hsetup, c), ntypes_(0) {}

  // fix check/timestep/agglo: the contact at the overlap where the repulsion balances the
  // rafts' constant capillary force (the cohesion it is made for)
  static void timestepLimits(const agglo::limits::Deck &d, const agglo::limits::Pair &p,
                             const agglo::limits::Add &add) {
    if (!d.softA || d.cohesion != "constant/capillary" || !d.gamma) return;
    const double A = d.softA->compute_array(p.i - 1, p.j - 1);
    const double F0 = 2. * M_PI * d.gamma->compute_scalar() * std::sqrt(p.ri * p.rj);
    const double overlap = (F0 / (1.5 * A)) * (F0 / (1.5 * A));
    add("softcore (overlap of the capillary balance)",
        agglo::limits::dampedLimit(p.ms, 0.75 * A / std::sqrt(overlap), 0.), false);
  }

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}
  inline double stressStrainExponent() { return 0.5; }

  void connectToProperties(PropertyRegistry &) {
    agglo::warnLostAtoms(lmp, "model softcore");
    char msg[512];
    ntypes_ = atom->ntypes;
    FixPropertyGlobal *fix = static_cast<FixPropertyGlobal *>(modify->find_fix_property(
        "softcorePrefactor", "property/global", "peratomtypepair", ntypes_, ntypes_, "model softcore", false));
    if (!fix) {
      agglo::requireStyle(lmp, "model softcore", "softcorePrefactor", "matrix");
      snprintf(msg, sizeof msg,
               "model softcore needs 'fix ID all property/global softcorePrefactor peratomtypepair %d <A11> <A12> "
               "...' (A [N m^-1/2] > 0, F = 3A/2 sqrt(overlap)); no such fix is defined",
               ntypes_);
      error->all(FLERR, msg);
    }
    half3a_.assign((ntypes_ + 1) * (ntypes_ + 1), 0.);
    for (int i = 1; i <= ntypes_; ++i)
      for (int j = 1; j <= ntypes_; ++j) {
        const double A = fix->compute_array(i - 1, j - 1);
        if (!(A > 0.) || std::isinf(A)) {
          snprintf(msg, sizeof msg,
                   "model softcore: property softcorePrefactor = %g for atom types %d %d is not allowed (A must "
                   "be > 0 N m^-1/2)",
                   A, i, j);
          error->all(FLERR, msg);
        }
        half3a_[i * (ntypes_ + 1) + j] = 1.5 * A;
      }
  }

  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    const double c = half3a_[sidata.itype * (ntypes_ + 1) + sidata.jtype];
    const double root = std::sqrt(sidata.deltan > 0. ? sidata.deltan : 0.);
    const double Fn = c * root;
    sidata.Fn = Fn;
    // tangent stiffness dF/ddelta, for models that ask (none here)
    sidata.kn = root > 0. ? 0.5 * c / root : 0.;
    sidata.kt = 0.;
    sidata.gamman = 0.;
    sidata.gammat = 0.;
    if (sidata.is_wall) {
      const double Fw = Fn * sidata.area_ratio;
      i_forces.delta_F[0] += Fw * sidata.en[0];
      i_forces.delta_F[1] += Fw * sidata.en[1];
      i_forces.delta_F[2] += Fw * sidata.en[2];
    } else {
      const double fx = Fn * sidata.en[0], fy = Fn * sidata.en[1], fz = Fn * sidata.en[2];
      i_forces.delta_F[0] += fx;
      i_forces.delta_F[1] += fy;
      i_forces.delta_F[2] += fz;
      j_forces.delta_F[0] -= fx;
      j_forces.delta_F[1] -= fy;
      j_forces.delta_F[2] -= fz;
    }
  }

 private:
  int ntypes_;
  std::vector<double> half3a_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // NORMAL_MODEL_SOFTCORE_H_
#endif  // NORMAL_MODEL
