// Strain rate of a box axis under dp3D's loading conditions (guide 2.2, section 6).
#ifndef DP3D_LAW_BOX_CONTROL_H
#define DP3D_LAW_BOX_CONTROL_H

#include <algorithm>
#include <cmath>

namespace dp3d {

// Proportional stress control: the imposed strain rate epsdot0 of the axis sets the
// scale, the stress error (tension positive) relative to sref sets the fraction:
//   epsdot = |epsdot0| * clamp(gain * (target - sigma) / sref, -1, 1).
// A too compressive stress (sigma < target) gives an extension, and the reverse.
inline double proportional_strain_rate(double target, double sigma, double sref,
                                       double epsdot0, double gain)
{
  const double e = gain * (target - sigma) / sref;
  return std::fabs(epsdot0) * std::max(-1.0, std::min(1.0, e));
}

// The stress control of a viscous packing (the viscoplasticity mode, eq. 58), whose stress
// follows the strain rate at once, sigma ~ K |epsdot|^N: the rate is rescaled towards the
// one that gives the target,
//   epsdot <- epsdot (target / sigma)^(gain / N),  the factor within [1/limit, limit],
// and kept within |epsdot0|; where sigma or epsdot does not have the target's sign (no stress
// yet, or the wrong way) the proportional law takes over. N below 0.1 is taken as 0.1 (a
// rate-independent packing's stress does not follow the rate). docs/numerics.md.
inline double viscous_strain_rate(double target, double sigma, double sref, double epsdot,
                                  double epsdot0, double n, double gain, double limit)
{
  const double bound = std::fabs(epsdot0);
  if (!(sigma * target > 0.0) || !(epsdot * target > 0.0))
    return proportional_strain_rate(target, sigma, sref, epsdot0, 1.0);
  const double f = std::pow(target / sigma, gain / std::max(n, 0.1));
  const double next = epsdot * std::max(1.0 / limit, std::min(limit, f));
  return std::max(-bound, std::min(bound, next));
}

// PID_controller (guide 2.2; its law is not in the guide, dp3d-lmp's choice in
// docs/contact_laws.md): on the normalised error e = (target - sigma) / sref,
//   epsdot = |epsdot0| clamp(kp e + ki I / tau + kd tau de/dt, -1, 1),  I = integral of e dt,
// with the integral held where it alone would saturate the rate (anti-windup).
struct PidState {
  double integral = 0.0;
  double previous = 0.0;
  bool started = false;
};

inline double pid_strain_rate(double target, double sigma, double sref, double epsdot0,
                              double kp, double ki, double kd, double tau, double dt,
                              PidState &st)
{
  const double e = (target - sigma) / sref;
  const double dedt = st.started ? (e - st.previous) / dt : 0.0;
  st.previous = e;
  st.started = true;
  st.integral += e * dt;
  if (ki > 0.0) {
    const double cap = tau / ki;
    st.integral = std::max(-cap, std::min(cap, st.integral));
  }
  const double u = kp * e + ki * st.integral / tau + kd * tau * dedt;
  return std::fabs(epsdot0) * std::max(-1.0, std::min(1.0, u));
}

// Quasi-static control on the normalised kinetic energy (guide 2.9, section 6,
// 'kin_energy='): the rate multiplier of the loading, updated every few steps as
//   factor <- factor * (target / measured)^exponent,  clamped to [1/ctrl_fact, ctrl_fact].
// The guide prints exponent 1; docs/numerics.md says why dp3d-lmp uses 1/2 (the kinetic
// energy of a quasi-static flow grows as the square of its strain rate). A measure <= 0
// (no contact yet: max(NR) = 0, eq. 24 is undefined) leaves the factor as it is.
inline double kinetic_rate_factor(double factor, double target, double measured,
                                  double ctrl_fact, double exponent)
{
  if (!(measured > 0.0)) return factor;
  const double f = factor * std::pow(target / measured, exponent);
  return std::max(1.0 / ctrl_fact, std::min(ctrl_fact, f));
}

// New box length after dt at strain rate epsdot: true strain rate (dp3D's default,
// v = l epsdot) or constant velocity v = l0 epsdot (constant_velocity).
inline double next_length(double length, double length0, double epsdot, double dt,
                          bool constant_velocity)
{
  if (constant_velocity) return length + length0 * epsdot * dt;
  return length * std::exp(epsdot * dt);
}

}    // namespace dp3d

#endif
