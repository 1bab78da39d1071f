// fix dp3d/box: the periodic box under dp3D's loading conditions.
// Per axis: an imposed strain rate, or a stress control (proportional); pressure on
// all axes; affine remap of particle positions per axis.
#ifndef DP3D_FIX_DP3D_BOX_H
#define DP3D_FIX_DP3D_BOX_H

#include "fix.h"

#include <string>
#include "laws/box_control.h"

namespace LAMMPS_NS {

class FixDp3dBox : public Fix {
 public:
  FixDp3dBox(class LAMMPS *, int, char **);
  ~FixDp3dBox() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_integrate() override;
  void end_of_step() override;
  double compute_vector(int) override;
  // what fix dp3d/viscous_solve reads: whether axis k has a stress target, the target
  // (Pa, tension positive), and the axis's strain rate now (1/s)
  bool stress_axis(int k) const { return mode[k] == STRESS; }
  bool pressure_target() const { return mode[0] == PRESSURE; }
  double stress_target(int k) const { return target[k]; }
  double strain_rate(int k) const { return epsdot[k]; }
  // the multiplier of every rate (kin_energy=, ferror=, vmax=, epsilon=), 1 without one
  double rate_multiplier() const { return rate_factor; }

 protected:
  enum Mode { FREE = 0, RATE = 1, STRESS = 2, PRESSURE = 3 };
  int mode[3];
  double rate0[3];       // imposed or scale strain rate of each axis (1/s)
  double target[3];      // target dp3D stress (tension positive) or pressure (Pa)
  double sref[3];        // stress scale of the controller (Pa)
  double gain;           // P_fact
  int pid;               // 1: PID_controller, else proportional
  double ki, kd, tau;    // PID integral and derivative gains, time constant (s)
  dp3d::PidState pid_state[3];
  int affine[3];         // 1: positions follow the box on this axis
  int constant_velocity;
  double length0[3];     // box lengths at the start
  double epsdot[3];      // current strain rates
  int fracture_axis;     // -1, or the axis whose stress the fracture= criterion follows
  double sigma_abs, sigma_abs_max;    // |stress| of that axis, now and its maximum
  int started;
  char *id_stress;
  class Compute *stress;
  std::string stress_variable_names[3];    // 'stress_variables': dp3D's sigma_xx, yy, zz
  int stress_ivar[3];
  // 'kin_energy TARGET CTRL_FACT EVERY EXPONENT VAR' or 'strain_limit EPS CTRL_FACT':
  // the multiplier of all rates, within [1/ctrl_fact, ctrl_fact]
  double ke_target, ctrl_fact, ke_exponent, rate_factor;
  int ke_every, ke_ivar;
  std::string ke_variable_name;
  void update_rate_factor();
  double strain_limit;
  int viscous;               // stress targets of a viscous packing (viscous_strain_rate)
  double viscous_n, viscous_gain, viscous_limit;
  std::string sinter_id;     // the sintering mode's quasi-static solve, which sets the rates
  class FixDp3dViscousSolve *solver;
  bool read_stress(double *sigma, double &pressure);
};

}    // namespace LAMMPS_NS

#endif
