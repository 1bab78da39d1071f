#include "compute_dp3d_solid.h"

#include "exact_sum.h"
#include "plugin_columns.h"

#include "atom.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

// compute ID group dp3d/solid
//   [1] particles   [2] their solid volume, sum of 4/3 pi r^3 (m3)   [3] their mean radius
//   (m)   [4] the standard deviation of their radii (m, over the particles, as dp3D's C22)
// Measured when the neighbor lists were rebuilt since the last measure: particles leave
// or enter the run and radii change past the skin only with a rebuild. Every sum is exact
// (exact_sum.h), so the measures are the same bits on any number of ranks.
ComputeDp3dSolid::ComputeDp3dSolid(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), measured_at_build(-1)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/solid takes no arguments");
  if (!atom->radius_flag) error->all(FLERR, "compute dp3d/solid needs atom_style sphere");
  vector_flag = 1;
  size_vector = dp3d::columns::solid::COUNT;
  extvector = 0;
  vector = new double[size_vector];
  for (int k = 0; k < size_vector; k++) vector[k] = 0.0;
}

ComputeDp3dSolid::~ComputeDp3dSolid()
{
  delete[] vector;
}

// every run measures afresh (radii may have been set between runs)
void ComputeDp3dSolid::init()
{
  measured_at_build = -1;
}

void ComputeDp3dSolid::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (neighbor->ncalls != measured_at_build) measure();
}

void ComputeDp3dSolid::measure()
{
  measured_at_build = neighbor->ncalls;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double largest_r = 0.0;
  bigint mine = 0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      largest_r = std::fmax(largest_r, radius[i]);
      mine++;
    }
  bigint particles = 0;
  MPI_Allreduce(&mine, &particles, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  largest_r = dp3d::largest_over_ranks(largest_r, world);
  const double sphere = 4.0 / 3.0 * M_PI;
  dp3d::ExactSum volume(sphere * largest_r * largest_r * largest_r), radii(largest_r);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      volume.add(sphere * radius[i] * radius[i] * radius[i]);
      radii.add(radius[i]);
    }
  namespace col = dp3d::columns::solid;
  vector[col::PARTICLES] = (double) particles;
  vector[col::SOLID_VOLUME] = volume.total(world);
  const double mean = particles > 0 ? radii.total(world) / (double) particles : 0.0;
  vector[col::MEAN_RADIUS] = mean;
  // second pass about the mean: no cancellation, and 0 for equal radii
  double largest_d2 = 0.0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      largest_d2 = std::fmax(largest_d2, (radius[i] - mean) * (radius[i] - mean));
  dp3d::ExactSum squares(dp3d::largest_over_ranks(largest_d2, world));
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) squares.add((radius[i] - mean) * (radius[i] - mean));
  vector[col::RADIUS_DEVIATION] =
      particles > 0 ? std::sqrt(squares.total(world) / (double) particles) : 0.0;
}
