"""Write the LAMMPS input of a dp3D case (pure Python: no LAMMPS import).

Files written into the translation folder:

- ``case.data``  atoms (type = material + 1), box
- ``case.lmp``   all the physics: units, laws, box motion, termination
- ``in.dp3d``    ``include case.lmp``, then outputs and the run loop, for ``lmp -in``
- ``dp3d_case.json``  what the dp3d-lmp tools need to map results back to dp3D files
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

from .bonds import (
    BOND_KEYS,
    BOND_REACH,
    BONDS_CLASS,
    bond_history_text,
    bond_style_words,
    bonded_material_pairs,
    check_bonds,
    equivalent_materials,
    heated_bonds,
    object_bond_texts,
    stiffness_laws,
    uses_bonds,
)
from .contact_model import (
    Adhesion,
    Coated,
    ContactModel,
    Coulomb,
    Hertz,
    LargeDens,
    Law,
    LinearElasticity,
    Mindlin,
    PairLaws,
    Plastic,
    Viscoplastic,
    ViscousShear,
)
from .coordfile import CoordFile, ObjectKind
from .dynamics import resolve_dynamics
from .errors import Dp3dInputError, NotSupportedYet
from .histc import (
    DISPLACEMENT_HISTORY,
    mindlin_displacements,
    read_histc,
    si_history_text,
    si_object_history_text,
    tangential_unit,
)
from .imposed import imposed_commands, imposed_words
from .input_dp3d import Case
from .lammps_syntax import (
    box_fix,
    compute,
    equal,
    exact,
    fix,
    largest_of,
    pair_coeff,
    per_atom,
    reduce,
    rounded,
)
from .large_dens import (
    HARTHONG_NAMES,
    REFRESH_STRAIN,
    VORONOI_GHOST_DIAMETERS,
    LargeDensLaw,
    check_large_dens,
    extent_axes_arg,
    f_nu_factor,
    large_dens_d1,
    large_dens_law,
    local_density_commands,
    read_initial_densities,
)
from .numerics import (
    STEP_PERIOD,
    Numerics,
    ViscousSolve,
    bond_step,
    choose_numerics,
    effective_modulus,
    effective_shear_modulus,
    viscoplastic_numerics,
)
from .objects import (
    ObjectFix,
    area_formulas,
    bounded_axes,
    follow_rate_factor,
    object_ref,
    packing_frame,
    plane_fixes,
    rate_factor_refusal,
    reference_stress_formula,
    shared_references,
    stress_references,
    wall_affine_commands,
    walled_strain_rates,
    with_opposites,
)
from .packing_checks import (
    check_coincident_centres,
    check_history_overlaps,
    check_objects,
    outside_periodic_box,
)
from .plugin_columns import (
    BOX_VECTOR,
    PARTICLE_VIRIAL_VECTOR,
    SOLID_VECTOR,
    STATE_VECTOR,
    TENSOR_COMPONENTS,
    ref,
    tensor_ref,
)
from .printed_strain import printed_strain_commands
from .quasi_static import (
    FERROR_VARIABLE,
    KIN_ENERGY_VARIABLE,
    VMAX_VARIABLE,
    box_rate_control,
    ferror_target,
    kin_energy_every,
    kin_energy_target,
    rate_control,
    upscaled,
    vmax_target,
    vmax_time_unit,
)
from .reference_volume import (
    ReferenceVolume,
    check_inside,
    check_marked,
    marked_reference,
    read_reference,
    reference_commands,
    reference_path,
)
from .scene import AxisLoad, BoxLoading, Material, Outputs
from .sintering import (
    DT_MIN,
    DT_START,
    KELVIN_OFFSET,
    SINTER_RUN_CHUNK,
    SOLVE_ITERATIONS,
    SOLVE_TOLERANCE,
    STRAIN_PER_SAFE_DT,
    check_sintering,
    largest_step,
    log_units,
    mobility_note,
    outside_sintering,
    sintering_laws,
    stress_targets,
    temperature_formula,
    temperature_stages,
)
from .strength import EQ6_DEFAULTS, harthong_sigma_star, sigma_star
from .stress_ref import check_stress_ref, controller, object_stress_control
from .support import check_supported
from .termination import opposed_stress_targets, termination_warnings
from .thermal_expansion import check_heated, expansion_given
from .units import (
    LENGTH_SCALES,
    RADIUS_WARN_RANGE_M,
    density_si,
    dp3d_units,
    dp3d_ups_per_density_factor,
    resolve_length_unit,
)

RUN_CHUNK = 100          # steps between two checks of the output schedule (run_chunk)
SCHEDULE_BLOCKS = ("writing output files", "writing coordinate files",
                   "writing contact history files")
# Every chunk continues one long run: 'start 0 stop ...' keeps time-dependent fixes
# counting from step 0, 'pre no' skips the re-initialisation between chunks.
CHUNK_KEYWORDS = "start 0 stop 1000000000000 pre no post no"
# lmp -in in.dp3d: one run of at most LAMMPS's largest step count, one summary at its end
LMP_MAX_STEPS = 2**31 - 1
LMP_RUN_KEYWORDS = "start 0 stop 1000000000000 pre no post yes"
DEFAULT_SKIN_FACTOR = 0.1  # neighbour skin, in mean particle diameters
VERSION = "0.1.0"
# the case's coordinate file, copied into the run folder ('dp3d-lmp coord' reads it there)
COORDINATE_COPY = "case_coordinates"

def _box(name: str) -> str:
    """fix dp3d_box's vector element (plugin_columns.py)."""
    return ref("f_dp3d_box", BOX_VECTOR, name)


def _solid(name: str) -> str:
    """compute dp3d_solid's vector element (plugin_columns.py)."""
    return ref("c_dp3d_solid", SOLID_VECTOR, name)


def _state(name: str) -> str:
    """compute dp3d_state's vector element (plugin_columns.py)."""
    return ref("c_dp3d_state", STATE_VECTOR, name)


def mean_contact_radius(objects: list[ObjectFix]) -> list[str]:
    """The variables of dp3D's amean/R: the contacts' radii a summed and counted over the
    particle pairs and the objects' contacts, over the mean particle radius."""
    total_a = "+".join([f"{_state('mean_a')}*{_state('contacts')}",
                        *(object_ref(o.fix_id, "sum_a") for o in objects)])
    count = "+".join([_state("contacts"), *(object_ref(o.fix_id, "contacts") for o in objects)])
    if not objects:
        return [equal("dp3d_aoR", f"{_state('mean_a')}/v_dp3d_mean_radius")]
    return [equal("dp3d_all_contacts", count),
            equal("dp3d_aoR", f"ternary(v_dp3d_all_contacts>0,({total_a})/v_dp3d_all_contacts"
                  "/v_dp3d_mean_radius,0.0)")]


@dataclass
class Translation:
    case: Case
    coord: CoordFile
    length_unit: str
    numerics: Numerics
    data: str
    case_lmp: str
    meta: dict
    notes: list[str] = field(default_factory=list)
    extra_files: dict[str, str] = field(default_factory=dict)

    def in_dp3d(self, folder: Path) -> str:
        dump_every, chunk = self.meta["dump_every"], self.meta["run_chunk"]
        elements = " ".join(f"material_{m}" for m in range(self.meta["atom_types"]))
        return f"""# LAMMPS input for {self.meta['case_dir']}, generated by dp3d-lmp {VERSION}.
# The physics is in case.lmp; this file adds outputs and the run loop that
# dp3d-lmp also uses, so both follow the same trajectory. The folder travels: every
# path is relative to dp3d_dir, this folder. Run it from inside the folder,
#     lmp -in in.dp3d          (or: mpirun -np 4 lmp -in in.dp3d)
# or from elsewhere, naming the folder:
#     lmp -var dp3d_dir {folder.name} -in {folder.name}/in.dp3d
variable dp3d_dir index .
include ${{dp3d_dir}}/case.lmp

thermo_style custom step time dt v_dp3d_density v_dp3d_pressure v_dp3d_z v_dp3d_aoR ke
thermo_modify norm no
thermo {dump_every}
shell mkdir ${{dp3d_dir}}/dumps
# 'material' is the dp3D material number (LAMMPS type = material + 1: type 1 is material 0,
# the objects'); 'element' names it (material_N), as OVITO shows the particle types.
# Positions and radii in metres (units si). OVITO reads dumps/coord.*.lammpsdump as one
# sequence (the last step's dump included), MDAnalysis by their extension (docs/tools.md)
variable dp3d_material atom type-1
dump dp3d_coord all custom {dump_every} ${{dp3d_dir}}/dumps/coord.*.lammpsdump &
  id type element v_dp3d_material x y z radius
dump_modify dp3d_coord sort id format float %20.12e format 4 %.0f colname v_dp3d_material material &
  element {elements}

run 0 post no
# one run, which fix dp3d_halt ends at the step the termination conditions are met
# (dp3d-lmp runs the same steps in chunks of {chunk}, writing dp3D's files between them)
run {LMP_MAX_STEPS} {LMP_RUN_KEYWORDS}
run 0 post no
write_dump all custom ${{dp3d_dir}}/dumps/coord.$(step).lammpsdump &
  id type element v_dp3d_material x y z radius &
  modify sort id format float %20.12e format 4 %.0f colname v_dp3d_material material &
  element {elements}
print "dp3d: terminated at step $(step) time $(time) density $(v_dp3d_density)"
"""

    def write(self, folder: str | Path) -> Path:
        out = Path(folder).resolve()
        out.mkdir(parents=True, exist_ok=True)
        (out / "case.data").write_text(self.data)
        (out / "case.lmp").write_text(self.case_lmp)
        (out / "in.dp3d").write_text(self.in_dp3d(out))
        (out / "dp3d_case.json").write_text(json.dumps(self.meta, indent=1) + "\n")
        if self.coord.path:    # labels, flags, objects and bonds travel with the folder
            (out / COORDINATE_COPY).write_bytes(Path(self.coord.path).read_bytes())
        for name, text in self.extra_files.items():
            (out / name).write_text(text)
        return out


def translate(case: Case, coord: CoordFile, case_dir: str | Path,
              length_unit: str | None = None, plastic_options: dict[str, str] | None = None
              ) -> Translation:
    """plastic_options: 'prefactor' and 'sigma_mixing' of guide eq. (6), each 'storakers'
    (what dp3D 3.6 computes, measured in docs/contact_laws.md: the default) or 'printed'
    (the guide's text)."""
    plastic_options = dict(plastic_options or {})
    check_supported(case)
    check_stress_ref(case, coord)
    # large_dens in the viscoplasticity mode only changes the viscoplastic law (M =
    # Mstrain: viscoplastic_laws), none of the elasto-plastic large_dens machinery
    large_dens = (large_dens_law(case, plastic_options.get("large_dens_slope", "dp3d"))
                  if case.mode != "viscoplasticity" else None)
    notes = list(case.warnings)
    notes += check_large_dens(case, large_dens_d1(case))
    bonded = uses_bonds(case)
    if bonded:
        if case.mode != "elasto_plasticity":
            b = case.block(BONDS_CLASS)
            raise NotSupportedYet(f"not supported yet: bonds in the {case.mode} mode (dp3D's "
                                  "stiffness bonds are measured in the elasto_plasticity "
                                  "mode; guide 2.12)", case.path, b.line if b else None)
        notes += check_bonds(case, coord)
    elif coord.bonds:
        notes.append(f"WARNING: {coord.path}: its {len(coord.bonds)} bonded contacts carry no "
                     "force without 'bonds' under '# elasto_plasticity and jamming key "
                     "words:' (guide 6); the _coord files list them unchanged")
    if coord.ignored_bond_lines:
        notes.append(f"WARNING: {coord.path}: {coord.ignored_bond_lines} lines after the "
                     f"{len(coord.bonds)} bond pairs that 'bonded contacts (i,j):' announces "
                     "are ignored, as dp3D 3.6 ignores them")
    length_unit, unit_how = resolve_length_unit(coord, length_unit)
    notes.append(f"length unit of the coordinate file: {unit_how}")
    scale = LENGTH_SCALES[length_unit]
    radii = [p.radius * scale for p in coord.particles]
    lo, hi = RADIUS_WARN_RANGE_M
    if min(radii) < lo or max(radii) > hi:
        notes.append(f"WARNING: radii from {min(radii):.3g} to {max(radii):.3g} m fall outside "
                     f"[{lo:g} m, {hi:g} m]: check the length unit (--length-unit, "
                     "docs/units.md)")
    elif coord.column_header is None and length_unit == "mm" and max(radii) < 1.0e-6:
        notes.append(f"WARNING: every radius is below 1 microm ({max(radii):.3g} m at most) "
                     "when read in mm, dp3D's unit; a coordinate file written in metres (by "
                     "dp3d-lmp before 2026-12-15) needs --length-unit m (docs/units.md)")

    # the materials of the particles and of the objects (guide 4.3: usually 0)
    present = sorted({p.material for p in coord.particles} | {o.material for o in coord.objects})
    young = case.material_values("elastic parameters", "E")
    mats: dict[int, Material] = {}
    particle_materials = {p.material for p in coord.particles}
    for m in present:
        ro = case.material_value("density", "ro", m)
        if bonded:    # K_N and K_T in place of E (checked by stiffness_laws)
            mats[m] = Material(0.0, 0.0, density_si(ro))
        elif young.get(m, 0.0) <= 0.0:      # E has no default: it must be given
            raise Dp3dInputError(f"E({m}) must be defined and > 0: particles or objects of "
                                 f"material {m} are in the coordinate file (guide 6, elastic "
                                 "parameters)",
                                 case.path, case.material_line("elastic parameters", "E", m))
        if m in particle_materials and ro <= 0.0:
            raise Dp3dInputError(f"ro({m}) must be > 0: particles of material {m} are in the "
                                 "coordinate file and need a mass (guide 6, density)",
                                 case.path, case.material_line("density", "ro", m))
        if not bonded:
            mats[m] = Material(young[m], case.material_value("elastic parameters", "poisson", m),
                               density_si(ro))
    if bonded:    # the numerics see the equivalent E of eq. (38), no law does
        laws = stiffness_laws(case, present, bonded_material_pairs(coord),
                              frozenset(q.material for q in coord.particles))
        mats = equivalent_materials(case, present, {m: v.density for m, v in mats.items()})

    estar = {(i, j): effective_modulus(mats[i].young, mats[i].poisson, mats[j].young,
                                       mats[j].poisson)
             for i in present for j in present if i <= j}
    mixing = plastic_options.get("sigma_mixing", EQ6_DEFAULTS["sigma_mixing"])
    if not bonded:
        laws = contact_laws(case, mats, present, mixing, large_dens)
    # the dynamics the command line leaves open: dp3D's under large_dens (translators/
    # dynamics.py), dp3d-lmp's own elsewhere
    notes += resolve_dynamics(plastic_options, large_dens is not None,
                              kin_energy_target(case) is not None)
    if large_dens is not None and any(
            v > 0.0 for v in case.pair_values("work of adhesion parameters", "adhes").values()):
        notes.append(f"WARNING: {case.path}: the work of adhesion (adhes > 0) changes nothing "
                     "under large_dens, whose bonds hold tension up to sig_N (eqs. 19-23), as in "
                     "dp3D 3.6 (measured, docs/contact_laws.md)")
    nvisco = case.value("plastic parameters", "Nvisco")
    if nvisco and case.mode != "viscoplasticity":
        notes.append(f"WARNING: {case.path}: Nvisco={nvisco:g} acts only in the "
                     f"viscoplasticity mode; in the {case.mode} mode it changes nothing, as in "
                     "dp3D 3.6 (measured, docs/contact_laws.md)")
    if "linear_elasticity" in case.flags("elasto_plasticity and jamming key words"):
        notes.append(f"WARNING: {case.path}: linear_elasticity runs here (laws/linear.h), but "
                     "dp3D 3.6 refuses it as obsolete (\"correct key words are none, bonds, "
                     "no_elasticity\") and writes nothing: this input will not run in dp3D")
    if case.value("loading conditions", "pressure") is not None and case.mode != "jamming":
        notes.append(f"WARNING: {case.path}: pressure= runs here, but dp3D 3.6 refuses it "
                     "outside the jamming mode (\"The keyword pressure can only be used in the "
                     "jamming mode\", measured in the elasto_plasticity and sintering modes): "
                     "this input will not run in dp3D")
    if "rot_elast_only" in case.flags("general key words") and case.mode != "viscoplasticity":
        notes.append(f"WARNING: {case.path}: rot_elast_only runs here (guide 6, "
                     "docs/contact_laws.md), but dp3D 3.6 refuses it (\"not correct or "
                     "obsolete\"; its general key words list rot_aoR= instead) and writes "
                     "nothing: this input will not run in dp3D")
    sintering = case.mode == "sintering"
    # the sintering mode's box follows its stress targets alone (dp3D 3.6: measured)
    rates = (0.0, 0.0, 0.0) if sintering else controller_rates(case, notes)
    planes = plane_fixes(case, coord, scale, rates)
    if bonded:    # each object's dp3D number, with which its bonds' breaks are reported
        planes = [o.with_keyword("number", str(o.number)) for o in planes]
    shared_refs = shared_references(planes)
    rate_max = max(abs(r) for r in rates)
    if sintering:
        notes += check_sintering(case, coord, present)
        note = stress_targets(case, sum(radii) / len(radii))[1]
        notes += [note] if note else []
    else:
        check_heated(case, coord, bonded)
        notes += outside_sintering(case, heated=heated_bonds(case))
    upscale = case.material_value("numerical parameters", "upscale", 1)
    fixed_dt = case.value("numerical parameters", "fixed_dt")
    time_step = plastic_options.get("time_step", "dp3d")
    mass_scaling = plastic_options["mass_scaling"]
    # dp3D's masses (--mass-scaling dp3d): one density for every material, that of the
    # densest times the factor s of numerics.dp3d_numerics
    mass_mats = mats if mass_scaling != "dp3d" else {
        m: v._replace(density=max(x.density for x in mats.values())) for m, v in mats.items()}
    if mass_scaling == "pressure" and rate_control(case):
        # the control's interval is counted in steps of the starting masses
        mass_scaling = "fixed"
        notes.append("mass upscaling: fixed, under the strain-rate control (docs/numerics.md)")
    if time_step == "dp3d" and rate_control(case):
        # the control's interval (10 Rayleigh times, docs/numerics.md) and its tests were
        # measured with the fixed step
        time_step = "rayleigh"
        notes.append("time step: fixed, under the strain-rate control of '# control of "
                     "strain-rates for quasi-static conditions:' (docs/numerics.md)")
    if sintering:
        stages = temperature_stages(case)
        solve = ViscousSolve(SOLVE_TOLERANCE, SOLVE_ITERATIONS,
                             STRAIN_PER_SAFE_DT * case.value("numerical parameters", "safe_dt"),
                             DT_MIN, largest_step(stages, case))
        numerics = Numerics(
            1.0, DT_START, DT_START,
            "sintering mode: each step the velocities and the box's rates at which every "
            "particle's necks balance and the stresses reach their targets (to "
            f"{SOLVE_TOLERANCE:g}), "
            f"the step from {DT_START:g} s, straining the necks by {solve.strain:.3g} a step "
            f"(root mean square), at most {solve.dt_max:.4g} s (docs/numerics.md)",
            viscous_solve=solve)
        notes.append(mobility_note(laws, stages))
    elif case.mode == "viscoplasticity":
        notes += check_viscoplastic(case, coord, planes)
        numerics = viscoplastic_numerics(
            mean_radius=sum(radii) / len(radii),
            materials={m: mats[m] for m in particle_materials}, strain_rate=rate_max,
            safe_dt=case.value("numerical parameters", "safe_dt"),
            rate_exponent=case.value("plastic parameters", "Nvisco"),
            sigma0=min(law.sigma0 for p in laws.pairs.values() for law in p.others
                       if isinstance(law, Viscoplastic)),
            density=packing_density(coord, radii, scale), fixed_dt=fixed_dt,
            stress_target=max([abs(case.value("loading conditions", k) or 0.0)
                               for k in ("sigxx", "sigyy", "sigzz", "pressure")]))
    else:
        numerics = choose_numerics(
            r_min=min(radii), d_mean=2.0 * sum(radii) / len(radii), materials=mass_mats,
            estar_max=max(estar.values()), strain_rate=rate_max,
            safe_dt=case.value("numerical parameters", "safe_dt"), upscale=upscale,
            fixed_dt=fixed_dt, time_step="rayleigh" if bonded else time_step,
            mass_scaling=mass_scaling)
        if bonded:
            numerics = bond_step(numerics, r_min=min(radii), materials=mass_mats,
                                 stiffness_max=max(max(law.kn, law.kt) for p in laws.pairs.values()
                                                   for law in p.others),
                                 safe_dt=case.value("numerical parameters", "safe_dt"),
                                 fixed_dt=fixed_dt)
    notes.append("numerics: " + numerics.how)
    notes += shared_refs
    if numerics.warning:
        notes.append(numerics.warning)

    box = [v * scale for v in coord.box]
    vsolid = sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii)
    box_volume = (box[3] - box[0]) * (box[4] - box[1]) * (box[5] - box[2])
    ref_file = reference_path(coord)
    box_density = (not coord.objects and (ref_file is None or not ref_file.exists())
                   and marked_reference(coord) is None)
    density0 = vsolid / box_volume if box_density else None   # where the run starts from
    notes += termination_warnings(case, rates, bool(coord.objects), density0)
    notes += opposed_stress_targets(case, rates)
    check_coincident_centres(coord)            # the packing's sanity (packing_checks.py)
    notes += check_objects(coord) + outside_periodic_box(coord, case.periodic)
    velocities = initial_velocities(case, coord)
    if velocities is not None:
        notes.append("initial velocities: the ux uy uz columns of the coordinate file "
                     "(use_init_velocities)")
    data = _data_file(coord, scale, numerics.mass_scale, mass_mats, max(present) + 1,
                      velocities)
    if large_dens is not None:
        notes.append("plasticity: large_dens, guide eqs. (14)-(23) as dp3D 3.6 computes them: "
                     f"slope min({large_dens.slope:g} S, K) (eq. 14), K = 2 E* f a, a = "
                     f"sqrt(2 R* delta), d1 = {large_dens.d1:g}, the coefficients of "
                     f"{large_dens.source}: "
                     + ", ".join(f"{k}={large_dens.coefficients[k]:.6g}"
                                 for k in HARTHONG_NAMES))
    elif bonded:
        notes.append("bonds: the stiffness model as dp3D 3.6 computes it, eq. (35) with K = "
                     "2 K1 K2 / (K1 + K2) from the overlap when bonded, moments of eqs. "
                     "(36)-(37), fracture by "
                     + ("part_hydrostatic, each particle's bonds at once when its "
                        "hydrostatic stress reaches sig_N of its material"
                        if "part_hydrostatic" in case.flags(BOND_KEYS)
                        else ("Rankine's eq. (42)" if "Rankine" in case.flags(BOND_KEYS)
                              else "eq. (30) without the moment terms")
                        + " over the section pi (2 R*)^2")
                     + ("; contacts never bonded carry nothing (only_bonds)"
                        if "only_bonds" in case.flags(BOND_KEYS)
                        else "; unbonded contacts are the same spring from zero overlap")
                     + ("; T_expansion shifts each bond's delta_0 by -d_0 beta (T - T_init)"
                        if expansion_given(case) else "") + " (docs/contact_laws.md)")
    elif case.mode == "elasto_plasticity":
        pre = plastic_options.setdefault("prefactor", EQ6_DEFAULTS["prefactor"])
        mix = plastic_options.setdefault("sigma_mixing", EQ6_DEFAULTS["sigma_mixing"])
        notes.append(f"plasticity: Storakers eq. (6) with the {pre} prefactor "
                     f"({'2^(1-M)' if pre == 'printed' else '2^(1-M/2)'}), c^2 = 1.43 "
                     f"exp(-0.97 M) (docs/references.md section 1), sigma* mixing {mix}; "
                     "Mesarovic-Johnson unloading, eq. (10)")
    extra_files: dict[str, str] = {}
    histc = Path(coord.path + "_histc") if coord.path else None
    if bonded and (histc is None or not histc.exists()):
        # the bonds' starting history: bonded at their overlap now (a _histc, where there is
        # one, gives each bond's state instead, as dp3D 3.6 reads it: below)
        extra_files["contact_history.si"] = bond_history_text(coord, case.periodic, scale)
        notes.append(f"bonds: {len(coord.bonds)} bonded contacts from {coord.path}")
        for number, text in object_bond_texts(coord, scale).items():    # bonds with planes
            name = f"object_bonds_{number}.si"
            extra_files[name] = text
            k = next(k for k, o in enumerate(planes) if o.number == number)
            planes[k] = planes[k].with_keyword("history_file", f"${{dp3d_dir}}/{name}")
            notes.append(f"bonds: {text.count(chr(10)) - 1} with object {number}")
    if large_dens is not None:
        extra_files["initial_density.si"] = read_initial_densities(coord)
    if histc is not None and histc.exists() and not laws.keeps_history:
        read_histc(histc, coord.n_particles, len(coord.objects), length_unit)   # still checked
        notes.append(f"contact history: {histc} is not needed, this scene's laws keep none "
                     "(no friction, no plasticity): contacts restart from "
                     "the positions alone")
    elif histc is not None and histc.exists():
        rows = read_histc(histc, coord.n_particles, len(coord.objects), length_unit)
        notes += check_history_overlaps(coord, rows, case.periodic, str(histc))
        if large_dens is not None and rows and rows[0].n1 is None:
            raise Dp3dInputError("large_dens contacts restart from delta_1 and N1 (eqs. "
                                 "14-19): this _histc has no N1(N) column (written without "
                                 "large_dens, or before 2026-12-15)", str(histc), 1)
        friction = case.choice("friction model")
        rows = mindlin_displacements(rows, friction, tangential_unit(histc), coord, mats,
                                     scale)
        displacement = friction in DISPLACEMENT_HISTORY
        pair_rows = [r for r in rows if r.j <= coord.n_particles]
        extra_files["contact_history.si"] = si_history_text(pair_rows, scale, displacement)
        for k, obj in enumerate(planes):     # contacts with objects restart in their fixes
            mine = [r for r in rows if r.j == obj.number]
            if mine:
                name = f"object_history_{obj.number}.si"
                extra_files[name] = si_object_history_text(mine, scale, displacement)
                planes[k] = obj.with_keyword("history_file", f"${{dp3d_dir}}/{name}")
        notes.append(f"contact history: {len(rows)} contacts from {histc} (guide 2.5)")
        if bonded:
            held = sum(r.plastic == 1 for r in rows)
            notes.append(f"bonds: {held} that hold and {sum(r.plastic == 2 for r in rows)} "
                         f"broken, from {histc}, as dp3D 3.6 restarts them (the coordinate "
                         f"file lists {len(coord.bonds)})")
    if large_dens is not None:
        notes.append("large_dens: the local densities are redone each time the volume has "
                     f"changed by {REFRESH_STRAIN:g} (dp3D 3.6's rule)")
        if plastic_options["damping"] != "dp3d":
            # measured on the release's large_dens case (docs/dp3d_comparison.md)
            notes.append("large_dens: dp3d-lmp's own dynamics, as asked, keep the packing "
                         "nearer quasi-static than dp3D's; on the release's large_dens case "
                         "they took 76 times dp3D's steps, where dp3D's dynamics and wall "
                         "motions (the defaults under large_dens) ran at 2-3 times its "
                         "speed, as close to dp3D at a quarter of its step "
                         "(docs/dp3d_comparison.md)")
    ref_path = reference_path(coord)
    reference = read_reference(ref_path) if ref_path is not None and ref_path.exists() else None
    if reference is not None:
        check_inside(reference, coord)
        notes.append(f"reference volume: the {reference.kind} of {ref_path} gives the density"
                     + (" and the stress" if _reference_stress(case, reference) else ""))
    marked = marked_reference(coord)
    if marked is not None:
        if reference is not None:
            raise Dp3dInputError(f"two reference volumes: {ref_path} and the particles marked "
                                 f"{marked.values[0]:g} and {marked.values[1]:g}; keep one",
                                 coord.path)
        check_marked(marked, case.periodic, "stress_ref" in case.flags("general key words"))
        reference = marked
        notes.append(f"reference volume: the sphere centred on particle {marked.values[0]:g} "
                     f"through particle {marked.values[1]:g} (their labels' 1 and 2) gives the "
                     "density, as dp3D 3.6's")
    outputs = Outputs(
        case.schedule("writing coordinate files"), case.schedule("writing output files"),
        _dump_every(case, numerics.timestep, rates, box, vsolid), writes_coordinates(case),
        _reference_stress(case, reference),
        tuple(material_stress_columns(coord)) + (("rate_factor",) if rate_control(case) else ())
        + (("vmax",) if vmax_target(case) else ()),
        love_stress=("stress_ref" in case.flags("general key words") and reference is None
                     and bool(stress_references(planes))))
    lmp = _case_lmp(case, coord, box, radii, estar, laws, max(present) + 1, numerics, rates,
                    plastic_options, "contact_history.si" in extra_files, planes,
                    large_dens is not None, reference, scale, outputs=outputs)
    # dp3D's units (the mean radius, the smallest E of the scene's materials)
    units = (log_units(laws, temperature_stages(case), sum(radii) / len(radii)) if sintering
             else dp3d_units(sum(radii) / len(radii), min(m.young for m in mats.values()),
                             upscaled(case)))
    meta = {
        "dp3d_lmp_version": VERSION,
        "case_dir": str(Path(case_dir).resolve()),
        "input_dp3D": str(Path(case.path).resolve()),
        "coordinate_file": str(Path(coord.path).resolve()) if coord.path else None,
        "coordinate_copy": COORDINATE_COPY if coord.path else None,
        "length_unit": length_unit,
        "length_scale_to_m": scale,
        "mode": case.mode,
        # the stages' temperature, outside the sintering mode (tstress C29, _coord Temp)
        "temperature": heated_bonds(case),
        "periodic": list(case.periodic),         # the views' cell (a _coord does not say)
        "mass_scale": numerics.mass_scale,
        "timestep": numerics.timestep,
        "large_dens": large_dens is not None,      # the _histc carries N1
        # stiffness bonds: the _histc carries delta_0 and the rotations, and each bonded
        # material pair's sig_N, sig_T ("i,j": Pa)
        **({"bonds": True, "bond_strengths": {
            f"{i},{j}": [law.sig_n, law.sig_t] for (i, j), p in laws.pairs.items()
            for law in p.others}} if bonded else {}),
        # tstress columns after dp3D's: eq. (64) per material, the kin_energy multiplier
        "tstress_extra_columns": list(outputs.tstress_extra_columns),
        "particle_stress": outputs.particle_stress,
        # Love's stress's other triangle (v_dp3d_love_sig_yx ...): tstress C14, C15, C17
        "transposed_stress": not outputs.reference_stress,
        "objects": [{"fix": p.fix_id, "number": p.number, "kind": p.kind, "axis": p.axis}
                    for p in planes],
        "run_chunk": run_chunk(case),
        "atom_types": max(present) + 1,           # type = material + 1
        # the log's inertia: the mean radius (m) and the density the masses of the
        # particles' first material use, before the factor ups (dp3d_lmp/dp3d_log.py)
        "inertia_packing": [units["length"], mass_mats[min(particle_materials)].density]
        if particle_materials else [0.0, 0.0],
        # the log's ups(1) and ups(2) in dp3D's units: each times the factor on the densities
        "log_ups_factors": _dp3d_ups_factors(case, mass_mats, units, mass_mats is not mats),
        # dp3D's units, which its log prints (translators/units.py)
        "dp3d_units": units,
        "dump_every": outputs.dump_every,
        "schedules": {
            "coordinate": list(outputs.coordinate_schedule),
            "output": list(outputs.output_schedule),
        },
        # dp3D's tstress and log stresses are Love's, the reference stresses beside them
        **({"love_stress": True} if outputs.love_stress else {}),
        "notes": notes,
    }
    return Translation(case, coord, length_unit, numerics, data, lmp, meta, notes, extra_files)


def _boundary_styles(periodic: tuple[bool, ...], coord: CoordFile, scale: float,
                     r_max: float) -> list[str]:
    """LAMMPS's boundary style of each axis: p (periodic), s (shrink-wrapped), or m
    (shrink-wrapped within the coordinate file's box) where the centres span less than
    four of the largest radii."""
    out = []
    for a in range(3):
        centres = [(p.x, p.y, p.z)[a] * scale for p in coord.particles]
        span = max(centres) - min(centres) if centres else 0.0
        out.append("p" if periodic[a] else "m" if span < 4.0 * r_max else "s")
    return out


def _dp3d_ups_factors(case: Case, mass_mats: dict[int, Material], units: dict[str, float],
                      one_density: bool) -> list[float]:
    """dp3D's log ups(1) and ups(2) over the factor on the real densities: each material's
    scaled density in dp3D's units over its ro (units.dp3d_ups_per_density_factor). A
    material absent from the scene has its ro, or with dp3D's masses (one_density) the one
    density every material has."""
    per_density = dp3d_ups_per_density_factor(units)
    out = []
    for m in (1, 2):
        ro = density_si(case.material_value("density", "ro", m))
        used = mass_mats[m].density if m in mass_mats else (
            next(iter(mass_mats.values())).density if one_density else ro)
        out.append(used / ro * per_density if ro > 0.0 else 0.0)
    return out


def initial_velocities(case: Case, coord: CoordFile) -> list[tuple[float, ...]] | None:
    """use_init_velocities: each particle's ux uy uz of dp3D 3.6's coordinate file, in m/s."""
    if "use_init_velocities" not in case.flags("general key words"):
        return None
    names = [n for n in coord.columns if n.split("_")[0] in ("ux", "uy", "uz")]
    if [n.split("_")[0] for n in names] != ["ux", "uy", "uz"] or any(
            not n.endswith("_mmps") for n in names):
        raise Dp3dInputError("use_init_velocities: the coordinate file needs the columns "
                             "ux_mmps uy_mmps uz_mmps of dp3D 3.6's layout (guide 4; found "
                             f"{' '.join(coord.columns) or 'no column header'})",
                             coord.path or case.path, 3)
    ux, uy, uz = (coord.column(n) for n in names)
    return [(a * 1e-3, b * 1e-3, c * 1e-3) for a, b, c in zip(ux, uy, uz, strict=True)]


def _data_file(coord: CoordFile, scale: float, mass_scale: float,
               mats: dict[int, Material], ntypes: int,
               velocities: list[tuple[float, ...]] | None = None) -> str:
    b = [v * scale for v in coord.box]
    lines = [
        "LAMMPS data file written by dp3d-lmp (atom_style sphere: id type diameter density x y z)",
        "",
        f"{len(coord.particles)} atoms",
        f"{ntypes} atom types",
        "",
        f"{b[0]:.16e} {b[3]:.16e} xlo xhi",
        f"{b[1]:.16e} {b[4]:.16e} ylo yhi",
        f"{b[2]:.16e} {b[5]:.16e} zlo zhi",
        "",
        "Atoms # sphere",
        "",
    ]
    for k, p in enumerate(coord.particles, start=1):
        rho = mats[p.material].density * mass_scale
        lines.append(f"{k} {p.material + 1} {2.0 * p.radius * scale:.16e} {rho:.16e} "
                     f"{p.x * scale:.16e} {p.y * scale:.16e} {p.z * scale:.16e}")
    if velocities is not None:       # id vx vy vz wx wy wz (atom_style sphere)
        lines += ["", "Velocities", ""]
        lines += [f"{k} {v[0]:.16e} {v[1]:.16e} {v[2]:.16e} 0 0 0"
                  for k, v in enumerate(velocities, start=1)]
    return "\n".join(lines) + "\n"


def contact_laws(case: Case, mats: dict[int, Material],
                 present: list[int], mixing: str = EQ6_DEFAULTS["sigma_mixing"],
                 large_dens: LargeDensLaw | None = None) -> ContactModel:
    """The laws of each material pair (guide 2.2), typed (contact_model.py).

    Adhesion and friction enter only when some pair has a non-zero w or mu: a scene
    without them pays nothing (no history, no adhesive term).
    """
    adhes = case.pair_values("work of adhesion parameters", "adhes")
    frict = case.pair_values("friction parameters", "frict")
    adhesion = case.choice("adhesion model")
    friction = case.choice("friction model")
    any_w = any(v > 0.0 for v in adhes.values())
    any_mu = any(v > 0.0 for v in frict.values())
    linear = "linear_elasticity" in case.flags("elasto_plasticity and jamming key words")
    if linear and any_w:
        b = case.block("elasto_plasticity and jamming key words")
        raise NotSupportedYet("not supported yet: adhesion (adhes > 0) with linear_elasticity: "
                              "the guide defines adhesion on Hertzian contacts only (eq. 2)",
                              case.path, b.line if b else None)
    plastic = case.mode == "elasto_plasticity"
    if "no_elasticity" in case.flags("elasto_plasticity and jamming key words") and not plastic:
        b = case.block("elasto_plasticity and jamming key words")
        raise Dp3dInputError("no_elasticity acts only in the elasto_plasticity mode (guide 6)",
                             case.path, b.line if b else None)
    if case.mode == "viscoplasticity":
        return viscoplastic_laws(case, mats, present)
    if case.mode == "sintering":
        return sintering_laws(case, present)
    hardening = case.value("plastic parameters", "Mstrain")
    coat = coating(case, present, plastic, linear or any_w)
    pairs: dict[tuple[int, int], PairLaws] = {}
    for i in present:
        for j in present:
            if i > j:
                continue
            (ei, ni, _), (ej, nj, _) = mats[i], mats[j]
            laws: list[Law] = [LinearElasticity()] if linear else []
            s1, s2 = (case.material_value("plastic parameters", "sigy", m) for m in (i, j))
            if large_dens is not None:     # guide 2.7: eqs. (15)-(22)
                hc = large_dens.coefficients
                sig_n = case.pair_values("bond strength in tension", "sig_N").get((i, j), 0.0)
                laws.append(LargeDens(harthong_sigma_star(s1, s2, hardening), hardening,
                                      tuple(hc[k] for k in HARTHONG_NAMES), large_dens.d1,
                                      sig_n, large_dens.slope, f_nu_factor(ni, nj)))
            elif plastic:
                laws.append(Plastic(sigma_star(s1, s2, hardening, mixing), hardening))
            if coat:
                fi, fj = coat[i][1], coat[j][1]
                laws.append(Coated(effective_modulus(fi * ei, ni, fj * ej, nj),
                                   effective_shear_modulus(fi * ei, ni, fj * ej, nj),
                                   coat[i][0], coat[j][0]))
            if any_w and large_dens is None:   # dp3D 3.6 ignores w under large_dens
                laws.append(Adhesion(adhesion == "DMT", adhes.get((i, j), 0.0)))
            if any_mu:
                mu = frict.get((i, j), 0.0)
                if friction in ("Hertz_Mindlin", "shear"):   # shear sticks as Mindlin
                    laws.append(Mindlin(effective_shear_modulus(ei, ni, ej, nj), mu,
                                        shear=friction == "shear"))
                else:
                    laws.append(Coulomb(mu))
            pairs[(i, j)] = PairLaws(Hertz(effective_modulus(ei, ni, ej, nj)), tuple(laws))
    return ContactModel(pairs)


# The strain rate dp3D 3.6 gives the controller of a periodic axis under sigxx= (sigyy=,
# sigzz=) when the input gives that axis none (its log's 'loading,strnx,strny,strnz' line
# says 1e-4 /s; a chain under sigxx= alone, and the release's
# viscoplasticity_stress_control, measured 2026-12-25); an axis without a stress target
# keeps 0.
DEFAULT_CONTROLLER_RATE = 1.0e-4
# fix dp3d/box viscous (laws/box_control.h): each step the controlled rate goes by the power
# GAIN/N of the stress error, by a factor LIMIT at most (docs/numerics.md)
VISCOUS_CONTROL_GAIN = 0.25
VISCOUS_CONTROL_LIMIT = 2.0


def controller_rates(case: Case, notes: list[str]) -> tuple[float, float, float]:
    """The input's strain rates, with DEFAULT_CONTROLLER_RATE (signed as the target) on
    each periodic stress-controlled axis that has none, as dp3D 3.6 runs it; a pressure=
    target needs a rate."""
    rates = list(case.strain_rates)
    if case.value("loading conditions", "pressure") is not None and not any(rates):
        b = case.block("loading conditions")
        raise Dp3dInputError("pressure= needs strain rates epsxdot= ... to set the rate of its "
                             "controller (guide 6)", case.path, b.line if b else None)
    for k, a in enumerate("xyz"):
        target = case.value("loading conditions", f"sig{a}{a}")
        if target and rates[k] == 0.0 and case.periodic[k]:
            rates[k] = math.copysign(DEFAULT_CONTROLLER_RATE, target)
            notes.append(f"loading: sig{a}{a}= without eps{a}dot=: its controller's strain rate "
                         f"is {DEFAULT_CONTROLLER_RATE:g} /s, as dp3D 3.6 takes it")
    return rates[0], rates[1], rates[2]


def check_viscoplastic(case: Case, coord: CoordFile, planes: list) -> list[str]:
    """What this version of the viscoplastic mode runs (guide 2.19): strain rates or stress
    controls on a periodic box, no objects, no strain-rate control, nothing of the elastic
    modes; its notes: what dp3D 3.6 ignores in it, and where it is known to differ from
    dp3D (measured, docs/contact_laws.md)."""
    def refuse(why: str, key: str) -> None:
        b = case.block(key)
        raise NotSupportedYet(f"not supported yet: the viscoplasticity mode {why} (guide 2.19)",
                              case.path, b.line if b else None)
    if coord.objects or planes:
        refuse("with objects: the viscoplastic laws act between particles only", "coordinate file")
    sig = [case.value("loading conditions", f"sig{a}{a}") for a in "xyz"]
    pressure = case.value("loading conditions", "pressure")
    if not any(case.strain_rates) and not any(sig) and pressure is None:
        refuse("without a strain rate or a stress: its time step follows the rate",
               "loading conditions")
    if rate_control(case):
        refuse("with the control of strain-rates for quasi-static conditions",
               "control of strain-rates for quasi-static conditions")
    if "rot_elast_only" in case.flags("general key words"):
        # dp3D 3.6 refuses the keyword in every mode (it lists rot_aoR= instead)
        refuse("with rot_elast_only: every contact is viscoplastic, and dp3D 3.6 does not "
               "know the keyword", "general key words")
    elastic = [f for f in case.flags("elasto_plasticity and jamming key words") if f != "none"]
    if elastic:
        refuse(f"with {' '.join(elastic)}: there is no elasticity in this mode",
               "elasto_plasticity and jamming key words")
    coated = [m for m, v in case.material_values("elastic parameters", "delta_c").items() if v]
    if coated:
        refuse("with coated particles (delta_c): the guide defines the coating of elastic "
               "particles (Fig. 30)", "elastic parameters")
    notes = []
    if pressure is not None or any(sig):
        notes.append("WARNING: the creep under a stress control depends on the particles' "
                     "masses, in dp3D 3.6 as here (the release's viscoplasticity_stress_control "
                     "at 14 s: dp3D's strain rate 9.6e-5, 9.1e-5, 7.0e-5 /s with upscale(1) 0.5, "
                     "1, 4; dp3d-lmp's masses, some 30 times dp3D's there, 5.9e-5 /s, and 7.1e-5 "
                     "/s at a quarter of safe_dt, whose masses are lighter: docs/numerics.md)")
    if any(v > 0.0 for v in case.pair_values("work of adhesion parameters", "adhes").values()):
        notes.append(f"WARNING: {case.path}: the work of adhesion (adhes > 0) changes nothing in "
                     "the viscoplasticity mode, as in dp3D 3.6 (measured, docs/contact_laws.md)")
    dense = large_dens_d1(case) is not None
    if dense:
        notes.append("WARNING: viscoplasticity with large_dens follows dp3D 3.6 on chains to "
                     "1e-4 and on the release's closedie_viscoplast to 1 % up to a density of "
                     "0.70, then falls below its stresses (p 3 % at 0.75, 10 % at 0.83): a "
                     "hardening at large densities that the chains do not show is missing "
                     "(docs/dp3d_comparison.md)")
    if case.value("plastic parameters", "Mstrain") and not dense:
        notes.append(f"WARNING: {case.path}: Mstrain changes nothing in the viscoplasticity "
                     "mode without large_dens, as in dp3D 3.6, whose eq. (59) then takes M = 0 "
                     "(measured, docs/contact_laws.md)")
    m = ("M = Mstrain and sigma0 2^-M times eq. (59)'s, no rotation (large_dens)" if dense
         else "M = 0")
    notes.append(f"viscoplasticity: eqs. (58)-(59) with {m}, c^2 = 1.43 exp(-0.97 (M + N)), "
                 "sigma0 by Storakers's mixing; eq. (60) times 2/sqrt(3) with material 1's "
                 "sigy, whatever the friction model, as dp3D 3.6 (measured, "
                 "docs/contact_laws.md)")
    return notes


def packing_density(coord: CoordFile, radii: list[float], scale: float) -> float:
    """The particles' volume over the box's (the box's relative density at the start)."""
    box = [v * scale for v in coord.box]
    volume = (box[3] - box[0]) * (box[4] - box[1]) * (box[5] - box[2])
    return sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii) / volume


def viscoplastic_laws(case: Case, mats: dict[int, Material], present: list[int]
                      ) -> ContactModel:
    """The viscoplastic mode (guide 2.19) as dp3D 3.6 runs it (measured, docs/contact_laws.md):
    eq. (58) with sigma0 from the pair's sigy by Storakers's mixing of exponent 1/(M + N)
    (eq. 59), and, where frict(i,j) > 0, eq. (60) with material 1's sigy whatever the pair
    and any friction model. Without large_dens M = 0 whatever Mstrain; with it M = Mstrain
    and sigma0 is 2^-M times eq. (59)'s."""
    rate_exponent = case.value("plastic parameters", "Nvisco")
    hardening = (case.value("plastic parameters", "Mstrain")
                 if large_dens_d1(case) is not None else 0.0)
    frict = case.pair_values("friction parameters", "frict")
    sigma_shear = case.material_value("plastic parameters", "sigy", 1)
    pairs: dict[tuple[int, int], PairLaws] = {}
    for i in present:
        for j in present:
            if i > j:
                continue
            s1, s2 = (case.material_value("plastic parameters", "sigy", m) for m in (i, j))
            for m, s in ((i, s1), (j, s2)):
                if s <= 0.0 or (m != 0 and s >= 1.0e30):
                    b = case.block("plastic parameters")
                    raise Dp3dInputError(f"sigy({m}) = {s:g}: the viscoplastic mode needs each "
                                         "particle material's sigma1 of eq. (57) (Pa s^N), > 0",
                                         case.path, b.line if b else None)
            sigma0 = sigma_star(s1, s2, hardening + rate_exponent, "storakers")
            laws: list[Law] = [Viscoplastic(sigma0 * 2.0 ** -hardening, rate_exponent,
                                            hardening)]
            mu = frict.get((i, j), 0.0)
            if mu > 0.0:
                laws.append(ViscousShear(sigma_shear, rate_exponent, mu, hardening))
            (ei, ni, _), (ej, nj, _) = mats[i], mats[j]
            pairs[(i, j)] = PairLaws(Hertz(effective_modulus(ei, ni, ej, nj)), tuple(laws))
    return ContactModel(pairs)


def coating(case: Case, present: list[int], plastic: bool, other_normal_law: bool
            ) -> dict[int, tuple[float, float]]:
    """(delta_c, fact_mult) of each present material when some particle is coated (guide
    Fig. 30), else {}. The guide defines the coating for elastic Hertzian particles."""
    coat = {m: (case.material_value("elastic parameters", "delta_c", m),
                case.material_value("elastic parameters", "fact_mult", m)) for m in present}
    if all(c == (0.0, 1.0) for c in coat.values()):
        return {}
    b = case.block("elastic parameters")
    line = b.line if b else None
    for m, (dc, f) in coat.items():
        if dc < 0.0 or f <= 0.0:
            raise Dp3dInputError(f"delta_c({m})={dc}, fact_mult({m})={f}: expected delta_c >= 0 "
                                 "and fact_mult > 0 (guide Fig. 30)", case.path, line)
    if plastic or other_normal_law:
        raise NotSupportedYet("not supported yet: coated particles (delta_c, fact_mult) with "
                              "plasticity, adhesion or linear_elasticity: the guide defines "
                              "the coating of elastic Hertzian particles (Fig. 30)",
                              case.path, line)
    return coat


def _case_lmp(case: Case, coord: CoordFile, box: list[float], radii: list[float],
              estar: dict[tuple[int, int], float], laws: ContactModel,
              ntypes: int, numerics: Numerics, rates: tuple[float, float, float],
              plastic_options: dict[str, str], restart_history: bool = False,
              planes: list[ObjectFix] | None = None, large_dens: bool = False,
              reference: ReferenceVolume | None = None, scale: float = 1.0, *,
              outputs: Outputs) -> str:
    r_mean = sum(radii) / len(radii)
    pc = case.value("numerical parameters", "potential_contact")
    if pc is not None:
        if pc <= 1.0:
            raise Dp3dInputError(f"potential_contact={pc}: expected a factor > 1 (guide 6)",
                                 case.path)
        skin = (pc - 1.0) * 2.0 * max(radii)
    else:
        skin = DEFAULT_SKIN_FACTOR * 2.0 * r_mean
    # dp3D 3.6's viscoplastic mode with large_dens turns no particle (measured: a chain
    # sliding along the box's diagonal gives the same tstress with and without no_rotation)
    sintering = case.mode == "sintering"
    # the sintering mode forbids rotations (guide 2.16)
    no_rotation = "no_rotation" in case.flags("general key words") or sintering or (
        case.mode == "viscoplasticity" and large_dens_d1(case) is not None)
    damping = case.value("numerical parameters", "damping")
    # --damping dp3d: dp3D's velocity reset, and its viscous contact damping where damping > 0
    dp3d_damping = plastic_options["damping"] == "dp3d"
    viscous = damping * case.value("numerical parameters", "safe_dt") if dp3d_damping else 0.0

    out = [
        f"# Physics of {case.path}, translated by dp3d-lmp {VERSION}.",
        "# Units: LAMMPS si (m, kg, s, Pa); see docs/units.md.",
        "units si",
        "atom_style sphere",
        "atom_modify map array",
        "dimension 3",
        # a non-periodic axis shrink-wraps the particles; one they barely span (a fiber
        # along y: every centre at x = 0) keeps the coordinate file's box as its least
        # extent ('m'), which LAMMPS's neighbour bins need
        "boundary " + " ".join(_boundary_styles(case.periodic, coord, scale, max(radii))),
        "newton on",
        *(["comm_modify vel yes  # friction reads the velocities of ghost particles"]
          if laws.has_friction else
          ["comm_modify vel yes  # dp3D's viscous damping reads the velocities of ghost "
           "particles"] if viscous else []),
        *([f"comm_modify cutoff {rounded(VORONOI_GHOST_DIAMETERS * 2.0 * max(radii))}  # the "
           "Voronoi cells of large_dens need ghosts this far"] if large_dens else []),
        "read_data ${dp3d_dir}/case.data",
        f"neighbor {rounded(skin)} bin",
        "neigh_modify delay 0 every 1 check yes",
        "",
        "# Contact laws of guide 2.2: Hertz normal law, eq. (1), with E* of each material",
        "# pair; adhesion (eq. 2) and friction (eq. 4) only where w or mu is non-zero",
        "# affine yes: the slip of a contact includes the affine velocity of the deforming",
        "# box, which 'fix deform remap x' leaves out of the particle velocities",
        "# (docs/references.md section 4)",
    ]
    heated = heated_bonds(case)
    expansion = heated and expansion_given(case)
    if sintering or heated:
        out += ["# the " + ("sintering laws'" if sintering else "bonds' (T_expansion)")
                + " temperature (K): the stages of '# temperatures (deg C) "
                "and duration (s)',",
                "# each from T_init to T_final over its time, T(K) = T(degC) + 273 as dp3D 3.6",
                equal("dp3d_temperature", temperature_formula(temperature_stages(case))),
                equal("dp3d_temperature_c", f"v_dp3d_temperature-{KELVIN_OFFSET!r}")]
    out += [
        "pair_style dp3d" + (" affine yes" if (any(rates) and laws.has_friction) or sintering
                             else "")
        + (" temperature v_dp3d_temperature" if sintering or expansion else "")
        # the bonds' delta_0 hold at stage 1's T_init (translators/thermal_expansion.py)
        + (f" bond_expansion {temperature_stages(case)[0][0] + KELVIN_OFFSET!r}" if expansion
           else "")
        + _plastic_style(case, plastic_options)
        + _slip_style(laws, plastic_options["tangential_slip"])
        + (" large_dens_friction n" if large_dens and laws.has_friction
           and plastic_options.get("large_dens_friction", "n1") == "n" else "")
        # dp3D's viscous contact damping under --damping dp3d (docs/numerics.md, Damping)
        + (f" viscous_damping {rounded(viscous)}" if viscous else "")
        + (" history_file ${dp3d_dir}/contact_history.si" if restart_history else "")
        + (f" bond_reach {BOND_REACH:g}{bond_style_words(case)}" if uses_bonds(case) else "")
        + (" material_stress yes" if len(material_stress_columns(coord)) else "")
        # each particle's contacts tallied on output steps: the per-particle stress columns
        # of the _coord files (guide 3.1.30, eq. 61), the stress of a reference volume, and
        # tstress's C28ferror (compute dp3d/force_error)
        + " particle_stress yes",
    ]
    if large_dens:
        objects = planes or []
        container = (f"extent {extent_axes_arg(case.periodic, set(bounded_axes(objects)))}"
                     + "".join(f" object {o.fix_id}" for o in objects))
        out += local_density_commands(VORONOI_GHOST_DIAMETERS * 2.0 * max(radii), container)
    # a material pair no particle has: the largest E* and the laws of the first pair (dp3D
    # has one law per scene), never used but keeping the same contact history
    first = next(iter(laws.pairs.values()))
    filler = (first if first.hertz is None
              else dataclasses.replace(first, hertz=Hertz(max(estar.values()))))
    for i in range(ntypes):
        for j in range(i, ntypes):
            if (i, j) in laws.pairs:
                out.append(pair_coeff(i + 1, j + 1, laws[(i, j)].words()))
            else:
                out.append(pair_coeff(i + 1, j + 1, filler.words())
                           + "  # no particle of this material pair")
    out += [
        "",
        f"# {numerics.how}",
        f"timestep {rounded(numerics.timestep)}",
    ]
    if numerics.viscous_solve:
        vs = numerics.viscous_solve
        out += ["# the sintering mode's particles have no inertia: each step they move at the",
                "# velocities at which their necks balance, the box at the rates that hold its",
                "# stress targets, solved together (docs/numerics.md); the step follows the rates",
                fix("dp3d_viscous_solve", "dp3d/viscous_solve",
                    ("dp3d_box", rounded(vs.tol), str(vs.maxiter),
                     *map(rounded, (vs.strain, vs.dt_min, vs.dt_max))))]
    else:
        out.append(fix("dp3d_integrate", "nve" if no_rotation else "nve/sphere"))
    out += [compute("dp3d_stress", "pressure", ("NULL", "virial")),
            "# each particle's share of Love's sum (the _coord stresses, a reference volume's),",
            "# and the sums of the virial's other triangle, l_y F_x ... (tstress C14, C15, C17)",
            compute("dp3d_pvirial", "dp3d/particle_virial")]
    planes = planes or []
    bounded = bounded_axes(planes)
    walls = bool(bounded)
    # an axis bounded by objects is loaded by them, not by the box
    box_rates = (0.0 if 0 in bounded else rates[0], 0.0 if 1 in bounded else rates[1],
                 0.0 if 2 in bounded else rates[2])
    planes, object_controlled = object_stress_control(case, planes, rates)
    if sintering:
        targets, _ = stress_targets(case, r_mean)
        axes = () if isinstance(targets, float) else tuple(AxisLoad(k, 0.0, targets[k])
                                                            for k in range(3))
        loading = BoxLoading(axes, (targets, 0.0) if isinstance(targets, float) else None,
                             case.affine, "current", None, None, False, None,
                             sinter="dp3d_viscous_solve")
    else:
        loading = box_loading(case, box_rates, bounded, object_controlled,
                              outputs.reference_stress, bool(planes),
                              kin_energy_every(numerics.critical_time, numerics.timestep),
                              any(rates[k] != 0.0 for k in bounded),
                              next((r for p in planes if (r := rate_factor_refusal(p))), None))
        if loading is not None and loading.rate_control is not None:
            # the objects' motion follows the box's rate multiplier, as dp3D 3.6's planes do
            planes = [follow_rate_factor(p, "dp3d_box") for p in planes]
    out += box_loading_commands(loading)
    # the length of each axis, and the volume: the box, or what the objects bound
    spheres = [(p.x * scale, p.y * scale, p.z * scale, r) for p, r in zip(coord.particles, radii,
                                                                         strict=True)]
    planes = with_opposites(planes)
    packing = packing_frame(planes, box, spheres)
    walled_rates = walled_strain_rates(planes)
    # the volumetric rate: the box's and the objects' axes'
    epsvdot_terms = ([_box("epsvdot")] if loading else []) + [
        f"v_dp3d_eps{a}dot" for k, a in enumerate("xyz") if k in walled_rates]
    length, start, volume = list(packing.lengths), list(packing.len0), packing.volume
    if planes:
        areas = area_formulas(planes, length, volume)
        out += ["# Objects of the coordinate file (guide 4.3-4.5), through the laws of pair dp3d",
                "# with the object's material; the area each one's stress divides by",
                *[equal(f"dp3d_area_{p.number}", areas[p.fix_id]) for p in planes
                  if p.fix_id in areas],
                *[_object_slip(p.with_keyword("area", f"dp3d_area_{p.number}")
                               if p.fix_id in areas else p,
                               plastic_options["object_slip"], laws).command()
                  for p in planes]]
        if plastic_options["wall_affine"] == "yes":
            wall_affine = wall_affine_commands(planes, case.affine, object_controlled)
            if wall_affine:
                out += ["# the particles move affinely between the planes (guide 6, as dp3D "
                        "3.6 moves them)", *wall_affine]
    if dp3d_damping:
        # after the objects' forces: it sees the whole force on each particle
        out += ["# dp3D 3.6's velocity reset, at any damping= (docs/numerics.md, Damping)",
                fix("dp3d_velocity_reset", "dp3d/velocity_reset")]
    elif damping:
        out += ["# Cundall local non-viscous damping (docs/references.md section 4)",
                fix("dp3d_damping", "damping/cundall", (rounded(damping), rounded(damping)))]
    out += imposed_commands(imposed_words(case, coord, box_rates))
    ref_lines, ref_formulas = ([], {}) if reference is None else reference_commands(
        reference, scale, packing, outputs.reference_stress)
    out += ref_lines
    out += [
        "",
        "# Macroscopic measures (dp3D signs: stress tension positive, pressure compression "
        "positive; docs/units.md)",
        *packing.commands,
        "# the particles as LAMMPS holds them now: their solid volume, mean radius and",
        "# the deviation of their radii, measured at each neighbor-list build (docs/outputs.md)",
        compute("dp3d_solid", "dp3d/solid"),
        equal("dp3d_vsolid", _solid("solid_volume")),
        equal("dp3d_mean_radius", _solid("mean_radius")),
        equal("dp3d_radius_deviation", _solid("radius_deviation")),
        equal("dp3d_volume", volume),
        equal("dp3d_density", "v_dp3d_vsolid/v_dp3d_volume" if reference is None
              else ref_formulas["density"]),
        *[equal(f"dp3d_eps_{a}{a}", f"ln({length[k]}/{exact(start[k])})")
          for k, a in enumerate("xyz")],
        *printed_strain_commands(planes, rates, object_controlled, spheres),
        # the strain rates as applied (tstress's C20epsxdot ...): the box's, or those the
        # objects load their axes at (objects.walled_strain_rates), and their sum
        *[equal(f"dp3d_eps{a}dot", walled_rates[k] if k in walled_rates
                else (_box(f"eps{a}dot") if loading else "0.0")) for k, a in enumerate("xyz")],
        equal("dp3d_epsvdot", "+".join(epsvdot_terms) or "0.0"),
    ]
    refs = stress_references(planes) if "stress_ref" in case.flags("general key words") else {}
    # eq. (63) over the packing's volume (LAMMPS's pressure divides by the box's). dp3D signs
    # stresses tension positive (guide 2.7: "sigzz>=-50.E+06 ... 50 MPa compressive") and
    # pressure compression positive (2.4: "pressure>=200.E+06"): sigma_ij = -P_ij of
    # LAMMPS's virial pressure tensor, pressure = P (docs/units.md)
    per_volume = "*vol/v_dp3d_volume" if walls else ""
    love = {c: f"-{tensor_ref('c_dp3d_stress', c)}{per_volume}" for c in TENSOR_COMPONENTS}
    for k, c in enumerate(TENSOR_COMPONENTS):
        if k in refs:    # guide 4.5: the stress on the stress_ref objects (k < 3: an axis)
            out.append(equal(f"dp3d_sig_{c}", reference_stress_formula(k, planes,
                                                                      object_controlled)))
        elif f"sig_{c}" in ref_formulas:    # the reference volume's (guide 3.1.27)
            out.append(equal(f"dp3d_sig_{c}", ref_formulas[f"sig_{c}"]))
        else:
            out.append(equal(f"dp3d_sig_{c}", love[c]))
    if not outputs.reference_stress:
        # dp3D 3.6's tensor sigma_ab = sum F_a l_b / V is not symmetric where the torques are
        # not balanced; LAMMPS's xy is l_x F_y (dp3D's sigyx), the other triangle l_y F_x ...
        out += [equal(f"dp3d_love_sig_{c}", f"-c_dp3d_pvirial[{k + 1}]/"
                      + ("v_dp3d_volume" if walls else "vol"))
                for k, c in enumerate(PARTICLE_VIRIAL_VECTOR)]
    out.append(equal("dp3d_pressure", "-(v_dp3d_sig_xx+v_dp3d_sig_yy+v_dp3d_sig_zz)/3.0"
                     if refs or "sig_xx" in ref_formulas
                     else "c_dp3d_stress*vol/v_dp3d_volume" if walls else "c_dp3d_stress"))
    if outputs.love_stress:
        out += ["# what dp3D 3.6's tstress and log show beside the reference stresses: Love's",
                "# stress of the whole packing, eq. (63), the objects' contacts included",
                "# (measured, docs/outputs.md)",
                *[equal(f"dp3d_love_sig_{c}", love[c]) for c in TENSOR_COMPONENTS],
                equal("dp3d_love_pressure", f"c_dp3d_stress{per_volume}")]
    if material_stress_columns(coord):
        out += ["# composite: stress partition per material, guide eq. (64); the materials'",
                "# contributions add up to the stress of eq. (63)",
                compute("dp3d_matstress", "dp3d/material_stress")]
        for col in material_stress_columns(coord):
            comp, mat = col[4:6], int(col.rsplit("_", 1)[1])
            # material mat is atom type mat + 1, whose block counts from 0 for type 1
            out.append(equal(f"dp3d_{col}", "-" + tensor_ref("c_dp3d_matstress", comp, mat)
                             + ("*vol/v_dp3d_volume" if walls else "")))
    if uses_bonds(case):
        # tstress C31-C39: the stress of the unbonded contacts, the bonds and the broken
        # bonds, walls included, as dp3D 3.6 splits it (docs/outputs.md)
        out += [equal(f"dp3d_bond_sig_{c}{c}_{part}",
                      f"-{_state(f'virial_{c}{c}_{part}')}/v_dp3d_volume")
                for part in range(3) for c in "xyz"]
        # tstress C8: the springs' elastic energy, as dp3D 3.6 counts it (docs/outputs.md)
        out.append(equal("dp3d_elastic_energy", _state("elastic_energy")))
    out += [
        "# contacts of pair dp3d, tallied only on the steps that use them",
        compute("dp3d_state", "dp3d/state"),
        compute("dp3d_erot", "erotate/sphere"),
        compute("dp3d_ke", "ke"),
        "# the kinetic energy as dp3D counts it: the affine field of the strain rates included",
        "# (tstress C26kin_mJ, eq. 24's E_c; docs/outputs.md)",
        compute("dp3d_kinetic", "dp3d/kinetic_energy"),
        "# dp3D's force error, tstress C28ferror: the particles' mean |net contact force| over",
        "# their largest contact force (docs/outputs.md)",
        compute("dp3d_force_error", "dp3d/force_error"),
        # dp3D's zaver: each particle's contacts, those with objects included (its log:
        # zaver = (2 particle pairs + contacts with objects) / particles, measured)
        equal("dp3d_z", f"(2.0*{_state('contacts')}"
              + "".join(f"+{object_ref(p.fix_id, 'contacts')}" for p in planes) + ")/atoms"),
        # dp3D's amean/R: the mean contact radius over every contact, those with objects
        # included (measured: the release's cylinder, 0.1329 with its 254 wall contacts)
        *mean_contact_radius(planes),
        "# relative density counting each overlap lens once (docs/outputs.md)",
        equal("dp3d_density_geom", f"(v_dp3d_vsolid-{_state('lens_volume')})/v_dp3d_volume"),
        "# normalised kinetic energy, guide eq. (24): (Ec translation + rotation)/(n max(NR)),",
        "# Ec with the affine field as dp3D 3.6's (what its kin_energy= control holds)",
        equal("dp3d_ekin_norm", f"ternary({_state('max_nr')}>0.0,"
              f"(c_dp3d_kinetic+c_dp3d_erot)/(atoms*{_state('max_nr')}),0.0)"),
    ]
    out += ["# the factor on every particle density now (the log's ups(1) and ups(2))",
            equal("dp3d_ups", "f_dp3d_mass_scale" if numerics.mass_following
                  else rounded(numerics.mass_scale))]
    if numerics.mass_following:
        mf = numerics.mass_following
        measure = ("v_dp3d_love_pressure" if mf.dp3d and outputs.love_stress
                   else "v_dp3d_pressure")
        if mf.measure == "stress_norm":
            measure = "v_dp3d_stress_norm"
            rate = max(abs(r) for r in rates)
            out += ["# what the viscoplastic masses follow: the root mean square of the three "
                    "normal stresses,",
                    "# times the step's rate over the box's fastest one now (at most 100: a "
                    "stress control's rate varies)",
                    largest_of("dp3d_box_rate", ["abs(f_dp3d_box[1])",
                                                         "abs(f_dp3d_box[2])",
                                                         "abs(f_dp3d_box[3])",
                                                         rounded(0.01 * rate)]),
                    equal("dp3d_stress_norm", "sqrt((v_dp3d_sig_xx^2+v_dp3d_sig_yy^2+"
                          f"v_dp3d_sig_zz^2)/3.0)*{rounded(rate)}/v_dp3d_box_rate")]
        out += ["# the mass upscaling follows the mean pressure (docs/numerics.md): s = max(s_min, "
                "s_per_pascal max(p, p_floor)),",
                "# dp3D 3.6's masses, at once every 1000 steps, the time step kept"
                if mf.dp3d else
                "# the viscoplastic mode's masses, the time step kept (docs/numerics.md)"
                if mf.keep_step else
                "# the time step and the adaptive step's cap with its square root (defined before "
                "the adaptive step: it changes the masses before that one reads them)",
                fix("dp3d_mass_scale", "dp3d/mass_scale",
                    (str(mf.every), measure,
                     *map(rounded, (mf.s_per_pascal, mf.p_floor, mf.s_min, numerics.mass_scale)),
                     f"{mf.change_limit:g}",
                     *(("timestep", "keep") if mf.keep_step else ())))]
    if numerics.adaptive:
        step = numerics.adaptive
        out += ["# dp3D's adaptive time step (docs/numerics.md): dt = P safe_dt sqrt(m/(2 E* "
                "a)), P 4 pi (dp3D's masses: 1.94),",
                "# m the mean particle mass, a the mean contact radius, E* the largest",
                fix("dp3d_timestep", "dp3d/timestep",
                    (str(step.every), *map(rounded, (step.safe_dt, max(estar.values()),
                                                     step.dt_max)), "dp3d_state",
                     *(() if step.period == STEP_PERIOD else ("period", rounded(step.period)))))]
    if kin_energy_target(case):
        out += ["# what the kin_energy control of fix dp3d/box reads: eq. (24), -1 before any "
                "contact",
                equal(KIN_ENERGY_VARIABLE,
                      f"ternary({_state('max_nr')}>0.0,v_dp3d_ekin_norm,-1.0)")]
    if ferror_target(case):
        out += ["# what the ferror control of fix dp3d/box reads: dp3D's force error (tstress",
                "# C28), 0 without contacts (the factor stays)",
                equal(FERROR_VARIABLE, "c_dp3d_force_error")]
    if vmax_target(case):
        speed_unit = r_mean / vmax_time_unit(case)
        out += ["# what the vmax control of fix dp3d/box reads: the largest particle speed in "
                "dp3D's units,",
                "# the mean radius per dp3D's time unit (its log's 'time (sec)'; "
                "docs/numerics.md); tstress column vmax",
                per_atom("dp3d_speed", "sqrt(vx*vx+vy*vy+vz*vz)"),
                reduce("dp3d_speed_max", "max", ("v_dp3d_speed",)),
                equal(VMAX_VARIABLE, f"c_dp3d_speed_max/{rounded(speed_unit)}"),
                equal("dp3d_vmax", f"v_{VMAX_VARIABLE}")]
    if rate_control(case):
        out += ["# tstress column rate_factor: the multiplier of the loading rates",
                equal("dp3d_rate_factor", _box("rate_factor"))]
    conds: list[str] = []
    watches: list[tuple[str, str, str]] = []   # each condition's quantity, op and value
    for c in case.termination:
        if c.name == "fracture":   # a maximum was reached, and the stress fell below f of it
            top, now = _box("sigma_abs_max"), _box("sigma_abs")
            conds.append(f"(({top} > 0.0) && ({now} <= {rounded(c.value)}*{top}))")
            # its quantity: the stress's distance above f of the maximum, met at 0 (1 Pa
            # before there is a maximum)
            watches.append((f"ternary({top}>0.0,{now}-{rounded(c.value)}*{top},1.0)", "<=",
                            rounded(0.0)))
            continue
        var = {"density": "v_dp3d_density", "epsilon": "v_dp3d_epsmax",
               "pressure": "v_dp3d_pressure", "time": "time", "timestep": "step",
               "sigxx": "v_dp3d_sig_xx", "sigyy": "v_dp3d_sig_yy", "sigzz": "v_dp3d_sig_zz",
               "epsvdot": "abs(v_dp3d_epsvdot)", "aoR": "v_dp3d_aoR",
               # dp3D's force error, 0 without contacts (dp3D stops there too: measured)
               "ferror": "c_dp3d_force_error",
               "Temp": "v_dp3d_temperature_c"}[c.name]
        conds.append(f"({var} {c.op} {rounded(c.value)})")
        watches.append((var, c.op, rounded(c.value)))
    out += [
        "",
        "# Simulation termination (input_dp3D '# simulation termination:')",
        equal("dp3d_stop", f'"{" || ".join(conds)}"'),
        "# each condition's quantity: fix dp3d/halt has the contacts tallied on the step",
        "# the run may end at, which is a dp3D output step (docs/numerics.md)",
        *(equal(f"dp3d_stop_q{k}", var) for k, (var, _, _) in enumerate(watches)),
        fix("dp3d_halt", "dp3d/halt", ("v_dp3d_stop", *(
            f"watch v_dp3d_stop_q{k} {op} {value}" for k, (_, op, value) in enumerate(watches)))),
        "",
    ]
    return "\n".join(out)


def box_loading(case: Case, rates: tuple[float, float, float],
                walled: tuple[int, ...] = (), object_controlled: set[int] | None = None,
                reference_stress: bool = False, has_objects: bool = False,
                kin_energy_steps: int = 1, objects_load: bool = False,
                objects_refusal: str | None = None) -> BoxLoading | None:
    """fix dp3d/box's loading from '# loading conditions:' and '# affine motion
    conditions:', or None when the box is not loaded.

    Strain rates are imposed per axis; sigxx= ... control the axis stress (tension
    positive) and pressure= the pressure, with the axis strain rates as the largest rate
    the controller may use (guide section 6: "strain-rates still must be given to help
    the controller"). objects_load: objects move the walled axes at their strain rates, so
    a strain-rate control has rates to scale even without a loaded box axis (the fix then
    only holds the multiplier the objects read); objects_refusal: why an object's motion
    cannot follow that multiplier.
    """
    b = case.block("loading conditions")
    line = b.line if b else None
    equal_stress = case.value("loading conditions", "equal_stress")
    if equal_stress:
        raise NotSupportedYet(f"not supported yet: equal_stress={equal_stress} ('# loading "
                              "conditions:'): the guide only points to dp3D's source "
                              "(compute_strnx_nstrn.f90) for what it does", case.path, line)
    axes: list[AxisLoad] = []
    pressure = case.value("loading conditions", "pressure")
    sig = {a: case.value("loading conditions", f"sig{a}{a}") for a in "xyz"}
    if pressure is not None and any(v is not None for v in sig.values()):
        raise Dp3dInputError("pressure= and sigxx=/sigyy=/sigzz= together: give one kind of "
                             "stress control ('# loading conditions:', guide 6)", case.path, line)
    object_controlled = object_controlled or set()
    for k, a in enumerate("xyz"):
        if not case.periodic[k]:
            if k in walled and (sig[a] is None or k in object_controlled) and pressure is None:
                continue     # its planes move with its strain rate, or a stress_ref object's
            if k in walled:
                raise NotSupportedYet(
                    f"not supported yet: sig{a}{a}= or pressure= on axis {a}, which objects "
                    "bound: mark the object to control with '. stress_ref' in the coordinate "
                    "file and give 'stress_ref' under '# general key words:' (guide 4.5)",
                    case.path, line)
            if rates[k] != 0.0 or sig[a] is not None or pressure is not None:
                raise NotSupportedYet(
                    f"not supported yet: loading axis {a} is not periodic; without objects "
                    "(guide 4.3) a free surface cannot be loaded", case.path, line)
            continue
        if sig[a] is not None:
            if sig[a] == 0.0:
                raise NotSupportedYet(f"not supported yet: sig{a}{a}=0 needs a stress scale "
                                      "for its controller (guide 2.16)", case.path, line)
            if rates[k] == 0.0:
                raise Dp3dInputError(f"sig{a}{a}= needs eps{a}dot= to set the strain rate of "
                                     "its controller (guide 6)", case.path, line)
            axes.append(AxisLoad(k, rates[k], sig[a]))
        elif rates[k] != 0.0 and pressure is None:
            axes.append(AxisLoad(k, rates[k]))
    if pressure is not None:
        if pressure <= 0.0:
            raise Dp3dInputError(f"pressure={pressure}: expected a positive pressure (Pa)",
                                 case.path, line)
    target = (pressure, max(abs(r) for r in rates)) if pressure is not None else None
    fracture = [c for c in case.termination if c.name == "fracture"]
    if fracture and len(case.termination) == 1:
        raise Dp3dInputError("fracture= must be combined with another termination criterion "
                             "(guide 6)", case.path, fracture[0].line)
    rate_control = box_rate_control(case, objects_refusal, kin_energy_steps, has_objects)
    # objects that load their axes leave the box fix the multiplier of a rate control, and
    # the watch of fracture= on the stress of the axis they load the fastest
    object_only = objects_load and (rate_control is not None or bool(fracture))
    if not axes and target is None and not object_only:
        if rate_control is not None:
            raise Dp3dInputError("the control of strain-rates scales the loading rates, and this "
                                 "case has none: give a strain rate or a stress control under "
                                 "'# loading conditions:'", case.path, line)
        if fracture:
            raise Dp3dInputError("fracture= needs a loaded axis (a strain rate or a stress)",
                                 case.path, fracture[0].line)
        return None
    vel = "constant" if "constant_velocity" in case.flags("general key words") else "current"
    control = pressure is not None or any(v is not None for v in sig.values())
    gains = controller(case, max(abs(r) for r in rates) or 1.0)
    # fracture=: the stress of the most strained axis (guide 2.9); the stress read is the
    # reference volume's, or Love's of the box
    # a viscous packing's stress follows the rate at once: its own control law
    viscous = ((case.value("plastic parameters", "Nvisco"), VISCOUS_CONTROL_GAIN,
                VISCOUS_CONTROL_LIMIT) if case.mode == "viscoplasticity" else None)
    loaded = case.strain_rates if not axes and target is None else rates
    return BoxLoading(tuple(axes), target, case.affine, vel, gains if control else None,
                      max(range(3), key=lambda k: abs(loaded[k])) if fracture else None,
                      # the packing's Love stress (the objects' volume), where only objects load
                      reference_stress or (not axes and target is None), rate_control,
                      viscous)


def box_loading_commands(loading: BoxLoading | None) -> list[str]:
    if loading is None:
        return []
    return [
        "# box loading (guide 6): strain rates per axis, stress or pressure control; "
        f"velocity {loading.velocity}:",
        "#   current: v = l epsdot (L = L0 exp(epsdot t)); constant: v = l0 epsdot",
        box_fix(loading),
    ]


def _plastic_style(case: Case, options: dict[str, str]) -> str:
    if case.mode != "elasto_plasticity":
        return ""    # rot_elast_only changes nothing where every contact is elastic
    out = " prefactor " + options.get("prefactor", EQ6_DEFAULTS["prefactor"])
    if "no_elasticity" in case.flags("elasto_plasticity and jamming key words"):
        out += " no_elasticity yes"
    if "rot_elast_only" in case.flags("general key words"):
        out += " rot_elast_only yes"
    return out


def _slip_style(laws: ContactModel, slip: str) -> str:
    """pair_style dp3d's slip words: what delta_t keeps while a contact slides."""
    return " slip whole" if slip == "whole" and laws.has_friction else ""


def _object_slip(o: ObjectFix, slip: str, laws: ContactModel) -> ObjectFix:
    """The object with fix dp3d/object's slip words (--object-slip): affine leaves the
    particle's own velocity out of its slip against every object, affine-planes against the
    planes."""
    affine = slip == "affine" or (slip == "affine-planes" and o.kind == ObjectKind.PLANE)
    return o.with_keyword("slip", "affine") if affine and laws.has_friction else o


def _reference_stress(case: Case, reference: ReferenceVolume | None) -> bool:
    return reference is not None and "stress_ref" in case.flags("general key words")


def writes_coordinates(case: Case) -> bool:
    return case.schedule("writing coordinate files")[0] != "none"


def material_stress_columns(coord: CoordFile) -> list[str]:
    """The tstress columns of eq. (64), sig_xx_mat_N ..., for a packing of several
    materials; none for one material."""
    present = sorted({p.material for p in coord.particles})
    if len(present) < 2:
        return []
    return [f"sig_{c}_mat_{m}" for m in present for c in ("xx", "yy", "zz", "xy", "xz", "yz")]


def run_chunk(case: Case) -> int:
    """Steps between two checks of the output schedules: RUN_CHUNK, or, under 'timestep=N'
    schedules, the largest divisor of their N's that is at most RUN_CHUNK, so that their
    rows and files come every N steps, as dp3D writes them."""
    # the sintering mode's steps are few and long (its quasi-static solve): its schedules are
    # checked every SINTER_RUN_CHUNK steps
    limit = SINTER_RUN_CHUNK if case.mode == "sintering" else RUN_CHUNK
    steps = [round(inc) for what, inc in map(case.schedule, SCHEDULE_BLOCKS)
             if what == "timestep" and inc is not None and round(inc) >= 1]
    if not steps:
        return limit
    common = math.gcd(*steps)
    return next(d for d in range(min(common, limit), 0, -1) if common % d == 0)


def _dump_every(case: Case, dt: float, rates: tuple[float, float, float], box: list[float],
                vsolid: float) -> int:
    """Steps between dumps of the ``lmp -in`` path, from the coordinate-file schedule.

    Time and time-step increments are exact; density and strain increments are
    converted with the initial rates. dp3d-lmp itself writes _coord files on the
    exact schedule.
    """
    what, inc = case.schedule("writing coordinate files")
    steps: float | None = None
    if what == "timestep":
        steps = inc
    elif what == "time":
        steps = inc / dt
    elif what == "epsilon" and max(map(abs, rates)) > 0:
        steps = inc / (max(map(abs, rates)) * dt)
    elif what == "density" and sum(rates) != 0:
        vol = (box[3] - box[0]) * (box[4] - box[1]) * (box[5] - box[2])
        steps = inc / (vsolid / vol * abs(sum(rates)) * dt)
    if steps is None:
        return 100 * RUN_CHUNK
    return max(RUN_CHUNK, int(round(steps / RUN_CHUNK)) * RUN_CHUNK)
