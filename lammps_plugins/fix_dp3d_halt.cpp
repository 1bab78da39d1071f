#include "fix_dp3d_halt.h"

#include "error.h"
#include "invoked_computes.h"
#include "input.h"
#include "modify.h"
#include "timer.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group dp3d/halt v_name
FixDp3dHalt::FixDp3dHalt(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ivar(-1), halted(false)
{
  if (narg != 4 || !utils::strmatch(arg[3], "^v_"))
    error->all(FLERR, "fix dp3d/halt: expected 'fix ID group dp3d/halt v_name'");
  name = arg[3] + 2;
  nevery = 1;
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
}

void FixDp3dHalt::setup(int /*vflag*/)
{
  // the first step's check: its computes are not known before the variable is evaluated
  modify->addstep_compute_all(update->ntimestep + 1);
}

void FixDp3dHalt::end_of_step()
{
  modify->clearstep_compute();
  const double stop = input->variable->compute_equal(ivar);
  // the computes this evaluation invoked, and only those, are needed at the next step
  dp3d::addstep_invoked_computes(modify, update->ntimestep + 1);
  if (stop != 0.0) {
    halted = true;
    timer->force_timeout();    // Verlet ends the run after this step
  }
}

void FixDp3dHalt::post_run()
{
  if (halted) {
    timer->reset_timeout();    // as fix halt's 'error continue': the next run goes on
    halted = false;
  }
}
