// The columns of the plugin's outputs, 0-based here (LAMMPS's references count from 1;
// COUNT: how many), in the order of translators/plugin_columns.py, the schema the
// translator and the driver read them by; tests/test_plugin_columns.py checks that both
// list the same names in the same order.
#ifndef DP3D_PLUGIN_COLUMNS_H
#define DP3D_PLUGIN_COLUMNS_H

namespace dp3d {
namespace columns {

// fix dp3d/box, global vector
namespace box {
enum {
  EPSXDOT, EPSYDOT, EPSZDOT, EPSVDOT, STRAIN_X, STRAIN_Y, STRAIN_Z, SIGMA_ABS_MAX, SIGMA_ABS,
  RATE_FACTOR, COUNT
};
}

// compute dp3d/state, global vector
namespace state {
enum {
  CONTACTS, MEAN_A, MAX_NR, LENS_VOLUME, PLASTIC_LOADING, PLASTIC_UNLOADING, KSNAP,
  ELASTIC_UNLOADING, TENSILE, SLIDING, SUM_A_2RSTAR, SUM_DELTA_2RSTAR, SUM_DELTA, BONDS,
  BROKEN_BONDS, VIRIAL_XX_0, VIRIAL_YY_0, VIRIAL_ZZ_0,
  VIRIAL_XX_1, VIRIAL_YY_1, VIRIAL_ZZ_1, VIRIAL_XX_2, VIRIAL_YY_2, VIRIAL_ZZ_2,
  ELASTIC_ENERGY, SMALL_SINTER, SINTER_EQUIL, COUNT
};
}

// compute dp3d/solid, global vector
namespace solid {
enum { PARTICLES, SOLID_VOLUME, MEAN_RADIUS, RADIUS_DEVIATION, COUNT };
}

// fix dp3d/object, global vector
namespace object {
enum {
  FX, FY, FZ, R, STRESS, CONTACTS, NORMAL_FORCE, RADIAL_RATE, CENTRE_X, CENTRE_Y,
  CENTRE_Z, PLASTIC_LOADING, PLASTIC_UNLOADING, SUM_A, ELASTIC_UNLOADING, TENSILE, SLIDING,
  SUM_A_2RSTAR, SUM_DELTA_2RSTAR, SUM_DELTA, PARTICLES_REACH, SPAN, COUNT
};
}

// a symmetric tensor's six components, in LAMMPS's order: compute dp3d/particle_virial's
// per-atom columns, and each atom type's block of compute dp3d/material_stress's vector
namespace tensor {
enum { XX, YY, ZZ, XY, XZ, YZ, COUNT };
}

// compute dp3d/particle_virial, per-atom array: the tensor's six components, then the
// other triangle of a virial that is not symmetric (YX: l_y F_x ...); its global vector
// holds the sums of YX ZX ZY over the particles
namespace particle_virial {
enum { XX, YY, ZZ, XY, XZ, YZ, YX, ZX, ZY, COUNT };
constexpr int TRANSPOSED = YX, TRANSPOSED_COUNT = COUNT - YX;
}

// compute dp3d/contacts (pair dp3d's contact list), local array
namespace contact {
enum {
  I, J, DELTA, A, N, H_X, H_Y, H_Z, DELTA_MAX, FLAG, STATUS, T, N1, DELTA_0, THETA_N, THETA_TX,
  THETA_TY, THETA_TZ, COUNT
};
}

// compute dp3d/bond_breaks, local array: the stiffness bonds broken since its last call
// (tag i < tag j, or a particle and dp3D's number of an object), their mode (1 tension,
// 2 shear)
// (PARTICLE: the particle whose stress broke it, part_hydrostatic, else 0; X Y Z its centre)
namespace bond_break {
enum { STEP, I, J, MODE, PARTICLE, X, Y, Z, COUNT };
}

// fix dp3d/object, local array (NORMAL_X..Z: the unit normal from the particle towards
// the object, as dp3D 3.6's _histc gives it; RSTAR: the contact's R*)
namespace object_contact {
enum {
  TAG, DELTA, A, N, T, STATUS, H_X, H_Y, H_Z, DELTA_MAX, FLAG, N1, NORMAL_X, NORMAL_Y,
  NORMAL_Z, RSTAR, COUNT
};
}

}    // namespace columns
}    // namespace dp3d

#endif
