// Bonds of the 'stiffness' bond model (guide 2.12-2.14, eqs. 35-37 and 42), as dp3D 3.6
// computes them (measured on periodic chains of four spheres, docs/contact_laws.md "Bonds:
// the stiffness model"):
// - a bonded contact: N = 2 K_N R* u_n, T = 2 K_T R* u_t (eq. 35), both signs, no Coulomb
//   limit, u_n = delta - delta_0, delta_0 the overlap when the bond was made (the
//   coordinate file's: the _histc's hinit); K of a pair of materials 2 K1 K2 / (K1 + K2);
// - resisting moments M_N = -4 K_T R*^3 theta_N, M_T = -2 K_N R*^3 theta_T (eqs. 36-37,
//   as printed: not measured);
// - it breaks when sigma_N = N_tension / (pi (2 R*)^2) reaches sig_N, or sigma_T =
//   |T| / (pi (2 R*)^2) reaches sig_T (the bond radius is 2 R*, measured); with Rankine,
//   when (sigma_N + sqrt(sigma_N^2 + 4 sigma_T^2)) / 2 reaches sig_N (eq. 42, sigma_N
//   positive in tension);
// - a broken bond pushes only, N = 2 K_N R* u_n for u_n > 0, its tangential spring starts
//   again from zero, up to mu N (measured: both);
// - a contact that was never bonded is the same spring from delta_0 = 0:
//   N = 2 K_N R* delta, T = 2 K_T R* u_t up to mu N (measured; the friction limit not);
//   against an object the same, R* = R against a plane, the object's K mixed in;
// - every contact's radius is 2 R* (dp3D 3.6's zave: a/(2 R*) = 1, bonds, unbonded
//   contacts and walls alike).
#ifndef DP3D_LAW_BOND_STIFFNESS_H
#define DP3D_LAW_BOND_STIFFNESS_H

#include <cmath>
#include <string>

#include "contact_state.h"
#include "law_words.h"
#include "tangential.h"
#include "vec3.h"

namespace dp3d {

// pair_coeff ... stiffness K_N K_T sig_N sig_T mu rankine: the pair's K_N and K_T (Pa,
// already mixed by the translator, 2 K1 K2 / (K1 + K2): translators/bonds.py), its
// strengths sig_N and sig_T (Pa), the friction coefficient of its broken and unbonded
// contacts, and the criterion (1: Rankine's eq. 42, 0: eq. 30)
struct StiffnessBondParams {
  double kn = 0.0, kt = 0.0, sig_n = 0.0, sig_t = 0.0, mu = 0.0;
  int rankine = 0;
  double expansion = 0.0;    // pair_coeff ... expansion BETA: (beta_i + beta_j) / 2, 1/K
};

constexpr int STIFFNESS_BOND_VALUES = 6;
inline StiffnessBondParams parse_stiffness_bond(const double *v)
{
  StiffnessBondParams p;
  p.kn = checked(v[0], "stiffness K_N", true);
  p.kt = checked(v[1], "stiffness K_T", true);
  p.sig_n = checked(v[2], "stiffness sig_N");
  p.sig_t = checked(v[3], "stiffness sig_T");
  p.mu = checked(v[4], "stiffness friction coefficient");
  if (v[5] != 0.0 && v[5] != 1.0) throw LawWordsError("stiffness rankine must be 0 or 1");
  p.rankine = (int) v[5];
  return p;
}

// the bond's values: its overlap when it was made, and the relative rotations it resists
inline void declare_bond_history(HistoryLayout &layout)
{
  layout.declare(TANGENTIAL_SLIP);
  layout.declare(CONTACT_FLAG);
  layout.declare(BOND_REFERENCE);
  layout.declare(BOND_TWIST);
  layout.declare(BOND_BENDING);
}

// eq. (35): the normal force, repulsive > 0, of relative indentation u_n = delta - delta_0
inline double bond_normal_force(const StiffnessBondParams &p, double rstar, double u_n)
{
  return 2.0 * p.kn * rstar * u_n;
}

// eq. (35): the tangential stiffness 2 K_T R* (T = -2 K_T R* u_t on i)
inline double bond_tangential_stiffness(const StiffnessBondParams &p, double rstar)
{
  return 2.0 * p.kt * rstar;
}

// eqs. (36)-(37): the stiffnesses of the twisting moment M_N = -4 K_T R*^3 theta_N and of
// the bending moment M_T = -2 K_N R*^3 theta_T
inline double bond_twist_stiffness(const StiffnessBondParams &p, double rstar)
{
  return 4.0 * p.kt * rstar * rstar * rstar;
}
inline double bond_bending_stiffness(const StiffnessBondParams &p, double rstar)
{
  return 2.0 * p.kn * rstar * rstar * rstar;
}

enum BondFracture { BOND_HOLDS = 0, BOND_BREAKS_IN_TENSION = 1, BOND_BREAKS_IN_SHEAR = 2 };

// Eq. (30) on the stresses of eq. (29) without the moment terms (dp3D 3.6 without 'beam'),
// or Rankine's eq. (42), over the bond's section pi (2 R*)^2; n_tension: the normal force,
// positive in tension; t: |T|
inline int bond_fracture(const StiffnessBondParams &p, double rstar, double n_tension,
                         double t)
{
  const double section = M_PI * 4.0 * rstar * rstar;
  const double sigma_n = n_tension / section, sigma_t = t / section;
  if (p.rankine) {    // a break at sig_N, which dp3D 3.6 counts in tension (its fract_bonds)
    const double rankine = 0.5 * (sigma_n + std::sqrt(sigma_n * sigma_n + 4.0 * sigma_t * sigma_t));
    return rankine < p.sig_n ? BOND_HOLDS : BOND_BREAKS_IN_TENSION;
  }
  if (sigma_n >= p.sig_n) return BOND_BREAKS_IN_TENSION;
  if (sigma_t >= p.sig_t) return BOND_BREAKS_IN_SHEAR;
  return BOND_HOLDS;
}

// Thermal expansion of a bond (T_expansion with a temperature stage, dp3D 3.6, measured on a
// free bonded pair heated from T_init: docs/contact_laws.md): its reference overlap falls
// as delta_0(T) = delta_0 - d_0 beta (T - T_init), d_0 = R_i + R_j - delta_0 the centre
// distance when it was made, beta the mean of the two materials' T_expansion; the spheres'
// radii stay as they are. A broken bond keeps pushing from the same shifted delta_0.
inline double thermal_reference(double delta0, double radsum, double beta, double d_temp)
{
  return delta0 - (radsum - delta0) * beta * d_temp;
}

// Whether a contact that is not a bond pushes: a broken bond from delta_0 (u_n = delta -
// delta_0), a contact never bonded from zero overlap (u_n = delta), and with only_bonds not
// at all (dp3D 3.6, measured)
inline bool unbonded_pushes(double u_n, bool broken, bool only_bonds)
{
  return u_n > 0.0 && (broken || !only_bonds);
}

// The normal force (repulsive > 0) of a contact of this model as the step finds it: a bond
// pulls and pushes from delta_0, the others as unbonded_pushes says
inline double stiffness_normal_force(const StiffnessBondParams &p, double rstar, double delta,
                                     bool bonded, bool broken, double delta0, bool only_bonds)
{
  if (bonded) return bond_normal_force(p, rstar, delta - delta0);
  const double u_n = broken ? delta - delta0 : delta;
  return unbonded_pushes(u_n, broken, only_bonds) ? bond_normal_force(p, rstar, u_n) : 0.0;
}

// part_hydrostatic, a particle-level criterion (dp3D 3.6's "particle strength bond model",
// not in the guide; measured on chains of four spheres, docs/contact_laws.md): particle i's
// hydrostatic stress is p_i = sum over its contacts of N_t (R_i - delta / 2) / (3 V_i), N_t
// the normal force positive in tension (bonds, and the push of broken bonds and unbonded
// contacts), delta the overlap, V_i = 4/3 pi R_i^3 / rho its share of the packing (rho the
// relative density); once p_i reaches sig_N of i's material, every bond of i breaks.
// Neither sig_T nor the bond's own sigma_N enters.
inline double hydrostatic_share(double n_tension, double radius, double delta)
{
  return n_tension * (radius - 0.5 * delta);
}
inline double particle_hydrostatic_stress(double share_sum, double radius, double density)
{
  const double volume = 4.0 / 3.0 * M_PI * radius * radius * radius / density;
  return share_sum / (3.0 * volume);
}

// The relative rotation a bond resists, theta = integral of (omega_i - omega_j) dt, kept as
// its twist theta_N about n and its bending theta_T in the tangent plane (turned into the
// current one, its length kept), advanced by dtheta = (omega_i - omega_j) dt
inline void accumulate_rotation(double &twist, double *bending, const double *n,
                                const double *dtheta)
{
  const double mag = len3(bending);
  rotate_into_tangent_plane(bending, n, mag + 1.0e-300, mag);
  const double dn = dot3(dtheta, n);
  twist += dn;
  for (int k = 0; k < 3; k++) bending[k] += dtheta[k] - dn * n[k];
}

// The resisting moment on i (eqs. 36-37); j takes its opposite
inline void bond_moment(const StiffnessBondParams &p, double rstar, double twist,
                        const double *bending, const double *n, bool twisting, double *m_i)
{
  const double kb = bond_bending_stiffness(p, rstar);
  const double kw = twisting ? bond_twist_stiffness(p, rstar) : 0.0;
  for (int k = 0; k < 3; k++) m_i[k] = -kb * bending[k] - kw * twist * n[k];
}

}    // namespace dp3d

#endif
