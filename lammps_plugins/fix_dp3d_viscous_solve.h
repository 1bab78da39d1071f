// fix dp3d/viscous_solve: the quasi-static motion of a packing held by viscous necks alone
// (the sintering mode, guide 2.16; docs/numerics.md "The sintering mode's solve"). A neck's
// force is linear in the particles' velocities (laws/sintering.h), and the particles have
// no inertia to speak of: each step this fix solves for the velocities at which every
// particle's forces balance and for the strain rates at which the stress-controlled axes of
// fix dp3d/box BOX_ID reach their targets, one symmetric linear system (the Hessian of the
// necks' dissipation), by conjugate gradients preconditioned per particle. It then moves
// the particles at those velocities (it is their integrator: no fix nve), gives the box
// its rates, and sets the next step so that the necks strain by STRAIN a step (the root
// mean square of their rates, or the box's largest rate), within [DT_MIN, DT_MAX] and
// growing by 20 % a step at most.
//   fix ID group dp3d/viscous_solve BOX_ID TOL MAXITER STRAIN DT_MIN DT_MAX
#ifndef DP3D_FIX_DP3D_VISCOUS_SOLVE_H
#define DP3D_FIX_DP3D_VISCOUS_SOLVE_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixDp3dViscousSolve : public Fix {
 public:
  FixDp3dViscousSolve(class LAMMPS *, int, char **);
  ~FixDp3dViscousSolve() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // the strain rate of axis k that the last solve found (1/s; the box's for other axes)
  double box_rate(int k) const { return rate[k]; }

 protected:
  std::string box_id;
  class FixDp3dBox *box;
  class PairDp3d *pair;
  double tol, strain_per_step, dt_min, dt_max;
  int maxiter;
  double rate[3];           // the box's strain rates: solved on the controlled axes
  bool controlled[3];       // the box's unknowns in use (k: an axis's, or 0: the pressure's)
  int unknown_of[3];        // the unknown that sets axis k's rate, -1 for a fixed rate
  double contact_rate;      // root mean square of the necks' strain rates, last solve
  int iterations;           // of the last solve
  double residual;          // its relative residual
  // per particle (local and ghost): the solution, the residual, the preconditioned
  // residual, the search direction, its image, and the inverse of the 3x3 block of each
  // particle's necks (6 values: xx yy zz xy xz yz)
  int nmax;
  double **solution, **res, **prec, **dir, **image, **block;
  double *drag;             // each particle's drag coefficient (N s / m)
  double **comm_array;      // what forward and reverse communication carry now
  int comm_width;
  void grow();
  void free_arrays();
  void solve();
  void apply(double **p, const double *pe, double **out, double *oute);
  double dot(double **a, const double *ae, double **b, const double *be) const;
  void precondition(double **r, const double *re, double **z, double *ze) const;
  double box_diagonal[3];
  std::vector<double> normal_viscosity;    // each neck's c_n, floored (NECK_STEP_LIMIT)
};

}    // namespace LAMMPS_NS

#endif
