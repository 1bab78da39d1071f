#include "fix_dp3d_plane.h"

#include "pair_dp3d.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

// room for the longest contact history of pair dp3d: 3 tangential + delta_max + flag
static constexpr int HISTORY_CAPACITY = 5;

// fix ID group dp3d/plane NX NY NZ R TYPE [rate VX VY VZ VR]
//   the plane NX x + NY y + NZ z = R (eq. 65, normal pointing away from the particles),
//   made of the material of atom type TYPE; 'rate' gives guide 4.4's four values: the
//   surface moves along the plane at (VX, VY, VZ) R (eq. 67) and R changes at the strain
//   rate VR, (1/R) dR/dt = VR (eq. 66), integrated exactly: R(t) = R exp(VR t).
// Global vector: [1-3] force of the particles on the plane (N), [4] R (m), [5] normal
// stress -F.n / A with A the box cross-section for a plane normal to x, y or z (Pa,
// dp3D's sign: compression negative; 0 for another normal), [6] number of contacts.
FixDp3dPlane::FixDp3dPlane(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), r0(0.0), t0(0.0), object_type(0), strain_rate(0.0), axis(-1),
    pair(nullptr), nhistory(HISTORY_CAPACITY), history(nullptr), nmax_history(0), reduced(0)
{
  if (narg != 8 && narg != 13)
    error->all(FLERR, "fix dp3d/plane: expected 'NX NY NZ R TYPE [rate VX VY VZ VR]'");
  for (int k = 0; k < 3; k++) {
    normal[k] = utils::numeric(FLERR, arg[3 + k], false, lmp);
    shear[k] = 0.0;
  }
  r0 = utils::numeric(FLERR, arg[6], false, lmp);
  object_type = utils::inumeric(FLERR, arg[7], false, lmp);
  if (object_type < 1 || object_type > atom->ntypes)
    error->all(FLERR, "fix dp3d/plane: TYPE {} is not an atom type", object_type);
  const double len = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] +
                               normal[2] * normal[2]);
  if (std::fabs(len - 1.0) > 1.0e-6)
    error->all(FLERR, "fix dp3d/plane: the normal must be a unit vector (|n| = {})", len);
  for (int k = 0; k < 3; k++) normal[k] /= len;
  for (int k = 0; k < 3; k++)
    if (std::fabs(std::fabs(normal[k]) - 1.0) < 1.0e-12) axis = k;
  if (narg == 13) {
    if (strcmp(arg[8], "rate") != 0)
      error->all(FLERR, "fix dp3d/plane: unknown keyword '{}' (expected rate)", arg[8]);
    for (int k = 0; k < 3; k++) shear[k] = utils::numeric(FLERR, arg[9 + k], false, lmp);
    strain_rate = utils::numeric(FLERR, arg[12], false, lmp);
  }
  vector_flag = 1;
  size_vector = 6;
  // the wall contacts enter Love's stress, eq. (63), with the branch vector from the
  // particle centre to the contact point (docs/contact_laws.md)
  virial_global_flag = 1;
  thermo_virial = 1;
  global_freq = 1;
  extvector = 0;
  for (int k = 0; k < 4; k++) local[k] = total[k] = 0.0;
  t0 = current_time();
  // per-particle contact history travels with the particles between ranks
  maxexchange = HISTORY_CAPACITY;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

FixDp3dPlane::~FixDp3dPlane()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(history);
}

int FixDp3dPlane::setmask()
{
  return POST_FORCE;
}

void FixDp3dPlane::init()
{
  pair = dynamic_cast<PairDp3d *>(force->pair_match("dp3d", 1));
  if (!pair) error->all(FLERR, "fix dp3d/plane needs pair_style dp3d");
  if (pair->history_size() > HISTORY_CAPACITY)
    error->all(FLERR, "fix dp3d/plane: pair dp3d keeps {} history values per contact, more "
               "than the {} of this fix", pair->history_size(), HISTORY_CAPACITY);
}

void FixDp3dPlane::setup(int vflag)
{
  post_force(vflag);
}

double FixDp3dPlane::current_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

double FixDp3dPlane::position(double t) const
{
  return r0 * std::exp(strain_rate * (t - t0));
}

void FixDp3dPlane::post_force(int vflag)
{
  v_init(vflag);
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double r = position(current_time());
  // the plane's surface velocity (eq. 67) and its normal motion (eq. 66)
  double v_obj[3];
  for (int k = 0; k < 3; k++) v_obj[k] = shear[k] * r + strain_rate * r * normal[k];
  // from the plane to a particle: -normal (the normal points away from the particles)
  const double n_in[3] = {-normal[0], -normal[1], -normal[2]};
  const double dt_history = update->setupflag ? 0.0 : update->dt;
  for (int k = 0; k < 4; k++) local[k] = 0.0;
  reduced = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double gap = r - (normal[0] * x[i][0] + normal[1] * x[i][1] + normal[2] * x[i][2]);
    const double delta = radius[i] - gap;
    if (delta <= 0.0) {
      for (int k = 0; k < nhistory; k++) history[i][k] = 0.0;
      continue;
    }
    double fc[3], tq[3];
    int status;
    pair->object_contact(i, object_type, n_in, delta, v_obj, history[i], dt_history, fc, tq,
                         status);
    for (int k = 0; k < 3; k++) {
      f[i][k] += fc[k];
      torque[i][k] += tq[k];
      local[k] -= fc[k];
    }
    local[3] += 1.0;
    if (vflag_global) {
      const double arm = radius[i] - 0.5 * delta;
      const double del[3] = {arm * n_in[0], arm * n_in[1], arm * n_in[2]};
      virial[0] += del[0] * fc[0];
      virial[1] += del[1] * fc[1];
      virial[2] += del[2] * fc[2];
      virial[3] += del[0] * fc[1];
      virial[4] += del[0] * fc[2];
      virial[5] += del[1] * fc[2];
    }
  }
}

double FixDp3dPlane::compute_vector(int n)
{
  if (!reduced) {
    MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, world);
    reduced = 1;
  }
  if (n < 3) return total[n];
  if (n == 3) return position(current_time());
  if (n == 4) {
    if (axis < 0) return 0.0;
    const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
    const double area = prd[(axis + 1) % 3] * prd[(axis + 2) % 3];
    const double fn = total[0] * normal[0] + total[1] * normal[1] + total[2] * normal[2];
    return -fn / area;
  }
  return total[3];
}

double FixDp3dPlane::memory_usage()
{
  return (double) atom->nmax * nhistory * sizeof(double);
}

void FixDp3dPlane::grow_arrays(int nmax)
{
  memory->grow(history, nmax, nhistory, "dp3d/plane:history");
  for (int i = nmax_history; i < nmax; i++)    // new particles start without contact
    for (int k = 0; k < nhistory; k++) history[i][k] = 0.0;
  nmax_history = nmax;
}

void FixDp3dPlane::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < nhistory; k++) history[j][k] = history[i][k];
}

int FixDp3dPlane::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < nhistory; k++) buf[k] = history[i][k];
  return nhistory;
}

int FixDp3dPlane::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < nhistory; k++) history[nlocal][k] = buf[k];
  return nhistory;
}
