/* agglo: access to private and protected members of stock LIGGGHTS 3.8.
 *
 * Modify::fix_map / Modify::compute_map (style tables, rebuilt by every
 * Modify constructor), Settings::settings (the keyword table of a pair
 * style), Pointers::lmp (the LAMMPS instance of a pair style, a protected
 * base) and Output::restart_flag / Output::next_restart are not public.  Explicit instantiation ignores access checking
 * ([temp.explicit]/12), so a template instantiated with a pointer to the
 * private member can hand that pointer out through a friend function.  The tag
 * types live in the same namespace as the accessor template so that the
 * friend is found by argument-dependent lookup.
 */
#ifndef AGGLO_ACCESS_H
#define AGGLO_ACCESS_H

#include <map>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
class Compute;
class Modify;
class Output;
class Pointers;
}  // namespace LAMMPS_NS
class Settings;
class Setting;

namespace agglo {
namespace access {

template <typename Tag, typename Tag::type Member>
struct Steal {
  friend typename Tag::type get(Tag) { return Member; }
};

typedef LAMMPS_NS::Fix *(*FixCreator)(LAMMPS_NS::LAMMPS *, int, char **);
typedef LAMMPS_NS::Compute *(*ComputeCreator)(LAMMPS_NS::LAMMPS *, int, int, char **);
typedef std::map<std::string, FixCreator> FixMap;
typedef std::map<std::string, ComputeCreator> ComputeMap;
typedef std::map<std::string, Setting *> SettingMap;

struct ModifyFixMap {
  typedef FixMap *LAMMPS_NS::Modify::*type;
  friend type get(ModifyFixMap);
};
struct ModifyComputeMap {
  typedef ComputeMap *LAMMPS_NS::Modify::*type;
  friend type get(ModifyComputeMap);
};
struct SettingsMap {
  typedef SettingMap(::Settings::*type);
  friend type get(SettingsMap);
};

// the accessors (defined next to the explicit instantiations)
FixMap *fix_map(LAMMPS_NS::Modify *modify);
ComputeMap *compute_map(LAMMPS_NS::Modify *modify);
SettingMap *setting_map(::Settings *settings);
LAMMPS_NS::LAMMPS *lmp_of(LAMMPS_NS::Pointers *object);
// whether a restart file is written at the end of this step (`restart N` during a run)
bool restart_due(LAMMPS_NS::Output *output, long long step);
// whether thermo_modify lost is `error` (LIGGGHTS' default `ignore` drops atoms that leave the box)
bool lost_is_error(LAMMPS_NS::Output *output);

}  // namespace access
}  // namespace agglo

#endif
