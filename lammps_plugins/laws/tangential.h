// Tangential laws, guide eq. (4) and section 6 (friction model).
// All act on the force on particle i; vtr is the relative tangential velocity of the
// contact point of i with respect to j, n the unit normal from j to i.
#ifndef DP3D_LAW_TANGENTIAL_H
#define DP3D_LAW_TANGENTIAL_H

#include "vec3.h"
#include "contact_state.h"
#include "law_words.h"

namespace dp3d {

// Mindlin, shear and Coulomb keep the accumulated tangential slip delta_t of eq. (4)
inline void declare_slip_history(HistoryLayout &layout)
{
  layout.declare(TANGENTIAL_SLIP);
}

// pair_coeff ... mindlin G* mu | shear G* mu | coulomb mu: the effective shear modulus of
// Mindlin's stiffness 8 G* a and the friction coefficient of eq. (4)
struct FrictionParams {
  double gstar = 0.0, mu = 0.0;
};

// pair_coeff words 'mindlin G* mu' and 'shear G* mu' (eq. 4), 'coulomb mu'
constexpr int MINDLIN_VALUES = 2, COULOMB_VALUES = 1;
inline FrictionParams parse_mindlin(const double *v)
{
  return {checked(v[0], "G*"), checked(v[1], "friction coefficient")};
}
inline FrictionParams parse_coulomb(const double *v)
{
  return {0.0, checked(v[0], "friction coefficient")};
}

// Bring a stored tangential vector into the current tangent plane, keeping its length mag
// (= |h|). The frame is updated only when the out-of-plane part exceeds eps * scale.
inline void rotate_into_tangent_plane(double *h, const double *n, double scale, double mag)
{
  const double rsht = dot3(h, n);
  if (std::fabs(rsht) > 1.0e-10 * scale) {
    for (int k = 0; k < 3; k++) h[k] -= rsht * n[k];
    const double prj = len3(h);
    const double s = prj > 0.0 ? mag / prj : 0.0;
    for (int k = 0; k < 3; k++) h[k] *= s;
  }
}

// The accumulated tangential displacement delta_t of eq. (4) (h, metres), turned into the
// current tangent plane with its length kept and advanced by the slip vtr dt; returns
// |delta_t|.
inline double accumulate_slip(double *h, const double *n, const double *vtr, double dt)
{
  const double mag = len3(h);
  rotate_into_tangent_plane(h, n, mag + 1.0e-300, mag);
  for (int k = 0; k < 3; k++) h[k] += dt * vtr[k];
  return len3(h);
}

// dp3D 3.6 keeps |delta_t| at most the contact radius a (its _histc on the release's
// cylinder example at 0.55: |delta_t| / a reaches 1.000 on a tenth of the contacts, particle
// pairs and walls alike, and never more; docs/contact_laws.md). Returns |delta_t|.
inline double cap_slip_at_contact_radius(double *h, double mag, double a)
{
  if (mag <= a) return mag;
  const double s = a / mag;
  for (int k = 0; k < 3; k++) h[k] *= s;
  return a;
}

// Sliding (8 G* a |delta_t| > mu N_Hertz): delta_t is cut back to mu N_Hertz / (8 G* a)
// along itself, the elastic part of the slip (docs/contact_laws.md: Fig. 10's scene needs it).
inline void cut_back_slip(double *h, double kt_a, double fs_crit, double mag)
{
  const double cut = kt_a > 0.0 ? fs_crit / (kt_a * mag) : 0.0;
  for (int k = 0; k < 3; k++) h[k] *= cut;
}

// Hertz_Mindlin, eq. (4): T = -8 G* a delta_t with a the current contact radius (secant, as
// printed and as dp3D 3.6 does it while the contact sticks: docs/contact_laws.md, measured);
// sliding, |T| = mu N_Hertz along -delta_t. kt_a: 8 G* a, ft: tangential force on i (out).
// whole_slip: delta_t keeps the whole slip while sliding, as dp3D 3.6 keeps it (a sliding
// contact whose slip reverses goes on pushing mu N the old way until delta_t has come back
// to mu N / (8 G* a): measured, docs/contact_laws.md); else it is cut back. Either way
// |delta_t| <= a, the contact radius. Returns whether the contact slides (zave's %stick
// counts the others).
inline bool mindlin_force(double *h, const double *n, const double *vtr, double kt_a,
                          double a, double dt, double fs_crit, double *ft,
                          bool whole_slip = false)
{
  const double mag = cap_slip_at_contact_radius(h, accumulate_slip(h, n, vtr, dt), a);
  if (kt_a * mag <= fs_crit || mag == 0.0) {
    for (int k = 0; k < 3; k++) ft[k] = -kt_a * h[k];
    return false;
  }
  for (int k = 0; k < 3; k++) ft[k] = -fs_crit / mag * h[k];
  if (!whole_slip) cut_back_slip(h, kt_a, fs_crit, mag);
  return true;
}

// |T| of eq. (4) for a stored delta_t of length ut: the lesser of 8 G* a ut and mu N_Hertz.
inline double mindlin_magnitude(double kt_a, double ut, double fs_crit)
{
  return kt_a * ut < fs_crit ? kt_a * ut : fs_crit;
}

// Coulomb: always sliding, |T| = mu N_Hertz, opposite to the accumulated tangential
// relative displacement h (in/out, metres). Returns true: the contact slides.
inline bool coulomb_force(double *h, const double *n, const double *vtr, double dt,
                          double fs_crit, double *ft)
{
  const double mag = accumulate_slip(h, n, vtr, dt);
  const double s = mag > 0.0 ? -fs_crit / mag : 0.0;
  for (int k = 0; k < 3; k++) ft[k] = s * h[k];
  return true;
}

// shear (guide 6, "the force opposes the relative shear velocity"), as dp3D 3.6 does it
// (docs/contact_laws.md, measured): on an elastic (Hertzian) contact it is Hertz_Mindlin's
// law (mindlin_force). On a plastic one it sticks as Hertz_Mindlin does, T = -8 G* a
// delta_t, and once sliding |T| = mu N opposes the current slip velocity (delta_t's
// direction when that velocity is 0), delta_t cut back as Mindlin's or whole: on the sheared
// lattice whose shear is reversed while it slides, dp3D's shear turns T at once on plastic
// contacts and keeps pushing the old way on elastic ones, as its Hertz_Mindlin does on both
// (2026-12-24). h: delta_t (in/out, metres, at most a), kt_a: 8 G* a, ft: force on i
// (out). Returns whether the contact slides.
inline bool shear_friction_force(double *h, const double *n, const double *vtr, double kt_a,
                                 double a, double dt, double fs_crit, double *ft,
                                 bool whole_slip = false)
{
  const double mag = cap_slip_at_contact_radius(h, accumulate_slip(h, n, vtr, dt), a);
  if (kt_a * mag <= fs_crit || mag == 0.0) {    // sticks: Mindlin's T
    for (int k = 0; k < 3; k++) ft[k] = -kt_a * h[k];
    return false;
  }
  const double v = len3(vtr);
  const double *dir = v > 0.0 ? vtr : h;
  const double s = v > 0.0 ? -fs_crit / v : -fs_crit / mag;
  for (int k = 0; k < 3; k++) ft[k] = s * dir[k];
  if (!whole_slip) cut_back_slip(h, kt_a, fs_crit, mag);
  return true;
}

}    // namespace dp3d

#endif
