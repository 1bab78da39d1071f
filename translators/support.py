"""What this version translates, keyword by keyword, and the errors for the rest.

A keyword given with its default value asks for nothing and is accepted.
Any other keyword that no translation implements yet raises NotSupportedYet:
never silence.
"""

from __future__ import annotations

import re

from .errors import NotSupportedYet
from .input_dp3d import Case
from .keywords import BY_KEY, Keyword, KeywordClass

# (class key, keyword name) -> how it is translated. Absent: not supported yet.
SUPPORTED: dict[tuple[str, str], str] = {
    ("coordinate file", "file"): "read (guide 4)",
    ("mode key word", "jamming"): "elastic contacts only (guide 2.2)",
    ("mode key word", "elasto_plasticity"): "Storakers plasticity, MJ unloading (guide 2.3)",
    ("elasto_plasticity and jamming key words", "no_elasticity"): "plastic from first contact",
    ("general key words", "none"): "yes",
    ("general key words", "no_rotation"): "fix nve instead of nve/sphere",
    ("general key words", "large_dens"):
        "pair dp3d large_dens + fix dp3d/local_density (Voronoi), as dp3D 3.6 computes it; "
        "Harthong et al.'s coefficients for n = Mstrain, or CASE/harthong_coefficients; d1 = "
        "1 only, and a non-zero sig_N, as dp3D requires (docs/contact_laws.md)",
    ("bond strength in tension", "sig_N"): "large_dens only: eq. (21) (bonds: not yet)",
    ("general key words", "stress_ref"):
        "objects marked '. stress_ref' give their axes' stresses and take their stress "
        "control (fix dp3d/object control); a FILE_ref volume gives the stress and drives the box",
    ("general key words", "constant_velocity"): "fix dp3d/box velocity constant",
    ("general key words", "use_init_velocities"):
        "the ux uy uz columns of the coordinate file (mm/s) as initial velocities",
    ("elasto_plasticity and jamming key words", "none"): "Hertz normal law, eq. (1)",
    ("friction model", "Hertz_Mindlin"): "pair dp3d mindlin (guide eq. 4)",
    ("friction model", "Coulomb"): "pair dp3d coulomb (guide eq. 4)",
    ("friction model", "shear"): "pair dp3d shear (guide eq. 4)",
    ("adhesion model", "JKR"): "pair dp3d jkr: dp3D's JKR, eq. (2) (docs/references.md section 2)",
    ("adhesion model", "DMT"): "pair dp3d dmt, eq. (2)",
    ("simulation termination", "density"): "fix dp3d/halt",
    ("simulation termination", "epsilon"): "fix dp3d/halt",
    ("simulation termination", "pressure"): "fix dp3d/halt",
    ("simulation termination", "time"): "fix dp3d/halt",
    ("simulation termination", "timestep"): "fix dp3d/halt",
    ("simulation termination", "sigxx"): "fix dp3d/halt",
    ("simulation termination", "sigyy"): "fix dp3d/halt",
    ("simulation termination", "sigzz"): "fix dp3d/halt",
    ("periodic conditions", "periodicity"): "boundary p (periodic) or s (free surface)",
    ("loading conditions", "none"): "yes",
    ("loading conditions", "epsxdot"): "fix dp3d/box",
    ("loading conditions", "epsydot"): "fix dp3d/box",
    ("loading conditions", "epszdot"): "fix dp3d/box",
    ("loading conditions", "sigxx"): "fix dp3d/box stress control (proportional)",
    ("loading conditions", "sigyy"): "fix dp3d/box stress control (proportional)",
    ("loading conditions", "sigzz"): "fix dp3d/box stress control (proportional)",
    ("loading conditions", "pressure"): "fix dp3d/box pressure control (proportional)",
    ("simulation termination", "epsvdot"): "fix dp3d/halt on fix dp3d/box's volumetric rate",
    ("simulation termination", "aoR"): "fix dp3d/halt on compute dp3d/state",
    ("simulation termination", "fracture"): "fix dp3d/halt on fix dp3d/box's max stress",
    ("numerical parameters", "P_fact"): "gain of the proportional controller",
    ("numerical parameters", "I_fact"): "PID integral gain (with PID_controller)",
    ("numerical parameters", "D_fact"): "PID derivative gain (with PID_controller)",
    ("general key words", "PID_controller"): "fix dp3d/box pid (docs/contact_laws.md)",
    ("elasto_plasticity and jamming key words", "linear_elasticity"):
        "pair dp3d linear: k_n = 0.2 E* R* (docs/contact_laws.md)",
    ("loading conditions", "equal_stress"): "0 only",
    ("imposed disp. rotation force on part i", "none"): "yes",
    ("temperatures and duration for stage", "none"): "yes",
    ("elastic parameters", "E"): "E* of pair dp3d",
    ("elastic parameters", "poisson"): "E* of pair dp3d",
    ("elastic parameters", "delta_c"): "pair dp3d coated (Fig. 30; docs/contact_laws.md)",
    ("elastic parameters", "fact_mult"): "pair dp3d coated (Fig. 30; docs/contact_laws.md)",
    ("general key words", "rot_elast_only"):
        "pair dp3d rot_elast_only: plastic contacts neither see nor drive rotations",
    ("plastic parameters", "sigy"): "sigma_1 of eq. (5) (ignored in jamming mode, 2.2)",
    ("plastic parameters", "Mstrain"): "M of eq. (5) (ignored in jamming mode, 2.2)",
    ("friction parameters", "frict"): "friction coefficient mu of eq. (4)",
    ("work of adhesion parameters", "adhes"): "work of adhesion w of eq. (2)",
    ("density", "ro"): "particle density, g/mm3 -> kg/m3",
    ("affine motion conditions", "affine"): "fix dp3d/box affine axes",
    ("control of strain-rates for quasi-static conditions", "none"): "yes",
    ("control of strain-rates for quasi-static conditions", "kin_energy"):
        "fix dp3d/box kin_energy: every rate times a factor (target/eq. 24)^(1/2) each 10 "
        "Rayleigh times (docs/numerics.md)",
    ("control of strain-rates for quasi-static conditions", "epsilon"):
        "fix dp3d/box strain_limit: every rate divided by ctrl_fact past that strain",
    ("control of strain-rates for quasi-static conditions", "ctrl_fact"):
        "bound of the kin_energy multiplier; the divisor of epsilon=",
    ("numerical parameters", "safe_dt"): "time step, docs/numerics.md",
    ("numerical parameters", "upscale"): "upscale(1): mass upscaling, docs/numerics.md",
    ("numerical parameters", "damping"): "fix damping/cundall",
    ("numerical parameters", "fixed_dt"): "timestep",
    ("numerical parameters", "random_seed"): "no random distribution in the supported models",
    ("numerical parameters", "potential_contact"): "neighbor skin",
}
for _name in ("density", "epsilon", "pressure", "time", "timestep", "sigxx", "sigyy", "sigzz",
              "aoR", "none", "end"):
    SUPPORTED[("writing coordinate files", _name)] = "dp3d-lmp driver schedule"
    SUPPORTED[("writing output files", _name)] = "dp3d-lmp driver schedule"
    SUPPORTED[("writing contact history files", _name)] = "_NNNN_histc (docs/outputs.md)"

# Guide sections to cite for what comes later.
LATER: dict[str, str] = {
    "mode key word": "guide 2.3, 2.16, 2.19",
    "general key words": "guide 6",
    "elasto_plasticity and jamming key words": "guide 2.2, 2.8",
    "bond key words": "guide 2.8-2.13",
    "viscoplastic model": "guide 2.19",
    "sintering model": "guide 2.16",
    "simulation termination": "guide 6",
    "writing coordinate files": "guide 6",
    "writing output files": "guide 6",
    "writing contact history files": "guide 5.10",
    "periodic conditions": "guide 2.6, 6",
    "loading conditions": "guide 2.2, 6",
    "imposed disp. rotation force on part i": "guide 2.12, 2.13",
    "temperatures and duration for stage": "guide 2.16, 2.17",
    "properties of marked particles": "guide 2.14",
    "affine motion conditions": "guide 6",
    "control of strain-rates for quasi-static conditions": "guide 6",
    "numerical parameters": "guide 6",
}


def support_note(cls: KeywordClass, kw: Keyword) -> str:
    got = SUPPORTED.get((cls.key, kw.name))
    if got:
        return got
    why = REASONS.get((cls.key, kw.name))
    return (f"not supported yet ({LATER.get(cls.key, 'guide ' + cls.section)})"
            + (f": {why}" if why else ""))


# Why some keywords wait, when the reason is more than "later".
_RATE_CONTROL = "control of strain-rates for quasi-static conditions"
REASONS: dict[tuple[str, str], str] = {
    (_RATE_CONTROL, "aoamean"): "it acts on bond fractures, and bonds are not supported yet",
    (_RATE_CONTROL, "break"): "it acts on bond stresses, and bonds are not supported yet",
    (_RATE_CONTROL, "ferror"): "the guide does not define the force error it controls",
    (_RATE_CONTROL, "vmax"): "the guide does not say how the velocity is made dimensionless",
}
_UNDEFINED = "not defined by the guide (it appears only on dp3D 3.6's comment lines)"
for _key in (("general key words", "rot_aoR"), ("general key words", "no_Voronoi"),
             ("plastic parameters", "beta2"), ("numerical parameters", "max_dt"),
             ("affine motion conditions", "rigid_motion"), ("bond key words", "part_hydrostatic"),
             ("sintering model", "contact_Parhami"), ("sintering model", "P_small_eat_large"),
             ("sintering model", "gg_Surf_Migr")):
    REASONS[_key] = _UNDEFINED
REASONS[("general key words", "oriented")] = "crystal orientations are not modelled yet"
REASONS[("general key words", "Level_Set")] = "dp3d-lmp models spheres only"
REASONS[("general key words", "ellipsoids")] = "dp3d-lmp models spheres only"
REASONS[("simulation termination", "Temp")] = "temperatures are not modelled yet"
REASONS[("simulation termination", "ferror")] = "the guide does not define the force error"


def _unsupported(case: Case, cls_key: str, token: str, line: int, why: str = "") -> None:
    cls = BY_KEY[cls_key]
    sec = LATER.get(cls_key, "guide " + cls.section)
    why = why or REASONS.get((cls_key, re.split(r"[<>=(]", token)[0]), "")
    extra = f": {why}" if why else ""
    raise NotSupportedYet(f"not supported yet: {token} in '# {cls_key}:' ({sec}){extra}",
                          case.path, line)


def check_supported(case: Case) -> None:
    """Raise NotSupportedYet for the first keyword this version cannot translate."""
    for b in case.blocks:
        cls = BY_KEY[b.key]
        for e in b.flags:
            if (b.key, e.keyword) not in SUPPORTED:
                _unsupported(case, b.key, e.keyword, e.line)
        for name, e in b.values.items():
            kw = cls.find(name)
            if (b.key, name) in SUPPORTED or (kw is not None and kw.default == e.value):
                continue
            _unsupported(case, b.key, f"{name}={e.value}", e.line)
        for c in b.conditions:
            if (b.key, c.name) not in SUPPORTED:
                _unsupported(case, b.key, f"{c.name}{c.op}{c.value}", c.line)
        for name, per in b.materials.items():
            kw = cls.find(name)
            for i, e in per.items():
                if (b.key, name) in SUPPORTED or (kw is not None and kw.default == e.value):
                    continue
                _unsupported(case, b.key, f"{name}({i})={e.value}", e.line)
        for name, per in b.pairs.items():
            kw = cls.find(name)
            for (i, j), e in per.items():
                if (b.key, name) in SUPPORTED or (kw is not None and kw.default == e.value):
                    continue
                _unsupported(case, b.key, f"{name}({i},{j})={e.value}", e.line)
        for name, pid, val, line in b.particles:
            _unsupported(case, b.key, f"{name}={pid},{val}", line)
    ups = case.material_values("numerical parameters", "upscale")
    for i, v in ups.items():
        if i != 1 and v != 1.0:
            b = case.block("numerical parameters")
            _unsupported(case, "numerical parameters", f"upscale({i})={v}", b.line if b else 0,
                         "the guide defines upscale(1) only")
