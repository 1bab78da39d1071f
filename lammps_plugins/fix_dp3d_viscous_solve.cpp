#include "fix_dp3d_viscous_solve.h"

#include "fix_dp3d_box.h"
#include "pair_dp3d.h"
#include "reset_timestep.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

// a step grows by at most this factor from one step to the next (it shrinks at once)
static constexpr double GROWTH_LIMIT = 1.2;
// each particle feels a drag of this fraction of its necks' mean viscosity against its own
// velocity (relative to the box's affine field): a direction its necks leave free (no
// tangential viscosity, fewer than three necks) keeps a velocity of 0, where the solve would
// otherwise give it any; a particle without necks stays at rest
static constexpr double DRAG_FRACTION = 1.0e-6;
// a neck closes by at most this many times the step's strain (of its centre distance) in a
// step: a new neck (a -> 0, no viscosity, eq. 43's F_s already whole) would close at once
static constexpr double NECK_STEP_LIMIT = 10.0;

FixDp3dViscousSolve::FixDp3dViscousSolve(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), box(nullptr), pair(nullptr), contact_rate(0.0), iterations(0),
    residual(0.0), nmax(0), solution(nullptr), res(nullptr), prec(nullptr), dir(nullptr),
    image(nullptr), block(nullptr), drag(nullptr), comm_array(nullptr), comm_width(3)
{
  if (narg != 9)
    error->all(FLERR, "fix dp3d/viscous_solve: expected 'fix ID group dp3d/viscous_solve "
               "BOX_ID TOL MAXITER STRAIN DT_MIN DT_MAX'");
  box_id = arg[3];
  tol = utils::numeric(FLERR, arg[4], false, lmp);
  maxiter = utils::inumeric(FLERR, arg[5], false, lmp);
  strain_per_step = utils::numeric(FLERR, arg[6], false, lmp);
  dt_min = utils::numeric(FLERR, arg[7], false, lmp);
  dt_max = utils::numeric(FLERR, arg[8], false, lmp);
  if (!(tol > 0.0) || maxiter < 1 || !(strain_per_step > 0.0) || !(dt_min > 0.0) ||
      !(dt_max >= dt_min))
    error->all(FLERR, "fix dp3d/viscous_solve: needs TOL > 0, MAXITER >= 1, STRAIN > 0 and "
               "0 < DT_MIN <= DT_MAX");
  for (int k = 0; k < 3; k++) {
    rate[k] = 0.0;
    controlled[k] = false;
    unknown_of[k] = -1;
    box_diagonal[k] = 0.0;
  }
  comm_forward = 3;
  comm_reverse = 6;
  time_integrate = 1;
  vector_flag = 1;
  size_vector = 3;    // iterations of the last solve, its relative residual, the necks' rate
  global_freq = 1;
  extvector = 0;
}

FixDp3dViscousSolve::~FixDp3dViscousSolve()
{
  free_arrays();
}

void FixDp3dViscousSolve::free_arrays()
{
  for (double ***a : {&solution, &res, &prec, &dir, &image, &block}) memory->destroy(*a);
  memory->destroy(drag);
}

int FixDp3dViscousSolve::setmask()
{
  return INITIAL_INTEGRATE | POST_FORCE | END_OF_STEP;
}

void FixDp3dViscousSolve::init()
{
  pair = dynamic_cast<PairDp3d *>(force->pair_match("^dp3d", 0));
  if (!pair || !pair->sintering())
    error->all(FLERR, "fix dp3d/viscous_solve needs pair_style dp3d with the sinter law");
  box = dynamic_cast<FixDp3dBox *>(modify->get_fix_by_id(box_id));
  if (!box) error->all(FLERR, "fix dp3d/viscous_solve: {} is not a fix dp3d/box", box_id);
  // the box's unknowns: one rate per stress-controlled axis, or one for the three axes of a
  // pressure target (the mean stress); unknown_of[k]: the unknown that sets axis k's rate
  for (int k = 0; k < 3; k++) {
    controlled[k] = box->pressure_target() ? k == 0 : box->stress_axis(k);
    unknown_of[k] = box->pressure_target() ? 0 : controlled[k] ? k : -1;
  }
  if (force->newton_pair == 0)
    error->all(FLERR, "fix dp3d/viscous_solve needs newton on");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "fix dp3d/viscous_solve does not support run_style respa");
}

void FixDp3dViscousSolve::grow()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  free_arrays();
  memory->create(drag, nmax, "viscous_solve:drag");
  memory->create(solution, nmax, 3, "viscous_solve:solution");
  memory->create(res, nmax, 3, "viscous_solve:res");
  memory->create(prec, nmax, 3, "viscous_solve:prec");
  memory->create(dir, nmax, 3, "viscous_solve:dir");
  memory->create(image, nmax, 6, "viscous_solve:image");
  memory->create(block, nmax, 6, "viscous_solve:block");
}

void FixDp3dViscousSolve::setup(int /*vflag*/)
{
  solve();
}

// the particles move at their solved velocities (the box's affine field moves them too:
// fix dp3d/box, after this)
void FixDp3dViscousSolve::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v;
  int *mask = atom->mask;
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) x[i][k] += dt * v[i][k];
}

void FixDp3dViscousSolve::post_force(int /*vflag*/)
{
  solve();
}

// The image of the direction (p, pe) by the Hessian of the necks' dissipation: per neck,
// w = p_i - p_j + sum_k pe_k l_k e_k over the controlled axes, g = c_n (w.n) n + c_t (w -
// (w.n) n) on i, -g on j, g_k l_k on axis k
void FixDp3dViscousSolve::apply(double **p, const double *pe, double **out, double *oute)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  comm_array = p;
  comm_width = 3;
  comm->forward_comm(this);
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 6; k++) out[i][k] = 0.0;
  double local_e[3] = {0.0, 0.0, 0.0};
  const auto &necks = pair->sinter_contacts();
  for (std::size_t q = 0; q < necks.size(); q++) {
    const dp3d::SinterContact &c = necks[q];
    const double cn = normal_viscosity[q];
    double w[3];
    for (int k = 0; k < 3; k++)
      w[k] = p[c.i][k] - p[c.j][k] + (unknown_of[k] >= 0 ? pe[unknown_of[k]] * c.l[k] : 0.0);
    const double wn = w[0] * c.n[0] + w[1] * c.n[1] + w[2] * c.n[2];
    double g[3];
    for (int k = 0; k < 3; k++) g[k] = cn * wn * c.n[k] + c.ct * (w[k] - wn * c.n[k]);
    for (int k = 0; k < 3; k++) {
      out[c.i][k] += g[k];
      out[c.j][k] -= g[k];
      if (unknown_of[k] >= 0) local_e[unknown_of[k]] += g[k] * c.l[k];
    }
  }
  comm_array = out;
  comm_width = 3;
  comm->reverse_comm(this);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) out[i][k] += drag[i] * p[i][k];
  MPI_Allreduce(local_e, oute, 3, MPI_DOUBLE, MPI_SUM, world);
}

double FixDp3dViscousSolve::dot(double **a, const double *ae, double **b, const double *be) const
{
  double local = 0.0, all = 0.0;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) local += a[i][k] * b[i][k];
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < 3; k++)
    if (controlled[k]) all += ae[k] * be[k];
  return all;
}

// z = M^-1 r: each particle's 3x3 block of its necks, inverted (block holds the inverse),
// each controlled axis its diagonal term
void FixDp3dViscousSolve::precondition(double **r, const double *re, double **z, double *ze) const
{
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *b = block[i];
    if (!(mask[i] & groupbit)) {
      z[i][0] = z[i][1] = z[i][2] = 0.0;
      continue;
    }
    z[i][0] = b[0] * r[i][0] + b[3] * r[i][1] + b[4] * r[i][2];
    z[i][1] = b[3] * r[i][0] + b[1] * r[i][1] + b[5] * r[i][2];
    z[i][2] = b[4] * r[i][0] + b[5] * r[i][1] + b[2] * r[i][2];
  }
  for (int k = 0; k < 3; k++)
    ze[k] = controlled[k] && box_diagonal[k] > 0.0 ? re[k] / box_diagonal[k] : 0.0;
}

// The step's solve: the velocities and controlled rates at which the necks balance every
// particle and the controlled stresses reach their targets
void FixDp3dViscousSolve::solve()
{
  grow();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **v = atom->v;
  int *mask = atom->mask;
  const auto &necks = pair->sinter_contacts();
  const double volume = domain->prd[0] * domain->prd[1] * domain->prd[2];
  double fixed[3];
  for (int k = 0; k < 3; k++) fixed[k] = unknown_of[k] >= 0 ? 0.0 : box->strain_rate(k);

  // the right-hand side: the driving forces F_s, and the fixed axes' affine field, on the
  // particles; V target_k - sum F_s n_k l_k (less the fixed field's) on the controlled
  // axes. The blocks of the preconditioner, summed over each particle's necks.
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 6; k++) image[i][k] = block[i][k] = 0.0;
  // each neck's normal viscosity, at least what holds its closing to NECK_STEP_LIMIT step
  // strains a step under its own F_s
  const double dt = update->dt;
  normal_viscosity.resize(necks.size());
  for (std::size_t q = 0; q < necks.size(); q++) {
    const dp3d::SinterContact &c = necks[q];
    const double r = std::sqrt(c.l[0] * c.l[0] + c.l[1] * c.l[1] + c.l[2] * c.l[2]);
    normal_viscosity[q] = std::max(c.cn, c.fs * dt / (NECK_STEP_LIMIT * strain_per_step * r));
  }
  double local_e[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (std::size_t q = 0; q < necks.size(); q++) {
    const dp3d::SinterContact &c = necks[q];
    const double cn = normal_viscosity[q];
    double w[3];
    for (int k = 0; k < 3; k++) w[k] = fixed[k] * c.l[k];
    const double wn = w[0] * c.n[0] + w[1] * c.n[1] + w[2] * c.n[2];
    double g[3];
    for (int k = 0; k < 3; k++)
      g[k] = c.fs * c.n[k] + cn * wn * c.n[k] + c.ct * (w[k] - wn * c.n[k]);
    for (int k = 0; k < 3; k++) {
      image[c.i][k] -= g[k];
      image[c.j][k] += g[k];
      const int u = unknown_of[k];
      if (u < 0) continue;
      local_e[u] -= g[k] * c.l[k];
      // the unknown's diagonal term: d(sum g_k l_k)/d(rate), over the axes it sets
      for (int m = 0; m < 3; m++)
        if (unknown_of[m] == u)
          local_e[3 + u] += (cn * c.n[k] * c.n[m] + c.ct * ((k == m) - c.n[k] * c.n[m])) *
              c.l[k] * c.l[m];
    }
    const double d = cn - c.ct;
    const double b[6] = {d * c.n[0] * c.n[0] + c.ct, d * c.n[1] * c.n[1] + c.ct,
                         d * c.n[2] * c.n[2] + c.ct, d * c.n[0] * c.n[1],
                         d * c.n[0] * c.n[2], d * c.n[1] * c.n[2]};
    for (int k = 0; k < 6; k++) {
      block[c.i][k] += b[k];
      block[c.j][k] += b[k];
    }
  }
  comm_array = image;
  comm_width = 3;
  comm->reverse_comm(this);
  comm_array = block;
  comm_width = 6;
  comm->reverse_comm(this);
  double sums_e[6];
  MPI_Allreduce(local_e, sums_e, 6, MPI_DOUBLE, MPI_SUM, world);
  double rhs_e[3], stress_scale[3];
  for (int k = 0; k < 3; k++) {
    // the target of each unknown (times V): its axis's stress, or under a pressure target
    // P the three stresses' sum, -3 P
    const double target = box->pressure_target() ? -3.0 * box->stress_target(0)
                                                 : box->stress_target(k);
    rhs_e[k] = controlled[k] ? volume * target + sums_e[k] : 0.0;
    box_diagonal[k] = sums_e[3 + k];
    // the stresses in play on the axis (times V): the necks' driving one and the target's
    stress_scale[k] = std::fabs(sums_e[k]) + volume * std::fabs(target);
  }
  // converged: the relative residual below TOL, and each controlled stress within TOL of
  // the stresses in play on its axis
  auto converged = [&](const double *r) {
    if (residual > tol) return false;
    for (int k = 0; k < 3; k++)
      if (controlled[k] && box_diagonal[k] > 0.0 && std::fabs(r[k]) > tol * stress_scale[k])
        return false;
    return true;
  };
  // invert each particle's block (symmetric 3x3, with its drag)
  for (int i = 0; i < nlocal; i++) {
    double *b = block[i];
    drag[i] = (mask[i] & groupbit) ? DRAG_FRACTION * (b[0] + b[1] + b[2]) / 3.0 : 0.0;
    const double eps = drag[i];
    const double a00 = b[0] + eps, a11 = b[1] + eps, a22 = b[2] + eps;
    const double a01 = b[3], a02 = b[4], a12 = b[5];
    const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22,
                 c02 = a01 * a12 - a02 * a11, c11 = a00 * a22 - a02 * a02,
                 c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    const double det = a00 * c00 + a01 * c01 + a02 * c02;
    if (!(det > 0.0) || !(mask[i] & groupbit)) {
      for (int k = 0; k < 6; k++) b[k] = 0.0;
      continue;
    }
    b[0] = c00 / det;
    b[1] = c11 / det;
    b[2] = c22 / det;
    b[3] = c01 / det;
    b[4] = c02 / det;
    b[5] = c12 / det;
  }
  // the right-hand side moves to res (image is needed by apply)
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) res[i][k] = image[i][k];

  // conjugate gradients from the last step's solution (the particles' velocities, the rates)
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) solution[i][k] = (mask[i] & groupbit) ? v[i][k] : 0.0;
  double x_e[3], r_e[3], z_e[3], p_e[3], q_e[3];
  for (int k = 0; k < 3; k++) x_e[k] = controlled[k] ? rate[k] : 0.0;    // rate[0]: pressure's
  const double rhs_norm = std::sqrt(std::max(0.0, [&] {
    precondition(res, rhs_e, prec, z_e);
    return dot(res, rhs_e, prec, z_e);
  }()));
  apply(solution, x_e, image, q_e);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) res[i][k] -= image[i][k];
  for (int k = 0; k < 3; k++) r_e[k] = rhs_e[k] - q_e[k];
  precondition(res, r_e, prec, z_e);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) dir[i][k] = prec[i][k];
  for (int k = 0; k < 3; k++) p_e[k] = z_e[k];
  double rz = dot(res, r_e, prec, z_e);
  iterations = 0;
  residual = rhs_norm > 0.0 ? std::sqrt(std::max(0.0, rz)) / rhs_norm : 0.0;
  while (iterations < maxiter && !converged(r_e)) {
    apply(dir, p_e, image, q_e);
    const double pq = dot(dir, p_e, image, q_e);
    if (!(pq > 0.0)) break;
    const double alpha = rz / pq;
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) {
        solution[i][k] += alpha * dir[i][k];
        res[i][k] -= alpha * image[i][k];
      }
    for (int k = 0; k < 3; k++) {
      x_e[k] += alpha * p_e[k];
      r_e[k] -= alpha * q_e[k];
    }
    precondition(res, r_e, prec, z_e);
    const double rz_next = dot(res, r_e, prec, z_e);
    const double beta = rz_next / rz;
    rz = rz_next;
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) dir[i][k] = prec[i][k] + beta * dir[i][k];
    for (int k = 0; k < 3; k++) p_e[k] = z_e[k] + beta * p_e[k];
    iterations++;
    residual = rhs_norm > 0.0 ? std::sqrt(std::max(0.0, rz)) / rhs_norm : 0.0;
  }
  // the packing's rigid translation is free in a periodic box: its mean velocity is set to 0
  double local_mean[4] = {0.0, 0.0, 0.0, 0.0}, mean[4];
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      for (int k = 0; k < 3; k++) local_mean[k] += solution[i][k];
      local_mean[3] += 1.0;
    }
  MPI_Allreduce(local_mean, mean, 4, MPI_DOUBLE, MPI_SUM, world);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) v[i][k] = solution[i][k] - (mean[3] > 0.0 ? mean[k] / mean[3] : 0.0);
  for (int k = 0; k < 3; k++)
    rate[k] = unknown_of[k] >= 0 ? x_e[unknown_of[k]] : box->strain_rate(k);

  // the stress is that of the solved motion: the pair's virial of this step (computed with
  // the last step's velocities) is replaced by the necks' at the solution
  comm_array = v;
  comm_width = 3;
  comm->forward_comm(this);
  if (pair->vflag_global) {
    double virial[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (std::size_t q = 0; q < necks.size(); q++) {
      const dp3d::SinterContact &c = necks[q];
      double w[3];
      for (int k = 0; k < 3; k++) w[k] = v[c.i][k] - v[c.j][k] + rate[k] * c.l[k];
      const double wn = w[0] * c.n[0] + w[1] * c.n[1] + w[2] * c.n[2];
      double f[3];
      for (int k = 0; k < 3; k++)
        f[k] = -normal_viscosity[q] * wn * c.n[k] - c.ct * (w[k] - wn * c.n[k]) -
            c.fs * c.n[k];
      virial[0] += c.l[0] * f[0];
      virial[1] += c.l[1] * f[1];
      virial[2] += c.l[2] * f[2];
      virial[3] += c.l[0] * f[1];
      virial[4] += c.l[0] * f[2];
      virial[5] += c.l[1] * f[2];
    }
    for (int k = 0; k < 6; k++) pair->virial[k] = virial[k];
  }

  // the necks' strain rates at the solution, for the next step
  double local_rate[2] = {0.0, 0.0}, all_rate[2];
  for (const dp3d::SinterContact &c : necks) {
    double closing = 0.0, r2 = 0.0;
    for (int k = 0; k < 3; k++) {
      closing -= (v[c.i][k] - v[c.j][k] + rate[k] * c.l[k]) * c.n[k];
      r2 += c.l[k] * c.l[k];
    }
    local_rate[0] += closing * closing / r2;
    local_rate[1] += 1.0;
  }
  MPI_Allreduce(local_rate, all_rate, 2, MPI_DOUBLE, MPI_SUM, world);
  contact_rate = all_rate[1] > 0.0 ? std::sqrt(all_rate[0] / all_rate[1]) : 0.0;
}

void FixDp3dViscousSolve::end_of_step()
{
  double fastest = contact_rate;
  for (int k = 0; k < 3; k++) fastest = std::max(fastest, std::fabs(rate[k]));
  const double dt = update->dt;
  double next = fastest > 0.0 ? strain_per_step / fastest : dt_max;
  next = std::max(dt_min, std::min({next, dt * GROWTH_LIMIT, dt_max}));
  if (next != dt) dp3d::reset_timestep(lmp, next);
}

double FixDp3dViscousSolve::compute_vector(int n)
{
  if (n == 0) return iterations;
  if (n == 1) return residual;
  return contact_rate;
}

int FixDp3dViscousSolve::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                           int * /*pbc*/)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) buf[m++] = comm_array[list[i]][k];
  return m;
}

void FixDp3dViscousSolve::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < 3; k++) comm_array[i][k] = buf[m++];
}

int FixDp3dViscousSolve::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < comm_width; k++) buf[m++] = comm_array[i][k];
  return m;
}

void FixDp3dViscousSolve::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < comm_width; k++) comm_array[list[i]][k] += buf[m++];
}
