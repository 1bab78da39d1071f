// fix dp3d/timestep: dp3D's adaptive time step (laws/time_step.h). Every N steps it reads
// the mean contact radius from compute dp3d/state (tallied on those steps only) and sets
// the time step as LAMMPS's `timestep` command does.
#ifndef DP3D_FIX_DP3D_TIMESTEP_H
#define DP3D_FIX_DP3D_TIMESTEP_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixDp3dTimestep : public Fix {
 public:
  FixDp3dTimestep(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  void scale_masses(double ratio);

 protected:
  double safe_dt, estar, dt_max, period;
  std::string state_id;
  class Compute *state;
  double mean_mass() const;
  void set_timestep(double dt);
};

}    // namespace LAMMPS_NS

#endif
