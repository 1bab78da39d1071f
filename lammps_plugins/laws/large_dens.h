// large_dens: the high-density elasto-plastic contact of guide 2.7, eqs. (13)-(23), after
// Harthong et al. (2009). The coefficients alpha1(m), beta1(m), gamma1(m), delta1 and
// alpha2(m) of eqs. (17)-(18) are inputs: neither the guide nor the notes give them
// (notes 3). Forces are repulsive positive here (the guide's eq. 14 is tension positive).
#ifndef DP3D_LAW_LARGE_DENS_H
#define DP3D_LAW_LARGE_DENS_H

#include <algorithm>
#include <cmath>
#include <limits>

namespace dp3d {

struct HarthongCoefficients {
  double alpha1, beta1, gamma1, delta1, alpha2;
};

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

// Eq. (22): bond radius a_b = sqrt(2 c^2 R* delta_1).
inline double bond_radius(double c2, double rstar, double delta_1)
{
  return std::sqrt(2.0 * c2 * rstar * std::max(0.0, delta_1));
}

// Eqs. (19)-(20): the elastic stiffness of the bond, E/(1 - nu^2) f_N a_b; for two
// materials E/(1 - nu^2) is 2 E*, and f_N = 1, its small-bond limit (notes 4: no closed
// form of f_N was found).
inline double bond_stiffness(double estar, double a_b)
{
  return 2.0 * estar * a_b;
}

// Eq. (15) capped by eq. (20): S = min(2 sigma* R* (S1 + S2), bond stiffness at delta).
inline double harthong_stiffness(const HarthongCoefficients &c, double sigma_star,
                                 double rstar, double delta, double rho, double rho0,
                                 double d1, double unloading_stiffness)
{
  const double s = 2.0 * sigma_star * rstar * (harthong_s1(c, delta, rstar) +
                                               harthong_s2(c, rho, rho0, d1));
  return std::min(s, unloading_stiffness);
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
