// Coated elastic particles, guide Fig. 30 (delta_c and fact_mult keywords).
//
// Branch 1 (delta < delta_c = t_i + t_j, t = delta_c(mat) R): Hertz, eq. (1), with E*.
// Branch 2 (once delta >= delta_c): the moduli are multiplied by fact_mult, giving E2*,
// and the force stays continuous at delta_c:
//     N = 4/3 R*^(1/2) [E2* delta^(3/2) - (E2* - E*) delta_c^(3/2)].
// N vanishes at delta_c^u = delta_c (1 - E*/E2*)^(2/3), which is the guide's
// delta_c (1 - 1/fact_mult)^(2/3) when both particles carry the same fact_mult: below it
// the contact has failed and transmits no normal force (Fig. 30b). Derivation and the
// choices the guide leaves open: docs/contact_laws.md.
#ifndef DP3D_LAW_COATED_H
#define DP3D_LAW_COATED_H

#include <cmath>
#include "contact_state.h"
#include "law_words.h"

namespace dp3d {

// pair_coeff ... coated E2* G2* delta_c_I delta_c_J: E* and G* with both moduli multiplied by
// fact_mult, and each particle's share of delta_c, t = delta_c R (fraction_i: this pair's
// first particle's, fraction_j: the other's)
struct CoatedParams {
  double estar2 = 0.0, gstar2 = 0.0, fraction_i = 0.0, fraction_j = 0.0;
};

// pair_coeff words 'coated E2* G2* delta_c_I delta_c_J' (Fig. 30): the multiplied moduli
// and each type's coating as a fraction of its radius
constexpr int COATED_VALUES = 4;
inline CoatedParams parse_coated(const double *v)
{
  return {checked(v[0], "coated E2*", true), checked(v[1], "coated G2*"),
          checked(v[2], "coated delta_c of type I"), checked(v[3], "coated delta_c of type J")};
}

// a coated contact keeps delta_max and its flag: 1 once on branch 2 (for good)
inline void declare_coated_history(HistoryLayout &layout)
{
  layout.declare(LARGEST_OVERLAP);
  layout.declare(CONTACT_FLAG);
}

// Normal force on branch 2 (>= 0: zero once the contact has failed).
inline double coated_branch2_force(double estar, double estar2, double rstar, double delta,
                                   double delta_coat)
{
  const double n = (4.0 / 3.0) * std::sqrt(rstar) *
                   (estar2 * delta * std::sqrt(delta) -
                    (estar2 - estar) * delta_coat * std::sqrt(delta_coat));
  return n > 0.0 ? n : 0.0;
}

// Indentation below which a contact on branch 2 has failed, Fig. 30b.
inline double coated_failure_indentation(double estar, double estar2, double delta_coat)
{
  return delta_coat * std::pow(1.0 - estar / estar2, 2.0 / 3.0);
}

}    // namespace dp3d

#endif
