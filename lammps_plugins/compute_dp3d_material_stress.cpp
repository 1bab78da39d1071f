#include "compute_dp3d_material_stress.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair.h"
#include "update.h"

#include "plugin_columns.h"

#include <mpi.h>

using namespace LAMMPS_NS;

// compute ID all dp3d/material_stress
// A global vector of 6 ntypes values: for type t, entries 6 (t - 1) + 1 .. 6 (t - 1) + 6 are
// the xx yy zz xy xz yz components of the contribution of the type-t particles to the
// pressure tensor, (1/V) sum over their contacts of (R - delta/2) n_a F_b, guide eq. (64),
// with LAMMPS's sign (compressive positive, as compute pressure): the contributions of all
// types add up to the virial pressure tensor of pair dp3d. Needs 'pair_style dp3d
// material_stress yes'; tallied on energy steps, like compute dp3d/state.
ComputeDp3dMaterialStress::ComputeDp3dMaterialStress(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), virial(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/material_stress takes no arguments");
  vector_flag = 1;
  size_vector = dp3d::columns::tensor::COUNT * atom->ntypes;
  extvector = 0;
  peflag = 1;
  timeflag = 1;
  vector = new double[size_vector];
}

ComputeDp3dMaterialStress::~ComputeDp3dMaterialStress()
{
  delete[] vector;
}

void ComputeDp3dMaterialStress::init()
{
  Pair *pair = force->pair_match("dp3d", 1);
  if (!pair) error->all(FLERR, "compute dp3d/material_stress needs pair_style dp3d");
  int dim = 0;
  virial = (double *) pair->extract("dp3d_material_virial", dim);
  if (!virial)
    error->all(FLERR, "compute dp3d/material_stress needs 'pair_style dp3d material_stress yes'");
  if (domain->dimension != 3) error->all(FLERR, "compute dp3d/material_stress is 3d only");
}

void ComputeDp3dMaterialStress::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (update->eflag_global != invoked_vector)
    error->all(FLERR, "compute dp3d/material_stress: contacts were not tallied on this step");
  // the pair keeps types 0..ntypes; type 0 is unused
  MPI_Allreduce(virial + dp3d::columns::tensor::COUNT, vector, size_vector, MPI_DOUBLE,
                MPI_SUM, world);
  const double volume = domain->xprd * domain->yprd * domain->zprd;
  for (int k = 0; k < size_vector; k++) vector[k] /= volume;
}
