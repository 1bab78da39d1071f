#include "fix_dp3d_local_density.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group dp3d/local_density VORONOI_ID [every N] [volume NAME strain S] density0_file PATH
//   VORONOI_ID: a 'compute dp3d/radical_cell' (the cells bounded by the objects, as dp3D's);
//   every N: a tessellation every N steps (the densities hold in between);
//   volume NAME strain S: a tessellation each time the volume, the equal-style variable
//     NAME, has changed by S in |ln(V/V_last)| since the last one (dp3D 3.6's rule, with
//     S = 0.005: docs/contact_laws.md); at least one of the two is needed;
//   density0_file: each particle's initial local density (FILE_voronoi_dens).
// Owns the per-atom properties d_dp3d_rho (now) and d_dp3d_rho0 (initial) that pair dp3d's
// large_dens law reads: it creates them (fix ID_STATE property/atom ... ghost yes, unless
// the input declares them) and writes them on owned and ghost atoms. Global vector: [1] mean,
// [2] largest local density at the last tessellation, [3] the step of that tessellation,
// [4] the number of tessellations so far (dp3D's "calls to get_density_voronoi").
FixDp3dLocalDensity::FixDp3dLocalDensity(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), voronoi(nullptr), rho_index(-1), rho0_index(-1), loaded(0),
    last_refresh(-1), volume_var(-1), refresh_strain(0.0), volume_last(0.0), tessellations(0)
{
  if (narg < 4) error->all(FLERR, "fix dp3d/local_density: expected 'VORONOI_ID every N ...'");
  compute_id = arg[3];
  nevery = 0;
  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "every") == 0 && iarg + 1 < narg) {
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "volume") == 0 && iarg + 3 < narg &&
               strcmp(arg[iarg + 2], "strain") == 0) {
      volume_name = arg[iarg + 1];
      if (utils::strmatch(volume_name, "^v_")) volume_name = volume_name.substr(2);
      refresh_strain = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      iarg += 4;
    } else if (strcmp(arg[iarg], "density0_file") == 0 && iarg + 1 < narg) {
      density0_file = arg[iarg + 1];
      iarg += 2;
    } else {
      error->all(FLERR, "fix dp3d/local_density: unknown keyword '{}'", arg[iarg]);
    }
  }
  if (nevery < 0 || (nevery == 0 && volume_name.empty()))
    error->all(FLERR, "fix dp3d/local_density: 'every N' with N > 0 or 'volume NAME strain S' "
               "is required");
  if (!volume_name.empty() && !(refresh_strain > 0.0))
    error->all(FLERR, "fix dp3d/local_density: 'strain S' needs S > 0");
  if (density0_file.empty()) error->all(FLERR, "fix dp3d/local_density: density0_file is required");
  comm_forward = 2;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
}

void FixDp3dLocalDensity::post_constructor()
{
  int flag, cols;
  const bool rho = atom->find_custom("dp3d_rho", flag, cols) >= 0;
  const bool rho0 = atom->find_custom("dp3d_rho0", flag, cols) >= 0;
  if (rho != rho0)
    error->all(FLERR, "fix dp3d/local_density: the input declares one of d_dp3d_rho and "
               "d_dp3d_rho0 only");
  if (!rho)
    modify->add_fix(std::string(id) + "_STATE all property/atom d_dp3d_rho d_dp3d_rho0 ghost yes");
}

int FixDp3dLocalDensity::setmask()
{
  return PRE_FORCE;
}

void FixDp3dLocalDensity::init()
{
  voronoi = modify->get_compute_by_id(compute_id);
  if (!voronoi || strcmp(voronoi->style, "dp3d/radical_cell") != 0)
    error->all(FLERR, "fix dp3d/local_density: '{}' is not a compute dp3d/radical_cell",
               compute_id);
  int flag, cols;
  rho_index = atom->find_custom("dp3d_rho", flag, cols);
  rho0_index = atom->find_custom("dp3d_rho0", flag, cols);
  if (rho_index < 0 || rho0_index < 0)
    error->all(FLERR, "fix dp3d/local_density: its d_dp3d_rho d_dp3d_rho0 are gone");
  if (!volume_name.empty()) {
    volume_var = input->variable->find(volume_name.c_str());
    if (volume_var < 0 || !input->variable->equalstyle(volume_var))
      error->all(FLERR, "fix dp3d/local_density: volume '{}' is not an equal-style variable",
                 volume_name);
  }
}

double FixDp3dLocalDensity::volume_now()
{
  const double v = input->variable->compute_equal(volume_var);
  if (!(v > 0.0)) error->all(FLERR, "fix dp3d/local_density: the volume '{}' is {}",
                             volume_name, v);
  return v;
}

void FixDp3dLocalDensity::read_density0()
{
  double *rho0 = atom->dvector[rho0_index];
  for (int i = 0; i < atom->nlocal; i++) rho0[i] = -1.0;
  FILE *fp = fopen(density0_file.c_str(), "r");
  if (!fp) error->one(FLERR, "fix dp3d/local_density: cannot open {}", density0_file);
  char line[512];
  while (fgets(line, sizeof(line), fp)) {
    long tag;
    double d;
    if (line[0] == '#' || sscanf(line, "%ld %lg", &tag, &d) != 2) continue;
    const int i = atom->map((tagint) tag);
    if (i >= 0 && i < atom->nlocal) rho0[i] = d;
  }
  fclose(fp);
  int missing = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (rho0[i] < 0.0) missing++;
  int all = 0;
  MPI_Allreduce(&missing, &all, 1, MPI_INT, MPI_SUM, world);
  if (all) error->all(FLERR, "fix dp3d/local_density: {} particles have no density in {}", all,
                      density0_file);
  loaded = 1;
}

void FixDp3dLocalDensity::setup_pre_force(int /*vflag*/)
{
  if (!loaded) read_density0();
  refresh();
}

void FixDp3dLocalDensity::pre_force(int /*vflag*/)
{
  bool due = nevery > 0 && update->ntimestep % nevery == 0;
  if (!due && volume_var >= 0) due = std::fabs(std::log(volume_now() / volume_last)) >= refresh_strain;
  if (due) refresh();
}

void FixDp3dLocalDensity::refresh()
{
  if (last_refresh == update->ntimestep) {    // the same positions: ghosts only
    comm->forward_comm(this);
    return;
  }
  if (voronoi->invoked_peratom != update->ntimestep) voronoi->compute_peratom();
  voronoi->invoked_peratom = update->ntimestep;
  double *rho = atom->dvector[rho_index];
  double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    const double v = voronoi->vector_atom[i];
    rho[i] = v > 0.0 ? (4.0 / 3.0) * M_PI * radius[i] * radius[i] * radius[i] / v : 0.0;
  }
  comm->forward_comm(this);
  last_refresh = update->ntimestep;
  tessellations++;
  if (volume_var >= 0) volume_last = volume_now();
}

double FixDp3dLocalDensity::compute_vector(int n)
{
  if (n == 2) return (double) last_refresh;
  if (n == 3) return (double) tessellations;
  const double *rho = atom->dvector[rho_index];
  double local[2] = {0.0, 0.0}, total[2];
  for (int i = 0; i < atom->nlocal; i++) {
    local[0] += rho[i];
    if (rho[i] > local[1]) local[1] = rho[i];
  }
  MPI_Allreduce(&local[0], &total[0], 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local[1], &total[1], 1, MPI_DOUBLE, MPI_MAX, world);
  if (n == 0) return atom->natoms > 0 ? total[0] / (double) atom->natoms : 0.0;
  return total[1];
}

int FixDp3dLocalDensity::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                           int * /*pbc*/)
{
  const double *rho = atom->dvector[rho_index], *rho0 = atom->dvector[rho0_index];
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = rho[list[k]];
    buf[m++] = rho0[list[k]];
  }
  return m;
}

void FixDp3dLocalDensity::unpack_forward_comm(int n, int first, double *buf)
{
  double *rho = atom->dvector[rho_index], *rho0 = atom->dvector[rho0_index];
  int m = 0;
  for (int i = first; i < first + n; i++) {
    rho[i] = buf[m++];
    rho0[i] = buf[m++];
  }
}
