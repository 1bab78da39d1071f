// pair_style dp3d: dp3D contact laws between spheres.
// Thin LAMMPS plumbing; the laws themselves live in laws/*.h.
#ifndef DP3D_PAIR_DP3D_H
#define DP3D_PAIR_DP3D_H

#include "pair.h"

namespace LAMMPS_NS {

class PairDp3d : public Pair {
 public:
  PairDp3d(class LAMMPS *);
  ~PairDp3d() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;

 protected:
  double **estar;     // effective modulus E* of each type pair (Pa), guide eq. (1)
  double *maxrad;     // largest radius of each type, for the neighbor cutoff
  int allocated_n;

  void allocate();
};

}    // namespace LAMMPS_NS

#endif
