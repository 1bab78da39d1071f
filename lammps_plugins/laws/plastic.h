// Storakers plastic loading, guide eqs. (5)-(9), and Mesarovic-Johnson elastic unloading,
// eq. (10) (docs/references.md section 1-2).
#ifndef DP3D_LAW_PLASTIC_H
#define DP3D_LAW_PLASTIC_H

#include <cmath>

#include "contact_state.h"
#include "law_words.h"

namespace dp3d {

// pair_coeff ... plastic sigma* M: Storakers's strength sigma* and hardening M = 1/m of eq.
// (5), with c(M)^2 and the prefactor K of eq. (6) that follow from them (plastic_params)
struct PlasticParams {
  double sigma_star = 0.0, hardening = 0.0, c2 = 0.0, prefactor = 0.0;
};

// pair_coeff words 'plastic sigma* M' (eqs. 5-6); c^2 and K follow once the prefactor
// setting is known (plastic_params)
constexpr int PLASTIC_VALUES = 2;
inline PlasticParams parse_plastic(const double *v)
{
  PlasticParams p;
  p.sigma_star = checked(v[0], "plastic sigma*", true);
  p.hardening = checked(v[1], "plastic hardening M");
  return p;
}

// a plastic contact keeps delta_max (eq. 10) and its flag: 1 once plastic, 2 once an
// adhesive one has snapped off (eqs. 11-12)
inline void declare_plastic_history(HistoryLayout &layout)
{
  layout.declare(LARGEST_OVERLAP);
  layout.declare(CONTACT_FLAG);
}

// c(m)^2 = 1.43 exp(-0.97 M), M = 1/m (docs/references.md section 1; the printed "1.43 exp(m)" is OCR damage).
inline double storakers_c2(double M)
{
  return 1.43 * std::exp(-0.97 * M);
}

// Eq. (6) as printed: N = K R*^(1-M/2) delta^(1+M/2), with the prefactor
// K = 2^(1-M) 3^(1-M) pi sigma* c^(2+M); with prefactor_storakers Storakers's 2^(1-M/2) (docs/references.md section 1)
// replaces 2^(1-M). K depends on the material pair only: computed once per pair.
inline double storakers_prefactor(double sigma_star, double c2, double M,
                                  bool prefactor_storakers)
{
  const double two = prefactor_storakers ? std::pow(2.0, 1.0 - 0.5 * M) : std::pow(2.0, 1.0 - M);
  return two * std::pow(3.0, 1.0 - M) * M_PI * sigma_star * std::pow(c2, 1.0 + 0.5 * M);
}

// The parameters of a plastic pair: c^2 and K from sigma* and M
inline PlasticParams plastic_params(double sigma_star, double M, bool prefactor_storakers)
{
  PlasticParams p;
  p.sigma_star = sigma_star;
  p.hardening = M;
  p.c2 = storakers_c2(M);
  p.prefactor = storakers_prefactor(sigma_star, p.c2, M, prefactor_storakers);
  return p;
}

// N of eq. (6) from its prefactor K; M = 0 (perfect plasticity) is eq. (7), N = K R* delta.
inline double storakers_force(double prefactor, double M, double rstar, double delta)
{
  if (M == 0.0) return prefactor * rstar * delta;
  return prefactor * std::pow(rstar, 1.0 - 0.5 * M) * std::pow(delta, 1.0 + 0.5 * M);
}

// Eq. (8): plastic contact radius a^2 = 2 c^2 R* delta.
inline double plastic_contact_radius(double c2, double rstar, double delta)
{
  return std::sqrt(2.0 * c2 * rstar * delta);
}

// Eq. (10) without adhesion: elastic unloading from (delta_max, N_max, a0).
// p0 = N_max / (pi a0^2); x = a/a0 = sqrt(1 - [E* (delta_max - delta) / (2 p0 a0)]^2) (docs/references.md section 2);
// N = 2 p0 a0^2 (asin x - x sqrt(1 - x^2)). Returns N and sets a = x a0.
inline double mj_unloading_force(double estar, double nmax, double a0, double delta_max,
                                 double delta, double &a)
{
  const double p0 = nmax / (M_PI * a0 * a0);
  const double s = estar * (delta_max - delta) / (2.0 * p0 * a0);
  if (s >= 1.0) {
    a = 0.0;
    return 0.0;    // fully unloaded: the contact is open
  }
  const double x = std::sqrt(1.0 - s * s);
  a = x * a0;
  return 2.0 * p0 * a0 * a0 * (std::asin(x) - x * std::sqrt(1.0 - x * x));
}

// Eqs. (11)-(12): chi = (pi / (2 pi - 4)) w E* / (9 sigma*^2 a0) and the snap-off radius
// ratio (a/a0)_snap = (9 (pi - 2) / 4)^(1/3) chi^(1/3) of an adhesive plastic contact.
inline double snap_chi(double w, double estar, double sigma_star, double a0)
{
  return (M_PI / (2.0 * M_PI - 4.0)) * w * estar / (9.0 * sigma_star * sigma_star * a0);
}

inline double snap_radius_ratio(double chi)
{
  return std::cbrt(9.0 * (M_PI - 2.0) / 4.0 * chi);
}

}    // namespace dp3d

#endif
