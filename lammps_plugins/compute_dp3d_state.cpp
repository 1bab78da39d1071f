#include "compute_dp3d_state.h"

#include "plugin_columns.h"

#include "error.h"
#include "force.h"
#include "pair.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;

// compute ID all dp3d/state
//   [1] number of contacts (with a contact surface, a > 0)   [2] their mean contact
//   radius a (m)   [3] max |N| R (N m)   [4] summed lens volume of the overlaps (m3)
//   [5] contacts loading plastically   [6] plastic contacts unloading elastically
//   [7] overlaps without a contact surface: opened by eq. (10) or snapped (dp3D's ksnap)
ComputeDp3dState::ComputeDp3dState(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), stats(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/state takes no arguments");
  vector_flag = 1;
  size_vector = dp3d::columns::state::COUNT;
  extvector = 0;
  peflag = 1;      // the pair tallies contact statistics on energy steps only
  timeflag = 1;
  vector = new double[7];
}

ComputeDp3dState::~ComputeDp3dState()
{
  delete[] vector;
}

void ComputeDp3dState::init()
{
  Pair *pair = force->pair_match("dp3d", 1);
  if (!pair) error->all(FLERR, "compute dp3d/state needs pair_style dp3d");
  int dim = 0;
  stats = (double *) pair->extract("dp3d_contact_stats", dim);
  if (!stats) error->all(FLERR, "pair dp3d does not provide contact statistics");
}

void ComputeDp3dState::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (update->eflag_global != invoked_vector)
    error->all(FLERR, "compute dp3d/state: contacts were not tallied on this time step");
  double sums[6] = {stats[0], stats[1], stats[3], stats[4], stats[5], stats[6]}, all[6];
  MPI_Allreduce(sums, all, 6, MPI_DOUBLE, MPI_SUM, world);
  double nrmax;
  MPI_Allreduce(&stats[2], &nrmax, 1, MPI_DOUBLE, MPI_MAX, world);
  namespace col = dp3d::columns::state;
  vector[col::CONTACTS] = all[0];
  vector[col::MEAN_A] = all[0] > 0.0 ? all[1] / all[0] : 0.0;
  vector[col::MAX_NR] = nrmax;
  vector[col::LENS_VOLUME] = all[2];
  vector[col::PLASTIC_LOADING] = all[3];
  vector[col::PLASTIC_UNLOADING] = all[4];
  vector[col::KSNAP] = all[5];
}
