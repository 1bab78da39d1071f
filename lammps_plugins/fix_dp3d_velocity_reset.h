// fix dp3d/velocity_reset: dp3D 3.6's per-particle velocity reset (laws/velocity_reset.h).
// It must come after every fix that adds forces (fix dp3d/object), so that it sees the
// whole force on each particle.
#ifndef DP3D_FIX_DP3D_VELOCITY_RESET_H
#define DP3D_FIX_DP3D_VELOCITY_RESET_H

#include "fix.h"

namespace LAMMPS_NS {

class FixDp3dVelocityReset : public Fix {
 public:
  FixDp3dVelocityReset(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void post_force(int) override;
  double compute_scalar() override;

 protected:
  double resets;    // this rank's resets on the last step
};

}    // namespace LAMMPS_NS

#endif
