/* Interposes LAMMPS_NS::Modify::Modify(LAMMPS*) (complete-object constructor).
 *
 * LAMMPS::create() builds a new Modify at start-up and after every `clear`
 * command, and each Modify constructor fills fresh fix/compute style tables.
 * Exporting the constructor's symbol from this library (linked before
 * libliggghts, or preloaded) makes libliggghts' own call resolve here; we run
 * the original constructor, found with dlsym(RTLD_NEXT), then install the
 * project's styles.  This file must not include modify.h: the C++ declaration
 * of the constructor would clash with the extern "C" definition below.
 */
#include "agglo_original.h"
#include "agglo_plugin.h"

namespace {
typedef void (*ModifyCtor)(void *self, void *lmp);
}  // namespace

extern "C" AGGLO_API void _ZN9LAMMPS_NS6ModifyC1EPNS_6LAMMPSE(void *self, void *lmp) {
  static ModifyCtor ctor = agglo::original<ModifyCtor>("_ZN9LAMMPS_NS6ModifyC1EPNS_6LAMMPSE");
  ctor(self, lmp);
  agglo_install(static_cast<LAMMPS_NS::LAMMPS *>(lmp), static_cast<LAMMPS_NS::Modify *>(self));
}
