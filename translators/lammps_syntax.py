"""How LAMMPS spells the commands the translation writes: the one module that knows its
command syntax. The other modules of the translator say what the scene needs (a fix of a
style with its arguments, a variable and its formula, a per-atom reduction); these functions
write it as a line of ``case.lmp``.

Numbers are written in two ways. Lengths, positions, moduli and every value a run must read
back as the same double: ``exact`` (17 significant digits). Rates, gains and the settings of
controllers, which the inputs give to a few digits: ``rounded`` (11 digits).
The formulas inside variables (``v_a*c_b[2]``) stay the callers' own: they are built from
the plugin's column references (``plugin_columns.ref``) and LAMMPS's math functions.
"""

from __future__ import annotations

from collections.abc import Iterable


def exact(x: float) -> str:
    """x to 17 significant digits: LAMMPS reads back the same double."""
    return f"{x:.16e}"


def rounded(x: float) -> str:
    """x to 11 significant digits, for rates and controller settings."""
    return f"{x:.10e}"


def _words(args: Iterable[str]) -> str:
    return "".join(f" {a}" for a in args)


def fix(fix_id: str, style: str, args: Iterable[str] = (), group: str = "all") -> str:
    return f"fix {fix_id} {group} {style}{_words(args)}"


def compute(compute_id: str, style: str, args: Iterable[str] = (), group: str = "all") -> str:
    return f"compute {compute_id} {group} {style}{_words(args)}"


def reduce(compute_id: str, mode: str, inputs: Iterable[str], region: str | None = None
           ) -> str:
    """compute reduce (or reduce/region) of per-atom inputs: mode sum, max or min."""
    style = "reduce" if region is None else f"reduce/region {region}"
    return compute(compute_id, style, (mode, *inputs))


def equal(name: str, formula: str) -> str:
    """A global variable, evaluated when read."""
    return f"variable {name} equal {formula}"


def per_atom(name: str, formula: str) -> str:
    """A per-atom variable."""
    return f"variable {name} atom {formula}"


def region(region_id: str, shape: str, args: Iterable[str]) -> str:
    return f"region {region_id} {shape}{_words(args)}"


def pair_coeff(type_i: int, type_j: int, words: str) -> str:
    """pair_coeff of LAMMPS atom types (material + 1) with pair dp3d's law words."""
    return f"pair_coeff {type_i} {type_j} {words}"
