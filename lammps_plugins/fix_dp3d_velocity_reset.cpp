#include "fix_dp3d_velocity_reset.h"

#include "laws/velocity_reset.h"

#include "atom.h"
#include "error.h"
#include "modify.h"

#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group dp3d/velocity_reset
// After the forces of a step: v = 0 for every particle of the group whose force does not
// push it along its velocity (F . v <= 0). Rotations keep their velocity, as dp3D's do
// (measured: a free pair keeps spinning). Its scalar is the number of particles reset on
// the last step.
FixDp3dVelocityReset::FixDp3dVelocityReset(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), resets(0.0)
{
  if (narg != 3) error->all(FLERR, "fix dp3d/velocity_reset takes no arguments");
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 1;
}

int FixDp3dVelocityReset::setmask()
{
  return POST_FORCE;
}

void FixDp3dVelocityReset::init()
{
  // the fixes that add forces after the pair must run before this one
  bool seen = false;
  for (const auto &fix : modify->get_fix_list()) {
    if (fix == this) seen = true;
    else if (seen && (fix->setmask() & POST_FORCE) && strncmp(fix->style, "dp3d/object", 11) == 0)
      error->all(FLERR, "fix dp3d/velocity_reset must come after fix {} ({}), which adds forces",
                 fix->id, fix->style);
  }
}

void FixDp3dVelocityReset::post_force(int /*vflag*/)
{
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  int n = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !dp3d::velocity_resets(f[i], v[i])) continue;
    v[i][0] = v[i][1] = v[i][2] = 0.0;
    n++;
  }
  resets = n;
}

double FixDp3dVelocityReset::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&resets, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
