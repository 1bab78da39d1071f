// large_dens: the high-density elasto-plastic contact of guide 2.7, eqs. (13)-(23), after
// Harthong et al. (2009), as dp3D 3.6 computes it (docs/references.md section 8, measured): the
// loading slope dN/d(delta) = min(k S, K) with k = 2 (eq. 14; k = 1 is the paper's
// dF = S dh), K = 2 E* f a the bond stiffness of eq. (20) at the geometric contact radius
// a = sqrt(2 R* delta) and dp3D's f(a/R, nu). The coefficients alpha1 ... alpha2 of eqs.
// (17)-(18) are inputs (their published values: translators/large_dens.py). Forces are
// repulsive positive here (the guide's eq. 14 is tension positive).
#ifndef DP3D_LAW_LARGE_DENS_H
#define DP3D_LAW_LARGE_DENS_H

#include <algorithm>
#include <cmath>
#include <limits>
#include "contact_state.h"
#include "law_words.h"

namespace dp3d {

// a large_dens contact keeps delta_1 (its largest overlap), its bond flag (1 bonded, 2
// broken) and N_1, the force reached at delta_1 (eqs. 14, 19)
inline void declare_large_dens_history(HistoryLayout &layout)
{
  layout.declare(LARGEST_OVERLAP);
  layout.declare(CONTACT_FLAG);
  layout.declare(BOND_FORCE);
}

struct HarthongCoefficients {
  double alpha1, beta1, gamma1, delta1, alpha2;
};

// pair_coeff ... large_dens sigma* M alpha1 beta1 gamma1 delta1 alpha2 d1 sigma_N k nu_factor:
// sigma* of eq. (16) and M (from which the coefficients were computed), the coefficients of
// eqs. (17)-(18), d1 of eq. (18), the bond strength sigma_N of eq. (21), the slope k S of
// eq. (14) (2 as printed and in dp3D, 1 as in Harthong et al.) and dp3D's f(nu) factor
struct LargeDensParams {
  double sigma_star = 0.0, hardening = 0.0;
  HarthongCoefficients hc = {0.0, 0.0, 0.0, 0.0, 0.0};
  double d1 = 1.0, sigma_n = 0.0, slope = 2.0, nu_factor = 1.0;
};

// pair_coeff words 'large_dens sigma* M alpha1 beta1 gamma1 delta1 alpha2 d1 sigma_N k
// nu_factor' (eqs. 14-23); alpha1 ... alpha2 (eqs. 17-18) may be of any sign; k is the
// slope k S of eq. (14), 2 as printed and in dp3D, 1 as in Harthong et al.
constexpr int LARGE_DENS_VALUES = 11;
inline LargeDensParams parse_large_dens(const double *v)
{
  LargeDensParams p;
  p.sigma_star = checked(v[0], "large_dens sigma*", true);
  p.hardening = checked(v[1], "large_dens hardening M");
  p.hc = {v[2], v[3], v[4], v[5], v[6]};
  p.d1 = checked(v[7], "large_dens d1", true);
  p.sigma_n = checked(v[8], "large_dens sigma_N");
  p.slope = checked(v[9], "large_dens k", true);
  p.nu_factor = checked(v[10], "large_dens nu_factor");
  return p;
}

// Eq. (17): S1 = alpha1 exp(beta1 delta/(2R*)) + gamma1 exp(-delta1 delta/(2R*)).
inline double harthong_s1(const HarthongCoefficients &c, double delta, double rstar)
{
  const double x = delta / (2.0 * rstar);
  return c.alpha1 * std::exp(c.beta1 * x) + c.gamma1 * std::exp(-c.delta1 * x);
}

// Eq. (18): S2 = alpha2 max(0, rho - rho0)^2 / (d1 - rho); infinite from rho = d1 on.
inline double harthong_s2(const HarthongCoefficients &c, double rho, double rho0, double d1)
{
  if (rho >= d1) return std::numeric_limits<double>::infinity();
  const double excess = std::max(0.0, rho - rho0);
  return c.alpha2 * excess * excess / (d1 - rho);
}

// The contact (and bond) radius of large_dens in dp3D 3.6: geometric, a = sqrt(2 R* delta)
// (measured; eq. (22) prints 2 c^2 R* delta).
inline double large_dens_radius(double rstar, double delta)
{
  return std::sqrt(2.0 * rstar * std::max(0.0, delta));
}

// dp3D 3.6's stiffness factor f(a/R, nu) of K = 2 E* f a (the f_N of eqs. 19-20): its
// values measured at nu = 0.34 on a chain of equal spheres (docs/references.md section 8),
// linear between them from f(0) = 1, the last slope beyond the last point; another nu
// scales f - 1 by nu_factor (1 at nu = 0.34; translators/large_dens.py).
inline double large_dens_f(double a_over_r, double nu_factor)
{
  static const double x[] = {0.0, 0.071, 0.142, 0.224, 0.316, 0.447, 0.547};
  static const double f[] = {1.0, 1.035, 1.075, 1.129, 1.200, 1.320, 1.470};
  const int n = 7;
  int k = 1;
  while (k < n - 1 && a_over_r > x[k]) k++;
  const double t = (a_over_r - x[k - 1]) / (x[k] - x[k - 1]);
  const double f34 = f[k - 1] + t * (f[k] - f[k - 1]);
  return 1.0 + nu_factor * (f34 - 1.0);
}

// Eq. (20): the elastic stiffness of the bond, E/(1 - nu^2) f a; for two materials
// E/(1 - nu^2) is 2 E*. R of a/R is 2 R* (the radius of equal spheres; for an object, twice
// the particle's radius).
inline double bond_stiffness(double estar, double rstar, double a, double nu_factor)
{
  return 2.0 * estar * large_dens_f(a / (2.0 * rstar), nu_factor) * a;
}

// Eqs. (14)-(15) capped by eq. (20): the loading slope min(k 2 sigma* R* (S1 + S2), K).
inline double large_dens_slope(const HarthongCoefficients &c, double sigma_star,
                               double rstar, double delta, double rho, double rho0,
                               double d1, double k, double bond_k)
{
  const double s = 2.0 * sigma_star * rstar * (harthong_s1(c, delta, rstar) +
                                               harthong_s2(c, rho, rho0, d1));
  return std::min(k * s, bond_k);
}

// Against an object (measured on a sphere pressed between two planes, dp3D 3.6): the
// particle meets its mirror image, as if the object were a second particle, so the
// stiffness S of eq. (15) is that of the pair with overlap 2 delta and R*/2 (R* of the
// sphere-object contact, R for a plane): S = sigma* R* (S1(2 delta / R*) + S2), half the
// particle pair's at delta/R*, its S1 at twice the argument. The slope is k S per delta.
inline double large_dens_object_slope(const HarthongCoefficients &c, double sigma_star,
                                      double rstar, double delta, double rho, double rho0,
                                      double d1, double k, double bond_k)
{
  return large_dens_slope(c, sigma_star, 0.5 * rstar, 2.0 * delta, rho, rho0, d1, k, bond_k);
}

// Eq. (21): the tensile strength of the bond, N_max = sigma_N pi a_b^2.
inline double bond_strength(double sigma_n, double a_b)
{
  return sigma_n * M_PI * a_b * a_b;
}

// Eq. (19): N = N_1 - K (delta_1 - delta) on the elastic branch below delta_1; a broken
// bond carries only compression, zero beyond delta_snap = N_1 / K (eq. 23).
inline double bond_unloading_force(double n1, double k, double delta_1, double delta,
                                   bool broken)
{
  const double n = n1 - k * (delta_1 - delta);
  return broken ? std::max(0.0, n) : n;
}

}    // namespace dp3d

#endif
