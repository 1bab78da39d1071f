"""Bonds of the coordinate file (guide 4.6) with the stiffness bond model (guide 2.12-2.14,
eqs. 35-37 and 42), as dp3D 3.6 computes them (measured: docs/contact_laws.md, "Bonds: the
stiffness model"): what this version runs of the bond key words, the pair laws, the bonds'
starting history (their overlap when made, delta_0) and the materials the numerics see.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .contact_model import ContactModel, PairLaws, StiffnessBond
from .coordfile import CoordFile, ObjectKind
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case
from .periodic import nearest_image
from .scene import Material
from .thermal_expansion import has_stages, pair_expansion

BONDS_CLASS = "elasto_plasticity and jamming key words"
BOND_KEYS = "bond key words"
# the bond key words this version runs; every other one is refused with its reason
STIFFNESS_KEYS = ("stiffness", "Rankine", "geom",   # geom changes nothing there (measured)
                  "only_bonds", "part_hydrostatic")
# a bond holds while its spheres are at most (R_i + R_j)(1 + BOND_REACH) apart (pair_style
# dp3d bond_reach): the neighbour cutoff of a bonded scene. The stiffness bonds break, or
# hold, far below it (their strains are ~1e-3); a bond stretched past it stops the run.
BOND_REACH = 0.1
# the equivalent Young's modulus of a bonded material, for the numerics and dp3D's units
# only: a chain's E = 2 K_N / pi (guide eq. 38), with K the larger of K_N and K_T
EQUIVALENT_POISSON = 0.25


def uses_bonds(case: Case) -> bool:
    return "bonds" in case.flags(BONDS_CLASS)


def heated_bonds(case: Case) -> bool:
    """Stiffness bonds under temperature stages outside the sintering mode (their
    T_expansion, translators/thermal_expansion.py; tstress C29 and the _coord Temp column
    carry the temperature)."""
    return case.mode != "sintering" and uses_bonds(case) and has_stages(case)


def check_bonds(case: Case, coord: CoordFile) -> list[str]:
    """What this version runs with 'bonds': the stiffness model (K_N, K_T), eq. (30) or
    Rankine's eq. (42), from the coordinate file's bonds (between particles, and with
    planes), whose bond rule must be geom, as dp3D 3.6 has it. Returns its warnings."""
    notes: list[str] = []
    b = case.block(BOND_KEYS)
    line = b.line if b else case.block(BONDS_CLASS).line
    keys = case.flags(BOND_KEYS)
    if "stiffness" not in keys:
        raise NotSupportedYet("not supported yet: bonds without 'stiffness' under '# bond key "
                              "words:' (large_bonds_full, large_bonds, small_bonds: their "
                              "f_N and f_T of eqs. 25-28 are not measured yet; guide 2.9-2.11)",
                              case.path, line)
    # i_range, a contact type of dp3D 3.6's list, runs the stiffness model as geom does
    # (measured: byte-identical tstress on the chain; the release's thermal_dilatation has it)
    if coord.bond_type not in ("geom", "i_range"):
        raise Dp3dInputError(f"{coord.path}: its bonds are '{coord.bond_type}', and the stiffness "
                             "bond model takes 'geom' bonds (dp3D 3.6 stops: \"geom option in "
                             "input_dp3D but Coble bonds in coordinate file\"); write 'geom' "
                             "after the count of 'bonded contacts (i,j):'", coord.path or
                             case.path, 1)
    if not coord.bonds:
        raise Dp3dInputError(f"{coord.path}: the stiffness bond model needs bonds that hold "
                             "in the coordinate file (dp3D 3.6 stops without, also when a "
                             "_histc restarts broken ones: \"Stiffness model and ... "
                             "felast_mean=0. are not compatible\")", coord.path or case.path, 1)
    with_objects = [(i, j) for i, j in coord.bonds if max(i, j) > coord.n_particles]
    kinds = {coord.objects[max(i, j) - coord.n_particles - 1].kind for i, j in with_objects}
    if kinds - {ObjectKind.PLANE}:
        i, j = next((i, j) for i, j in with_objects
                    if coord.objects[max(i, j) - coord.n_particles - 1].kind != ObjectKind.PLANE)
        raise NotSupportedYet(f"not supported yet: bonds with spheres or cylinders (bond {i}-{j} "
                              f"of {coord.path}); bonds with planes run (guide 2.12)",
                              coord.path or case.path, 1)
    if with_objects and coord.path and Path(coord.path + "_histc").exists():
        raise NotSupportedYet("not supported yet: restarting bonds with objects from a _histc "
                              "(their delta_0 is not in its object rows yet)", coord.path, 1)
    other = [k for k in keys if k not in STIFFNESS_KEYS]
    order = [min(i, j) for i, j in coord.bonds]
    if order != sorted(order):
        k = next(k for k in range(1, len(order)) if order[k] < order[k - 1])
        notes.append(f"WARNING: {coord.path}: its bond {coord.bonds[k][0]}-{coord.bonds[k][1]} "
                     "comes after bonds of higher particle numbers: dp3D 3.6, which reads "
                     "the list sorted (as cdp3D writes it), would add an unbonded contact to "
                     "such a bond's pair (measured); dp3d-lmp bonds it once")
    if other:
        raise NotSupportedYet(f"not supported yet: {' '.join(other)} with the stiffness bond "
                              "model (guide 2.9-2.14): 'beam' adds the moments of eq. (29), "
                              "not measured yet in dp3D", case.path, line)
    for key in b.values if b else {}:
        raise NotSupportedYet(f"not supported yet: {key}= under '# bond key words:' with the "
                              "stiffness bond model (guide 2.8-2.14)", case.path, line)
    if "part_hydrostatic" in keys:
        _check_particle_strength(case, "Rankine" in keys)
        if coord.objects:
            notes.append(f"WARNING: {case.path}: part_hydrostatic sums each particle's "
                         "contacts with particles; its contacts with the objects are left "
                         "out (what dp3D 3.6 does with them is not measured)")
    adhes = case.pair_values("work of adhesion parameters", "adhes")
    if any(v > 0.0 for v in adhes.values()):
        ab = case.block("work of adhesion parameters")
        raise NotSupportedYet("not supported yet: adhesion (adhes > 0) with the stiffness bond "
                              "model (dp3D names it 'Stiffness K_N with DMT'; not measured)",
                              case.path, ab.line if ab else None)
    young = case.material_values("elastic parameters", "E")
    for m, e in young.items():
        if e:
            raise Dp3dInputError(f"E({m})={e:g}: the stiffness bond model takes K_N and K_T, "
                                 "and dp3D 3.6 refuses a material with both K_N and E non-zero",
                                 case.path, case.material_line("elastic parameters", "E", m))
    return notes


def _check_particle_strength(case: Case, rankine: bool) -> None:
    """part_hydrostatic's inputs as dp3D 3.6 takes them: no strength in shear, and one
    strength per material, sig_N(m,m) (measured: 'Mean particle strength' of its log)."""
    if rankine:
        raise NotSupportedYet("not supported yet: Rankine with part_hydrostatic (two bond "
                              "failure criteria; what dp3D 3.6 does with both is not measured)",
                              case.path, case.block(BOND_KEYS).line)
    sig_t = case.pair_values("bond strength in shear", "sig_T")
    shear = [(i, j) for (i, j), v in sig_t.items() if v != 0.0]
    if shear:
        i, j = shear[0]
        raise Dp3dInputError(f"sig_T({i},{j})={sig_t[(i, j)]:g}: the fracture criterion "
                             "part_hydrostatic does not use any bond strength in shear (dp3D "
                             "3.6 stops on it: give sig_T=0 or none)", case.path,
                             case.block("bond strength in shear").line)
    sig_n = case.pair_values("bond strength in tension", "sig_N")
    mixed = [(i, j) for (i, j), v in sig_n.items() if i != j and v != 0.0]
    if mixed:
        i, j = mixed[0]
        raise NotSupportedYet(f"not supported yet: sig_N({i},{j}) between two materials with "
                              "part_hydrostatic, whose strength is each particle's own, "
                              "sig_N(m,m) of its material (dp3D 3.6, measured)", case.path,
                              case.block("bond strength in tension").line)


def bond_style_words(case: Case) -> str:
    """pair_style dp3d's words of the bond key words: only_bonds, and part_hydrostatic's
    relative density (the packing's, v_dp3d_density)."""
    keys = case.flags(BOND_KEYS)
    return ((" only_bonds yes" if "only_bonds" in keys else "")
            + (" particle_strength v_dp3d_density" if "part_hydrostatic" in keys else ""))


def stiffness_laws(case: Case, present: list[int], bonded_pairs: set[tuple[int, int]],
                   particle_materials: frozenset[int] = frozenset()) -> ContactModel:
    """Eq. (35)'s K of each material pair, 2 K1 K2 / (K1 + K2) (dp3D 3.6, measured), its
    strengths and friction; particle_materials: those of the particles (part_hydrostatic
    needs their strengths)."""
    kn = case.material_values("bond stiffnesses", "K_N")
    kt = case.material_values("bond stiffnesses", "K_T")
    sig_n = case.pair_values("bond strength in tension", "sig_N")
    sig_t = case.pair_values("bond strength in shear", "sig_T")
    frict = case.pair_values("friction parameters", "frict")
    rankine = "Rankine" in case.flags(BOND_KEYS)
    # part_hydrostatic: sig_N(m,m) is the strength of each particle of material m
    particle_strength = "part_hydrostatic" in case.flags(BOND_KEYS)
    for m in present:
        for name, k in (("K_N", kn), ("K_T", kt)):
            if k.get(m, 0.0) <= 0.0:
                sb = case.block("bond stiffnesses")
                raise Dp3dInputError(f"{name}({m}) must be > 0: particles or objects of "
                                     f"material {m} are in the coordinate file, and the "
                                     "stiffness bond model needs K_N and K_T (guide eq. 35)",
                                     case.path, sb.line if sb else None)
    pairs: dict[tuple[int, int], PairLaws] = {}
    for i in present:
        for j in present:
            if i > j:
                continue
            if particle_strength:
                if i == j and i in particle_materials and sig_n.get((i, i), 0.0) <= 0.0:
                    sb = case.block("bond strength in tension")
                    raise Dp3dInputError(f"sig_N({i},{i}) must be > 0: with part_hydrostatic "
                                         f"it is the strength of the particles of material {i}",
                                         case.path, sb.line if sb else None)
            elif (i, j) in bonded_pairs:
                for name, table, needed in (("sig_N", sig_n, True), ("sig_T", sig_t, not rankine)):
                    if needed and (i, j) not in table:
                        key = ("bond strength in tension" if name == "sig_N"
                               else "bond strength in shear")
                        sb = case.block(key)
                        raise Dp3dInputError(f"{name}({i},{j}) is needed: particles of "
                                             f"materials {i} and {j} are bonded (guide eq. "
                                             f"{'42' if rankine else '30'})", case.path,
                                             sb.line if sb else None)
            law = StiffnessBond(mixed_stiffness(kn[i], kn[j]), mixed_stiffness(kt[i], kt[j]),
                                sig_n.get((i, j), 0.0), sig_t.get((i, j), 0.0),
                                frict.get((i, j), 0.0), rankine,
                                pair_expansion(case, i, j) if has_stages(case) else 0.0)
            pairs[(i, j)] = PairLaws(None, (law,))
    return ContactModel(pairs)


def mixed_stiffness(k1: float, k2: float) -> float:
    """A pair of materials' K: the two in series, 2 K1 K2 / (K1 + K2) (dp3D 3.6, measured)."""
    return 2.0 * k1 * k2 / (k1 + k2)


def bonded_material_pairs(coord: CoordFile) -> set[tuple[int, int]]:
    """The material pairs the coordinate file's bonds join (objects' materials included)."""
    mat = [p.material for p in coord.particles] + [o.material for o in coord.objects]
    return {tuple(sorted((mat[i - 1], mat[j - 1]))) for i, j in coord.bonds}


def object_bond_texts(coord: CoordFile, scale: float) -> dict[int, str]:
    """fix dp3d/object's history_file rows of the bonds with each plane (object number ->
    text): tag h_x h_y h_z delta_max flag N_1 delta_0 theta_N theta_Tx theta_Ty theta_Tz
    (SI), each bonded (flag 1) at its overlap with the plane now, R - (d - n . x)."""
    n = coord.n_particles
    out: dict[int, list[str]] = {}
    for i, j in coord.bonds:
        p_id, o_id = min(i, j), max(i, j)
        if o_id <= n:
            continue
        obj = coord.objects[o_id - n - 1]
        p = coord.particles[p_id - 1]
        nx, ny, nz, d = obj.params
        delta0 = (p.radius - (d - (nx * p.x + ny * p.y + nz * p.z))) * scale
        out.setdefault(o_id, ["# tag h_x h_y h_z delta_max flag N_1 delta_0 theta_N theta_Tx "
                              "theta_Ty theta_Tz (SI): the coordinate file's bonds with this "
                              "plane"]).append(f"{p_id} 0 0 0 0 1 0 {delta0!r} 0 0 0 0")
    return {o: "\n".join(rows) + "\n" for o, rows in out.items()}


def equivalent_materials(case: Case, present: list[int], density: dict[int, float]
                         ) -> dict[int, Material]:
    """The materials the numerics and dp3D's units see: E = 2 K / pi (eq. 38), K the larger
    of K_N and K_T; no law uses it."""
    kn = case.material_values("bond stiffnesses", "K_N")
    kt = case.material_values("bond stiffnesses", "K_T")
    return {m: Material(2.0 * max(kn.get(m, 0.0), kt.get(m, 0.0)) / math.pi,
                        EQUIVALENT_POISSON, density[m]) for m in present}


def bond_history_text(coord: CoordFile, periodic: tuple[bool, ...], scale: float) -> str:
    """pair dp3d's history_file rows of the coordinate file's bonds (tag_i tag_j h_x h_y h_z
    delta_max flag N_1 delta_0 theta_N theta_Tx theta_Ty theta_Tz, SI): each bonded (flag 1)
    at its overlap now, delta_0 of eq. (35) (dp3D's hinit)."""
    box = np.array(coord.box, dtype=float) * scale
    lengths = box[3:] - box[:3]
    rows = ["# tag_i tag_j h_x h_y h_z delta_max flag N_1 delta_0 theta_N theta_Tx theta_Ty "
            "theta_Tz (SI): the coordinate file's bonds"]
    for i, j in coord.bonds:
        if max(i, j) > coord.n_particles:     # a bond with an object: its fix's file
            continue
        a, b = coord.particles[i - 1], coord.particles[j - 1]
        d = nearest_image(np.array([a.x - b.x, a.y - b.y, a.z - b.z]) * scale, lengths, periodic)
        delta0 = (a.radius + b.radius) * scale - float(np.linalg.norm(d))
        if delta0 < -BOND_REACH * (a.radius + b.radius) * scale:
            raise Dp3dInputError(f"bond {i}-{j}: its spheres are {-delta0:.4g} m apart, past "
                                 f"the {BOND_REACH:g} (R_i + R_j) a bond holds across",
                                 coord.path, 1)
        lo, hi = min(i, j), max(i, j)
        rows.append(f"{lo} {hi} 0 0 0 0 1 0 {delta0!r} 0 0 0 0")
    return "\n".join(rows) + "\n"
