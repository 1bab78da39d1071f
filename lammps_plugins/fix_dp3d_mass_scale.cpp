#include "fix_dp3d_mass_scale.h"

#include "atom.h"
#include "error.h"
#include "fix_dp3d_timestep.h"
#include "input.h"
#include "laws/mass_scale.h"
#include "modify.h"
#include "reset_timestep.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group dp3d/mass_scale N v_pressure s_per_pascal p_floor s_min s_now change_limit
//     [timestep follow|keep]
//   s = max(s_min, s_per_pascal max(p, p_floor)); s_now: the scale the masses carry at the
//   start; change_limit (> 1): the largest factor from one update to the next, 0 for none;
//   timestep: the step goes as sqrt(s) (follow, the default) or stays (keep), until the
//   adaptive step (fix dp3d/timestep, whose cap follows s) changes it
FixDp3dMassScale::FixDp3dMassScale(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pressure_ivar(-1), first_setup(true), keep_timestep(false)
{
  const bool keyword = narg == 12 && strcmp(arg[10], "timestep") == 0 &&
      (strcmp(arg[11], "keep") == 0 || strcmp(arg[11], "follow") == 0);
  if ((narg != 10 && !keyword) || !utils::strmatch(arg[4], "^v_"))
    error->all(FLERR, "fix dp3d/mass_scale: expected 'fix ID group dp3d/mass_scale N "
                      "v_pressure s_per_pascal p_floor s_min s_now change_limit "
                      "[timestep follow|keep]'");
  keep_timestep = keyword && strcmp(arg[11], "keep") == 0;
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  pressure_name = arg[4] + 2;
  s_per_pascal = utils::numeric(FLERR, arg[5], false, lmp);
  p_floor = utils::numeric(FLERR, arg[6], false, lmp);
  s_min = utils::numeric(FLERR, arg[7], false, lmp);
  scale = utils::numeric(FLERR, arg[8], false, lmp);
  change_limit = utils::numeric(FLERR, arg[9], false, lmp);
  if (nevery <= 0 || s_per_pascal <= 0.0 || p_floor <= 0.0 || s_min <= 0.0 || scale <= 0.0 ||
      (change_limit != 0.0 && change_limit <= 1.0))
    error->all(FLERR, "fix dp3d/mass_scale: N, s_per_pascal, p_floor, s_min and s_now must "
                      "be positive, change_limit above 1 or 0 (none)");
  scalar_flag = 1;
  extscalar = 0;
  global_freq = 1;
}

int FixDp3dMassScale::setmask()
{
  return END_OF_STEP;
}

void FixDp3dMassScale::init()
{
  pressure_ivar = input->variable->find(pressure_name.c_str());
  if (pressure_ivar < 0) error->all(FLERR, "fix dp3d/mass_scale: no variable {}", pressure_name);
  if (!input->variable->equalstyle(pressure_ivar))
    error->all(FLERR, "fix dp3d/mass_scale: variable {} is not equal-style", pressure_name);
  if (!atom->rmass_flag) error->all(FLERR, "fix dp3d/mass_scale needs per-particle masses");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "fix dp3d/mass_scale does not support run_style respa");
}

void FixDp3dMassScale::setup(int /*vflag*/)
{
  // the first setup of all has every compute tallied (Modify::init): the masses follow the
  // starting pressure at once; later setups (dp3d-lmp's chunks of steps) change nothing
  if (first_setup) {
    first_setup = false;
    update_scale(0.0);
  }
  modify->addstep_compute_all((update->ntimestep / nevery + 1) * nevery);
}

void FixDp3dMassScale::end_of_step()
{
  update_scale(change_limit);
  modify->addstep_compute_all(update->ntimestep + nevery);
}

void FixDp3dMassScale::update_scale(double limit)
{
  modify->clearstep_compute();
  const double pressure = input->variable->compute_equal(pressure_ivar);
  const double next =
      dp3d::pressure_following_scale(pressure, s_per_pascal, p_floor, s_min, scale, limit);
  if (next == scale) return;
  const double ratio = next / scale;
  scale = next;
  double *rmass = atom->rmass;
  const int n = atom->nlocal + atom->nghost;
  for (int i = 0; i < n; i++) rmass[i] *= ratio;
  // the adaptive step's cap, a fraction of the Rayleigh time, follows the masses either
  // way: with 'keep' the step itself is left to the adaptive step's next update (dp3D's
  // own step follows its masses), or stays where there is none (a fixed_dt)
  for (auto *f : modify->get_fix_by_style("^dp3d/timestep"))
    static_cast<FixDp3dTimestep *>(f)->scale_masses(ratio);
  if (keep_timestep) return;
  dp3d::reset_timestep(lmp, update->dt * std::sqrt(ratio));
}

double FixDp3dMassScale::compute_scalar()
{
  return scale;
}
