// fix dp3d/object: a rigid object of the coordinate file (guide 4.3: plane, sphere or
// cylinder) that touches the particles through pair dp3d's laws and moves as guide 4.4
// says (eqs. 66-70), its motion evaluated exactly in time.
#ifndef DP3D_FIX_DP3D_OBJECT_H
#define DP3D_FIX_DP3D_OBJECT_H

#include "fix.h"
#include "contact_tally.h"
#include "laws/box_control.h"
#include "laws/radical_cell.h"
#include "plugin_columns.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixDp3dObject : public Fix {
 public:
  FixDp3dObject(class LAMMPS *, int, char **);
  ~FixDp3dObject() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  double particles_reach();    // [21], computed once per step
  double span();               // [22]
  std::string opposite_id;     // 'opposite ID': the plane across the packing from this one
  FixDp3dObject *opposite = nullptr;
  bigint reach_step = -1;
  double reach_now = 0.0;
  // where the object is now, as a wall of the particles' Voronoi cells (large_dens)
  dp3d::CellWall cell_wall() const;
  double current_time() const;
  double surface_size(double t) const;    // size_at, and a plane's master's displacement

  // each local particle's share of Love's sum, eq. (64), from its contact with this object,
  // its contact force and that force's magnitude (the pair's rows, per_atom_rows.h), filled
  // on the energy steps of a pair with 'particle_stress yes'; nullptr unless it holds this
  // step's (compute dp3d/particle_virial, compute dp3d/force_error)
  const double *const *particle_virial() const;
  // this step's per-particle contact rows (per_atom_rows.h): the pair's (nullptr where this
  // rank holds no particle) and those of every fix dp3d/object; an error naming `style` (the
  // compute that reads them) where the contacts were not tallied on this step or the pair
  // keeps no rows (it needs 'particle_stress yes')
  struct ContactRows {
    double **pair;
    std::vector<const double *const *> objects;
  };
  static ContactRows contact_rows_of_this_step(class LAMMPS *lmp, class Pair *pair,
                                               const char *style);

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

 protected:
  enum Kind { PLANE = 0, SPHERE = 1, CYLINDER = 2 };
  int kind;
  double vec[3];         // plane: unit normal away from the particles (eq. 65); sphere:
                         // centre at t0; cylinder: unit axis
  double size0;          // plane R, sphere or cylinder radius, at time t0
  double point[3];       // cylinder: a point of the axis (C_cyl)
  double follow_velocity[3];   // 'follow': the master's velocity V exp(W t), eq. (69)
  double follow_rate[3];
  int orbiting;           // 'orbit': a slave of a spinning cylinder (eqs. 69-70)
  double orbit_point[3], orbit_spin[3];    // a point on the master's axis, its irota
  void orbit_velocity(const double *xc, double *v) const;    // spin x (xc - point)
  void place_at(double t, const double *disp, double *centre, double *axis_point) const;
  void follow_displacement(double t, double *disp, double *disp_rate) const;
  int inside;            // cylinder: the particles are inside it
  double t0;             // simulation time at which the object is as given
  int object_type;       // atom type of the object's material
  double rate[4];        // guide 4.4's four values (VX VY VZ VR)
  double spin[3];        // cylinder: angular velocity (irota, eq. 70)
  int axis;              // the box axis of a plane's normal or a cylinder's axis, or -1
  class PairDp3d *pair;
  int nhistory;
  double **history;      // per particle: the contact history with this object
  // stiffness bonds with this plane (pair dp3d's stiffness model): where a contact's flag
  // is kept, and how far a bond holds (the pair's bond_reach, times R)
  bool bonds_to_planes = false;
  int bond_flag_offset = 0;
  double bond_reach = 0.0;
  double *pair_stats = nullptr;    // pair dp3d's contact tallies, where the split adds up
  tagint dp3d_number = 0;          // 'number N': dp3D's number of the object, or 0
  int nmax_history;
  int slip_affine;    // 'slip affine': the slip leaves the particle's own velocity out
  double **object_virial;    // per local particle: see particle_virial()
  int nmax_virial;
  bigint virial_step;        // the step object_virial holds, or -1
  // this rank's force on the object (3), normal push, and from TOTAL_TALLY on the tally of
  // its contacts (contact_tally.h: their number, plastic statuses, a, ...)
  static constexpr int TOTAL_NORMAL_FORCE = 3, TOTAL_TALLY = 4;
  static constexpr int NTOTALS = TOTAL_TALLY + dp3d::NSTATS;
  double local[NTOTALS];
  double total[NTOTALS];
  int reduced;
  int maxlocal;          // rows of array_local allocated

  static constexpr int LOCAL_COLUMNS = dp3d::columns::object_contact::COUNT;
  std::vector<double> rows;    // this step's contacts, LOCAL_COLUMNS values each
  void publish_rows();
  std::string history_file;    // contact history to start from (a _histc, SI)
  void apply_history_file();
  double size_at(double t) const;    // size0 x growth since t0 (its own, or its leader's)
  double growth_at(double t) const;  // size / size0: exp(VR (t - t0)), eq. (66), piecewise
                                     // where a stress controller changes VR
  double radial_rate() const;        // (1/R) dR/dt now

  void reduce_totals();              // this step's totals over all ranks, once
  double stress_now();               // -N / area (dp3D's sign), 0 without an area

  // stress control (guide 4.5, stress_ref): VR follows the stress on this object
  std::string area_variable;   // equal-style variable: the area the stress divides by
  int area_ivar;
  int controlled;
  double target, sref, gain, rate0;
  int pid;
  double ki, kd, tau;
  dp3d::PidState pid_state;
  double t_ref, growth_ref;    // growth_at(t) = growth_ref exp(VR (t - t_ref))
  int control_started;
  std::string factor_box_id;   // 'rate_factor ID': VR follows that box's rate multiplier
  class FixDp3dBox *factor_box = nullptr;
  std::string leader_id;       // 'scale_with ID': R scales as the leader's (a plane opposite a
  FixDp3dObject *leader;       // stress-controlled one)
};

}    // namespace LAMMPS_NS

#endif
