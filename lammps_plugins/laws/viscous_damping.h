// dp3D 3.6's viscous contact damping, measured (docs/numerics.md, "Damping"): with
// D = damping x safe_dt, m_min the lightest particle's mass and dt the current step,
//   tangential: T += -c_t v_t,  c_t = 2 sqrt(2) D m_min / dt   (in the stress, outside the
//               Coulomb limit: a lattice of eight spheres sheared at mu = 0.1 and 10),
//   normal:     N += -c_n v_n,  c_n = 2 c_t                     (left out of the stress:
//               chains of three spheres, one of them smaller, and a pair)
// v_t, v_n: the slip velocity of the contact point of i relative to the other body and its
// normal part (v_n < 0 approaching).
#ifndef DP3D_LAWS_VISCOUS_DAMPING_H
#define DP3D_LAWS_VISCOUS_DAMPING_H

#include <cmath>

namespace dp3d {

struct ViscousDamping {
  double normal = 0.0;        // c_n (kg/s)
  double tangential = 0.0;    // c_t (kg/s)
};

inline ViscousDamping viscous_damping(double damping_safe_dt, double lightest_mass, double dt)
{
  ViscousDamping c;
  if (damping_safe_dt <= 0.0 || dt <= 0.0) return c;
  c.tangential = 2.0 * std::sqrt(2.0) * damping_safe_dt * lightest_mass / dt;
  c.normal = 2.0 * c.tangential;
  return c;
}

}    // namespace dp3d

#endif
