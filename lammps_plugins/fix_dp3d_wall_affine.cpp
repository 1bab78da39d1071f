#include "fix_dp3d_wall_affine.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_dp3d_object.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group dp3d/wall_affine UPPER LOWER x|y|z
// UPPER, LOWER: the fix dp3d/object planes with normal +axis (at +R) and -axis (at -R).
FixDp3dWallAffine::FixDp3dWallAffine(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), upper(nullptr), lower(nullptr), axis(-1), mid_prev(0.0), gap_prev(0.0)
{
  if (narg != 6) error->all(FLERR, "fix dp3d/wall_affine: expected UPPER LOWER x|y|z");
  id_upper = arg[3];
  id_lower = arg[4];
  if (strlen(arg[5]) == 1 && arg[5][0] >= 'x' && arg[5][0] <= 'z') axis = arg[5][0] - 'x';
  if (axis < 0) error->all(FLERR, "fix dp3d/wall_affine: axis must be x, y or z, found '{}'",
                           arg[5]);
}

int FixDp3dWallAffine::setmask()
{
  return POST_INTEGRATE;
}

void FixDp3dWallAffine::init()
{
  upper = dynamic_cast<FixDp3dObject *>(modify->get_fix_by_id(id_upper));
  lower = dynamic_cast<FixDp3dObject *>(modify->get_fix_by_id(id_lower));
  if (!upper || !lower)
    error->all(FLERR, "fix dp3d/wall_affine: {} and {} must be fix dp3d/object planes",
               id_upper, id_lower);
  if (domain->periodicity[axis])
    error->all(FLERR, "fix dp3d/wall_affine: the axis between two planes is not periodic");
}

// The mid-plane and the gap at time t: the upper plane at +R_up, the lower at -R_down.
void FixDp3dWallAffine::gap_at(double t, double &mid, double &gap) const
{
  const double up = upper->surface_size(t), down = lower->surface_size(t);
  mid = 0.5 * (up - down);
  gap = up + down;
}

// pair dp3d reads the affine velocity gradient of an axis as h_rate / h
void FixDp3dWallAffine::set_affine_rate(double t)
{
  const double dt = update->dt;
  double mid, gap_now, gap_next;
  gap_at(t, mid, gap_now);
  gap_at(t + dt, mid, gap_next);
  domain->h_rate[axis] = (gap_next / gap_now - 1.0) / dt * domain->h[axis];
  domain->h_ratelo[axis] = -0.5 * domain->h_rate[axis];
}

void FixDp3dWallAffine::setup(int)
{
  const double t = upper->current_time();
  gap_at(t, mid_prev, gap_prev);
  set_affine_rate(t);
}

// positions from the planes at the last scaling to the planes now: the particles follow
// them exactly, whatever the steps were
void FixDp3dWallAffine::post_integrate()
{
  const double t = upper->current_time();
  double mid, gap;
  gap_at(t, mid, gap);
  const double scale = gap / gap_prev;
  double **x = atom->x;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) x[i][axis] = mid + (x[i][axis] - mid_prev) * scale;
  mid_prev = mid;
  gap_prev = gap;
  set_affine_rate(t);
}
