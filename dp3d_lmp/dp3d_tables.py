"""dp3D 3.6's own columns of tstress, zave and cstatus (guide section 5; the layout read
off dp3D 3.6's files, docs/outputs.md): numbered names, dp3D's order and units (stresses
in MPa, compression negative, the mean pressure positive; times in s and h; energies in
mJ; radii in microns), Fortran E formats. dp3d-lmp's own columns (SI units, named) follow
them on the same line, so that a dp3D user's scripts, which count columns, read dp3D's,
and dp3d-lmp's tools and tests read theirs by name.

What dp3d-lmp cannot fill yet is written as dp3D writes an unused column, zero
(UNFILLED, listed in docs/outputs.md)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from dp3d_lmp.translators.fortran import format_e

TSTRESS = ("C1rou", "C2epsx", "C3epsy", "C4epsz", "C5istep", "C6time(s)", "C7time(h)",
           "C8elast_energy(mJ)", "C9pmean", "C10q(Mises)", "C11sigxx", "C12sigyy",
           "C13sigzz", "C14sigxy", "C15sigxz", "C16sigyx", "C17sigyz", "C18sigzx",
           "C19sigzy", "C20epsxdot", "C21epsydot", "C22epszdot", "C23epsvdot", "C24Ddot",
           "C25kin_n", "C26kin_mJ", "C27dt(s)", "C28ferror", "C29Temp(C)", "C30rp(mic)",
           "C31sigxx_0", "C32sigyy_0", "C33sigzz_0", "C34sigxx_1", "C35sigyy_1",
           "C36sigzz_1", "C37sigxx_2", "C38sigyy_2", "C39sigzz_2")
ZAVE = ("C1rou", "C2epsx", "C3epsy", "C4epsz", "C5zaver", "C6z11", "C7z12", "C8z21", "C9z22",
        "C10zclumps", "C11ameanoR", "C12%kelastu", "C13%ktensile", "C14ksnap", "C15%stick",
        "C16ao2rpeq", "C17ao2rpeqcl0", "C18Npart", "C19ho2rpeq", "C20hmeanoR", "C21rp_mic",
        "C22sigma_rp", "C23dgeom")
CSTATUS = ("C1rou", "C2epsx", "C3epsy", "C4epsz", "C5kn1", "C06hertzian", "C07failed_hertz",
           "C08linear_elast", "C09unl_st_r_<h1", "C10unl_st_r_<h0", "C11layer_b_1",
           "C12layer_b_2", "C13layer_b_f", "C14bondplastshe", "C15bondplastcom",
           "C16bondplastens", "C17bonded", "C18brok_b_plast", "C19broken_bond",
           "C20brk_bd_<h1", "C21brk_bd_<h0", "C22bonded_Hertz", "C23brok_b_Hertz",
           "C24plastic", "C25plast_unl", "C26plastic_ld", "C27unload_ld", "C28snap_pl_ld",
           "C29sinter", "C30small_sinter", "C31sinter_equil", "C32sinter_bm",
           "C33viscoplast")
# dp3D 3.6's rupt, written in a run with bonds: one row per output, its bonds that hold,
# those broken since the start in tension and in shear, the clusters of bonded particles
# (a particle without bonds is one), the two largest, and the particles per cluster
# (measured: chains of four spheres, bonded, breaking; C12-C14 dp3D writes 'na' there)
RUPT = ("C1rou", "C2epsx", "C3epsy", "C4epsz", "C5bonds", "C6Nrupt", "C7Trupt", "C8nclust",
        "C9nmax1", "C10nmax2", "C11npercluster", "C12sigN_bmin", "C13sigN_bmax",
        "C14sigT_bmax")
# dp3D 3.6's fract_bonds: one row per bond broken (its chains of four spheres, measured)
FRACT_BONDS = ("C1rou", "C2epsx", "C3epsy", "C4epsz", "C5istep", "C6i", "C7j", "C8mode",
               "C9aoRpmean", "C10sigrbond(MPa)", "C11_coord", "c12_mati", "c13_matj",
               "C14e_en(mJ)", "C15ijrm", "C16xrm_micron", "C17yrm_micron", "C18zrm_micron")
# columns dp3D writes as whole numbers
INTEGERS = {"C5istep", "C14ksnap", "C18Npart", "C5kn1", *CSTATUS[5:], *RUPT[4:10], "C6i",
            "C7j", "c12_mati", "c13_matj", "C15ijrm"}
# what dp3d-lmp writes as zero for now, and why (docs/outputs.md)
UNFILLED = {
    "C8elast_energy(mJ)": "filled with the stiffness bonds; else dp3D 3.6 writes 0 in it too "
                          "(every run measured, an elastic "
                          "lattice included)",
    "C29Temp(C)": "filled in the sintering mode (its temperature); no thermal mode yet",
    **{c: "no bonds in the run (filled with the stiffness bonds)" for c in (
        "C34sigxx_1", "C35sigyy_1", "C36sigzz_1", "C37sigxx_2", "C38sigyy_2", "C39sigzz_2")},
    "C10zclumps": "no clumps yet",
    **{c: "no bonds but the stiffness model's, no grain growth (sinter_bm) yet"
       for c in CSTATUS[6:]
       if c not in ("C24plastic", "C25plast_unl", "C26plastic_ld", "C27unload_ld",
                    "C33viscoplast", "C17bonded", "C19broken_bond", "C29sinter",
                    "C30small_sinter", "C31sinter_equil")},
}
MPA = 1.0e-6
MICRON = 1.0e6     # m -> microm, dp3D's unit of radii in its tables


@dataclass(frozen=True)
class PackingConstants:
    """What the rows need that does not change during a run. The particles' number and radii
    are measured in LAMMPS (compute dp3d/solid): the record's atoms, mean_radius and
    radius_deviation (m)."""
    material_one: bool              # every particle is of material 1
    large_dens: bool = False        # cstatus's plastic_ld and unload_ld columns
    viscoplastic: bool = False      # cstatus's viscoplast column
    sintering: bool = False         # cstatus's sinter, small_sinter and sinter_equil columns


def dp3d_stress(rec: dict[str, float]) -> str:
    """The prefix of the record's stresses that dp3D's tstress shows: Love's stress of the
    whole packing ('love_sig') where stress_ref objects give the reference stresses
    ('sig', docs/outputs.md), else 'sig'."""
    return "love_sig" if "love_sig_xx" in rec else "sig"


def mises(rec: dict[str, float], prefix: str = "sig") -> float:
    """von Mises' equivalent stress q of the packing's stress tensor (Pa)."""
    xx, yy, zz = rec[f"{prefix}_xx"], rec[f"{prefix}_yy"], rec[f"{prefix}_zz"]
    shear = rec[f"{prefix}_xy"] ** 2 + rec[f"{prefix}_xz"] ** 2 + rec[f"{prefix}_yz"] ** 2
    return math.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2) + 3.0 * shear)


def dp3d_kinetic_energy(rec: dict[str, float]) -> float:
    """tstress's C26kin_mJ as dp3D 3.6 writes it: the particles' mean kinetic energy, one
    half m v^2 with m in kg and v in mm/s (so 10^6 times the mean in J), whatever its
    header's 'mJ' says, v holding the affine field of the strain rates (compute
    dp3d/kinetic_energy, the record's kin_energy_dp3d). Measured with dp3D_seq on pairs and
    chains of spheres pushing apart (docs/outputs.md): its C26 is the same multiple of the
    sum of R^3 v^2 of its _coord files over the particle count, with two particles or five
    (three of them at rest), and it follows its masses (radii x2, upscale(1) x10, density
    x2, E x2, safe_dt x2); under strain rates v is that of its _coord files plus the affine
    field about the box's centre. It adds the rotations' energy, one half I w^2 with
    I = 2/5 m R^2 (rot_energy, compute erotate/sphere): on a pair spinning up from a loaded
    tangential spring, its C26 is the two energies' sum to the printed digit, the
    rotations 0.61 of the translations (measured 2026-12-24, docs/outputs.md)."""
    return (rec["kin_energy_dp3d"] + rec["rot_energy"]) * 1.0e6 / rec["atoms"]


def tstress_values(rec: dict[str, float], k: PackingConstants) -> dict[str, float]:
    shown = dp3d_stress(rec)
    sig = {c: rec[f"{shown}_{c}"] * MPA for c in ("xx", "yy", "zz", "xy", "xz", "yz")}
    # dp3D's sigma_ab = sum F_a l_b / V: LAMMPS's xy (l_x F_y) is its sigyx, and its sigxy
    # is the other triangle, l_y F_x, where the record has it (Love's stress; a reference
    # volume's is symmetric). Measured: a pair spinning up from a loaded tangential spring,
    # C15sigxz ~ 0 and C18sigzx its spring's stress (benchmarks/dp3d_spinning_pair.py)
    other = {c: rec.get(f"love_sig_{c[::-1]}", rec[f"{shown}_{c}"]) * MPA
             for c in ("xy", "xz", "yz")}
    pressure = rec["love_pressure" if shown == "love_sig" else "pressure"]
    rates = [rec.get(f"eps{a}dot", 0.0) for a in "xyz"]
    return {
        "C1rou": rec["density"], "C2epsx": rec["epsx"], "C3epsy": rec["epsy"],
        "C4epsz": rec["epsz"], "C5istep": rec["timestep"], "C6time(s)": rec["time"],
        "C7time(h)": rec["time"] / 3600.0, "C9pmean": pressure * MPA,
        "C10q(Mises)": mises(rec, shown) * MPA,
        "C11sigxx": sig["xx"], "C12sigyy": sig["yy"], "C13sigzz": sig["zz"],
        "C14sigxy": other["xy"], "C15sigxz": other["xz"], "C16sigyx": sig["xy"],
        "C17sigyz": other["yz"], "C18sigzx": sig["xz"], "C19sigzy": sig["yz"],
        "C20epsxdot": rates[0], "C21epsydot": rates[1], "C22epszdot": rates[2],
        "C23epsvdot": rec["epsvdot"],
        # the densification rate: the solid volume is constant, so d(rho)/dt = -rho epsvdot
        "C24Ddot": -rec["density"] * rec["epsvdot"],
        "C25kin_n": rec["ekin_norm"], "C26kin_mJ": dp3d_kinetic_energy(rec),
        "C27dt(s)": rec["dt"],
        # with the stiffness bonds, dp3D 3.6's elastic energy in 1e-6 J (its 'mJ'; measured
        # on chains: 1/2 k u^2 of the normal springs, of the bonds' tangential ones); 0 else
        "C8elast_energy(mJ)": rec.get("elastic_energy", 0.0) * 1.0e6,
        # dp3D's force error (compute dp3d/force_error, measured: docs/outputs.md)
        "C28ferror": rec["ferror"], "C30rp(mic)": rec["mean_radius"] * MICRON,
        # the sintering mode's temperature (degC); 0 in the other modes, as dp3D writes it
        "C29Temp(C)": rec.get("temperature_c", 0.0),
        # the stress of the non-bonded contacts (status 0) is all of it, with no bonds; with
        # the stiffness bonds dp3D 3.6 splits it: unbonded (_0), bonds (_1), broken (_2)
        # (measured: a chain with one of each, the three adding up to C11-C13)
        **({f"C{31 + 3 * part + k}sig{c}{c}_{part}": rec[f"bond_sig_{c}{c}_{part}"] * MPA
            for part in range(3) for k, c in enumerate("xyz")} if "bond_sig_xx_0" in rec else
           {"C31sigxx_0": sig["xx"], "C32sigyy_0": sig["yy"], "C33sigzz_0": sig["zz"]}),
    }


def contact_totals(rec: dict[str, float]) -> dict[str, float]:
    """The record's contact tallies, the particle pairs' and the objects' together, as dp3D
    counts its contacts (lammps_plugins/contact_tally.h): contacts, plastic, plast_unl,
    elastic_unloading, tensile, sliding and the sums sum_a_2rstar, sum_delta_2rstar,
    sum_delta."""
    out = {"contacts": rec.get("n_contacts", 0) + object_contacts(rec)}
    for name in ("plastic", "plast_unl", "elastic_unloading", "tensile", "sliding",
                 "sum_a_2rstar", "sum_delta_2rstar", "sum_delta"):
        out[name] = rec.get(name, 0.0) + _object_sum(rec, f"{name}_", float)
    return out


def contact_means(rec: dict[str, float]) -> dict[str, float]:
    """zave's percentages and means over every contact, as dp3D 3.6 writes them (measured,
    docs/outputs.md): C12%kelastu the Hertzian contacts unloading, C13%ktensile those in
    tension, C15%stick those not sliding (100 without contacts), C16ao2rpeq the mean of
    a/(2 R*) (C17ao2rpeqcl0 the same: no clumps), C19ho2rpeq of delta/(2 R*), C20hmeanoR the
    mean delta over the mean radius."""
    c = contact_totals(rec)
    n = c["contacts"]
    if n <= 0:
        return {"C15%stick": 100.0}
    a_2rstar = c["sum_a_2rstar"] / n
    return {"C12%kelastu": 100.0 * c["elastic_unloading"] / n,
            "C13%ktensile": 100.0 * c["tensile"] / n,
            "C15%stick": 100.0 * (1.0 - c["sliding"] / n),
            "C16ao2rpeq": a_2rstar, "C17ao2rpeqcl0": a_2rstar,
            "C19ho2rpeq": c["sum_delta_2rstar"] / n,
            "C20hmeanoR": c["sum_delta"] / n / rec["mean_radius"]}


def zave_values(rec: dict[str, float], k: PackingConstants) -> dict[str, float]:
    return {
        "C1rou": rec["density"], "C2epsx": rec["epsx"], "C3epsy": rec["epsy"],
        "C4epsz": rec["epsz"], "C5zaver": rec["z_mean"],
        # z_ij (dp3d_lmp/pair_coordination.py); with only material 1, from the record
        "C6z11": rec.get("z11", 2.0 * rec.get("n_contacts", 0) / rec["atoms"]
                         if k.material_one else 0.0),
        "C7z12": rec.get("z12", object_contacts(rec) / rec["atoms"] if k.material_one
                         else 0.0),
        "C8z21": rec.get("z21", 0.0), "C9z22": rec.get("z22", 0.0),
        "C11ameanoR": rec["aoR"], "C14ksnap": rec.get("ksnap", 0),
        "C18Npart": rec["atoms"], "C21rp_mic": rec["mean_radius"] * MICRON,
        "C22sigma_rp": rec["radius_deviation"] * MICRON, "C23dgeom": rec["density_geom"],
        **contact_means(rec),
    }


def object_contacts(rec: dict[str, float]) -> int:
    """The contacts of the particles with the objects: the record's contacts_N, one per
    object."""
    return _object_sum(rec, "contacts_")


def cstatus_values(rec: dict[str, float], k: PackingConstants) -> dict[str, float]:
    # dp3D's C5kn1 counts the contacts with objects too (the release's cylinder at its start:
    # 1078 = 830 between particles + 248 with the cylinders, its log's 'w objects'), and
    # their statuses with the particles' (its large_dens unloading: all 1163 contacts, 208
    # of them with the walls, plastic_ld or unload_ld, none hertzian). Under large_dens the
    # two statuses are its C26plastic_ld and C27unload_ld
    totals = contact_totals(rec)
    contacts, plastic, unloading = (int(round(totals[n]))
                                    for n in ("contacts", "plastic", "plast_unl"))
    # the viscoplastic mode's contacts are all C33viscoplast (measured: the release's
    # closedie_viscoplast packing, every contact), tallied as loading plastically
    loading_name, unloading_name = (("C26plastic_ld", "C27unload_ld") if k.large_dens
                                    else ("C33viscoplast", "C25plast_unl") if k.viscoplastic
                                    else ("C24plastic", "C25plast_unl"))
    # stiffness bonds: those that hold (C17bonded) and the broken ones in contact
    # (C19broken_bond), each counted in C5kn1 (measured: a chain of four bonds, one broken)
    bonds, broken = (int(round(rec.get(n, 0.0))) for n in ("bonds", "broken_bonds"))
    if k.sintering:
        # every neck is sinter, small_sinter below a = 0.1 (2 R*), or sinter_equil at a_eq
        # (measured: the release's sinter_velocity, 1240 small_sinter at its start; chains)
        small, equil = (int(round(rec.get(n, 0.0))) for n in ("small_sinter", "sinter_equil"))
        return {"C1rou": rec["density"], "C2epsx": rec["epsx"], "C3epsy": rec["epsy"],
                "C4epsz": rec["epsz"], "C5kn1": contacts, "C29sinter": contacts - small - equil,
                "C30small_sinter": small, "C31sinter_equil": equil}
    return {
        "C1rou": rec["density"], "C2epsx": rec["epsx"], "C3epsy": rec["epsy"],
        "C4epsz": rec["epsz"], "C5kn1": contacts,
        "C06hertzian": contacts - plastic - unloading - bonds - broken,
        loading_name: plastic, unloading_name: unloading,
        "C17bonded": bonds, "C19broken_bond": broken,
    }


def rupt_values(rec: dict[str, float]) -> dict[str, float | str]:
    """A row of dp3D's rupt from the record (the bond clusters of dp3d_lmp/driver.py)."""
    clusters = rec.get("clusters", 0)
    return {"C1rou": rec["density"], "C2epsx": rec["epsx"], "C3epsy": rec["epsy"],
            "C4epsz": rec["epsz"], "C5bonds": rec.get("bonds", 0),
            "C6Nrupt": rec.get("breaks_tension", 0), "C7Trupt": rec.get("breaks_shear", 0),
            "C8nclust": clusters, "C9nmax1": rec.get("cluster_max1", 0),
            "C10nmax2": rec.get("cluster_max2", 0),
            "C11npercluster": rec["atoms"] / clusters if clusters else 0.0,
            "C12sigN_bmin": "na", "C13sigN_bmax": "na", "C14sigT_bmax": "na"}


def fract_bonds_row(rec: dict[str, float], event: list[float], mats: list[int],
                    radii: list[float], mean_radius: float,
                    strengths: dict[tuple[int, int], list[float]], coord_name: str) -> str:
    """A row of dp3D's fract_bonds for one break (compute dp3d/bond_breaks: step i j mode,
    j an object's number for a bond with it): the density and strains of the output that
    reports it (dp3D's: of the step of the break), the step, the pair, the mode (tension,
    shear: Rankine's are tension, as dp3D's), the bond radius 2 R* over the mean radius,
    the strength it reached (MPa), the last _coord written, the materials; with
    part_hydrostatic the particle that broke it (C15ijrm), its centre (C16-C18, micron) and
    its strength, sig_N of its material (dp3D 3.6's, measured); C14e_en written as zero."""
    step, i, j, mode, particle = (int(v) for v in event[:5])
    mi, mj = mats[i - 1], mats[j - 1]    # mats: the particles', then the objects'
    ri = radii[i - 1]
    rstar = ri * radii[j - 1] / (ri + radii[j - 1]) if j <= len(radii) else ri    # a plane
    pair = (mats[particle - 1],) * 2 if particle else tuple(sorted((mi, mj)))
    sig_n, sig_t = strengths.get(pair, (0.0, 0.0))
    values = {"C1rou": rec["density"], "C2epsx": rec["epsx"], "C3epsy": rec["epsy"],
              "C4epsz": rec["epsz"], "C5istep": step, "C6i": i, "C7j": j,
              "C8mode": "tension" if mode == 1 else "shear",
              "C9aoRpmean": 2.0 * rstar / mean_radius,
              "C10sigrbond(MPa)": (sig_n if mode == 1 else sig_t) * MPA,
              "C11_coord": coord_name, "c12_mati": mi, "c13_matj": mj, "C15ijrm": particle,
              **({f"C{16 + k}{a}rm_micron": event[5 + k] * 1e6 for k, a in enumerate("xyz")}
                 if particle else {})}
    return dp3d_row(FRACT_BONDS, values)


def _object_sum(rec: dict[str, float], prefix: str, kind: type = int) -> float:
    """The sum of the record's PREFIX_N, one per object (whole numbers unless kind is
    float)."""
    return sum(kind(v) for name, v in rec.items()
               if name.startswith(prefix) and name[len(prefix):].isdigit())


def fortran_cell(value: float, kind: str = "e", width: int = 15, digits: int = 4) -> str:
    """One cell as dp3D writes it: the density (kind 'rou') as F8.6 after a space, a whole
    number ('int') or a Fortran E number of `digits` digits ('e'), right-aligned in width."""
    if kind == "rou":
        return f"{value:9.6f}"
    if kind == "int":
        return f"{int(round(value)):{width}d}"
    return f"{format_e(value + 0.0, digits):>{width}s}"


def dp3d_cell(name: str, value: float | str) -> str:
    """A cell of tstress, zave or cstatus (15 characters after the density); a word (rupt's
    'na') right-aligned in it."""
    if isinstance(value, str):
        return f"{value:>15s}"
    kind = "rou" if name == "C1rou" else "int" if name in INTEGERS else "e"
    return fortran_cell(value, kind)


def dp3d_header(names: tuple[str, ...]) -> str:
    """The names, each ending above the end of its cell, or one space after the name
    before where it is too long for that (C8elast_energy(mJ))."""
    line = f"{names[0]:>9s}"
    for k, name in enumerate(names[1:], start=1):
        end = 9 + 15 * k
        line += " " * max(1, end - len(line) - len(name)) + name
    return line


def dp3d_row(names: tuple[str, ...], values: dict[str, float]) -> str:
    return "".join(dp3d_cell(n, values.get(n, 0.0)) for n in names)


def named_lead(names: tuple[str, ...], values: Callable[[dict[str, float]], dict[str, float]]
               ) -> tuple[str, Callable[[dict[str, float]], str]]:
    """ColumnFile's dp3d_lead for tstress, zave, cstatus: the header, and each row from the
    record by values(record)."""
    return dp3d_header(names), lambda rec: dp3d_row(names, values(rec))


def object_columns(objects: list[dict]) -> tuple[str, ...]:
    """dp3D 3.6's object file: rou epsx epsy epsz, then eleven columns per object, numbered
    from 1 in the coordinate file's order; a plane's stresses along x, y, z, a cylinder's
    (and a sphere's, by the same reading) radial ones, in dp3D's own spelling."""
    names = ["rou", "epsx", "epsy", "epsz"]
    for i, o in enumerate(objects, start=1):
        if o.get("kind", "plane") == "plane":
            s = ("sigx(MPa)", "sigy(MPa)", "sigz(MPa)")
        else:
            s = ("sigrrMPa)", "sigrrMPa)", "sigtrMPa)")
        names += [f"{i}bonds", f"{i}{s[0]}", f"{i}forcex(N)", f"{i}{s[1]}", f"{i}forcey(N)",
                  f"{i}{s[2]}", f"{i}forcez(N)", f"{i}lastx(mm)f", f"{i}lasty(mm)f",
                  f"{i}lastz(mm)f", f"{i}kn1_obj"]
    return tuple(names)


def object_values(rec: dict[str, float], objects: list[dict]) -> list[float]:
    """The values of object_columns, in order (names repeat: a list, not a dict). A
    plane's sigx = F_x / A with A the area our sig_N = -N/A divides by (dp3D: the force of
    the particles on the object over it, signed along x: the top piston positive, the
    bottom one negative); a cylinder's sigrr = N/A, compression positive; sigtr, the
    bonds and the last* columns are not filled (zeros)."""
    out = [rec["density"], rec["epsx"], rec["epsy"], rec["epsz"]]
    for o in objects:
        n = o["number"]
        f = [rec[f"f{a}_{n}"] for a in "xyz"]
        sig = rec[f"sig_{n}"]
        # the normal force: along a plane's axis (its normal), all of it otherwise
        axis = o.get("axis", -1) if o.get("kind", "plane") == "plane" else -1
        normal = abs(f[axis]) if axis >= 0 else math.sqrt(sum(c * c for c in f))
        per_area = abs(sig) / normal if normal > 0.0 else 0.0          # 1/A
        if o.get("kind", "plane") == "plane":
            stresses = [c * per_area * MPA for c in f]
        else:
            stresses = [-sig * MPA, -sig * MPA, 0.0]
        out += [0, stresses[0], f[0], stresses[1], f[1], stresses[2], f[2], 0.0, 0.0, 0.0,
                rec[f"contacts_{n}"]]
    return out


def object_header(names: tuple[str, ...]) -> str:
    return " ".join(names)


def object_row(names: tuple[str, ...], values: list[float]) -> str:
    cells = []
    for name, v in zip(names, values, strict=True):
        kind = "rou" if name == "rou" else "int" if name.endswith(("bonds", "kn1_obj")) \
            else "e"
        cells.append(fortran_cell(v, kind, 10 if kind == "int" else 15))
    return "".join(cells)


# dp3D 3.6's _tag files (read off its runs): one row per output of a tagged contact. The
# 'µ' of C14 is written as dp3D writes it, one Latin-1 byte
TAG = ("C1rou", "C2epsx", "C3epsy", "C4epsz", "C5istep", "C6cstatus", "C7clust",
       "C8forceN(N)", "C9sigN(MPa)", "C10sigT", "C11sigN_b(MPa)", "C12sigT_b(MPa)",
       "C13|rmom|(N.m)", "C14rn(\u00b5ms-1)", "C15a/2Rstar", "C16h/2Rstar", "C17h1/2Rstar",
       "C18indent/2Rstar", "C19free", "C20ncoi", "C21ncoj", "C22uT/2Rstar", "C23N_rep(N)",
       "C24slide", "C25tworpeq/Rmean", "C26a2/Rmean2", "C27hinit/2Rstar", "C28time(s)")
TAG_WORDS = {0: "hertzian", 1: "plastic", 2: "plast_unl"}     # dp3D's status names
TAG_INTEGERS = {"C5istep", "C7clust", "C20ncoi", "C21ncoj", "C24slide"}
TAG_UNFILLED = {
    "C7clust": "no bonds yet", "C11sigN_b(MPa)": "no bonds yet",
    "C12sigT_b(MPa)": "no bonds yet", "C13|rmom|(N.m)": "rolling moments are not computed",
    "C14rn(\u00b5ms-1)": "its definition is not in the guide", "C19free": "not in the guide",
    "C24slide": "sliding is not flagged per contact yet",
    "C27hinit/2Rstar": "no bonds yet (the indentation at bonding)",
}


@dataclass(frozen=True)
class TaggedContact:
    """What a _tag row needs of one contact (SI units; N repulsive positive)."""
    status: int
    indentation: float
    delta_max: float
    contact_radius: float
    normal_force: float
    tangential_force: float
    tangential_displacement: float      # |delta_t| where the law keeps it, else 0
    rstar: float                        # R* (against an object: fix dp3d/object's)
    coordination_i: int
    coordination_j: int
    viscoplastic: bool = False          # the viscoplasticity mode's contact (dp3D: viscoplast)


def tag_row(rec: dict[str, float], c: TaggedContact) -> str:
    """One row of a _tag file, in dp3D's columns: forces compression negative (N), the
    contact stresses over pi a^2 (MPa), lengths over 2R* (C25 2R*/Rmean, C26 (a/Rmean)^2,
    as dp3D's own rows are related; Rmean the record's mean radius)."""
    mean_radius = rec["mean_radius"]
    two_rstar = 2.0 * c.rstar
    area = math.pi * c.contact_radius ** 2
    force = -c.normal_force
    values = {
        "C1rou": rec["density"], "C2epsx": rec["epsx"], "C3epsy": rec["epsy"],
        "C4epsz": rec["epsz"], "C5istep": rec["timestep"], "C8forceN(N)": force,
        "C9sigN(MPa)": force / area * MPA if area > 0.0 else 0.0,
        "C10sigT": c.tangential_force / area * MPA if area > 0.0 else 0.0,
        "C15a/2Rstar": c.contact_radius / two_rstar, "C16h/2Rstar": c.indentation / two_rstar,
        # the largest indentation so far: at least today's (elastic laws keep no maximum)
        "C17h1/2Rstar": max(c.delta_max, c.indentation) / two_rstar,
        "C18indent/2Rstar": c.indentation / two_rstar,
        "C20ncoi": c.coordination_i, "C21ncoj": c.coordination_j,
        "C22uT/2Rstar": c.tangential_displacement / two_rstar, "C23N_rep(N)": force,
        "C25tworpeq/Rmean": two_rstar / mean_radius,
        "C26a2/Rmean2": (c.contact_radius / mean_radius) ** 2, "C28time(s)": rec["time"],
    }
    cells = []
    for name in TAG:
        if name == "C6cstatus":
            word = "viscoplast" if c.viscoplastic else TAG_WORDS.get(c.status, "hertzian")
            cells.append(f"  {word:<10s}")
        else:
            kind = "rou" if name == "C1rou" else "int" if name in TAG_INTEGERS else "e"
            cells.append(fortran_cell(values.get(name, 0.0), kind, 8 if kind == "int" else 15))
    return "".join(cells)


# dp3D 3.6's _spy files (read off its run of a spied particle). Its header writes
# 'theta (rad)' with a space, one name more than there are values: written here as one
# name, so that the header's names and the values line up
SPY = ("rou", "epsx", "epsy", "epsz", "istep", "x(micron)", "y(micron)", "z(micron)",
       "ux(micron.s-1)", "uy", "uz", "u", "uinterx", "uintery", "uinterz", "uinter", "accx",
       "accy", "accz", "acc(micron.s-2)", "fx(N)", "fy(N)", "fz(N)", "f(N)", "f/Nmax", "Nmax",
       "nco", "rp(micron)", "theta(rad)", "Temp(deg.C)", "Voro_dens", "sigxx(MPa)",
       "sigyy(MPa)", "sigzz(MPa)", "time(s)", "epsxx_loc", "epsyy_loc", "epszz_loc")
SPY_UNFILLED = {
    "uinterx": "its definition is not in the guide", "uintery": "as uinterx",
    "uinterz": "as uinterx", "uinter": "as uinterx", "theta(rad)": "rotations are not kept",
    "Temp(deg.C)": "no thermal mode yet", "Voro_dens": "written by large_dens runs only, "
    "not yet in _spy (dp3D 3.6 writes an unset number there otherwise)",
    "epsxx_loc": "not in the guide",
    "epsyy_loc": "as epsxx_loc", "epszz_loc": "as epsxx_loc"}


@dataclass(frozen=True)
class SpiedParticle:
    """What a _spy row needs of one particle (SI units)."""
    position: tuple[float, float, float]
    velocity: tuple[float, float, float]
    force: tuple[float, float, float]
    mass: float
    radius: float
    largest_normal_force: float
    coordination: int
    # its stress xx yy zz (Pa, tension positive), that of its _coord row (docs/outputs.md)
    stress: tuple[float, float, float] = (0.0, 0.0, 0.0)


def spy_row(rec: dict[str, float], p: SpiedParticle) -> str:
    """One row of a _spy file in dp3D's columns: microns, microns/s, N."""
    um = 1.0e6
    u = [v * um for v in p.velocity]
    acc = [f / p.mass * um for f in p.force]
    f_abs = math.sqrt(sum(f * f for f in p.force))
    values = [rec["density"], rec["epsx"], rec["epsy"], rec["epsz"], rec["timestep"],
              *(x * um for x in p.position), *u, math.sqrt(sum(v * v for v in u)),
              0.0, 0.0, 0.0, 0.0, *acc, math.sqrt(sum(a * a for a in acc)), *p.force, f_abs,
              f_abs / p.largest_normal_force if p.largest_normal_force > 0.0 else 0.0,
              p.largest_normal_force, p.coordination, p.radius * um, 0.0, 0.0, 0.0,
              *(sig * 1.0e-6 for sig in p.stress), rec["time"], 0.0, 0.0, 0.0]
    cells = []
    for name, v in zip(SPY, values, strict=True):
        if name in ("x(micron)", "y(micron)", "z(micron)"):       # positions: 12 digits
            cells.append(fortran_cell(v, "e", 20, 12))
        else:
            kind = "rou" if name == "rou" else "int" if name in ("istep", "nco") else "e"
            cells.append(fortran_cell(v, kind, 8 if kind == "int" else 12))
    return "".join(cells)
