"""The one table of input_dp3D keywords (guide section 6 and the section 2 examples).

It drives the parser (translators/input_dp3d.py), its error messages, what this version
translates (each keyword's ``support``, or ``not_yet`` and its class's ``later``: read by
translators/support.py), and docs/keywords.md (``python -m dp3d_lmp.translators.keywords``
regenerates it).

A *class* is what a ``# name:`` line of input_dp3D opens; the lines that
follow give its keywords. Keyword forms:

- ``flag``      a bare word: ``no_rotation``
- ``value``     ``kw=value``
- ``material``  ``kw(i)=value``, i a material index 0-9
- ``pair``      ``kw(i,j)=value``; ``(i,j)`` and ``(j,i)`` are the same entry
- ``particle``  ``kw=i,value``, i a particle number (repeatable)
- ``condition`` ``kw>=value`` or ``kw<=value``
- ``text``      the whole line is the value (a file name)
- ``materials`` bare material indices 0-9 (sintering materials)
- ``axes``      a periodicity/affinity token such as ``1x1y0z``
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass

FLAG, VALUE, MATERIAL, PAIR, PARTICLE, CONDITION, TEXT, MATERIALS, AXES = (
    "flag", "value", "material", "pair", "particle", "condition", "text", "materials", "axes",
)
REAL, INT, STR = "real", "int", "str"
AXES_TOKENS = tuple(f"{a}x{b}y{c}z" for a in "10" for b in "10" for c in "10")


@dataclass(frozen=True)
class Keyword:
    name: str
    form: str
    type: str = REAL
    default: object = None
    unit: str = ""
    meaning: str = ""
    aliases: tuple[str, ...] = ()
    ops: tuple[str, ...] = (">=", "<=")  # for CONDITION
    bare: object = None            # a VALUE keyword given without '=' takes this value
    valid: str = ""                # the values it takes: '> 0', '>= 0', '!= 0', '[0, 1)', ...
    support: str = ""              # what dp3d-lmp does with it; '' not supported yet
    not_yet: str = ""              # why not yet, where there is more to say than "later"


def in_range(valid: str, value: float) -> bool:
    """Whether value lies in a Keyword.valid range ('' takes any value)."""
    v = valid.replace(" ", "")
    if not v:
        return True
    for op, test in ((">=", lambda a, b: a >= b), ("<=", lambda a, b: a <= b),
                     ("!=", lambda a, b: a != b), (">", lambda a, b: a > b),
                     ("<", lambda a, b: a < b)):
        if v.startswith(op):
            return test(value, float(v[len(op):]))
    lo, hi = v[1:-1].split(",")
    above = value >= float(lo) if v[0] == "[" else value > float(lo)
    below = value <= float(hi) if v[-1] == "]" else value < float(hi)
    return above and below


def range_text(valid: str) -> str:
    """A Keyword.valid range as error messages and docs/keywords.md say it: '> 0', 'in [0, 1)'."""
    v = valid.replace(" ", "")
    if v == "!=0":
        return "other than 0"
    if v[:1] in "[(":
        return f"in {v[0]}{v[1:-1].replace(',', ', ')}{v[-1]}"
    return re.sub(r"^(>=|<=|>|<)", r"\1 ", v)


@dataclass(frozen=True)
class KeywordClass:
    key: str                       # canonical header, lower case, units stripped
    group: str                     # guide class: simulation conditions, models, ...
    section: str                   # guide section that documents it
    multiple: bool
    keywords: tuple[Keyword, ...]
    required: bool = False
    headers: tuple[str, ...] = ()  # other spellings found in real files
    repeated_blocks: bool = False  # e.g. one block per temperature stage
    meaning: str = ""
    later: str = ""                # the guide sections a "not supported yet" cites
    default_flag: str = ""         # one-keyword flag classes: the flag when none is given

    def names(self) -> list[str]:
        out = []
        for k in self.keywords:
            out.append(k.name)
            out.extend(k.aliases)
        return out

    def find(self, name: str) -> Keyword | None:
        for k in self.keywords:
            if name == k.name or name in k.aliases:
                return k
        return None


def spec(*args, **kw) -> Keyword:
    """Shorthand for one Keyword of a table (this one and input_gas's)."""
    return Keyword(*args, **kw)


_k = spec

# why the bond models other than 'stiffness' wait
_BOND_MODELS_LATER = ("dp3D 3.6's f_N of eq. (25), measured on bonded pairs "
                      "(benchmarks/dp3d_large_bonds.py), depends on the two radii in a way not "
                      "identified yet, and f_T, the moments and psi_bar are not measured; the "
                      "stiffness bond model runs (guide 2.12)")


_SCHEDULE = (
    _k("density", VALUE, unit="-", meaning="each increment of relative density", valid="> 0"),
    _k("epsilon", VALUE, unit="-", meaning="each increment of strain", valid="> 0"),
    _k("pressure", VALUE, unit="Pa", meaning="each increment of pressure", valid="!= 0"),
    _k("aoR", VALUE, unit="-", meaning="each increment of mean contact size a/R", aliases=("aor",),
       valid="> 0"),
    _k("time", VALUE, unit="s", meaning="each increment of time", valid="> 0"),
    _k("timestep", VALUE, INT, unit="steps", meaning="each increment of time steps", valid="> 0"),
    _k("sigxx", VALUE, unit="Pa", meaning="each increment of sigma_xx", valid="!= 0"),
    _k("sigyy", VALUE, unit="Pa", meaning="each increment of sigma_yy", valid="!= 0"),
    _k("sigzz", VALUE, unit="Pa", meaning="each increment of sigma_zz", valid="!= 0"),
    _k("Temp", VALUE, unit="degC", meaning="each increment of temperature", valid="!= 0"),
    _k("none", FLAG, meaning="never"),
    _k("end", FLAG, meaning="only upon termination"),
)



def _scheduled(support: str) -> tuple[Keyword, ...]:
    """The schedule keywords, with what dp3d-lmp does with them (Temp: the sintering
    mode's temperature only)."""
    return tuple(dataclasses.replace(k, support=(
        "the stages' temperature (tstress C29): the sintering mode, stiffness bonds"
        if k.name == "Temp" else support))
        for k in _SCHEDULE)


_E = "0.D0"

CLASSES: tuple[KeywordClass, ...] = (
    # ---------------------------------------------------------------- simulation conditions
    KeywordClass("coordinate file", "simulation conditions", "6", False,
                 (_k("file", TEXT, STR, meaning="name of the input coordinate file",
                     support="read (guide 4)"),),
                 required=True),
    KeywordClass("mode key word", "simulation conditions", "6", False, (
        _k("jamming", FLAG, meaning="jamming mode: elastic interactions only",
           support="elastic contacts only (guide 2.2)"),
        _k("elasto_plasticity", FLAG, meaning="elasto-plastic mode",
           aliases=("elasto-plasticity",),
           support="Storakers plasticity, MJ unloading (guide 2.3)"),
        _k("viscoplasticity", FLAG, meaning="viscoplastic mode",
           support=("eqs. (58)-(60) as dp3D 3.6 computes them (docs/contact_laws.md), under "
                    "strain rates or stress controls, without objects; with large_dens as "
                    "dp3D's chains give it")),
        _k("sintering", FLAG, meaning="sintering mode, forbids rotations",
           support=("eqs. (43)-(44), (46)-(47), (49)-(50) as dp3D 3.6 computes them "
                    "(docs/contact_laws.md), a periodic box under stress targets, without "
                    "objects, grain growth or inclusions")),
    ), required=True, later="guide 2.3, 2.16, 2.19"),
    KeywordClass("general key words", "simulation conditions", "6", True, (
        _k("none", FLAG, meaning="no specific keyword", support="yes"),
        _k("stress_ref", FLAG, meaning="a reference sphere, rectangle or object gives stresses",
           support=("objects marked '. stress_ref' give their axes' stresses and take their "
                    "stress control (fix dp3d/object control); a FILE_ref volume gives the stress "
                    "and drives the box")),
        _k("large_dens", VALUE, unit="-", bare=1.0,
           meaning="large-density (visco)plastic models; value: density of incompressibility "
                   "(bare: 1, dp3D 3.6's usual form; dp3D refuses other values)", valid="(0, 1]",
           support=("pair dp3d large_dens + fix dp3d/local_density (Voronoi), as dp3D 3.6 "
                    "computes it; Harthong et al.'s coefficients for n = Mstrain, or "
                    "CASE/harthong_coefficients; d1 = 1 only, and a non-zero sig_N, as dp3D "
                    "requires (docs/contact_laws.md)")),
        _k("no_rotation", FLAG, meaning="forbids rotations",
           support="fix nve instead of nve/sphere"),
        _k("rot_elast_only", FLAG, meaning="forbids rotations for non-elastic contacts",
           support="pair dp3d rot_elast_only: plastic contacts neither see nor drive rotations"),
        _k("constant_velocity", FLAG, meaning="boundary velocity v = l0 * epsdot (not l * epsdot)",
           support="fix dp3d/box velocity constant"),
        _k("gravity", FLAG, meaning="gravity is accounted for",
           not_yet=("dp3D 3.6 accelerates a free sphere along -z as E L0^2 / (upscale(1) "
                    "R), L0 the mean radius, not as g, whatever ro (measured, "
                    "docs/numerics.md): its law is not pinned")),
        _k("thermal", FLAG, meaning="solid thermal conduction"),
        _k("PID_controller", FLAG, meaning="PID stress controller instead of proportional (2.2)",
           support="fix dp3d/box pid (docs/contact_laws.md)"),
        # listed on dp3D 3.6's comment lines, not in the guide
        _k("rot_aoR", VALUE, unit="-", meaning="rotations allowed below this contact size a/R",
           valid=">= 0",
           not_yet="not defined by the guide (it appears only on dp3D 3.6's comment lines)"),
        _k("use_init_velocities", FLAG,
           meaning="particles start with the velocities of the coordinate file",
           support="the ux uy uz columns of the coordinate file (mm/s) as initial velocities"),
        _k("oriented", FLAG, meaning="crystal-orientation dependent properties",
           not_yet="crystal orientations are not modelled yet"),
        _k("Level_Set", FLAG, meaning="level-set particle shapes",
           not_yet="dp3d-lmp models spheres only"),
        _k("ellipsoids", FLAG, meaning="ellipsoidal particles",
           not_yet="dp3d-lmp models spheres only"),
        _k("no_Voronoi", FLAG, meaning="no Voronoi tessellation of the packing",
           not_yet="not defined by the guide (it appears only on dp3D 3.6's comment lines)"),
    ), later="guide 6"),
    # ---------------------------------------------------------------- models
    KeywordClass("elasto_plasticity and jamming key words", "models", "6", False, (
        _k("none", FLAG, meaning="no specific keyword", support="Hertz normal law, eq. (1)"),
        _k("bonds", FLAG, meaning="bonds listed in the coordinate file are used",
           support="the coordinate file's bonds, with the stiffness bond model (pair dp3d "
           "stiffness, eqs. 35-37; docs/contact_laws.md)"),
        _k("no_elasticity", FLAG, meaning="no Hertzian interaction, only plasticity",
           support="plastic from first contact"),
        _k("linear_elasticity", FLAG, meaning="linear elastic repulsion for non-bonded contacts",
           support="pair dp3d linear: k_n = 0.2 E* R* (docs/contact_laws.md)"),
    ), headers=("elasto-plasticity and jamming key words",
                # dp3D 3.6's own spelling, in every example of its release
                "elasto_plasticiy and jamming key words"), later="guide 2.2, 2.8"),
    KeywordClass("bond key words", "models", "6", True, (
        _k("large_bonds_full", FLAG, meaning="standard bond model [7,24]",
           not_yet=_BOND_MODELS_LATER),
        _k("large_bonds", FLAG, meaning="older bond model [23,36]", not_yet=_BOND_MODELS_LATER),
        _k("small_bonds", FLAG, meaning="small bond model (listed in examples 2.10, 2.11)",
           not_yet=_BOND_MODELS_LATER),
        _k("geom", FLAG, meaning="contact size from the geometric intersection",
           support="with the stiffness model it changes nothing, as in dp3D 3.6 (measured: "
           "byte-identical tstress and fract_bonds on chains)"),
        _k("toughness", FLAG, meaning="toughness model for bond fracture [14]"),
        _k("impinge", FLAG, meaning="listed in the examples' option lines"),
        _k("only_bonds", FLAG, meaning="non-bonded particles transmit no force",
           support="pair_style dp3d only_bonds: a contact never bonded carries no force, "
           "with a particle or an object; a broken bond still pushes (dp3D 3.6, measured)"),
        _k("clump_cluster", FLAG, meaning="bonded particles are clumped together"),
        _k("beam", FLAG, meaning="resisting moments enter the bond stress [24]"),
        _k("stiffness", FLAG, meaning="bond stiffness from K_N, K_T",
           support="eqs. (35)-(37), K = 2 K1 K2 / (K1 + K2) (dp3D 3.6, measured)"),
        _k("Rankine", FLAG, meaning="Rankine criterion for bond failure [26]",
           support="eq. (42) on sig_N, over the section pi (2 R*)^2 (stiffness bonds)"),
        _k("iso_bonds", VALUE, unit="-", meaning="all bonds get the same a/R", valid="> 0"),
        _k("psi_bar", VALUE, unit="-", meaning="fixed Psi-bar of eq. (A5) of [7]"),
        _k("unload_stiff_ratio", VALUE, unit="-", meaning="unloading/loading bond stiffness",
           valid="> 0"),
        _k("plast_stiff_ratio", VALUE, unit="-", meaning="listed in the examples' option lines",
           valid="> 0"),
        _k("strength_deviation", VALUE, unit="Pa or J/m2",
           meaning="standard deviation of a Gaussian bond strength", valid=">= 0"),
        _k("part_hydrostatic", FLAG, meaning="particle-level bond failure (dp3D 3.6's "
           "'particle strength bond model'; not in the guide)",
           support="pair_style dp3d particle_strength: a particle's bonds all break once "
           "sum N_t (R - delta/2) / (3 V), V = 4/3 pi R^3 / rho, reaches sig_N(m,m) of its "
           "material (dp3D 3.6, measured on chains: docs/contact_laws.md)"),
    ), later="guide 2.8-2.13"),
    KeywordClass("viscoplastic model", "models", "6", False, (
        _k("standard", FLAG, meaning="sigma = sigma1 eps^M epsdot^N",
           support="pair dp3d viscoplastic, viscous_shear (eqs. 58-60)"),
        _k("oriented", FLAG, meaning="crystal-orientation dependent sigma1 (ice)"),
    ), later="guide 2.19"),
    KeywordClass("sintering model", "models", "6", False, (
        _k("Parhami_Mc_Meeking", FLAG, meaning="Parhami and McMeeking [8,9]",
           aliases=("Parhami_McMeeking",), support="pair dp3d sinter 1 (eq. 43)"),
        _k("Bouvard_Pan", FLAG, meaning="Bouvard and Pan [15,28,29]",
           support="pair dp3d sinter 2 (eq. 44)"),
        _k("viscous", FLAG, meaning="viscous sintering model",
           not_yet="eq. (45) and its eta_0 are not measured in dp3D"),
        _k("contact_Parhami", FLAG, meaning="listed on dp3D 3.6's comment lines",
           not_yet="not defined by the guide (it appears only on dp3D 3.6's comment lines)"),
        _k("P_small_eat_large", VALUE, unit="-", meaning="grain growth (dp3D 3.6 comment lines)",
           not_yet="not defined by the guide (it appears only on dp3D 3.6's comment lines)"),
        _k("gg_Surf_Migr", VALUE, unit="-", meaning="grain growth (dp3D 3.6 comment lines)",
           not_yet="not defined by the guide (it appears only on dp3D 3.6's comment lines)"),
    ), later="guide 2.16"),
    KeywordClass("friction model", "models", "6", False, (
        _k("Hertz_Mindlin", FLAG, meaning="simplified Hertz-Mindlin, eq. (4)",
           support="pair dp3d mindlin (guide eq. 4)"),
        _k("Coulomb", FLAG, meaning="always sliding, Coulomb",
           support="pair dp3d coulomb (guide eq. 4)"),
        _k("shear", FLAG, meaning="force opposes the relative shear velocity",
           support="pair dp3d shear (guide eq. 4)"),
    ), default_flag="Hertz_Mindlin"),
    KeywordClass("adhesion model", "models", "6", False, (
        _k("JKR", FLAG, meaning="JKR adhesion, eq. (2)",
           support="pair dp3d jkr: dp3D's JKR, eq. (2) (docs/references.md section 2)"),
        _k("DMT", FLAG, meaning="DMT adhesion, eq. (2)", support="pair dp3d dmt, eq. (2)"),
    ), default_flag="JKR"),
    # ---------------------------------------------------------------- outputs
    KeywordClass("simulation termination", "outputs", "6", True, (
        _k("density", CONDITION, unit="-", meaning="relative density", valid="> 0",
           support="fix dp3d/halt"),
        _k("epsilon", CONDITION, unit="-", meaning="|strain| on x, y or z", ops=(">=",),
           valid="> 0", support="fix dp3d/halt"),
        _k("pressure", CONDITION, unit="Pa", meaning="pressure", support="fix dp3d/halt"),
        _k("epsvdot", CONDITION, unit="1/s", meaning="volumetric strain rate (jamming)",
           ops=("<=",), valid=">= 0", support="fix dp3d/halt on fix dp3d/box's volumetric rate"),
        _k("aoR", CONDITION, unit="-", meaning="mean contact size a/R", ops=(">=",),
           aliases=("aor",), valid="> 0", support="fix dp3d/halt on compute dp3d/state"),
        _k("time", CONDITION, unit="s", meaning="time", ops=(">=",), valid="> 0",
           support="fix dp3d/halt"),
        _k("timestep", CONDITION, INT, unit="steps", meaning="time step count", ops=(">=",),
           valid="> 0", support="fix dp3d/halt"),
        _k("sigxx", CONDITION, unit="Pa", meaning="sigma_xx", support="fix dp3d/halt"),
        _k("sigyy", CONDITION, unit="Pa", meaning="sigma_yy", support="fix dp3d/halt"),
        _k("sigzz", CONDITION, unit="Pa", meaning="sigma_zz", support="fix dp3d/halt"),
        _k("ferror", CONDITION, unit="-", meaning="force error (tstress C28ferror)", ops=("<=",),
           valid="> 0", support="fix dp3d/halt on compute dp3d/force_error, every step (dp3D "
           "3.6's force error, measured: docs/outputs.md)"),
        _k("Temp", CONDITION, unit="degC", meaning="temperature",
           support="the stages' temperature, the sintering mode and stiffness bonds "
           "(fix dp3d/halt on its variable)"),
        _k("fracture", VALUE, unit="-",
           meaning="stop when stress <= value * max stress (with another criterion)",
              valid="(0, 1)", support="fix dp3d/halt on fix dp3d/box's max stress, that of "
                                       "the axis loaded the fastest (by the box or by planes)"),
    ), required=True, later="guide 6"),
    KeywordClass("writing coordinate files", "outputs", "6", False,
                 _scheduled("dp3d-lmp driver schedule"), later="guide 6"),
    KeywordClass("writing output files", "outputs", "6", False,
                 _scheduled("dp3d-lmp driver schedule"), later="guide 6"),
    KeywordClass("writing contact history files", "outputs", "6", False,
                 _scheduled("_NNNN_histc (docs/outputs.md)"), later="guide 5.10"),
    # ---------------------------------------------------------------- loadings
    KeywordClass("periodic conditions", "loadings", "6", False,
                 (_k("periodicity", AXES, STR, default="1x1y1z", meaning="periodic axes",
                     support="boundary p (periodic) or s (free surface)"),), later="guide 2.6, 6"),
    KeywordClass("loading conditions", "loadings", "6", True, (
        _k("none", FLAG, meaning="no loading", support="yes"),
        _k("epsxdot", VALUE, default=0.0, unit="1/s", meaning="strain rate on x",
           support="fix dp3d/box"),
        _k("epsydot", VALUE, default=0.0, unit="1/s", meaning="strain rate on y",
           support="fix dp3d/box"),
        _k("epszdot", VALUE, default=0.0, unit="1/s", meaning="strain rate on z",
           support="fix dp3d/box"),
        _k("sigxx", VALUE, unit="Pa", meaning="imposed sigma_xx",
           support="fix dp3d/box stress control (proportional)"),
        _k("sigyy", VALUE, unit="Pa", meaning="imposed sigma_yy",
           support="fix dp3d/box stress control (proportional)"),
        _k("sigzz", VALUE, unit="Pa", meaning="imposed sigma_zz",
           support="fix dp3d/box stress control (proportional)"),
        _k("equal_stress", VALUE, INT, default=0, meaning="special stress controls",
           support="0 only"),
        _k("pressure", VALUE, unit="Pa", meaning="imposed pressure (jamming)",
           support="fix dp3d/box pressure control (proportional)"),
    ), later="guide 2.2, 6"),
    KeywordClass("imposed disp. rotation force on part i", "loadings", "6", True, (
        _k("none", FLAG, meaning="no imposed displacement or force", support="yes"),
        *(_k(f"delta{a}", PARTICLE, unit="m/s", meaning=f"imposed displacement rate on {a}",
             support=f"fix dp3d/imposed: d{a} = value dt, its force along {a} zero (m/s, "
             "measured in dp3D 3.6)") for a in "xyz"),
        _k("deltar", PARTICLE, unit="rad/s", meaning="imposed rotation",
           support="fix dp3d/imposed: no rotation (the guide allows 0 only)"),
        *(_k(f"deltaF{a}", PARTICLE, unit="N/s", meaning=f"imposed force rate on {a}",
             support="fix dp3d/imposed: a force of value x time") for a in "xyz"),
    ), later="guide 2.12, 2.13"),
    KeywordClass("temperatures and duration for stage", "loadings", "6", True, (
        _k("none", FLAG, meaning="no imposed temperature", support="yes"),
        _k("T_init", VALUE, default=0.0, unit="degC", meaning="initial temperature of stage",
           support="the sintering mode, and stiffness bonds with T_expansion: the "
           "temperature variable (linear over the stage)"),
        _k("T_final", VALUE, default=0.0, unit="degC", meaning="final temperature of stage",
           support="the sintering mode, and stiffness bonds with T_expansion: the "
           "temperature variable (linear over the stage)"),
        _k("time", VALUE, default=0.0, unit="s", meaning="duration (0: unlimited)", valid=">= 0",
           support="the sintering mode and stiffness bonds: the stage's duration"),
    ), repeated_blocks=True, later="guide 2.16, 2.17"),
    KeywordClass("properties of marked particles", "loadings", "6", True, (
        _k("fixed_Temp", VALUE, unit="degC", meaning="marked particles have a fixed temperature"),
        _k("surface_Temp", VALUE, unit="degC", meaning="marked particles touch a surface at T"),
    ), later="guide 2.14"),
    # ---------------------------------------------------------------- materials
    KeywordClass("elastic parameters", "materials", "6", True, (
        _k("E", MATERIAL, default=0.0, unit="Pa", meaning="Young's modulus", valid=">= 0",
           support="E* of pair dp3d"),
        _k("poisson", MATERIAL, default=0.0, unit="-", meaning="Poisson's ratio",
           valid="(-1, 0.5)", support="E* of pair dp3d"),
        _k("delta_c", MATERIAL, default=0.0, unit="-", meaning="coating indentation / R (Fig. 30)",
           valid=">= 0", support="pair dp3d coated (Fig. 30; docs/contact_laws.md)"),
        _k("fact_mult", MATERIAL, default=1.0, unit="-", meaning="modulus factor (Fig. 30)",
           valid="> 0", support="pair dp3d coated (Fig. 30; docs/contact_laws.md)"),
    )),
    KeywordClass("plastic parameters", "materials", "6", True, (
        _k("sigy", MATERIAL, default=1e33, unit="Pa", meaning="sigma_1 of sigma=sigma_1 eps^M",
           valid="> 0", support="sigma_1 of eq. (5) (ignored in jamming mode, 2.2); of eq. (57) "
           "(Pa s^N) in the viscoplasticity mode"),
        _k("Mstrain", VALUE, default=0.0, unit="-", meaning="hardening exponent M", valid="[0, 1]",
           support="M of eq. (5) (ignored in jamming mode, 2.2, and, as in dp3D 3.6, in the "
                   "viscoplasticity mode: measured, docs/contact_laws.md)"),
        _k("Nvisco", VALUE, default=0.0, unit="-", meaning="creep exponent N", valid=">= 0",
           support="N of eqs. (57)-(60) in the viscoplasticity mode; no effect outside it, as "
                   "in dp3D 3.6 (measured: the same tstress with Nvisco 0 and 0.3, "
                   "docs/contact_laws.md)"),
        _k("beta2", VALUE, unit="-", meaning="listed on dp3D 3.6's comment lines",
           not_yet="not defined by the guide (it appears only on dp3D 3.6's comment lines)"),
    )),
    KeywordClass("friction parameters", "materials", "6", True,
                 (_k("frict", PAIR, default=0.0, unit="-", meaning="friction coefficient",
                     valid=">= 0", support="friction coefficient mu of eq. (4); the viscous "
                     "parameter mu of eq. (60) in the viscoplasticity mode"),)),
    KeywordClass("work of adhesion parameters", "materials", "6", True,
                 (_k("adhes", PAIR, default=0.0, unit="J/m2", meaning="work of adhesion w",
                     valid=">= 0", support="work of adhesion w of eq. (2)"),)),
    KeywordClass("bond toughness parameters", "materials", "6", True,
                 (_k("toughness", PAIR, default=0.0, unit="J/m2", meaning="bond toughness",
                     valid=">= 0"),)),
    KeywordClass("bond stiffnesses", "materials", "6", True, (
        _k("K_N", MATERIAL, default=0.0, unit="Pa", meaning="normal bond stiffness", valid=">= 0",
           support="K_N of eqs. (35), (37) (stiffness bonds)"),
        _k("K_T", MATERIAL, default=0.0, unit="Pa", meaning="tangential bond stiffness",
           valid=">= 0", support="K_T of eqs. (35), (36) (stiffness bonds)"),
    )),
    KeywordClass("bond strength in tension", "materials", "6", True,
                 (_k("sig_N", PAIR, default=0.0, unit="Pa", meaning="bond strength in tension",
                     valid=">= 0", support="stiffness bonds: eq. (30) or (42) over pi (2 R*)^2; "
                     "large_dens: eq. (21); with neither it changes nothing, as in dp3D 3.6 "
                     "(measured), with a warning"),
                  _k("dev_sig_N", PAIR, default=0.0, unit="Pa",
                     meaning="standard deviation of sig_N (dp3D 3.6)", valid=">= 0"))),
    KeywordClass("bond strength in shear", "materials", "2.7, 2.9", True,
                 (_k("sig_T", PAIR, default=0.0, unit="Pa", meaning="bond strength in shear",
                     valid=">= 0", support="stiffness bonds: eq. (30) over pi (2 R*)^2"),
                  _k("dev_sig_T", PAIR, default=0.0, unit="Pa",
                     meaning="standard deviation of sig_T (dp3D 3.6)", valid=">= 0"))),
    KeywordClass("sintering material", "materials", "6", True,
                 (_k("materials", MATERIALS, INT, meaning="indices of sintering materials",
                     support="the sintering mode: every particle's material (no inclusions "
                     "yet)"),),
                 headers=("sintering materials",)),
    KeywordClass("surface energy parameters for sintering", "materials", "6", True,
                 (_k("gamma_s", PAIR, default=0.0, unit="J/m2", meaning="surface energy",
                     valid=">= 0", support="the sintering mode: F_s of eqs. (43)-(44)"),)),
    KeywordClass("diffusion parameter", "materials", "6", True, (
        _k("DeltabD0b", PAIR, default=0.0, unit="m3/s", meaning="grain-boundary diffusion",
           valid=">= 0", support="the sintering mode: Delta_b of eqs. (46)-(47)"),
        _k("Qb", PAIR, default=0.0, unit="kJ/mol", meaning="activation energy", valid=">= 0",
           support="the sintering mode: eq. (47), with R = 8.314 J/(mol K) as dp3D 3.6"),
    ), headers=("diffusion parameter activation energy",)),
    KeywordClass("pre-exponential viscosity coefficient", "materials", "6", True,
                 (_k("eta_0", PAIR, default=0.0, unit="Pa.s", meaning="viscosity prefactor",
                     valid=">= 0"),)),
    KeywordClass("activation energy", "materials", "6", True,
                 (_k("Qb", PAIR, default=0.0, unit="kJ/mol", meaning="activation energy",
                     valid=">= 0"),)),
    KeywordClass("dihedral angle", "materials", "6", True,
                 (_k("chi", PAIR, default=180.0, unit="deg", meaning="dihedral angle",
                     valid="(0, 180]", support="the sintering mode: eqs. (43), (49)"),)),
    KeywordClass("atomic volume and coarsening parameter", "materials", "6", True, (
        _k("omega", MATERIAL, default=0.0, unit="m3", meaning="atomic volume", valid=">= 0",
           support="the sintering mode: Delta_b of eq. (46)"),
        _k("coarsen", MATERIAL, default=0.0, unit="-", meaning="coarsening parameter",
           valid=">= 0", not_yet="grain growth (guide 2.18)"),
    ), headers=("atom vol", "atomic volume")),
    KeywordClass("alpha parameter for sintering", "materials", "2.17", True,
                 (_k("alpha", PAIR, default=0.0, unit="-", meaning="alpha of eq. (44)",
                     support="the sintering mode: F_s of eq. (44)"),)),
    KeywordClass("mobility activation energy", "materials", "2.18", True, (
        _k("Mob0", MATERIAL, default=0.0, unit="m3/(N.s)", meaning="grain-boundary mobility",
           valid=">= 0"),
        _k("Qmob", MATERIAL, default=0.0, unit="kJ/mol", meaning="activation energy", valid=">= 0"),
    ), headers=("mobility",)),
    KeywordClass("surface diffusion activation energy", "materials", "2.18", True, (
        _k("D0s", MATERIAL, default=0.0, unit="m2/s", meaning="surface diffusion", valid=">= 0"),
        _k("Qs", MATERIAL, default=0.0, unit="kJ/mol", meaning="activation energy", valid=">= 0"),
    ), headers=("surface diffusion",)),
    KeywordClass("dilatation parameter", "materials", "6", True,
                 (_k("dilate", MATERIAL, default=0.0, unit="1/s", meaning="(1/R) dR/dt"),)),
    KeywordClass("density", "materials", "6", True,
                 (_k("ro", MATERIAL, default=7.89e-3, unit="g/mm3", meaning="material density",
                     aliases=("rho",), valid=">= 0", support="particle density, g/mm3 -> kg/m3"),
                  _k("correct_fact", MATERIAL, default=1.0, unit="-",
                     meaning="density correction factor (dp3D 3.6 comment lines)", valid="> 0"))),
    KeywordClass("dissipation parameter", "materials", "6", True,
                 (_k("dissip", PAIR, default=0.0, unit="s", meaning="Poschel dissipation [38]",
                     valid=">= 0"),)),
    KeywordClass("thermal expansion", "materials", "6", True,
                 (_k("T_thermal", MATERIAL, default=0.0, unit="1/K",
                     meaning="linear thermal expansion", aliases=("T_expansion",),
                     support="stiffness bonds with temperature stages: delta_0 - d_0 beta "
                     "(T - T_init), beta the pair's mean (pair_coeff ... expansion; dp3D 3.6, "
                     "measured); periodic axes refused"),)),
    KeywordClass("thermal diffusivity", "materials", "2.14", True,
                 (_k("T_diffusivity", MATERIAL, default=0.0, unit="m2/s",
                     meaning="thermal diffusivity", valid=">= 0"),)),
    # ---------------------------------------------------------------- numerics
    KeywordClass("affine motion conditions", "numerics", "6", True,
                 (_k("affine", AXES, STR, default="1x1y1z", meaning="axes with affine motion",
                     support="fix dp3d/box affine axes"),
                  _k("rigid_motion", VALUE, unit="-",
                     meaning="listed on dp3D 3.6's comment lines",
                     not_yet=("not defined by the guide (it appears only on dp3D 3.6's comment "
                              "lines)"))), later="guide 6"),
    KeywordClass("control of strain-rates for quasi-static conditions", "numerics", "6", True, (
        _k("none", FLAG, meaning="strain rates strictly as given", support="yes"),
        _k("aoamean", VALUE, unit="-", meaning="divide rates when a bond of a/a_mean breaks",
           valid="> 0", not_yet="it acts on bond fractures, and bonds are not supported yet"),
        _k("break", VALUE, unit="-", meaning="divide rates near bond strength", valid="> 0",
           not_yet="it acts on bond stresses, and bonds are not supported yet"),
        _k("epsilon", VALUE, unit="-", meaning="divide rates past a strain", valid="> 0",
           support="fix dp3d/box strain_limit: every rate divided by ctrl_fact past that strain"),
        _k("ferror", VALUE, unit="-", meaning="proportional control on force error", valid="> 0",
           support=("fix dp3d/box proportional: every rate times a factor target/C28ferror "
                    "each 0.1 Rayleigh time (docs/numerics.md)")),
        _k("kin_energy", VALUE, unit="-", meaning="proportional control on kinetic energy",
           valid="> 0",
           support=("fix dp3d/box kin_energy: every rate times a factor (target/eq. 24)^(1/2) "
                    "each 10 Rayleigh times, the planes' too (fix dp3d/object rate_factor), "
                    "with dp3D's masses by default (docs/numerics.md)")),
        _k("vmax", VALUE, unit="-", meaning="proportional control on max velocity", valid="> 0",
           support=("fix dp3d/box proportional: every rate times a factor target/(largest "
                    "|v| in mean radii per dp3D's time unit) each 10 Rayleigh times "
                    "(docs/numerics.md)")),
        _k("ctrl_fact", VALUE, unit="-", meaning="bound of the rate multiplier", valid=">= 1",
           support="bound of the kin_energy, ferror and vmax multipliers; the divisor of "
                   "epsilon="),
    ), later="guide 6"),
    KeywordClass("numerical parameters", "numerics", "6", True, (
        _k("safe_dt", VALUE, default=5e-3, unit="-", meaning="factor on the critical time step",
           valid="> 0", support="time step, docs/numerics.md"),
        _k("upscale", MATERIAL, default=1.0, unit="-",
           meaning="mass upscaling: 1 computed, 0 none, else a multiplier", valid=">= 0",
           support="upscale(1): mass upscaling, docs/numerics.md"),
        _k("damping", VALUE, default=0.05, unit="-", meaning="numerical damping",
           aliases=("dampng",), valid="[0, 1)",
           support="fix damping/cundall; with --damping dp3d, dp3D 3.6's viscous contact "
                   "damping (pair_style dp3d viscous_damping) and velocity reset, "
                   "docs/numerics.md"),
        _k("fixed_dt", VALUE, unit="s", meaning="imposed time step", valid="> 0",
           support="timestep"),
        _k("max_dt", VALUE, unit="s", meaning="largest time step (dp3D 3.6 comment lines)",
           valid="> 0",
           not_yet="not defined by the guide (it appears only on dp3D 3.6's comment lines)"),
        _k("random_seed", VALUE, INT, meaning="seed for random distributions",
           support="no random distribution in the supported models"),
        _k("potential_contact", VALUE, unit="-", meaning="radius factor for potential contacts",
           valid="> 0", support="neighbor skin"),
        _k("aff_fact", VALUE, default=1.0, unit="-", meaning="multiplier of affine displacement",
           valid=">= 0"),
        _k("P_fact", VALUE, default=1.0, unit="-", meaning="PID proportional factor", valid=">= 0",
           support="gain of the proportional controller"),
        _k("I_fact", VALUE, default=1.0, unit="-", meaning="PID integral factor", valid=">= 0",
           support="PID integral gain (with PID_controller)"),
        _k("D_fact", VALUE, default=1.0, unit="-", meaning="PID derivative factor", valid=">= 0",
           support="PID derivative gain (with PID_controller)"),
    ), later="guide 6"),
)

BY_KEY: dict[str, KeywordClass] = {c.key: c for c in CLASSES}


def canonical_header(text: str) -> str:
    """Reduce a ``# name:`` line to its class key: lower case, no units, no stage number."""
    import re

    t = text.strip().lstrip("#").strip()
    t = t.rstrip(":").strip()
    while True:                                # units and '(s)' plurals, nested too
        u = re.sub(r"\([^()]*\)", " ", t)
        if u == t:
            break
        t = u
    t = t.replace(",", " ").replace("\u00b0", " ")
    t = re.sub(r"\bstage\s*\d+\b", "stage", t)
    t = re.sub(r"\s+\d+$", "", t)                 # '# prop. of class ... 2:' (input_gas)
    t = re.sub(r"\s+", " ", t).strip().lower()
    return t


def find_class(header_key: str,
               classes: tuple[KeywordClass, ...] | None = None) -> KeywordClass | None:
    """The class a canonical header names: exact key, alternate spelling, or a prefix."""
    classes = CLASSES if classes is None else classes
    for c in classes:
        if header_key == c.key or header_key in c.headers:
            return c
    for c in classes:
        for h in (c.key, *c.headers):
            if header_key.startswith(h + " "):
                return c
    return None


def keywords_markdown() -> str:
    """docs/keywords.md, generated from the table."""
    from .support import support_note

    out = [
        "# input_dp3D keywords",
        "",
        "Generated from `translators/keywords.py` by "
        "`python -m dp3d_lmp.translators.keywords > docs/keywords.md`. Do not edit by hand.",
        "",
        "Each `# name:` line of `input_dp3D` opens a class; the lines after it give its "
        "keywords. `(i)` is a material index 0-9, `(i,j)` a material pair (same as `(j,i)`), "
        "`i,v` a particle number and a value. The last column says what dp3d-lmp does with it "
        "today. A keyword given twice in its class (for the same material or pair), or a "
        "class given twice unless it has repeated blocks, is an error naming both lines. A "
        "value outside the `values` column is an error naming its line and that range.",
        "",
    ]
    group = None
    for c in CLASSES:
        if c.group != group:
            group = c.group
            out += [f"## {group}", ""]
        mult = "several keywords" if c.multiple else "one keyword"
        blocks = ", repeated blocks" if c.repeated_blocks else ""
        req = ", required" if c.required else ""
        default = f"; default {c.default_flag}" if c.default_flag else ""
        out += [f"### `# {c.key}:` ({mult}{blocks}{req}; guide section {c.section}{default})",
                ""]
        out += ["| keyword | form | type | default | values | unit | meaning | dp3d-lmp |",
                "|---|---|---|---|---|---|---|---|"]
        for k in c.keywords:
            shown = {
                FLAG: k.name, VALUE: f"{k.name}=", MATERIAL: f"{k.name}(i)=",
                PAIR: f"{k.name}(i,j)=", PARTICLE: f"{k.name}=i,v",
                CONDITION: " ".join(f"{k.name}{op}" for op in k.ops), TEXT: "file name",
                MATERIALS: "0 ... 9", AXES: "1x1y1z ... 0x0y0z",
            }[k.form]
            if k.aliases:
                shown += " (also " + ", ".join(k.aliases) + ")"
            default = "" if k.default is None else str(k.default)
            typ = "-" if k.form == FLAG else k.type
            numeric = k.form in (VALUE, MATERIAL, PAIR, PARTICLE, CONDITION) and k.type != STR
            values = range_text(k.valid) if k.valid else ("any" if numeric else "")
            out.append(f"| `{shown}` | {k.form} | {typ} | {default} | {values} | {k.unit} | "
                       f"{k.meaning} | {support_note(c, k)} |")
        out.append("")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print(keywords_markdown(), end="")
