// fix dp3d/wall_affine: the affine motion of guide 6's '# affine motion conditions:' along an
// axis bounded by two planes, as dp3D 3.6 does it (measured: two separate spheres between
// two closing planes move with them, their positions scaled as the planes' about the
// mid-plane). Each step the particles' positions along the axis are scaled about the
// mid-plane by the planes' gap ratio; their velocities are not (they stay the motion
// relative to the affine field, as fix dp3d/box does for the box's axes), and the box's
// h_rate on that axis carries the affine rate to pair dp3d's slip (affine yes).
#ifndef DP3D_FIX_DP3D_WALL_AFFINE_H
#define DP3D_FIX_DP3D_WALL_AFFINE_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixDp3dObject;

class FixDp3dWallAffine : public Fix {
 public:
  FixDp3dWallAffine(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_integrate() override;
  // the axis and the mid-plane the positions are scaled about (compute dp3d/kinetic_energy)
  int affine_axis() const { return axis; }
  double affine_centre() const { return mid_prev; }

 protected:
  std::string id_upper, id_lower;    // the planes with normal +axis and -axis
  FixDp3dObject *upper, *lower;
  int axis;
  double mid_prev, gap_prev;    // where the particles were last scaled from
  void gap_at(double t, double &mid, double &gap) const;
  void set_affine_rate(double t);
};

}    // namespace LAMMPS_NS

#endif
