#include <mpi.h>
#include "fix_bond_bpm.h"

#include "agglo_parse.h"

#include "agglo_model_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_property_global.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

inline double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void cross(const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
inline double norm(const double *a) { return std::sqrt(dot(a, a)); }

/* turn v, perpendicular to the unit vector a, by the smallest rotation that takes a to the unit
 * vector b: v - (v.b)/(1 + a.b) (a + b), Rodrigues' formula for a vector normal to a (exact;
 * no axis, sine or cosine); inv = 1/(1 + a.b) */
inline void align(double *v, const double *a, const double *b, double inv) {
  const double f = dot(v, b) * inv;
  for (int d = 0; d < 3; ++d) v[d] -= f * (a[d] + b[d]);
}

/* rotate v, perpendicular to the unit axis k, about k by the angle with cosine c and sine s */
inline void spin(double *v, const double *k, double c, double s) {
  double kxv[3];
  cross(k, v, kxv);
  for (int d = 0; d < 3; ++d) v[d] = v[d] * c + kxv[d] * s;
}

/* cosine and sine of an angle; a bond turns by far less than 0.01 rad in a step, where the
 * series to t^7 is exact to double precision (its first left-out term is t^8/8! < 3e-21) */
inline void turn(double t, double &c, double &s) {
  if (std::fabs(t) < 1e-2) {
    const double t2 = t * t;
    s = t * (1. - t2 / 6. * (1. - t2 / 20. * (1. - t2 / 42.)));
    c = 1. - 0.5 * t2 * (1. - t2 / 12. * (1. - t2 / 30. * (1. - t2 / 56.)));
  } else {
    c = std::cos(t);
    s = std::sin(t);
  }
}

}  // namespace

FixBondBPM::FixBondBPM(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), nmat_(0), beta_(0.), nb_(0), partner_(0), state_(0), outs_(0), fb_(0), nmax_fb_(0),
      every_(0), criterion_(SUM), seconds_(0.), bond_steps_(0.) {
  char msg[640];
  if (!atom->sphere_flag || !atom->rmass || !atom->omega || !atom->torque)
    error->all(FLERR, "fix bond/bpm needs finite-size spheres with mass (atom_style granular or sphere)");
  if (!atom->tag_enable || !atom->map_style)
    error->all(FLERR, "fix bond/bpm needs atom ids and an atom map (atom_modify map array)");
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) {
      snprintf(msg, sizeof msg, "fix bond/bpm: keyword '%s' needs a value", arg[iarg]);
      error->all(FLERR, msg);
    }
    if (agglo::repeatsKeyword(arg, 3, iarg)) {
      snprintf(msg, sizeof msg, "fix bond/bpm: keyword '%s' is given twice", arg[iarg]);
      error->all(FLERR, msg);
    }
    if (!std::strcmp(arg[iarg], "file"))
      file_ = arg[iarg + 1];
    else if (!std::strcmp(arg[iarg], "out"))
      out_ = arg[iarg + 1];
    else if (!std::strcmp(arg[iarg], "every")) {
      long every = 0;
      if (!agglo::parseInteger(arg[iarg + 1], every) || every < 1 || every > 2147483647L) every = 0;
      every_ = static_cast<int>(every);
      if (every_ < 1) {
        snprintf(msg, sizeof msg, "fix bond/bpm: every = %s is not allowed (a number of steps >= 1)", arg[iarg + 1]);
        error->all(FLERR, msg);
      }
    } else if (!std::strcmp(arg[iarg], "criterion")) {
      if (!std::strcmp(arg[iarg + 1], "sum"))
        criterion_ = SUM;
      else if (!std::strcmp(arg[iarg + 1], "separate"))
        criterion_ = SEPARATE;
      else if (!std::strcmp(arg[iarg + 1], "difference"))
        criterion_ = DIFFERENCE;
      else {
        snprintf(msg, sizeof msg,
                 "fix bond/bpm: criterion = %s is not allowed (sum, separate or difference)", arg[iarg + 1]);
        error->all(FLERR, msg);
      }
    } else {
      snprintf(msg, sizeof msg, "fix bond/bpm: unknown keyword '%s' (known: file out every criterion)",
               arg[iarg]);
      error->all(FLERR, msg);
    }
  }
  restart_peratom = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 0;
  comm_reverse = 12;  // forces, torques and (on virial steps) the per-atom virial
  virial_flag = 1;    // bonds enter compute pressure and compute stress/atom (keyword virial or fix)
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nmax; ++i) nb_[i] = 0;
  // after read_restart the bonds (with their state) come back from the
  // restart file's per-atom data, which LIGGGHTS unpacks after this
  // constructor and which replaces whatever a bond list gave
  const bool restarted = modify->nfix_restart_peratom > 0;
  if (!file_.empty())
    readBonds();
  else if (!restarted)
    error->all(FLERR, "fix bond/bpm needs 'file <bond list>' (lines: id1 id2 r_b material [L0])");
}

FixBondBPM::~FixBondBPM() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(nb_);
  memory->destroy(partner_);
  memory->destroy(state_);
  memory->destroy(outs_);
  memory->destroy(fb_);
}

int FixBondBPM::setmask() {
  int mask = POST_FORCE | POST_RUN;
  if (every_ > 0) mask |= END_OF_STEP;
  return mask;
}

void FixBondBPM::readBonds() {
  char msg[640];
  std::vector<double> rows;  // id1 id2 rb mat L0 line
  int ok = 1;
  std::string bad;
  if (comm->me == 0) {
    std::ifstream in(file_.c_str());
    if (!in) {
      ok = 0;
      bad = "cannot open bond list '" + file_ + "'";
    }
    std::string line;
    int lineno = 0;
    while (ok && std::getline(in, line)) {
      ++lineno;
      const std::string::size_type hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      std::istringstream words(line);
      std::vector<std::string> tok;
      for (std::string w; words >> w;) tok.push_back(w);
      if (tok.empty()) continue;
      if (tok.size() < 4 || tok.size() > 5) {
        ok = 0;
        std::ostringstream os;
        os << file_ << " line " << lineno << ": expected 'id1 id2 r_b material [L0]' (4 or 5 columns), got "
           << tok.size() << " columns";
        bad = os.str();
        break;
      }
      // every column a finite number, the whole word (no trailing characters)
      static const char *const names[] = {"id1", "id2", "r_b", "material", "L0"};
      double val[5] = {0., 0., 0., 0., -1.};
      for (size_t c = 0; c < tok.size() && ok; ++c) {
        char *end = 0;
        val[c] = std::strtod(tok[c].c_str(), &end);
        if (end == tok[c].c_str() || *end != '\0' || !std::isfinite(val[c])) {
          ok = 0;
          std::ostringstream os;
          os << file_ << " line " << lineno << ": " << names[c] << " = '" << tok[c]
             << "' is not allowed (a finite number)";
          bad = os.str();
        }
      }
      if (!ok) break;
      const double a = val[0], b = val[1], rb = val[2], mat = val[3], l0 = val[4];
      if (tok.size() == 5 && !(l0 > 0.)) {
        ok = 0;
        std::ostringstream os;
        os << file_ << " line " << lineno << ": L0 = " << tok[4]
           << " is not allowed (the bond's initial length must be > 0; leave the column out to take the distance "
              "at the first setup)";
        bad = os.str();
        break;
      }
      if (!(rb > 0.) || a < 1 || b < 1 || a == b || a != std::floor(a) || b != std::floor(b) || mat < 1 ||
          mat != std::floor(mat)) {
        ok = 0;
        std::ostringstream os;
        os << file_ << " line " << lineno << ": bond " << a << "-" << b << " with r_b = " << rb << ", material "
           << mat << " is not allowed (ids integers >= 1 and different, r_b > 0, material an integer >= 1)";
        bad = os.str();
        break;
      }
      rows.push_back(a);
      rows.push_back(b);
      rows.push_back(rb);
      rows.push_back(mat);
      rows.push_back(l0);
      rows.push_back(lineno);
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) {
    // every rank stops with rank 0's message (error->all is collective)
    char text[512] = {0};
    if (comm->me == 0) snprintf(text, sizeof text, "%s", bad.c_str());
    MPI_Bcast(text, sizeof text, MPI_CHAR, 0, world);
    snprintf(msg, sizeof msg, "fix bond/bpm: %s", text);
    error->all(FLERR, msg);
  }
  int n = static_cast<int>(rows.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  rows.resize(n);
  if (n) MPI_Bcast(&rows[0], n, MPI_DOUBLE, 0, world);
  const int nbonds = n / 6;
  // every id must exist; every pair once
  std::vector<int> seen(2 * nbonds, 0), all(2 * nbonds, 0);
  for (int k = 0; k < nbonds; ++k)
    for (int e = 0; e < 2; ++e) {
      const int tag = static_cast<int>(rows[6 * k + e]);
      const int i = tag <= atom->map_tag_max ? atom->map(tag) : -1;
      seen[2 * k + e] = (i >= 0 && i < atom->nlocal) ? 1 : 0;
    }
  if (nbonds) MPI_Allreduce(&seen[0], &all[0], 2 * nbonds, MPI_INT, MPI_SUM, world);
  // the radii of both atoms of every bond (from their owners), for the bounds a bond's size has
  std::vector<double> rad(2 * nbonds, 0.), rad_all(2 * nbonds, 0.);
  for (int k = 0; k < nbonds; ++k)
    for (int e = 0; e < 2; ++e)
      if (seen[2 * k + e]) rad[2 * k + e] = atom->radius[atom->map(static_cast<int>(rows[6 * k + e]))];
  if (nbonds) MPI_Allreduce(&rad[0], &rad_all[0], 2 * nbonds, MPI_DOUBLE, MPI_MAX, world);
  std::set<std::pair<int, int> > pairs;
  for (int k = 0; k < nbonds; ++k) {
    const int a = static_cast<int>(rows[6 * k]), b = static_cast<int>(rows[6 * k + 1]);
    for (int e = 0; e < 2; ++e)
      if (all[2 * k + e] != 1) {
        snprintf(msg, sizeof msg, "fix bond/bpm: %s line %d: atom id %d of bond %d-%d does not exist", file_.c_str(),
                 static_cast<int>(rows[6 * k + 5]), e ? b : a, a, b);
        error->all(FLERR, msg);
      }
    const double ra = rad_all[2 * k], rbb = rad_all[2 * k + 1], rb = rows[6 * k + 2], l0 = rows[6 * k + 4];
    if (all[2 * k] == 1 && all[2 * k + 1] == 1) {
      if (rb > (ra < rbb ? ra : rbb)) {
        snprintf(msg, sizeof msg,
                 "fix bond/bpm: %s line %d: r_b = %g of bond %d-%d is not allowed (larger than the smaller "
                 "particle's radius %g m)",
                 file_.c_str(), static_cast<int>(rows[6 * k + 5]), rb, a, b, ra < rbb ? ra : rbb);
        error->all(FLERR, msg);
      }
      if (l0 > 2. * (ra + rbb)) {
        snprintf(msg, sizeof msg,
                 "fix bond/bpm: %s line %d: L0 = %g of bond %d-%d is not allowed (longer than twice the contact "
                 "distance R_%d + R_%d = %g m)",
                 file_.c_str(), static_cast<int>(rows[6 * k + 5]), l0, a, b, a, b, ra + rbb);
        error->all(FLERR, msg);
      }
    }
    if (!pairs.insert(std::make_pair(a < b ? a : b, a < b ? b : a)).second) {
      snprintf(msg, sizeof msg, "fix bond/bpm: %s line %d: bond %d-%d is listed twice", file_.c_str(),
               static_cast<int>(rows[6 * k + 5]), a, b);
      error->all(FLERR, msg);
    }
    const int owner = a < b ? a : b, other = a < b ? b : a;
    const int i = atom->map(owner);
    if (i < 0 || i >= atom->nlocal) continue;
    if (nb_[i] >= MAXB) {
      snprintf(msg, sizeof msg, "fix bond/bpm: atom %d owns more than %d bonds (the limit of MAXB)", owner, MAXB);
      error->one(FLERR, msg);
    }
    const int m = nb_[i]++;
    partner_[i][m] = other;
    double *s = &state_[i][m * NS];
    for (int q = 0; q < NS; ++q) s[q] = 0.;
    for (int q = 0; q < NO; ++q) outs_[i][m * NO + q] = 0.;
    s[S_RB] = rows[6 * k + 2];
    s[S_MAT] = rows[6 * k + 3];
    s[S_L0] = rows[6 * k + 4] > 0. ? rows[6 * k + 4] : -1.;
    s[S_BROKEN] = -1.;
  }
  if (comm->me == 0) {
    snprintf(msg, sizeof msg, "fix bond/bpm: %d bonds from %s\n", nbonds, file_.c_str());
    if (screen) fputs(msg, screen);
    if (logfile) fputs(msg, logfile);
  }
}

void FixBondBPM::readProperties() {
  char msg[640];
  const char *names[4] = {"bondYoungsModulus", "bondPoissonsRatio", "bondTensileStrength", "bondShearStrength"};
  std::vector<double> *targets[4] = {&E_, &nu_, &smax_, &tmax_};
  for (int p = 0; p < 4; ++p) {
    FixPropertyGlobal *fix = static_cast<FixPropertyGlobal *>(
        modify->find_fix_property(names[p], "property/global", "vector", 0, 0, "fix bond/bpm", false));
    if (!fix) {
      agglo::requireStyle(lmp, "fix bond/bpm", names[p], "vector");
      snprintf(msg, sizeof msg,
               "fix bond/bpm needs 'fix ID all property/global %s vector <value of material 1> ...' (one value per "
               "bond material); no such fix is defined",
               names[p]);
      error->all(FLERR, msg);
    }
    const int n = fix->size_vector;
    if (p == 0) nmat_ = n;
    if (n != nmat_) {
      snprintf(msg, sizeof msg, "fix bond/bpm: property %s has %d values, bondYoungsModulus %d (one per bond material)",
               names[p], n, nmat_);
      error->all(FLERR, msg);
    }
    targets[p]->assign(n, 0.);
    for (int m = 0; m < n; ++m) {
      const double v = fix->compute_vector(m);
      // no solid is stiffer than diamond (1.2e12 Pa)
      const bool good = p == 0 ? (v > 0. && v <= 1e13) : (p == 1 ? (v > -1. && v < 0.5) : v >= 0.);
      if (!good || !std::isfinite(v)) {
        snprintf(msg, sizeof msg, "fix bond/bpm: property %s = %g for bond material %d is not allowed (%s)", names[p],
                 v, m + 1,
                 p == 0 ? "E must be in (0, 1e13] Pa: no solid is stiffer than diamond, 1.2e12 Pa"
                        : (p == 1 ? "nu must be in (-1, 0.5)" : "strengths must be >= 0"));
        error->all(FLERR, msg);
      }
      (*targets[p])[m] = v;
    }
  }
  beta_ = 0.;
  agglo::requireStyle(lmp, "fix bond/bpm", "bondDamping", "scalar");
  FixPropertyGlobal *damp = static_cast<FixPropertyGlobal *>(
      modify->find_fix_property("bondDamping", "property/global", "scalar", 0, 0, "fix bond/bpm", false));
  if (damp) {
    beta_ = damp->compute_scalar();
    if (!(beta_ >= 0.) || !std::isfinite(beta_)) {
      snprintf(msg, sizeof msg, "fix bond/bpm: property bondDamping = %g is not allowed (>= 0, fraction of critical)",
               beta_);
      error->all(FLERR, msg);
    }
  }
  int badmat = 0, badatom = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < nb_[i]; ++k) {
      const int m = static_cast<int>(state_[i][k * NS + S_MAT]);
      if (m < 1 || m > nmat_) {
        badmat = m;
        badatom = atom->tag[i];
      }
    }
  int mine[2] = {badmat != 0 ? badatom : 0, badmat}, all[2] = {0, 0};
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MAX, world);
  if (all[0]) {
    snprintf(msg, sizeof msg,
             "fix bond/bpm: a bond of atom %d has material %d, but the properties define %d (bond file %s: materials "
             "1 to %d)",
             all[0], all[1], nmat_, file_.empty() ? "from the restart file" : file_.c_str(), nmat_);
    error->all(FLERR, msg);
  }
}

void FixBondBPM::init() {
  seconds_ = bond_steps_ = 0.;
  agglo::warnLostAtoms(lmp, "fix bond/bpm");
  readProperties();
}

void FixBondBPM::setup(int vflag) {
  virialSetup(vflag);
  computeBonds(true);
}

void FixBondBPM::post_force(int vflag) {
  const double start = MPI_Wtime();
  virialSetup(vflag);
  computeBonds(false);
  seconds_ += MPI_Wtime() - start;
}

/* The virial of the bonds on the steps that ask for it (vflag from the
 * integrator: compute pressure or stress/atom due on this step). */
void FixBondBPM::virialSetup(int vflag) {
  if (vflag)
    v_setup(vflag);
  else
    evflag = vflag_global = vflag_atom = 0;
}

/* The bond forces of this step.  `setup`: forces from the stored state and
 * the present positions, no increments and no breakage (as contact history
 * is not updated in a setup pass). */
static const int PREFETCH_AHEAD = 2;

void FixBondBPM::computeBonds(bool setup) {
  char msg[512];
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > nmax_fb_) {
    memory->destroy(fb_);
    nmax_fb_ = atom->nmax;
    memory->create(fb_, nmax_fb_, 12, "bond/bpm:fb");
  }
  for (int i = 0; i < nall; ++i)
    for (int d = 0; d < 12; ++d) fb_[i][d] = 0.;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *rmass = atom->rmass;
  const double dt = update->dt;
  const int nlocal = atom->nlocal;
  // F_n, sigma, tau are read by the table only: recorded in the setup pass and on the steps a
  // table is written (every N, the run's last step), and for a bond when it breaks
  const bigint step = update->ntimestep;
  const bool record =
      setup || (!out_.empty() && (step == update->laststep || (every_ > 0 && step % every_ == 0)));
  for (int i = 0; i < nlocal; ++i) {
    // the rows of the atoms' bond states lie MAXB * NS doubles apart: each is a
    // new stream the hardware prefetcher finds only after its first misses, so
    // fetch the row two atoms ahead now (docs/benchmarks.md, "BPM bonds")
    if (i + PREFETCH_AHEAD < nlocal) {
      const int a = i + PREFETCH_AHEAD;
      const char *row = reinterpret_cast<const char *>(state_[a]);
      const int bytes = nb_[a] * NS * static_cast<int>(sizeof(double));
      for (int c = 0; c < bytes; c += 64) __builtin_prefetch(row + c, 1, 3);
      // and its partners' atom data: bonds point in every direction, so a partner
      // lies anywhere in the (spatially sorted) arrays, a miss the hardware cannot
      // foresee (docs/benchmarks.md, "BPM bonds")
      for (int k = 0; k < nb_[a]; ++k) {
        const int j = atom->map(partner_[a][k]);
        if (j < 0) continue;
        __builtin_prefetch(x[j], 0, 3);
        __builtin_prefetch(v[j], 0, 3);
        __builtin_prefetch(omega[j], 0, 3);
        __builtin_prefetch(fb_[j], 1, 3);
      }
    }
    for (int k = 0; k < nb_[i]; ++k) {
      double *s = &state_[i][k * NS];
      if (s[S_BROKEN] >= 0.) continue;
      if (!setup) bond_steps_ += 1.;
      int j = atom->map(partner_[i][k]);
      if (j < 0) {
        snprintf(msg, sizeof msg,
                 "fix bond/bpm: bond %d-%d: atom %d is not on this rank: it was lost (left the box) or is beyond "
                 "the ghost cutoff (a bond longer than the communication range allows: give 'communicate single "
                 "cutoff <more than the longest bond> vel yes')",
                 atom->tag[i], partner_[i][k], partner_[i][k]);
        // error->one aborts at once: make sure the reason reaches the user
        if (screen) {
          fprintf(screen, "ERROR on proc %d: %s\n", comm->me, msg);
          fflush(screen);
        }
        if (logfile) {
          fprintf(logfile, "ERROR on proc %d: %s\n", comm->me, msg);
          fflush(logfile);
        }
        error->one(FLERR, msg);
      }
      j = domain->closest_image(i, j);
      double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double L = norm(d);
      const double n[3] = {d[0] / L, d[1] / L, d[2] / L};
      if (s[S_L0] <= 0.) s[S_L0] = L;
      double *np = &s[S_NPREV];
      if (dot(np, np) == 0.) {
        np[0] = n[0];
        np[1] = n[1];
        np[2] = n[2];
      }
      const int mat = static_cast<int>(s[S_MAT]) - 1;
      const double rb = s[S_RB], L0 = s[S_L0];
      const double A = M_PI * rb * rb, I = 0.25 * M_PI * rb * rb * rb * rb, J = 2. * I;
      const double E = E_[mat], G = E / (2. * (1. + nu_[mat]));
      double *Ft = &s[S_FT], *Mt = &s[S_MT];
      double &mn = s[S_MN];
      const double ri[3] = {0.5 * L * n[0], 0.5 * L * n[1], 0.5 * L * n[2]};  // i -> bond centre
      double vrel[3], vt[3], wt[3], w;
      {
        double wi_r[3], wj_r[3];
        const double rj[3] = {-ri[0], -ri[1], -ri[2]};
        cross(omega[i], ri, wi_r);
        cross(omega[j], rj, wj_r);
        for (int q = 0; q < 3; ++q) vrel[q] = v[j][q] + wj_r[q] - v[i][q] - wi_r[q];
        const double vn = dot(vrel, n);
        for (int q = 0; q < 3; ++q) vt[q] = vrel[q] - vn * n[q];
        double wrel[3] = {omega[j][0] - omega[i][0], omega[j][1] - omega[i][1], omega[j][2] - omega[i][2]};
        w = dot(wrel, n);
        for (int q = 0; q < 3; ++q) wt[q] = wrel[q] - w * n[q];
      }
      if (!setup) {
        // follow the bond: the smallest rotation that takes the last axis to the
        // present one, then the pair's mean spin about it; both turn F_t and M_t
        // alike (normal to the last axis: their axial parts are removed each step)
        const double cb = dot(np, n);
        if (cb < 1.) {  // parallel: no turn (antiparallel cannot happen within one step)
          const double inv = 1. / (1. + cb);
          align(Ft, np, n, inv);
          align(Mt, np, n, inv);
        }
        const double twist = dt * 0.5 * (dot(omega[i], n) + dot(omega[j], n));
        if (twist != 0.) {
          double ct, st;
          turn(twist, ct, st);
          spin(Ft, n, ct, st);
          spin(Mt, n, ct, st);
        }
        const double ftn = dot(Ft, n), mtn = dot(Mt, n);
        for (int q = 0; q < 3; ++q) {
          Ft[q] -= ftn * n[q];
          Mt[q] -= mtn * n[q];
        }
        // the torsion moment keeps its value along the (new) axis
        const double kt = A * G / L0, kn_tw = J * G / L0, kb = I * E / L0;
        for (int q = 0; q < 3; ++q) {
          Ft[q] += dt * vt[q] * kt;
          Mt[q] += dt * wt[q] * kb;
        }
        mn += dt * w * kn_tw;
        np[0] = n[0];
        np[1] = n[1];
        np[2] = n[2];
      }
      const double Fn = (L - L0) / L0 * A * E;
      const double ft = norm(Ft), mt = norm(Mt);
      // the axial and the bending stress, the shear and the torsion stress at the rim
      const double sa = Fn / A, sb = mt * rb / I, ts = ft / A, tt = std::fabs(mn) * rb / J;
      double sigma, tau;
      if (criterion_ == SUM) {  // Eqs. 5-6 of the BPM paper
        sigma = sa + sb;
        tau = ts + tt;
      } else if (criterion_ == SEPARATE) {  // each stress against the strength on its own
        sigma = std::max(sa, sb);
        tau = std::max(ts, tt);
      } else {  // the magnitudes' difference
        sigma = std::fabs(sb - std::fabs(sa));
        tau = std::fabs(tt - ts);
      }
      const bool breaks = !setup && ((Fn > 0. && sigma > smax_[mat]) || tau > tmax_[mat]);
      if (record || breaks) {
        double *o = &outs_[i][k * NO];
        o[O_FN] = Fn;
        o[O_SIGMA] = sigma;
        o[O_TAU] = tau;
      }
      if (breaks) {
        s[S_BROKEN] = static_cast<double>(step);
        continue;
      }
      double F[3];
      for (int q = 0; q < 3; ++q) F[q] = Fn * n[q] + Ft[q];
      if (beta_ > 0.) {
        const double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
        const double cn = 2. * beta_ * std::sqrt(meff * A * E / L0);
        const double ct = 2. * beta_ * std::sqrt(meff * A * G / L0);
        const double vn = dot(vrel, n);
        for (int q = 0; q < 3; ++q) F[q] += cn * vn * n[q] + ct * vt[q];
      }
      double arm[3];
      cross(ri, F, arm);  // the force acts at the bond centre
      for (int q = 0; q < 3; ++q) {
        fb_[i][q] += F[q];
        fb_[j][q] -= F[q];
        const double M = mn * np[q] + Mt[q];  // np is the present axis here
        fb_[i][3 + q] += M + arm[q];
        fb_[j][3 + q] += -M + arm[q];
      }
      if (evflag) {
        // r_ij (x_i - x_j = -d) times the force on i, as pair styles' ev_tally_xyz
        const double w[6] = {-d[0] * F[0], -d[1] * F[1], -d[2] * F[2], -d[0] * F[1], -d[0] * F[2], -d[1] * F[2]};
        for (int q = 0; q < 6; ++q) {
          if (vflag_global) virial[q] += w[q];
          if (vflag_atom) {
            fb_[i][6 + q] += 0.5 * w[q];
            fb_[j][6 + q] += 0.5 * w[q];
          }
        }
      }
    }
  }
  comm->reverse_comm_fix(this);
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < nlocal; ++i)
    for (int q = 0; q < 3; ++q) {
      f[i][q] += fb_[i][q];
      torque[i][q] += fb_[i][3 + q];
    }
  if (evflag && vflag_atom)
    for (int i = 0; i < nlocal; ++i)
      for (int q = 0; q < 6; ++q) vatom[i][q] += fb_[i][6 + q];
}

// LIGGGHTS' Comm::reverse_comm_fix takes the return value as the number of
// datums per atom (it sizes the messages as that times the atom count)
int FixBondBPM::pack_reverse_comm(int n, int first, double *buf) {
  const int w = (evflag && vflag_atom) ? 12 : 6;
  int m = 0;
  for (int i = first; i < first + n; ++i)
    for (int d = 0; d < w; ++d) buf[m++] = fb_[i][d];
  return w;
}

void FixBondBPM::unpack_reverse_comm(int n, int *list, double *buf) {
  const int w = (evflag && vflag_atom) ? 12 : 6;
  int m = 0;
  for (int k = 0; k < n; ++k)
    for (int d = 0; d < w; ++d) fb_[list[k]][d] += buf[m++];
}

void FixBondBPM::countBonds(double &intact, double &broken) {
  double c[2] = {0., 0.}, all[2] = {0., 0.};
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < nb_[i]; ++k) c[state_[i][k * NS + S_BROKEN] >= 0. ? 1 : 0] += 1.;
  MPI_Allreduce(c, all, 2, MPI_DOUBLE, MPI_SUM, world);
  intact = all[0];
  broken = all[1];
}

double FixBondBPM::compute_vector(int n) {
  double intact, broken;
  countBonds(intact, broken);
  return n == 0 ? intact : broken;
}

void FixBondBPM::end_of_step() {
  if (every_ > 0 && update->ntimestep % every_ == 0) writeTable();
}

void FixBondBPM::post_run() {
  double mine[2] = {seconds_, bond_steps_}, all[2] = {0., 0.};
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0 && all[1] > 0.) {
    char msg[256];
    snprintf(msg, sizeof msg, "fix bond/bpm: %.6g s in the bond forces for %.6g bond-steps: %.4g ns per bond and step\n",
             all[0], all[1], 1e9 * all[0] / all[1]);
    if (screen) fputs(msg, screen);
    if (logfile) fputs(msg, logfile);
  }
  if (!out_.empty()) writeTable();
}

void FixBondBPM::writeTable() {
  if (out_.empty()) return;
  const int ncol = 13;
  std::vector<double> rows;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < nb_[i]; ++k) {
      const double *s = &state_[i][k * NS];
      int j = atom->map(partner_[i][k]);
      double L = NAN;
      if (j >= 0) {
        j = domain->closest_image(i, j);
        const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        L = norm(d);
      }
      const double *o = &outs_[i][k * NO];
      const double row[ncol] = {double(atom->tag[i]), double(partner_[i][k]), s[S_MAT], s[S_RB], s[S_L0], L,
                                o[O_FN], norm(&s[S_FT]), std::fabs(s[S_MN]), norm(&s[S_MT]), o[O_SIGMA], o[O_TAU],
                                s[S_BROKEN]};
      rows.insert(rows.end(), row, row + ncol);
    }
  int mine = static_cast<int>(rows.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(&mine, 1, MPI_INT, &counts[0], 1, MPI_INT, 0, world);
  int total = 0;
  if (comm->me == 0)
    for (int p = 0; p < comm->nprocs; ++p) {
      displs[p] = total;
      total += counts[p];
    }
  std::vector<double> all(comm->me == 0 ? (total > 0 ? total : 1) : 1);
  MPI_Gatherv(mine ? &rows[0] : 0, mine, MPI_DOUBLE, &all[0], &counts[0], &displs[0], MPI_DOUBLE, 0, world);
  if (comm->me != 0) return;
  // sorted by the pair of ids, written atomically
  std::vector<std::pair<std::pair<int, int>, int> > order;
  for (int r = 0; r < total / ncol; ++r)
    order.push_back(std::make_pair(std::make_pair(int(all[r * ncol]), int(all[r * ncol + 1])), r));
  std::sort(order.begin(), order.end());
  const std::string tmp = out_ + ".tmp";
  FILE *fp = fopen(tmp.c_str(), "w");
  if (!fp) {
    error->warning(FLERR, ("fix bond/bpm: cannot write " + out_).c_str());
    return;
  }
  fprintf(fp, "# step " BIGINT_FORMAT "\nid1 id2 material r_b L0 L F_n F_t M_n M_t sigma tau broken_step\n",
          update->ntimestep);
  for (size_t q = 0; q < order.size(); ++q) {
    const double *r = &all[order[q].second * ncol];
    fprintf(fp, "%d %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.0f\n", int(r[0]), int(r[1]),
            int(r[2]), r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10], r[11], r[12]);
  }
  fclose(fp);
  std::rename(tmp.c_str(), out_.c_str());
}

/* ---- per-atom storage: grow, copy, migration, restart ------------------ */

void FixBondBPM::grow_arrays(int nmax) {
  memory->grow(nb_, nmax, "bond/bpm:nb");
  memory->grow(partner_, nmax, MAXB, "bond/bpm:partner");
  memory->grow(state_, nmax, MAXB * NS, "bond/bpm:state");
  memory->grow(outs_, nmax, MAXB * NO, "bond/bpm:outs");
}

void FixBondBPM::copy_arrays(int i, int j, int) {
  nb_[j] = nb_[i];
  for (int k = 0; k < nb_[i]; ++k) {
    partner_[j][k] = partner_[i][k];
    for (int q = 0; q < NS; ++q) state_[j][k * NS + q] = state_[i][k * NS + q];
    for (int q = 0; q < NO; ++q) outs_[j][k * NO + q] = outs_[i][k * NO + q];
  }
}

/* one bond as the NF-double record of exchange buffers and restart files (M_n a vector) */
int FixBondBPM::packBond(int i, int k, double *buf) const {
  const double *s = &state_[i][k * NS], *o = &outs_[i][k * NO];
  buf[F_RB] = s[S_RB];
  buf[F_MAT] = s[S_MAT];
  buf[F_L0] = s[S_L0];
  buf[F_BROKEN] = s[S_BROKEN];
  for (int q = 0; q < 3; ++q) {
    buf[F_NPREV + q] = s[S_NPREV + q];
    buf[F_FT + q] = s[S_FT + q];
    buf[F_MN + q] = s[S_MN] * s[S_NPREV + q];
    buf[F_MT + q] = s[S_MT + q];
  }
  buf[F_FN] = o[O_FN];
  buf[F_SIGMA] = o[O_SIGMA];
  buf[F_TAU] = o[O_TAU];
  return NF;
}

int FixBondBPM::unpackBond(int i, int k, const double *buf) {
  double *s = &state_[i][k * NS], *o = &outs_[i][k * NO];
  s[S_RB] = buf[F_RB];
  s[S_MAT] = buf[F_MAT];
  s[S_L0] = buf[F_L0];
  s[S_BROKEN] = buf[F_BROKEN];
  for (int q = 0; q < 3; ++q) {
    s[S_NPREV + q] = buf[F_NPREV + q];
    s[S_FT + q] = buf[F_FT + q];
    s[S_MT + q] = buf[F_MT + q];
  }
  // the torsion moment lies along the last axis (a record of an earlier version too)
  s[S_MN] = dot(&buf[F_MN], &buf[F_NPREV]);
  o[O_FN] = buf[F_FN];
  o[O_SIGMA] = buf[F_SIGMA];
  o[O_TAU] = buf[F_TAU];
  return NF;
}

int FixBondBPM::pack_exchange(int i, double *buf) {
  int m = 0;
  buf[m++] = nb_[i];
  for (int k = 0; k < nb_[i]; ++k) {
    buf[m++] = partner_[i][k];
    m += packBond(i, k, &buf[m]);
  }
  return m;
}

int FixBondBPM::unpack_exchange(int nlocal, double *buf) {
  int m = 0;
  nb_[nlocal] = static_cast<int>(buf[m++]);
  for (int k = 0; k < nb_[nlocal]; ++k) {
    partner_[nlocal][k] = static_cast<int>(buf[m++]);
    m += unpackBond(nlocal, k, &buf[m]);
  }
  return m;
}

int FixBondBPM::pack_restart(int i, double *buf) {
  int m = 1;
  buf[m++] = nb_[i];
  for (int k = 0; k < nb_[i]; ++k) {
    buf[m++] = partner_[i][k];
    m += packBond(i, k, &buf[m]);
  }
  buf[0] = m;
  return m;
}

void FixBondBPM::unpack_restart(int nlocal, int nth) {
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  m++;
  nb_[nlocal] = static_cast<int>(extra[nlocal][m++]);
  for (int k = 0; k < nb_[nlocal]; ++k) {
    partner_[nlocal][k] = static_cast<int>(extra[nlocal][m++]);
    m += unpackBond(nlocal, k, &extra[nlocal][m]);
  }
}

int FixBondBPM::size_restart(int nlocal) { return 2 + nb_[nlocal] * (1 + NF); }

int FixBondBPM::maxsize_restart() { return 2 + MAXB * (1 + NF); }

double FixBondBPM::memory_usage() {
  return double(atom->nmax) * (sizeof(int) * (1 + MAXB) + sizeof(double) * MAXB * (NS + NO)) +
         12. * nmax_fb_ * sizeof(double);
}

double FixBondBPM::bondStiffnessEigenvalue(double E, double nu, double rb, double L0, double mi, double ri,
                                           double mj, double rj) {
  // the linearised bond of two spheres (masses m, inertia 0.4 m r^2) in
  // mass-weighted coordinates: axial k_n (1/m_i + 1/m_j), torsion
  // k_r (1/I_i + 1/I_j), and per transverse direction the shear at the bond
  // centre, u = dy - (L0/2)(th_i + th_j), with the bending k_b (th_j - th_i):
  // the larger eigenvalue of the 2x2 Gram matrix of the two rank-one terms
  const double G = E / (2. * (1. + nu)), A = M_PI * rb * rb, I = 0.25 * M_PI * rb * rb * rb * rb;
  const double kn = E * A / L0, kt = G * A / L0, kb = E * I / L0, kr = G * 2. * I / L0;
  const double Ii = 0.4 * mi * ri * ri, Ij = 0.4 * mj * rj * rj;
  const double ax = kn * (1. / mi + 1. / mj), tor = kr * (1. / Ii + 1. / Ij);
  const double a = kt * (1. / mi + 1. / mj + 0.25 * L0 * L0 * (1. / Ii + 1. / Ij)), b = kb * (1. / Ii + 1. / Ij);
  const double c = std::sqrt(kt * kb) * 0.5 * L0 * std::fabs(1. / Ii - 1. / Ij);
  const double blk = 0.5 * (a + b) + std::sqrt(0.25 * (a - b) * (a - b) + c * c);
  return std::max(ax, std::max(tor, blk));
}

double FixBondBPM::omegaSquaredBound() {
  // sum_{b at i} lambda_b >= the largest eigenvalue: u^T K u = sum_b u^T K_b u
  // <= sum_b lambda_b |u restricted to b's two spheres|^2 = sum_i |u_i|^2 sum_{b at i} lambda_b.
  // Per-atom sums gathered by atom tag (a bond is stored on one of its atoms,
  // its partner may be on another rank); done once per check, O(natoms) memory
  const bigint natoms = atom->natoms;
  std::vector<double> sum(static_cast<size_t>(natoms + 1), 0.), all(static_cast<size_t>(natoms + 1), 0.);
  const int nlocal = atom->nlocal;
  const int *tag = atom->tag;
  const double *radius = atom->radius;
  const auto mass = [this](int k) { return atom->rmass ? atom->rmass[k] : atom->mass[atom->type[k]]; };
  for (int i = 0; i < nlocal; ++i)
    for (int k = 0; k < nb_[i]; ++k) {
      const double *st = &state_[i][k * NS];
      if (st[S_BROKEN] >= 0.) continue;  // broken (the step it broke)
      const int mat = static_cast<int>(st[S_MAT]) - 1;
      const int p = partner_[i][k];
      const int j = atom->map(p);  // local or a ghost of this rank (checked at setup)
      double L0 = st[S_L0];
      if (L0 <= 0. && j >= 0) {  // not yet set by a force pass: the present length
        const double dx = atom->x[i][0] - atom->x[j][0], dy = atom->x[i][1] - atom->x[j][1],
                     dz = atom->x[i][2] - atom->x[j][2];
        L0 = std::sqrt(dx * dx + dy * dy + dz * dz);
      }
      if (!(L0 > 0.)) L0 = 2. * st[S_RB];
      const double mi = mass(i), mj = j >= 0 ? mass(j) : mi, rj = j >= 0 ? radius[j] : radius[i];
      if (!(mi > 0.) || !(mj > 0.)) continue;
      const double lam = bondStiffnessEigenvalue(E_[mat], nu_[mat], st[S_RB], L0, mi, radius[i], mj, rj);
      sum[tag[i]] += lam;
      if (p > 0 && p <= natoms) sum[p] += lam;
    }
  MPI_Allreduce(&sum[0], &all[0], static_cast<int>(natoms + 1), MPI_DOUBLE, MPI_SUM, world);
  double wmax = 0.;
  for (int i = 0; i < nlocal; ++i) wmax = std::max(wmax, all[tag[i]]);
  double wall = wmax;
  MPI_Allreduce(&wmax, &wall, 1, MPI_DOUBLE, MPI_MAX, world);
  return wall;
}
