// The statistics of a step's contacts that dp3D 3.6's zave, cstatus and log report, tallied
// by pair dp3d for the particle pairs (compute dp3d/state) and by each fix dp3d/object for
// its own contacts, in one layout. Each is a sum over the contacts (or a maximum, MAX_NR);
// the writers turn them into dp3D's means and percentages (docs/outputs.md).
#ifndef DP3D_CONTACT_TALLY_H
#define DP3D_CONTACT_TALLY_H

#include "laws/contact.h"

namespace dp3d {

enum ContactStat {
  STAT_CONTACTS,            // contacts with a contact surface, a > 0
  STAT_SUM_A,               // their contact radii a (m)
  STAT_MAX_NR,              // the largest |N| R over the overlaps (N m)
  STAT_LENS_VOLUME,         // the overlaps' lens volumes (m3)
  STAT_PLASTIC_LOADING,     // contacts loading plastically
  STAT_PLASTIC_UNLOADING,   // plastic contacts unloading elastically
  STAT_KSNAP,               // overlaps without a contact surface (dp3D's ksnap)
  STAT_ELASTIC_UNLOADING,   // Hertzian contacts whose overlap decreases (dp3D's kelastu)
  STAT_TENSILE,             // contacts pulling, N < 0 (dp3D's ktens)
  STAT_SLIDING,             // contacts sliding, |T| at the friction limit, or frictionless
  STAT_SUM_A_2RSTAR,        // a / (2 R*)
  STAT_SUM_DELTA_2RSTAR,    // delta / (2 R*)
  STAT_SUM_DELTA,           // delta (m)
  STAT_BONDS,               // bonds that hold (cstatus's bonded)
  STAT_BROKEN_BONDS,        // broken bonds in contact (cstatus's broken_bond)
  // the stiffness model's Love sums sum l_a F_a (a = x, y, z) of its unbonded contacts, its
  // bonds and its broken bonds (tstress C31-C39), walls included (fix dp3d/object adds its
  // own to the pair's on the steps it tallies)
  STAT_BOND_VIRIAL,
  // the stiffness model's elastic energy (J): 1/2 k_n u_n^2 of every contact that carries
  // a normal force, walls included, and 1/2 k_t u_t^2 of the bonds (tstress C8, as dp3D 3.6)
  STAT_ELASTIC_ENERGY = STAT_BOND_VIRIAL + 9,
  // the sintering mode's necks below a = 0.1 (2 R*) (cstatus's small_sinter), and at their
  // equilibrium size a_eq of eq. (49) (sinter_equil); the others are its sinter
  STAT_SMALL_SINTER,
  STAT_SINTER_EQUIL,
  NSTATS
};

// what a contact's motion says this step: whether it slides, and d(delta)/dt (m/s)
struct ContactMotion {
  bool slides = true;
  double closing_rate = 0.0;
  int bond_fracture = 0;    // a stiffness bond broken this step: its BondFracture mode
};

// one contact with a contact surface, of weight w (1, or 1/2 for a pair seen by two ranks);
// a contact neither loading nor unloading plastically is Hertzian (kelastl or kelastu)
inline void tally_contact(double *stats, double w, const Contact &c, double a, double fn,
                          bool plastic_loading, bool plastic_unloading,
                          const ContactMotion &motion)
{
  stats[STAT_CONTACTS] += w;
  stats[STAT_SUM_A] += w * a;
  if (plastic_loading) stats[STAT_PLASTIC_LOADING] += w;
  if (plastic_unloading) stats[STAT_PLASTIC_UNLOADING] += w;
  if (!plastic_loading && !plastic_unloading && motion.closing_rate < 0.0)
    stats[STAT_ELASTIC_UNLOADING] += w;
  if (fn < 0.0) stats[STAT_TENSILE] += w;
  if (motion.slides) stats[STAT_SLIDING] += w;
  const double per_2rstar = 0.5 / c.rstar;
  stats[STAT_SUM_A_2RSTAR] += w * a * per_2rstar;
  stats[STAT_SUM_DELTA_2RSTAR] += w * c.delta * per_2rstar;
  stats[STAT_SUM_DELTA] += w * c.delta;
}

}    // namespace dp3d

#endif
