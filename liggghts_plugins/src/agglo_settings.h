/* agglo: keyword settings with named options on the pair-style line.
 *
 * Stock Settings offers only on/off, yes/no and double keywords; its generic
 * registerSetting<> is private.  registerEnum() adds an EnumSetting<int> to
 * the same keyword table (reached through agglo_access.h), so a keyword such as
 * `bridge_formation initial|contact` is parsed, validated and reported by
 * LIGGGHTS exactly like its own keywords.
 */
#ifndef AGGLO_SETTINGS_H
#define AGGLO_SETTINGS_H

#include <string>
#include <utility>
#include <vector>

#include "settings.h"
#include "agglo_access.h"

namespace agglo {

typedef std::vector<std::pair<std::string, int> > EnumOptions;

inline void registerEnum(::Settings &settings, const std::string &name, int &target,
                         const EnumOptions &options, const std::string &default_option) {
  access::SettingMap &table = *access::setting_map(&settings);
  EnumSetting<int> *setting = 0;
  access::SettingMap::iterator it = table.find(name);
  if (it == table.end()) {
    setting = new EnumSetting<int>(name);
    for (size_t k = 0; k < options.size(); ++k) setting->addOption(options[k].first, options[k].second);
    setting->setDefault(default_option);
    table[name] = setting;
  } else {
    setting = dynamic_cast<EnumSetting<int> *>(it->second);
  }
  if (setting) setting->registerTarget(target);
}

}  // namespace agglo

#endif
