// The sintering mode, guide 2.16-2.17: the normal force of eqs. (43)-(44), the tangential
// force of eq. (50) and the neck that grows, as dp3D 3.6 computes them (measured on periodic
// chains of four spheres, docs/contact_laws.md "The sintering mode"):
// - N_s = pi a^4 / (8 Delta_b) d(delta)/dt - F_s, repulsive > 0, no elastic part;
// - F_s of eq. (43) (Parhami-McMeeking) or (44) (Bouvard-Pan) with R = 2 R* (R for equal
//   spheres, and what the chains of radii 0.01 and 0.006 mm give for both);
// - the neck a: a^2 = 2 c^2 R* delta when the contact is first seen (eq. 8's plastic radius,
//   c^2 = 1.43 exp(-0.97 M): 1.4300 and 0.8805 at Mstrain 0 and 0.5), then
//   d(a^2) = 4 R* d(delta) (Coble's rule, 2 R d(delta) for equal spheres), so that a^2 =
//   4 R* delta + (2 c^2 - 4) R* delta_first;
// - Delta_b of eqs. (46)-(47): Omega delta_b D_0b exp(-Q_b / (R T)) / (k T), dp3D's
//   constants R = 8.314 J/(mol K) and T = T(degC) + 273 (the translator's job: A = Omega
//   delta_b D_0b / k and Q_b / R here);
// - F_s is 0 once a >= a_eq = 2 R* sin(psi / 2) (eq. 49 with R = 2 R*; not measured);
// - eq. (50): T_s = -mu pi a^2 (2 R*)^2 / (8 Delta_b) v_t (R = 2 R* as above; not measured).
#ifndef DP3D_LAW_SINTERING_H
#define DP3D_LAW_SINTERING_H

#include <cmath>
#include <string>

#include "contact_state.h"
#include "law_words.h"

namespace dp3d {

enum SinterModel { PARHAMI_MCMEEKING = 1, BOUVARD_PAN = 2 };

// pair_coeff ... sinter MODEL gamma_s psi alpha A Q_R c2 mu: the model (1: eq. 43, 2: eq.
// 44), the surface energy gamma_s (J/m^2), the dihedral angle psi (degrees), alpha of eq.
// (44), A = Omega delta_b D_0b / k (m^5 K / (J s)), Q_R = Q_b / R (K), the c^2 of the first
// neck, and the viscous parameter mu of eq. (50)
struct SinterParams {
  int model = PARHAMI_MCMEEKING;
  double gamma = 0.0, alpha = 0.0, mobility = 0.0, activation = 0.0, c2 = 0.0, mu = 0.0;
  double cos_half_psi = 0.0, sin_half_psi = 0.0;
};

constexpr int SINTER_VALUES = 8;
inline SinterParams parse_sinter(const double *v)
{
  SinterParams p;
  const int model = (int) v[0];
  if ((model != PARHAMI_MCMEEKING && model != BOUVARD_PAN) || v[0] != model)
    throw LawWordsError("sinter MODEL must be 1 (Parhami_Mc_Meeking, eq. 43) or 2 "
                        "(Bouvard_Pan, eq. 44)");
  p.model = model;
  p.gamma = checked(v[1], "sinter gamma_s");
  const double psi = checked(v[2], "sinter dihedral angle psi", true);
  if (psi > 180.0) throw LawWordsError("sinter dihedral angle psi must be <= 180 degrees");
  p.cos_half_psi = std::cos(0.5 * psi * M_PI / 180.0);
  p.sin_half_psi = std::sin(0.5 * psi * M_PI / 180.0);
  p.alpha = checked(v[3], "sinter alpha");
  p.mobility = checked(v[4], "sinter A (Omega delta_b D_0b / k)", true);
  p.activation = checked(v[5], "sinter Q_b / R");
  p.c2 = checked(v[6], "sinter c^2 of the first neck", true);
  p.mu = checked(v[7], "sinter mu");
  return p;
}

// One neck of a step, as the quasi-static solve (fix dp3d/viscous_solve) sees it: the
// particles i and j (local or ghost indices), the unit normal n from j to i, the branch
// vector l = x_i - x_j, the viscous coefficients c_n and c_t, and the driving force F_s.
// The force on i is f = -c_n (w.n) n - c_t (w - (w.n) n) - F_s n, w the velocity of i
// relative to j at the contact (the box's affine field included).
struct SinterContact {
  int i, j;
  double n[3], l[3];
  double cn, ct, fs;
};

// a neck keeps its offset (below) once first seen (the flag 1)
inline void declare_sinter_history(HistoryLayout &layout)
{
  layout.declare(CONTACT_FLAG);
  layout.declare(SINTER_NECK);
}

// Delta_b of eqs. (46)-(47) at the temperature T (K), m^5 / (J s)
inline double grain_boundary_mobility(const SinterParams &p, double temperature)
{
  return p.mobility * std::exp(-p.activation / temperature) / temperature;
}

// The neck's offset kept in the contact's history, a^2 - 4 R* delta, from the overlap when
// the contact is first seen
inline double sinter_neck_offset(const SinterParams &p, double rstar, double delta_first)
{
  return (2.0 * p.c2 - 4.0) * rstar * delta_first;
}

// The neck radius a (m) at the overlap delta
inline double sinter_neck_radius(double rstar, double delta, double offset)
{
  const double a2 = 4.0 * rstar * delta + offset;
  return a2 > 0.0 ? std::sqrt(a2) : 0.0;
}

// The driving force F_s (N) of eq. (43) or (44), 0 once a reaches a_eq (eq. 49)
inline double sintering_force(const SinterParams &p, double rstar, double a)
{
  const double r = 2.0 * rstar;
  if (a >= r * p.sin_half_psi) return 0.0;
  if (p.model == BOUVARD_PAN) return 0.25 * p.alpha * M_PI * r * p.gamma;
  return M_PI * p.gamma * (4.0 * r * (1.0 - p.cos_half_psi) + a * p.sin_half_psi);
}

// The normal viscous coefficient pi a^4 / (8 Delta_b) of eqs. (43)-(44), N s / m
inline double sinter_normal_viscosity(double a, double mobility)
{
  const double a2 = a * a;
  return M_PI * a2 * a2 / (8.0 * mobility);
}

// The tangential coefficient of eq. (50), mu pi a^2 (2 R*)^2 / (8 Delta_b), N s / m
inline double sinter_tangential_viscosity(const SinterParams &p, double rstar, double a,
                                          double mobility)
{
  const double r = 2.0 * rstar;
  return p.mu * M_PI * a * a * r * r / (8.0 * mobility);
}

}    // namespace dp3d

#endif
