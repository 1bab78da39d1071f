// Changing the time step inside a run, as LAMMPS's `timestep` command and fix dt/reset do
// it (r-RESPA, which needs more, is refused by the fixes that call this).
#ifndef DP3D_RESET_TIMESTEP_H
#define DP3D_RESET_TIMESTEP_H

#include "fix.h"
#include "force.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

namespace dp3d {

inline void reset_timestep(LAMMPS_NS::LAMMPS *lmp, double dt)
{
  if (dt == lmp->update->dt) return;
  lmp->update->update_time();
  lmp->update->dt = dt;
  lmp->update->dt_default = 0;
  if (lmp->force->pair) lmp->force->pair->reset_dt();
  for (auto &ifix : lmp->modify->get_fix_list()) ifix->reset_dt();
  lmp->output->reset_dt();
}

}    // namespace dp3d

#endif
