// The viscoplastic mode, guide 2.19: the normal force of eqs. (58)-(59) and the shear force
// of eq. (60), as dp3D 3.6 computes them (measured on periodic chains of four spheres,
// docs/contact_laws.md "The viscoplastic mode"):
// - without large_dens, eq. (59) with M = 0 whatever Mstrain, so that
//   N_v = K (R* delta)^(1 - N/2) |d(delta)/dt|^N, opposing the motion in compression and in
//   tension alike, with K = 2^(1 - 3N/2) 3^(1 - N) (1 + 2N) pi c^(2 + N) sigma0 and
//   c^2 = 1.43 exp(-0.97 N), c taken at M + N = N; sigma0 mixes the two materials'
//   sigma1 with the exponent 1/N (Storakers's rule, eq. 59), the translator's job;
// - with large_dens, eqs. (58)-(59) as printed with M = Mstrain, and a sigma0 2^-M times
//   eq. (59)'s; c at M + N in eq. (60) too (no density term, no bond: sig_N changes nothing);
// - the contact radius of eq. (8), a^2 = 2 c^2 R* delta;
// - eq. (60) times 2/sqrt(3): T = mu (4 pi / 3) c^2 R* delta sigma (|v_t| / r)^N against
//   the slip velocity v_t, r the centre distance, sigma the sigma1 of material 1 whatever
//   the pair (dp3D 3.6 measured: a chain of materials 2 and 3 shears with sigy(1)).
#ifndef DP3D_LAW_VISCOPLASTIC_H
#define DP3D_LAW_VISCOPLASTIC_H

#include <cmath>
#include <string>

#include "law_words.h"
#include "plastic.h"
#include "vec3.h"

namespace dp3d {

// pair_coeff ... viscoplastic sigma0 N M: the pair's strength sigma0 (Pa s^N), the rate
// exponent N and the hardening exponent M of eq. (57), with c^2 (at M + N) and K of eq.
// (59) that follow from them. dp3D 3.6 takes M = 0 without large_dens and Mstrain with it,
// and then a sigma0 2^-M times eq. (59)'s: the translator's choices (docs/contact_laws.md)
struct ViscoplasticParams {
  double sigma0 = 0.0, rate_exponent = 0.0, hardening = 0.0, c2 = 0.0, prefactor = 0.0;
};

// the rate exponent N of eq. (57), in [0, 1)
inline double checked_rate_exponent(double value, const char *name)
{
  checked(value, name);
  if (value >= 1.0) throw LawWordsError(std::string(name) + " must be < 1");
  return value;
}

constexpr int VISCOPLASTIC_VALUES = 3;
inline ViscoplasticParams parse_viscoplastic(const double *v)
{
  ViscoplasticParams p;
  p.sigma0 = checked(v[0], "viscoplastic sigma0", true);
  p.rate_exponent = checked_rate_exponent(v[1], "viscoplastic rate exponent N");
  p.hardening = checked(v[2], "viscoplastic hardening M");
  const double N = p.rate_exponent, M = p.hardening;
  p.c2 = storakers_c2(M + N);    // c at M + N
  p.prefactor = std::pow(2.0, 1.0 - 0.5 * M - 1.5 * N) * std::pow(3.0, 1.0 - M - N) *
      (1.0 + 2.0 * N) * M_PI * std::pow(p.c2, 1.0 + 0.5 * (M + N)) * p.sigma0;
  return p;
}

// Eq. (58): N_v = K R*^(1 - M/2 - N/2) delta^(1 + M/2 - N/2) |d(delta)/dt|^N of a contact of
// overlap delta closing at closing_rate = d(delta)/dt (m/s; negative while it opens, where
// N_v pulls)
inline double viscoplastic_force(const ViscoplasticParams &p, double rstar, double delta,
                                 double closing_rate)
{
  if (closing_rate == 0.0) return 0.0;
  const double N = p.rate_exponent, M = p.hardening;
  const double geometric = M == 0.0
      ? std::pow(rstar * delta, 1.0 - 0.5 * N)
      : std::pow(rstar, 1.0 - 0.5 * (M + N)) * std::pow(delta, 1.0 + 0.5 * (M - N));
  const double magnitude = p.prefactor * geometric *
      (N == 0.0 ? 1.0 : std::pow(std::fabs(closing_rate), N));
  return closing_rate > 0.0 ? magnitude : -magnitude;
}

// The contact radius dp3D 3.6 reports for a viscoplastic contact (zave's a/(2 R*), measured
// at N = 0, 0.1, 0.3 and 0.5): eq. (8)'s a^2 = 2 c^2 R* delta, with the c^2 of eq. (59)
inline double viscoplastic_contact_radius(const ViscoplasticParams &p, double rstar,
                                          double delta)
{
  return std::sqrt(2.0 * p.c2 * rstar * delta);
}

// pair_coeff ... viscous_shear sigma N mu M: eq. (60)'s sigma (dp3D: material 1's sigma1),
// its exponent N, the viscous parameter mu of frict(i,j), and the M of its c (at M + N)
struct ViscousShearParams {
  double sigma = 0.0, rate_exponent = 0.0, mu = 0.0, c2 = 0.0;
};

constexpr int VISCOUS_SHEAR_VALUES = 4;
inline ViscousShearParams parse_viscous_shear(const double *v)
{
  ViscousShearParams p;
  p.sigma = checked(v[0], "viscous_shear sigma", true);
  p.rate_exponent = checked_rate_exponent(v[1], "viscous_shear rate exponent N");
  p.mu = checked(v[2], "viscous_shear mu");
  p.c2 = storakers_c2(checked(v[3], "viscous_shear hardening M") + p.rate_exponent);
  return p;
}

// Eq. (60) as dp3D 3.6 computes it: the force ft on i against its slip velocity vtr (m/s)
// at a contact of overlap delta and centre distance r
inline void viscous_shear_force(const ViscousShearParams &p, double rstar, double delta,
                                double r, const double *vtr, double *ft)
{
  const double speed = len3(vtr);
  if (speed == 0.0 || p.mu == 0.0) {
    ft[0] = ft[1] = ft[2] = 0.0;
    return;
  }
  const double N = p.rate_exponent;
  const double magnitude = p.mu * (4.0 * M_PI / 3.0) * p.c2 * rstar * delta * p.sigma *
      (N == 0.0 ? 1.0 : std::pow(speed / r, N));
  for (int k = 0; k < 3; k++) ft[k] = -magnitude * vtr[k] / speed;
}

}    // namespace dp3d

#endif
