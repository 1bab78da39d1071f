// fix dp3d/bond_reach ID group FACTOR (fix_dp3d_bond_reach.h)
#include "fix_dp3d_bond_reach.h"

#include "atom.h"
#include "error.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixDp3dBondReach::FixDp3dBondReach(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 4) error->all(FLERR, "fix dp3d/bond_reach: expected 'fix ID group dp3d/bond_reach FACTOR'");
  factor = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(factor >= 1.0))
    error->all(FLERR, "fix dp3d/bond_reach: FACTOR must be >= 1, not {}", arg[3]);
}

int FixDp3dBondReach::setmask()
{
  return PRE_NEIGHBOR | POST_NEIGHBOR | MIN_PRE_NEIGHBOR | MIN_POST_NEIGHBOR;
}

void FixDp3dBondReach::pre_neighbor()
{
  const int n = atom->nlocal + atom->nghost;
  double *radius = atom->radius;
  radii.assign(radius, radius + n);
  for (int i = 0; i < n; i++) radius[i] *= factor;
}

void FixDp3dBondReach::post_neighbor()
{
  const int n = atom->nlocal + atom->nghost;
  if ((int) radii.size() != n)
    error->one(FLERR, "fix dp3d/bond_reach: the atoms changed during the neighbor-list build");
  double *radius = atom->radius;
  for (int i = 0; i < n; i++) radius[i] = radii[i];
  radii.clear();
}
