// fix dp3d/local_density: each particle's local relative density for large_dens (guide
// 2.7, eq. 18): its volume over its cell of the radical Voronoi tessellation, refreshed
// every N steps or as the volume changes, and its initial value read from a FILE_voronoi_dens.
#ifndef DP3D_FIX_DP3D_LOCAL_DENSITY_H
#define DP3D_FIX_DP3D_LOCAL_DENSITY_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixDp3dLocalDensity : public Fix {
 public:
  FixDp3dLocalDensity(class LAMMPS *, int, char **);
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

 protected:
  std::string compute_id;     // compute dp3d/radical_cell
  class Compute *voronoi;
  std::string density0_file;  // rows "n density" (FILE_voronoi_dens, docs/outputs.md)
  // atom->dvector of the per-particle d_dp3d_rho d_dp3d_rho0, which this fix owns: it
  // creates them (a fix property/atom ID_STATE, ghost yes) unless the input already has
  int rho_index, rho0_index;
  int loaded;
  bigint last_refresh;
  std::string volume_name;    // volume NAME strain S: the equal-style variable V
  int volume_var;
  double refresh_strain;      // S, in |ln(V/V_last)|
  double volume_last;         // V at the last tessellation
  bigint tessellations;
  double volume_now();
  void refresh();
  void read_density0();
};

}    // namespace LAMMPS_NS

#endif
