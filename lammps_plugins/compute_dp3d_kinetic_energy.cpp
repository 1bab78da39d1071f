#include "compute_dp3d_kinetic_energy.h"

#include "exact_sum.h"
#include "fix_dp3d_wall_affine.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;

// compute ID group dp3d/kinetic_energy
// The scalar sum of 1/2 m |v + g (x - c)|^2 (J) over the group's particles. g_k = h_rate_k /
// h_k is the affine strain rate of axis k that fix dp3d/box (the box's affine axes) and fix
// dp3d/wall_affine (an axis between two planes) move the particles' positions with, leaving
// it out of their velocities; it is 0 on the other axes, whose velocities carry the whole
// motion. c is the centre those fixes scale about: the box's, or the planes' mid-plane on a
// wall_affine axis. dp3D 3.6's velocities hold the affine field: its C26kin_mJ and the
// normalised kinetic energy of eq. (24) that its kin_energy= control holds are this energy
// (measured, docs/outputs.md). The sum is exact (exact_sum.h): the same bits on any number
// of ranks.
ComputeDp3dKineticEnergy::ComputeDp3dKineticEnergy(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/kinetic_energy takes no arguments");
  scalar_flag = 1;
  extscalar = 1;
}

double ComputeDp3dKineticEnergy::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  double rate[3], centre[3];
  for (int k = 0; k < 3; k++) {
    rate[k] = domain->h[k] > 0.0 ? domain->h_rate[k] / domain->h[k] : 0.0;
    centre[k] = 0.5 * (domain->boxlo[k] + domain->boxhi[k]);
  }
  for (auto *f : modify->get_fix_by_style("^dp3d/wall_affine$")) {
    const auto *wall = dynamic_cast<FixDp3dWallAffine *>(f);
    if (wall) centre[wall->affine_axis()] = wall->affine_centre();
  }
  double **x = atom->x, **v = atom->v;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  auto energy = [&](int i) {
    double v2 = 0.0;
    for (int k = 0; k < 3; k++) {
      const double u = v[i][k] + rate[k] * (x[i][k] - centre[k]);
      v2 += u * u;
    }
    return 0.5 * (rmass ? rmass[i] : mass[type[i]]) * v2;
  };
  double largest = 0.0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) largest = std::fmax(largest, energy(i));
  largest = dp3d::largest_over_ranks(largest, world);
  if (!std::isfinite(largest)) return scalar = std::numeric_limits<double>::quiet_NaN();
  dp3d::ExactSum sum(largest);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) sum.add(energy(i));
  return scalar = sum.total(world);
}
