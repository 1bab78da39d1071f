// compute dp3d/particle_virial: each particle's share of the contact virial, the branch
// vector weighting of guide eq. (64), for the per-particle stress of eqs. (61)-(62); and
// the sums of the virial's other triangle (yx zx zy) over the particles.
#ifndef DP3D_COMPUTE_DP3D_PARTICLE_VIRIAL_H
#define DP3D_COMPUTE_DP3D_PARTICLE_VIRIAL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dParticleVirial : public Compute {
 public:
  ComputeDp3dParticleVirial(class LAMMPS *, int, char **);
  ~ComputeDp3dParticleVirial() override;
  void init() override;
  void compute_peratom() override;
  void compute_vector() override;

 protected:
  class Pair *pair;
  int nmax;
  double transposed[3];
};

}    // namespace LAMMPS_NS

#endif
