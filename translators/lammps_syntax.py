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

from .scene import BoxLoading, Controller, RateControl

AXES = "xyz"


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


def largest_of(name: str, terms: list[str]) -> str:
    """An equal-style variable NAME, the largest of the terms (LAMMPS's max() is a special
    function of computes, not of two numbers: nested ternaries)."""
    expr = terms[0]
    for t in terms[1:]:
        expr = f"ternary({expr}>{t},{expr},{t})"
    return equal(name, expr)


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


def pid_words(c: Controller) -> tuple[str, ...]:
    """'pid KI KD TAU' of a PID controller, else nothing."""
    return ("pid", *map(rounded, c.pid)) if c.pid else ()


def object_control_words(target: float, c: Controller) -> tuple[str, ...]:
    """fix dp3d/object's 'control TARGET SCALE GAIN [pid ...]' (stress_ref, guide 4.5)."""
    return ("control", rounded(target), rounded(abs(target)), rounded(c.gain), *pid_words(c))


def rate_control_words(r: RateControl) -> tuple[str, ...]:
    """fix dp3d/box's 'strain_limit STRAIN CTRL', or 'kin_energy TARGET CTRL EVERY EXPONENT
    VARIABLE' (guide 2.9), 'proportional ...' the same on another measure (ferror=)."""
    if r.criterion == "epsilon":
        return ("strain_limit", rounded(r.value), rounded(r.ctrl_fact))
    word = "kin_energy" if r.criterion == "kin_energy" else "proportional"
    return (word, rounded(r.value), rounded(r.ctrl_fact), str(r.every), str(r.exponent),
            r.variable)


def box_fix(loading: BoxLoading) -> str:
    """fix dp3d_box all dp3d/box: per axis 'A rate R' or 'A stress TARGET RATE SCALE', a
    pressure target, then the affine axes, the velocity rule and the controls."""
    args: list[str] = []
    for a in loading.axes:
        if a.stress is not None:
            args += [AXES[a.axis], "stress", *map(rounded, (a.stress, a.rate, abs(a.stress)))]
        else:
            args += [AXES[a.axis], "rate", rounded(a.rate)]
    if loading.pressure is not None:
        args += ["pressure", *map(rounded, loading.pressure)]
    args += ["affine", " ".join("1" if f else "0" for f in loading.affine),
             "velocity", loading.velocity]
    c = loading.controller
    if c is not None:
        args += ["gain", rounded(c.gain)]
    if loading.fracture_axis is not None:
        args += ["fracture_axis", AXES[loading.fracture_axis]]
    if c is not None or loading.fracture_axis is not None:
        args += (["stress_variables", "dp3d_sig_xx", "dp3d_sig_yy", "dp3d_sig_zz"]
                 if loading.reference_stress else ["stress_compute", "dp3d_stress"])
    if c is not None:
        args += pid_words(c)
    if loading.rate_control is not None:
        args += rate_control_words(loading.rate_control)
    if loading.viscous is not None and c is not None:
        args += ["viscous", *map(rounded, loading.viscous)]
    if loading.sinter is not None:
        args += ["sinter", loading.sinter]
    return fix("dp3d_box", "dp3d/box", args)
