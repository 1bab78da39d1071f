// fix dp3d/halt: ends the run at the end of the first step where an equal-style variable
// (dp3d-lmp's termination conditions) is non-zero, as `fix halt 1 v_name != 0 error
// continue message no` does, but registers for the next step only the computes that the
// variable uses. LAMMPS's fix halt registers every compute for every step it checks,
// which makes pair dp3d tally its contact statistics and every compute its virial on
// every step (docs/performance.md).
//
// The step a run ends at is a dp3D output step (its last rows, _coord and _histc), which
// needs the contacts tallied on that very step: a recomputation after the run would not
// give that step's forces (its velocities are a half step on, its plastic contacts read as
// unloading, its sliding ones as sticking: docs/numerics.md). With 'watch v_q OP value'
// (OP >= or <=) the fix follows the quantity q of each condition and registers every
// compute for the next step when q, extrapolated two steps at its last rate of change,
// reaches its value; its scalar says whether the step it ended the run at was tallied.
#ifndef DP3D_FIX_DP3D_HALT_H
#define DP3D_FIX_DP3D_HALT_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixDp3dHalt : public Fix {
 public:
  FixDp3dHalt(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_scalar() override;

 protected:
  struct Watch {
    std::string name;    // the variable, without its v_
    int ivar = -1;
    int sign = 1;        // +1 for >=, -1 for <=
    double value = 0.0;
    double last = 0.0;   // q at the previous check
    bool seen = false;
  };
  std::string name;    // the variable, without its v_
  int ivar;
  bool halted;         // this fix ended the run: the next one starts afresh
  bool tallied_end;    // the step it ended the run at had its contacts tallied
  std::vector<Watch> watches;

  bool predicts_next_step();
};

}    // namespace LAMMPS_NS

#endif
