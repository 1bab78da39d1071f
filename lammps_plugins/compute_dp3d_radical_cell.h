// compute dp3d/radical_cell: each particle's cell volume in the radical Voronoi
// tessellation bounded by the objects, as dp3D 3.6 computes large_dens's local density.
#ifndef DP3D_COMPUTE_DP3D_RADICAL_CELL_H
#define DP3D_COMPUTE_DP3D_RADICAL_CELL_H

#include "compute.h"
#include "laws/radical_cell.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeDp3dRadicalCell : public Compute {
 public:
  ComputeDp3dRadicalCell(class LAMMPS *, int, char **);
  ~ComputeDp3dRadicalCell() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 protected:
  double cutoff;                           // neighbours this far cut a cell
  int box_axes[3];                         // axes whose box faces bound the cells
  int extent_axes[3];                      // axes the group's extent bounds (dp3D's)
  std::vector<std::string> object_ids;     // fix dp3d/object walls, where they are now
  std::vector<class FixDp3dObject *> objects;
  std::vector<dp3d::CellWall> fixed_walls; // walls given in the command
  double origin[3];    // the bins of bin_particles(): side bin_side, 'reach' bins of them
  int nbins[3];        // span the cutoff
  double bin_side;
  int reach;
  std::vector<int> bin_head, bin_next;
  void bin_particles();
  int bin_coord(const double *xi, int k) const;
  int nmax;
  double *volume;
  int warned;       // cells reaching the cutoff were reported
};

}    // namespace LAMMPS_NS

#endif
