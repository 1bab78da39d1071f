// pair_style dp3d: dp3D contact laws between spheres.
// Thin LAMMPS plumbing; the laws themselves live in laws/*.h.
#ifndef DP3D_PAIR_DP3D_H
#define DP3D_PAIR_DP3D_H

#include "pair.h"

#include "contact_tally.h"
#include "laws/contact.h"
#include "plugin_columns.h"
#include "laws/contact_state.h"
#include "laws/adhesion.h"
#include "laws/bond_stiffness.h"
#include "laws/coated.h"
#include "laws/hertz.h"
#include "laws/large_dens.h"
#include "laws/plastic.h"
#include "laws/sintering.h"
#include "laws/tangential.h"
#include "laws/viscous_damping.h"
#include "laws/viscoplastic.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairDp3d : public Pair {
 public:
  // SEPARATED: no pair_coeff keyword; the law of a snapped-off adhesive plastic contact
  // (its BROKEN phase): gone while the spheres still overlap (eqs. 11-12, dp3D 3.6)
  // VISCOPLASTIC: eq. (58), whose force follows the contact's closing rate
  // STIFFNESS: the stiffness bond model, eqs. (35)-(37), with its own kernel (bonds,
  // broken bonds and unbonded contacts; pair_dp3d_bonds.cpp)
  // SINTER: the sintering mode's viscous necks, eqs. (43)-(44) and (50), with their own
  // kernel (pair_dp3d_sinter.cpp)
  enum Normal {
    HERTZ = 0, DMT = 1, JKR = 2, LINEAR = 3, PLASTIC = 4, COATED = 5, LARGE_DENS = 6,
    SEPARATED = 7, VISCOPLASTIC = 8, STIFFNESS = 9, SINTER = 10
  };
  // VISCOUS_SHEAR: eq. (60), from the slip velocity alone (no history)
  enum Tangential { NO_FRICTION = 0, MINDLIN = 1, COULOMB = 2, SHEAR = 3, VISCOUS_SHEAR = 4 };
  // template arguments of the generic kernel, which takes each contact's laws at run time
  // from its type pair's model (and its phase)
  static constexpr int ANY_NORMAL = -1;
  static constexpr int ANY_TANGENTIAL = -1;
  // The phase of a contact, its CONTACT_FLAG: touching (0); bonded (1: a yielded plastic
  // contact, a coated one on branch 2 of Fig. 30, a large_dens bond of eq. 19); broken (2:
  // an adhesive plastic contact snapped off, eq. 11; a large_dens bond broken, eq. 21)
  enum Phase { TOUCHING = 0, BONDED = 1, BROKEN = 2, NPHASES = 3 };
  enum Status { HERTZIAN = 0, PLASTIC_LOADING = 1, PLASTIC_UNLOADING = 2 };    // guide 5.8

  PairDp3d(class LAMMPS *);
  ~PairDp3d() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void *extract(const char *, int &) override;
  void setup() override;
  void transfer_history(double *, double *, int, int) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  // Contacts owned by this rank, each once over all ranks: for each, CONTACT_COLUMNS
  // values: tag i < tag j, overlap, contact radius a, normal force N (repulsive > 0),
  // the three tangential history values (on i), delta_max, the plastic flag, the contact
  // status (Status), the magnitude of the tangential force, and N_1 (large_dens, else 0),
  // appended to out. Returns the count.
  static constexpr int CONTACT_COLUMNS = dp3d::columns::contact::COUNT;
  int contact_list(std::vector<double> &out);
  // the stiffness bonds broken on this rank since the last call (plugin_columns.h,
  // bond_break), moved into out
  void take_bond_breaks(std::vector<double> &out)
  {
    out.swap(bond_break_rows);
    bond_break_rows.clear();
  }
  // a stiffness bond broken this step, between particles tag_i < tag_j, or a particle and
  // the object of dp3D's number tag_j (fix dp3d/object's); mode: dp3d::BondFracture
  // particle, centre: the particle whose stress broke it (part_hydrostatic) and where it is
  void record_bond_break(tagint tag_i, tagint tag_j, int mode, tagint particle = 0,
                         const double *centre = nullptr);

  // A particle against a rigid object of type jtype (guide 4.3): the same normal and
  // tangential laws as between particles, on the contact c of dp3d::object_contact (its
  // R* is R of the particle against a plane, n from the object to the particle centre);
  // v_obj: velocity of the object's surface at the contact; hist: this contact's history
  // (history_size() values); dt_history: 0 when the history must not advance. Sets the
  // force and torque on the particle; returns the normal force N (repulsive > 0).
  // normal_damping: the viscous normal force of pair_style dp3d viscous_damping on the
  // particle, which dp3D leaves out of the stress (zero without it); motion: whether the
  // contact slides and how fast its overlap grows (the zave statistics)
  double object_contact(int i, int jtype, const dp3d::Contact &c, const double *v_obj,
                        double *hist, double dt_history, double *force, double *torque_i,
                        int &status, double &a, double *normal_damping,
                        dp3d::ContactMotion &motion);
  int history_size() const { return layout.size(); }
  // The sintering kernel's contacts of the step, for fix dp3d/viscous_solve: each pair once
  // (its j a ghost where the pair crosses ranks), laws/sintering.h's SinterContact
  const std::vector<dp3d::SinterContact> &sinter_contacts() const { return sinter_list; }
  bool sintering() const { return scene_normal == SINTER; }
  // how far a bond holds, as a fraction of R_i + R_j (pair_style dp3d bond_reach)
  double bond_reach_fraction() const { return bond_reach; }
  // the elastic energy (J) of a stiffness contact with an object of normal force fn and
  // tangential force t: 1/2 fn^2 / k_n, and 1/2 t^2 / k_t on a bond (dp3D 3.6's C8)
  double stiffness_object_energy(double fn, double t, double rstar, int jtype, int itype,
                                 double flag) const
  {
    const dp3d::StiffnessBondParams &p = model(itype, jtype).bond;
    const double kn = 2.0 * p.kn * rstar, kt = dp3d::bond_tangential_stiffness(p, rstar);
    return 0.5 * fn * fn / kn + (flag == BONDED ? 0.5 * t * t / kt : 0.0);
  }
  // which values a contact's history holds, where (laws/contact_state.h)
  const dp3d::HistoryLayout &history_layout() const { return layout; }
  // values per contact in a history_file row after the tags: h_x h_y h_z delta_max flag N_1
  // (N_1: large_dens only; rows written before 2026-12-15 stop at flag), then, for bonds,
  // delta_0 theta_N theta_Tx theta_Ty theta_Tz (BOND_FILE_VALUES in all)
  static constexpr int HISTORY_FILE_VALUES = 6;
  static constexpr int BOND_FILE_VALUES = 11;

 protected:
  // The contact model of one type pair: its laws and one parameter struct per law
  // (laws/*.h), set by pair_coeff; model(j, i) is model(i, j) seen from type j (init_one)
  struct PairModel {
    int normal = HERTZ;              // the law of pair_coeff
    int tangential = NO_FRICTION;
    // the normal law that a contact of this pair follows in each phase (set_phases)
    int normal_in_phase[NPHASES] = {HERTZ, HERTZ, HERTZ};
    dp3d::HertzParams hertz;
    dp3d::AdhesionParams adhesion;
    dp3d::PlasticParams plastic;
    dp3d::CoatedParams coated;
    dp3d::LargeDensParams large_dens;
    dp3d::FrictionParams friction;
    dp3d::ViscoplasticParams viscoplastic;
    dp3d::ViscousShearParams viscous_shear;
    dp3d::StiffnessBondParams bond;
    dp3d::SinterParams sinter;
  };
  std::vector<PairModel> models;    // (ntypes + 1)^2, row i, column j
  int model_stride;                 // ntypes + 1
  const PairModel &model(int itype, int jtype) const
  {
    return models[itype * model_stride + jtype];
  }
  int rho_index, rho0_index;    // atom->dvector of the local densities (fix property/atom)
  double contact_density(int i, int j) const;     // rho_ij: the mean of the two particles'
  double contact_density0(int i, int j) const;
  double *maxrad;     // largest radius of each type, for the neighbor cutoff
  // the scene's laws when every type pair has the same, else ANY_NORMAL or ANY_TANGENTIAL
  int scene_normal, scene_tangential;
  int affine;                // add the affine velocity of the box to the contact slip
  int no_elasticity;         // plastic from the first contact (no_elasticity keyword)
  int prefactor_storakers;   // eq. (6) prefactor 2^(1-M/2) (docs/references.md section 1) instead of 2^(1-M)
  int rot_elast_only;        // non-elastic contacts neither see nor drive rotations
  int generic_kernel;        // 'kernel generic': no specialised kernel, also for the hot paths
  int bond_friction_limit;   // large_dens bonds: |T| <= mu N1 (dp3D 3.6), or mu N (0)
  double damping_safe_dt;    // 'viscous_damping D': dp3D's damping x safe_dt, or 0
  dp3d::ViscousDamping viscous;    // this step's coefficients (laws/viscous_damping.h)
  void update_viscous_damping();
  double bond_reach;         // a bond holds up to (R_i + R_j)(1 + bond_reach) apart: the
                             // neighbor cutoff of a scene with bonds
  int whole_slip;            // sliding keeps the whole slip in delta_t (dp3D 3.6), or cuts it
                             // back (laws/tangential.h)
  int material_stress;       // tally the per-material stress of eq. (64) on energy steps
  int particle_stress;       // tally each particle's branch virial on energy steps
  int nmax_particle;         // rows of particle_virial
  double **particle_virial;  // per particle: sum over its contacts of (R - delta/2) n_a F_b
  dp3d::HistoryLayout layout;    // the contact history the scene's laws declare
  int nhistory;              // values per contact of the NEIGH_HISTORY fix, as created
  class Fix *fix_history;    // LAMMPS's NEIGH_HISTORY fix, seen through a view
  std::string history_file;  // contact history to start from (a _histc converted to SI)
  bool history_pending;      // not yet applied to the contacts
  mutable bool chi_warned;   // the chi >= 0.1 warning of eq. (12) is given once
  void apply_history_file();
  double tangential_force_magnitude(int i, int j, double n_rep, const double *h, double a,
                                    const double *hist) const;
  double contact_gstar(const PairModel &m, const double *coated_hist) const;
  bool keeps_history() const;
  // the contacts' history in LAMMPS's NEIGH_HISTORY fix: per local particle i and neighbour
  // jj, touched[i][jj] (1 while in contact) and the nvalues values at of(i, jj)
  struct ContactHistoryTable {
    int **touched;
    double **values;
    int nvalues;
    int nall;    // particles (local + ghost) the fix's lists were built for
    double *of(int i, int jj) const { return &values[i][nvalues * jj]; }
  };
  ContactHistoryTable history_table() const;
  template <int NORMAL> bool sees_rotation(const PairModel &m, int status) const;
  bool uses_specialised_kernel() const;
  void check_radii() const;
  bool any_pair_uses(int normal_law, int tangential_law) const;
  // the normal law of model m's contacts: the scene's when every pair has it (a loop
  // invariant, which the compiler takes out of the kernel's loops), else the pair's
  int law_of(const PairModel &m) const
  {
    return scene_normal != ANY_NORMAL ? scene_normal : m.normal;
  }
  // whether the normal law of a contact of model m is law: a constant in a specialised kernel
  template <int NORMAL> bool law_is(const PairModel &m, int law) const
  {
    return NORMAL == ANY_NORMAL ? law_of(m) == law : NORMAL == law;
  }
  // the tangential law of a contact of model m: a constant in all but the mixed kernel
  template <int TANGENTIAL> static int friction_of(const PairModel &m)
  {
    return TANGENTIAL == ANY_TANGENTIAL ? m.tangential : TANGENTIAL;
  }
  static void set_phases(PairModel &m);
  // the law SEPARATED: a snapped-off contact (eqs. 11-12) is gone, as dp3D 3.6 has it (N = 0
  // while the spheres still overlap, docs/contact_laws.md)
  static double separated_contact(double &a, double &n_repulsive, int &status)
  {
    a = 0.0;
    n_repulsive = 0.0;
    status = PLASTIC_UNLOADING;
    return 0.0;
  }
  int contact_phase(const double *hist) const
  {
    return (int) layout.get(hist, dp3d::CONTACT_FLAG);
  }
  // Contact statistics of this rank, tallied on energy steps only (compute dp3d/state), in
  // the layout of contact_tally.h
  double contact_stats[dp3d::NSTATS];
  std::vector<double> bond_break_rows;    // take_bond_breaks's rows
  // Per type t, [6 t .. 6 t + 5]: this rank's sum over contacts of the branch vector from
  // the centre of the type-t particle to the contact point times the contact force, eq.
  // (64), in LAMMPS's virial order xx yy zz xy xz yz (compute dp3d/material_stress).
  std::vector<double> material_virial;

  void allocate();
  // eq. (64)'s shares of a contact, on energy steps (pair_dp3d_shares.h)
  void tally_branch_shares(int i, int j, int itype, int jtype, int nlocal, int newton_pair,
                           double w, const dp3d::Contact &c, const double *del,
                           const double *fsum, const double *fdamp);
  void clear_tallies();
  // the kernel of the stiffness bond model (pair_dp3d_bonds.cpp)
  template <int AFFINE, int STATS> void eval_bonds(int, int);
  void eval_bonds_stats(int, int);
  void bond_contact_values(const dp3d::Contact &c, const PairModel &m, const double *hist,
                           double &fn, double &t, double &a) const;
  // the kernel of the sintering mode (pair_dp3d_sinter.cpp)
  template <int AFFINE, int STATS> void eval_sinter(int, int);
  void eval_sinter_all(int, int);
  void sinter_contact_values(const dp3d::Contact &c, const PairModel &m, const double *hist,
                             double closing_rate, const double *vtr, double &fn, double &t,
                             double &a) const;
  void update_sinter_temperature();
  // only_bonds (guide 6): a contact never bonded carries no force, against a particle or an
  // object; a broken bond still pushes (dp3D 3.6, measured)
  int only_bonds;
  // T_expansion (laws/bond_stiffness.h, thermal_reference): pair_style dp3d bond_expansion
  // T0 with temperature v_NAME; the bonds' T - T0 this step (0 without)
  int bond_expansion;
  double bond_expansion_t0, bond_temperature_rise;
  // a bond's delta_0 at this step's temperature
  double bond_reference(const dp3d::StiffnessBondParams &p, double delta0, double radsum) const
  {
    return dp3d::thermal_reference(delta0, radsum, p.expansion, bond_temperature_rise);
  }
  // part_hydrostatic (laws/bond_stiffness.h): pair_style dp3d particle_strength v_NAME, the
  // packing's relative density; each particle's sum of hydrostatic shares this step, and
  // whether its bonds break (ghosts included)
  std::string particle_strength_variable;
  int particle_strength_ivar;
  std::vector<double> hydrostatic_sum;
  std::vector<double> particle_breaking;
  void flag_breaking_particles();
  // what the next reverse or forward communication carries
  enum CommMode { COMM_PARTICLE_ROWS = 0, COMM_HYDROSTATIC = 1, COMM_BREAKING = 2 };
  int comm_mode;
  std::string temperature_variable;    // pair_style dp3d temperature v_NAME, in K
  int temperature_ivar;
  double temperature_now;
  std::vector<double> sinter_mobility;    // Delta_b of each type pair at temperature_now
  std::vector<dp3d::SinterContact> sinter_list;
  // object_contact for the stiffness model: an unbonded spring, or a bond with the object
  double stiffness_object_contact(int i, const PairModel &m, const dp3d::Contact &c,
                                  const double *v_obj, double *hist, double dt_history,
                                  double *force, double *torque_i, int &status, double &a,
                                  double *normal_damping, dp3d::ContactMotion &motion);
  template <int NORMAL>
  double normal_force(const PairModel &m, double rstar, double delta, double delta_coat,
                      double *hist, bool update, double &a, double &n_repulsive,
                      int &status, double rho = 0.0, double rho0 = 0.0,
                      bool object = false, double closing_rate = 0.0) const;
  // large_dens's branch of normal_force, inlined into the large_dens kernel
  double large_dens_force(const PairModel &m, double rstar, double delta, double *hist,
                          bool update, double &a, double &n_repulsive, int &status,
                          double rho, double rho0, bool object) const;
  // DAMPED: the viscous damping, only in the generic kernel (a scene without it pays nothing)
  template <int NORMAL, int TANGENTIAL, int AFFINE, int STATS, int DAMPED> void eval(int, int);
  template <int NORMAL, int TANGENTIAL, int AFFINE, int DAMPED> void eval_stats(int, int);
  template <int NORMAL, int TANGENTIAL, int DAMPED = 0> void eval_affine(int, int);
  template <int NORMAL> void eval_tangential(int, int);
  template <int NORMAL>
  // plastic: the contact is loading or unloading plastically (shear's rule depends on it)
  // returns whether the contact slides
  bool tangential_law(int law, const PairModel &m, double *hist, const double *n,
                      const double *vtr, double a, double dt_history, double fs_crit,
                      double *ft, bool plastic) const;
  template <int NORMAL>
  double object_contact_law(int i, int jtype, const dp3d::Contact &c, const double *v_obj,
                            double *hist, double dt_history,
                            double *force, double *torque_i, int &status, double &a,
                            double *normal_damping, dp3d::ContactMotion &motion);
};

}    // namespace LAMMPS_NS

#endif
