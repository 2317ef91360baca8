#include "fix_restart_forces.h"

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "update.h"
#include "agglo_access.h"

#include <cstring>

using namespace LAMMPS_NS;


FixRestartForces::FixRestartForces(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), saved_(0), have_(0), restored_(false) {
  if (narg != 3) error->all(FLERR, "fix agglo/restart/forces takes no arguments (the plugin adds it itself)");
  if (!atom->torque) error->all(FLERR, "fix agglo/restart/forces needs atoms with torque (atom_style granular)");
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nmax; ++i) have_[i] = 0;
}

FixRestartForces::~FixRestartForces() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(saved_);
  memory->destroy(have_);
}

// setup() is called for every fix; end_of_step for the restart files written during a run
int FixRestartForces::setmask() { return FixConst::END_OF_STEP; }

/* A restart file written during a run (`restart N ...`) packs the contact
 * history from the per-atom arrays of fix contacthistory, which LIGGGHTS 3.8
 * fills from the neighbour lists only in pre_exchange, i.e. on reneighbouring
 * steps: the file would carry the history of the last reneighbouring.  On the
 * steps a restart file is due, fill them now (the output comes after
 * end_of_step; the neighbour lists keep their own copy, so the run is not
 * changed). */
void FixRestartForces::end_of_step() {
  if (!agglo::access::restart_due(output, update->ntimestep)) return;
  for (int k = 0; k < modify->nfix; ++k)
    if (std::strcmp(modify->fix[k]->style, "contacthistory") == 0) modify->fix[k]->pre_exchange();
}

/* The setup pass of a run: on the first run after read_restart, the forces
 * the integrator had at the step of the restart file replace the ones just
 * computed (this fix is the last one, so after every setup contribution). */
void FixRestartForces::setup(int) {
  int any = restored_ ? 1 : 0, all = 0;
  MPI_Allreduce(&any, &all, 1, MPI_INT, MPI_MAX, world);
  if (!all) return;
  double **f = atom->f, **torque = atom->torque;
  int missing = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!have_[i]) {
      ++missing;
      continue;
    }
    for (int q = 0; q < 3; ++q) {
      f[i][q] = saved_[i][q];
      torque[i][q] = saved_[i][3 + q];
    }
    have_[i] = 0;
  }
  int missing_all = 0;
  MPI_Allreduce(&missing, &missing_all, 1, MPI_INT, MPI_SUM, world);
  if (missing_all && comm->me == 0)
    error->warning(FLERR, "fix agglo/restart/forces: atoms added after read_restart keep the setup forces");
  restored_ = false;
}

void FixRestartForces::grow_arrays(int nmax) {
  memory->grow(saved_, nmax, 6, "agglo/restart/forces:saved");
  memory->grow(have_, nmax, "agglo/restart/forces:have");
}

void FixRestartForces::copy_arrays(int i, int j, int) {
  have_[j] = have_[i];
  for (int q = 0; q < 6; ++q) saved_[j][q] = saved_[i][q];
}

int FixRestartForces::pack_exchange(int i, double *buf) {
  buf[0] = have_[i];
  for (int q = 0; q < 6; ++q) buf[1 + q] = saved_[i][q];
  return 7;
}

int FixRestartForces::unpack_exchange(int nlocal, double *buf) {
  have_[nlocal] = static_cast<int>(buf[0]);
  for (int q = 0; q < 6; ++q) saved_[nlocal][q] = buf[1 + q];
  return 7;
}

// the forces and torques of the step the restart file is written at
int FixRestartForces::pack_restart(int i, double *buf) {
  buf[0] = 7;
  for (int q = 0; q < 3; ++q) {
    buf[1 + q] = atom->f[i][q];
    buf[4 + q] = atom->torque[i][q];
  }
  return 7;
}

void FixRestartForces::unpack_restart(int nlocal, int nth) {
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  ++m;
  for (int q = 0; q < 6; ++q) saved_[nlocal][q] = extra[nlocal][m++];
  have_[nlocal] = 1;
  restored_ = true;
}

int FixRestartForces::size_restart(int) { return 7; }

int FixRestartForces::maxsize_restart() { return 7; }

double FixRestartForces::memory_usage() { return double(atom->nmax) * (6 * sizeof(double) + sizeof(int)); }
