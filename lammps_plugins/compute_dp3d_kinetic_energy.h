// compute dp3d/kinetic_energy: the particles' kinetic energy as dp3D 3.6 counts it, the affine
// velocity field of the imposed strain rates included (tstress C26kin_mJ and eq. 24's E_c:
// measured, docs/outputs.md).
#ifndef DP3D_COMPUTE_DP3D_KINETIC_ENERGY_H
#define DP3D_COMPUTE_DP3D_KINETIC_ENERGY_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dKineticEnergy : public Compute {
 public:
  ComputeDp3dKineticEnergy(class LAMMPS *, int, char **);
  void init() override {}
  double compute_scalar() override;
};

}    // namespace LAMMPS_NS

#endif
