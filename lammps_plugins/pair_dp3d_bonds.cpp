// pair dp3d's kernel for the stiffness bond model (guide 2.12-2.14, eqs. 35-37 and 42;
// laws/bond_stiffness.h): bonded contacts, which hold in tension and resist relative
// rotations until they break, broken bonds, which push only, and contacts never bonded.
// A scene of this model runs this kernel alone (every type pair has the law): the other
// scenes pay nothing for bonds.
#include "pair_dp3d.h"
#include "pair_dp3d_shares.h"

#include "laws/bond_stiffness.h"
#include "laws/contact.h"
#include "laws/geometry.h"
#include "laws/tangential.h"
#include "laws/vec3.h"
#include "per_atom_rows.h"
#include "plugin_columns.h"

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
#include <limits>

using namespace LAMMPS_NS;
using dp3d::CONTACT_FLAG;
using dp3d::TANGENTIAL_SLIP;

namespace {

// what a bond contact gives this step, on particle i
struct BondForces {
  double fn = 0.0;                       // normal force, repulsive > 0
  double ft[3] = {0.0, 0.0, 0.0};        // tangential force
  double moment[3] = {0.0, 0.0, 0.0};    // resisting moment (eqs. 36-37)
  double t = 0.0;                        // |T|
  double a = 0.0;                        // contact radius: 2 R*, as dp3D 3.6 counts it
  bool slides = false;
  int fracture = dp3d::BOND_HOLDS;
};

}    // namespace

// part_hydrostatic: each particle's hydrostatic stress from the normal forces of its
// contacts with particles (laws/bond_stiffness.h; those with objects not measured, left
// out), summed on its owner, and whether its bonds break this step,
// known to the ghosts too; nothing breaks while a run sets up
void PairDp3d::flag_breaking_particles()
{
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  hydrostatic_sum.assign(nall, 0.0);
  particle_breaking.assign(nall, 0.0);
  if (update->setupflag) return;
  const int flag_at = layout.offset(CONTACT_FLAG);
  const int reference = layout.offset(dp3d::BOND_REFERENCE);
  const int nh = nhistory;
  const ContactHistoryTable table = history_table();
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const double *allhist = table.values[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const double *hist = &allhist[nh * jj];
      const double flag = hist[flag_at];
      const int j = jlist[jj] & NEIGHMASK;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dp3d::dot3(del, del);
      const double radsum = radius[i] + radius[j];
      if (rsq == 0.0 || (flag != BONDED && rsq >= radsum * radsum)) continue;
      const dp3d::Contact c = dp3d::pair_contact(del, rsq, radius[i], radius[j]);
      const dp3d::StiffnessBondParams &p = model(type[i], type[j]).bond;
      const double tension = -dp3d::stiffness_normal_force(
          p, c.rstar, c.delta, flag == BONDED, flag == BROKEN,
          bond_reference(p, hist[reference], radsum), only_bonds);
      hydrostatic_sum[i] += dp3d::hydrostatic_share(tension, radius[i], c.delta);
      if (force->newton_pair || j < nlocal)
        hydrostatic_sum[j] += dp3d::hydrostatic_share(tension, radius[j], c.delta);
    }
  }
  if (force->newton_pair) {
    comm_mode = COMM_HYDROSTATIC;
    comm->reverse_comm(this);
  }
  const double density = input->variable->compute_equal(particle_strength_ivar);
  if (!(density > 0.0))
    error->all(FLERR, "pair dp3d particle_strength: the relative density (variable {}) is "
               "{}, not > 0", particle_strength_variable, density);
  for (int i = 0; i < nlocal; i++)
    if (dp3d::particle_hydrostatic_stress(hydrostatic_sum[i], radius[i], density) >=
        model(type[i], type[i]).bond.sig_n)
      particle_breaking[i] = 1.0;
  comm_mode = COMM_BREAKING;
  comm->forward_comm(this);
  comm_mode = COMM_PARTICLE_ROWS;
}

void PairDp3d::eval_bonds_stats(int eflag, int vflag)
{
  clear_tallies();
  if (bond_expansion)
    bond_temperature_rise = input->variable->compute_equal(temperature_ivar) - bond_expansion_t0;
  if (particle_strength_ivar >= 0) flag_breaking_particles();
  if (affine) {
    if (eflag_global) eval_bonds<1, 1>(eflag, vflag);
    else eval_bonds<1, 0>(eflag, vflag);
  } else {
    if (eflag_global) eval_bonds<0, 1>(eflag, vflag);
    else eval_bonds<0, 0>(eflag, vflag);
  }
  if (eflag_global && particle_stress && force->newton_pair) comm->reverse_comm(this);
}

template <int AFFINE, int STATS> void PairDp3d::eval_bonds(int eflag, int /*vflag*/)
{
  const int nh = nhistory;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  // setup() of a run recomputes forces: it must not advance the contact history
  const double dt_history = update->setupflag ? 0.0 : update->dt;
  const int slip = layout.offset(TANGENTIAL_SLIP), flag_at = layout.offset(CONTACT_FLAG);
  const int reference = layout.offset(dp3d::BOND_REFERENCE);
  const int twist_at = layout.offset(dp3d::BOND_TWIST);
  const int bending_at = layout.offset(dp3d::BOND_BENDING);
  const double no_cap = std::numeric_limits<double>::max();

  double grad[3] = {0.0, 0.0, 0.0};
  if (AFFINE || STATS)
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
      double &flag = hist[flag_at];
      const bool bonded = flag == BONDED;
      if (rsq == 0.0 || (!bonded && rsq >= radsum * radsum)) {
        // not touching, and not held by a bond: forgotten (a broken bond too)
        touch[jj] = 0;
        for (int k = 0; k < nh; k++) hist[k] = 0.0;
        continue;
      }
      const double reach = radsum * (1.0 + bond_reach);
      if (bonded && rsq >= reach * reach)
        error->one(FLERR, "pair dp3d: the bond {}-{} has stretched to {:.6g} m between "
                   "centres, past (R_i + R_j)(1 + bond_reach) = {:.6g} m, without breaking "
                   "(sig_N): raise pair_style dp3d bond_reach", tag[i], tag[j],
                   std::sqrt(rsq), reach);
      touch[jj] = 1;
      const int jtype = type[j];
      const dp3d::StiffnessBondParams &p = model(itype, jtype).bond;
      const dp3d::Contact c = dp3d::pair_contact(del, rsq, radi, radius[j]);
      // eq. (35)'s u_n from the overlap when the bond was made; 0 for a contact never bonded
      const double u_n = c.delta - (flag != TOUCHING ? bond_reference(p, hist[reference], radsum)
                                                     : 0.0);
      double vr[3], wr[3], vtr[3];
      for (int k = 0; k < 3; k++) {
        vr[k] = v[i][k] - v[j][k] + (AFFINE ? grad[k] * del[k] : 0.0);
        wr[k] = radi * omega[i][k] + radius[j] * omega[j][k];
      }
      dp3d::slip_velocity(c, vr, wr, true, vtr);
      double *h = &hist[slip];
      const double kt = dp3d::bond_tangential_stiffness(p, c.rstar);
      BondForces out;
      if (bonded) {
        out.a = 2.0 * c.rstar;
        out.fn = dp3d::bond_normal_force(p, c.rstar, u_n);
        const double ut = dp3d::accumulate_slip(h, c.n, vtr, dt_history);
        for (int k = 0; k < 3; k++) out.ft[k] = -kt * h[k];
        out.t = kt * ut;
        if (dt_history > 0.0)
          out.fracture = particle_strength_ivar < 0
              ? dp3d::bond_fracture(p, c.rstar, -out.fn, out.t)
              : particle_breaking[i] != 0.0 || particle_breaking[j] != 0.0
              ? dp3d::BOND_BREAKS_IN_TENSION : dp3d::BOND_HOLDS;
        if (out.fracture != dp3d::BOND_HOLDS) {
          // broken: it pushes only, its tangential spring starts again from zero
          flag = BROKEN;
          if (newton_pair || j < nlocal || tag[i] < tag[j]) {    // each break once
            // part_hydrostatic: the particle that broke it (the lower tag if both did)
            int by = -1;
            if (particle_strength_ivar >= 0)
              by = particle_breaking[j] == 0.0 ||
                  (particle_breaking[i] != 0.0 && tag[i] < tag[j]) ? i : j;
            record_bond_break(MIN(tag[i], tag[j]), MAX(tag[i], tag[j]), out.fracture,
                              by >= 0 ? tag[by] : 0, by >= 0 ? x[by] : nullptr);
          }
          for (int k = 0; k < 3; k++) h[k] = out.ft[k] = 0.0;
          hist[twist_at] = 0.0;
          for (int k = 0; k < 3; k++) hist[bending_at + k] = 0.0;
          out.fn = out.fn > 0.0 ? out.fn : 0.0;
          out.t = 0.0;
        } else {
          double dtheta[3];
          for (int k = 0; k < 3; k++) dtheta[k] = (omega[i][k] - omega[j][k]) * dt_history;
          dp3d::accumulate_rotation(hist[twist_at], &hist[bending_at], c.n, dtheta);
          dp3d::bond_moment(p, c.rstar, hist[twist_at], &hist[bending_at], c.n, true,
                            out.moment);
        }
      } else if (dp3d::unbonded_pushes(u_n, flag == BROKEN, only_bonds)) {
        // a broken bond, or a contact never bonded: the spring pushes, T up to mu N
        out.a = 2.0 * c.rstar;
        out.fn = dp3d::bond_normal_force(p, c.rstar, u_n);
        out.slides = dp3d::mindlin_force(h, c.n, vtr, kt, no_cap, dt_history, p.mu * out.fn,
                                         out.ft, whole_slip);
        out.t = dp3d::len3(out.ft);
      } else {
        // a broken bond pulled past its overlap when made, or with only_bonds a contact
        // never bonded: no force
        for (int k = 0; k < 3; k++) h[k] = 0.0;
      }

      double fsum[3];
      for (int k = 0; k < 3; k++) fsum[k] = out.fn * c.n[k] + out.ft[k];
      double nxft[3];
      dp3d::cross3(c.n, out.ft, nxft);
      for (int k = 0; k < 3; k++) {
        f[i][k] += fsum[k];
        torque[i][k] += -c.arm_i * nxft[k] + out.moment[k];
      }
      if (newton_pair || j < nlocal)
        for (int k = 0; k < 3; k++) {
          f[j][k] -= fsum[k];
          torque[j][k] += -c.arm_j * nxft[k] - out.moment[k];
        }
      if (STATS) {
        const double w = (newton_pair || j < nlocal) ? 1.0 : 0.5;
        if (bonded && out.fracture == dp3d::BOND_HOLDS) contact_stats[dp3d::STAT_BONDS] += w;
        if (flag == BROKEN && u_n > 0.0) contact_stats[dp3d::STAT_BROKEN_BONDS] += w;
        if (out.fn != 0.0 || out.a > 0.0) {
          dp3d::ContactMotion motion;
          motion.slides = out.slides;
          motion.closing_rate = -dp3d::dot3(vr, c.n);
          if (!AFFINE)
            for (int k = 0; k < 3; k++) motion.closing_rate -= grad[k] * del[k] * c.n[k];
          dp3d::tally_contact(contact_stats, w, c, out.a, out.fn, false, false, motion);
        }
        contact_stats[dp3d::STAT_MAX_NR] = MAX(contact_stats[dp3d::STAT_MAX_NR],
                                               std::fabs(out.fn) * MAX(radi, radius[j]));
        if (c.delta > 0.0)
          contact_stats[dp3d::STAT_LENS_VOLUME] += w * dp3d::lens_volume(radi, radius[j], c.r);
        // tstress's split: unbonded (0), bonded (1), broken (2), as dp3D 3.6's C31-C39
        const int part = (bonded && out.fracture == dp3d::BOND_HOLDS) ? 1 : flag == BROKEN ? 2 : 0;
        for (int k = 0; k < 3; k++)
          contact_stats[dp3d::STAT_BOND_VIRIAL + 3 * part + k] += w * del[k] * fsum[k];
        // dp3D 3.6's elastic energy: the normal springs of every contact, the tangential
        // ones of the bonds (measured: chains, along x, along the diagonal, with walls)
        contact_stats[dp3d::STAT_ELASTIC_ENERGY] += w * (0.5 * out.fn * u_n +
            (part == 1 ? 0.5 * out.t * out.t / kt : 0.0));
        if (material_stress || particle_stress) {
          const double no_damping[3] = {0.0, 0.0, 0.0};
          tally_branch_shares(i, j, itype, jtype, nlocal, newton_pair, w, c, del, fsum,
                              no_damping);
        }
      }
      if (evflag) {
        // the elastic energy of the normal spring, 1/2 N u_n
        const double evdwl = eflag ? 0.5 * out.fn * u_n : 0.0;
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fsum[0], fsum[1], fsum[2], del[0],
                     del[1], del[2]);
      }
    }
  }
}

void PairDp3d::record_bond_break(tagint tag_i, tagint tag_j, int mode, tagint particle,
                                  const double *centre)
{
  double at[3] = {0.0, 0.0, 0.0};
  if (centre) {    // a ghost's image brought back into the box
    imageint image = ((imageint) IMGMAX << IMG2BITS) | ((imageint) IMGMAX << IMGBITS) | IMGMAX;
    for (int k = 0; k < 3; k++) at[k] = centre[k];
    domain->remap(at, image);
  }
  const double row[dp3d::columns::bond_break::COUNT] = {
      (double) update->ntimestep, (double) tag_i, (double) tag_j, (double) mode,
      (double) particle, at[0], at[1], at[2]};
  bond_break_rows.insert(bond_break_rows.end(), row, row + dp3d::columns::bond_break::COUNT);
}

template void PairDp3d::eval_bonds<0, 0>(int, int);
template void PairDp3d::eval_bonds<0, 1>(int, int);
template void PairDp3d::eval_bonds<1, 0>(int, int);
template void PairDp3d::eval_bonds<1, 1>(int, int);

// One bond contact's row values for the contact list: N, |T|, a and its status, without
// advancing its history (the kernel's law read back)
void PairDp3d::bond_contact_values(const dp3d::Contact &c, const PairModel &m,
                                   const double *hist, double &fn, double &t, double &a) const
{
  const dp3d::StiffnessBondParams &p = m.bond;
  const double flag = layout.get(hist, CONTACT_FLAG);
  const double u_n = c.delta - (flag != TOUCHING
                                ? bond_reference(p, layout.get(hist, dp3d::BOND_REFERENCE), c.r + c.delta)
                                : 0.0);
  double h[3];
  for (int k = 0; k < 3; k++) h[k] = layout.get(hist, TANGENTIAL_SLIP, k);
  const double kt = dp3d::bond_tangential_stiffness(p, c.rstar);
  fn = t = a = 0.0;
  if (flag == BONDED) {
    fn = dp3d::bond_normal_force(p, c.rstar, u_n);
    t = kt * dp3d::len3(h);
    a = 2.0 * c.rstar;
  } else if (dp3d::unbonded_pushes(u_n, flag == BROKEN, only_bonds)) {
    fn = dp3d::bond_normal_force(p, c.rstar, u_n);
    t = dp3d::mindlin_magnitude(kt, dp3d::len3(h), p.mu * fn);
    a = 2.0 * c.rstar;
  }
}

// A particle against an object in the stiffness model (dp3D 3.6, measured against planes:
// docs/contact_laws.md): an unbonded spring 2 K R* delta, T = 2 K_T R* u_t up to mu N, R* = R
// against a plane and the object's K mixed in; a bond with the object (flag BONDED, made from
// the coordinate file's bond i-j, j the object) pulls and pushes from delta_0, resists the
// particle's rotation (the object turns not) and breaks as a bond between particles does;
// broken, it pushes only from delta_0. force, torque_i: on the particle; returns N.
double PairDp3d::stiffness_object_contact(int i, const PairModel &m, const dp3d::Contact &c,
                                          const double *v_obj, double *hist, double dt_history,
                                          double *force, double *torque_i, int &status,
                                          double &a, double *normal_damping,
                                          dp3d::ContactMotion &motion)
{
  const dp3d::StiffnessBondParams &p = m.bond;
  double &flag = hist[layout.offset(CONTACT_FLAG)];
  double *h = &hist[layout.offset(TANGENTIAL_SLIP)];
  double *bending = &hist[layout.offset(dp3d::BOND_BENDING)];
  double &twist = hist[layout.offset(dp3d::BOND_TWIST)];
  const double u_n = c.delta - (flag != TOUCHING ? hist[layout.offset(dp3d::BOND_REFERENCE)] : 0.0);
  double **v = atom->v, **omega = atom->omega;
  const double radi = atom->radius[i];
  double vr[3], wr[3], vtr[3];
  for (int k = 0; k < 3; k++) {
    vr[k] = v[i][k] - v_obj[k];
    if (affine)
      vr[k] += domain->h_rate[k] / domain->h[k] *
          (atom->x[i][k] - 0.5 * (domain->boxlo[k] + domain->boxhi[k]));
    wr[k] = radi * omega[i][k];
  }
  motion.closing_rate = -dp3d::dot3(vr, c.n);
  motion.slides = false;
  dp3d::slip_velocity(c, vr, wr, true, vtr);
  const double kt = dp3d::bond_tangential_stiffness(p, c.rstar);
  double fn = 0.0, ft[3] = {0.0, 0.0, 0.0}, moment[3] = {0.0, 0.0, 0.0};
  status = HERTZIAN;
  a = 2.0 * c.rstar;    // zave's a/(2 R*) is 1 on every contact of this model (measured)
  if (flag == BONDED) {
    fn = dp3d::bond_normal_force(p, c.rstar, u_n);
    const double ut = dp3d::accumulate_slip(h, c.n, vtr, dt_history);
    for (int k = 0; k < 3; k++) ft[k] = -kt * h[k];
    const int fracture = dt_history > 0.0 ? dp3d::bond_fracture(p, c.rstar, -fn, kt * ut)
                                          : dp3d::BOND_HOLDS;
    if (fracture != dp3d::BOND_HOLDS) {
      flag = BROKEN;
      motion.bond_fracture = fracture;    // fix dp3d/object records it
      for (int k = 0; k < 3; k++) h[k] = ft[k] = bending[k] = 0.0;
      twist = 0.0;
      fn = fn > 0.0 ? fn : 0.0;
    } else {
      double dtheta[3];
      for (int k = 0; k < 3; k++) dtheta[k] = omega[i][k] * dt_history;
      dp3d::accumulate_rotation(twist, bending, c.n, dtheta);
      dp3d::bond_moment(p, c.rstar, twist, bending, c.n, true, moment);
    }
  } else if (dp3d::unbonded_pushes(u_n, flag == BROKEN, only_bonds)) {
    fn = dp3d::bond_normal_force(p, c.rstar, u_n);
    motion.slides = dp3d::mindlin_force(h, c.n, vtr, kt, std::numeric_limits<double>::max(),
                                        dt_history, p.mu * fn, ft, whole_slip);
  } else {
    a = 0.0;
    for (int k = 0; k < 3; k++) h[k] = 0.0;
  }
  double nxft[3];
  dp3d::cross3(c.n, ft, nxft);
  for (int k = 0; k < 3; k++) {
    force[k] = fn * c.n[k] + ft[k];
    torque_i[k] = -c.arm_i * nxft[k] + moment[k];
    normal_damping[k] = 0.0;
  }
  return fn;
}
