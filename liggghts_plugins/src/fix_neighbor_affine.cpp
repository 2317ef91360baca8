#include "fix_neighbor_affine.h"

#include <mpi.h>

#include <cmath>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

FixNeighborAffine::FixNeighborAffine(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), lambda_(0), maxhold_(0), nhold_(0), forced_(0) {
  if (narg != 3)
    error->all(FLERR, "fix neighbor/affine takes no arguments (fix ID all neighbor/affine; it decides the "
                      "rebuilds for all atoms, the group is ignored)");
  force_reneighbor = 1;
  next_reneighbor = -1;
  scalar_flag = 1;  // f_ID: rebuilds forced in the current run
  global_freq = 1;
  extscalar = 0;
  for (int k = 0; k < 6; ++k) hinv_hold_[k] = 0.;
}

FixNeighborAffine::~FixNeighborAffine() { memory->destroy(lambda_); }

int FixNeighborAffine::setmask() { return FixConst::PRE_NEIGHBOR | FixConst::POST_INTEGRATE; }

void FixNeighborAffine::init() {
  if (neighbor->skin <= 0.)
    error->all(FLERR, "fix neighbor/affine: the neighbour skin is 0 (neighbor SKIN bin): every step needs a "
                      "rebuild, the fix has nothing to decide");
  if (neighbor->neigh_once())
    error->all(FLERR, "fix neighbor/affine: 'neigh_modify once yes' also switches off the rebuilds a fix "
                      "forces (LIGGGHTS 3.8); use 'neigh_modify delay 0 every 1000000 check yes'");
  if (neighbor->every < 1000 && comm->me == 0)
    error->warning(FLERR, "fix neighbor/affine: LAMMPS' own distance check still runs every few steps "
                          "(neigh_modify every < 1000) and rebuilds whenever the box changed; use "
                          "'neigh_modify delay 0 every 1000000 check yes' so that this fix decides the rebuilds");
  forced_ = 0;
  next_reneighbor = -1;
}

void FixNeighborAffine::setup_pre_neighbor() { record(); }

void FixNeighborAffine::pre_neighbor() { record(); }

/* positions as fractions of the box at the build */
void FixNeighborAffine::record() {
  const int nlocal = atom->nlocal;
  if (nlocal > maxhold_) {
    maxhold_ = atom->nmax > nlocal ? atom->nmax : nlocal;
    memory->destroy(lambda_);
    memory->create(lambda_, maxhold_, 3, "neighbor/affine:lambda");
  }
  double **x = atom->x;
  for (int i = 0; i < nlocal; ++i) domain->x2lamda(x[i], lambda_[i]);
  nhold_ = nlocal;
  for (int k = 0; k < 6; ++k) hinv_hold_[k] = domain->h_inv[k];
}

/* after the drift, before Neighbor::decide(): force a rebuild where a pair
 * outside the lists could have come within the force cutoff */
void FixNeighborAffine::post_integrate() {
  const double *h = domain->h;
  const double *lo = domain->boxlo;
  // F - 1 with F = H G^-1, G the box at the build (both upper triangular, Voigt order xx yy zz yz xz xy)
  const double *gi = hinv_hold_;
  const double a00 = h[0] * gi[0] - 1., a11 = h[1] * gi[1] - 1., a22 = h[2] * gi[2] - 1.;
  const double f01 = h[0] * gi[5] + h[5] * gi[1];
  const double f12 = h[1] * gi[3] + h[3] * gi[2];
  const double f02 = h[0] * gi[4] + h[5] * gi[3] + h[4] * gi[2];
  const double eps = std::sqrt(a00 * a00 + a11 * a11 + a22 * a22 + f01 * f01 + f12 * f12 + f02 * f02);

  // the affine image of each build position, lo + H lambda (LAMMPS' lamda2x written out: every step, every atom)
  double **x = atom->x;
  const int n = atom->nlocal < nhold_ ? atom->nlocal : nhold_;
  double dmax2 = 0.;
  for (int i = 0; i < n; ++i) {
    const double *l = lambda_[i];
    const double ax = lo[0] + h[0] * l[0] + h[5] * l[1] + h[4] * l[2];
    const double ay = lo[1] + h[1] * l[1] + h[3] * l[2];
    const double az = lo[2] + h[2] * l[2];
    const double dx = x[i][0] - ax, dy = x[i][1] - ay, dz = x[i][2] - az;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > dmax2) dmax2 = d2;
  }
  // an atom added or deleted since the build (on any rank) also needs one
  double mine = atom->nlocal != nhold_ ? HUGE_VAL : std::sqrt(dmax2), dmax = mine;
  MPI_Allreduce(&mine, &dmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (2. * dmax + eps * neighbor->cutneighmax >= neighbor->skin) {
    next_reneighbor = update->ntimestep;
    ++forced_;
  }
}

double FixNeighborAffine::compute_scalar() { return static_cast<double>(forced_); }

double FixNeighborAffine::memory_usage() { return 3. * maxhold_ * sizeof(double); }
