// Adhesive normal laws of the jamming and elastic modes, guide eq. (2).
#ifndef DP3D_LAW_ADHESION_H
#define DP3D_LAW_ADHESION_H

#include <cmath>
#include "law_words.h"

namespace dp3d {

// pair_coeff ... dmt w | jkr w: the work of adhesion of eq. (2) (J/m2); dmt: a plastic
// pair's adhesion is DMT's (1) or JKR's (0) (eqs. 9-10)
struct AdhesionParams {
  double w = 0.0;
  int dmt = 0;
};

// pair_coeff words 'dmt w' and 'jkr w' (eqs. 2-3), the work of adhesion in J/m2
constexpr int ADHESION_VALUES = 1;
inline AdhesionParams parse_adhesion(const double *v)
{
  return {checked(v[0], "work of adhesion"), 0};
}

// DMT, eq. (2): N = N_Hertz - 2 pi w R*; w is the work of adhesion (J/m2).
inline double dmt_adhesive_force(double w, double rstar)
{
  return 2.0 * M_PI * w * rstar;
}

// dp3D's JKR, eq. (2) with the exponent repaired (docs/references.md section 2): the adhesive term is
// 2 sqrt(2 pi w E*) a^(3/2) with the Hertzian contact radius a = sqrt(R* delta), eq. (3).
inline double jkr_dp3d_adhesive_force(double w, double estar, double a)
{
  return 2.0 * std::sqrt(2.0 * M_PI * w * estar) * a * std::sqrt(a);
}

}    // namespace dp3d

#endif
