// One contact geometry for particle pairs and particle-object contacts (guide 2.2): what
// the normal and tangential laws of eqs. (1)-(4) are evaluated on.
#ifndef DP3D_LAW_CONTACT_H
#define DP3D_LAW_CONTACT_H

#include "vec3.h"

#include <cmath>

namespace dp3d {

struct Contact {
  double n[3];     // unit normal, from the other body (particle j or the object) to i
  double delta;    // overlap
  double rstar;    // effective radius R* (R_i against a plane)
  double arm_i;    // lever arm from i's centre to the contact plane, R_i - delta/2
  double arm_j;    // the same from j's centre (0 against an object)
  double r;        // centre distance (pairs; 0 against an object)
  double rinv;     // 1 / r (pairs; 0 against an object)
};

// Two spheres of radii radi, radj whose centres are del = x_i - x_j apart (rsq = |del|^2,
// 0 < rsq < (radi + radj)^2): R* = R_i R_j / (R_i + R_j), delta = R_i + R_j - r.
inline Contact pair_contact(const double *del, double rsq, double radi, double radj)
{
  Contact c;
  const double radsum = radi + radj;
  c.r = std::sqrt(rsq);
  c.rinv = 1.0 / c.r;
  for (int k = 0; k < 3; k++) c.n[k] = del[k] * c.rinv;
  c.delta = radsum - c.r;
  c.rstar = radi * radj / radsum;
  c.arm_i = radi - 0.5 * c.delta;
  c.arm_j = radj - 0.5 * c.delta;
  return c;
}

// A sphere of radius radi against an object (guide 4.3), whose geometry the object knows:
// n from the object to the centre, the overlap delta and the contact's R*.
inline Contact object_contact(const double *n, double delta, double rstar, double radi)
{
  Contact c;
  for (int k = 0; k < 3; k++) c.n[k] = n[k];
  c.delta = delta;
  c.rstar = rstar;
  c.arm_i = radi - 0.5 * delta;
  c.arm_j = 0.0;
  c.r = c.rinv = 0.0;
  return c;
}

// The slip velocity of eq. (4)'s contact point of i relative to the other body: the
// tangential part of the relative velocity vr (affine term included by the caller), less
// w x n with w = R_i omega_i + R_j omega_j when the contact sees rotations (rolling).
inline void slip_velocity(const Contact &c, const double *vr, const double *wr, bool rolling,
                          double *vtr)
{
  double wxn[3] = {0.0, 0.0, 0.0};
  if (rolling) cross3(wr, c.n, wxn);
  const double vn = dot3(vr, c.n);
  for (int k = 0; k < 3; k++) vtr[k] = vr[k] - vn * c.n[k] - wxn[k];
}

}    // namespace dp3d

#endif
