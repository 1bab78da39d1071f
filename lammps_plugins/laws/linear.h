// linear_elasticity (guide section 6): "elastic repulsion is linear for non-bonded
// contacts". The guide gives no stiffness; dp3d-lmp's definition (docs/contact_laws.md):
// the Hertzian tangent stiffness 2 E* a at the contact radius a = 0.1 R*, that is
// k_n = 0.2 E* R*, so that N = k_n delta.
#ifndef DP3D_LAW_LINEAR_H
#define DP3D_LAW_LINEAR_H

namespace dp3d {

constexpr double LINEAR_CONTACT_RADIUS_FRACTION = 0.1;

inline double linear_stiffness(double estar, double rstar)
{
  return 2.0 * estar * LINEAR_CONTACT_RADIUS_FRACTION * rstar;
}

inline double linear_force(double estar, double rstar, double delta)
{
  return linear_stiffness(estar, rstar) * delta;
}

}    // namespace dp3d

#endif
