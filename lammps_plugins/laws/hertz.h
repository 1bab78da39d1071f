// Hertz normal contact law, guide eq. (1) and (3).
#ifndef DP3D_LAW_HERTZ_H
#define DP3D_LAW_HERTZ_H

#include <cmath>
#include "law_words.h"

namespace dp3d {

// pair_coeff ... hertz E*: the effective modulus of eq. (1) (Hertz, and linear_elasticity)
struct HertzParams {
  double estar = 0.0;
};

// pair_coeff words 'hertz E*' (eq. 1)
constexpr int HERTZ_VALUES = 1;
inline HertzParams parse_hertz(const double *v)
{
  return {checked(v[0], "hertz E*", true)};
}

// Contact radius of a Hertzian contact, eq. (3): a^2 = R* delta.
inline double hertz_contact_radius(double rstar, double delta)
{
  return std::sqrt(rstar * delta);
}

// Normal force, eq. (1): N = 4/3 E* R*^(1/2) delta^(3/2) = 4/3 E* a delta.
inline double hertz_force(double estar, double rstar, double delta)
{
  return (4.0 / 3.0) * estar * hertz_contact_radius(rstar, delta) * delta;
}

// Tangent normal stiffness dN/d(delta) = 2 E* a.
inline double hertz_stiffness(double estar, double rstar, double delta)
{
  return 2.0 * estar * hertz_contact_radius(rstar, delta);
}

}    // namespace dp3d

#endif
