#include "pair_dp3d.h"

#include "laws/hertz.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;

PairDp3d::PairDp3d(LAMMPS *lmp) : Pair(lmp), estar(nullptr), maxrad(nullptr), allocated_n(0)
{
  single_enable = 0;
  finitecutflag = 1;
  no_virial_fdotr_compute = 1;    // the virial is tallied per contact (ev_tally_xyz)
}

PairDp3d::~PairDp3d()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(estar);
  }
  delete[] maxrad;
}

void PairDp3d::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(estar, n + 1, n + 1, "pair:estar");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = 0;
      estar[i][j] = 0.0;
    }
  maxrad = new double[n + 1];
  allocated_n = n;
}

void PairDp3d::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "pair_style dp3d takes no arguments, found '{}'", arg[0]);
}

// pair_coeff I J hertz Estar
void PairDp3d::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  if (narg < 4) error->all(FLERR, "pair_coeff for dp3d: expected 'I J hertz Estar'");

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  double estar_one = -1.0;
  int iarg = 2;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "hertz") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_coeff dp3d: 'hertz' needs E*");
      estar_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (estar_one <= 0.0) error->all(FLERR, "pair_coeff dp3d: E* must be > 0");
      iarg += 2;
    } else {
      error->all(FLERR, "pair_coeff dp3d: unknown keyword '{}' (known: hertz)", arg[iarg]);
    }
  }
  if (estar_one < 0.0) error->all(FLERR, "pair_coeff dp3d: a normal law (hertz) is required");

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      estar[i][j] = estar_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

void PairDp3d::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "pair_style dp3d requires atom_style sphere (radius and mass)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair_style dp3d requires ghost velocities: use 'comm_modify vel yes'");

  neighbor->add_request(this, NeighConst::REQ_SIZE);

  // Largest radius of each type, over all ranks, sets the neighbor cutoff.
  const int n = atom->ntypes;
  double *local = new double[n + 1];
  for (int t = 0; t <= n; t++) local[t] = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MAX(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local, maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);
  delete[] local;
}

double PairDp3d::init_one(int i, int j)
{
  if (setflag[i][j] == 0) error->all(FLERR, "pair_coeff dp3d: no coefficients for types {} {}", i, j);
  estar[j][i] = estar[i][j];
  return maxrad[i] + maxrad[j];
}

void PairDp3d::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x;
  double **f = atom->f;
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double radi = radius[i];
    const int itype = type[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radi + radius[j];
      if (rsq >= radsum * radsum || rsq == 0.0) continue;

      const double r = sqrt(rsq);
      const double delta = radsum - r;
      const double rstar = radi * radius[j] / radsum;
      const double es = estar[itype][type[j]];
      const double fn = dp3d::hertz_force(es, rstar, delta);
      const double fpair = fn / r;
      const double fx = delx * fpair, fy = dely * fpair, fz = delz * fpair;

      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
      }
      if (evflag) {
        const double evdwl = eflag ? 0.4 * fn * delta : 0.0;    // elastic energy 2/5 N delta
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, delx, dely, delz);
      }
    }
  }
}
