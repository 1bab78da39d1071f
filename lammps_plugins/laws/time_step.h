// dp3D 3.6's standard time step, measured from its log (docs/numerics.md): the period of the
// mean contact's elastic oscillation, dt = 4 pi safe_dt sqrt(m / (2 E* a)), with m the mean
// particle mass (upscaled) and a the mean contact radius of the particle contacts; over the
// release's cylinder run dp3D's dt / (safe_dt sqrt(m / (2 E* a))) reads 12.2-12.9.
#ifndef DP3D_LAWS_TIME_STEP_H
#define DP3D_LAWS_TIME_STEP_H

#include <algorithm>
#include <cmath>

namespace dp3d {

// With dp3D's own masses (--mass-scaling dp3d) its step is 1.94 safe_dt sqrt(m / (2 E* a))
// instead (its closedie_compact log from 0.65 on, docs/numerics.md): `period` is that factor.
constexpr double DP3D_LMP_STEP_PERIOD = 4.0 * M_PI;

// The contact-based step, period safe_dt sqrt(m / (2 E* a)), bounded by dt_max (taken as
// well when there is no contact) and by growth_limit times the previous step.
inline double contact_time_step(double safe_dt, double mean_mass, double estar,
                                double mean_contact_radius, double dt_max, double dt_previous,
                                double growth_limit, double period = DP3D_LMP_STEP_PERIOD)
{
  double dt = dt_max;
  if (mean_contact_radius > 0.0) {
    const double stiffness = 2.0 * estar * mean_contact_radius;    // dN/d delta of Hertz
    dt = std::min(dt, period * safe_dt * std::sqrt(mean_mass / stiffness));
  }
  return std::min(dt, growth_limit * dt_previous);
}

}    // namespace dp3d

#endif
