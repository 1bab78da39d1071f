// A per-atom array of tallies (e.g. each particle's share of the virial), grown to the
// atoms LAMMPS holds and zeroed on the first `rows` rows before a step's tally.
#ifndef DP3D_PER_ATOM_ROWS_H
#define DP3D_PER_ATOM_ROWS_H

#include "memory.h"

namespace dp3d {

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
