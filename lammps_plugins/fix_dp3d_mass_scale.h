// fix dp3d/mass_scale: the mass upscaling follows the mean pressure (laws/mass_scale.h).
// Every N steps it evaluates the pressure variable, multiplies every particle's mass by the
// change of the scale, and the time step (a fraction of the Rayleigh time, which goes as the
// square root of the mass) and fix dp3d/timestep's cap by its square root, unless the
// keyword 'timestep keep' keeps them (dp3D's masses, whose step is not changed with them).
#ifndef DP3D_FIX_DP3D_MASS_SCALE_H
#define DP3D_FIX_DP3D_MASS_SCALE_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixDp3dMassScale : public Fix {
 public:
  FixDp3dMassScale(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;

 protected:
  std::string pressure_name;
  int pressure_ivar;
  double s_per_pascal, p_floor, s_min, change_limit;
  double scale;          // the factor the particles' masses carry now
  bool first_setup;
  bool keep_timestep;
  void update_scale(double limit);
};

}    // namespace LAMMPS_NS

#endif
