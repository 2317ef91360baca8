// The pair style's arguments in restart files: the block after the models'
// hash code is  int64 magic, int32 count, then per argument int32 length and
// its bytes.  The magic's last byte is the layout version of the contact
// history: 1 until richefeu/capillary/viscous kept three values per pair
// (state, last potential, last lubrication force), 2 since it keeps one.  Files written by a stock LIGGGHTS have no block: the reader
// seeks back and marks the pair style (an error at init unless pair_style is
// given again).
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "lammps.h"
#include "comm.h"
#include "error.h"
#include "modify.h"
#include "pointers.h"
#include "pair_gran_proxy.h"
#include "agglo_access.h"
#include "agglo_restart_settings.h"

namespace {
const int64_t MAGIC_V1 = 0x31535067676c6761LL;  // "agglPS1": history layout 1
const int64_t MAGIC = 0x32535067676c6761LL;     // "agglPS2": history layout 2 (written)
// the models whose history changed from layout 1 to 2
const char *const CHANGED_IN_V2[] = {"richefeu/capillary/viscous"};

struct State {
  std::vector<std::string> args;
  bool missing;
  State() : missing(false) {}
};
std::map<void *, State> &states() {
  static std::map<void *, State> table;
  return table;
}

LAMMPS_NS::PairGranProxy *proxy(void *p) { return static_cast<LAMMPS_NS::PairGranProxy *>(p); }
// Pair derives from Pointers protectedly; a C-style cast is the one cast that
// may name an inaccessible base ([expr.cast]/4)
LAMMPS_NS::Pointers *pointers(void *p) { return (LAMMPS_NS::Pointers *)proxy(p); }
}  // namespace

namespace agglo {
namespace restart {

void remember_settings(void *pair, int nargs, char **args) {
  State &s = states()[pair];
  s.args.assign(args, args + nargs);
  s.missing = false;
}

const std::vector<std::string> *settings_of(void *pair) {
  std::map<void *, State>::const_iterator it = states().find(pair);
  return it == states().end() ? 0 : &it->second.args;
}

void write_settings(void *pair, FILE *fp) {
  const State &s = states()[pair];
  fwrite(&MAGIC, sizeof(int64_t), 1, fp);
  int32_t n = static_cast<int32_t>(s.args.size());
  fwrite(&n, sizeof(int32_t), 1, fp);
  for (size_t k = 0; k < s.args.size(); ++k) {
    int32_t len = static_cast<int32_t>(s.args[k].size());
    fwrite(&len, sizeof(int32_t), 1, fp);
    fwrite(s.args[k].data(), 1, len, fp);
  }
}

bool read_settings(void *pair, FILE *fp) {
  LAMMPS_NS::LAMMPS *lmp = access::lmp_of(pointers(pair));
  std::string packed;  // NUL-separated arguments
  int32_t n = -1;
  int64_t hash = 0;
  int version = 0;
  if (lmp->comm->me == 0) {
    long at = std::ftell(fp);
    int64_t magic = 0;
    if (std::fread(&hash, sizeof(int64_t), 1, fp) == 1 && std::fread(&magic, sizeof(int64_t), 1, fp) == 1 &&
        (magic == MAGIC || magic == MAGIC_V1) && std::fread(&n, sizeof(int32_t), 1, fp) == 1 && n >= 0 &&
        n < 100000) {
      version = magic == MAGIC ? 2 : 1;
      for (int32_t k = 0; k < n; ++k) {
        int32_t len = 0;
        if (std::fread(&len, sizeof(int32_t), 1, fp) != 1 || len < 0 || len > 1000000) {
          n = -2;
          break;
        }
        std::string arg(static_cast<size_t>(len), '\0');
        if (len && std::fread(&arg[0], 1, len, fp) != static_cast<size_t>(len)) {
          n = -2;
          break;
        }
        packed += arg;
        packed.push_back('\0');
      }
    } else {
      n = -1;
      std::fseek(fp, at, SEEK_SET);  // stock layout: the original reader takes it from here
    }
  }
  MPI_Bcast(&n, 1, MPI_INT, 0, lmp->world);
  MPI_Bcast(&version, 1, MPI_INT, 0, lmp->world);
  if (n == -2) lmp->error->all(FLERR, "agglo: the pair style settings in this restart file are corrupt");
  State &s = states()[pair];
  if (n < 0) {
    s.args.clear();
    s.missing = true;
    return false;
  }
  MPI_Bcast(&hash, 8, MPI_CHAR, 0, lmp->world);
  int size = static_cast<int>(packed.size());
  MPI_Bcast(&size, 1, MPI_INT, 0, lmp->world);
  packed.resize(static_cast<size_t>(size));
  if (size) MPI_Bcast(&packed[0], size, MPI_CHAR, 0, lmp->world);
  std::vector<std::string> args;
  for (size_t start = 0; start < packed.size();) {
    size_t end = packed.find('\0', start);
    args.push_back(packed.substr(start, end - start));
    start = end + 1;
  }
  std::vector<char *> argv;
  for (size_t k = 0; k < args.size(); ++k) argv.push_back(&args[k][0]);
  std::string line;
  for (size_t k = 0; k < args.size(); ++k) line += " " + args[k];
  if (version < 2)
    for (size_t k = 0; k < args.size(); ++k)
      for (size_t m = 0; m < sizeof CHANGED_IN_V2 / sizeof CHANGED_IN_V2[0]; ++m)
        if (args[k] == CHANGED_IN_V2[m])
          lmp->error->all(FLERR, ("agglo: this restart file (history layout 1) was written before cohesion " +
                                  std::string(CHANGED_IN_V2[m]) +
                                  " kept one history value per pair instead of three; its bridges cannot be "
                                  "read by this version: continue it with the agglo version that wrote it, "
                                  "or restart the run from a data file")
                                     .c_str());
  // what `pair_style gran ...` does on a fresh pair style: models built from
  // the arguments, keywords parsed
  proxy(pair)->settings(static_cast<int>(argv.size()), argv.empty() ? 0 : &argv[0]);
  if (proxy(pair)->hashcode() != hash)
    lmp->error->all(FLERR, ("agglo: pair style gran" + line +
                            " from the restart file does not build the contact models it names").c_str());
  if (lmp->comm->me == 0) {
    if (lmp->screen) std::fprintf(lmp->screen, "agglo: pair_style gran restored from the restart file:%s\n", line.c_str());
    if (lmp->logfile)
      std::fprintf(lmp->logfile, "agglo: pair_style gran restored from the restart file:%s\n", line.c_str());
  }
  return true;
}

void validate_arguments(void *pair, int nargs, char **args) {
  // every keyword of `pair_style gran` takes one value (model, tangential,
  // cohesion, ... and each model's settings); stock LIGGGHTS 3.8 reads the
  // value of a last keyword without one from past the argument list and
  // aborts in std::string, and takes a repeated keyword's last value
  LAMMPS_NS::LAMMPS *lmp = access::lmp_of(pointers(pair));
  char msg[512];
  for (int k = 0; k < nargs; k += 2) {
    const std::string key = args[k] ? args[k] : "";
    if (k + 1 >= nargs) {
      std::snprintf(msg, sizeof msg,
                    "pair_style gran: keyword '%s' has no value (every keyword of the line takes one value)",
                    key.c_str());
      lmp->error->all(FLERR, msg);
    }
    for (int j = 0; j < k; j += 2)
      if (key == args[j]) {
        std::snprintf(msg, sizeof msg, "pair_style gran: keyword '%s' is given twice ('%s' and '%s'); give it once",
                      key.c_str(), args[j + 1], args[k + 1]);
        lmp->error->all(FLERR, msg);
      }
  }
}

void check_settings(void *pair) {
  LAMMPS_NS::LAMMPS *lmp = access::lmp_of(pointers(pair));
  // the forces of the last step through restart files (fix_restart_forces.h):
  // added here, in force->init before modify->init, so that it is the last fix
  // and finds its restart data
  if (lmp->modify->find_fix("agglo_restart_forces") < 0) {
    char a0[] = "agglo_restart_forces", a1[] = "all", a2[] = "agglo/restart/forces";
    char *args[3] = {a0, a1, a2};
    lmp->modify->add_fix(3, args);
  }
  std::map<void *, State>::const_iterator it = states().find(pair);
  if (it == states().end() || !it->second.missing) return;
  lmp->error->all(FLERR,
                  "agglo: pair style gran was read from a restart file without its settings (written by a "
                  "stock LIGGGHTS): LIGGGHTS 3.8 would continue with its keywords at defaults and the models' "
                  "uninitialised members; give the pair_style command again after read_restart");
}

}  // namespace restart
}  // namespace agglo
