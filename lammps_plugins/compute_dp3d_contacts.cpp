#include "compute_dp3d_contacts.h"

#include "pair_dp3d.h"

#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;

// compute ID all dp3d/contacts
//   local array, one row per contact: tag_i tag_j delta a N h_x h_y h_z (tag_i < tag_j)
ComputeDp3dContacts::ComputeDp3dContacts(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/contacts takes no arguments");
  local_flag = 1;
  size_local_cols = PairDp3d::CONTACT_COLUMNS;
  size_local_rows = 0;
  array_local = nullptr;
}

ComputeDp3dContacts::~ComputeDp3dContacts()
{
  memory->destroy(array_local);
}

void ComputeDp3dContacts::init()
{
  pair = dynamic_cast<PairDp3d *>(force->pair_match("dp3d", 1));
  if (!pair) error->all(FLERR, "compute dp3d/contacts needs pair_style dp3d");
}

void ComputeDp3dContacts::compute_local()
{
  invoked_local = update->ntimestep;
  std::vector<double> rows;
  const int n = pair->contact_list(rows);
  if (n > nmax) {
    memory->destroy(array_local);
    nmax = n;
    memory->create(array_local, nmax, size_local_cols, "dp3d/contacts:array");
  }
  for (int r = 0; r < n; r++)
    for (int c = 0; c < size_local_cols; c++) array_local[r][c] = rows[r * size_local_cols + c];
  size_local_rows = n;
}
