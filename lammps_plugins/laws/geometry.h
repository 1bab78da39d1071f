// Contact geometry shared by the outputs.
#ifndef DP3D_LAW_GEOMETRY_H
#define DP3D_LAW_GEOMETRY_H

#include <cmath>

namespace dp3d {

// Volume of the lens where two spheres of radii r1, r2 at centre distance d overlap
// (d < r1 + r2): pi (r1 + r2 - d)^2 (d^2 + 2 d (r1 + r2) - 3 (r1 - r2)^2) / (12 d).
inline double lens_volume(double r1, double r2, double d)
{
  const double h = r1 + r2 - d;
  const double dr = r1 - r2;
  return M_PI * h * h * (d * d + 2.0 * d * (r1 + r2) - 3.0 * dr * dr) / (12.0 * d);
}

}    // namespace dp3d

#endif
