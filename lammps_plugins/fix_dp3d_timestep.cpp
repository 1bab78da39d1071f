#include "fix_dp3d_timestep.h"

#include "atom.h"
#include "compute.h"
#include "error.h"
#include "laws/time_step.h"
#include "modify.h"
#include "reset_timestep.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

// a step grows at most by this factor from one update to the next (it shrinks at once)
static constexpr double GROWTH_LIMIT = 2.0;

// fix ID group dp3d/timestep N safe_dt E* dt_max state_compute_id [period P]
//   dt = P safe_dt sqrt(m / (2 E* a)), P = 4 pi unless given (laws/time_step.h)
FixDp3dTimestep::FixDp3dTimestep(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), period(dp3d::DP3D_LMP_STEP_PERIOD), state(nullptr)
{
  if (narg != 8 && !(narg == 10 && strcmp(arg[8], "period") == 0))
    error->all(FLERR, "fix dp3d/timestep: expected 'fix ID group dp3d/timestep N safe_dt "
                      "E* dt_max state_compute_id [period P]'");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  safe_dt = utils::numeric(FLERR, arg[4], false, lmp);
  estar = utils::numeric(FLERR, arg[5], false, lmp);
  dt_max = utils::numeric(FLERR, arg[6], false, lmp);
  state_id = arg[7];
  if (narg == 10) period = utils::numeric(FLERR, arg[9], false, lmp);
  if (nevery <= 0 || safe_dt <= 0.0 || estar <= 0.0 || dt_max <= 0.0 || period <= 0.0)
    error->all(FLERR, "fix dp3d/timestep: N, safe_dt, E*, dt_max and P must be positive");
  scalar_flag = 1;
  extscalar = 0;
  global_freq = 1;
}

int FixDp3dTimestep::setmask()
{
  return END_OF_STEP;
}

void FixDp3dTimestep::init()
{
  state = modify->get_compute_by_id(state_id);
  if (!state || !utils::strmatch(state->style, "^dp3d/state"))
    error->all(FLERR, "fix dp3d/timestep: {} is not a compute dp3d/state", state_id);
  if (!atom->rmass_flag) error->all(FLERR, "fix dp3d/timestep needs per-particle masses");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "fix dp3d/timestep does not support run_style respa");
}

void FixDp3dTimestep::setup(int /*vflag*/)
{
  // the first update is at the next multiple of N: the pair tallies its contacts there
  state->addstep((update->ntimestep / nevery + 1) * nevery);
}

double FixDp3dTimestep::mean_mass() const
{
  double local[2] = {0.0, (double) atom->nlocal}, all[2];
  for (int i = 0; i < atom->nlocal; i++) local[0] += atom->rmass[i];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  return all[1] > 0.0 ? all[0] / all[1] : 0.0;
}

void FixDp3dTimestep::end_of_step()
{
  if (state->invoked_vector != update->ntimestep) state->compute_vector();
  const double mean_a = state->vector[1];    // c_ID[2], the mean contact radius
  set_timestep(dp3d::contact_time_step(safe_dt, mean_mass(), estar, mean_a, dt_max,
                                       update->dt, GROWTH_LIMIT, period));
  state->addstep(update->ntimestep + nevery);
}

void FixDp3dTimestep::set_timestep(double dt)
{
  dp3d::reset_timestep(lmp, dt);
}

// the masses were multiplied by `ratio` (fix dp3d/mass_scale): the cap, a fraction of the
// Rayleigh time, follows them
void FixDp3dTimestep::scale_masses(double ratio)
{
  dt_max *= std::sqrt(ratio);
}

double FixDp3dTimestep::compute_scalar()
{
  return update->dt;
}
