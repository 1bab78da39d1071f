// compute dp3d/force_error: dp3D 3.6's force error, tstress C28ferror (measured,
// docs/outputs.md): the mean over the particles of |the net force of a particle's contacts|
// over |the largest of them|, 0 for a particle without contacts.
#ifndef DP3D_COMPUTE_DP3D_FORCE_ERROR_H
#define DP3D_COMPUTE_DP3D_FORCE_ERROR_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dForceError : public Compute {
 public:
  ComputeDp3dForceError(class LAMMPS *, int, char **);
  void init() override;
  double compute_scalar() override;

 protected:
  class Pair *pair;
};

}    // namespace LAMMPS_NS

#endif
