"""Conversions from dp3D's units to LAMMPS ``units si`` (docs/units.md)."""

from __future__ import annotations

LENGTH_SCALES = {"m": 1.0, "mm": 1.0e-3}   # coordinate-file length unit -> metres
G_PER_MM3_TO_KG_PER_M3 = 1.0e6             # ro(i): 1 g/mm3 = 1e-3 kg / 1e-9 m3
KJ_PER_MOL_TO_J_PER_MOL = 1.0e3            # Qb, Qmob, Qs
CELSIUS_TO_KELVIN = 273.15                 # T_init, T_final, fixed_Temp, surface_Temp
RADIUS_WARN_RANGE_M = (1.0e-8, 0.1)


def density_si(ro_g_per_mm3: float) -> float:
    return ro_g_per_mm3 * G_PER_MM3_TO_KG_PER_M3


def celsius_to_kelvin(t: float) -> float:
    return t + CELSIUS_TO_KELVIN


def kj_per_mol_to_si(q: float) -> float:
    return q * KJ_PER_MOL_TO_J_PER_MOL
