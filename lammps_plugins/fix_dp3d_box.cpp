#include "fix_dp3d_box.h"

#include "invoked_computes.h"
#include "fix_dp3d_viscous_solve.h"
#include "plugin_columns.h"

#include "atom.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group dp3d/box [x|y|z rate R | x|y|z stress S R0 SREF] [pressure P R0]
//     [affine AX AY AZ] [velocity current|constant] [gain G] [pid KI KD TAU]
//     [fracture_axis x|y|z] [stress_compute ID | stress_variables VXX VYY VZZ]
//     [kin_energy|proportional TARGET CTRL_FACT EVERY EXPONENT VAR]
//     [strain_limit EPS CTRL_FACT] [viscous N GAIN LIMIT] [sinter SOLVE_ID]
// stress_variables: equal-style variables that give the axis stresses directly, in
// dp3D's sign (tension positive), e.g. those of a reference volume (guide 4.5).
// kin_energy: every EVERY steps the equal-style variable VAR (the normalised kinetic
// energy of eq. 24, negative where undefined) sets the multiplier of every imposed and
// controller rate (laws/box_control.h, kinetic_rate_factor); proportional: the same on
// another measure (guide 6's ferror=: dp3D's force error, tstress C28), VAR <= 0 leaving
// the multiplier as it is.
// strain_limit (guide 6, 'epsilon='): once any axis's true strain |ln(L/L0)| exceeds EPS,
// every rate is divided by CTRL_FACT, for the rest of the run.
// viscous: the stress targets of a viscous packing of rate exponent N (the viscoplasticity
// mode) follow laws/box_control.h's viscous_strain_rate in place of the proportional law.
// sinter: the stress targets of the sintering mode: the rates of the stress-controlled axes
// are those that fix dp3d/viscous_solve SOLVE_ID solved for with the particles' velocities
// (its targets), within |R0| when R0 > 0; no stress source is needed (none is read).
FixDp3dBox::FixDp3dBox(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), gain(1.0), pid(0), ki(0.0), kd(0.0), tau(0.0), constant_velocity(0), fracture_axis(-1),
    sigma_abs(0.0), sigma_abs_max(0.0), started(0), id_stress(nullptr),
    stress(nullptr), ke_target(0.0), ctrl_fact(1.0), ke_exponent(1.0), rate_factor(1.0),
    ke_every(0), ke_ivar(-1), strain_limit(0.0), viscous(0), viscous_n(0.0),
    viscous_gain(0.0), viscous_limit(0.0), solver(nullptr)
{
  for (int k = 0; k < 3; k++) {
    mode[k] = FREE;
    rate0[k] = target[k] = epsdot[k] = 0.0;
    sref[k] = 1.0;
    affine[k] = 1;
    length0[k] = 0.0;
  }
  auto num = [&](int i) {
    if (i >= narg) error->all(FLERR, "fix dp3d/box: missing value after '{}'", arg[i - 1]);
    return utils::numeric(FLERR, arg[i], false, lmp);
  };
  int iarg = 3;
  while (iarg < narg) {
    const char *kw = arg[iarg];
    const int axis = (strlen(kw) == 1 && kw[0] >= 'x' && kw[0] <= 'z') ? kw[0] - 'x' : -1;
    if (axis >= 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix dp3d/box: '{}' needs a mode", kw);
      if (strcmp(arg[iarg + 1], "rate") == 0) {
        mode[axis] = RATE;
        rate0[axis] = num(iarg + 2);
        iarg += 3;
      } else if (strcmp(arg[iarg + 1], "stress") == 0) {
        mode[axis] = STRESS;
        target[axis] = num(iarg + 2);
        rate0[axis] = num(iarg + 3);
        sref[axis] = num(iarg + 4);
        if (sref[axis] <= 0.0) error->all(FLERR, "fix dp3d/box: stress scale must be > 0");
        iarg += 5;
      } else {
        error->all(FLERR, "fix dp3d/box: axis mode must be 'rate' or 'stress', found '{}'",
                   arg[iarg + 1]);
      }
    } else if (strcmp(kw, "pressure") == 0) {
      const double p = num(iarg + 1), r = num(iarg + 2);
      if (p <= 0.0) error->all(FLERR, "fix dp3d/box: target pressure must be > 0");
      for (int k = 0; k < 3; k++) {
        mode[k] = PRESSURE;
        target[k] = p;
        sref[k] = p;
        rate0[k] = r;
      }
      iarg += 3;
    } else if (strcmp(kw, "affine") == 0) {
      for (int k = 0; k < 3; k++) affine[k] = (int) num(iarg + 1 + k) != 0;
      iarg += 4;
    } else if (strcmp(kw, "velocity") == 0 && iarg + 1 < narg) {
      if (strcmp(arg[iarg + 1], "constant") == 0) constant_velocity = 1;
      else if (strcmp(arg[iarg + 1], "current") == 0) constant_velocity = 0;
      else error->all(FLERR, "fix dp3d/box: velocity must be current or constant");
      iarg += 2;
    } else if (strcmp(kw, "pid") == 0) {
      pid = 1;
      ki = num(iarg + 1);
      kd = num(iarg + 2);
      tau = num(iarg + 3);
      if (tau <= 0.0) error->all(FLERR, "fix dp3d/box: pid time constant must be > 0");
      iarg += 4;
    } else if (strcmp(kw, "fracture_axis") == 0 && iarg + 1 < narg) {
      const char *a = arg[iarg + 1];
      if (strlen(a) != 1 || a[0] < 'x' || a[0] > 'z')
        error->all(FLERR, "fix dp3d/box: fracture_axis must be x, y or z");
      fracture_axis = a[0] - 'x';
      iarg += 2;
    } else if (strcmp(kw, "gain") == 0) {
      gain = num(iarg + 1);
      iarg += 2;
    } else if (strcmp(kw, "stress_variables") == 0 && iarg + 3 < narg) {
      for (int k = 0; k < 3; k++) stress_variable_names[k] = arg[iarg + 1 + k];
      iarg += 4;
    } else if ((strcmp(kw, "kin_energy") == 0 || strcmp(kw, "proportional") == 0) &&
               iarg + 5 < narg) {
      ke_target = num(iarg + 1);
      ctrl_fact = num(iarg + 2);
      ke_every = (int) num(iarg + 3);
      ke_exponent = num(iarg + 4);
      ke_variable_name = arg[iarg + 5];
      // kin_energy= starts at its lowest multiplier, as dp3D 3.6's does (measured: the
      // release's crushing and Brazilian_test load at epsdot / ctrl_fact at their first step)
      if (strcmp(kw, "kin_energy") == 0 && ctrl_fact > 0.0) rate_factor = 1.0 / ctrl_fact;
      if (ke_target <= 0.0) error->all(FLERR, "fix dp3d/box: {} target must be > 0", kw);
      if (ke_every < 1) error->all(FLERR, "fix dp3d/box: {} interval must be >= 1", kw);
      if (ke_exponent <= 0.0) error->all(FLERR, "fix dp3d/box: {} exponent must be > 0", kw);
      iarg += 6;
    } else if (strcmp(kw, "strain_limit") == 0) {
      strain_limit = num(iarg + 1);
      ctrl_fact = num(iarg + 2);
      if (strain_limit <= 0.0) error->all(FLERR, "fix dp3d/box: strain_limit must be > 0");
      iarg += 3;
    } else if (strcmp(kw, "viscous") == 0) {
      viscous = 1;
      viscous_n = num(iarg + 1);
      viscous_gain = num(iarg + 2);
      viscous_limit = num(iarg + 3);
      if (viscous_n < 0.0 || viscous_gain <= 0.0 || viscous_limit <= 1.0)
        error->all(FLERR, "fix dp3d/box: viscous needs N >= 0, GAIN > 0 and LIMIT > 1");
      iarg += 4;
    } else if (strcmp(kw, "sinter") == 0 && iarg + 1 < narg) {
      sinter_id = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(kw, "stress_compute") == 0 && iarg + 1 < narg) {
      id_stress = utils::strdup(arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "fix dp3d/box: unknown keyword '{}'", kw);
    }
  }
  if (domain->triclinic) error->all(FLERR, "fix dp3d/box requires an orthogonal box");
  if (ke_every > 0 && strain_limit > 0.0)
    error->all(FLERR, "fix dp3d/box: give kin_energy or strain_limit, not both");
  if (ctrl_fact < 1.0) error->all(FLERR, "fix dp3d/box: ctrl_fact must be >= 1");
  for (int k = 0; k < 3; k++)
    if (mode[k] != FREE && !domain->periodicity[k])
      error->all(FLERR, "fix dp3d/box: axis {} is not periodic", "xyz"[k]);
  const bool source = id_stress != nullptr || !stress_variable_names[0].empty();
  if (id_stress != nullptr && !stress_variable_names[0].empty())
    error->all(FLERR, "fix dp3d/box: give stress_compute or stress_variables, not both");
  if (fracture_axis >= 0 && !source)
    error->all(FLERR, "fix dp3d/box: fracture_axis needs 'stress_compute ID'");
  for (int k = 0; k < 3; k++) {
    stress_ivar[k] = -1;
    // the sintering mode's solve meets its targets itself: it needs no stress read back
    if ((mode[k] == STRESS || mode[k] == PRESSURE) && !source && sinter_id.empty())
      error->all(FLERR, "fix dp3d/box: stress control needs 'stress_compute ID'");
  }

  nevery = 1;
  box_change = BOX_CHANGE_SIZE;
  no_change_box = 1;
  time_depend = 1;
  vector_flag = 1;
  // epsdot x y z, volumetric epsdot, true strain x y z, max |sigma| and |sigma| of the
  // fracture axis (fracture= criterion)
  // [10] the rate multiplier of the kin_energy control (1 without it)
  size_vector = dp3d::columns::box::COUNT;
  global_freq = 1;
  extvector = 0;
}

FixDp3dBox::~FixDp3dBox()
{
  delete[] id_stress;
}

int FixDp3dBox::setmask()
{
  // the box moves right after the positions (post_integrate), so that the forces, the
  // termination test and a final output all see the same box; the controller reads the
  // stress of the step at its end (end_of_step)
  return POST_INTEGRATE | END_OF_STEP;
}

void FixDp3dBox::init()
{
  if (id_stress) {
    stress = modify->get_compute_by_id(id_stress);
    if (!stress) error->all(FLERR, "fix dp3d/box: no compute '{}'", id_stress);
    if (!stress->vector_flag || stress->size_vector < 6)
      error->all(FLERR, "fix dp3d/box: compute '{}' is not a pressure tensor", id_stress);
  }
  for (int k = 0; k < 3 && !stress_variable_names[0].empty(); k++) {
    stress_ivar[k] = input->variable->find(stress_variable_names[k].c_str());
    if (stress_ivar[k] < 0 || !input->variable->equalstyle(stress_ivar[k]))
      error->all(FLERR, "fix dp3d/box: '{}' is not an equal-style variable",
                 stress_variable_names[k]);
  }
  if (!sinter_id.empty()) {
    solver = dynamic_cast<FixDp3dViscousSolve *>(modify->get_fix_by_id(sinter_id));
    if (!solver) error->all(FLERR, "fix dp3d/box: sinter {} is not a fix dp3d/viscous_solve",
                            sinter_id);
  }
  if (ke_every > 0) {
    ke_ivar = input->variable->find(ke_variable_name.c_str());
    if (ke_ivar < 0 || !input->variable->equalstyle(ke_ivar))
      error->all(FLERR, "fix dp3d/box: '{}' is not an equal-style variable", ke_variable_name);
  }
  if (!started) {
    for (int k = 0; k < 3; k++) length0[k] = domain->prd[k];
    started = 1;
  }
  for (int k = 0; k < 6; k++) domain->h_rate[k] = 0.0;
  for (int k = 0; k < 3; k++) domain->h_ratelo[k] = 0.0;
}

void FixDp3dBox::setup(int /*vflag*/)
{
  if (stress) stress->addstep(update->ntimestep + 1);
  if (stress_ivar[0] >= 0) modify->addstep_compute(update->ntimestep + 1);
  if (ke_every > 0) modify->addstep_compute_all((update->ntimestep / ke_every + 1) * ke_every);
  // The forces of the first step already see the affine slip of the imposed rates.
  const double dt = update->dt;
  for (int k = 0; k < 3; k++) {
    if (mode[k] == RATE) epsdot[k] = rate_factor * rate0[k];
    // the sintering mode: the rates its solve found at its setup (defined before this fix)
    if (solver && (mode[k] == STRESS || mode[k] == PRESSURE)) epsdot[k] = solver->box_rate(k);
    if (mode[k] == FREE || !affine[k]) continue;
    const double l = domain->prd[k];
    const double lnew = dp3d::next_length(l, length0[k], epsdot[k], dt, constant_velocity);
    domain->h_rate[k] = (lnew - l) / dt;
    domain->h_ratelo[k] = -0.5 * domain->h_rate[k];
  }
}

void FixDp3dBox::end_of_step()
{
  const double dt = update->dt;
  double sigma[3] = {0.0, 0.0, 0.0};
  double pressure = 0.0;
  if (read_stress(sigma, pressure)) {
    if (fracture_axis >= 0) {
      sigma_abs = std::fabs(sigma[fracture_axis]);
      sigma_abs_max = std::max(sigma_abs_max, sigma_abs);
    }
  }
  if (ke_every > 0 && update->ntimestep % ke_every == 0) update_rate_factor();
  if (strain_limit > 0.0 && rate_factor == 1.0)
    for (int k = 0; k < 3; k++)
      if (mode[k] != FREE && std::fabs(std::log(domain->prd[k] / length0[k])) > strain_limit)
        rate_factor = 1.0 / ctrl_fact;
  // strain rates of the next step, and the affine slip rate its contacts will see
  for (int k = 0; k < 3; k++) {
    const double r0 = rate_factor * rate0[k];
    if (mode[k] == RATE) epsdot[k] = r0;
    else if (solver && (mode[k] == STRESS || mode[k] == PRESSURE)) {
      epsdot[k] = solver->box_rate(k);
      if (r0 != 0.0) epsdot[k] = std::max(-std::fabs(r0), std::min(std::fabs(r0), epsdot[k]));
    } else if (mode[k] == STRESS || mode[k] == PRESSURE) {
      // pressure P = -mean stress, its target the mean stress -P0
      const double tgt = mode[k] == STRESS ? target[k] : -target[k];
      const double sig = mode[k] == STRESS ? sigma[k] : -pressure;
      epsdot[k] = viscous ? dp3d::viscous_strain_rate(tgt, sig, sref[k], epsdot[k], r0,
                                                      viscous_n, viscous_gain, viscous_limit)
          : pid ? dp3d::pid_strain_rate(tgt, sig, sref[k], r0, gain, ki, kd, tau, dt,
                                        pid_state[k])
                : dp3d::proportional_strain_rate(tgt, sig, sref[k], r0, gain);
    } else epsdot[k] = 0.0;
    if (mode[k] == FREE) continue;
    const double l = domain->prd[k];
    const double lnew = dp3d::next_length(l, length0[k], epsdot[k], dt, constant_velocity);
    domain->h_rate[k] = affine[k] ? (lnew - l) / dt : 0.0;
    domain->h_ratelo[k] = -0.5 * domain->h_rate[k];
  }
}

// The stresses of the step (dp3D's sign) and the pressure; false without a stress source.
// The computes they use are asked for again at the next step.
bool FixDp3dBox::read_stress(double *sigma, double &pressure)
{
  if (!stress && stress_ivar[0] < 0) return false;
  modify->clearstep_compute();
  if (stress) {
    stress->compute_vector();
    for (int k = 0; k < 3; k++) sigma[k] = -stress->vector[k];    // dp3D: tension positive
  } else {
    for (int k = 0; k < 3; k++) sigma[k] = input->variable->compute_equal(stress_ivar[k]);
  }
  pressure = -(sigma[0] + sigma[1] + sigma[2]) / 3.0;
  if (stress) stress->addstep(update->ntimestep + 1);    // called directly: not flagged
  else dp3d::addstep_invoked_computes(modify, update->ntimestep + 1);
  return true;
}

// The kin_energy control at its update steps: the normalised kinetic energy of this step
// (its computes were asked for at the previous update) sets the multiplier of the next ones.
void FixDp3dBox::update_rate_factor()
{
  modify->clearstep_compute();
  const double measured = input->variable->compute_equal(ke_ivar);
  rate_factor = dp3d::kinetic_rate_factor(rate_factor, ke_target, measured, ctrl_fact,
                                          ke_exponent);
  dp3d::addstep_invoked_computes(modify, update->ntimestep + ke_every);
}

void FixDp3dBox::post_integrate()
{
  const double dt = update->dt;
  double scale[3] = {1.0, 1.0, 1.0};
  for (int k = 0; k < 3; k++) {
    if (mode[k] == FREE) continue;
    const double l = domain->prd[k];
    const double lnew = dp3d::next_length(l, length0[k], epsdot[k], dt, constant_velocity);
    const double mid = 0.5 * (domain->boxlo[k] + domain->boxhi[k]);
    domain->boxlo[k] = mid - 0.5 * lnew;
    domain->boxhi[k] = mid + 0.5 * lnew;
    scale[k] = lnew / l;
  }

  // affine motion of the particles on the affine axes, about the box centre
  double **x = atom->x;
  int *mask = atom->mask;
  double mid[3];
  for (int k = 0; k < 3; k++) mid[k] = 0.5 * (domain->boxlo[k] + domain->boxhi[k]);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++)
      if (affine[k] && mode[k] != FREE) x[i][k] = mid[k] + (x[i][k] - mid[k]) * scale[k];
  }
  domain->set_global_box();
  domain->set_local_box();
}

double FixDp3dBox::compute_vector(int n)
{
  namespace col = dp3d::columns::box;
  if (n <= col::EPSZDOT) return epsdot[n];
  if (n == col::EPSVDOT) return epsdot[0] + epsdot[1] + epsdot[2];
  if (n == col::SIGMA_ABS_MAX) return sigma_abs_max;
  if (n == col::SIGMA_ABS) return sigma_abs;
  if (n == col::RATE_FACTOR) return rate_factor;
  return std::log(domain->prd[n - col::STRAIN_X] / length0[n - col::STRAIN_X]);    // STRAIN_*
}
