#include "pair_dp3d.h"
#include "pair_dp3d_shares.h"

#include "laws/adhesion.h"
#include "laws/coated.h"
#include "laws/contact.h"
#include "laws/geometry.h"
#include "laws/hertz.h"
#include "laws/linear.h"
#include "laws/plastic.h"
#include "laws/large_dens.h"
#include "laws/tangential.h"
#include "laws/viscoplastic.h"
#include "style_words.h"
#include "laws/vec3.h"
#include "neigh_history_view.h"
#include "per_atom_rows.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mpi.h>


using namespace LAMMPS_NS;

static const char HISTORY_ID[] = "NEIGH_HISTORY_DP3D";
static const char DUMMY_ID[] = "NEIGH_HISTORY_DP3D_DUMMY";
static const char BOND_REACH_ID[] = "DP3D_BOND_REACH";
// The history per contact is what the scene's laws declare (laws/contact_state.h): the
// tangential slip delta_t of Mindlin, shear and Coulomb; delta_max and the flag of plastic
// contacts (1 plastic, 2 snapped off) and coated ones (1 on branch 2, Fig. 30); large_dens's
// delta_1, bond flag (1 bonded, 2 broken) and N_1 (eqs. 14, 19).
using dp3d::TANGENTIAL_SLIP;
using dp3d::LARGEST_OVERLAP;
using dp3d::CONTACT_FLAG;
using dp3d::BOND_FORCE;

PairDp3d::PairDp3d(LAMMPS *lmp) :
    Pair(lmp), model_stride(0), rho_index(-1), rho0_index(-1),
    maxrad(nullptr), scene_normal(HERTZ), scene_tangential(NO_FRICTION), affine(0),
    no_elasticity(0), prefactor_storakers(0), rot_elast_only(0), material_stress(0), particle_stress(0), nmax_particle(0),
    particle_virial(nullptr), nhistory(0), fix_history(nullptr),
    history_pending(false), chi_warned(false), temperature_ivar(-1), temperature_now(0.0),
    only_bonds(0), bond_expansion(0), bond_expansion_t0(0.0), bond_temperature_rise(0.0),
    particle_strength_ivar(-1), comm_mode(COMM_PARTICLE_ROWS)
{
  for (double &v : contact_stats) v = 0.0;
  bond_reach = 0.1;
  single_enable = 0;
  finitecutflag = 1;
  damping_safe_dt = 0.0;
  no_virial_fdotr_compute = 1;    // the virial is tallied per contact (ev_tally_xyz)
  // Placeholder that keeps the history fix at the place of the pair in the fix list;
  // replaced by NEIGH_HISTORY in init_style() when a tangential law needs history.
  modify->add_fix(std::string(DUMMY_ID) + " all DUMMY");
}

PairDp3d::~PairDp3d()
{
  if (copymode) return;
  if (modify->get_fix_by_id(HISTORY_ID)) modify->delete_fix(HISTORY_ID);
  if (modify->get_fix_by_id(DUMMY_ID)) modify->delete_fix(DUMMY_ID);
  if (modify->get_fix_by_id(BOND_REACH_ID)) modify->delete_fix(BOND_REACH_ID);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  delete[] maxrad;
  memory->destroy(particle_virial);
}

void PairDp3d::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  models.assign((n + 1) * (n + 1), PairModel());
  model_stride = n + 1;
  maxrad = new double[n + 1];
  material_virial.assign(6 * (n + 1), 0.0);
}

// pair_style dp3d [affine yes|no] [no_elasticity yes|no] [prefactor printed|storakers]
//     [history_file PATH] [rot_elast_only yes|no] [material_stress yes|no]
//     [particle_stress yes|no] [slip whole|elastic] [kernel specialised|generic]
//     [viscous_damping D] [bond_reach F] [temperature v_NAME] [only_bonds yes|no]
//     [particle_strength v_NAME]
void PairDp3d::settings(int narg, char **arg)
{
  only_bonds = bond_expansion = 0;
  particle_strength_variable.clear();
  affine = no_elasticity = prefactor_storakers = rot_elast_only = material_stress = 0;
  whole_slip = 0;
  damping_safe_dt = 0.0;
  bond_friction_limit = 1;
  generic_kernel = 0;
  particle_stress = 0;
  bond_reach = 0.1;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "affine") == 0 && iarg + 1 < narg) {
      affine = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "no_elasticity") == 0 && iarg + 1 < narg) {
      no_elasticity = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "rot_elast_only") == 0 && iarg + 1 < narg) {
      rot_elast_only = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "particle_stress") == 0 && iarg + 1 < narg) {
      particle_stress = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      comm_reverse = particle_stress ? dp3d::particle_row::COUNT : 0;
      iarg += 2;
    } else if (strcmp(arg[iarg], "only_bonds") == 0 && iarg + 1 < narg) {
      only_bonds = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "bond_expansion") == 0 && iarg + 1 < narg) {
      // T_expansion of the bonds: T0 (K), the temperature their delta_0 holds at
      bond_expansion = 1;
      bond_expansion_t0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "particle_strength") == 0 && iarg + 1 < narg) {
      // part_hydrostatic: the relative density, an equal-style variable read every step
      if (strncmp(arg[iarg + 1], "v_", 2) != 0)
        error->all(FLERR, "pair_style dp3d: particle_strength takes v_NAME, not '{}'",
                   arg[iarg + 1]);
      particle_strength_variable = arg[iarg + 1] + 2;
      iarg += 2;
    } else if (strcmp(arg[iarg], "material_stress") == 0 && iarg + 1 < narg) {
      material_stress = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "slip") == 0 && iarg + 1 < narg) {
      // what delta_t keeps while sliding (laws/tangential.h): the whole slip, as dp3D 3.6
      // (measured), or its elastic part (the default)
      whole_slip = dp3d::one_of_two(error, "pair_style dp3d", "slip", arg[iarg + 1], "whole",
                                    "elastic");
      iarg += 2;
    } else if (strcmp(arg[iarg], "large_dens_friction") == 0 && iarg + 1 < narg) {
      // the Coulomb limit of an unbroken large_dens bond below delta_1: mu N1, the largest
      // plastic force, as dp3D 3.6 (measured: docs/contact_laws.md), or mu N (eq. 4)
      bond_friction_limit = dp3d::one_of_two(error, "pair_style dp3d", "large_dens_friction",
                                             arg[iarg + 1], "n1", "n");
      iarg += 2;
    } else if (strcmp(arg[iarg], "kernel") == 0 && iarg + 1 < narg) {
      // generic: the kernel that chooses the normal law per contact, also for the hot paths
      // that have their own (to compare them: tests/test_contact_laws.py)
      generic_kernel = dp3d::one_of_two(error, "pair_style dp3d", "kernel", arg[iarg + 1],
                                        "generic", "specialised");
      iarg += 2;
    } else if (strcmp(arg[iarg], "viscous_damping") == 0 && iarg + 1 < narg) {
      // dp3D's viscous contact damping, D = damping x safe_dt (laws/viscous_damping.h)
      damping_safe_dt = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (damping_safe_dt < 0.0)
        error->all(FLERR, "pair_style dp3d: viscous_damping must be >= 0, not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "bond_reach") == 0 && iarg + 1 < narg) {
      // how far apart a bond may hold, as a fraction of R_i + R_j (the neighbor cutoff)
      bond_reach = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (bond_reach < 0.0)
        error->all(FLERR, "pair_style dp3d: bond_reach must be >= 0, not {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "temperature") == 0 && iarg + 1 < narg) {
      // the sintering laws' temperature (K): an equal-style variable, read every step
      if (strncmp(arg[iarg + 1], "v_", 2) != 0)
        error->all(FLERR, "pair_style dp3d: temperature takes v_NAME, not '{}'", arg[iarg + 1]);
      temperature_variable = arg[iarg + 1] + 2;
      iarg += 2;
    } else if (strcmp(arg[iarg], "history_file") == 0 && iarg + 1 < narg) {
      history_file = arg[iarg + 1];
      history_pending = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "prefactor") == 0 && iarg + 1 < narg) {
      if (strcmp(arg[iarg + 1], "storakers") == 0) prefactor_storakers = 1;
      else if (strcmp(arg[iarg + 1], "printed") != 0)
        error->all(FLERR, "pair_style dp3d: prefactor must be printed or storakers");
      iarg += 2;
    } else {
      error->all(FLERR, "pair_style dp3d: unknown argument '{}' (expected: affine yes|no, "
                 "no_elasticity yes|no, prefactor printed|storakers, history_file PATH, "
                 "rot_elast_only yes|no, material_stress yes|no, particle_stress yes|no, "
                 "slip whole|elastic, kernel specialised|generic, viscous_damping D, "
                 "bond_reach F, temperature v_NAME, only_bonds yes|no, "
                 "particle_strength v_NAME, bond_expansion T0)",
                 arg[iarg]);
    }
  }
}

// pair_coeff I J hertz Estar [linear | dmt w | jkr w] [plastic sigma* M]
//     [coated E2* G2* delta_c_I delta_c_J]
//     [large_dens sigma* M alpha1 beta1 gamma1 delta1 alpha2 d1 sigma_N k nu_factor]
//     [viscoplastic sigma0 N M]
//     [mindlin Gstar mu | coulomb mu | shear Gstar mu | viscous_shear sigma N mu M]
// pair_coeff I J stiffness K_N K_T sig_N sig_T mu rankine (the stiffness bond model alone)
// pair_coeff I J sinter MODEL gamma_s psi alpha A Q_R c2 mu (the sintering mode alone)
void PairDp3d::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  if (narg < 4) error->all(FLERR, "pair_coeff dp3d: expected 'I J hertz E* ...'");

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  // the model of these type pairs: each law parses the numbers after its keyword (laws/*.h,
  // parse_NAME); which laws combine into which normal law is decided here
  PairModel proto;
  bool hertz_seen = false, plastic_seen = false, dmt_seen = false;
  int nlaw = HERTZ, tlaw = NO_FRICTION;
  std::vector<double> numbers;
  // the n numbers after the keyword at arg[k]
  auto values = [&](int k, int n) -> const double * {
    if (k + n >= narg)
      error->all(FLERR, "pair_coeff dp3d: '{}' needs {} value{}", arg[k], n, n > 1 ? "s" : "");
    numbers.resize(n);
    for (int q = 0; q < n; q++) numbers[q] = utils::numeric(FLERR, arg[k + 1 + q], false, lmp);
    return numbers.data();
  };
  int iarg = 2;
  try {
    while (iarg < narg) {
      const char *kw = arg[iarg];
      if (strcmp(kw, "hertz") == 0) {
        proto.hertz = dp3d::parse_hertz(values(iarg, dp3d::HERTZ_VALUES));
        hertz_seen = true;
        iarg += 1 + dp3d::HERTZ_VALUES;
      } else if (strcmp(kw, "plastic") == 0) {
        if (nlaw != HERTZ && nlaw != JKR && nlaw != DMT)
          error->all(FLERR, "pair_coeff dp3d: 'plastic' combines with 'jkr' or 'dmt' only");
        plastic_seen = true;
        nlaw = PLASTIC;    // with the adhesion of jkr or dmt, if given (eqs. 2, 10)
        proto.plastic = dp3d::parse_plastic(values(iarg, dp3d::PLASTIC_VALUES));
        iarg += 1 + dp3d::PLASTIC_VALUES;
      } else if (strcmp(kw, "large_dens") == 0) {
        if (nlaw != HERTZ)
          error->all(FLERR, "pair_coeff dp3d: 'large_dens' combines with hertz and friction only");
        nlaw = LARGE_DENS;
        proto.large_dens = dp3d::parse_large_dens(values(iarg, dp3d::LARGE_DENS_VALUES));
        iarg += 1 + dp3d::LARGE_DENS_VALUES;
      } else if (strcmp(kw, "viscoplastic") == 0) {
        // guide 2.19: no elasticity, the viscous law of eqs. (58)-(59) alone
        if (nlaw != HERTZ)
          error->all(FLERR, "pair_coeff dp3d: 'viscoplastic' combines with hertz and friction only");
        nlaw = VISCOPLASTIC;
        proto.viscoplastic = dp3d::parse_viscoplastic(values(iarg, dp3d::VISCOPLASTIC_VALUES));
        iarg += 1 + dp3d::VISCOPLASTIC_VALUES;
      } else if (strcmp(kw, "stiffness") == 0) {
        // guide 2.12: the stiffness bond model, which is the pair's only law
        // [expansion BETA]: the pair's mean T_expansion (1/K)
        const bool expansion = narg == 5 + dp3d::STIFFNESS_BOND_VALUES &&
            strcmp(arg[3 + dp3d::STIFFNESS_BOND_VALUES], "expansion") == 0;
        if (iarg != 2 || (narg != 3 + dp3d::STIFFNESS_BOND_VALUES && !expansion))
          error->all(FLERR, "pair_coeff dp3d: 'stiffness K_N K_T sig_N sig_T mu rankine "
                     "[expansion BETA]' is the pair's only law");
        nlaw = STIFFNESS;
        proto.bond = dp3d::parse_stiffness_bond(values(iarg, dp3d::STIFFNESS_BOND_VALUES));
        iarg += 1 + dp3d::STIFFNESS_BOND_VALUES;
        if (expansion) {
          proto.bond.expansion = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          iarg += 2;
        }
      } else if (strcmp(kw, "sinter") == 0) {
        // guide 2.16: the sintering necks of eqs. (43)-(44) and (50), the pair's only law
        if (iarg != 2 || narg != 3 + dp3d::SINTER_VALUES)
          error->all(FLERR, "pair_coeff dp3d: 'sinter MODEL gamma_s psi alpha A Q_R c2 mu' is "
                     "the pair's only law");
        nlaw = SINTER;
        proto.sinter = dp3d::parse_sinter(values(iarg, dp3d::SINTER_VALUES));
        iarg += 1 + dp3d::SINTER_VALUES;
      } else if (strcmp(kw, "viscous_shear") == 0) {
        tlaw = VISCOUS_SHEAR;
        proto.viscous_shear = dp3d::parse_viscous_shear(values(iarg, dp3d::VISCOUS_SHEAR_VALUES));
        iarg += 1 + dp3d::VISCOUS_SHEAR_VALUES;
      } else if (strcmp(kw, "coated") == 0) {
        if (nlaw != HERTZ) error->all(FLERR, "pair_coeff dp3d: 'coated' combines with hertz only");
        nlaw = COATED;
        proto.coated = dp3d::parse_coated(values(iarg, dp3d::COATED_VALUES));
        iarg += 1 + dp3d::COATED_VALUES;
      } else if (strcmp(kw, "linear") == 0) {
        if (nlaw != HERTZ) error->all(FLERR, "pair_coeff dp3d: 'linear' excludes dmt and jkr");
        nlaw = LINEAR;
        iarg += 1;
      } else if (strcmp(kw, "dmt") == 0 || strcmp(kw, "jkr") == 0) {
        if (nlaw == COATED) error->all(FLERR, "pair_coeff dp3d: 'coated' combines with hertz only");
        if (nlaw == LINEAR) error->all(FLERR, "pair_coeff dp3d: 'linear' excludes dmt and jkr");
        dmt_seen = kw[0] == 'd';
        if (!plastic_seen) nlaw = dmt_seen ? DMT : JKR;
        proto.adhesion = dp3d::parse_adhesion(values(iarg, dp3d::ADHESION_VALUES));
        iarg += 1 + dp3d::ADHESION_VALUES;
      } else if (strcmp(kw, "mindlin") == 0 || strcmp(kw, "shear") == 0) {
        tlaw = kw[0] == 'm' ? MINDLIN : SHEAR;    // shear sticks as Mindlin does
        proto.friction = dp3d::parse_mindlin(values(iarg, dp3d::MINDLIN_VALUES));
        iarg += 1 + dp3d::MINDLIN_VALUES;
      } else if (strcmp(kw, "coulomb") == 0) {
        tlaw = COULOMB;
        proto.friction = dp3d::parse_coulomb(values(iarg, dp3d::COULOMB_VALUES));
        iarg += 1 + dp3d::COULOMB_VALUES;
      } else {
        error->all(FLERR,
                   "pair_coeff dp3d: unknown keyword '{}' (known: hertz linear dmt jkr plastic "
                   "large_dens coated viscoplastic mindlin coulomb shear viscous_shear "
                   "stiffness sinter)",
                   kw);
      }
    }
  } catch (const dp3d::LawWordsError &e) {
    error->all(FLERR, "pair_coeff dp3d: {}", e.what());
  }
  if (!hertz_seen && nlaw != STIFFNESS && nlaw != SINTER)
    error->all(FLERR, "pair_coeff dp3d: 'hertz E*' with E* > 0 is required");
  if ((nlaw == VISCOPLASTIC) != (tlaw == VISCOUS_SHEAR) && tlaw != NO_FRICTION)
    error->all(FLERR, "pair_coeff dp3d: 'viscous_shear' goes with 'viscoplastic', whose "
               "contacts take no other friction law (guide 2.19)");
  proto.normal = nlaw;
  proto.tangential = tlaw;
  // a plastic law's adhesion is DMT's or JKR's (eqs. 2, 10); the elastic laws DMT and JKR are it
  proto.adhesion.dmt = nlaw == PLASTIC && dmt_seen ? 1 : 0;
  set_phases(proto);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      PairModel &m = models[i * model_stride + j];
      m = proto;
      // I's share of delta_c, and J's (the same type: I's, as given first)
      if (i == j) m.coated.fraction_j = m.coated.fraction_i;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

void PairDp3d::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "pair_style dp3d requires atom_style sphere (radius and mass)");

  // Each type pair has its laws (dp3D's scenes have one normal and one tangential law,
  // the sintering of listed materials and bonds will not); a scene whose pairs all use the
  // same laws may run a kernel compiled for them.
  const int n = atom->ntypes;
  scene_normal = model(1, 1).normal;
  scene_tangential = model(1, 1).tangential;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j]) continue;    // init_one says which
      if (model(i, j).normal != scene_normal) scene_normal = ANY_NORMAL;
      if (model(i, j).tangential != scene_tangential) scene_tangential = ANY_TANGENTIAL;
    }
  const bool bonds = any_pair_uses(STIFFNESS, -1);
  if (bonds && scene_normal != STIFFNESS)
    error->all(FLERR, "pair dp3d: the stiffness bond model is the law of every type pair "
               "of its scene, or of none");
  if (bonds && (!atom->omega_flag || !atom->torque_flag))
    error->all(FLERR, "pair dp3d stiffness: its moments need atom_style sphere (omega, torque)");
  if ((only_bonds || !particle_strength_variable.empty()) && !bonds)
    error->all(FLERR, "pair dp3d: only_bonds and particle_strength belong to the stiffness "
               "bond model");
  if (bond_expansion) {
    if (!bonds) error->all(FLERR, "pair dp3d: bond_expansion belongs to the stiffness bond model");
    temperature_ivar = input->variable->find(temperature_variable.c_str());
    if (temperature_variable.empty() || temperature_ivar < 0 ||
        !input->variable->equalstyle(temperature_ivar))
      error->all(FLERR, "pair dp3d: bond_expansion needs pair_style dp3d temperature v_NAME, "
                 "NAME an equal-style variable (K)");
  }
  if (!particle_strength_variable.empty()) {
    particle_strength_ivar = input->variable->find(particle_strength_variable.c_str());
    if (particle_strength_ivar < 0 || !input->variable->equalstyle(particle_strength_ivar))
      error->all(FLERR, "pair dp3d: particle_strength needs v_NAME, NAME an equal-style "
                 "variable (the relative density), not '{}'", particle_strength_variable);
    // the shares summed on the owners, then whether each breaks to the ghosts
    comm_reverse = MAX(comm_reverse, 1);
    comm_forward = MAX(comm_forward, 1);
  }
  const bool sintering = any_pair_uses(SINTER, -1);
  if (sintering && scene_normal != SINTER)
    error->all(FLERR, "pair dp3d: the sintering law is the law of every type pair of its "
               "scene, or of none");
  if (sintering) {
    temperature_ivar = input->variable->find(temperature_variable.c_str());
    if (temperature_variable.empty() || temperature_ivar < 0 ||
        !input->variable->equalstyle(temperature_ivar))
      error->all(FLERR, "pair dp3d sinter: the temperature needs pair_style dp3d temperature "
                 "v_NAME, NAME an equal-style variable (K)");
  }
  const bool friction = any_pair_uses(-1, MINDLIN) || any_pair_uses(-1, SHEAR) ||
      any_pair_uses(-1, COULOMB) || bonds;
  // only friction and the viscoplastic laws read the velocities of ghost particles: a
  // frictionless elastic or plastic scene need not communicate them
  if ((friction || sintering || any_pair_uses(VISCOPLASTIC, -1) ||
       any_pair_uses(-1, VISCOUS_SHEAR)) &&
      comm->ghost_velocity == 0)
    error->all(FLERR, "pair_style dp3d with friction or the viscoplastic law requires ghost "
               "velocities: use 'comm_modify vel yes'");

  // the contact history the laws of all type pairs declare, each value once
  layout.clear();
  if (friction) dp3d::declare_slip_history(layout);
  if (bonds) dp3d::declare_bond_history(layout);
  if (sintering) dp3d::declare_sinter_history(layout);
  if (any_pair_uses(PLASTIC, -1)) dp3d::declare_plastic_history(layout);
  if (any_pair_uses(COATED, -1)) dp3d::declare_coated_history(layout);
  if (any_pair_uses(LARGE_DENS, -1)) dp3d::declare_large_dens_history(layout);
  const bool history = keeps_history();
  if (any_pair_uses(LARGE_DENS, -1)) {    // the local densities of eq. (18), fix dp3d/local_density's
    int flag, cols;
    rho_index = atom->find_custom("dp3d_rho", flag, cols);
    rho0_index = atom->find_custom("dp3d_rho0", flag, cols);
    if (rho_index < 0 || rho0_index < 0)
      error->all(FLERR, "pair dp3d large_dens needs fix dp3d/local_density (the local "
                 "densities d_dp3d_rho d_dp3d_rho0 of eq. 18)");
  }
  // delta_max and the flag are the same seen from both particles: not negated on transfer
  nondefault_history_transfer = layout.copies_on_swap() ? 1 : 0;
  if (history) {
    neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);
    if (fix_history && layout.size() != nhistory)
      error->all(FLERR, "pair dp3d: the laws of this run keep {} history values per contact, "
                 "those of the runs before kept {}: the contact history cannot change its "
                 "layout between runs (start a new LAMMPS input)", layout.size(), nhistory);
    if (!fix_history) {
      nhistory = layout.size();
      fix_history = modify->replace_fix(DUMMY_ID, std::string(HISTORY_ID) + " all NEIGH_HISTORY " +
                                        std::to_string(nhistory), 1);
      auto *view = reinterpret_cast<NeighHistoryView *>(fix_history);
      if (strcmp(fix_history->style, "NEIGH_HISTORY") != 0 || view->pair != nullptr ||
          view->use_bit_flag != 1 || view->firstflag != nullptr)
        error->all(FLERR, "pair dp3d: LAMMPS's NEIGH_HISTORY fix does not have the layout of "
                   "the pinned LAMMPS version; reinstall dp3d-lmp against it");
      view->pair = this;
    }
  } else {
    neighbor->add_request(this, NeighConst::REQ_SIZE);
  }
  // the bonds apart keep their history through the list builds (fix_dp3d_bond_reach.h)
  if (bonds) {
    const std::string reach = fmt::format("{} all dp3d/bond_reach {:.17g}", BOND_REACH_ID,
                                          1.0 + bond_reach);
    if (modify->get_fix_by_id(BOND_REACH_ID)) modify->delete_fix(BOND_REACH_ID);
    modify->add_fix(reach, 1);
  } else if (modify->get_fix_by_id(BOND_REACH_ID)) {
    modify->delete_fix(BOND_REACH_ID);
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "pair dp3d: {}\n", uses_specialised_kernel()
                   ? "a specialised kernel" : "the generic kernel (normal law chosen per contact)");

  // Largest radius of each type, over all ranks, sets the neighbor cutoff.
  double *local = new double[n + 1];
  for (int t = 0; t <= n; t++) local[t] = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MAX(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local, maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);
  delete[] local;
}

double PairDp3d::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_coeff dp3d: no coefficients for types {} {}", i, j);
  PairModel &m = models[i * model_stride + j];
  m.plastic = dp3d::plastic_params(m.plastic.sigma_star, m.plastic.hardening, prefactor_storakers);
  PairModel &seen_from_j = models[j * model_stride + i];
  seen_from_j = m;
  seen_from_j.coated.fraction_i = m.coated.fraction_j;
  seen_from_j.coated.fraction_j = m.coated.fraction_i;
  // a bond holds while its spheres are apart, up to bond_reach of R_i + R_j
  return (maxrad[i] + maxrad[j]) * (m.normal == STIFFNESS ? 1.0 + bond_reach : 1.0);
}

void *PairDp3d::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "history") == 0) return (void *) fix_history;
  if (strcmp(name, "dp3d_contact_stats") == 0) {
    dim = 1;
    return (void *) contact_stats;
  }
  if (strcmp(name, "dp3d_particle_virial") == 0) {
    dim = 2;
    return particle_stress ? (void *) particle_virial : nullptr;
  }
  if (strcmp(name, "dp3d_material_virial") == 0) {
    dim = 1;
    return material_stress ? (void *) material_virial.data() : nullptr;
  }
  return nullptr;
}

// The contact history of a restart: rows "tag_i tag_j h_x h_y h_z delta_max plastic"
// (tag_i < tag_j, h on tag_i, SI units), given to the contacts found at the first force
// computation. Pairs of the file that do not touch are ignored (they had separated).
void PairDp3d::setup()
{
  if (history_pending && !fix_history)
    error->all(FLERR, "pair dp3d: history_file needs a law with contact history");
}

void PairDp3d::apply_history_file()
{
  history_pending = false;
  FILE *fp = fopen(history_file.c_str(), "r");
  if (!fp) error->one(FLERR, "pair dp3d: cannot open contact history file {}", history_file);
  std::vector<std::pair<std::pair<tagint, tagint>, std::vector<double>>> rows;
  char line[1024];
  while (fgets(line, sizeof(line), fp)) {
    long ti, tj;
    double v[BOND_FILE_VALUES] = {0.0};
    const int got = sscanf(line, "%ld %ld %lg %lg %lg %lg %lg %lg %lg %lg %lg %lg %lg", &ti,
                           &tj, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8],
                           &v[9], &v[10]) - 2;
    if (line[0] == '#' || utils::trim(line).empty()) continue;    // the header line
    if (got < HISTORY_FILE_VALUES - 1)
      error->one(FLERR, "pair dp3d: history_file row '{}': expected tag_i tag_j h_x h_y h_z "
                 "delta_max flag [N_1 [delta_0 theta_N theta_Tx theta_Ty theta_Tz]]",
                 utils::trim(line));
    if (layout.has(BOND_FORCE) && got < HISTORY_FILE_VALUES)
      error->one(FLERR, "pair dp3d: history_file row '{}' holds {} values; large_dens keeps {} "
                 "(h_x h_y h_z delta_1 flag N_1)", utils::trim(line), got, HISTORY_FILE_VALUES);
    if (layout.has(dp3d::BOND_REFERENCE) && got < BOND_FILE_VALUES)
      error->one(FLERR, "pair dp3d: history_file row '{}' holds {} values; bonds keep {} "
                 "(h_x h_y h_z delta_max flag N_1 delta_0 theta_N theta_Tx theta_Ty theta_Tz)",
                 utils::trim(line), got, BOND_FILE_VALUES);
    rows.push_back({{(tagint) ti, (tagint) tj}, std::vector<double>(v, v + BOND_FILE_VALUES)});
  }
  fclose(fp);
  std::sort(rows.begin(), rows.end());
  const ContactHistoryTable table = history_table();
  tagint *tag = atom->tag;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool swap = tag[i] > tag[j];
      const std::pair<tagint, tagint> key =
          swap ? std::make_pair(tag[j], tag[i]) : std::make_pair(tag[i], tag[j]);
      auto it = std::lower_bound(rows.begin(), rows.end(),
                                 std::make_pair(key, std::vector<double>()));
      if (it == rows.end() || it->first != key) continue;
      layout.from_file_row(it->second.data(), BOND_FILE_VALUES, swap, table.of(i, jj));
      table.touched[i][jj] = 1;
    }
  }
}

// |T| of a contact as the last force computation gave it: eq. (4) from the stored
// tangential displacement for Mindlin and shear (a: the contact radius; hist: the contact's
// history; sliding, both give mu N), mu N for Coulomb.
double PairDp3d::tangential_force_magnitude(int i, int j, double n_rep, const double *h,
                                            double a, const double *hist) const
{
  const int ti = atom->type[i], tj = atom->type[j];
  const PairModel &pm = model(ti, tj);
  const double m = pm.friction.mu;
  if (pm.tangential == COULOMB) return m * n_rep;
  if (pm.tangential != MINDLIN && pm.tangential != SHEAR) return 0.0;
  const double gs = contact_gstar(pm, pm.normal == COATED ? hist : nullptr);
  return dp3d::mindlin_magnitude(8.0 * gs * a, dp3d::len3(h), m * n_rep);
}

// Whether the laws of the scene's type pairs keep a history per contact: the tangential
// displacement of Mindlin, shear and Coulomb, delta_max and a flag of plastic, coated and
// large_dens (the eval kernel's HISTORY says the same at compile time)
bool PairDp3d::keeps_history() const
{
  return layout.size() > 0;
}

// whether a type pair has the normal law normal_law (-1: any) and the tangential law
// tangential_law (-1: any)
bool PairDp3d::any_pair_uses(int normal_law, int tangential_law) const
{
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j]) continue;
      const PairModel &m = model(i, j);
      if ((normal_law < 0 || m.normal == normal_law) &&
          (tangential_law < 0 || m.tangential == tangential_law))
        return true;
    }
  return false;
}

// The normal law of each phase of a contact: its pair_coeff law, but for an adhesive
// plastic contact that has snapped off, which is gone (SEPARATED) while the spheres still
// overlap; a broken large_dens bond stays in its law, which pushes only (eq. 23)
void PairDp3d::set_phases(PairModel &m)
{
  m.normal_in_phase[TOUCHING] = m.normal;
  m.normal_in_phase[BONDED] = m.normal;
  m.normal_in_phase[BROKEN] = m.normal == PLASTIC ? SEPARATED : m.normal;
}

// LAMMPS's NEIGH_HISTORY fix, seen through its view: the only access to it
PairDp3d::ContactHistoryTable PairDp3d::history_table() const
{
  auto *view = reinterpret_cast<NeighHistoryView *>(fix_history);
  return {view->firstflag, view->firstvalue, nhistory, view->nall_neigh};
}

// G* of Mindlin's stiffness 8 G* a (eq. 4): coated particles on branch 2 (Fig. 30, their
// flag in coated_hist) shear with the multiplied moduli too
double PairDp3d::contact_gstar(const PairModel &m, const double *coated_hist) const
{
  return coated_hist && coated_hist[layout.offset(CONTACT_FLAG)] != 0.0 ? m.coated.gstar2
                                                                        : m.friction.gstar;
}

// rot_elast_only: a non-elastic contact (plastic or large_dens, loading or unloading) neither
// sees nor drives rotations
template <int NORMAL> bool PairDp3d::sees_rotation(const PairModel &m, int status) const
{
  return !((law_is<NORMAL>(m, PLASTIC) || law_is<NORMAL>(m, LARGE_DENS)) && rot_elast_only &&
           status != HERTZIAN);
}

int PairDp3d::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_HYDROSTATIC) {
    for (int i = first; i < first + n; i++) buf[m++] = hydrostatic_sum[i];
    return m;
  }
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < dp3d::particle_row::COUNT; k++) buf[m++] = particle_virial[i][k];
  return m;
}

void PairDp3d::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_HYDROSTATIC) {
    for (int i = 0; i < n; i++) hydrostatic_sum[list[i]] += buf[m++];
    return;
  }
  namespace row = dp3d::particle_row;
  for (int i = 0; i < n; i++) {
    double *r = particle_virial[list[i]];
    for (int k = 0; k < row::COUNT; k++, m++)
      r[k] = k == row::LARGEST_FORCE ? std::max(r[k], buf[m]) : r[k] + buf[m];
  }
}

int PairDp3d::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int i = 0; i < n; i++) buf[i] = particle_breaking[list[i]];
  return n;
}

void PairDp3d::unpack_forward_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) particle_breaking[first + i] = buf[i];
}

void PairDp3d::transfer_history(double *source, double *target, int, int)
{
  layout.transfer(source, target);
}

// large_dens, guide 2.7, eqs. (14)-(23): normal_force's branch for it, and the large_dens
// kernel's law, inlined there
DP3D_ALWAYS_INLINE double PairDp3d::large_dens_force(const PairModel &m, double rstar,
                                                     double delta, double *hist, bool update,
                                                     double &a, double &n_repulsive,
                                                     int &status, double rho, double rho0,
                                                     bool object) const
{
  const double es = m.hertz.estar;
  double &delta_1 = hist[layout.offset(LARGEST_OVERLAP)];
  double &bond = hist[layout.offset(CONTACT_FLAG)];
  double &n_1 = hist[layout.offset(BOND_FORCE)];
  const dp3d::LargeDensParams &ld = m.large_dens;
  const double nu_factor = ld.nu_factor;
  if (delta >= delta_1) {    // plastic loading, eq. (14): dN = min(k S, K) d(delta)
    const dp3d::HarthongCoefficients &hc = ld.hc;
    a = dp3d::large_dens_radius(rstar, delta);
    const double bond_k = dp3d::bond_stiffness(es, rstar, a, nu_factor);
    // against an object: the mirror image's pair (laws/large_dens.h)
    const double slope = object
        ? dp3d::large_dens_object_slope(hc, ld.sigma_star, rstar, delta, rho, rho0, ld.d1,
                                        ld.slope, bond_k)
        : dp3d::large_dens_slope(hc, ld.sigma_star, rstar, delta, rho, rho0, ld.d1, ld.slope,
                                 bond_k);
    const double n = n_1 + slope * (delta - delta_1);
    if (update) {
      n_1 = n;
      delta_1 = delta;
      if (bond == 0.0) bond = 1.0;
    }
    status = PLASTIC_LOADING;
    n_repulsive = n;
    return n;
  }
  // below delta_1: the elastic branch of the bond, eq. (19), which breaks in tension at
  // N_max (eq. 21); a broken bond pushes only, up to delta_snap (eq. 23)
  a = dp3d::large_dens_radius(rstar, delta_1);
  const double k = dp3d::bond_stiffness(es, rstar, a, nu_factor);
  double n = dp3d::bond_unloading_force(n_1, k, delta_1, delta, bond == 2.0);
  if (bond != 2.0 && n < -dp3d::bond_strength(ld.sigma_n, a)) {
    if (update) bond = 2.0;
    n = 0.0;
  }
  status = PLASTIC_UNLOADING;
  // what limits friction: mu N1 on an unbroken bond, in tension too, as dp3D 3.6
  n_repulsive = bond_friction_limit && bond != 2.0 ? n_1 : MAX(n, 0.0);
  return n;
}

// Normal force of a contact: returns N (adhesion included), sets the contact radius a and
// the repulsive part that limits friction (N_Hertz of eq. 4, or the plastic force).
template <int NORMAL>
double PairDp3d::normal_force(const PairModel &m, double rstar, double delta,
                              double delta_coat, double *hist, bool update, double &a,
                              double &n_repulsive, int &status, double rho, double rho0,
                              bool object, double closing_rate) const
{
  if constexpr (NORMAL == ANY_NORMAL) {
    // the generic kernel: the law of the contact's type pair in the contact's phase; in a
    // scene of one law, that law, which handles its own phases (a loop invariant)
    switch (scene_normal != ANY_NORMAL ? scene_normal : m.normal_in_phase[contact_phase(hist)]) {
      case DMT:
        return normal_force<DMT>(m, rstar, delta, delta_coat, hist, update, a, n_repulsive,
                                 status, rho, rho0, object);
      case JKR:
        return normal_force<JKR>(m, rstar, delta, delta_coat, hist, update, a, n_repulsive,
                                 status, rho, rho0, object);
      case LINEAR:
        return normal_force<LINEAR>(m, rstar, delta, delta_coat, hist, update, a, n_repulsive,
                                    status, rho, rho0, object);
      case PLASTIC:
        return normal_force<PLASTIC>(m, rstar, delta, delta_coat, hist, update, a,
                                     n_repulsive, status, rho, rho0, object);
      case COATED:
        return normal_force<COATED>(m, rstar, delta, delta_coat, hist, update, a, n_repulsive,
                                    status, rho, rho0, object);
      case LARGE_DENS:
        return normal_force<LARGE_DENS>(m, rstar, delta, delta_coat, hist, update, a,
                                        n_repulsive, status, rho, rho0, object);
      case SEPARATED:
        return separated_contact(a, n_repulsive, status);
      case VISCOPLASTIC:
        return normal_force<VISCOPLASTIC>(m, rstar, delta, delta_coat, hist, update, a,
                                          n_repulsive, status, rho, rho0, object, closing_rate);
      default:
        return normal_force<HERTZ>(m, rstar, delta, delta_coat, hist, update, a, n_repulsive,
                                   status, rho, rho0, object);
    }
  }
  const double es = m.hertz.estar;
  status = HERTZIAN;
  if (NORMAL == VISCOPLASTIC) {    // eqs. (58)-(59); counted with the plastic contacts
    status = PLASTIC_LOADING;
    a = dp3d::viscoplastic_contact_radius(m.viscoplastic, rstar, delta);
    n_repulsive = dp3d::viscoplastic_force(m.viscoplastic, rstar, delta, closing_rate);
    return n_repulsive;
  }
  if (NORMAL == COATED) {    // Fig. 30: branch 2 for good once delta has reached delta_c
    double &delta_max = hist[layout.offset(LARGEST_OVERLAP)];
    if (update && delta > delta_max) delta_max = delta;
    a = dp3d::hertz_contact_radius(rstar, delta);
    if (MAX(delta, delta_max) >= delta_coat) {
      if (update) hist[layout.offset(CONTACT_FLAG)] = 1.0;
      n_repulsive =
          dp3d::coated_branch2_force(es, m.coated.estar2, rstar, delta, delta_coat);
    } else {
      n_repulsive = (4.0 / 3.0) * es * a * delta;    // eq. (1)
    }
    return n_repulsive;
  }
  if (NORMAL == LARGE_DENS)
    return large_dens_force(m, rstar, delta, hist, update, a, n_repulsive, status, rho, rho0,
                            object);
  if (NORMAL == PLASTIC) {
    const double sig = m.plastic.sigma_star, M = m.plastic.hardening;
    const double c2 = m.plastic.c2, k = m.plastic.prefactor;
    double &delta_max = hist[layout.offset(LARGEST_OVERLAP)];
    double &plastic = hist[layout.offset(CONTACT_FLAG)];
    const bool dmt = m.adhesion.dmt;
    // eq. (2)'s adhesive term of an elastic (Hertzian) contact of radius a_now
    auto elastic_adhesion = [&](double w, double a_now) {
      return dmt ? dp3d::dmt_adhesive_force(w, rstar)
                 : dp3d::jkr_dp3d_adhesive_force(w, es, a_now);
    };
    if (plastic == 2.0)    // its BROKEN phase, in the kernel compiled for plastic contacts
      return separated_contact(a, n_repulsive, status);
    if (delta >= delta_max) {    // loading: elastic until N_plast <= N_Hertz, eq. (9)
      const double n_plast = dp3d::storakers_force(k, M, rstar, delta);
      if (update) delta_max = delta;
      // a contact that has yielded stays plastic: Hertz is evaluated only before that
      const bool yielded = no_elasticity || plastic != 0.0;
      const double a_hertz = yielded ? 0.0 : dp3d::hertz_contact_radius(rstar, delta);
      const double n_hertz = (4.0 / 3.0) * es * a_hertz * delta;
      if (yielded || n_plast <= n_hertz) {
        if (update && plastic == 0.0) plastic = 1.0;
        status = PLASTIC_LOADING;
        a = dp3d::plastic_contact_radius(c2, rstar, delta);
        n_repulsive = n_plast;
      } else {
        a = a_hertz;
        n_repulsive = n_hertz;
      }
      // JKR or DMT adhesion on elastic loading only: dp3D 3.6's plastic loading carries
      // none, so the force jumps up at the switch of eq. (9) (docs/contact_laws.md)
      const double w = m.adhesion.w;
      if (w > 0.0 && status == HERTZIAN)
        return n_repulsive - elastic_adhesion(w, a);
    } else if (plastic != 0.0) {    // elastic unloading and reloading, eq. (10)
      const double a0 = dp3d::plastic_contact_radius(c2, rstar, delta_max);
      const double nmax = dp3d::storakers_force(k, M, rstar, delta_max);
      n_repulsive = dp3d::mj_unloading_force(es, nmax, a0, delta_max, delta, a);
      status = PLASTIC_UNLOADING;
      const double w = m.adhesion.w;
      if (w > 0.0 && plastic == 1.0 && dmt) {
        // DMT: eq. (2)'s constant attraction while the contact surface lasts; once eq. (10)
        // has opened it (a = 0), the contact is gone as after a JKR snap-off (not measured
        // in dp3D: docs/contact_laws.md)
        if (a <= 0.0) {
          if (update) plastic = 2.0;
          n_repulsive = 0.0;
          return 0.0;
        }
        return n_repulsive - dp3d::dmt_adhesive_force(w, rstar);
      }
      if (w > 0.0 && plastic == 1.0) {    // adhesive and not snapped yet: eqs. (10)-(12)
        const double chi = dp3d::snap_chi(w, es, sig, a0);
        const double x_snap = dp3d::snap_radius_ratio(chi);
        if (x_snap > 1.0)
          error->one(FLERR, "pair dp3d: (a/a0)_snap = {:.4g} > 1 (chi = {:.4g}): the work of "
                     "adhesion is too large for the unloading model, guide eq. (11)", x_snap,
                     chi);
        if (chi >= 0.1 && !chi_warned) {
          chi_warned = true;
          error->warning(FLERR, "pair dp3d: chi = {:.4g} >= 0.1 (guide eq. 12): the unloading of "
                         "this adhesive plastic contact is not purely elastic, eq. (10) may not "
                         "hold", chi);
        }
        if (a < x_snap * a0) {    // snapped: the contact is gone for good
          if (update) plastic = 2.0;
          a = 0.0;
          n_repulsive = 0.0;
          return 0.0;
        } else {
          return n_repulsive - dp3d::jkr_dp3d_adhesive_force(w, es, a);
        }
      }
      return n_repulsive;
    } else {    // a contact that never yielded unloads along Hertz (with its adhesion)
      a = dp3d::hertz_contact_radius(rstar, delta);
      n_repulsive = (4.0 / 3.0) * es * a * delta;
      const double w = m.adhesion.w;
      if (w > 0.0)
        return n_repulsive - elastic_adhesion(w, a);
    }
    return n_repulsive;
  }
  a = dp3d::hertz_contact_radius(rstar, delta);
  // elastic repulsion: Hertz, eq. (1), or linear_elasticity (laws/linear.h)
  n_repulsive = NORMAL == LINEAR ? dp3d::linear_force(es, rstar, delta)
                                 : (4.0 / 3.0) * es * a * delta;
  double fn = n_repulsive;
  if (NORMAL == DMT) fn -= dp3d::dmt_adhesive_force(m.adhesion.w, rstar);
  if (NORMAL == JKR) fn -= dp3d::jkr_dp3d_adhesive_force(m.adhesion.w, es, a);
  return fn;
}

// a contact's local density from its particles' (large_dens): the mean of the two, the
// particle's own against an object (j < 0)
static inline double mean_density(const double *rho, int i, int j)
{
  return j < 0 ? rho[i] : 0.5 * (rho[i] + rho[j]);
}

double PairDp3d::contact_density(int i, int j) const
{
  return mean_density(atom->dvector[rho_index], i, j);
}

double PairDp3d::contact_density0(int i, int j) const
{
  return mean_density(atom->dvector[rho0_index], i, j);
}

int PairDp3d::contact_list(std::vector<double> &out)
{
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const bool history = keeps_history();
  ContactHistoryTable table = {nullptr, nullptr, 0, 0};
  if (history) table = history_table();
  int count = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      // with newton off a pair with a ghost is listed on two ranks: keep one
      if (!force->newton_pair && j >= nlocal && tag[i] > tag[j]) continue;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dp3d::dot3(del, del);
      const double radsum = radius[i] + radius[j];
      double *hist = history ? table.of(i, jj) : nullptr;
      const bool bonds = scene_normal == STIFFNESS;
      // a bond holds while its spheres are apart (the kernel keeps it while within reach)
      const bool held = bonds && table.touched[i][jj] && contact_phase(hist) == BONDED;
      if ((rsq >= radsum * radsum && !held) || rsq == 0.0) continue;
      const dp3d::Contact c = dp3d::pair_contact(del, rsq, radius[i], radius[j]);
      const double delta = c.delta, rstar = c.rstar;
      double a, n_rep, fn;
      int st;
      const int ti = type[i], tj = type[j];
      const PairModel &pm = model(ti, tj);
      const double dc = pm.coated.fraction_i * radius[i] + pm.coated.fraction_j * radius[j];
      // the viscoplastic laws follow the velocities, as in eval
      const bool viscous_law = pm.normal == VISCOPLASTIC || pm.normal == SINTER;
      double closing_rate = 0.0, vtr[3] = {0.0, 0.0, 0.0};
      if (viscous_law) {
        double vr[3], wr[3];
        for (int k = 0; k < 3; k++) {
          const double affine_part = domain->h_rate[k] / domain->h[k] * del[k];
          vr[k] = atom->v[i][k] - atom->v[j][k] + (affine ? affine_part : 0.0);
          closing_rate -= (affine ? 0.0 : affine_part) * c.n[k];
          wr[k] = radius[i] * atom->omega[i][k] + radius[j] * atom->omega[j][k];
        }
        closing_rate -= dp3d::dot3(vr, c.n);
        dp3d::slip_velocity(c, vr, wr, true, vtr);
      }
      double t_bond = 0.0;
      if (bonds) {
        bond_contact_values(c, pm, hist, fn, t_bond, a);
        n_rep = fn;
        st = HERTZIAN;
      } else if (pm.normal == SINTER) {
        sinter_contact_values(c, pm, hist, closing_rate, vtr, fn, t_bond, a);
        n_rep = fn;
        st = HERTZIAN;
      } else
      fn = normal_force<ANY_NORMAL>(pm, rstar, delta, dc, hist, false, a, n_rep, st,
                                    pm.normal == LARGE_DENS ? contact_density(i, j) : 0.0,
                                    pm.normal == LARGE_DENS ? contact_density0(i, j) : 0.0,
                                    false, closing_rate);
      double h[3];
      for (int k = 0; k < 3; k++) h[k] = layout.get(hist, TANGENTIAL_SLIP, k);
      const bool swap = tag[i] > tag[j];    // rows are written from the lower tag
      namespace col = dp3d::columns::contact;
      double row[col::COUNT];
      row[col::I] = (double) (swap ? tag[j] : tag[i]);
      row[col::J] = (double) (swap ? tag[i] : tag[j]);
      row[col::DELTA] = delta;
      row[col::A] = a;
      row[col::N] = fn;
      for (int k = 0; k < 3; k++) row[col::H_X + k] = swap ? -h[k] : h[k];
      row[col::DELTA_MAX] = layout.get(hist, LARGEST_OVERLAP);
      row[col::FLAG] = layout.get(hist, CONTACT_FLAG);
      row[col::STATUS] = (double) st;
      if (bonds || pm.normal == SINTER) {
        row[col::T] = t_bond;
      } else if (pm.tangential == VISCOUS_SHEAR) {    // eq. (60)
        double ft[3];
        dp3d::viscous_shear_force(pm.viscous_shear, rstar, delta, c.r, vtr, ft);
        row[col::T] = dp3d::len3(ft);
      } else {
        row[col::T] = tangential_force_magnitude(i, j, n_rep, h, a, hist);
      }
      row[col::N1] = layout.get(hist, BOND_FORCE);    // N_1 (large_dens)
      // the stiffness bonds' delta_0 and relative rotations (of tag i relative to tag j)
      // at this step's temperature (dp3D 3.6's hinit of a heated bond: measured)
      row[col::DELTA_0] = bonds ? bond_reference(pm.bond, layout.get(hist, dp3d::BOND_REFERENCE),
                                                 radius[i] + radius[j])
                                : layout.get(hist, dp3d::BOND_REFERENCE);
      row[col::THETA_N] = (swap ? -1.0 : 1.0) * layout.get(hist, dp3d::BOND_TWIST);
      for (int k = 0; k < 3; k++)
        row[col::THETA_TX + k] = (swap ? -1.0 : 1.0) * layout.get(hist, dp3d::BOND_BENDING, k);
      out.insert(out.end(), row, row + col::COUNT);
      count++;
    }
  }
  return count;
}

double PairDp3d::object_contact(int i, int jtype, const dp3d::Contact &c, const double *v_obj,
                                double *hist, double dt_history,
                                double *force, double *torque_i, int &status, double &a,
                                double *normal_damping, dp3d::ContactMotion &motion)
{
  return object_contact_law<ANY_NORMAL>(i, jtype, c, v_obj, hist, dt_history, force, torque_i,
                                        status, a, normal_damping, motion);
}

// The tangential force of a contact, eq. (4) and section 6, for particle pairs and objects
// alike; law is a compile-time constant in all but the mixed-friction kernels, so the branch
// folds away there once inlined (GCC left it out of line when the mixed kernels called it
// too, which cost the generic kernel 8 % more instructions: forced inline)
template <int NORMAL>
DP3D_ALWAYS_INLINE bool PairDp3d::tangential_law(int law, const PairModel &m, double *hist,
                                                 const double *n, const double *vtr, double a,
                                                 double dt_history, double fs_crit,
                                                 double *ft, bool plastic) const
{
  double *slip = hist + layout.offset(TANGENTIAL_SLIP);    // delta_t
  if (law == MINDLIN || law == SHEAR) {
    const double gs = contact_gstar(m, law_is<NORMAL>(m, COATED) ? hist : nullptr);
    // shear is Hertz_Mindlin's law on an elastic contact (laws/tangential.h, measured)
    if (law == MINDLIN || !plastic)
      return dp3d::mindlin_force(slip, n, vtr, 8.0 * gs * a, a, dt_history, fs_crit, ft,
                                 whole_slip);
    return dp3d::shear_friction_force(slip, n, vtr, 8.0 * gs * a, a, dt_history, fs_crit,
                                      ft, whole_slip);
  }
  return dp3d::coulomb_force(slip, n, vtr, dt_history, fs_crit, ft);
}

template <int NORMAL>
double PairDp3d::object_contact_law(int i, int jtype, const dp3d::Contact &c,
                                    const double *v_obj, double *hist,
                                    double dt_history,
                                    double *force, double *torque_i, int &status, double &a,
                                    double *normal_damping, dp3d::ContactMotion &motion)
{
  const int itype = atom->type[i];
  const double radi = atom->radius[i];
  // the object's coating, if any, is not counted: t = delta_c R is that of the particle
  const PairModel &m = model(itype, jtype);
  if (law_is<NORMAL>(m, VISCOPLASTIC) || m.tangential == VISCOUS_SHEAR)
    error->one(FLERR, "pair dp3d: the viscoplastic laws (guide 2.19) do not act against "
               "objects yet");
  const double delta_coat = law_is<NORMAL>(m, COATED) ? m.coated.fraction_i * radi : 0.0;
  double n_rep;
  // large_dens against an object: the particle's own local density
  const double rho = law_is<NORMAL>(m, LARGE_DENS) ? contact_density(i, -1) : 0.0;
  const double rho0 = law_is<NORMAL>(m, LARGE_DENS) ? contact_density0(i, -1) : 0.0;
  // the stiffness model: its springs and bonds (pair_dp3d_bonds.cpp)
  if (law_is<NORMAL>(m, STIFFNESS))
    return stiffness_object_contact(i, m, c, v_obj, hist, dt_history, force, torque_i, status,
                                    a, normal_damping, motion);
  const double fn = normal_force<NORMAL>(m, c.rstar, c.delta, delta_coat, hist, true, a, n_rep,
                                         status, rho, rho0, true);
  for (int k = 0; k < 3; k++) {
    force[k] = fn * c.n[k];
    torque_i[k] = 0.0;
    normal_damping[k] = 0.0;
  }
  const bool damped = damping_safe_dt > 0.0;
  double **v = atom->v, **omega = atom->omega;
  double vr[3], wr[3];
  for (int k = 0; k < 3; k++) {
    vr[k] = v[i][k] - v_obj[k];
    // the particle also moves with the box's affine field about its centre (fix dp3d/box
    // remaps positions, not velocities): the wall sees that slip too
    if (affine)
      vr[k] += domain->h_rate[k] / domain->h[k] *
          (atom->x[i][k] - 0.5 * (domain->boxlo[k] + domain->boxhi[k]));
    wr[k] = radi * omega[i][k];
  }
  const double vn = dp3d::dot3(vr, c.n);
  motion.closing_rate = -vn;    // n points from the object to the particle
  if (!affine)    // the particle's position moves with the box's affine field all the same
    for (int k = 0; k < 3; k++)
      motion.closing_rate -= domain->h_rate[k] / domain->h[k] * c.n[k] *
          (atom->x[i][k] - 0.5 * (domain->boxlo[k] + domain->boxhi[k]));
  motion.slides = true;         // without friction a contact slides
  if (damped)    // dp3D's viscous normal damping, as between particles
    for (int k = 0; k < 3; k++) normal_damping[k] = -viscous.normal * vn * c.n[k];
  if (m.tangential == NO_FRICTION) return fn;
  const bool rolling = sees_rotation<NORMAL>(m, status);
  double vtr[3], ft[3];
  dp3d::slip_velocity(c, vr, wr, rolling, vtr);
  const double fs_crit = m.friction.mu * n_rep;    // eq. (4)
  motion.slides = tangential_law<NORMAL>(m.tangential, m, hist, c.n, vtr, a, dt_history,
                                         fs_crit, ft,
                                         status == PLASTIC_LOADING || status == PLASTIC_UNLOADING);
  if (damped)
    for (int k = 0; k < 3; k++) ft[k] -= viscous.tangential * vtr[k];
  for (int k = 0; k < 3; k++) force[k] += ft[k];
  if (rolling) {
    double nxft[3];
    dp3d::cross3(c.n, ft, nxft);
    for (int k = 0; k < 3; k++) torque_i[k] = -c.arm_i * nxft[k];
  }
  return fn;
}

void PairDp3d::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (history_pending) apply_history_file();
  if (neighbor->ago == 0) check_radii();
  // Kernels by the work they do (friction, affine slip, statistics), the normal law chosen
  // per contact by a switch; the benchmarked hot paths keep kernels compiled for their
  // laws (docs/performance.md), which give the same forces bit for bit (tested)
  if (scene_normal == STIFFNESS) {
    eval_bonds_stats(eflag, vflag);
    return;
  }
  if (scene_normal == SINTER) {
    eval_sinter_all(eflag, vflag);
    return;
  }
  if (damping_safe_dt > 0.0) {
    update_viscous_damping();
    if (uses_specialised_kernel())
      eval_affine<LARGE_DENS, MINDLIN, 1>(eflag, vflag);
    else
      eval_affine<ANY_NORMAL, ANY_TANGENTIAL, 1>(eflag, vflag);
    return;
  }
  const bool specialised = uses_specialised_kernel();
  if (specialised && scene_normal == HERTZ && scene_tangential == NO_FRICTION)
    eval_affine<HERTZ, NO_FRICTION>(eflag, vflag);
  else if (specialised && scene_normal == HERTZ)
    eval_affine<HERTZ, MINDLIN>(eflag, vflag);
  else if (specialised && scene_normal == VISCOPLASTIC)
    eval_tangential<VISCOPLASTIC>(eflag, vflag);
  else if (specialised)
    eval_affine<PLASTIC, MINDLIN>(eflag, vflag);
  else
    eval_tangential<ANY_NORMAL>(eflag, vflag);
}

// c_n and c_t of this step from the lightest particle's mass (the masses change with the
// mass scaling, the step with the adaptive step): one reduction per step, only with damping
void PairDp3d::update_viscous_damping()
{
  const double *rmass = atom->rmass;
  double lightest = std::numeric_limits<double>::max();
  for (int i = 0; i < atom->nlocal; i++)
    lightest = MIN(lightest, rmass ? rmass[i] : atom->mass[atom->type[i]]);
  double all = lightest;
  MPI_Allreduce(&lightest, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  viscous = dp3d::viscous_damping(damping_safe_dt, all, update->dt);
}

// The neighbor cutoff comes from each type's largest radius, taken when a run starts
// (init_style): a radius that has grown past it since (a law or fix that changes radii)
// could miss contacts. Checked on the steps that rebuild the neighbor lists, on this rank's
// particles: no communication.
void PairDp3d::check_radii() const
{
  const double *radius = atom->radius;
  const int *type = atom->type;
  const double *largest = maxrad;
  const int nlocal = atom->nlocal;
  int grown = -1;
  for (int i = 0; i < nlocal; i++)
    if (radius[i] > largest[type[i]]) {
      grown = i;
      break;
    }
  if (grown >= 0)
    error->one(FLERR, "pair dp3d: particle {} has grown to radius {:.6g} m, past {:.6g} m, "
               "the largest of its type when the run started, from which the neighbor "
               "cutoff was set: start a new run (the cutoff is refreshed at each run)",
               atom->tag[grown], radius[grown], maxrad[type[grown]]);
}

// the benchmarked hot paths, which have kernels of their own: frictionless Hertz,
// Hertz-Mindlin, plastic + Mindlin; under dp3D's viscous damping large_dens + Mindlin (the
// release's large_dens case with --dp3d-dynamics: with its law inlined, a fifth fewer
// instructions in the pair than the generic kernel, docs/performance.md)
bool PairDp3d::uses_specialised_kernel() const
{
  if (generic_kernel) return false;
  if (damping_safe_dt > 0.0) return scene_normal == LARGE_DENS && scene_tangential == MINDLIN;
  return (scene_normal == HERTZ &&
          (scene_tangential == NO_FRICTION || scene_tangential == MINDLIN)) ||
      (scene_normal == PLASTIC && scene_tangential == MINDLIN) ||
      (scene_normal == VISCOPLASTIC &&
       (scene_tangential == NO_FRICTION || scene_tangential == VISCOUS_SHEAR));
}

template <int NORMAL> void PairDp3d::eval_tangential(int eflag, int vflag)
{
  // type pairs with different tangential laws: the law per contact
  switch (scene_tangential) {
    case ANY_TANGENTIAL: eval_affine<NORMAL, ANY_TANGENTIAL>(eflag, vflag); break;
    case MINDLIN: eval_affine<NORMAL, MINDLIN>(eflag, vflag); break;
    case COULOMB: eval_affine<NORMAL, COULOMB>(eflag, vflag); break;
    case SHEAR: eval_affine<NORMAL, SHEAR>(eflag, vflag); break;
    case VISCOUS_SHEAR: eval_affine<NORMAL, VISCOUS_SHEAR>(eflag, vflag); break;
    default: eval_affine<NORMAL, NO_FRICTION>(eflag, vflag);
  }
}

template <int NORMAL, int TANGENTIAL, int DAMPED>
void PairDp3d::eval_affine(int eflag, int vflag)
{
  if (affine) eval_stats<NORMAL, TANGENTIAL, 1, DAMPED>(eflag, vflag);
  else eval_stats<NORMAL, TANGENTIAL, 0, DAMPED>(eflag, vflag);
}

// the tallies of a step start from zero (those of energy steps only, where the kernels add)
void PairDp3d::clear_tallies()
{
  for (double &v : contact_stats) v = 0.0;
  if (eflag_global && material_stress)
    std::fill(material_virial.begin(), material_virial.end(), 0.0);
  if (eflag_global && particle_stress)
    dp3d::zeroed_rows(memory, particle_virial, nmax_particle, atom->nmax,
                      atom->nlocal + atom->nghost, dp3d::particle_row::COUNT,
                      "pair:particle_virial");
}

template <int NORMAL, int TANGENTIAL, int AFFINE, int DAMPED>
void PairDp3d::eval_stats(int eflag, int vflag)
{
  clear_tallies();
  if (eflag_global) eval<NORMAL, TANGENTIAL, AFFINE, 1, DAMPED>(eflag, vflag);
  else eval<NORMAL, TANGENTIAL, AFFINE, 0, DAMPED>(eflag, vflag);
  // the shares tallied on ghost particles go back to their owners
  if (eflag_global && particle_stress && force->newton_pair) comm->reverse_comm(this);
}

template <int NORMAL, int TANGENTIAL, int AFFINE, int STATS, int DAMPED>
void PairDp3d::eval(int eflag, int /*vflag*/)
{
  // a constant where the kernel's laws say it (a friction law keeps the slip), else whether
  // the laws of the scene's pairs keep one
  const bool HISTORY = TANGENTIAL == MINDLIN || TANGENTIAL == SHEAR || TANGENTIAL == COULOMB ||
      NORMAL == PLASTIC || NORMAL == COATED || NORMAL == LARGE_DENS ||
      ((NORMAL == ANY_NORMAL || TANGENTIAL == ANY_TANGENTIAL) && layout.size() > 0);
  const int nh = nhistory;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double dt = update->dt;
  // setup() of a run recomputes forces: it must not advance the contact history
  const double dt_history = update->setupflag ? 0.0 : dt;

  // affine velocity gradient of a deforming orthogonal box: v_aff = L_dot/L * x
  double grad[3] = {0.0, 0.0, 0.0};
  if (AFFINE || STATS || NORMAL == VISCOPLASTIC || NORMAL == ANY_NORMAL) {
    grad[0] = domain->h_rate[0] / domain->h[0];
    grad[1] = domain->h_rate[1] / domain->h[1];
    grad[2] = domain->h_rate[2] / domain->h[2];
  }

  ContactHistoryTable table = {nullptr, nullptr, 0, 0};
  if (HISTORY) {
    table = history_table();
    if (table.nall != nlocal + atom->nghost)
      error->one(FLERR, "pair dp3d: contact history out of step with the neighbor list");
  }

  // large_dens's local densities, per particle (fix dp3d/local_density)
  const double *rho_now = rho_index >= 0 ? atom->dvector[rho_index] : nullptr;
  const double *rho_start = rho0_index >= 0 ? atom->dvector[rho0_index] : nullptr;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double radi = radius[i];
    const int itype = type[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = HISTORY ? table.touched[i] : nullptr;
    double *allhist = HISTORY ? table.values[i] : nullptr;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dp3d::dot3(del, del);
      const double radj = radius[j];
      const double radsum = radi + radj;
      if (rsq >= radsum * radsum || rsq == 0.0) {
        if (HISTORY) {
          touch[jj] = 0;
          double *h = &allhist[nh * jj];
          for (int k = 0; k < nh; k++) h[k] = 0.0;
        }
        continue;
      }
      const int jtype = type[j];
      const PairModel &m = model(itype, jtype);
      const dp3d::Contact c = dp3d::pair_contact(del, rsq, radi, radj);
      double *hist = HISTORY ? &allhist[nh * jj] : nullptr;
      if (HISTORY) touch[jj] = 1;
      // coated particles: delta_c = t_i + t_j, t = delta_c(material) R (Fig. 30)
      const double delta_coat =
          law_is<NORMAL>(m, COATED) ? m.coated.fraction_i * radi + m.coated.fraction_j * radj
                                    : 0.0;
      double a, fn_hertz;    // contact radius; repulsive part that limits friction
      int status;
      const bool dense = law_is<NORMAL>(m, LARGE_DENS);
      const double rho = dense ? mean_density(rho_now, i, j) : 0.0;
      const double rho0 = dense ? mean_density(rho_start, i, j) : 0.0;
      const bool viscous_law = law_is<NORMAL>(m, VISCOPLASTIC);
      const int friction = friction_of<TANGENTIAL>(m);
      // relative velocity of the contact point of i with respect to j
      double vr[3] = {0.0, 0.0, 0.0};
      if (STATS || DAMPED || friction != NO_FRICTION || viscous_law) {
        for (int k = 0; k < 3; k++) vr[k] = v[i][k] - v[j][k];
        if (AFFINE)
          for (int k = 0; k < 3; k++) vr[k] += grad[k] * del[k];
      }
      // d(delta)/dt, n from j to i; the positions move with the box's affine field whether
      // or not the slip counts it
      double closing_rate = 0.0;
      if (STATS || viscous_law) {
        closing_rate = -dp3d::dot3(vr, c.n);
        if (!AFFINE)
          for (int k = 0; k < 3; k++) closing_rate -= grad[k] * del[k] * c.n[k];
      }
      const double fn = NORMAL == LARGE_DENS
          ? large_dens_force(m, c.rstar, c.delta, hist, true, a, fn_hertz, status, rho, rho0,
                             false)
          : normal_force<NORMAL>(m, c.rstar, c.delta, delta_coat, hist, true, a, fn_hertz,
                                 status, rho, rho0, false, closing_rate);
      const bool rolling = sees_rotation<NORMAL>(m, status);

      double fsum[3] = {fn * c.n[0], fn * c.n[1], fn * c.n[2]};

      // dp3D's viscous normal damping acts on the particles, not in the stress
      double fdamp[3] = {0.0, 0.0, 0.0};
      if (DAMPED) {
        const double vn = dp3d::dot3(vr, c.n);
        for (int k = 0; k < 3; k++) fdamp[k] = -viscous.normal * vn * c.n[k];
      }
      // without friction a contact slides (zave's %stick: 0); dp3D counts its viscoplastic
      // contacts as sticking, friction or not (%stick 100, measured)
      bool slides = !viscous_law;
      if (friction != NO_FRICTION) {
        double wr[3], vtr[3];
        for (int k = 0; k < 3; k++) wr[k] = radi * omega[i][k] + radj * omega[j][k];
        dp3d::slip_velocity(c, vr, wr, rolling, vtr);

        double ft[3];
        if (friction == VISCOUS_SHEAR) {    // eq. (60)
          dp3d::viscous_shear_force(m.viscous_shear, c.rstar, c.delta, c.r, vtr, ft);
        } else {
          // |T| <= mu N_Hertz, eq. (4); mu times the plastic force on plastic contacts
          const double fs_crit = m.friction.mu * fn_hertz;
          slides = tangential_law<NORMAL>(friction, m, hist, c.n, vtr, a, dt_history, fs_crit,
                                          ft, status == PLASTIC_LOADING ||
                                                  status == PLASTIC_UNLOADING);
        }
        // dp3D's viscous tangential damping: in the stress, outside the Coulomb limit
        if (DAMPED)
          for (int k = 0; k < 3; k++) ft[k] -= viscous.tangential * vtr[k];
        for (int k = 0; k < 3; k++) fsum[k] += ft[k];

        // torques: lever arm from each centre to the contact plane
        if (rolling) {
          double nxft[3];
          dp3d::cross3(c.n, ft, nxft);
          for (int k = 0; k < 3; k++) torque[i][k] -= c.arm_i * nxft[k];
          if (newton_pair || j < nlocal)
            for (int k = 0; k < 3; k++) torque[j][k] -= c.arm_j * nxft[k];
        }
      }

      for (int k = 0; k < 3; k++) f[i][k] += fsum[k] + fdamp[k];
      if (newton_pair || j < nlocal)
        for (int k = 0; k < 3; k++) f[j][k] -= fsum[k] + fdamp[k];
      if (STATS) {
        // with newton off a contact with a ghost is seen by two ranks: half each
        const double w = (newton_pair || j < nlocal) ? 1.0 : 0.5;
        // a contact while it has a contact surface, as dp3D counts them (its zaver and
        // contacts, measured on the release's unl_rel); an overlap that eq. (10) has opened,
        // or a snapped adhesive one, is dp3D's ksnap
        if (a > 0.0) {
          dp3d::ContactMotion motion;
          motion.slides = slides;
          motion.closing_rate = closing_rate;
          dp3d::tally_contact(contact_stats, w, c, a, fn, status == PLASTIC_LOADING,
                              status == PLASTIC_UNLOADING, motion);
        } else {
          contact_stats[dp3d::STAT_KSNAP] += w;
        }
        contact_stats[dp3d::STAT_MAX_NR] = MAX(contact_stats[dp3d::STAT_MAX_NR],
                                               std::fabs(fn) * MAX(radi, radj));
        contact_stats[dp3d::STAT_LENS_VOLUME] += w * dp3d::lens_volume(radi, radj, c.r);
        if (material_stress || particle_stress)
          tally_branch_shares(i, j, itype, jtype, nlocal, newton_pair, w, c, del, fsum, fdamp);
      }
      if (evflag) {
        // elastic energy: 2/5 N delta (Hertz), 1/2 N delta (linear); not tallied (0) for
        // plastic contacts, whose work is dissipated
        // (nor for coated ones, whose branch 2 is not a Hertz energy)
        const double ecoef = law_is<NORMAL>(m, LINEAR) ? 0.5
            : ((law_is<NORMAL>(m, PLASTIC) || law_is<NORMAL>(m, COATED) ||
                law_is<NORMAL>(m, LARGE_DENS) || viscous_law) ? 0.0 : 0.4);
        const double evdwl = eflag ? ecoef * fn_hertz * c.delta : 0.0;
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fsum[0], fsum[1], fsum[2], del[0],
                     del[1], del[2]);
      }
    }
  }
}
