// compute dp3d/bond_breaks: the stiffness bonds pair dp3d broke since the last call, as a
// local array (dp3D's fract_bonds rows; plugin_columns.h, bond_break).
#ifndef DP3D_COMPUTE_DP3D_BOND_BREAKS_H
#define DP3D_COMPUTE_DP3D_BOND_BREAKS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dBondBreaks : public Compute {
 public:
  ComputeDp3dBondBreaks(class LAMMPS *, int, char **);
  ~ComputeDp3dBondBreaks() override;
  void init() override;
  void compute_local() override;

 protected:
  class PairDp3d *pair;
  int nmax;
};

}    // namespace LAMMPS_NS

#endif
