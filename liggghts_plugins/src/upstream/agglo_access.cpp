// The explicit instantiations that expose the private members declared in
// agglo_access.h (one translation unit, so the friends are defined once).
#include <mpi.h>
#include "lammps.h"
#include "modify.h"
#include "settings.h"
#include "output.h"
#include "pointers.h"
#include "thermo.h"
#include "agglo_access.h"

namespace agglo {
namespace access {
template struct Steal<ModifyFixMap, &LAMMPS_NS::Modify::fix_map>;
template struct Steal<ModifyComputeMap, &LAMMPS_NS::Modify::compute_map>;
template struct Steal<SettingsMap, &::Settings::settings>;

struct PointersLmp {
  typedef LAMMPS_NS::LAMMPS *LAMMPS_NS::Pointers::*type;
  friend type get(PointersLmp);
};
struct OutputNextRestart {
  typedef LAMMPS_NS::bigint LAMMPS_NS::Output::*type;
  friend type get(OutputNextRestart);
};
struct OutputRestartFlag {
  typedef bool LAMMPS_NS::Output::*type;
  friend type get(OutputRestartFlag);
};
template struct Steal<PointersLmp, &LAMMPS_NS::Pointers::lmp>;
template struct Steal<OutputNextRestart, &LAMMPS_NS::Output::next_restart>;
template struct Steal<OutputRestartFlag, &LAMMPS_NS::Output::restart_flag>;
struct ThermoLostFlag {
  typedef int LAMMPS_NS::Thermo::*type;
  friend type get(ThermoLostFlag);
};
template struct Steal<ThermoLostFlag, &LAMMPS_NS::Thermo::lostflag>;

FixMap *fix_map(LAMMPS_NS::Modify *modify) { return modify->*get(ModifyFixMap()); }
ComputeMap *compute_map(LAMMPS_NS::Modify *modify) { return modify->*get(ModifyComputeMap()); }
SettingMap *setting_map(::Settings *settings) { return &(settings->*get(SettingsMap())); }
LAMMPS_NS::LAMMPS *lmp_of(LAMMPS_NS::Pointers *object) { return object->*get(PointersLmp()); }
bool restart_due(LAMMPS_NS::Output *output, long long step) {
  return (output->*get(OutputRestartFlag())) && step == output->*get(OutputNextRestart());
}
bool lost_is_error(LAMMPS_NS::Output *output) {
  enum { IGNORE, WARN, ERROR };  // Thermo's values of lostflag (thermo.cpp)
  return output && output->thermo && output->thermo->*get(ThermoLostFlag()) == ERROR;
}
}  // namespace access
}  // namespace agglo
