#include "compute_dp3d_bond_breaks.h"

#include "pair_dp3d.h"
#include "plugin_columns.h"

#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;

// compute ID all dp3d/bond_breaks
//   local array, one row per stiffness bond broken on this rank since the last call:
//   step tag_i tag_j mode (mode 1 tension, 2 shear; tag_j an object's dp3D number for a
//   bond with it)
ComputeDp3dBondBreaks::ComputeDp3dBondBreaks(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/bond_breaks takes no arguments");
  local_flag = 1;
  size_local_cols = dp3d::columns::bond_break::COUNT;
  size_local_rows = 0;
  array_local = nullptr;
}

ComputeDp3dBondBreaks::~ComputeDp3dBondBreaks()
{
  memory->destroy(array_local);
}

void ComputeDp3dBondBreaks::init()
{
  pair = dynamic_cast<PairDp3d *>(force->pair_match("dp3d", 1));
  if (!pair) error->all(FLERR, "compute dp3d/bond_breaks needs pair_style dp3d");
}

void ComputeDp3dBondBreaks::compute_local()
{
  invoked_local = update->ntimestep;
  std::vector<double> rows;
  pair->take_bond_breaks(rows);
  const int n = (int) (rows.size() / size_local_cols);
  if (n > nmax) {
    memory->destroy(array_local);
    nmax = n;
    memory->create(array_local, nmax, size_local_cols, "dp3d/bond_breaks:array");
  }
  for (int r = 0; r < n; r++)
    for (int c = 0; c < size_local_cols; c++) array_local[r][c] = rows[r * size_local_cols + c];
  size_local_rows = n;
}
