#include <mpi.h>
#include "compute_bridges_atom.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeBridgesAtom::ComputeBridgesAtom(LAMMPS *lmp, int &iarg, int narg, char **arg)
    : Compute(lmp, iarg, narg, arg), nmax_(0), values_(0), fix_counts_(0) {
  if (iarg != narg) error->all(FLERR, "Illegal compute bridges/atom command: it takes no arguments after the style");
  peratom_flag = 1;
  size_peratom_cols = 2;
}

ComputeBridgesAtom::~ComputeBridgesAtom() { memory->destroy(values_); }

void ComputeBridgesAtom::init() {
  fix_counts_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("agglo_bridge_counts", "property/atom", "vector", 2, 0, style, false));
  if (!fix_counts_)
    error->all(FLERR,
               "compute bridges/atom needs a pair_style gran with cohesion richefeu/capillary/viscous defined before "
               "it (the model keeps the counters)");
}

void ComputeBridgesAtom::compute_peratom() {
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax_) {
    memory->destroy(values_);
    nmax_ = atom->nmax;
    memory->create(values_, nmax_, 2, "bridges/atom:values");
    array_atom = values_;
  }
  double **counts = fix_counts_->array_atom;
  const int nlocal = atom->nlocal;
  int *mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    const bool in = mask[i] & groupbit;
    values_[i][0] = in ? counts[i][0] : 0.;
    values_[i][1] = in ? counts[i][1] : 0.;
  }
}

double ComputeBridgesAtom::memory_usage() { return 2.0 * nmax_ * sizeof(double); }
