#include <mpi.h>
#include "compute_bridges_atom.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cstdio>
#include <cstring>

#include "agglo_model_support.h"

using namespace LAMMPS_NS;

namespace agglo {
namespace bridges {
namespace {
struct Marks {
  bigint counted, skipped;
  Marks() : counted(-1), skipped(-1) {}
};
Marks &marks() {
  static Marks m;
  return m;
}
}  // namespace

bool wanted_at(LAMMPS *lmp, bigint step) {
  for (int k = 0; k < lmp->modify->ncompute; ++k) {
    Compute *c = lmp->modify->compute[k];
    if (std::strcmp(c->style, "bridges/atom") == 0 && c->matchstep(step)) return true;
  }
  return false;
}
void counted_at(bigint step) { marks().counted = step; }
void skipped_at(bigint step) { marks().skipped = step; }
bigint stale_step() { return marks().skipped >= 0 && marks().skipped != marks().counted ? marks().skipped : -1; }
}  // namespace bridges
}  // namespace agglo

ComputeBridgesAtom::ComputeBridgesAtom(LAMMPS *lmp, int &iarg, int narg, char **arg)
    : Compute(lmp, iarg, narg, arg), nmax_(0), values_(0), fix_counts_(0) {
  if (iarg != narg) error->all(FLERR, "Illegal compute bridges/atom command: it takes no arguments after the style");
  peratom_flag = 1;
  size_peratom_cols = 2;
  // the steps it will be invoked at (thermo, dumps, fix ave/..., fix print
  // announce them): the bridge model counts only there
  timeflag = 1;
}

ComputeBridgesAtom::~ComputeBridgesAtom() { memory->destroy(values_); }

void ComputeBridgesAtom::init() {
  Fix *fix = modify->find_fix_id("agglo_bridge_counts");
  fix_counts_ = fix && std::strcmp(fix->style, "property/atom") == 0 ? static_cast<FixPropertyAtom *>(fix) : 0;
  // without a liquid-bridge model there are no bridges: report zeros
  if (!fix_counts_ && comm->me == 0)
    error->warning(FLERR,
                   "compute bridges/atom: no pair_style gran with cohesion richefeu/capillary/viscous, all counts are 0");
}

void ComputeBridgesAtom::compute_peratom() {
  invoked_peratom = update->ntimestep;
  if (fix_counts_ && agglo::bridges::stale_step() == update->ntimestep) {
    char msg[512];
    snprintf(msg, sizeof msg,
             "compute bridges/atom: invoked at step " BIGINT_FORMAT
             " without being announced for it, so the bridges of that step were not counted (the model counts "
             "them only at the steps the outputs that use the compute announce: thermo, dump, fix ave/*, fix "
             "print); read it through one of those, or at the last step of a run",
             update->ntimestep);
    error->all(FLERR, msg);
  }
  if (atom->nmax > nmax_) {
    memory->destroy(values_);
    nmax_ = atom->nmax;
    memory->create(values_, nmax_, 2, "bridges/atom:values");
    array_atom = values_;
  }
  double **counts = fix_counts_ ? fix_counts_->array_atom : 0;
  const int nlocal = atom->nlocal;
  int *mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    const bool in = counts && (mask[i] & groupbit);
    values_[i][0] = in ? counts[i][0] : 0.;
    values_[i][1] = in ? counts[i][1] : 0.;
  }
}

double ComputeBridgesAtom::memory_usage() { return 2.0 * nmax_ * sizeof(double); }
