// compute dp3d/contacts: the contacts of pair dp3d as a local array (for _histc files).
#ifndef DP3D_COMPUTE_DP3D_CONTACTS_H
#define DP3D_COMPUTE_DP3D_CONTACTS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDp3dContacts : public Compute {
 public:
  ComputeDp3dContacts(class LAMMPS *, int, char **);
  ~ComputeDp3dContacts() override;
  void init() override;
  void compute_local() override;

 protected:
  class PairDp3d *pair;
  int nmax;
};

}    // namespace LAMMPS_NS

#endif
