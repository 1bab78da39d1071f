"""Conversions from dp3D's units to LAMMPS ``units si`` (docs/units.md)."""

from __future__ import annotations

from .coordfile import CoordFile
from .errors import Dp3dInputError

LENGTH_SCALES = {"m": 1.0, "mm": 1.0e-3}   # coordinate-file length unit -> metres
G_PER_MM3_TO_KG_PER_M3 = 1.0e6             # ro(i): 1 g/mm3 = 1e-3 kg / 1e-9 m3
KJ_PER_MOL_TO_J_PER_MOL = 1.0e3            # Qb, Qmob, Qs
CELSIUS_TO_KELVIN = 273.15                 # T_init, T_final, fixed_Temp, surface_Temp
RADIUS_WARN_RANGE_M = (1.0e-8, 0.1)
# dp3D 3.6's own units, its log's "adimensionalizing factors" (measured 2026-12-24): the
# length is the mean radius; the time 1e6 s with mass upscaling, whatever the rates,
# materials, upscaling factor or step, 1e-6 s with upscale(1)=0; the stress 10^-4.5 times
# the smallest E of the scene's materials; the density 0.7E+23 g/mm3
DP3D_TIME_UNIT = {True: 1.0e6, False: 1.0e-6}           # s, by whether masses are upscaled
DP3D_STRESS_UNIT_PER_E = 10.0 ** -4.5
DP3D_DENSITY_UNIT = 0.7e23 * G_PER_MM3_TO_KG_PER_M3    # kg/m3


def density_si(ro_g_per_mm3: float) -> float:
    return ro_g_per_mm3 * G_PER_MM3_TO_KG_PER_M3


def dp3d_units(mean_radius: float, e_min: float, upscaled: bool) -> dict[str, float]:
    """dp3D's units in SI, as its log's "adimensionalizing factors" give them: time (s),
    length (m, the mean radius), stress (Pa), density (kg/m3) and force (N)."""
    stress = DP3D_STRESS_UNIT_PER_E * e_min
    return {"time": DP3D_TIME_UNIT[upscaled], "length": mean_radius, "stress": stress,
            "density": DP3D_DENSITY_UNIT, "force": stress * mean_radius ** 2}


def sintering_units(mean_radius: float, gamma: float, delta_b: float) -> dict[str, float]:
    """dp3D's units in the sintering mode, as its log gives them (measured: the release's
    sinter_velocity and sinter_ramp_temperature, and chains): the mean radius R, the stress
    gamma_s / R, the force gamma_s R, the time R^4 / (Delta_b gamma_s) with Delta_b at the
    stages' highest temperature (eqs. 46-47), the density as in the other modes."""
    return {"time": mean_radius ** 4 / (delta_b * gamma), "length": mean_radius,
            "stress": gamma / mean_radius, "density": DP3D_DENSITY_UNIT,
            "force": gamma * mean_radius}


def dp3d_ups_per_density_factor(units: dict[str, float]) -> float:
    """dp3D's ups(m) over the factor on material m's real density, in its units (dp3d_units:
    its log prints the scaled density in them, ups(m) ro(m) = rho_s rho0 L0^2 / (S0 T0^2))."""
    return units["density"] * units["length"] ** 2 / (units["stress"] * units["time"] ** 2)


def celsius_to_kelvin(t: float) -> float:
    return t + CELSIUS_TO_KELVIN


def kj_per_mol_to_si(q: float) -> float:
    return q * KJ_PER_MOL_TO_J_PER_MOL


def resolve_length_unit(coord: CoordFile, requested: str | None) -> tuple[str, str]:
    """The coordinate file's length unit and how it was chosen (for the log).

    dp3D 3.6's column header names it (xcenter_mm ...); --length-unit may not contradict it.
    A file without one is in mm, as guide section 4 says and dp3D reads it; --length-unit m
    reads an older dp3d-lmp file written in metres.
    """
    written = coord.length_unit
    where = coord.path or "the coordinate file"
    if requested is not None:
        if written is not None and written != requested:
            raise Dp3dInputError(f"--length-unit {requested} contradicts the column header, "
                                 f"which gives the positions in {written}", where, 3)
        return requested, f"{requested} (--length-unit)"
    if written is not None:
        return written, f"{written} (the column header of {where})"
    return "mm", f"mm (no column header in {where}, as dp3D reads it; --length-unit m for " \
        "a file in metres)"
