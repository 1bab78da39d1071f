#include "compute_dp3d_particle_virial.h"

#include "exact_sum.h"
#include "fix_dp3d_object.h"
#include "per_atom_rows.h"
#include "plugin_columns.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace {
namespace col = dp3d::columns::particle_virial;
}

// compute ID all dp3d/particle_virial
// A per-atom array of 9 columns, xx yy zz xy xz yz yx zx zy: the sum over the particle's
// contacts of (R - delta/2) n_a F_b (N m; xy is l_x F_y, yx is l_y F_x), the particle's
// share of Love's sum, eq. (63), as eq. (64) shares it between the two particles of a
// contact; LAMMPS's pressure sign (compressive positive). Divided by the particle's volume
// of eq. (61) it is its stress. Its contacts with the objects (fix dp3d/object) count, the
// whole term of each being the particle's: dp3D 3.6's _coord stresses hold them (measured
// on the release's cylinder: the particles against the walls). The global vector: the sums
// of yx zx zy over the particles, the other triangle of the virial that LAMMPS's pressure
// gives, which is not symmetric where the torques are not balanced (dp3D 3.6 writes all
// nine components: measured on a pair spinning up from a loaded tangential spring, tstress
// C15sigxz ~ 0 where C18sigzx is its spring's stress). The sums are exact, so they do not
// depend on the rank count. Needs 'pair_style dp3d particle_stress yes'; tallied on energy
// steps, like compute dp3d/state.
ComputeDp3dParticleVirial::ComputeDp3dParticleVirial(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/particle_virial takes no arguments");
  peratom_flag = 1;
  size_peratom_cols = col::COUNT;
  vector_flag = 1;
  size_vector = col::TRANSPOSED_COUNT;
  extvector = 1;
  vector = transposed;
  peflag = 1;
  timeflag = 1;
  array_atom = nullptr;
}

ComputeDp3dParticleVirial::~ComputeDp3dParticleVirial()
{
  memory->destroy(array_atom);
}

void ComputeDp3dParticleVirial::init()
{
  pair = force->pair_match("dp3d", 1);
  if (!pair) error->all(FLERR, "compute dp3d/particle_virial needs pair_style dp3d");
}

// column k of the per-atom array: its place in the rows of per_atom_rows.h
static int row_of(int k)
{
  namespace row = dp3d::particle_row;
  return k < col::TRANSPOSED ? row::VIRIAL + k : row::VIRIAL_TRANSPOSED + k - col::TRANSPOSED;
}

void ComputeDp3dParticleVirial::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  const auto found = FixDp3dObject::contact_rows_of_this_step(lmp, pair, style);
  double **rows = found.pair;
  const auto &shares = found.objects;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(array_atom);
    memory->create(array_atom, nmax, col::COUNT, "dp3d/particle_virial:array_atom");
  }
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < col::COUNT; k++) array_atom[i][k] = rows ? rows[i][row_of(k)] : 0.0;
  for (const auto *share : shares)
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < col::COUNT; k++) array_atom[i][k] += share[i][row_of(k)];
}

void ComputeDp3dParticleVirial::compute_vector()
{
  invoked_vector = update->ntimestep;
  const auto found = FixDp3dObject::contact_rows_of_this_step(lmp, pair, style);
  double **rows = found.pair;
  const auto &shares = found.objects;
  for (int k = 0; k < col::TRANSPOSED_COUNT; k++) {
    const int r = row_of(col::TRANSPOSED + k);
    // signed terms: the positive and the negative parts summed apart, each exactly
    double largest = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
      if (rows) largest = std::fmax(largest, std::fabs(rows[i][r]));
      for (const auto *share : shares) largest = std::fmax(largest, std::fabs(share[i][r]));
    }
    largest = dp3d::largest_over_ranks(largest, world);
    dp3d::ExactSum positive(largest), negative(largest);
    auto add = [&](double term) { term >= 0.0 ? positive.add(term) : negative.add(-term); };
    for (int i = 0; i < atom->nlocal; i++) {
      if (rows) add(rows[i][r]);
      for (const auto *share : shares) add(share[i][r]);
    }
    transposed[k] = positive.total(world) - negative.total(world);
  }
}
