#include "compute_dp3d_state.h"

#include "contact_tally.h"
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
//   [8] Hertzian contacts unloading   [9] contacts in tension   [10] contacts sliding
//   [11] sum of a / (2 R*)   [12] sum of delta / (2 R*)   [13] sum of delta (m)
//   [14] stiffness bonds that hold   [15] broken bonds in contact   [16-24] the stiffness model's sums
//   sum l_a F_a (xx yy zz) of its unbonded contacts, bonds and broken bonds   [25] its
//   elastic energy (J)
ComputeDp3dState::ComputeDp3dState(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), stats(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/state takes no arguments");
  vector_flag = 1;
  size_vector = dp3d::columns::state::COUNT;
  extvector = 0;
  peflag = 1;      // the pair tallies contact statistics on energy steps only
  timeflag = 1;
  vector = new double[size_vector];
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
  double all[dp3d::NSTATS];
  MPI_Allreduce(stats, all, dp3d::NSTATS, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&stats[dp3d::STAT_MAX_NR], &all[dp3d::STAT_MAX_NR], 1, MPI_DOUBLE, MPI_MAX,
                world);
  namespace col = dp3d::columns::state;
  const double contacts = all[dp3d::STAT_CONTACTS];
  vector[col::CONTACTS] = contacts;
  vector[col::MEAN_A] = contacts > 0.0 ? all[dp3d::STAT_SUM_A] / contacts : 0.0;
  vector[col::MAX_NR] = all[dp3d::STAT_MAX_NR];
  vector[col::LENS_VOLUME] = all[dp3d::STAT_LENS_VOLUME];
  vector[col::PLASTIC_LOADING] = all[dp3d::STAT_PLASTIC_LOADING];
  vector[col::PLASTIC_UNLOADING] = all[dp3d::STAT_PLASTIC_UNLOADING];
  vector[col::KSNAP] = all[dp3d::STAT_KSNAP];
  vector[col::ELASTIC_UNLOADING] = all[dp3d::STAT_ELASTIC_UNLOADING];
  vector[col::TENSILE] = all[dp3d::STAT_TENSILE];
  vector[col::SLIDING] = all[dp3d::STAT_SLIDING];
  vector[col::SUM_A_2RSTAR] = all[dp3d::STAT_SUM_A_2RSTAR];
  vector[col::SUM_DELTA_2RSTAR] = all[dp3d::STAT_SUM_DELTA_2RSTAR];
  vector[col::SUM_DELTA] = all[dp3d::STAT_SUM_DELTA];
  vector[col::BONDS] = all[dp3d::STAT_BONDS];
  vector[col::BROKEN_BONDS] = all[dp3d::STAT_BROKEN_BONDS];
  for (int k = 0; k < 9; k++) vector[col::VIRIAL_XX_0 + k] = all[dp3d::STAT_BOND_VIRIAL + k];
  vector[col::ELASTIC_ENERGY] = all[dp3d::STAT_ELASTIC_ENERGY];
  vector[col::SMALL_SINTER] = all[dp3d::STAT_SMALL_SINTER];
  vector[col::SINTER_EQUIL] = all[dp3d::STAT_SINTER_EQUIL];
}
