// Tangential laws, guide eq. (4) and section 6 (friction model).
// All act on the force on particle i; vtr is the relative tangential velocity of the
// contact point of i with respect to j, n the unit normal from j to i.
#ifndef DP3D_LAW_TANGENTIAL_H
#define DP3D_LAW_TANGENTIAL_H

#include "vec3.h"

namespace dp3d {

// Bring a stored tangential vector into the current tangent plane, keeping its length.
// The frame is updated only when the out-of-plane part exceeds eps * scale.
inline void rotate_into_tangent_plane(double *h, const double *n, double scale)
{
  const double rsht = dot3(h, n);
  if (std::fabs(rsht) > 1.0e-10 * scale) {
    const double mag = len3(h);
    for (int k = 0; k < 3; k++) h[k] -= rsht * n[k];
    const double prj = len3(h);
    const double s = prj > 0.0 ? mag / prj : 0.0;
    for (int k = 0; k < 3; k++) h[k] *= s;
  }
}

// Hertz_Mindlin, eq. (4), in incremental form: the stored tangential force grows by
// -8 G* a v_t dt; |T| is limited to mu N_Hertz (Coulomb slip). h: stored force (in/out),
// ft: tangential force on i (out).
inline void mindlin_force(double *h, const double *n, const double *vtr, double kt_a,
                          double dt, double fs_crit, double *ft)
{
  rotate_into_tangent_plane(h, n, fs_crit);
  for (int k = 0; k < 3; k++) h[k] -= kt_a * dt * vtr[k];
  const double mag = len3(h);
  if (mag > fs_crit) {
    const double s = fs_crit / mag;
    for (int k = 0; k < 3; k++) h[k] *= s;
  }
  for (int k = 0; k < 3; k++) ft[k] = h[k];
}

// Coulomb: always sliding, |T| = mu N_Hertz, opposite to the accumulated tangential
// relative displacement h (in/out, metres).
inline void coulomb_force(double *h, const double *n, const double *vtr, double dt,
                          double fs_crit, double *ft)
{
  rotate_into_tangent_plane(h, n, len3(h) + 1.0e-300);
  for (int k = 0; k < 3; k++) h[k] += dt * vtr[k];
  const double mag = len3(h);
  const double s = mag > 0.0 ? -fs_crit / mag : 0.0;
  for (int k = 0; k < 3; k++) ft[k] = s * h[k];
}

// shear: |T| = mu N_Hertz, opposite to the current relative shear velocity.
inline void shear_friction_force(const double *vtr, double fs_crit, double *ft)
{
  const double mag = len3(vtr);
  const double s = mag > 0.0 ? -fs_crit / mag : 0.0;
  for (int k = 0; k < 3; k++) ft[k] = s * vtr[k];
}

}    // namespace dp3d

#endif
