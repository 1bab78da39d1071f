// fix dp3d/bond_reach: keeps the stiffness bonds whose spheres are apart through LAMMPS's
// neighbor-list builds. The size neighbor lists that carry contact history
// (REQ_SIZE | REQ_HISTORY) keep a pair's history only where r < R_i + R_j at the build
// (FixNeighHistory::post_neighbor): a bond apart would be forgotten, and with it the bond.
// Around each build this fix scales every radius, ghosts included, by 1 + bond_reach (the
// distance up to which pair dp3d holds a bond), and puts the radii back, bit for bit, right
// after it. pair dp3d adds it itself to a scene of stiffness bonds.
#ifndef DP3D_FIX_DP3D_BOND_REACH_H
#define DP3D_FIX_DP3D_BOND_REACH_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixDp3dBondReach : public Fix {
 public:
  FixDp3dBondReach(class LAMMPS *, int, char **);
  int setmask() override;
  void setup_pre_neighbor() override { pre_neighbor(); }
  void setup_post_neighbor() override { post_neighbor(); }
  void min_pre_neighbor() override { pre_neighbor(); }
  void min_post_neighbor() override { post_neighbor(); }
  void pre_neighbor() override;
  void post_neighbor() override;

 protected:
  double factor;                 // 1 + bond_reach
  std::vector<double> radii;     // the radii of the build's atoms, as they were
};

}    // namespace LAMMPS_NS

#endif
