// Ask LAMMPS for the computes an evaluation used, and only those, at a later step.
#ifndef DP3D_INVOKED_COMPUTES_H
#define DP3D_INVOKED_COMPUTES_H

#include "compute.h"
#include "modify.h"

namespace dp3d {

// Registers for step `next` the computes invoked since the last clearstep_compute() (those
// a variable evaluation used). This LAMMPS's Modify::addstep_compute registers every
// compute, which makes the pair tally its statistics and every compute its virial on
// every step (docs/performance.md).
inline void addstep_invoked_computes(LAMMPS_NS::Modify *modify, LAMMPS_NS::bigint next)
{
  for (LAMMPS_NS::Compute *c : modify->get_compute_list())
    if (c->timeflag && c->invoked_flag != LAMMPS_NS::Compute::INVOKED_NONE) c->addstep(next);
}

}    // namespace dp3d

#endif
