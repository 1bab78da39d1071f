#include "fix_dp3d_imposed.h"

#include "atom.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID all dp3d/imposed [velocity TAG x|y|z V] [rotation TAG] [force_rate TAG x|y|z RATE] ...
// After the forces of each step (and at the run's setup), on the particle of tag TAG:
// - velocity: its velocity component is V (m/s) and its force component 0, so that it moves
//   by V dt each step (deltax=i,V: dx = V dt, guide 2.12; m/s, measured in dp3D 3.6);
// - rotation: it does not turn (deltar=i,0.: only a zero rotation, guide 2.12);
// - force_rate: a force RATE t (N) is added along the axis, t the run's time (deltaFz=i,RATE:
//   dF = RATE dt each step, guide 2.13).
FixDp3dImposed::FixDp3dImposed(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  auto axis_of = [&](const char *word) -> int {
    if (strcmp(word, "x") == 0) return 0;
    if (strcmp(word, "y") == 0) return 1;
    if (strcmp(word, "z") == 0) return 2;
    error->all(FLERR, "fix dp3d/imposed: axis must be x, y or z, not '{}'", word);
    return -1;
  };
  int iarg = 3;
  while (iarg < narg) {
    Imposed m;
    if (strcmp(arg[iarg], "velocity") == 0 || strcmp(arg[iarg], "force_rate") == 0) {
      if (iarg + 3 >= narg)
        error->all(FLERR, "fix dp3d/imposed: '{}' needs TAG AXIS VALUE", arg[iarg]);
      m.kind = arg[iarg][0] == 'v' ? VELOCITY : FORCE_RATE;
      m.tag = utils::tnumeric(FLERR, arg[iarg + 1], false, lmp);
      m.axis = axis_of(arg[iarg + 2]);
      m.value = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      iarg += 4;
    } else if (strcmp(arg[iarg], "rotation") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "fix dp3d/imposed: 'rotation' needs TAG");
      m.kind = ROTATION;
      m.tag = utils::tnumeric(FLERR, arg[iarg + 1], false, lmp);
      m.axis = 0;
      m.value = 0.0;
      iarg += 2;
    } else {
      error->all(FLERR, "fix dp3d/imposed: unknown keyword '{}' (expected velocity, rotation, "
                 "force_rate)", arg[iarg]);
    }
    if (m.tag <= 0) error->all(FLERR, "fix dp3d/imposed: particle tags start at 1");
    imposed.push_back(m);
  }
  if (imposed.empty()) error->all(FLERR, "fix dp3d/imposed: nothing imposed");
}

int FixDp3dImposed::setmask()
{
  return POST_FORCE;
}

void FixDp3dImposed::init()
{
  if (!atom->map_style)
    error->all(FLERR, "fix dp3d/imposed needs an atom map (atom_modify map array)");
  for (const Imposed &m : imposed)
    if (m.kind == ROTATION && (!atom->omega_flag || !atom->torque_flag))
      error->all(FLERR, "fix dp3d/imposed rotation needs atom_style sphere");
}

void FixDp3dImposed::setup(int vflag)
{
  post_force(vflag);
}

void FixDp3dImposed::post_force(int /*vflag*/)
{
  double **v = atom->v, **f = atom->f;
  const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  for (const Imposed &m : imposed) {
    const int i = atom->map(m.tag);
    if (i < 0 || i >= atom->nlocal) continue;    // another rank's particle
    if (m.kind == VELOCITY) {
      v[i][m.axis] = m.value;
      f[i][m.axis] = 0.0;
    } else if (m.kind == ROTATION) {
      for (int k = 0; k < 3; k++) atom->omega[i][k] = atom->torque[i][k] = 0.0;
    } else {
      f[i][m.axis] += m.value * time;
    }
  }
}
