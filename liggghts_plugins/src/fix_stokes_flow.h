/* fix ID group stokes/flow eta <eta> gdot <gdot> [keyword value ...]
 *
 * Free-draining Stokes drag and torque relative to an imposed linear flow
 * (seeds 000 and 002); see docs/models/stokes_flow.md.  On each particle of
 * the group, radius R:
 *
 *   F = k pi eta R (u(x) - v),     u = gdot (x_g - origin) e_f
 *   T = kr pi eta R^3 (Omega - w), Omega = (gdot/2) e_g x e_f
 *
 * with flow axis f and gradient axis g (default x and y: u = gdot (y - y0)
 * e_x, Omega = -(gdot/2) e_z).
 *
 * Keywords:
 *   eta <value|v_name>    viscosity [Pa s], >= 0 (an equal-style variable is
 *                         evaluated every step)
 *   gdot <value|v_name>   shear rate [1/s] (any sign)
 *   k <value>             drag prefactor, > 0 (6: immersed sphere, 3: half
 *                         immersed); default 6
 *   torque yes|no         apply the torque; default yes
 *   kr <value>            torque prefactor, > 0; default 8
 *   flow x|y|z, gradient x|y|z   axes (different); default x, y
 *   origin <value>        position on the gradient axis where u = 0; default 0
 *   integrate explicit|exact
 *       explicit (default): F and T are added to the forces (post_force); the
 *         group is integrated by fix nve/sphere; stable for
 *         dt < 2 m/(k pi eta R) (an error above it).
 *       exact: the fix integrates its group itself (do not also give it fix
 *         nve/sphere): velocity-Verlet half kicks that solve
 *         dv/dt = (u - v)/tau + f/m exactly with u and the other forces f
 *         frozen over the half step (exponential integrator); any dt is
 *         stable for the drag, a free particle relaxes exactly as
 *         exp(-t/tau), tau = m/(k pi eta R), and so does the spin.
 *   inertia <value>       moment-of-inertia factor I/(m R^2) of the exact
 *                         integrator; default 0.4 (nve/sphere's, also in 2D)
 *
 * Works in 2D and with a Lees-Edwards box (fix deform ... xy erate gdot
 * remap v, flow x, gradient y): u is evaluated at the atom's position as the
 * box holds it, and remap v shifts v by the box's shear velocity when an
 * atom crosses the gradient boundary, which keeps u - v continuous.
 * Global vector (fix_modify-free): [1] tau_min = min m/(k pi eta R),
 * [2] dt/tau_min.  No state of its own: restart needs only the same fix line.
 */
#ifdef FIX_CLASS
FixStyle(stokes/flow,FixStokesFlow)
#else
#ifndef AGGLO_FIX_STOKES_FLOW_H
#define AGGLO_FIX_STOKES_FLOW_H

#include <string>

#include "fix.h"

namespace LAMMPS_NS {

class FixStokesFlow : public Fix {
 public:
  FixStokesFlow(class LAMMPS *lmp, int narg, char **arg);
  ~FixStokesFlow() {}
  int setmask();
  void init();
  void setup(int vflag);
  void post_force(int vflag);
  void initial_integrate(int vflag);
  void final_integrate();
  double compute_vector(int n);

  // for check/timestep/agglo: the explicit drag's limit is 2 tau_min
  bool explicitDrag() const { return integrate_ == EXPLICIT; }
  double relaxTimeMin() const { return tau_min_; }

 private:
  enum { EXPLICIT = 0, EXACT = 1 };
  // a value given as a number or as v_name of an equal-style variable
  struct Param {
    double value;
    std::string var;
    int ivar;
  };
  Param eta_, gdot_;
  double k_, kr_, origin_, inertia_;
  bool torque_;
  int flow_, grad_, vort_;
  double vort_sign_;
  int integrate_;
  double dtv_, dtf_;
  double tau_min_;

  void parseParam(Param &p, const char *keyword, const char *text);
  double evaluate(Param &p, const char *keyword, bool check_sign);
  void currentParams(double &eta, double &gdot);
  void spinHalfKick(double eta, double gdot);
  void translate(double eta, double gdot);
  void forceHalfResponse(double eta, double gdot);
  double minRelaxTime(double eta);
};

}  // namespace LAMMPS_NS

#endif
#endif
