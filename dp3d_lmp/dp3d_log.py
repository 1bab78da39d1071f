"""The blocks of dp3D 3.6's `log` file (guide 5.1), in its layout: one block at each output
(the `writing output files` schedule) and a notice for each coordinate file, with dp3D's
labels, units (MPa, /sec, sec), Fortran formats and tab separators, read off dp3D 3.6's own
log files. What dp3d-lmp cannot fill yet is 0, as dp3D writes an unused count (LOG_UNFILLED,
listed in docs/outputs.md). dp3d-lmp's own lines (the translation, the LAMMPS input, what
was written and why the run ended) stay around them."""

from __future__ import annotations

import math

from dp3d_lmp.translators.fortran import format_e

from .dp3d_tables import contact_totals, dp3d_stress

RULE, DASHES = "_" * 70, "-" * 70
BANG = " " + "!" * 30
MPA = 1.0e-6
# dp3D's labels we write as 0, and why
LOG_UNFILLED = {
    "ref": "without stress_ref objects there are no reference stresses (with them the line "
           "holds their stresses, the line above Love's stress of the packing)",
    "dtflag": "dp3D's time-step criterion flag has no counterpart (dp3d-lmp's step: "
              "docs/numerics.md)",
    "closep nsearch potential": "dp3D's neighbour search; LAMMPS's is in lammps/log.lammps",
}


# dp3D 3.6's log 'inertia', measured (docs/outputs.md): F |rate| R sqrt(rho s / p), rate the
# largest of the block's strain rates, R the mean radius (dp3D's length unit), rho s the
# particles' scaled density (that of the first material), p the block's pressure. F from
# dp3D's closedie_compact, unl_rel and composite blocks, its masses read off its printed
# ups(1) with the units its log prints, to 0.2 %, whatever E, nu, mu, sigy, R, rho, the
# rate or upscale(1); with objects (cylinder, large_dens) dp3D's is 3 % below.
INERTIA_FACTOR = 1.569


def dp3d_inertia(rate: float, mean_radius: float, scaled_density: float,
                 pressure: float) -> float:
    """The log's inertia (0 without pressure): rate 1/s, mean_radius m, scaled_density (the
    masses' density) kg/m3, pressure Pa."""
    if pressure <= 0.0 or scaled_density <= 0.0:
        return 0.0
    return INERTIA_FACTOR * abs(rate) * mean_radius * math.sqrt(scaled_density / pressure)


def _e(value: float, width: int) -> str:
    """A Fortran E number of 3 digits, right-aligned in width (dp3D's E<width>.3)."""
    return f"{format_e(float(value) + 0.0, 3):>{width}s}"


def log_block(rec: dict[str, float], clock_s: float, object_contacts: int,
              packing: tuple[float, float] = (0.0, 0.0),
              ups_factors: tuple[float, float] = (1.0, 1.0)) -> str:
    """The block dp3D writes at an output (its last line is a blank one); clock_s: the wall
    time since the run started; object_contacts: the contacts with objects; packing: the
    mean radius (m) and the density (kg/m3) the masses of the particles' first material
    have before the factor ups (the inertia); ups_factors: dp3D's ups(1) and ups(2) over
    that factor (its units, translators/units.py)."""
    # Love's stress of the packing, and under stress_ref the reference stresses on the line
    # after it (docs/outputs.md); without stress_ref that line is dp3D's unused zeros
    shown = dp3d_stress(rec)
    love = shown == "love_sig"
    s = {a: rec[f"{shown}_{a}{a}"] * MPA for a in "xyz"}
    r = {a: rec[f"sig_{a}{a}"] * MPA if love else 0.0 for a in "xyz"}
    rate = {a: rec.get(f"eps{a}dot", 0.0) for a in "xyz"}
    eps = {a: rec[f"eps{a}"] for a in "xyz"}      # as dp3D prints them (printed_strain.py)
    step = int(rec["timestep"])
    n = int(rec.get("n_contacts", 0)) + object_contacts    # dp3D's 'contacts': all of them
    ups = rec.get("ups", 0.0)      # the factor on every material's density
    pressure = rec["love_pressure" if love else "pressure"]
    inertia = dp3d_inertia(max(abs(v) for v in rate.values()), packing[0], packing[1] * ups,
                           pressure)
    # the contacts by status, the objects' included: kelastl + kelastu the Hertzian ones,
    # kelastu those whose overlap decreases, ktens those in tension (measured, docs/outputs.md)
    c = {k: int(round(v)) for k, v in contact_totals(rec).items()}
    kelastu = c["elastic_unloading"]
    kelastl = c["contacts"] - c["plastic"] - c["plast_unl"] - kelastu
    lines = [
        RULE,
        f"istep{step:20d}",
        f"dens{rec['density']:11.6f}\t\tzaver{rec['z_mean']:11.5f}\t"
        f"amean/R{rec['aoR']:10.6f}",
        f"sigxx{_e(s['x'], 11)} MPa\tsigyy{_e(s['y'], 11)} MPa\tsigzz{_e(s['z'], 11)} MPa",
        f"sigxx{_e(r['x'], 11)} MPa refsigyy{_e(r['y'], 11)} MPa refsigzz{_e(r['z'], 11)} MPa ref",
        f"strnx{_e(rate['x'], 11)} /sec\tstrny{_e(rate['y'], 11)} /sec\t"
        f"strnz{_e(rate['z'], 11)} /sec",
        f"epsx{_e(eps['x'], 12)}\tepsy{_e(eps['y'], 12)}\tepsz{_e(eps['z'], 12)}",
        DASHES,
        f"dtflag{0:5d}\t\tdt{_e(rec['dt'], 15)} sec\tistep{step:12d}",
        f"ups(1){_e(ups * ups_factors[0], 11)}\tups(2){_e(ups * ups_factors[1], 11)}\t"
        f"pressure{_e(pressure * MPA, 11)} MPa",
        # ferror: tstress's C28ferror (the same figure in dp3D 3.6's log, measured)
        f"kin_n{_e(rec['ekin_norm'], 12)}\tferror{_e(rec['ferror'], 11)}\tinertia{_e(inertia, 12)}",
        f"closep{0.0:10.6f}\tnsearch{0:11d}\tclock t{_e(clock_s, 12)} sec",
        f"contacts{n:10d}\tpotential{0:10d}\tw objects{object_contacts:10d}",
        DASHES,
        f"kelastl{kelastl:11d}\tkelastu{kelastu:12d}\tktens{c['tensile']:11d}",
        f"kplastu{c['plast_unl']:11d}\tkplastlb{c['plastic']:11d}"
        f"\tksnap{int(rec.get('ksnap', 0)):11d}",
        RULE,
        " ",
    ]
    return "\n".join(lines)


def log_units_block(units: dict[str, float]) -> str:
    """dp3D's block of its units at the start of its log, its labels, widths and units
    (sec, mm, Pa, g/mm3, microN); units in SI (translators/units.py dp3d_units)."""
    return "\n".join([
        " The adimensionalizing factors used in dp3D:",
        f"time (sec):{format_e(units['time'], 4):>16s}",
        f"length (mm):{format_e(units['length'] * 1e3, 4):>14s}",
        f"stress (Pa):{format_e(units['stress'], 4):>14s}",
        f"density (g.mm-3):{format_e(units['density'] * 1e-6, 4):>13s}",
        f"force (microN):{format_e(units['force'] * 1e6, 4):>15s}",
        " "])


def log_coord_notice(density: float, name: str) -> str:
    """dp3D's notice that it wrote a coordinate file."""
    return "\n".join([BANG, f"relative density={density:10.6f}",
                      f" writing coord file  : {name:<30s}", BANG])
