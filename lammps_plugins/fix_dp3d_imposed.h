// fix dp3d/imposed: the motions and forces input_dp3D imposes on single particles (guide
// 2.12-2.13: deltax= deltay= deltaz= deltar= deltaFx= deltaFy= deltaFz=). It must come after
// every fix that changes forces or velocities (damping, the velocity reset).
#ifndef DP3D_FIX_DP3D_IMPOSED_H
#define DP3D_FIX_DP3D_IMPOSED_H

#include "fix.h"
#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {

class FixDp3dImposed : public Fix {
 public:
  FixDp3dImposed(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;

 protected:
  enum Kind { VELOCITY = 0, ROTATION = 1, FORCE_RATE = 2 };
  struct Imposed {
    tagint tag;
    int kind;
    int axis;        // 0, 1, 2 (VELOCITY, FORCE_RATE)
    double value;    // m/s, or N/s
  };
  std::vector<Imposed> imposed;
};

}    // namespace LAMMPS_NS

#endif
