#include "compute_dp3d_radical_cell.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dp3d_object.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <mpi.h>
#include <utility>

using namespace LAMMPS_NS;

// compute ID group dp3d/radical_cell cutoff RC [extent AXES|none] [box AXES|none]
//     [object FIX_ID]... [plane NX NY NZ C] [cylinder PX PY PZ AX AY AZ R inside|outside]
//     [sphere CX CY CZ R]
//   cutoff RC: neighbours within RC cut a particle's cell (at most the ghost cutoff);
//   extent AXES: along these axes (e.g. 'xy') the cells are bounded by the group's
//     extent at each call, min(x - r) and max(x + r): dp3D 3.6's voro++ container
//     (measured, docs/contact_laws.md; default: the non-periodic axes; 'none');
//   box AXES: the box faces normal to these axes bound the cells (default 'none');
//   object FIX_ID: a fix dp3d/object, a wall where it is at each call;
//   plane / cylinder / sphere: a fixed wall (laws/radical_cell.h: CellWall).
// Per-atom vector: the volume of each particle's cell (0 outside the group). The cell is
// the power cell of the particle (weights r^2) cut by each wall's half-space
// (laws/radical_cell.h); cells that still reach the cutoff are reported once (a warning).
ComputeDp3dRadicalCell::ComputeDp3dRadicalCell(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), cutoff(0.0), nmax(0), volume(nullptr), warned(0)
{
  for (int k = 0; k < 3; k++) {
    extent_axes[k] = domain->periodicity[k] ? 0 : 1;
    box_axes[k] = 0;
  }
  int iarg = 3;
  auto number = [&](int k) { return utils::numeric(FLERR, arg[k], false, lmp); };
  // three numbers from arg[k] on, made a unit vector (a plane's normal, a cylinder's axis);
  // returns their length
  auto unit_vector = [&](int k, double *v, const char *what) {
    for (int a = 0; a < 3; a++) v[a] = number(k + a);
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len <= 0.0) error->all(FLERR, "compute dp3d/radical_cell: {} is zero", what);
    for (int a = 0; a < 3; a++) v[a] /= len;
    return len;
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "cutoff" && iarg + 1 < narg) {
      cutoff = number(iarg + 1);
      iarg += 2;
    } else if ((key == "box" || key == "extent") && iarg + 1 < narg) {
      const std::string axes = arg[iarg + 1];
      int *which = key == "box" ? box_axes : extent_axes;
      for (int k = 0; k < 3; k++) which[k] = 0;
      if (axes != "none")
        for (char ch : axes) {
          if (ch < 'x' || ch > 'z')
            error->all(FLERR, "compute dp3d/radical_cell: {} '{}': expected axes x, y, z or "
                       "'none'", key, axes);
          which[ch - 'x'] = 1;
        }
      iarg += 2;
    } else if (key == "object" && iarg + 1 < narg) {
      object_ids.emplace_back(arg[iarg + 1]);
      iarg += 2;
    } else if (key == "plane" && iarg + 4 < narg) {
      dp3d::CellWall w;
      w.shape = dp3d::CellWall::PLANE;
      w.size = number(iarg + 4) / unit_vector(iarg + 1, w.vec, "the plane's normal");
      fixed_walls.push_back(w);
      iarg += 5;
    } else if (key == "cylinder" && iarg + 8 < narg) {
      dp3d::CellWall w;
      w.shape = dp3d::CellWall::CYLINDER;
      for (int k = 0; k < 3; k++) w.point[k] = number(iarg + 1 + k);
      unit_vector(iarg + 4, w.vec, "the cylinder's axis");
      w.size = number(iarg + 7);
      const std::string side = arg[iarg + 8];
      if (side != "inside" && side != "outside")
        error->all(FLERR, "compute dp3d/radical_cell cylinder: expected inside or outside, "
                   "found '{}'", side);
      w.inside = side == "inside";
      fixed_walls.push_back(w);
      iarg += 9;
    } else if (key == "sphere" && iarg + 4 < narg) {
      dp3d::CellWall w;
      w.shape = dp3d::CellWall::SPHERE;
      for (int k = 0; k < 3; k++) w.point[k] = number(iarg + 1 + k);
      w.size = number(iarg + 4);
      fixed_walls.push_back(w);
      iarg += 5;
    } else {
      error->all(FLERR, "compute dp3d/radical_cell: unknown or incomplete keyword '{}'", key);
    }
  }
  if (cutoff <= 0.0) error->all(FLERR, "compute dp3d/radical_cell: 'cutoff RC' with RC > 0 is required");
  peratom_flag = 1;
  size_peratom_cols = 0;
}

ComputeDp3dRadicalCell::~ComputeDp3dRadicalCell()
{
  memory->destroy(volume);
}

void ComputeDp3dRadicalCell::init()
{
  if (!atom->radius_flag) error->all(FLERR, "compute dp3d/radical_cell needs atom radii");
  const double ghost = comm->get_comm_cutoff();
  if (cutoff > ghost)
    error->all(FLERR, "compute dp3d/radical_cell: cutoff {} exceeds the ghost cutoff {}: "
               "raise it with comm_modify cutoff", cutoff, ghost);
  objects.clear();
  for (const auto &id : object_ids) {
    Fix *f = modify->get_fix_by_id(id);
    if (!f || strcmp(f->style, "dp3d/object") != 0)
      error->all(FLERR, "compute dp3d/radical_cell: '{}' is not a fix dp3d/object", id);
    objects.push_back(dynamic_cast<FixDp3dObject *>(f));
  }
}

// Owned and ghost particles in cubic bins (the shipped headers give no neighbour list with
// a cutoff of our own): a third of the cutoff on a side, so that the bins a cell scans hug
// the sphere of the cutoff; coarser where so many bins would outnumber the particles.
void ComputeDp3dRadicalCell::bin_particles()
{
  double **x = atom->x;
  const int nall = atom->nlocal + atom->nghost;
  double span[3];
  for (int k = 0; k < 3; k++) {
    origin[k] = HUGE_VAL;
    double top = -HUGE_VAL;
    for (int i = 0; i < nall; i++) {
      origin[k] = std::min(origin[k], x[i][k]);
      top = std::max(top, x[i][k]);
    }
    span[k] = nall ? top - origin[k] : 0.0;
  }
  for (reach = 3; reach >= 1; reach--) {
    bin_side = cutoff / reach;
    double total = 1.0;
    for (int k = 0; k < 3; k++) total *= std::floor(span[k] / bin_side) + 1.0;
    if (reach == 1 || total <= 8.0 * nall + 1000.0) break;
  }
  for (int k = 0; k < 3; k++)
    nbins[k] = std::max(1, (int) std::floor(span[k] / bin_side) + 1);
  bin_head.assign((std::size_t) nbins[0] * nbins[1] * nbins[2], -1);
  bin_next.assign(nall, -1);
  for (int i = 0; i < nall; i++) {
    const long b = ((long) bin_coord(x[i], 2) * nbins[1] + bin_coord(x[i], 1)) * nbins[0] +
        bin_coord(x[i], 0);
    bin_next[i] = bin_head[b];
    bin_head[b] = i;
  }
}

int ComputeDp3dRadicalCell::bin_coord(const double *xi, int k) const
{
  return std::min(nbins[k] - 1, std::max(0, (int) std::floor((xi[k] - origin[k]) / bin_side)));
}

void ComputeDp3dRadicalCell::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(volume);
    nmax = atom->nmax;
    memory->create(volume, nmax, "dp3d/radical_cell:volume");
    vector_atom = volume;
  }
  bin_particles();
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nall = atom->nlocal + atom->nghost;
  double rmax_local = 0.0, rmax_all;
  for (int i = 0; i < nall; i++) rmax_local = std::max(rmax_local, radius[i]);
  MPI_Allreduce(&rmax_local, &rmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  std::vector<dp3d::CellWall> walls = fixed_walls;
  for (auto *o : objects) walls.push_back(o->cell_wall());
  // the group's extent: -min(x - r) and max(x + r) on each axis, reduced together
  double extent_local[6], extent[6];
  for (int k = 0; k < 6; k++) extent_local[k] = -std::numeric_limits<double>::max();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      extent_local[k] = std::max(extent_local[k], radius[i] - x[i][k]);
      extent_local[3 + k] = std::max(extent_local[3 + k], x[i][k] + radius[i]);
    }
  }
  MPI_Allreduce(extent_local, extent, 6, MPI_DOUBLE, MPI_MAX, world);

  dp3d::RadicalCell cell;
  std::vector<std::pair<double, int>> near;
  int open = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    volume[i] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
      lo[k] = -cutoff;
      hi[k] = cutoff;
      if (box_axes[k]) {
        lo[k] = std::max(lo[k], domain->boxlo[k] - x[i][k]);
        hi[k] = std::min(hi[k], domain->boxhi[k] - x[i][k]);
      }
      if (extent_axes[k]) {
        lo[k] = std::max(lo[k], -extent[k] - x[i][k]);
        hi[k] = std::min(hi[k], extent[3 + k] - x[i][k]);
      }
    }
    cell.reset(lo, hi);
    double n[3], c;
    for (const auto &w : walls)
      if (w.halfspace(x[i], n, c)) cell.cut(n, c);
    int home[3];
    for (int k = 0; k < 3; k++) home[k] = bin_coord(x[i], k);
    // the squared distance from x_i to the nearest point of bin b's slab on axis k
    auto gap2 = [&](int k, int b) {
      const double lo = origin[k] + b * bin_side, hi = lo + bin_side;
      const double g = x[i][k] < lo ? lo - x[i][k] : (x[i][k] > hi ? x[i][k] - hi : 0.0);
      return g * g;
    };
    // the neighbours at lo2 <= d^2 < hi2 (hi2 at most the cutoff's), sorted by distance
    auto gather = [&](double lo2, double hi2) {
      near.clear();
      for (int bz = std::max(0, home[2] - reach); bz <= std::min(nbins[2] - 1, home[2] + reach);
           bz++) {
        const double gz = gap2(2, bz);
        for (int by = std::max(0, home[1] - reach);
             by <= std::min(nbins[1] - 1, home[1] + reach); by++) {
          const double gyz = gz + gap2(1, by);
          if (gyz >= hi2) continue;
          for (int bx = std::max(0, home[0] - reach);
               bx <= std::min(nbins[0] - 1, home[0] + reach); bx++) {
            if (gyz + gap2(0, bx) >= hi2) continue;    // the bin lies beyond hi
            for (int j = bin_head[((long) bz * nbins[1] + by) * nbins[0] + bx]; j >= 0;
                 j = bin_next[j]) {
              const double d2 = (x[j][0] - x[i][0]) * (x[j][0] - x[i][0]) +
                  (x[j][1] - x[i][1]) * (x[j][1] - x[i][1]) +
                  (x[j][2] - x[i][2]) * (x[j][2] - x[i][2]);
              if (d2 < hi2 && d2 >= lo2 && d2 > 0.0) near.emplace_back(d2, j);
            }
          }
        }
      }
      std::sort(near.begin(), near.end());
    };
    const double ri2 = radius[i] * radius[i];
    double reach2 = cell.max_vertex_sq();
    // the neighbours cut nearest first, until one whose radical plane cannot reach the
    // cell: no farther neighbour's comes closer than (d^2 + ri^2 - rmax^2) / 2d, which
    // grows with d. Returns whether they all could.
    auto cut_in_order = [&]() {
      for (const auto &e : near) {
        if ((e.first + ri2 - rmax_all * rmax_all) / (2.0 * std::sqrt(e.first)) >
            std::sqrt(reach2))
          return false;
        const int j = e.second;
        const double dj[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        cell.cut(dj, 0.5 * (e.first + ri2 - radius[j] * radius[j]));
        reach2 = cell.max_vertex_sq();
        if (cell.empty()) return false;
      }
      return true;
    };
    // first the neighbours within half the cutoff; then, if the cell may still reach
    // farther, those out to where a plane can still cut it, d <= reach + sqrt(reach^2 +
    // rmax^2 - ri^2) (within the cutoff): the same cuts in the same order as all the
    // neighbours within the cutoff sorted, for a tenth of them in a dense packing
    const double inner2 = 0.25 * cutoff * cutoff;
    gather(0.0, inner2);
    if (cut_in_order()) {
      const double r = std::sqrt(reach2);
      const double last = r + std::sqrt(std::max(0.0, reach2 + rmax_all * rmax_all - ri2));
      const double outer2 = std::min(cutoff * cutoff, last * last * (1.0 + 1e-9));
      if (outer2 > inner2) {
        gather(inner2, outer2);
        cut_in_order();
      }
    }
    // a particle beyond the cutoff might still cut the cell
    if ((cutoff * cutoff + ri2 - rmax_all * rmax_all) / (2.0 * cutoff) < std::sqrt(reach2))
      open++;
    volume[i] = cell.empty() ? 0.0 : cell.volume();
  }
  int open_cells = 0;
  MPI_Allreduce(&open, &open_cells, 1, MPI_INT, MPI_SUM, world);
  if (open_cells && !warned && comm->me == 0) {    // their volumes are bounded by the cutoff
    error->warning(FLERR, "compute dp3d/radical_cell: {} cells reach the cutoff {}: raise it "
                   "(and the ghost cutoff), or bound them by walls or the box", open_cells,
                   cutoff);
    warned = 1;
  }
}

double ComputeDp3dRadicalCell::memory_usage()
{
  return (double) nmax * sizeof(double);
}
