// Mass upscaling that follows the pressure (docs/numerics.md): above p_floor the density factor
// s keeps the inertial number I = epsdot d sqrt(s rho / p) of the imposed deformation at its
// target as the mean pressure p grows (dp3D 3.6 too scales its masses with p: its log's ups(1)
// is proportional to it): s = max(s_min, s_per_pascal max(p, p_floor)), changed by at most
// change_limit (or 1/change_limit) from one update to the next.
#ifndef DP3D_LAWS_MASS_SCALE_H
#define DP3D_LAWS_MASS_SCALE_H

#include <algorithm>
#include <cmath>

namespace dp3d {

inline constexpr double MASS_SCALE_ROUNDING = 1.0e-9;

inline double pressure_following_scale(double pressure, double s_per_pascal, double p_floor,
                                       double s_min, double s_previous, double change_limit)
{
  const double target = std::max(s_min, s_per_pascal * std::max(pressure, p_floor));
  // a change within rounding (the input's 11 digits of s_per_pascal p_floor against the
  // masses' scale) is none: it would only perturb the trajectory
  if (std::fabs(target - s_previous) <= MASS_SCALE_ROUNDING * s_previous) return s_previous;
  if (change_limit <= 0.0) return target;    // the first update: no previous scale to follow
  return std::clamp(target, s_previous / change_limit, s_previous * change_limit);
}

}    // namespace dp3d

#endif
