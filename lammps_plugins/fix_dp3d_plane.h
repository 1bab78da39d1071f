// fix dp3d/plane: a rigid plane of the coordinate file (guide 4.3, eq. 65) that touches
// the particles through pair dp3d's laws, and moves as guide 4.4 says (eqs. 66-67).
#ifndef DP3D_FIX_DP3D_PLANE_H
#define DP3D_FIX_DP3D_PLANE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixDp3dPlane : public Fix {
 public:
  FixDp3dPlane(class LAMMPS *, int, char **);
  ~FixDp3dPlane() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

 protected:
  double normal[3];      // unit normal, pointing away from the particles (eq. 65)
  double r0;             // R of eq. (65) at time t0
  double t0;             // simulation time at which R = r0
  int object_type;       // atom type of the object's material
  double shear[3];       // irate x y z: surface velocity = shear * R (eq. 67)
  double strain_rate;    // irate/srate R: (1/R) dR/dt (eq. 66)
  int axis;              // 0, 1, 2 for a plane normal to x, y, z; -1 otherwise
  class PairDp3d *pair;
  int nhistory;
  double **history;      // per particle: the contact history with this plane
  int nmax_history;      // rows of history allocated
  double local[4];       // this rank's force on the plane (3) and contact count
  double total[4];
  int reduced;           // total[] is up to date with local[]

  double current_time() const;
  double position(double t) const;    // R(t) = r0 exp(strain_rate (t - t0)), exact
};

}    // namespace LAMMPS_NS

#endif
