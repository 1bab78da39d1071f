// Small 3-vector helpers for the contact laws.
#ifndef DP3D_LAW_VEC3_H
#define DP3D_LAW_VEC3_H

#include <cmath>

namespace dp3d {

inline double dot3(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline double len3(const double *a)
{
  return std::sqrt(dot3(a, a));
}

inline void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

}    // namespace dp3d

#endif
