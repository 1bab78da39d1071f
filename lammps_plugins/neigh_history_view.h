// A view of LAMMPS's FixNeighHistory, whose header the wheel does not ship.
// The public members below come first in FixNeighHistory, right after the Fix base,
// in the pinned 22 Jul 2025 build (docs/references.md section 4). The pair
// checks the fix's style and these fields at run time before trusting the layout.
#ifndef DP3D_NEIGH_HISTORY_VIEW_H
#define DP3D_NEIGH_HISTORY_VIEW_H

#include "fix.h"

namespace LAMMPS_NS {

class NeighHistoryView : public Fix {
 public:
  int nlocal_neigh;
  int nall_neigh;
  int use_bit_flag;
  int **firstflag;
  double **firstvalue;
  class Pair *pair;
};

}    // namespace LAMMPS_NS

#endif
