#include "fix_dp3d_object.h"
#include "fix_dp3d_box.h"

#include "per_atom_rows.h"

#include "laws/vec3.h"
#include "pair_dp3d.h"
#include "style_words.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "memory.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

// room for the longest contact history of pair dp3d: every value of laws/contact_state.h
static constexpr int HISTORY_CAPACITY = dp3d::HISTORY_CAPACITY;

// a particle out of contact: no history (a loop of known length, which compiles to a few
// stores instead of a call to memset for each particle and step)
static inline void clear_history(double *h)
{
  for (int k = 0; k < HISTORY_CAPACITY; k++) h[k] = 0.0;
}

// fix ID group dp3d/object plane NX NY NZ R TYPE [rate VX VY VZ VR]
// fix ID group dp3d/object sphere CX CY CZ RS TYPE [rate VX VY VZ VR]
// fix ID group dp3d/object cylinder AX AY AZ RC PX PY PZ TYPE inside|outside
//     [rate VX VY VZ VR] [spin WX WY WZ]
//   any of them: [follow VX VY VZ WX WY WZ] [orbit PX PY PZ WX WY WZ]
//   plane: NX x + NY y + NZ z = R (eq. 65), normal away from the particles; its surface
//     slides at (VX, VY, VZ) R (eq. 67) and (1/R) dR/dt = VR (eq. 66).
//   sphere: centre C, radius RS, particles outside; each centre coordinate follows
//     dC/dt = V C (eq. 68) and (1/RS) dRS/dt = VR.
//   cylinder: unit axis A through P, radius RC, the particles inside or outside;
//     (1/RC) dRC/dt = VR; 'spin' is the angular velocity of irota (eq. 70).
//   'follow V W': a slave (eq. 69) translated rigidly at its master's velocity
//     dD/dt = V exp(W t) per component, so D(t) = V (exp(W t) - 1)/W (V t where W = 0):
//     a master sphere: V = its rates times its centre, W its rates; a master plane: V =
//     VR R n along its normal and (VX, VY, VZ) R across it (eq. 67), W = VR. A sphere's
//     centre, a plane's R (by n.D) and a cylinder's axis point move by D, and the surface
//     moves at dD/dt.
//   'orbit P W': a slave of a cylinder spinning at W (irota, eq. 70) about its axis
//     through P turns rigidly with it: a sphere's centre and a cylinder's axis point (a
//     cylinder parallel to W) rotate about that axis by |W| t, a plane normal to W keeps
//     its place; the surface moves at W x (x - P).
//   Every motion is integrated exactly: X(t) = X(t0) exp(rate (t - t0)).
// 'slip particle|affine': the slip of a particle against the object counts its velocity
//   (particle, the default) or leaves its own tangential velocity out, keeping the affine
//   field's and the surface's (affine, as dp3D 3.6 does against planes, measured:
//   docs/contact_laws.md).
// 'number N': dp3D's number of the object (after the particles), with which the breaks of
// its stiffness bonds are reported (compute dp3d/bond_breaks).
// 'area NAME': the equal-style variable v_NAME is the area A of the stress below (the
//   translator gives the packing's cross-section, or a cylinder's side).
// 'control S SREF G [pid KI KD TAU]' (guide 4.5, stress_ref): after each step VR is set so
//   that the stress [5] goes to S, with the law of fix dp3d/box and the VR of 'rate' as the
//   largest rate; R(t) then integrates the piecewise constant VR exactly.
// 'scale_with ID': R grows as that of fix ID (a plane opposite a controlled one).
// 'opposite ID' (a plane): fix ID is the plane across the packing; [22] is then the length
//   the packing's volume divides by along their normal (below).
// 'rate_factor ID': VR is the VR of 'rate' times the rate multiplier of fix dp3d/box ID
//   (its kin_energy=, ferror=, vmax= or epsilon= control, guide 6), read after each step
//   (ID must be defined before this fix); dp3D 3.6 scales the planes' motion so (measured:
//   the release's crushing, tstress C20epsxdot). Only for an object whose one motion is VR.
// Global vector: [1-3] force of the particles on the object (N), [4] its R (plane) or
// radius (m), [5] normal stress -N/A (Pa, dp3D's sign, compression negative), N the sum of
// the normal forces on it and A the cross-section of the box (plane normal to x, y or z),
// the side 2 pi RC L of a cylinder along a box axis (L the box length), or 4 pi RS^2;
// 0 where A is not defined; [6] number of contacts; [7] N (repulsive > 0), [8] VR now;
// [9-11] a sphere's centre or a cylinder's axis point now (m), 0 for a plane; [12] and
// [13] the contacts loading and unloading plastically (cstatus, guide 5.8); [14] the
// contacts' a summed, [15-20] the sums of plugin_columns.h; [21] the particles' reach
// towards the object over the group now (m): a cylinder's max(distance + radius) from its
// axis; a plane's max(n.x + radius) along its normal n (away from the particles), so that
// the reaches of two opposite planes add up to the particles' extent between them; 0 for
// a sphere; [22] with 'opposite ID' (a plane), the smaller of the two planes' gap and the
// particles' extent between them, [4] + [4] of ID or [21] + [21] of ID (m), 0 without.
// Local array, one row per contact of this rank at the last force computation: particle
// tag, overlap, contact radius a, normal force N (repulsive > 0), |T|, contact status (the
// _tag files of contacts between a tagged particle and an object, guide 5.12), then the
// contact history: tangential (3, on the particle), delta_max, flag, N_1 (the _histc files).
// 'history_file PATH' (rows "tag h_x h_y h_z delta_max flag [N_1]", SI) restores the history of
// the contacts it lists at the first force computation (a restart from _histc).
FixDp3dObject::FixDp3dObject(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), kind(PLANE), size0(0.0), inside(0), t0(0.0), object_type(0), axis(-1),
    pair(nullptr), nhistory(HISTORY_CAPACITY), history(nullptr), nmax_history(0), reduced(0),
    maxlocal(0), area_ivar(-1), controlled(0), target(0.0), sref(1.0), gain(1.0), rate0(0.0),
    pid(0), ki(0.0), kd(0.0), tau(1.0), t_ref(0.0), growth_ref(1.0), control_started(0), leader(nullptr)
{
  slip_affine = 0;
  if (narg < 9) error->all(FLERR, "fix dp3d/object: expected 'plane|sphere|cylinder ...'");
  for (int k = 0; k < 3; k++) vec[k] = point[k] = spin[k] = follow_velocity[k] = follow_rate[k] = 0.0;
  orbiting = 0;
  for (int k = 0; k < 3; k++) orbit_point[k] = orbit_spin[k] = 0.0;
  for (double &r : rate) r = 0.0;
  int iarg = 3;
  auto num = [&](int i) {
    if (i >= narg) error->all(FLERR, "fix dp3d/object: missing value after '{}'", arg[i - 1]);
    return utils::numeric(FLERR, arg[i], false, lmp);
  };
  if (strcmp(arg[iarg], "plane") == 0) kind = PLANE;
  else if (strcmp(arg[iarg], "sphere") == 0) kind = SPHERE;
  else if (strcmp(arg[iarg], "cylinder") == 0) kind = CYLINDER;
  else error->all(FLERR, "fix dp3d/object: unknown object '{}' (plane, sphere, cylinder)",
                  arg[iarg]);
  for (int k = 0; k < 3; k++) vec[k] = num(iarg + 1 + k);
  size0 = num(iarg + 4);
  iarg += 5;
  if (kind == CYLINDER) {
    for (int k = 0; k < 3; k++) point[k] = num(iarg + k);
    iarg += 3;
  }
  object_type = utils::inumeric(FLERR, arg[iarg], false, lmp);
  if (object_type < 1 || object_type > atom->ntypes)
    error->all(FLERR, "fix dp3d/object: TYPE {} is not an atom type", object_type);
  iarg++;
  if (kind == CYLINDER) {
    if (iarg >= narg || (strcmp(arg[iarg], "inside") != 0 && strcmp(arg[iarg], "outside") != 0))
      error->all(FLERR, "fix dp3d/object cylinder: expected 'inside' or 'outside'");
    inside = strcmp(arg[iarg], "inside") == 0;
    iarg++;
  }
  if (kind != SPHERE) {
    const double len = dp3d::len3(vec);
    if (std::fabs(len - 1.0) > 1.0e-6)
      error->all(FLERR, "fix dp3d/object: the normal or axis must be a unit vector (|v| = {})",
                 len);
    for (int k = 0; k < 3; k++) vec[k] /= len;
    for (int k = 0; k < 3; k++)
      if (std::fabs(std::fabs(vec[k]) - 1.0) < 1.0e-12) axis = k;
  }
  if (kind != PLANE && size0 <= 0.0) error->all(FLERR, "fix dp3d/object: radius must be > 0");
  while (iarg < narg) {
    if (strcmp(arg[iarg], "rate") == 0) {
      for (int k = 0; k < 4; k++) rate[k] = num(iarg + 1 + k);
      iarg += 5;
    } else if (strcmp(arg[iarg], "slip") == 0 && iarg + 1 < narg) {
      slip_affine = dp3d::one_of_two(error, "fix dp3d/object", "slip", arg[iarg + 1], "affine",
                                     "particle");
      iarg += 2;
    } else if (strcmp(arg[iarg], "history_file") == 0 && iarg + 1 < narg) {
      history_file = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(arg[iarg], "follow") == 0) {
      for (int k = 0; k < 3; k++) follow_velocity[k] = num(iarg + 1 + k);
      for (int k = 0; k < 3; k++) follow_rate[k] = num(iarg + 4 + k);
      iarg += 7;
    } else if (strcmp(arg[iarg], "orbit") == 0) {
      orbiting = 1;
      for (int k = 0; k < 3; k++) orbit_point[k] = num(iarg + 1 + k);
      for (int k = 0; k < 3; k++) orbit_spin[k] = num(iarg + 4 + k);
      iarg += 7;
    } else if (strcmp(arg[iarg], "number") == 0 && iarg + 1 < narg) {
      // dp3D's number of the object (after the particles), in its bonds' break rows
      dp3d_number = utils::tnumeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "area") == 0 && iarg + 1 < narg) {
      area_variable = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(arg[iarg], "control") == 0) {
      controlled = 1;
      target = num(iarg + 1);
      sref = num(iarg + 2);
      gain = num(iarg + 3);
      if (sref <= 0.0) error->all(FLERR, "fix dp3d/object: control stress scale must be > 0");
      iarg += 4;
    } else if (strcmp(arg[iarg], "pid") == 0) {
      pid = 1;
      ki = num(iarg + 1);
      kd = num(iarg + 2);
      tau = num(iarg + 3);
      if (tau <= 0.0) error->all(FLERR, "fix dp3d/object: pid time constant must be > 0");
      iarg += 4;
    } else if (strcmp(arg[iarg], "opposite") == 0 && iarg + 1 < narg && kind == PLANE) {
      opposite_id = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(arg[iarg], "rate_factor") == 0 && iarg + 1 < narg) {
      factor_box_id = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(arg[iarg], "scale_with") == 0 && iarg + 1 < narg) {
      leader_id = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(arg[iarg], "spin") == 0 && kind == CYLINDER) {
      for (int k = 0; k < 3; k++) spin[k] = num(iarg + 1 + k);
      iarg += 4;
    } else {
      error->all(FLERR, "fix dp3d/object: unknown keyword '{}'", arg[iarg]);
    }
  }
  if (controlled && area_variable.empty())
    error->all(FLERR, "fix dp3d/object: 'control' needs 'area NAME'");
  if (controlled && !leader_id.empty())
    error->all(FLERR, "fix dp3d/object: 'control' and 'scale_with' exclude each other");
  if (controlled && kind == CYLINDER && !inside)
    error->all(FLERR, "fix dp3d/object: 'control' of a cylinder needs the particles inside");
  if (!factor_box_id.empty()) {
    if (controlled || !leader_id.empty() || orbiting)
      error->all(FLERR, "fix dp3d/object: 'rate_factor' excludes 'control', 'scale_with' and "
                 "'orbit'");
    for (int k = 0; k < 3; k++)
      if (rate[k] != 0.0 || spin[k] != 0.0 || follow_velocity[k] != 0.0 || follow_rate[k] != 0.0)
        error->all(FLERR, "fix dp3d/object: 'rate_factor' scales VR only: the object must "
                   "have no other motion");
  }
  rate0 = rate[3];
  vector_flag = 1;
  size_vector = dp3d::columns::object::COUNT;
  global_freq = 1;
  extvector = 0;
  // the object contacts enter Love's stress, eq. (63), with the branch vector from the
  // particle centre to the contact point on the object's surface (docs/contact_laws.md)
  virial_global_flag = 1;
  thermo_virial = 1;
  local_flag = 1;
  size_local_cols = LOCAL_COLUMNS;
  size_local_rows = 0;
  array_local = nullptr;
  for (int k = 0; k < NTOTALS; k++) local[k] = total[k] = 0.0;
  t0 = t_ref = current_time();
  // per-particle contact history travels with the particles between ranks
  maxexchange = HISTORY_CAPACITY;
  object_virial = nullptr;
  nmax_virial = 0;
  virial_step = -1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

FixDp3dObject::~FixDp3dObject()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(history);
  memory->destroy(object_virial);
  memory->destroy(array_local);
}

int FixDp3dObject::setmask()
{
  return (controlled || !factor_box_id.empty()) ? (POST_FORCE | END_OF_STEP) : POST_FORCE;
}

void FixDp3dObject::init()
{
  pair = dynamic_cast<PairDp3d *>(force->pair_match("dp3d", 1));
  if (!pair) error->all(FLERR, "fix dp3d/object needs pair_style dp3d");
  if (pair->history_size() > HISTORY_CAPACITY)
    error->all(FLERR, "fix dp3d/object: pair dp3d keeps {} history values per contact, more "
               "than the {} of this fix", pair->history_size(), HISTORY_CAPACITY);
  const dp3d::HistoryLayout &layout = pair->history_layout();
  bonds_to_planes = layout.has(dp3d::BOND_REFERENCE);
  bond_flag_offset = bonds_to_planes ? layout.offset(dp3d::CONTACT_FLAG) : 0;
  bond_reach = pair->bond_reach_fraction();
  int dim = 0;
  pair_stats = (double *) pair->extract("dp3d_contact_stats", dim);
  if (!area_variable.empty()) {
    area_ivar = input->variable->find(area_variable.c_str());
    if (area_ivar < 0)
      error->all(FLERR, "fix dp3d/object: no variable '{}' for its area", area_variable);
    if (!input->variable->equalstyle(area_ivar))
      error->all(FLERR, "fix dp3d/object: variable '{}' is not equal-style", area_variable);
  }
  if (!factor_box_id.empty()) {
    int box_index = -1, my_index = -1, k = 0;
    for (const auto &fix : modify->get_fix_list()) {
      if (fix->id == factor_box_id) box_index = k;
      if (fix == this) my_index = k;
      k++;
    }
    factor_box = box_index < 0 ? nullptr
                               : dynamic_cast<FixDp3dBox *>(modify->get_fix_list()[box_index]);
    if (!factor_box)
      error->all(FLERR, "fix dp3d/object: 'rate_factor {}' names no fix dp3d/box", factor_box_id);
    if (box_index > my_index)
      error->all(FLERR, "fix dp3d/object: 'rate_factor {}' must be defined before this fix",
                 factor_box_id);
  }
  if (!opposite_id.empty()) {
    opposite = dynamic_cast<FixDp3dObject *>(modify->get_fix_by_id(opposite_id));
    if (!opposite || opposite->kind != PLANE)
      error->all(FLERR, "fix dp3d/object: 'opposite {}' names no plane of fix dp3d/object",
                 opposite_id);
  }
  if (!leader_id.empty()) {
    leader = dynamic_cast<FixDp3dObject *>(modify->get_fix_by_id(leader_id));
    if (!leader) error->all(FLERR, "fix dp3d/object: 'scale_with {}' names no fix dp3d/object",
                            leader_id);
  }
}

void FixDp3dObject::setup(int vflag)
{
  reach_step = -1;    // a run may start from a reset step number
  post_force(vflag);
  // the first step already moves under control; later runs (the driver's chunks) go on
  // from the rate of the last step, so that chunks do not change the trajectory
  if ((controlled || factor_box) && !control_started) end_of_step();
  control_started = 1;
}

void FixDp3dObject::end_of_step()
{
  if (factor_box) {    // the box's rate multiplier, after its own end_of_step
    const double t = current_time();
    growth_ref = growth_at(t);
    t_ref = t;
    rate[3] = rate0 * factor_box->rate_multiplier();
    return;
  }
  // guide 4.5: the stress on this object drives its strain rate (fix dp3d/box's law)
  const double t = current_time();
  const double sigma = stress_now();
  const double vr = pid ? dp3d::pid_strain_rate(target, sigma, sref, rate0, gain, ki, kd, tau,
                                                update->dt, pid_state)
                        : dp3d::proportional_strain_rate(target, sigma, sref, rate0, gain);
  growth_ref = growth_at(t);
  t_ref = t;
  rate[3] = vr;
}

double FixDp3dObject::current_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

double FixDp3dObject::growth_at(double t) const
{
  return growth_ref * std::exp(rate[3] * (t - t_ref));
}

double FixDp3dObject::size_at(double t) const
{
  return size0 * (leader ? leader->growth_at(t) : growth_at(t));
}

// A sphere's centre and a cylinder's axis point at time t, given the displacement of
// its master (eqs. 68-70).
void FixDp3dObject::place_at(double t, const double *disp, double *centre,
                             double *axis_point) const
{
  for (int k = 0; k < 3; k++) {    // eqs. (68)-(69)
    centre[k] = vec[k] * std::exp(rate[k] * (t - t0)) + disp[k];
    axis_point[k] = point[k] + disp[k];
  }
  if (orbiting) {    // eqs. (69)-(70): turned with the spinning master
    double c[3], a[3];
    dp3d::rotate_about(centre, orbit_point, orbit_spin, t - t0, c);
    dp3d::rotate_about(axis_point, orbit_point, orbit_spin, t - t0, a);
    for (int k = 0; k < 3; k++) centre[k] = c[k], axis_point[k] = a[k];
  }
}

void FixDp3dObject::orbit_velocity(const double *xc, double *v) const
{
  const double d[3] = {xc[0] - orbit_point[0], xc[1] - orbit_point[1], xc[2] - orbit_point[2]};
  dp3d::cross3(orbit_spin, d, v);
}

void FixDp3dObject::follow_displacement(double t, double *disp, double *disp_rate) const
{
  for (int k = 0; k < 3; k++) {
    const double s = t - t0, w = follow_rate[k];
    disp[k] = follow_velocity[k] * (w != 0.0 ? std::expm1(w * s) / w : s);
    disp_rate[k] = follow_velocity[k] * std::exp(w * s);
  }
}

dp3d::CellWall FixDp3dObject::cell_wall() const
{
  const double t = current_time();
  double disp[3], disp_rate[3], centre[3], axis_point[3];
  follow_displacement(t, disp, disp_rate);
  place_at(t, disp, centre, axis_point);
  dp3d::CellWall w;
  w.shape = kind == PLANE ? dp3d::CellWall::PLANE
      : kind == SPHERE    ? dp3d::CellWall::SPHERE
                          : dp3d::CellWall::CYLINDER;
  w.size = surface_size(t);
  w.inside = inside != 0;
  for (int k = 0; k < 3; k++) {
    w.vec[k] = vec[k];
    w.point[k] = kind == SPHERE ? centre[k] : axis_point[k];
  }
  return w;
}

double FixDp3dObject::surface_size(double t) const
{
  if (kind != PLANE) return size_at(t);
  double disp[3], disp_rate[3];    // a plane moves by its master's displacement (eq. 69)
  follow_displacement(t, disp, disp_rate);
  return size_at(t) + dp3d::dot3(vec, disp);
}

void FixDp3dObject::reduce_totals()
{
  if (reduced) return;
  MPI_Allreduce(local, total, NTOTALS, MPI_DOUBLE, MPI_SUM, world);
  reduced = 1;
}

double FixDp3dObject::radial_rate() const
{
  return leader ? leader->rate[3] : rate[3];
}

void FixDp3dObject::apply_history_file()
{
  FILE *fp = fopen(history_file.c_str(), "r");
  if (!fp) error->one(FLERR, "fix dp3d/object: cannot open contact history file {}",
                      history_file);
  char line[1024];
  while (fgets(line, sizeof(line), fp)) {
    long tag;
    double v[PairDp3d::BOND_FILE_VALUES] = {0.0};
    const int got = sscanf(line, "%ld %lg %lg %lg %lg %lg %lg %lg %lg %lg %lg %lg", &tag,
                           &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8],
                           &v[9], &v[10]) - 1;
    if (line[0] == '#' || utils::trim(line).empty()) continue;    // the header line
    if (got < PairDp3d::HISTORY_FILE_VALUES - 1)
      error->one(FLERR, "fix dp3d/object: history_file row '{}': expected tag h_x h_y h_z "
                 "delta_max flag [N_1]", utils::trim(line));
    const dp3d::HistoryLayout &layout = pair->history_layout();
    if (layout.has(dp3d::BOND_FORCE) && got < PairDp3d::HISTORY_FILE_VALUES)
      error->one(FLERR, "fix dp3d/object: history_file row '{}' holds {} values; large_dens "
                 "keeps {} (h_x h_y h_z delta_1 flag N_1)", utils::trim(line), got,
                 PairDp3d::HISTORY_FILE_VALUES);
    const int i = atom->map((tagint) tag);
    if (i < 0 || i >= atom->nlocal) continue;    // another rank's particle
    // a stiffness bond with the plane: delta_0 and its rotation after N_1 (BOND_FILE_VALUES)
    layout.from_file_row(v, PairDp3d::BOND_FILE_VALUES, false, history[i]);
  }
  fclose(fp);
  history_file.clear();
}

void FixDp3dObject::post_force(int vflag)
{
  v_init(vflag);
  if (!history_file.empty()) apply_history_file();
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double t = current_time();
  double disp[3], disp_rate[3];    // eq. (69): the master's displacement and its rate
  follow_displacement(t, disp, disp_rate);
  const double size = surface_size(t);
  const double vr = radial_rate();
  double centre[3], axis_point[3];
  place_at(t, disp, centre, axis_point);
  const double dt_history = update->setupflag ? 0.0 : update->dt;
  for (int k = 0; k < NTOTALS; k++) local[k] = 0.0;
  reduced = 0;
  rows.clear();
  // the particles' shares of the stress, on the steps the pair tallies its own
  int dim = 0;
  const bool shares = update->eflag_global == update->ntimestep &&
      pair->extract("dp3d_particle_virial", dim) != nullptr;
  virial_step = -1;
  if (shares) {
    dp3d::zeroed_rows(memory, object_virial, nmax_virial, atom->nmax, nlocal,
                      dp3d::particle_row::COUNT, "dp3d/object:object_virial");
    virial_step = update->ntimestep;
  }
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double rp = radius[i];
    double n_in[3] = {0.0, 0.0, 0.0};    // unit normal from the object to the particle centre
    double delta, rstar, v_obj[3];
    // a stiffness bond with a plane holds while the gap is within the pair's bond reach
    const bool bonded = bonds_to_planes && kind == PLANE &&
        history[i][bond_flag_offset] == PairDp3d::BONDED;
    if (kind == PLANE) {
      const double gap = size - dp3d::dot3(vec, x[i]);
      delta = rp - gap;
      if (delta > 0.0 || bonded)
        for (int k = 0; k < 3; k++) {
          n_in[k] = -vec[k];
          // eqs. (66)-(67): sliding at (VX, VY, VZ) R, moving along the normal at VR R
          v_obj[k] = rate[k] * size + vr * size * vec[k] + disp_rate[k];
        }
      rstar = rp;    // the plane's radius is infinite
    } else if (kind == SPHERE) {
      double d[3];
      for (int k = 0; k < 3; k++) d[k] = x[i][k] - centre[k];
      const double r2 = dp3d::dot3(d, d);
      // far from the surface, by a margin far above rounding: no contact (no square root)
      if (r2 > (rp + size) * (rp + size) * (1.0 + 1e-9)) {
        clear_history(history[i]);
        continue;
      }
      const double r = dp3d::len3(d);
      delta = rp + size - r;
      if (delta > 0.0 && r > 0.0)
        for (int k = 0; k < 3; k++) {
          n_in[k] = d[k] / r;
          v_obj[k] = rate[k] * (centre[k] - disp[k]) + disp_rate[k] + vr * size * n_in[k];
        }
      rstar = rp * size / (rp + size);
    } else {
      double d[3];
      for (int k = 0; k < 3; k++) d[k] = x[i][k] - axis_point[k];
      const double along = dp3d::dot3(d, vec);
      double radial[3];
      for (int k = 0; k < 3; k++) radial[k] = d[k] - along * vec[k];
      // far from the surface, by a margin far above rounding: no contact (no square root)
      const double rho2 = dp3d::dot3(radial, radial);
      const double clear = inside ? size - rp : rp + size;    // rho beyond which: no contact
      if (clear > 0.0 && (inside ? rho2 < clear * clear * (1.0 - 1e-9)
                                 : rho2 > clear * clear * (1.0 + 1e-9))) {
        clear_history(history[i]);
        continue;
      }
      const double rho = dp3d::len3(radial);
      delta = inside ? rp + rho - size : rp + size - rho;
      if (delta > 0.0 && rho > 0.0) {
        const double s = inside ? -1.0 : 1.0;    // inside: pushed towards the axis
        double xc[3], wxr[3];
        for (int k = 0; k < 3; k++) n_in[k] = s * radial[k] / rho;
        // surface velocity at the contact: rotation (eq. 70) and radial growth
        for (int k = 0; k < 3; k++) xc[k] = radial[k] * (size / rho);
        dp3d::cross3(spin, xc, wxr);
        for (int k = 0; k < 3; k++)
          v_obj[k] = wxr[k] + vr * size * radial[k] / rho + disp_rate[k];
      }
      // sphere against a cylinder: dp3D 3.6 takes R* = (1/rp -+ 1/RC)^-1, the cylinder as a
      // sphere of its radius (measured: three spheres in a shrinking cylinder, Storakers's
      // law, docs/contact_laws.md)
      rstar = 1.0 / (1.0 / rp + (inside ? -1.0 : 1.0) / size);
    }
    if (delta <= 0.0 && !bonded) {
      clear_history(history[i]);
      continue;
    }
    if (bonded && delta <= -bond_reach * rp)
      error->one(FLERR, "fix dp3d/object: the bond of particle {} with object {} has opened "
                 "by {:.6g} m, past bond_reach R = {:.6g} m, without breaking (sig_N)",
                 atom->tag[i], id, -delta, bond_reach * rp);
    if (orbiting) {    // eqs. (69)-(70): the surface turns with the spinning master
      double xs[3], w[3];    // the contact point on the object's surface
      for (int k = 0; k < 3; k++) xs[k] = x[i][k] - n_in[k] * (rp - delta);
      orbit_velocity(xs, w);
      for (int k = 0; k < 3; k++) v_obj[k] += w[k];
    }
    if (slip_affine) {    // the particle's own tangential velocity left out of the slip
      const double vn = dp3d::dot3(atom->v[i], n_in);
      for (int k = 0; k < 3; k++) v_obj[k] += atom->v[i][k] - vn * n_in[k];
    }
    double fc[3], tq[3], fdamp[3], a;
    int status;
    dp3d::ContactMotion motion;
    const dp3d::Contact c = dp3d::object_contact(n_in, delta, rstar, rp);
    const double fn = pair->object_contact(i, object_type, c, v_obj, history[i], dt_history, fc,
                                           tq, status, a, fdamp, motion);
    if (motion.bond_fracture) {    // a bond with this object broke (fract_bonds)
      if (dp3d_number <= 0)
        error->one(FLERR, "fix dp3d/object: a bond with it broke; give its dp3D number "
                   "('number N') to report it");
      pair->record_bond_break(atom->tag[i], dp3d_number, motion.bond_fracture);
    }
    double ft[3];
    for (int k = 0; k < 3; k++) ft[k] = fc[k] - fn * n_in[k];
    const double *h = history[i];
    const dp3d::HistoryLayout &hl = pair->history_layout();
    namespace col = dp3d::columns::object_contact;
    double row[LOCAL_COLUMNS];
    row[col::TAG] = (double) atom->tag[i];
    row[col::DELTA] = delta;
    row[col::A] = a;
    row[col::N] = fn;
    row[col::T] = dp3d::len3(ft);
    row[col::STATUS] = (double) status;
    for (int k = 0; k < 3; k++) row[col::H_X + k] = hl.get(h, dp3d::TANGENTIAL_SLIP, k);
    row[col::DELTA_MAX] = hl.get(h, dp3d::LARGEST_OVERLAP);
    row[col::FLAG] = hl.get(h, dp3d::CONTACT_FLAG);
    row[col::N1] = hl.get(h, dp3d::BOND_FORCE);
    for (int k = 0; k < 3; k++) row[col::NORMAL_X + k] = -n_in[k];
    row[col::RSTAR] = rstar;
    rows.insert(rows.end(), row, row + LOCAL_COLUMNS);
    for (int k = 0; k < 3; k++) {
      f[i][k] += fc[k] + fdamp[k];    // the viscous normal damping is not in the stress
      torque[i][k] += tq[k];
      local[k] -= fc[k];
    }
    local[TOTAL_NORMAL_FORCE] += dp3d::dot3(fc, n_in);
    dp3d::tally_contact(local + TOTAL_TALLY, 1.0, c, a, fn, status == PairDp3d::PLASTIC_LOADING,
                        status == PairDp3d::PLASTIC_UNLOADING, motion);
    // Love's branch vector to the contact point on the object's surface, (R - delta) n, as
    // dp3D 3.6's (measured: the release's large_dens run restarted from its own files,
    // docs/contact_laws.md); the torque keeps c.arm_i
    const double lever = rp - delta;
    const double del[3] = {lever * n_in[0], lever * n_in[1], lever * n_in[2]};
    const double vir[6] = {del[0] * fc[0], del[1] * fc[1], del[2] * fc[2],
                           del[0] * fc[1], del[0] * fc[2], del[1] * fc[2]};
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += vir[k];
    if (bonds_to_planes && shares) {    // the stiffness model's split of the stress
      const double flag = history[i][bond_flag_offset];
      const int part = flag == PairDp3d::BONDED ? 1 : flag == PairDp3d::BROKEN ? 2 : 0;
      for (int k = 0; k < 3; k++) pair_stats[dp3d::STAT_BOND_VIRIAL + 3 * part + k] += vir[k];
      pair_stats[dp3d::STAT_ELASTIC_ENERGY] += pair->stiffness_object_energy(fn, row[col::T],
                                                                             rstar, object_type,
                                                                             atom->type[i],
                                                                             flag);
    }
    if (shares) {    // the particle is the contact's only body: the whole term is its share
      namespace row = dp3d::particle_row;
      double *r = object_virial[i];
      const double vir_t[3] = {del[1] * fc[0], del[2] * fc[0], del[2] * fc[1]};
      for (int k = 0; k < 6; k++) r[row::VIRIAL + k] += vir[k];
      for (int k = 0; k < 3; k++) r[row::VIRIAL_TRANSPOSED + k] += vir_t[k];
      // the force error's (tstress C28): the viscous normal damping counts, as dp3D's does
      const double fwhole[3] = {fc[0] + fdamp[0], fc[1] + fdamp[1], fc[2] + fdamp[2]};
      for (int k = 0; k < 3; k++) r[row::NET_FORCE + k] += fwhole[k];
      r[row::LARGEST_FORCE] = std::max(r[row::LARGEST_FORCE], dp3d::len3(fwhole));
    }
  }
  publish_rows();
}

const double *const *FixDp3dObject::particle_virial() const
{
  return virial_step == update->ntimestep ? object_virial : nullptr;
}

FixDp3dObject::ContactRows FixDp3dObject::contact_rows_of_this_step(LAMMPS *lmp, Pair *pair,
                                                                    const char *style)
{
  if (lmp->update->eflag_global != lmp->update->ntimestep)
    lmp->error->all(FLERR, "compute {}: contacts were not tallied on this step", style);
  ContactRows out;
  int dim = 0;
  out.pair = (double **) pair->extract("dp3d_particle_virial", dim);
  if (!out.pair && lmp->atom->nlocal > 0)
    lmp->error->all(FLERR, "compute {} needs 'pair_style dp3d particle_stress yes'", style);
  for (const auto &fix : lmp->modify->get_fix_by_style("^dp3d/object$")) {
    const auto *object = dynamic_cast<FixDp3dObject *>(fix);
    const double *const *rows = object ? object->particle_virial() : nullptr;
    if (rows) out.objects.push_back(rows);
  }
  return out;
}

void FixDp3dObject::publish_rows()
{
  const int n = (int) rows.size() / LOCAL_COLUMNS;
  if (n > maxlocal || !array_local) {
    maxlocal = n > 0 ? n : 1;
    memory->destroy(array_local);
    memory->create(array_local, maxlocal, LOCAL_COLUMNS, "dp3d/object:array_local");
  }
  for (int r = 0; r < n; r++)
    for (int c = 0; c < LOCAL_COLUMNS; c++) array_local[r][c] = rows[LOCAL_COLUMNS * r + c];
  size_local_rows = n;
}

double FixDp3dObject::stress_now()
{
  reduce_totals();
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  const double size = size_at(current_time());
  double area = 0.0;
  if (area_ivar >= 0) area = input->variable->compute_equal(area_ivar);
  else if (kind == PLANE && axis >= 0) area = prd[(axis + 1) % 3] * prd[(axis + 2) % 3];
  else if (kind == CYLINDER && axis >= 0) area = 2.0 * M_PI * size * prd[axis];
  else if (kind == SPHERE) area = 4.0 * M_PI * size * size;
  return area > 0.0 ? -total[TOTAL_NORMAL_FORCE] / area : 0.0;
}

double FixDp3dObject::compute_vector(int n)
{
  namespace col = dp3d::columns::object;
  reduce_totals();
  if (n <= col::FZ) return total[n];
  if (n == col::R) return surface_size(current_time());
  if (n == col::SPAN) return span();
  if (n == col::STRESS) return stress_now();
  const double *tally = total + TOTAL_TALLY;
  if (n == col::CONTACTS) return tally[dp3d::STAT_CONTACTS];
  if (n == col::NORMAL_FORCE) return total[TOTAL_NORMAL_FORCE];
  if (n == col::RADIAL_RATE) return radial_rate();
  if (n == col::PLASTIC_LOADING) return tally[dp3d::STAT_PLASTIC_LOADING];
  if (n == col::PLASTIC_UNLOADING) return tally[dp3d::STAT_PLASTIC_UNLOADING];
  if (n == col::SUM_A) return tally[dp3d::STAT_SUM_A];
  if (n == col::ELASTIC_UNLOADING) return tally[dp3d::STAT_ELASTIC_UNLOADING];
  if (n == col::TENSILE) return tally[dp3d::STAT_TENSILE];
  if (n == col::SLIDING) return tally[dp3d::STAT_SLIDING];
  if (n == col::SUM_A_2RSTAR) return tally[dp3d::STAT_SUM_A_2RSTAR];
  if (n == col::SUM_DELTA_2RSTAR) return tally[dp3d::STAT_SUM_DELTA_2RSTAR];
  if (n == col::SUM_DELTA) return tally[dp3d::STAT_SUM_DELTA];
  if (n == col::PARTICLES_REACH) return particles_reach();
  // a sphere's centre, a cylinder's axis point, 0 for a plane (m)
  if (kind == PLANE) return 0.0;
  const double t = current_time();
  double disp[3], disp_rate[3], centre[3], axis_point[3];
  follow_displacement(t, disp, disp_rate);
  place_at(t, disp, centre, axis_point);
  return kind == SPHERE ? centre[n - col::CENTRE_X] : axis_point[n - col::CENTRE_X];
}

// The particles reach this far towards the object, over the group, all ranks: a cylinder's
// max(distance + radius) from its axis, a plane's max(n.x + radius) along its normal (the
// packing's extent of dp3D's volume, translators/objects.py); 0 for a sphere. Computed
// once a step from the positions of now (the volume's variables read it several times).
double FixDp3dObject::particles_reach()
{
  if (kind == SPHERE) return 0.0;
  if (reach_step == update->ntimestep) return reach_now;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  double reach = -std::numeric_limits<double>::max();
  if (kind == PLANE) {
    for (int i = 0; i < atom->nlocal; i++)
      if (mask[i] & groupbit) reach = std::max(reach, dp3d::dot3(x[i], vec) + radius[i]);
  } else {
    const dp3d::CellWall w = cell_wall();    // the axis where it is now
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double d[3] = {x[i][0] - w.point[0], x[i][1] - w.point[1], x[i][2] - w.point[2]};
      const double along = dp3d::dot3(d, w.vec);
      double d2 = 0.0;
      for (int k = 0; k < 3; k++) d2 += (d[k] - along * w.vec[k]) * (d[k] - along * w.vec[k]);
      // short of the farthest so far by a margin far above rounding: no square root
      const double short_of = reach - radius[i];
      if (short_of > 0.0 && d2 < short_of * short_of * (1.0 - 1e-9)) continue;
      reach = std::max(reach, std::sqrt(d2) + radius[i]);
    }
  }
  double all = reach;
  MPI_Allreduce(&reach, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  reach_step = update->ntimestep;
  reach_now = all;
  return all;
}

// The length between this plane and its opposite one that the volume divides by: the
// smaller of their gap and the particles' extent between them, the two reaches added.
double FixDp3dObject::span()
{
  if (!opposite) return 0.0;
  const double t = current_time();
  const double gap = surface_size(t) + opposite->surface_size(t);
  const double extent = particles_reach() + opposite->particles_reach();
  return std::min(gap, extent);
}

double FixDp3dObject::memory_usage()
{
  return (double) atom->nmax * nhistory * sizeof(double);
}

void FixDp3dObject::grow_arrays(int nmax)
{
  memory->grow(history, nmax, nhistory, "dp3d/object:history");
  for (int i = nmax_history; i < nmax; i++)    // new particles start without contact
    for (int k = 0; k < nhistory; k++) history[i][k] = 0.0;
  nmax_history = nmax;
}

void FixDp3dObject::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < nhistory; k++) history[j][k] = history[i][k];
}

int FixDp3dObject::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < nhistory; k++) buf[k] = history[i][k];
  return nhistory;
}

int FixDp3dObject::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < nhistory; k++) history[nlocal][k] = buf[k];
  return nhistory;
}
