/* fix ID group bond/bpm file <bonds.txt> [out <file>] [every <N>]
 *
 * Bonded-particle model of the BPM paper (Eqs. 3-6; see docs/models/bond_bpm.md):
 * elastic cylindrical bonds between listed pairs of particles, with
 * breakage.  Per bond of radius r_b (A = pi r_b^2, I = pi r_b^4/4,
 * J = pi r_b^4/2), material m (E, nu, sigma_max, tau_max; G = E/(2(1+nu)))
 * and initial length L0 (centre distance):
 *
 *   F_n = (L - L0)/L0 A E                      (from positions; > 0 tension)
 *   F_t += dt v_rel,t A G / L0                 (incremental, rotated with the bond)
 *   M_n += dt w_rel,n J G / L0,  M_t += dt w_rel,t I E / L0
 *   breaks when F_n > 0 and F_n/A + |M_t| r_b/I > sigma_max,
 *            or |F_t|/A + |M_n| r_b/J > tau_max;  a broken bond is gone for good.
 *
 * The stored vectors are turned each step by the rotation that takes the
 * previous bond axis to the present one, then about the axis by the pair's
 * mean spin: a rigid rotation of the pair creates no force or moment.
 * Optional viscous damping: bondDamping = beta (fraction of the critical
 * damping 2 sqrt(m* k) of the axial and shear springs) on the relative
 * velocity at the bond centre.
 *
 * Bond list file: lines "id1 id2 r_b material [L0]" (ids of atoms, material
 * 1..n; "#" comments; L0 taken from the positions at the first setup when
 * absent or <= 0).  Properties (fix property/global, one value per bond
 * material): bondYoungsModulus, bondPoissonsRatio, bondTensileStrength,
 * bondShearStrength (vector); bondDamping (scalar, optional, default 0).
 *
 * Each bond is stored on, and computed by, the rank that owns its atom with
 * the smaller id; forces on a partner that is a ghost reach its owner by
 * reverse communication, so a bond is never lost when its pair leaves a
 * neighbour list, migrates between ranks or goes through a restart file
 * (per-atom restart data).  Ghosts must reach the longest bond: the setup
 * * stops with an error naming the bond and the communicate cutoff to use.
 *
 * Output: global vector [1] intact bonds, [2] broken bonds; with "out FILE"
 * a table "id1 id2 material r_b L0 L F_n |F_t| |M_n| |M_t| sigma tau broken_step"
 * of every bond at the end of each run (and every N steps with "every N").
 * At the end of each run the log gets the time spent in the bond forces per
 * bond and step (CPU time summed over the ranks).
 */
#ifdef FIX_CLASS
FixStyle(bond/bpm,FixBondBPM)
#else
#ifndef AGGLO_FIX_BOND_BPM_H
#define AGGLO_FIX_BOND_BPM_H

#include <string>
#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class FixBondBPM : public Fix {
 public:
  FixBondBPM(class LAMMPS *lmp, int narg, char **arg);
  ~FixBondBPM();
  int setmask();
  void init();
  void setup(int vflag);
  void post_force(int vflag);
  void end_of_step();
  void post_run();
  double compute_vector(int n);

  void grow_arrays(int nmax);
  void copy_arrays(int i, int j, int delflag);
  int pack_exchange(int i, double *buf);
  int unpack_exchange(int nlocal, double *buf);
  int pack_restart(int i, double *buf);
  void unpack_restart(int nlocal, int nth);
  int size_restart(int nlocal);
  int maxsize_restart();
  int pack_reverse_comm(int n, int first, double *buf);
  void unpack_reverse_comm(int n, int *list, double *buf);
  double memory_usage();
  // for check/timestep/agglo: an upper bound of the bond network's squared
  // angular frequency, max_i sum_{bonds at i} lambda_b, with lambda_b the
  // largest eigenvalue of the isolated bond (axial, torsion, and shear at the
  // bond centre with the arm L0/2 together with bending), see
  // docs/timestep.md; bondStiffnessEigenvalue is lambda_b
  double omegaSquaredBound();
  static double bondStiffnessEigenvalue(double E, double nu, double rb, double L0, double mi, double ri,
                                        double mj, double rj);

  // In memory a bond's state is NS doubles, walked every step: r_b, material,
  // L0, the step it broke (-1: intact), the last axis, F_t, M_t and the torsion
  // moment as its value along the axis; its last F_n, sigma and tau (NO more)
  // are kept apart and written only where they are read (output steps, the
  // step it breaks).  Migration and restart files carry the NF-double record
  // of earlier versions (M_n as a vector), so restart files stay readable.
  enum { MAXB = 24, NS = 14, NO = 3, NF = 19 };
  enum { S_RB = 0, S_MAT = 1, S_L0 = 2, S_BROKEN = 3, S_NPREV = 4, S_FT = 7, S_MT = 10, S_MN = 13 };
  enum { O_FN = 0, O_SIGMA = 1, O_TAU = 2 };
  // the record in exchange buffers and restart files
  enum {
    F_RB = 0, F_MAT = 1, F_L0 = 2, F_BROKEN = 3, F_NPREV = 4, F_FT = 7, F_MN = 10, F_MT = 13,
    F_FN = 16, F_SIGMA = 17, F_TAU = 18
  };

 private:
  std::string file_, out_;
  int nmat_;
  std::vector<double> E_, nu_, smax_, tmax_;
  double beta_;
  int *nb_;          // bonds owned by each atom
  int **partner_;    // [atom][k] partner atom id
  double **state_;   // [atom][k*NS + slot]
  double **outs_;    // [atom][k*NO + slot]: F_n, sigma, tau where last recorded
  double **fb_;      // bond forces, torques [6] and per-atom virial [6] of the step, local + ghost
  int nmax_fb_;
  int every_;
  // breakage: SUM (the paper's Eqs. 5-6), SEPARATE (each of the four stresses alone),
  // DIFFERENCE (|bending - axial|, |torsion - shear|); tension only for the normal criterion
  enum Criterion { SUM, SEPARATE, DIFFERENCE };
  Criterion criterion_;
  double seconds_;     // time in the bond forces during the run (post_force), this rank
  double bond_steps_;  // intact bonds summed over those steps, this rank

  void readBonds();
  void readProperties();
  void computeBonds(bool count_only);
  void virialSetup(int vflag);
  void writeTable();
  void countBonds(double &intact, double &broken);
  int packBond(int i, int k, double *buf) const;
  int unpackBond(int i, int k, const double *buf);
};

}  // namespace LAMMPS_NS

#endif
#endif
