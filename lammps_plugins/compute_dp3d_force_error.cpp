#include "compute_dp3d_force_error.h"

#include "exact_sum.h"
#include "fix_dp3d_object.h"
#include "per_atom_rows.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

// compute ID group dp3d/force_error
// The scalar (1/N) sum over the group's N particles of |F_net| / F_largest, F_net the net
// force of a particle's contacts (with particles and objects, normal and tangential), F_largest
// the largest magnitude among them; 0 for a particle without contacts. dp3D 3.6's C28ferror,
// measured (docs/outputs.md): 1.0 on two spheres pushing apart, 0.4 with three more at rest,
// (1 + 7/8 + 1)/3 on a chain of three whose middle sphere's forces are as 8 : 1. Read from
// the rows pair dp3d (particle_stress yes) and fix dp3d/object tally on energy steps.
ComputeDp3dForceError::ComputeDp3dForceError(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/force_error takes no arguments");
  scalar_flag = 1;
  extscalar = 0;
  peflag = 1;      // the contacts are tallied on energy steps only
  timeflag = 1;
}

void ComputeDp3dForceError::init()
{
  pair = force->pair_match("dp3d", 1);
  if (!pair) error->all(FLERR, "compute dp3d/force_error needs pair_style dp3d");
}

double ComputeDp3dForceError::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  const auto found = FixDp3dObject::contact_rows_of_this_step(lmp, pair, style);
  double **rows = found.pair;
  const auto &shares = found.objects;
  namespace row = dp3d::particle_row;
  const int *mask = atom->mask;
  std::vector<double> terms;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double net[3] = {rows[i][row::NET_FORCE], rows[i][row::NET_FORCE + 1],
                     rows[i][row::NET_FORCE + 2]};
    double largest = rows[i][row::LARGEST_FORCE];
    for (const auto *share : shares) {
      for (int k = 0; k < 3; k++) net[k] += share[i][row::NET_FORCE + k];
      largest = std::max(largest, share[i][row::LARGEST_FORCE]);
    }
    terms.push_back(largest > 0.0 ? std::sqrt(net[0] * net[0] + net[1] * net[1] +
                                              net[2] * net[2]) / largest : 0.0);
  }
  double largest_term = 0.0;
  for (double t : terms) largest_term = std::fmax(largest_term, t);
  largest_term = dp3d::largest_over_ranks(largest_term, world);
  dp3d::ExactSum sum(largest_term);
  for (double t : terms) sum.add(t);
  double count = (double) terms.size(), all = 0.0;
  MPI_Allreduce(&count, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  const double total = sum.total(world);
  return scalar = all > 0.0 ? total / all : 0.0;
}
