// pair dp3d's kernel for the sintering mode (guide 2.16-2.17, eqs. 43-50; laws/sintering.h):
// viscous necks that pull the spheres together with the driving force F_s and resist their
// relative motion, normal and tangential, with no elasticity and no rotation. A scene of
// this mode runs this kernel alone (every type pair has the law): the other scenes pay
// nothing for it. Each step it also lists its necks for fix dp3d/viscous_solve, which
// solves for the velocities and the box's rates at which they balance.
#include "pair_dp3d.h"
#include "pair_dp3d_shares.h"

#include "laws/contact.h"
#include "laws/geometry.h"
#include "laws/sintering.h"
#include "laws/vec3.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "neigh_list.h"
#include "update.h"
#include "variable.h"

#include <cmath>

using namespace LAMMPS_NS;
using dp3d::CONTACT_FLAG;

// the temperature of the step, and Delta_b of each type pair at it (eqs. 46-47)
void PairDp3d::update_sinter_temperature()
{
  temperature_now = input->variable->compute_equal(temperature_ivar);
  if (!(temperature_now > 0.0))
    error->all(FLERR, "pair dp3d sinter: the temperature (variable {}) is {} K: the "
               "sintering laws need T > 0 K", temperature_variable, temperature_now);
  const int n = atom->ntypes;
  sinter_mobility.assign((n + 1) * (n + 1), 0.0);
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++)
      if (model(i, j).normal == SINTER)
        sinter_mobility[i * model_stride + j] =
            dp3d::grain_boundary_mobility(model(i, j).sinter, temperature_now);
}

void PairDp3d::eval_sinter_all(int eflag, int vflag)
{
  update_sinter_temperature();
  clear_tallies();
  sinter_list.clear();
  if (affine) {
    if (eflag_global) eval_sinter<1, 1>(eflag, vflag);
    else eval_sinter<1, 0>(eflag, vflag);
  } else {
    if (eflag_global) eval_sinter<0, 1>(eflag, vflag);
    else eval_sinter<0, 0>(eflag, vflag);
  }
  if (eflag_global && particle_stress && force->newton_pair) comm->reverse_comm(this);
}

template <int AFFINE, int STATS> void PairDp3d::eval_sinter(int /*eflag*/, int /*vflag*/)
{
  const int nh = nhistory;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int flag_at = layout.offset(CONTACT_FLAG), neck_at = layout.offset(dp3d::SINTER_NECK);

  double grad[3];
  for (int k = 0; k < 3; k++) grad[k] = domain->h_rate[k] / domain->h[k];

  const ContactHistoryTable table = history_table();
  if (table.nall != nlocal + atom->nghost)
    error->one(FLERR, "pair dp3d: contact history out of step with the neighbor list");

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double radi = radius[i];
    const int itype = type[i];
    int *jlist = list->firstneigh[i];
    int *touch = table.touched[i];
    double *allhist = table.values[i];

    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dp3d::dot3(del, del);
      const double radsum = radi + radius[j];
      double *hist = &allhist[nh * jj];
      if (rsq == 0.0 || rsq >= radsum * radsum) {    // apart: the neck is gone
        touch[jj] = 0;
        for (int k = 0; k < nh; k++) hist[k] = 0.0;
        continue;
      }
      touch[jj] = 1;
      const int jtype = type[j];
      const dp3d::SinterParams &p = model(itype, jtype).sinter;
      const double mobility = sinter_mobility[itype * model_stride + jtype];
      const dp3d::Contact c = dp3d::pair_contact(del, rsq, radi, radius[j]);
      if (hist[flag_at] == 0.0) {    // first seen: its neck of eq. (8)
        hist[flag_at] = 1.0;
        hist[neck_at] = dp3d::sinter_neck_offset(p, c.rstar, c.delta);
      }
      const double a = dp3d::sinter_neck_radius(c.rstar, c.delta, hist[neck_at]);
      double vr[3];
      for (int k = 0; k < 3; k++) vr[k] = v[i][k] - v[j][k] + (AFFINE ? grad[k] * del[k] : 0.0);
      const double vn = dp3d::dot3(vr, c.n);
      // the overlap grows at -vn; without 'affine yes' the box's field still moves the centres
      double closing = -vn;
      if (!AFFINE)
        for (int k = 0; k < 3; k++) closing -= grad[k] * del[k] * c.n[k];
      const double cn = dp3d::sinter_normal_viscosity(a, mobility);
      const double ct = dp3d::sinter_tangential_viscosity(p, c.rstar, a, mobility);
      const double fs = dp3d::sintering_force(p, c.rstar, a);
      const double fn = cn * closing - fs;    // eqs. (43)-(44), repulsive > 0
      double fsum[3];
      for (int k = 0; k < 3; k++) fsum[k] = fn * c.n[k] - ct * (vr[k] - vn * c.n[k]);   // eq. (50)
      for (int k = 0; k < 3; k++) f[i][k] += fsum[k];
      if (newton_pair || j < nlocal)
        for (int k = 0; k < 3; k++) f[j][k] -= fsum[k];
      // the step's necks, for the quasi-static solve (each pair once: its owner, or the rank
      // of the lower tag when newton is off)
      const double w = (newton_pair || j < nlocal) ? 1.0 : 0.5;
      if (newton_pair || j < nlocal || atom->tag[i] < atom->tag[j])
        sinter_list.push_back({i, j, {c.n[0], c.n[1], c.n[2]}, {del[0], del[1], del[2]}, cn,
                               ct, fs});
      if (STATS) {
        dp3d::ContactMotion motion;
        motion.slides = false;
        motion.closing_rate = closing;
        dp3d::tally_contact(contact_stats, w, c, a, fn, false, false, motion);
        // cstatus: small_sinter below a = 0.1 (2 R*) (dp3D 3.6, measured on chains: 0.0999
        // and 0.1001 of R), sinter_equil from a_eq (eq. 49), sinter between
        if (a < 0.2 * c.rstar) contact_stats[dp3d::STAT_SMALL_SINTER] += w;
        else if (fs == 0.0) contact_stats[dp3d::STAT_SINTER_EQUIL] += w;
        contact_stats[dp3d::STAT_MAX_NR] = MAX(contact_stats[dp3d::STAT_MAX_NR],
                                               std::fabs(fn) * MAX(radi, radius[j]));
        contact_stats[dp3d::STAT_LENS_VOLUME] += w * dp3d::lens_volume(radi, radius[j], c.r);
        if (material_stress || particle_stress) {
          const double no_damping[3] = {0.0, 0.0, 0.0};
          tally_branch_shares(i, j, itype, jtype, nlocal, newton_pair, w, c, del, fsum,
                              no_damping);
        }
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fsum[0], fsum[1], fsum[2], del[0],
                     del[1], del[2]);
    }
  }
}

template void PairDp3d::eval_sinter<0, 0>(int, int);
template void PairDp3d::eval_sinter<0, 1>(int, int);
template void PairDp3d::eval_sinter<1, 0>(int, int);
template void PairDp3d::eval_sinter<1, 1>(int, int);

// One sintering contact's values for the contact list, without changing its history: N
// (repulsive > 0), |T| and the neck radius a
void PairDp3d::sinter_contact_values(const dp3d::Contact &c, const PairModel &m,
                                     const double *hist, double closing_rate,
                                     const double *vtr, double &fn, double &t, double &a) const
{
  const dp3d::SinterParams &p = m.sinter;
  const double mobility = dp3d::grain_boundary_mobility(p, temperature_now);
  const double offset = layout.get(hist, CONTACT_FLAG) != 0.0
      ? layout.get(hist, dp3d::SINTER_NECK) : dp3d::sinter_neck_offset(p, c.rstar, c.delta);
  a = dp3d::sinter_neck_radius(c.rstar, c.delta, offset);
  fn = dp3d::sinter_normal_viscosity(a, mobility) * closing_rate -
      dp3d::sintering_force(p, c.rstar, a);
  t = dp3d::sinter_tangential_viscosity(p, c.rstar, a, mobility) * dp3d::len3(vtr);
}
