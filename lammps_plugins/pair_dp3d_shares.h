// What pair dp3d tallies per contact on energy steps, shared by its kernels (pair_dp3d.cpp,
// pair_dp3d_bonds.cpp): each particle's share of the contact's virial, eq. (64).
#ifndef DP3D_PAIR_DP3D_SHARES_H
#define DP3D_PAIR_DP3D_SHARES_H

#include "pair_dp3d.h"
#include "per_atom_rows.h"

#include <algorithm>
#include <cmath>

// forced inline: GCC leaves the laws out of line where several kernels call them
#if defined(__GNUC__)
#define DP3D_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define DP3D_ALWAYS_INLINE inline
#endif

namespace LAMMPS_NS {

// eq. (64): each particle's share is its branch vector (R - delta/2) n to the contact point;
// the two shares add up to the contact's term of eq. (63). fsum: the contact's force on i in
// the stress, fdamp: the viscous normal damping beside it; w: this rank's weight of the
// contact (1/2 for a pair with a ghost seen by two ranks, newton off)
DP3D_ALWAYS_INLINE void PairDp3d::tally_branch_shares(int i, int j, int itype, int jtype,
                                                      int nlocal, int newton_pair, double w,
                                                      const dp3d::Contact &c,
                                                      const double *del, const double *fsum,
                                                      const double *fdamp)
{
  const double vir[6] = {del[0] * fsum[0], del[1] * fsum[1], del[2] * fsum[2],
                         del[0] * fsum[1], del[0] * fsum[2], del[1] * fsum[2]};
  const double ci = c.arm_i * c.rinv, cj = c.arm_j * c.rinv;
  if (particle_stress) {
    // i owns its share; j's goes to j here when this rank holds the pair for both
    // (newton on: reverse-communicated from ghosts), else the rank owning j adds it;
    // so do the contact's force on each and its magnitude (tstress C28ferror), the
    // viscous normal damping included as dp3D 3.6 counts it there (measured: its
    // chain of three at damping 0.2, C28 0.77 against 0.94 without it)
    namespace row = dp3d::particle_row;
    const double fwhole[3] = {fsum[0] + fdamp[0], fsum[1] + fdamp[1], fsum[2] + fdamp[2]};
    const double magnitude = std::sqrt(dp3d::dot3(fwhole, fwhole));
    double *ri = particle_virial[i];
    // the virial's other triangle: l_y F_x, l_z F_x, l_z F_y
    const double vir_t[3] = {del[1] * fsum[0], del[2] * fsum[0], del[2] * fsum[1]};
    for (int k = 0; k < 6; k++) ri[row::VIRIAL + k] += ci * vir[k];
    for (int k = 0; k < 3; k++) ri[row::VIRIAL_TRANSPOSED + k] += ci * vir_t[k];
    for (int k = 0; k < 3; k++) ri[row::NET_FORCE + k] += fwhole[k];
    ri[row::LARGEST_FORCE] = MAX(ri[row::LARGEST_FORCE], magnitude);
    if (newton_pair || j < nlocal) {
      double *rj = particle_virial[j];
      for (int k = 0; k < 6; k++) rj[row::VIRIAL + k] += cj * vir[k];
      for (int k = 0; k < 3; k++) rj[row::VIRIAL_TRANSPOSED + k] += cj * vir_t[k];
      for (int k = 0; k < 3; k++) rj[row::NET_FORCE + k] -= fwhole[k];
      rj[row::LARGEST_FORCE] = MAX(rj[row::LARGEST_FORCE], magnitude);
    }
  }
  if (material_stress) {
    double *vi = &material_virial[6 * itype], *vj = &material_virial[6 * jtype];
    for (int k = 0; k < 6; k++) {
      vi[k] += w * ci * vir[k];
      vj[k] += w * cj * vir[k];
    }
  }
}

}    // namespace LAMMPS_NS

#endif
