// A per-atom array of tallies (e.g. each particle's share of the virial), grown to the
// atoms LAMMPS holds and zeroed on the first `rows` rows before a step's tally.
#ifndef DP3D_PER_ATOM_ROWS_H
#define DP3D_PER_ATOM_ROWS_H

#include "memory.h"

namespace dp3d {

// The rows each particle's contacts are tallied in on energy steps, by pair dp3d
// (particle_stress yes) and each fix dp3d/object: its share of Love's virial, eq. (64), in
// LAMMPS's order xx yy zz xy xz yz; the net force of its contacts; the largest of their
// forces' magnitudes (tstress C28ferror, compute dp3d/force_error)
namespace particle_row {
constexpr int VIRIAL = 0, NET_FORCE = 6, LARGEST_FORCE = 9, COUNT = 10;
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
