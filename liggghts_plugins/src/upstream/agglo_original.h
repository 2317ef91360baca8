/* agglo: the libliggghts definition of a symbol this plugin interposes
 * (dlsym RTLD_NEXT); aborts with the symbol's name when it is missing. */
#ifndef AGGLO_ORIGINAL_H
#define AGGLO_ORIGINAL_H

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>
#include <cstdio>
#include <cstdlib>

namespace agglo {
template <typename F>
F original(const char *symbol) {
  void *p = dlsym(RTLD_NEXT, symbol);
  if (!p) {
    std::fprintf(stderr, "agglo: cannot find %s in libliggghts (%s)\n", symbol, dlerror());
    std::abort();
  }
  return reinterpret_cast<F>(p);
}
}  // namespace agglo

#endif
