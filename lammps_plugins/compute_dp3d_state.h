// compute dp3d/state: contact statistics of pair dp3d for dp3D's outputs and controls.
#ifndef DP3D_COMPUTE_DP3D_STATE_H
#define DP3D_COMPUTE_DP3D_STATE_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dState : public Compute {
 public:
  ComputeDp3dState(class LAMMPS *, int, char **);
  ~ComputeDp3dState() override;
  void init() override;
  void compute_vector() override;

 protected:
  double *stats;    // the pair's per-rank tallies
};

}    // namespace LAMMPS_NS

#endif
