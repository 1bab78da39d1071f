// compute dp3d/material_stress: the stress partition per material of guide eq. (64).
#ifndef DP3D_COMPUTE_DP3D_MATERIAL_STRESS_H
#define DP3D_COMPUTE_DP3D_MATERIAL_STRESS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dMaterialStress : public Compute {
 public:
  ComputeDp3dMaterialStress(class LAMMPS *, int, char **);
  ~ComputeDp3dMaterialStress() override;
  void init() override;
  void compute_vector() override;

 protected:
  double *virial;    // the pair's per-rank, per-type tallies
};

}    // namespace LAMMPS_NS

#endif
