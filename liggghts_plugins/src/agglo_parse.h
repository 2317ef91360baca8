/* Strict parsing of keyword values for the plugin's fixes and computes: the
 * whole text must be the number (no trailing characters, no empty string),
 * finite, and for integers without a fractional part.  The caller names the
 * keyword and the allowed range in its error. */
#ifndef AGGLO_PARSE_H
#define AGGLO_PARSE_H

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace agglo {

// a finite floating-point number, the whole of `text`
inline bool parseFinite(const char *text, double &value) {
  if (!text || !*text) return false;
  char *end = 0;
  errno = 0;
  const double x = std::strtod(text, &end);
  if (end == text || *end || errno == ERANGE || !std::isfinite(x)) return false;
  value = x;
  return true;
}

// an integer, the whole of `text` ("1.5", "2x", "" are not)
inline bool parseInteger(const char *text, long &value) {
  if (!text || !*text) return false;
  char *end = 0;
  errno = 0;
  const long x = std::strtol(text, &end, 10);
  if (end == text || *end || errno == ERANGE) return false;
  value = x;
  return true;
}

// whether the keyword arg[iarg] was given before, among the keyword value pairs that start at
// arg[first] (arg[first], arg[first + 2], ... up to iarg - 2): each keyword at most once
inline bool repeatsKeyword(char **arg, int first, int iarg) {
  for (int k = first; k < iarg; k += 2)
    if (!std::strcmp(arg[k], arg[iarg])) return true;
  return false;
}

}  // namespace agglo

#endif
