#include "compute_dp3d_particle_virial.h"

#include "fix_dp3d_object.h"
#include "plugin_columns.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;

// compute ID all dp3d/particle_virial
// A per-atom array of 6 columns, xx yy zz xy xz yz: the sum over the particle's contacts
// of (R - delta/2) n_a F_b (N m), the particle's share of Love's sum, eq. (63), as eq. (64)
// shares it between the two particles of a contact; LAMMPS's pressure sign (compressive
// positive). Divided by the particle's volume of eq. (61) it is its stress. Its contacts
// with the objects (fix dp3d/object) count, the whole term of each being the particle's:
// dp3D 3.6's _coord stresses hold them (measured on the release's cylinder: the particles
// against the walls). Needs 'pair_style dp3d particle_stress yes'; tallied on energy
// steps, like compute dp3d/state.
ComputeDp3dParticleVirial::ComputeDp3dParticleVirial(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0)
{
  if (narg != 3) error->all(FLERR, "compute dp3d/particle_virial takes no arguments");
  peratom_flag = 1;
  size_peratom_cols = dp3d::columns::tensor::COUNT;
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

void ComputeDp3dParticleVirial::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (update->eflag_global != invoked_peratom)
    error->all(FLERR, "compute dp3d/particle_virial: contacts were not tallied on this step");
  int dim = 0;
  auto **virial = (double **) pair->extract("dp3d_particle_virial", dim);
  if (!virial && atom->nlocal > 0)
    error->all(FLERR, "compute dp3d/particle_virial needs 'pair_style dp3d particle_stress yes'");
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(array_atom);
    memory->create(array_atom, nmax, dp3d::columns::tensor::COUNT,
                   "dp3d/particle_virial:array_atom");
  }
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < dp3d::columns::tensor::COUNT; k++) array_atom[i][k] = virial ? virial[i][k] : 0.0;
  for (const auto *share : FixDp3dObject::particle_rows_of_objects(modify))
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < dp3d::columns::tensor::COUNT; k++) array_atom[i][k] += share[i][k];
}
