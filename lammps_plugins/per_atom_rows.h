// A per-atom array of tallies (e.g. each particle's share of the virial), grown to the
// atoms LAMMPS holds and zeroed on the first `rows` rows before a step's tally.
#ifndef DP3D_PER_ATOM_ROWS_H
#define DP3D_PER_ATOM_ROWS_H

#include "memory.h"

namespace dp3d {

// The rows each particle's contacts are tallied in on energy steps, by pair dp3d
// (particle_stress yes) and each fix dp3d/object: its share of Love's virial, eq. (64),
// l_a F_b in LAMMPS's order xx yy zz xy xz yz (l the branch vector, F the force); the net
// force of its contacts; the largest of their forces' magnitudes (tstress C28ferror,
// compute dp3d/force_error); the virial's other triangle, yx zx zy (l_y F_x, l_z F_x,
// l_z F_y), which differs from xy xz yz where the torques are not balanced (dp3D 3.6 writes
// both: tstress C14-C19, _coord's nine stresses)
namespace particle_row {
constexpr int VIRIAL = 0, NET_FORCE = 6, LARGEST_FORCE = 9, VIRIAL_TRANSPOSED = 10, COUNT = 13;
}

inline void zeroed_rows(LAMMPS_NS::Memory *memory, double **&array, int &allocated,
                        int needed, int rows, int columns, const char *name)
{
  if (needed > allocated) {
    allocated = needed;
    memory->destroy(array);
    memory->create(array, allocated, columns, name);
  }
  for (int i = 0; i < rows; i++)
    for (int k = 0; k < columns; k++) array[i][k] = 0.0;
}

}    // namespace dp3d

#endif
