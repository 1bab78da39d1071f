"""The columns of the plugin's outputs, by name: the one schema that the translator's
variables and the driver's readers use. lammps_plugins/plugin_columns.h numbers the same
names in the same order for the C++ side; tests/test_plugin_columns.py checks the two
agree, so a column is added or moved in both or the tests fail."""

from __future__ import annotations

# fix dp3d/box, global vector: the strain rates, their sum, the logarithmic strains of the
# box, the largest and the current |sigma| of the stress-controlled axes, the rate factor
BOX_VECTOR = ("epsxdot", "epsydot", "epszdot", "epsvdot", "strain_x", "strain_y", "strain_z",
              "sigma_abs_max", "sigma_abs", "rate_factor")
# compute dp3d/state, global vector: contacts, mean contact radius, max |N| R, the overlaps'
# lens volume, contacts loading and unloading plastically, snapped overlaps (dp3D's ksnap);
# then the sums that zave's percentages and means come from (lammps_plugins/contact_tally.h):
# Hertzian contacts unloading, contacts in tension, contacts sliding, a/(2R*), delta/(2R*),
# delta; the stiffness bonds that hold, the broken ones in contact, the stiffness model's
# sums of l_a F_a (xx yy zz) of its unbonded contacts (0), bonds (1) and broken bonds (2),
# and its elastic energy (J)
CONTACT_SUMS = ("elastic_unloading", "tensile", "sliding", "sum_a_2rstar", "sum_delta_2rstar",
                "sum_delta")
STATE_VECTOR = ("contacts", "mean_a", "max_nr", "lens_volume", "plastic_loading",
                "plastic_unloading", "ksnap", *CONTACT_SUMS, "bonds", "broken_bonds",
                *(f"virial_{c}_{part}" for part in range(3) for c in ("xx", "yy", "zz")),
                "elastic_energy", "small_sinter", "sinter_equil")
# compute dp3d/solid, global vector: the particles held now, their solid volume, mean radius
# and the standard deviation of their radii
SOLID_VECTOR = ("particles", "solid_volume", "mean_radius", "radius_deviation")
# fix dp3d/object, global vector: the particles' force on it, its R (r: a plane's position,
# a sphere's or cylinder's radius), its normal stress, its
# contacts and their normal push, VR, a sphere's centre or a cylinder's axis point, contacts
# loading and unloading plastically, the contacts' radii a summed, the state's sums, and
# (a cylinder) the particles' extent from its axis, max(distance + radius)
OBJECT_VECTOR = ("fx", "fy", "fz", "r", "stress", "contacts", "normal_force", "radial_rate",
                 "centre_x", "centre_y", "centre_z", "plastic_loading", "plastic_unloading",
                 "sum_a", *CONTACT_SUMS, "particles_reach", "span")
# a symmetric tensor's six components in LAMMPS's order: compute dp3d/particle_virial's
# per-atom columns, and each atom type's block of compute dp3d/material_stress's vector
TENSOR_COMPONENTS = ("xx", "yy", "zz", "xy", "xz", "yz")
# compute dp3d/particle_virial, per-atom array: TENSOR_COMPONENTS, then the other triangle of
# a virial that is not symmetric (yx: l_y F_x, l the branch vector, F the force); its
# global vector: the sums of yx zx zy over the particles
PARTICLE_VIRIAL_COLUMNS = (*TENSOR_COMPONENTS, "yx", "zx", "zy")
PARTICLE_VIRIAL_VECTOR = PARTICLE_VIRIAL_COLUMNS[len(TENSOR_COMPONENTS):]
# compute dp3d/contacts (pair dp3d's contact list), local array, one row per contact
CONTACT_COLUMNS = ("i", "j", "delta", "a", "n", "h_x", "h_y", "h_z", "delta_max", "flag",
                   "status", "t", "n1", "delta_0", "theta_n", "theta_tx", "theta_ty", "theta_tz")
# compute dp3d/bond_breaks, local array, one row per stiffness bond broken since its last
# call: the step, tag i < tag j (j an object's dp3D number for a bond with it), the mode (1
# tension, 2 shear)
# particle: the one whose stress broke it (part_hydrostatic; else 0), x y z its centre (m)
BOND_BREAK_COLUMNS = ("step", "i", "j", "mode", "particle", "x", "y", "z")
# fix dp3d/object, local array, one row per contact with the object (normal_x..z: the unit
# normal from the particle towards the object, as dp3D 3.6's _histc gives it; rstar: R*)
OBJECT_CONTACT_COLUMNS = ("tag", "delta", "a", "n", "t", "status", "h_x", "h_y", "h_z",
                          "delta_max", "flag", "n1", "normal_x", "normal_y", "normal_z",
                          "rstar")


def index(columns: tuple[str, ...]) -> dict[str, int]:
    """Name -> 0-based column, for reading a gathered row."""
    return {name: k for k, name in enumerate(columns)}


def ref(style: str, columns: tuple[str, ...], name: str) -> str:
    """A LAMMPS reference to one element: ref('f_dp3d_box', BOX_VECTOR, 'epsvdot') is
    'f_dp3d_box[4]' (LAMMPS counts from 1)."""
    return f"{style}[{columns.index(name) + 1}]"


def tensor_ref(style: str, component: str, block: int = 0) -> str:
    """A LAMMPS reference to one tensor component: tensor_ref('c_dp3d_pvirial', 'xy') is
    'c_dp3d_pvirial[4]'; block: the atom type's block of compute dp3d/material_stress,
    counted from 0 for type 1 (material 0)."""
    return f"{style}[{len(TENSOR_COMPONENTS) * block + TENSOR_COMPONENTS.index(component) + 1}]"
