// fix dp3d/halt: ends the run at the end of the first step where an equal-style variable
// (dp3d-lmp's termination conditions) is non-zero, as `fix halt 1 v_name != 0 error
// continue message no` does, but registers for the next step only the computes that the
// variable uses. LAMMPS's fix halt registers every compute for every step it checks,
// which makes pair dp3d tally its contact statistics and every compute its virial on
// every step (docs/performance.md).
#ifndef DP3D_FIX_DP3D_HALT_H
#define DP3D_FIX_DP3D_HALT_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixDp3dHalt : public Fix {
 public:
  FixDp3dHalt(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;

 protected:
  std::string name;    // the variable, without its v_
  int ivar;
  bool halted;         // this fix ended the run: the next one starts afresh
};

}    // namespace LAMMPS_NS

#endif
