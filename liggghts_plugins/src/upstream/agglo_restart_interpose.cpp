/* Interposes four members of LAMMPS_NS::PairGranProxy (the `pair_style gran`
 * of libliggghts) to carry the pair style's arguments through restart files.
 *
 * Stock LIGGGHTS 3.8 writes only the contact models' hash code into a restart
 * file and, on read_restart, rebuilds the models from it without calling
 * settings(): every keyword of the pair_style line is lost (our cohesion
 * models' settings, `tangential_damping`, `limitForce`, ...), and members that
 * only registerSettings() initialises keep whatever the allocator left (the
 * hertz model's tangential_damping, for one).  A stock-style continuation
 * (read_restart, pair_coeff, no pair_style) then runs another model silently.
 *
 * Here: settings() remembers its arguments; write_restart_settings() appends
 * them (agglo_restart_settings.cpp) after the hash code; read_restart_settings()
 * reads them back and, instead of the stock reader, calls settings() with
 * them (as `pair_style` does on a fresh pair style) and checks the hash code,
 * so the restored pair style is the one that was written.  A restart file without them (written by a
 * stock LIGGGHTS) marks the pair style; init_granular() then stops the run
 * with an error unless pair_style was given again.  Like agglo_interpose.cpp,
 * this file must not include the class's header (the extern "C" definitions
 * carry the members' mangled names).
 */
#include "agglo_original.h"
#include "agglo_plugin.h"
#include "agglo_restart_settings.h"

namespace {
using agglo::original;

typedef void (*SettingsFn)(void *, int, char **);
typedef void (*WriteFn)(void *, FILE *);
typedef void (*ReadFn)(void *, FILE *, int, int);
typedef void (*InitFn)(void *);
}  // namespace

extern "C" {

AGGLO_API void _ZN9LAMMPS_NS13PairGranProxy8settingsEiPPc(void *self, int nargs, char **args) {
  static SettingsFn f = original<SettingsFn>("_ZN9LAMMPS_NS13PairGranProxy8settingsEiPPc");
  agglo::restart::validate_arguments(self, nargs, args);
  f(self, nargs, args);
  agglo::restart::remember_settings(self, nargs, args);
}

AGGLO_API void _ZN9LAMMPS_NS13PairGranProxy22write_restart_settingsEP8_IO_FILE(void *self, FILE *fp) {
  static WriteFn f = original<WriteFn>("_ZN9LAMMPS_NS13PairGranProxy22write_restart_settingsEP8_IO_FILE");
  f(self, fp);
  agglo::restart::write_settings(self, fp);
}

AGGLO_API void _ZN9LAMMPS_NS13PairGranProxy21read_restart_settingsEP8_IO_FILEii(void *self, FILE *fp, int major,
                                                                                  int minor) {
  static ReadFn f = original<ReadFn>("_ZN9LAMMPS_NS13PairGranProxy21read_restart_settingsEP8_IO_FILEii");
  if (!agglo::restart::read_settings(self, fp)) f(self, fp, major, minor);
}

AGGLO_API void _ZN9LAMMPS_NS13PairGranProxy13init_granularEv(void *self) {
  static InitFn f = original<InitFn>("_ZN9LAMMPS_NS13PairGranProxy13init_granularEv");
  agglo::restart::check_settings(self);
  f(self);
}
}
