// The explicit instantiations that expose the private members declared in
// agglo_access.h (one translation unit, so the friends are defined once).
#include <mpi.h>
#include "lammps.h"
#include "modify.h"
#include "settings.h"
#include "agglo_access.h"

namespace agglo {
namespace access {
template struct Steal<ModifyFixMap, &LAMMPS_NS::Modify::fix_map>;
template struct Steal<ModifyComputeMap, &LAMMPS_NS::Modify::compute_map>;
template struct Steal<SettingsMap, &::Settings::settings>;

FixMap *fix_map(LAMMPS_NS::Modify *modify) { return modify->*get(ModifyFixMap()); }
ComputeMap *compute_map(LAMMPS_NS::Modify *modify) { return modify->*get(ModifyComputeMap()); }
SettingMap *setting_map(::Settings *settings) { return &(settings->*get(SettingsMap())); }
}  // namespace access
}  // namespace agglo
