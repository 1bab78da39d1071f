// dp3D 3.6's quasi-static velocity reset, measured (docs/numerics.md, "Damping"): each
// particle's velocity is set to zero on the step where the net force on it, its contacts'
// viscous damping included, stops pushing it along its velocity. Per particle, not per
// cluster: of a chain of three touching spheres dp3D stops the middle one alone.
#ifndef DP3D_LAWS_VELOCITY_RESET_H
#define DP3D_LAWS_VELOCITY_RESET_H

#include "vec3.h"

namespace dp3d {

// F . v <= 0: the particle's kinetic energy has stopped growing (a free particle, F = 0,
// stops too, as dp3D stops one after its first step)
inline bool velocity_resets(const double *force, const double *velocity)
{
  return dot3(force, velocity) <= 0.0;
}

}    // namespace dp3d

#endif
