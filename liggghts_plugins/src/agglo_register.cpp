/* agglo: registration of the project's styles in stock LIGGGHTS 3.8.
 *
 * - contact models: names in ContactModels::Factory, and one pair style and
 *   one wall style per combination of agglo_combinations.h, keyed by the
 *   GranStyle hash exactly as upstream's RegisterGranularStyles does;
 * - the factories' generic fallback is wrapped so that an unregistered
 *   combination naming one of our cohesion models fails with the list of the
 *   registered ones (stock combinations still reach the stock fallback);
 * - fixes and computes: entries in this Modify's style tables;
 * - then the triclinic prd_lamda repair of Domain (upstream/agglo_triclinic_lamda.cpp).
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>
#include <mpi.h>

#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lammps.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "universe.h"

// same order as upstream's granular_styles.h
#include "fix_insert_stream.h"  // must precede pair_gran_base.h
#include "granular_pair_style.h"
#include "granular_wall.h"
#include "contact_models.h"
#include "agglo_combinations.h"
#include "pair_gran_base.h"
#include "fix_wall_gran_base.h"

#include "agglo_access.h"
#include "agglo_plugin.h"
#include "compute_bridges_atom.h"
#include "compute_contact_forces.h"
#include "fix_check_timestep_agglo.h"
#include "fix_stokes_flow.h"
#include "fix_bond_bpm.h"
#include "fix_restart_forces.h"
#include "fix_neighbor_affine.h"

#ifndef AGGLO_VERSION
#define AGGLO_VERSION "0.1.0"
#endif

using namespace LAMMPS_NS;
using namespace LIGGGHTS;

namespace {

struct Combo {
  int normal, tangential, cohesion, rolling, surface;
};

std::vector<Combo> &registered() {
  static std::vector<Combo> combos;
  return combos;
}

// ---- model names, from the generated style headers plus ours -------------
const char *normal_name(int id) {
#define NORMAL_MODEL(ID, NAME, CONST) \
  if (id == CONST) return #NAME;
#include "style_normal_model.h"
#include "agglo_style_normal_model.h"
#undef NORMAL_MODEL
  return "?";
}
const char *tangential_name(int id) {
#define TANGENTIAL_MODEL(ID, NAME, CONST) \
  if (id == CONST) return #NAME;
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
  return id == 0 ? "off" : "?";
}
const char *cohesion_name(int id) {
#define COHESION_MODEL(ID, NAME, CONST) \
  if (id == CONST) return #NAME;
#include "style_cohesion_model.h"
#include "agglo_style_cohesion_model.h"
#undef COHESION_MODEL
  return id == 0 ? "off" : "?";
}
const char *rolling_name(int id) {
#define ROLLING_MODEL(ID, NAME, CONST) \
  if (id == CONST) return #NAME;
#include "style_rolling_model.h"
#undef ROLLING_MODEL
  return id == 0 ? "off" : "?";
}
const char *surface_name(int id) {
#define SURFACE_MODEL(ID, NAME, CONST) \
  if (id == CONST) return #NAME;
#include "style_surface_model.h"
#undef SURFACE_MODEL
  return "?";
}

// ---- one combination ----------------------------------------------------
template <typename T>
PairStyles::IGranularPairStyle *make_pair(LAMMPS *lmp, PairGran *parent, int64_t hash) {
  return new T(lmp, parent, hash);
}
template <typename T>
Walls::IGranularWall *make_wall(LAMMPS *lmp, FixWallGran *parent, int64_t hash) {
  return new T(lmp, parent, hash);
}

template <int N, int T, int C, int R, int S>
int register_one() {
  typedef ContactModels::GranStyle<N, T, C, R, S> Style;
  typedef ContactModels::ContactModel<Style> CModel;
  PairStyles::Factory::instance().addStyle("gran", Style::HASHCODE, &make_pair<PairStyles::Granular<CModel> >);
  Walls::Factory::instance().addStyle("gran", Style::HASHCODE, &make_wall<Walls::Granular<CModel> >);
  const Combo c = {N, T, C, R, S};
  registered().push_back(c);
  return 0;
}

// cartesian product of the lists of agglo_combinations.h
template <int N, int T, int C, int R, int... Ss>
void over_surface(agglo::IntList<Ss...>) {
  int expand[] = {register_one<N, T, C, R, Ss>()...};
  (void)expand;
}
template <int N, int T, int C, int... Rs>
void over_rolling(agglo::IntList<Rs...>) {
  int expand[] = {(over_surface<N, T, C, Rs>(agglo::SurfaceModels()), 0)...};
  (void)expand;
}
template <int N, int C, int... Ts>
void over_tangential(agglo::IntList<Ts...>) {
  int expand[] = {(over_rolling<N, Ts, C>(agglo::RollingModels()), 0)...};
  (void)expand;
}
template <int C, int... Ns>
void over_normal(agglo::IntList<Ns...>) {
  int expand[] = {(over_tangential<Ns, C>(agglo::TangentialModels()), 0)...};
  (void)expand;
}
template <int C>
void register_cohesion() {
  over_normal<C>(agglo::NormalModels());
}
// a project normal model with stock cohesion off
template <int N>
void register_normal() {
  over_tangential<N, ContactModels::COHESION_OFF>(agglo::TangentialModels());
}

// ---- fallback for unregistered combinations -----------------------------
typedef PairStyles::IGranularPairStyle *(*PairCreator)(LAMMPS *, PairGran *, int64_t);
typedef Walls::IGranularWall *(*WallCreator)(LAMMPS *, FixWallGran *, int64_t);
PairCreator stock_generic_pair = 0;
WallCreator stock_generic_wall = 0;

std::string list_names(const std::set<int> &ids, const char *(*name)(int)) {
  std::string out;
  for (std::set<int>::const_iterator it = ids.begin(); it != ids.end(); ++it) {
    if (!out.empty()) out += ", ";
    out += name(*it);
  }
  return out;
}

std::string registered_description(int cohesion) {
  std::set<int> n, t, r, s;
  int count = 0;
  for (size_t k = 0; k < registered().size(); ++k) {
    const Combo &c = registered()[k];
    if (c.cohesion != cohesion) continue;
    n.insert(c.normal);
    t.insert(c.tangential);
    r.insert(c.rolling);
    s.insert(c.surface);
    ++count;
  }
  std::ostringstream os;
  os << "model {" << list_names(n, normal_name) << "} x tangential {" << list_names(t, tangential_name)
     << "} x rolling_friction {" << list_names(r, rolling_name) << "} x surface {" << list_names(s, surface_name)
     << "} (" << count << " combinations)";
  return os.str();
}

[[noreturn]] void unregistered(LAMMPS *lmp, int64_t hash, const char *where) {
  const int n = hash & 63, t = (hash >> 6) & 63, c = (hash >> 12) & 63, r = (hash >> 18) & 63, s = (hash >> 24) & 63;
  std::ostringstream os;
  os << where << ": the contact model combination model " << normal_name(n) << " tangential " << tangential_name(t)
     << " cohesion " << cohesion_name(c) << " rolling_friction " << rolling_name(r) << " surface "
     << surface_name(s) << " is not compiled into the agglo plugin. Registered for cohesion " << cohesion_name(c)
     << ": " << registered_description(c)
     << ". Add the missing model to liggghts_plugins/src/agglo_combinations.h and rebuild.";
  lmp->error->all(FLERR, os.str().c_str());
  throw 0;  // not reached: error->all exits
}

bool is_agglo_cohesion(int64_t hash) {
  const int n = hash & 63, c = (hash >> 12) & 63;
  return (c >= agglo::FIRST_AGGLO_COHESION_ID && c <= agglo::LAST_AGGLO_COHESION_ID) ||
         n >= agglo::FIRST_AGGLO_NORMAL_ID;
}

PairStyles::IGranularPairStyle *fallback_pair(LAMMPS *lmp, PairGran *parent, int64_t hash) {
  if (is_agglo_cohesion(hash)) unregistered(lmp, hash, "pair_style gran");
  return stock_generic_pair(lmp, parent, hash);
}
Walls::IGranularWall *fallback_wall(LAMMPS *lmp, FixWallGran *parent, int64_t hash) {
  if (is_agglo_cohesion(hash)) unregistered(lmp, hash, "fix wall/gran");
  return stock_generic_wall(lmp, parent, hash);
}

// ---- readable errors for misspelt model names ---------------------------
typedef int64_t (*VariantSelector)(int &, char **&, Custom_contact_models);

template <const char *(*Name)(int)>
std::string names_of(int lo, int hi, bool with_off) {
  std::string out = with_off ? "off" : "";
  for (int id = lo; id <= hi; ++id) {
    const char *n = Name(id);
    if (std::string(n) == "?" || std::string(n) == "off") continue;
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

// (Factory::get*ModelId answers 0 for a name it does not know, so names are
// checked against the generated style headers plus the project's models)
bool listed(const std::string &names, const std::string &name) {
  std::string::size_type start = 0;
  while (start <= names.size()) {
    std::string::size_type end = names.find(", ", start);
    if (end == std::string::npos) end = names.size();
    if (names.compare(start, end - start, name) == 0) return true;
    start = end + 2;
  }
  return false;
}

void report_unknown_models(int narg0, char **args0) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) return;
  for (int k = 0; k + 1 < narg0; ++k) {
    const std::string key = args0[k], name = args0[k + 1];
    std::string known;
    if (key == "model")
      known = names_of<normal_name>(0, 63, false);
    else if (key == "tangential")
      known = names_of<tangential_name>(1, 63, true);
    else if (key == "cohesion")
      known = names_of<cohesion_name>(1, 63, true);
    else if (key == "rolling_friction")
      known = names_of<rolling_name>(1, 63, true);
    else if (key == "surface")
      known = names_of<surface_name>(0, 63, false);
    else
      continue;
    if (!listed(known, name))
      std::fprintf(stderr, "agglo: unknown %s model '%s'; known %s models: %s\n", key.c_str(), name.c_str(),
                   key.c_str(), known.c_str());
  }
}

/* Wraps ContactModels::Factory::select: when it rejects the model line, say
 * which name is unknown and list the known ones (stock and agglo). */
int64_t select_with_diagnostics(int &narg, char **&args, Custom_contact_models ccm) {
  const int narg0 = narg;
  char **args0 = args;
  // the stock selector throws on an unknown name (PairGranProxy catches it
  // and reports "Invalid model specified")
  try {
    const int64_t hash = ContactModels::Factory::select(narg, args, ccm);
    if (hash >= 0) return hash;
  } catch (...) {
    report_unknown_models(narg0, args0);
    throw;
  }
  report_unknown_models(narg0, args0);
  return -1;
}

void install_fallbacks() {
  stock_generic_pair = reinterpret_cast<PairCreator>(dlsym(
      RTLD_DEFAULT,
      "_ZN9LAMMPS_NS22RegisterGranularStyles26create_pair_style_instanceIN8LIGGGHTS10PairStyles8GranularINS2_"
      "13ContactModels12ContactModelINS5_9GranStyleILi9ELi0ELi0ELi0ELi0EEEEEEEEEPNS3_18IGranularPairStyleEPNS_"
      "6LAMMPSEPNS_8PairGranEl"));
  stock_generic_wall = reinterpret_cast<WallCreator>(dlsym(
      RTLD_DEFAULT,
      "_ZN9LAMMPS_NS22RegisterGranularStyles26create_wall_style_instanceIN8LIGGGHTS5Walls8GranularINS2_"
      "13ContactModels12ContactModelINS5_9GranStyleILi9ELi0ELi0ELi0ELi0EEEEEEEEEPNS3_13IGranularWallEPNS_"
      "6LAMMPSEPNS_11FixWallGranEl"));
  if (!stock_generic_pair || !stock_generic_wall) {
    // keep the stock fallback untouched; unregistered combinations then fail
    // with LIGGGHTS' own "Unknown cohesion model"
    std::fprintf(stderr, "agglo: warning: stock generic granular style not found, keeping it\n");
    return;
  }
  const int64_t generic = Utils::generate_gran_hashcode(ContactModels::NORMAL_OFF, ContactModels::TANGENTIAL_OFF,
                                                        ContactModels::COHESION_OFF, ContactModels::ROLLING_OFF, 0);
  // replacing an entry makes the factory print a collision warning on cerr
  std::streambuf *saved = std::cerr.rdbuf(0);
  PairStyles::Factory::instance().addStyle("gran", generic, &fallback_pair);
  Walls::Factory::instance().addStyle("gran", generic, &fallback_wall);
  PairStyles::Factory::instance().addVariantSelector("gran", &select_with_diagnostics);
  Walls::Factory::instance().addVariantSelector("gran", &select_with_diagnostics);
  std::cerr.rdbuf(saved);
  std::cerr.clear();
}

template <typename T>
Compute *compute_creator(LAMMPS *lmp, int iarg, int narg, char **arg) {
  return new T(lmp, iarg, narg, arg);
}

template <typename T>
Fix *fix_creator(LAMMPS *lmp, int narg, char **arg) {
  return new T(lmp, narg, arg);
}

// the project's computes and fixes: THE lists
struct ComputeEntry {
  const char *name;
  agglo::access::ComputeCreator create;
};
const ComputeEntry agglo_computes[] = {
    {"bridges/atom", &compute_creator<ComputeBridgesAtom>},
    {"contact/forces", &compute_creator<ComputeContactForces>},
};
struct FixEntry {
  const char *name;
  agglo::access::FixCreator create;
};
const FixEntry agglo_fixes[] = {
    {"stokes/flow", &fix_creator<FixStokesFlow>},
    {"bond/bpm", &fix_creator<FixBondBPM>},
    {"agglo/restart/forces", &fix_creator<FixRestartForces>},
    {"neighbor/affine", &fix_creator<FixNeighborAffine>},
    {"check/timestep/agglo", &fix_creator<FixCheckTimestepAgglo>},
};

void install_modify_styles(Modify *modify) {
  agglo::access::ComputeMap *computes = agglo::access::compute_map(modify);
  for (size_t k = 0; k < sizeof(agglo_computes) / sizeof(agglo_computes[0]); ++k)
    (*computes)[agglo_computes[k].name] = agglo_computes[k].create;
  agglo::access::FixMap *fixes = agglo::access::fix_map(modify);
  for (size_t k = 0; k < sizeof(agglo_fixes) / sizeof(agglo_fixes[0]); ++k)
    (*fixes)[agglo_fixes[k].name] = agglo_fixes[k].create;
}

}  // namespace

extern "C" {

AGGLO_API void agglo_register_contact_styles() {
  static bool done = false;
  if (done) return;
  done = true;
  ContactModels::Factory &models = ContactModels::Factory::instance();
#define COHESION_MODEL(ID, NAME, CONST) models.addCohesionModel(#NAME, CONST);
#include "agglo_style_cohesion_model.h"
#undef COHESION_MODEL
#define COHESION_MODEL(ID, NAME, CONST) register_cohesion<ContactModels::ID>();
#include "agglo_style_cohesion_model.h"
#undef COHESION_MODEL
#define NORMAL_MODEL(ID, NAME, CONST) models.addNormalModel(#NAME, CONST);
#include "agglo_style_normal_model.h"
#undef NORMAL_MODEL
#define NORMAL_MODEL(ID, NAME, CONST) register_normal<ContactModels::ID>();
#include "agglo_style_normal_model.h"
#undef NORMAL_MODEL
}

AGGLO_API void agglo_install(LAMMPS *lmp, Modify *modify) {
  agglo_register_contact_styles();
  // the LAMMPS constructor registers the stock granular styles (generic
  // fallback included) before it creates Modify, so ours goes in here
  install_fallbacks();
  install_modify_styles(modify);
  agglo_repair_triclinic_lamda(lmp);  // upstream/agglo_triclinic_lamda.cpp
}

AGGLO_API void agglo_print_styles(void *file) {
  FILE *out = file ? static_cast<FILE *>(file) : stdout;
  agglo_register_contact_styles();
  std::fprintf(out, "\nagglo plugin %s styles:\n", AGGLO_VERSION);
  std::set<int> cohesions;
  std::set<int> normals;
  for (size_t k = 0; k < registered().size(); ++k) {
    if (registered()[k].cohesion != 0) cohesions.insert(registered()[k].cohesion);
    if (registered()[k].normal >= agglo::FIRST_AGGLO_NORMAL_ID) normals.insert(registered()[k].normal);
  }
  for (std::set<int>::const_iterator it = normals.begin(); it != normals.end(); ++it)
    std::fprintf(out, "  normal model    %-28s with cohesion off and with every cohesion model below\n",
                 normal_name(*it));
  for (std::set<int>::const_iterator it = cohesions.begin(); it != cohesions.end(); ++it)
    std::fprintf(out, "  cohesion model  %-28s %s\n", cohesion_name(*it), registered_description(*it).c_str());
  for (size_t k = 0; k < sizeof(agglo_computes) / sizeof(agglo_computes[0]); ++k)
    std::fprintf(out, "  compute style   %s\n", agglo_computes[k].name);
  for (size_t k = 0; k < sizeof(agglo_fixes) / sizeof(agglo_fixes[0]); ++k)
    std::fprintf(out, "  fix style       %s\n", agglo_fixes[k].name);
  std::fprintf(out, "\n");
}

AGGLO_API const char *agglo_version() { return AGGLO_VERSION; }
}
