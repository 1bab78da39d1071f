// Registration of the dp3d-lmp styles with LAMMPS.
#include "lammpsplugin_abi.h"

#include "lammps.h"
#include "compute_dp3d_contacts.h"
#include "compute_dp3d_bond_breaks.h"
#include "compute_dp3d_material_stress.h"
#include "compute_dp3d_particle_virial.h"
#include "compute_dp3d_radical_cell.h"
#include "compute_dp3d_state.h"
#include "compute_dp3d_force_error.h"
#include "compute_dp3d_kinetic_energy.h"
#include "compute_dp3d_solid.h"
#include "fix_dp3d_box.h"
#include "fix_dp3d_halt.h"
#include "fix_dp3d_timestep.h"
#include "fix_dp3d_viscous_solve.h"
#include "fix_dp3d_mass_scale.h"
#include "fix_dp3d_wall_affine.h"
#include "fix_dp3d_object.h"
#include "fix_dp3d_velocity_reset.h"
#include "fix_dp3d_imposed.h"
#include "fix_dp3d_local_density.h"
#include "fix_dp3d_bond_reach.h"
#include "pair_dp3d.h"
#include "utils.h"

#include <cstring>

#ifndef DP3D_LAMMPS_VERSION
#error "DP3D_LAMMPS_VERSION must be defined by the build (the pinned wheel's lmp->version)"
#endif

using namespace LAMMPS_NS;

static void *pair_dp3d_creator(void *lmp)
{
  return (void *) new PairDp3d((LAMMPS *) lmp);
}

static void *fix_dp3d_box_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dBox((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_bond_reach_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dBondReach((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_halt_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dHalt((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_timestep_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dTimestep((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_viscous_solve_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dViscousSolve((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_mass_scale_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dMassScale((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_wall_affine_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dWallAffine((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_velocity_reset_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dVelocityReset((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_imposed_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dImposed((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_object_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dObject((LAMMPS *) lmp, argc, argv);
}

static void *fix_dp3d_local_density_creator(void *lmp, int argc, char **argv)
{
  return (void *) new FixDp3dLocalDensity((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_state_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dState((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_solid_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dSolid((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_force_error_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dForceError((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_kinetic_energy_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dKineticEnergy((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_material_stress_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dMaterialStress((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_particle_virial_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dParticleVirial((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_radical_cell_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dRadicalCell((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_bond_breaks_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dBondBreaks((LAMMPS *) lmp, argc, argv);
}

static void *compute_dp3d_contacts_creator(void *lmp, int argc, char **argv)
{
  return (void *) new ComputeDp3dContacts((LAMMPS *) lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmpptr, void *handle, void *regfunc)
{
  auto *lmp = (LAMMPS *) lmpptr;

  // Refuse to register into a LAMMPS other than the one we were built for:
  // the styles use class layouts of that exact version.
  if (strcmp(lmp->version, DP3D_LAMMPS_VERSION) != 0) {
    utils::logmesg(lmp,
                   "ERROR: dp3d plugin refused: it was built for LAMMPS version '{}' but was loaded "
                   "into LAMMPS version '{}'. Reinstall dp3d-lmp against the pinned lammps wheel.\n",
                   DP3D_LAMMPS_VERSION, lmp->version);
    return;
  }

  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = DP3D_LAMMPS_VERSION;
  plugin.author = "dp3d-lmp developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "dp3d";
  plugin.info = "dp3D contact laws: Hertz, linear, DMT, JKR, plastic, coated; Hertz-Mindlin, Coulomb, shear";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_dp3d_creator;
  reg(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "dp3d/box";
  plugin.info = "dp3D box loading: strain rates, stress and pressure control, affine axes";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_box_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/bond_reach";
  plugin.info = "keeps stiffness bonds apart through neighbor-list builds (pair dp3d adds it)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_bond_reach_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/halt";
  plugin.info = "ends the run when a variable is non-zero, asking only for its own computes";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_halt_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/timestep";
  plugin.info = "dp3D's adaptive time step from the mean contact radius";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_timestep_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/viscous_solve";
  plugin.info = "quasi-static velocities and box rates of a packing of viscous necks (sintering)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_viscous_solve_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/mass_scale";
  plugin.info = "mass upscaling that follows the mean pressure (a constant inertial number)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_mass_scale_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/wall_affine";
  plugin.info = "affine motion of the particles between two planes, as dp3D moves them";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_wall_affine_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/object";
  plugin.info = "dp3D objects (plane, sphere, cylinder): pair dp3d's laws, guide 4.4 motion";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_object_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/velocity_reset";
  plugin.info = "dp3D's velocity reset: each particle stops where its force stops pushing it";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_velocity_reset_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/imposed";
  plugin.info = "dp3D's imposed particle motions and force rates (deltax= deltar= deltaFz=)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_imposed_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/local_density";
  plugin.info = "local Voronoi density of each particle for large_dens, guide eq. (18)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_dp3d_local_density_creator;
  reg(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "dp3d/state";
  plugin.info = "contact statistics of pair dp3d: contacts, mean a, max N R";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_state_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/solid";
  plugin.info = "the packing's particles: number, solid volume, mean radius, deviation";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_solid_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/kinetic_energy";
  plugin.info = "the particles' kinetic energy with the affine field, as dp3D counts it";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_kinetic_energy_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/force_error";
  plugin.info = "dp3D's force error: the particles' mean |net contact force| / largest";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_force_error_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/contacts";
  plugin.info = "contacts of pair dp3d as a local array: tags, overlap, a, N, history";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_contacts_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/bond_breaks";
  plugin.info = "the stiffness bonds pair dp3d broke since the last call (dp3D's fract_bonds)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_bond_breaks_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/material_stress";
  plugin.info = "stress partition per material of pair dp3d, guide eq. (64)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_material_stress_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/particle_virial";
  plugin.info = "each particle's share of the contact virial, guide eqs. (61)-(64)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_particle_virial_creator;
  reg(&plugin, lmp);

  plugin.name = "dp3d/radical_cell";
  plugin.info = "radical Voronoi cell volumes bounded by the objects (large_dens, eq. 18)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_dp3d_radical_cell_creator;
  reg(&plugin, lmp);
}
