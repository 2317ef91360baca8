/* Fails if the regenerated style_*.h headers differ from what the installed
 * libliggghts.so was built with:
 *  - every contact model of the generated headers has the same id in the
 *    library's ContactModels::Factory;
 *  - the fix and compute style tables that the library's Modify constructor
 *    fills are exactly the styles listed in style_fix.h / style_compute.h.
 * Built without the agglo plugin, so nothing of ours is in the tables.
 * (pair, atom, region, ... lists are compared with `liggghts -h` in pytest.)
 */
#include <mpi.h>

#include <cstdio>
#include <set>
#include <string>

#include "contact_models.h"
#include "lammps.h"
#include "modify.h"

#include "agglo_access.h"

using namespace LAMMPS_NS;
using namespace LIGGGHTS;

static int failures = 0;

static void check_id(const char *kind, const std::string &name, int expected, int got) {
  if (expected != got) {
    std::printf("MISMATCH %s model '%s': header id %d, library id %d\n", kind, name.c_str(), expected, got);
    ++failures;
  }
}

template <typename Map>
static void compare(const char *kind, const std::set<std::string> &header, const Map &library) {
  std::set<std::string> lib;
  for (typename Map::const_iterator it = library.begin(); it != library.end(); ++it) lib.insert(it->first);
  for (std::set<std::string>::const_iterator it = header.begin(); it != header.end(); ++it)
    if (!lib.count(*it)) {
      std::printf("MISMATCH %s style '%s' is in the generated header but not in the library\n", kind, it->c_str());
      ++failures;
    }
  for (std::set<std::string>::const_iterator it = lib.begin(); it != lib.end(); ++it)
    if (!header.count(*it)) {
      std::printf("MISMATCH %s style '%s' is in the library but not in the generated header\n", kind, it->c_str());
      ++failures;
    }
  std::printf("%s styles: %zu in headers, %zu in library\n", kind, header.size(), lib.size());
}

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  ContactModels::Factory &f = ContactModels::Factory::instance();
  int nmodels = 0;
#define SURFACE_MODEL(ID, NAME, CONST) check_id("surface", #NAME, CONST, f.getSurfaceModelId(#NAME)), ++nmodels;
#include "style_surface_model.h"
#undef SURFACE_MODEL
#define NORMAL_MODEL(ID, NAME, CONST) check_id("normal", #NAME, CONST, f.getNormalModelId(#NAME)), ++nmodels;
#include "style_normal_model.h"
#undef NORMAL_MODEL
#define TANGENTIAL_MODEL(ID, NAME, CONST) check_id("tangential", #NAME, CONST, f.getTangentialModelId(#NAME)), ++nmodels;
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
#define COHESION_MODEL(ID, NAME, CONST) check_id("cohesion", #NAME, CONST, f.getCohesionModelId(#NAME)), ++nmodels;
#include "style_cohesion_model.h"
#undef COHESION_MODEL
#define ROLLING_MODEL(ID, NAME, CONST) check_id("rolling", #NAME, CONST, f.getRollingModelId(#NAME)), ++nmodels;
#include "style_rolling_model.h"
#undef ROLLING_MODEL
  std::printf("contact models checked: %d\n", nmodels);

  std::set<std::string> fixes, computes;
#define FIX_CLASS
#define FixStyle(key, Class) fixes.insert(#key);
#include "style_fix.h"
#undef FixStyle
#undef FIX_CLASS
#define COMPUTE_CLASS
#define ComputeStyle(key, Class) computes.insert(#key);
#include "style_compute.h"
#undef ComputeStyle
#undef COMPUTE_CLASS

  const char *args[] = {"agglo_style_check", "-log", "none", "-screen", "none"};
  LAMMPS *lmp = new LAMMPS(5, const_cast<char **>(args), MPI_COMM_WORLD);
  compare("fix", fixes, *agglo::access::fix_map(lmp->modify));
  compare("compute", computes, *agglo::access::compute_map(lmp->modify));
  delete lmp;
  std::printf(failures ? "FAILED: %d mismatches\n" : "OK: generated style headers match the library\n", failures);
  MPI_Finalize();
  return failures ? 1 : 0;
}
