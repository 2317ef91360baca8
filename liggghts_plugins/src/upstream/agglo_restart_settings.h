/* agglo: the pair style's arguments in restart files (see agglo_restart_interpose.cpp). */
#ifndef AGGLO_RESTART_SETTINGS_H
#define AGGLO_RESTART_SETTINGS_H

#include <cstdio>
#include <string>
#include <vector>

namespace agglo {
namespace restart {
/* Remember the arguments of a PairGranProxy's settings() call. */
void remember_settings(void *pair, int nargs, char **args);
/* Proc 0: append the remembered arguments to the restart file. */
void write_settings(void *pair, FILE *fp);
/* All procs, in place of the stock reader: hash code and arguments (proc 0
 * reads, broadcasts), then settings() with them; true when done.  A file
 * without them (stock layout) is left at the hash code for the stock reader,
 * the pair style is marked, and false is returned. */
bool read_settings(void *pair, FILE *fp);
/* The remembered arguments of a pair style (NULL if none). */
const std::vector<std::string> *settings_of(void *pair);
/* error->all if the pair style was restored without its settings. */
void check_settings(void *pair);
// the pair_style line's keywords each with one value, none twice (error naming the keyword)
void validate_arguments(void *pair, int nargs, char **args);
}  // namespace restart
}  // namespace agglo

#endif
