/* Repair of a LIGGGHTS 3.8 defect: the triclinic lamda box of Domain.
 *
 * LAMMPS::create() builds Domain before Modify; upstream LIGGGHTS leaves
 * Domain::prd_lamda and prd_half_lamda at 0 (LAMMPS sets (1,1,1) and
 * (0.5,0.5,0.5)), so a triclinic box gets no ghosts across its periodic
 * boundaries: atoms are lost, runs under MPI hang.  agglo_install() calls this
 * after every Modify constructor (agglo_interpose.cpp).  Test:
 * tests/test_launcher.py (the Lees-Edwards deck with `fix deform ... xy erate
 * ... remap v` keeps every atom, serial and on 2 ranks).
 */
#include "agglo_plugin.h"
#include "domain.h"
#include "lammps.h"

void agglo_repair_triclinic_lamda(LAMMPS_NS::LAMMPS *lmp) {
  if (!lmp->domain) return;
  for (int k = 0; k < 3; ++k) {
    lmp->domain->prd_lamda[k] = 1.0;
    lmp->domain->prd_half_lamda[k] = 0.5;
  }
}
