#include "fix_dp3d_halt.h"

#include "error.h"
#include "invoked_computes.h"
#include "input.h"
#include "modify.h"
#include "timer.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group dp3d/halt v_name [watch v_q >=|<= value] ...
FixDp3dHalt::FixDp3dHalt(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ivar(-1), halted(false), tallied_end(false)
{
  const char *usage = "fix dp3d/halt: expected 'fix ID group dp3d/halt v_name "
                      "[watch v_q >=|<= value] ...'";
  if (narg < 4 || !utils::strmatch(arg[3], "^v_")) error->all(FLERR, usage);
  name = arg[3] + 2;
  for (int iarg = 4; iarg < narg; iarg += 4) {
    if (iarg + 3 >= narg || strcmp(arg[iarg], "watch") != 0 ||
        !utils::strmatch(arg[iarg + 1], "^v_"))
      error->all(FLERR, usage);
    Watch w;
    w.name = arg[iarg + 1] + 2;
    if (strcmp(arg[iarg + 2], ">=") == 0) w.sign = 1;
    else if (strcmp(arg[iarg + 2], "<=") == 0) w.sign = -1;
    else error->all(FLERR, usage);
    w.value = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
    watches.push_back(w);
  }
  nevery = 1;
  scalar_flag = 1;
  extscalar = 0;
}

int FixDp3dHalt::setmask()
{
  return END_OF_STEP | POST_RUN;
}

void FixDp3dHalt::init()
{
  ivar = input->variable->find(name.c_str());
  if (ivar < 0) error->all(FLERR, "fix dp3d/halt: no variable {}", name);
  if (!input->variable->equalstyle(ivar))
    error->all(FLERR, "fix dp3d/halt: variable {} is not equal-style", name);
  for (Watch &w : watches) {
    w.ivar = input->variable->find(w.name.c_str());
    if (w.ivar < 0 || !input->variable->equalstyle(w.ivar))
      error->all(FLERR, "fix dp3d/halt: watch needs an equal-style variable, not {}", w.name);
    w.seen = false;
  }
}

void FixDp3dHalt::setup(int /*vflag*/)
{
  tallied_end = false;
  // the first step's check: its computes are not known before the variable is evaluated
  modify->addstep_compute_all(update->ntimestep + 1);
}

void FixDp3dHalt::end_of_step()
{
  modify->clearstep_compute();
  const double stop = input->variable->compute_equal(ivar);
  const bool near = stop == 0.0 && predicts_next_step();
  // the computes these evaluations invoked, and only those, are needed at the next step;
  // every compute where a condition may be met there (its rows are dp3D output rows)
  dp3d::addstep_invoked_computes(modify, update->ntimestep + 1);
  if (near) modify->addstep_compute_all(update->ntimestep + 1);
  if (stop != 0.0) {
    halted = true;
    tallied_end = update->eflag_global == update->ntimestep &&
        update->vflag_global == update->ntimestep;
    timer->force_timeout();    // Verlet ends the run after this step
  }
}

// Whether a watched quantity, carried on two steps at its last change, reaches its value.
bool FixDp3dHalt::predicts_next_step()
{
  bool near = false;
  for (Watch &w : watches) {
    const double q = input->variable->compute_equal(w.ivar);
    const double ahead = w.seen ? q + 2.0 * (q - w.last) : q;
    if (w.sign * (ahead - w.value) >= 0.0) near = true;
    w.last = q;
    w.seen = true;
  }
  return near;
}

// 1 when the step the fix ended the last run at had its contacts and virial tallied (its
// outputs need no recomputation), else 0.
double FixDp3dHalt::compute_scalar()
{
  return tallied_end ? 1.0 : 0.0;
}

void FixDp3dHalt::post_run()
{
  if (halted) {
    timer->reset_timeout();    // as fix halt's 'error continue': the next run goes on
    halted = false;
  }
}
