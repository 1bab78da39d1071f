"""The sintering mode (guide 2.16-2.17) as dp3D 3.6 runs it, measured on periodic chains of
four spheres (benchmarks/dp3d_sintering_laws.py, docs/contact_laws.md "The sintering mode"):
the laws of eqs. (43)-(47) and (50) with R = 2 R*, a neck that starts at eq. (8)'s plastic
radius and grows by Coble's rule, dp3D's gas constant and Kelvin offset, its small pressure
in place of a zero stress target, and its temperature stages.

What it builds: the pair's `sinter` law (contact_model.Sinter), the temperature as a LAMMPS
variable of the time, the box's stress targets, and the step's bounds (docs/numerics.md
"The sintering mode's step and masses").
"""

from __future__ import annotations

import math

from .contact_model import ContactModel, PairLaws, Sinter
from .coordfile import CoordFile
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case
from .units import sintering_units

# dp3D 3.6's constants (measured: a chain at Q_b x 10 follows them to 4e-4, and not those of
# CODATA, 8.314462618 J/(mol K) and 273.15 K, which give 1.2 % less)
GAS_CONSTANT = 8.314              # J / (mol K)
KELVIN_OFFSET = 273.0             # T (K) = T (degC) + 273
BOLTZMANN = 1.380649e-23          # J / K
# a zero stress target is 4e-3 gamma_s / R of compression (guide 2.16's footnote; dp3D 3.6's
# log: "instead of a zero pressure, using 0.1019E-02 MPa" on the release's sinter_velocity)
SMALL_PRESSURE_FACTOR = 4.0e-3
# the step: the necks' root mean square strain per step (or the box's) is
# STRAIN_PER_SAFE_DT x safe_dt; the first step DT_START, which grows by 20 % a step; the
# quasi-static solve of each step to the relative residual SOLVE_TOLERANCE, in at most
# SOLVE_ITERATIONS conjugate-gradient iterations (docs/numerics.md)
STRAIN_PER_SAFE_DT = 1.0e-3
DT_START = 1.0e-9
DT_MIN = 1.0e-12
SOLVE_TOLERANCE = 1.0e-6
SOLVE_ITERATIONS = 1000
# steps between two checks of the output schedules (few steps: rows as dense as dp3D's)
SINTER_RUN_CHUNK = 5
# the temperature changes by at most this much from one step to the next (K)
TEMPERATURE_PER_STEP = 1.0
def first_neck_c2(hardening: float) -> float:
    """The c^2 of eq. (8)'s plastic contact radius, 1.43 exp(-0.97 M) (docs/references.md
    section 1): a neck's a^2 = 2 c^2 R* delta when first seen (measured at M 0 and 0.5)."""
    return 1.43 * math.exp(-0.97 * hardening)


MODELS = {"Parhami_Mc_Meeking": 1, "Parhami_McMeeking": 1, "Bouvard_Pan": 2}


def _line(case: Case, key: str) -> int | None:
    b = case.block(key)
    return b.line if b else None


def sintering_model(case: Case) -> int:
    """The model of '# sintering model:' (1 eq. 43, 2 eq. 44)."""
    given = case.flags("sintering model")
    if not given:
        raise Dp3dInputError("the sintering mode needs a model under '# sintering model:' "
                             "(Parhami_Mc_Meeking, Bouvard_Pan; guide 2.16)", case.path,
                             _line(case, "mode key word"))
    model = given[-1]
    if model not in MODELS:
        raise NotSupportedYet(f"not supported yet: the {model} sintering model (eq. 45 and "
                              "its eta_0 are not measured in dp3D)", case.path,
                              _line(case, "sintering model"))
    return MODELS[model]


def check_sintering(case: Case, coord: CoordFile, present: list[int]) -> list[str]:
    """What this version of the sintering mode runs; its notes."""
    notes: list[str] = []

    def refuse(why: str, key: str) -> None:
        raise NotSupportedYet(f"not supported yet: the sintering mode {why} (guide 2.16)",
                              case.path, _line(case, key))

    if coord.objects:
        refuse("with objects: its necks act between particles only", "coordinate file")
    if not all(case.periodic):
        refuse("without periodic conditions on every axis (1x1y1z): the free surfaces of "
               "sinter_cylinder are not measured in dp3D", "periodic conditions")
    if coord.bonds:
        refuse("with bonded contacts in the coordinate file", "coordinate file")
    general = set(case.flags("general key words"))
    for flag in ("thermal", "large_dens", "stress_ref"):
        if flag in general:
            refuse(f"with {flag}", "general key words")
    sintering = set(case.value("sintering material", "materials") or ())
    if not sintering:
        raise Dp3dInputError("the sintering mode needs its sintering materials under "
                             "'# sintering material(s):' (guide 2.16)", case.path,
                             _line(case, "mode key word"))
    inert = [m for m in present if m not in sintering]
    if inert:
        refuse(f"with particles of material {inert[0]}, which does not sinter (a "
               "matrix-inclusion mixture, guide 2.17)", "sintering material")
    for key, name in (("surface diffusion activation energy", "D0s"),
                      ("mobility activation energy", "Mob0"),
                      ("atomic volume and coarsening parameter", "coarsen")):
        if any(v > 0.0 for v in case.material_values(key, name).values()):
            refuse(f"with grain growth ({name} > 0, guide 2.18)", key)
    if any(case.strain_rates):
        notes.append(f"WARNING: {case.path}: the strain rates eps?dot= change nothing in the "
                     "sintering mode: its box follows the stress targets, as in dp3D 3.6 "
                     "(measured: a chain given epsxdot=-1e-4 holds dp3D's small pressure)")
    if any(v > 0.0 for v in case.pair_values("work of adhesion parameters", "adhes").values()):
        notes.append(f"WARNING: {case.path}: the work of adhesion (adhes) is not part of the "
                     "sintering laws (eqs. 43-44); dp3d-lmp leaves it out")
    return notes


def outside_sintering(case: Case, heated: bool = False) -> list[str]:
    """Temperatures and sintering parameters in another mode: the stages are refused unless
    heated (stiffness bonds that expand: translators/thermal_expansion.py), the parameters
    change nothing (a warning)."""
    for b in case.stages():
        if b.values and not heated:
            raise NotSupportedYet(f"not supported yet: temperature stages in the {case.mode} "
                                  "mode (they act in the sintering mode; elsewhere they are "
                                  "the thermal mode's, guide 2.14)", case.path, b.line)
    uses = [] if heated else [c.line for c in case.termination if c.name == "Temp"]
    uses += [case.block(k).line for k in ("writing coordinate files", "writing output files",
                                          "writing contact history files")
             if case.schedule(k)[0] == "Temp" and not heated]
    if uses:
        raise NotSupportedYet(f"not supported yet: Temp in the {case.mode} mode (the "
                              "temperature is the sintering mode's; elsewhere the thermal "
                              "mode's, guide 2.14)", case.path, uses[0])
    given = [name for key, name in (("surface energy parameters for sintering", "gamma_s"),
                                    ("diffusion parameter", "DeltabD0b"),
                                    ("alpha parameter for sintering", "alpha"))
             if any(v > 0.0 for v in case.pair_values(key, name).values())]
    if given:
        return [f"WARNING: {case.path}: {', '.join(given)} act only in the sintering mode; in "
                f"the {case.mode} mode they change nothing"]
    return []


def sintering_laws(case: Case, present: list[int]) -> ContactModel:
    """The sinter law of each material pair (laws/sintering.h)."""
    model = sintering_model(case)
    gamma = case.pair_values("surface energy parameters for sintering", "gamma_s")
    d0b = case.pair_values("diffusion parameter", "DeltabD0b")
    qb = case.pair_values("diffusion parameter", "Qb")
    chi = case.pair_values("dihedral angle", "chi")
    alpha = case.pair_values("alpha parameter for sintering", "alpha")
    frict = case.pair_values("friction parameters", "frict")
    omega = case.material_values("atomic volume and coarsening parameter", "omega")
    hardening = case.value("plastic parameters", "Mstrain")
    pairs: dict[tuple[int, int], PairLaws] = {}
    for i in present:
        for j in present:
            if i > j:
                continue
            for name, values, key in (("gamma_s", gamma, "surface energy parameters for "
                                       "sintering"), ("DeltabD0b", d0b, "diffusion parameter"),
                                      ("chi", chi, "dihedral angle")):
                if not values.get((i, j), 0.0) > 0.0:
                    raise Dp3dInputError(f"{name}({i},{j}) must be given and > 0 in the "
                                         "sintering mode (guide 2.16)", case.path,
                                         _line(case, key))
            if model == 2 and not alpha.get((i, j), 0.0) > 0.0:
                raise Dp3dInputError(f"alpha({i},{j}) must be given and > 0 for Bouvard_Pan "
                                     "(eq. 44)", case.path,
                                     _line(case, "alpha parameter for sintering"))
            oi, oj = omega.get(i, 0.0), omega.get(j, 0.0)
            if not (oi > 0.0 and oj > 0.0):
                raise Dp3dInputError(f"omega({i if oi <= 0.0 else j}) must be given and > 0 in "
                                     "the sintering mode (eq. 46)", case.path,
                                     _line(case, "atomic volume and coarsening parameter"))
            if oi != oj:
                raise NotSupportedYet(f"not supported yet: materials {i} and {j} with different "
                                      "atomic volumes (eq. 46 does not say which one a neck "
                                      "between them takes)", case.path,
                                      _line(case, "atomic volume and coarsening parameter"))
            pairs[(i, j)] = PairLaws(None, (Sinter(
                model=model, gamma=gamma[(i, j)], psi=chi[(i, j)],
                alpha=alpha.get((i, j), 0.0),
                mobility=oi * d0b[(i, j)] / BOLTZMANN,
                activation=qb.get((i, j), 0.0) * 1.0e3 / GAS_CONSTANT,
                c2=first_neck_c2(hardening), mu=frict.get((i, j), 0.0)),))
    return ContactModel(pairs)


def temperature_stages(case: Case) -> list[tuple[float, float, float]]:
    """The stages (T_init, T_final, duration) in degC and s; a stage of duration 0 lasts."""
    stages = []
    for b in case.stages():
        if "none" in [e.keyword for e in b.flags]:
            continue
        t0, t1, d = (case.block_value(b, k) for k in ("T_init", "T_final", "time"))
        if d == 0.0 and t0 != t1:
            raise Dp3dInputError(f"a temperature stage of duration 0 lasts: its T_init={t0:g} "
                                 f"and T_final={t1:g} must be equal", case.path, b.line)
        stages.append((t0, t1, d))
    if not stages or all(t0 + KELVIN_OFFSET <= 0.0 for t0, _, _ in stages):
        raise Dp3dInputError("the sintering mode needs a temperature: give T_init= T_final= "
                             "time= under '# temperatures (deg C) and duration (s) for stage "
                             "1:' (dp3D 3.6: \"A non-zero temperature (in K) is needed in the "
                             "sintering mode\")", case.path,
                             _line(case, "temperatures and duration for stage"))
    return stages


def temperature_formula(stages: list[tuple[float, float, float]]) -> str:
    """The temperature (K) as a LAMMPS equal-style formula of the time: each stage from its
    T_init to its T_final over its duration, the last one's T_final after."""
    formula = f"{stages[-1][1] + KELVIN_OFFSET!r}"
    ends, start = [], 0.0
    for t0, t1, d in stages:
        ends.append((start, start + d, t0, t1, d))
        start += d
    for s, e, t0, t1, d in reversed(ends):
        if d == 0.0:        # it lasts: the stages after it never start
            formula = f"{t0 + KELVIN_OFFSET!r}"
            continue
        ramp = (f"{t0 + KELVIN_OFFSET!r}" if t0 == t1 else
                f"({t0 + KELVIN_OFFSET!r}+({t1 - t0!r})*(time-{s!r})/{d!r})")
        formula = f"ternary(time<{e!r},{ramp},{formula})"
    return formula


def largest_step(stages: list[tuple[float, float, float]], case: Case) -> float:
    """The step's cap: the temperature changes by TEMPERATURE_PER_STEP a step at most, and
    an output or the end by time comes within ten steps."""
    cap = 1.0e6
    for t0, t1, d in stages:
        if d > 0.0 and t0 != t1:
            cap = min(cap, TEMPERATURE_PER_STEP * d / abs(t1 - t0))
    for key in ("writing coordinate files", "writing output files"):
        name, every = case.schedule(key)
        if name == "time" and every:
            cap = min(cap, 0.1 * every)
    for c in case.termination:
        if c.name == "time" and c.value > 0.0:
            cap = min(cap, 0.01 * c.value)
    return cap


def stress_targets(case: Case, mean_radius: float
                   ) -> tuple[dict[int, float] | float, str | None]:
    """The axes' stress targets (Pa, tension positive), or under pressure= the pressure
    (Pa, compression positive): a zero target is dp3D's small pressure 4e-3 gamma_s / R;
    the note that says so."""
    gamma = max(case.pair_values("surface energy parameters for sintering", "gamma_s").values(),
                default=0.0)
    small = SMALL_PRESSURE_FACTOR * gamma / mean_radius
    note = (f"sintering: a zero stress target is {small / 1e6:.4g} MPa of compression "
            "(4e-3 gamma_s / R), as dp3D 3.6 takes it")
    pressure = case.value("loading conditions", "pressure")
    if pressure is not None:
        if pressure < 0.0:
            raise Dp3dInputError(f"pressure={pressure}: expected a pressure >= 0 (Pa, "
                                 "compression positive)", case.path,
                                 _line(case, "loading conditions"))
        return (pressure, None) if pressure > 0.0 else (small, note)
    targets, zero = {}, False
    for k, a in enumerate("xyz"):
        s = case.value("loading conditions", f"sig{a}{a}")
        if s is None or s == 0.0:
            zero = True
            s = -small
        targets[k] = s
    return targets, note if zero else None


def _first_law(laws: ContactModel) -> Sinter:
    """The sinter law of the first material pair (the log's figures)."""
    law = next(iter(laws.pairs.values())).others[0]
    assert isinstance(law, Sinter)
    return law


def _delta_b(law: Sinter, temperature: float) -> float:
    """Delta_b of eqs. (46)-(47) at temperature (K), for the log (the plugin's law is
    laws/sintering.h's grain_boundary_mobility)."""
    return law.mobility * math.exp(-law.activation / temperature) / temperature


def log_units(laws: ContactModel, stages: list[tuple[float, float, float]],
              mean_radius: float) -> dict[str, float]:
    """dp3D's units of the mode for the log (units.sintering_units): gamma_s and Delta_b of
    the first material pair, Delta_b at the stages' highest temperature."""
    law = _first_law(laws)
    t = max(max(t0, t1) for t0, t1, _ in stages) + KELVIN_OFFSET
    return sintering_units(mean_radius, law.gamma, _delta_b(law, t))


def mobility_note(laws: ContactModel, stages: list[tuple[float, float, float]]) -> str:
    """The log's line on the laws: Delta_b at the first temperature."""
    law = _first_law(laws)
    t = stages[0][0] + KELVIN_OFFSET
    delta_b = _delta_b(law, t)
    name = "Parhami_Mc_Meeking, eq. (43)" if law.model == 1 else "Bouvard_Pan, eq. (44)"
    return (f"sintering: {name}, with R = 2 R*, a^2 = 2 c^2 R* delta when first seen then "
            f"d(a^2) = 4 R* d(delta), Delta_b = {delta_b:.4g} m^5/(J s) at {t:g} K (eqs. "
            "46-47, R = 8.314, T = T(degC) + 273), eq. (50) with mu = "
            f"{law.mu:g}; no elasticity, no rotation (docs/contact_laws.md)")
