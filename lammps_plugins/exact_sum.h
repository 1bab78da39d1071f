// Sums of non-negative doubles over every rank that do not depend on the order of the terms,
// so not on how many ranks hold them: each term is rounded to a multiple of q = 2^(e-53),
// 2^e being above the largest term of all ranks, and the multiples are added as integers.
// A term keeps every bit down to q (the largest keeps its 53), the total is exact and
// rounded once to a double. Used for the packing's measures (compute dp3d/solid).
#ifndef DP3D_EXACT_SUM_H
#define DP3D_EXACT_SUM_H

#include <cmath>
#include <cstdint>
#include <mpi.h>

namespace dp3d {

class ExactSum {
 public:
  // largest: the largest term over all ranks (collective reduction beforehand)
  explicit ExactSum(double largest) :
      exponent(largest > 0.0 ? std::ilogb(largest) + 1 : 0), sum(0) {}

  void add(double term) { sum += (uint64_t) std::nearbyint(std::ldexp(term, 53 - exponent)); }

  // collective: the sum over every rank's terms
  double total(MPI_Comm world) const
  {
    uint64_t limbs[4], all[4];    // 32 bits each: their sums over ranks cannot overflow
    for (int k = 0; k < 4; k++) limbs[k] = (uint64_t) (sum >> (32 * k)) & 0xffffffffu;
    MPI_Allreduce(limbs, all, 4, MPI_UINT64_T, MPI_SUM, world);
    unsigned __int128 whole = 0;
    for (int k = 3; k >= 0; k--) whole = (whole << 32) + all[k];
    return std::ldexp((double) whole, exponent - 53);
  }

 private:
  int exponent;
  unsigned __int128 sum;
};

// the largest of each rank's value, over every rank
inline double largest_over_ranks(double mine, MPI_Comm world)
{
  double all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}

}    // namespace dp3d

#endif
