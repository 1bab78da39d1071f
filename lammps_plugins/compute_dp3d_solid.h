// compute dp3d/solid: the packing's particles as LAMMPS holds them: their number, solid
// volume, mean radius and the radii's standard deviation, for the density and dp3D's
// outputs (tstress C30rp, zave C18Npart C21rp_mic C22sigma_rp).
#ifndef DP3D_COMPUTE_DP3D_SOLID_H
#define DP3D_COMPUTE_DP3D_SOLID_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dSolid : public Compute {
 public:
  ComputeDp3dSolid(class LAMMPS *, int, char **);
  ~ComputeDp3dSolid() override;
  void init() override;
  void compute_vector() override;

 protected:
  bigint measured_at_build;    // Neighbor::ncalls when the particles were last measured
  void measure();
};

}    // namespace LAMMPS_NS

#endif
