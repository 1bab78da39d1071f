"""Time step and mass upscaling (docs/numerics.md)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from .scene import Material

# Target inertial number I = epsdot d sqrt(s rho/P) of the upscaled run (docs/references.md
# section 7:
# quasi-static below 1e-3). The normalised kinetic energy of guide eq. (24) scales as I^2
# (both go as s rho epsdot^2 d^2 / P), so I = 10^-3.5 aims at the guide's quasi-static
# range 1e-8 - 1e-7 for eq. (24) (docs/numerics.md).
INERTIAL_NUMBER_TARGET = 10 ** -3.5
# Reference stress of the computed upscaling under strain control: the mean stress of
# Hertzian packings at contact indentations delta/R of order 1e-3 is about 1e-4 E*.
REFERENCE_STRESS_FRACTION_OF_ESTAR = 1.0e-4
# Above this inertial number a compaction is not quasi-static (docs/references.md section 7).
QUASI_STATIC_INERTIAL_NUMBER = 1.0e-3


def effective_modulus(e1: float, nu1: float, e2: float, nu2: float) -> float:
    """E* of guide eq. (1): 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2."""
    return 1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2)


def effective_shear_modulus(e1: float, nu1: float, e2: float, nu2: float) -> float:
    """G* of guide eq. (4): 1/G* = (2-nu1)/G1 + (2-nu2)/G2, G = E / (2 (1 + nu)); the
    tangential stiffness is 8 G* a (docs/references.md section 5)."""
    g1, g2 = e1 / (2.0 * (1.0 + nu1)), e2 / (2.0 * (1.0 + nu2))
    return 1.0 / ((2.0 - nu1) / g1 + (2.0 - nu2) / g2)


def rayleigh_time(radius: float, density: float, young: float, poisson: float) -> float:
    """Rayleigh-wave crossing time of a sphere, the usual critical step of Hertzian DEM:
    t_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))."""
    shear = young / (2.0 * (1.0 + poisson))
    return math.pi * radius * math.sqrt(density / shear) / (0.1631 * poisson + 0.8766)


# dp3D's adaptive step (docs/numerics.md, fix dp3d/timestep): updated every this many steps,
# never above this fraction of the Rayleigh time (measured on the release's
# cylinder: 0.1 of it follows the run at 0.01 of it to 0.1 % RMS, 0.25 of it to 0.2-0.35 %,
# 0.5 of it is 4-11 % off; with radii spanning a ratio of 10, 0.2 of it leaves the
# compaction's kinetic energy 8 times higher, tests/test_stability.py)
ADAPTIVE_EVERY = 100
ADAPTIVE_DT_MAX_FRACTION = 0.1
# dt = period safe_dt sqrt(m / (2 E* a)): 4 pi with dp3d-lmp's masses (read off the release
# cylinder's log with its ups(1)); with dp3D's own masses (--mass-scaling dp3d) dp3D's step is
# 1.94 safe_dt sqrt(m / (2 E* a)) (its closedie_compact log from 0.65 on, docs/numerics.md)
STEP_PERIOD = 4.0 * math.pi
DP3D_MASSES_STEP_PERIOD = 1.94
# with dp3D's masses the adaptive step runs whatever safe_dt, as dp3D's does, capped at this
# fraction of the Rayleigh time (following the masses) only as a guard: on the release's
# large_dens case (safe_dt 0.1) dp3D's step reaches 0.3-0.6 s, 0.6-1.3 of the Rayleigh time
# at the masses' floor; the 0.1 of ADAPTIVE_DT_MAX_FRACTION took 10 times dp3D's steps and
# put sigma_zz 30 % off dp3D's (docs/dp3d_comparison.md)
DP3D_MASSES_DT_MAX_FRACTION = 1.0


@dataclass(frozen=True)
class AdaptiveStep:
    """dt = period safe_dt sqrt(m / (2 E* a)) every `every` steps, at most dt_max."""
    safe_dt: float
    dt_max: float            # s
    every: int = ADAPTIVE_EVERY
    period: float = STEP_PERIOD


# The mass upscaling that follows the pressure (docs/numerics.md, fix dp3d/mass_scale): s keeps
# I = MASS_SCALE_INERTIAL_NUMBER at the current mean pressure p, s = (I/(epsdot d))^2 p/rho,
# once that is above the fixed upscaling (from p = 10 P_ref on), updated every
# MASS_SCALE_EVERY steps by at most MASS_SCALE_CHANGE_LIMIT (or its inverse). dp3D 3.6 also
# scales its masses with p (its ups(1) is proportional to p, measured on the release's
# cylinder, composite and unl_rel). Lighter masses than the fixed ones below P_ref (down to
# 1e-6 E*) took the release's cylinder from 3.7 % to 7.5 % RMS of dp3D's p to 0.55.
MASS_SCALE_EVERY = 1000
MASS_SCALE_CHANGE_LIMIT = 2.0
# The inertial number the following masses keep: 1e-4, a tenth of the quasi-static limit
# and a third of the fixed masses' target (so they follow from 10 P_ref on). Measured: a
# frictionless compaction between walls (tests/test_stress_ref.py's, 200 spheres to 0.66,
# 290 MPa) is then unchanged, where keeping 10^-3.5 left its rearrangements agitated (the
# normalised kinetic energy of eq. (24) at 6e-4) and its final stress 34 % lower.
MASS_SCALE_INERTIAL_NUMBER = 1.0e-4


@dataclass(frozen=True)
class MassFollowing:
    """s = max(s_min, s_per_pascal max(p, p_floor)), every `every` steps."""
    s_per_pascal: float      # 1/Pa
    p_floor: float           # Pa
    s_min: float
    every: int = MASS_SCALE_EVERY
    change_limit: float = MASS_SCALE_CHANGE_LIMIT    # 0: none
    # dp3D's masses: p is dp3D's mean pressure (Love's of the whole packing under stress_ref,
    # the reference stresses' otherwise)
    dp3d: bool = False
    # the step stays as the masses change (dp3D's masses, and the viscoplastic mode's), else
    # it goes as sqrt(s)
    keep_step: bool = False
    # what p is: the mean pressure, or (stress_norm) the root mean square of the three
    # normal stresses, which a packing pulled apart or sheared loads as much as one pushed
    measure: str = "pressure"


# dp3D 3.6's own masses (--mass-scaling dp3d, docs/numerics.md), measured from its motion
# (benchmarks/dp3d_masses.py): every particle's density is K max(p, p_floor) / L0^2, the same
# for every material, L0 the coordinate file's mean radius, p the mean pressure of its log
# (Love's, of the whole packing), times upscale(1); it changes every 1000 steps, at once.
# K = 2372 s^2 fits nine cases to 0.3 % (radii x10 and x0.1, E x2, density x2, upscale(1)
# x2, the step x2, p below the floor, the mean radius changed by a free sphere). It is what
# the log's ups(1) gives in dp3D's printed units: ups(1) rho = 5.25e24 kg/m3 p/E_min times
# the stress, time and density units' S0 T0^2 / rho0 = 10^-4.5 E_min (1e6 s)^2 / 7e28 kg/m3.
DP3D_MASS_CONSTANT = 2372.0      # s^2
DP3D_MASS_PRESSURE_FLOOR = 0.7e6     # Pa: below it the masses stay at their value there
DP3D_MASS_EVERY = 1000


@dataclass(frozen=True)
class ViscousSolve:
    """fix dp3d/viscous_solve (the sintering mode): the quasi-static velocities and box
    rates, solved to the relative residual tol in at most maxiter iterations each step, and
    the step that strains the necks by `strain` a step, within [dt_min, dt_max]."""
    tol: float
    maxiter: int
    strain: float
    dt_min: float
    dt_max: float


@dataclass(frozen=True)
class Numerics:
    mass_scale: float        # factor on every particle density
    timestep: float          # s: the step, or the first one of an adaptive step
    critical_time: float     # Rayleigh time of the lightest, stiffest particle, scaled
    how: str                 # one line for the log
    warning: str = ""        # set when the loading cannot be quasi-static, or fixed_dt is large
    adaptive: AdaptiveStep | None = None
    mass_following: MassFollowing | None = None
    viscous_solve: ViscousSolve | None = None

    @property
    def largest_timestep(self) -> float:
        return self.adaptive.dt_max if self.adaptive else self.timestep


# a fixed_dt above this fraction of the Rayleigh time gets a warning (the examples use
# safe_dt 0.01-0.1; guide 2.7's fixed_dt=0.05 s is 0.57 of it with dp3d-lmp's masses)
FIXED_DT_WARN_FRACTION = 0.2


def choose_numerics(*, r_min: float, d_mean: float, materials: dict[int, Material],
                    estar_max: float, strain_rate: float, safe_dt: float,
                    upscale: float, fixed_dt: float | None,
                    reference_stress: float | None = None,
                    time_step: str = "rayleigh", mass_scaling: str = "fixed") -> Numerics:
    """materials: index -> Material (E, poisson, density kg/m3) for the materials present.
    time_step: 'rayleigh' (safe_dt x the Rayleigh time) or 'dp3d' (dp3D's adaptive step,
    starting from that one); fixed_dt= overrides both. mass_scaling: 'fixed' (the masses of
    the reference stress throughout), 'pressure' (they follow the mean pressure, from the
    fixed ones at the start; not with fixed_dt=) or 'dp3d' (dp3D 3.6's, dp3d_numerics)."""
    if mass_scaling == "dp3d" and upscale != 0.0:
        return dp3d_numerics(r_min=r_min, d_mean=d_mean, materials=materials,
                             strain_rate=strain_rate, safe_dt=safe_dt, upscale=upscale,
                             fixed_dt=fixed_dt, time_step=time_step)
    rho_max = max(m.density for m in materials.values())
    p_ref = reference_stress or REFERENCE_STRESS_FRACTION_OF_ESTAR * estar_max
    if upscale == 0.0 or strain_rate == 0.0:
        scale = 1.0
        how = "no mass upscaling" if upscale == 0.0 else "no upscaling (no strain rate)"
    else:
        # I = epsdot d sqrt(s rho / P) = I_target  ->  s = (I_target / (epsdot d))^2 P / rho
        computed = (INERTIAL_NUMBER_TARGET / (strain_rate * d_mean)) ** 2 * p_ref / rho_max
        # an upscaling never lightens the particles: at rates too fast for I_target with
        # the real masses, the masses stay real (and the warning below says so)
        computed = max(computed, 1.0)
        scale = computed * (1.0 if upscale == 1.0 else upscale)
        how = (f"computed mass upscaling {computed:.4g} (inertial number "
               f"{INERTIAL_NUMBER_TARGET:g} at reference stress {p_ref:.4g} Pa)")
        if upscale != 1.0:
            how += f" x upscale(1)={upscale:g}"
    following = None
    if (mass_scaling == "pressure" and upscale != 0.0 and strain_rate != 0.0
            and fixed_dt is None):
        mult = 1.0 if upscale == 1.0 else upscale
        s_per_pascal = (MASS_SCALE_INERTIAL_NUMBER / (strain_rate * d_mean)) ** 2 / rho_max \
            * mult
        # the fixed masses up to the pressure where those of the following rule pass them
        p_floor = p_ref * (INERTIAL_NUMBER_TARGET / MASS_SCALE_INERTIAL_NUMBER) ** 2
        following = MassFollowing(s_per_pascal, p_floor, mult)
        how += (f"; the upscaling follows the mean pressure p: {s_per_pascal:.4g}/Pa x max(p, "
                f"{p_floor:.4g} Pa), at least {mult:g}, every {following.every} steps, the "
                "time step with it")
    inertial = strain_rate * d_mean * math.sqrt(scale * rho_max / p_ref)
    warning = ""
    if inertial > QUASI_STATIC_INERTIAL_NUMBER:
        warning = (f"WARNING: not quasi-static: the strain rate {strain_rate:g} 1/s gives an "
                   f"inertial number {inertial:.3g} > {QUASI_STATIC_INERTIAL_NUMBER:g} at the "
                   f"reference stress {p_ref:.4g} Pa with these masses (docs/numerics.md): "
                   "lower the strain rate, or leave upscale(1)=1 to let dp3d-lmp choose the "
                   "mass upscaling")
    return _with_step(scale, how, warning, following, materials=materials, r_min=r_min,
                      safe_dt=safe_dt, fixed_dt=fixed_dt, time_step=time_step,
                      masses="these masses", fixed_dt_advice="; a dp3D fixed_dt assumes "
                      "dp3D's mass upscaling, so prefer safe_dt=")


def _with_step(scale: float, how: str, warning: str, following: MassFollowing | None, *,
               materials: dict[int, Material], r_min: float, safe_dt: float,
               fixed_dt: float | None, time_step: str, masses: str, fixed_dt_advice: str = "",
               at_masses: str = "", step_period: float = STEP_PERIOD,
               dt_max_fraction: float = ADAPTIVE_DT_MAX_FRACTION) -> Numerics:
    """The time step for the masses of the factor scale: fixed_dt= (a warning above
    FIXED_DT_WARN_FRACTION of the Rayleigh time), dp3D's adaptive step, or safe_dt Rayleigh
    times."""
    t_crit = min(rayleigh_time(r_min, rho * scale, e, nu) for e, nu, rho in materials.values())
    if fixed_dt is not None:
        if fixed_dt > FIXED_DT_WARN_FRACTION * t_crit:
            warning = "\n".join(w for w in (warning, (
                f"WARNING: fixed_dt={fixed_dt:g} s is {fixed_dt / t_crit:.2g} of the Rayleigh "
                f"time {t_crit:.4g} s with {masses} (docs/numerics.md): a quasi-static "
                f"run takes at most {FIXED_DT_WARN_FRACTION:g} of it{fixed_dt_advice}")) if w)
        return Numerics(scale, fixed_dt, t_crit, how + f"; fixed_dt={fixed_dt:g} s", warning,
                        None, following)
    if time_step == "dp3d" and safe_dt < dt_max_fraction:
        # (with dp3d-lmp's masses from safe_dt = 0.1 on, dp3D's step, above 0.39 safe_dt
        # Rayleigh time even where a = R, always exceeds the cap: the step stays safe_dt x
        # Rayleigh time, no fix; with dp3D's, capped at the Rayleigh time, it runs)
        adaptive = AdaptiveStep(safe_dt, dt_max_fraction * t_crit, period=step_period)
        factor = "4 pi" if step_period == STEP_PERIOD else f"{step_period:g}"
        return Numerics(scale, safe_dt * t_crit, t_crit, how + (
            f"; dt = dp3D's adaptive step {factor} safe_dt sqrt(m/(2 E* a)), safe_dt {safe_dt:g}, "
            f"a the mean contact radius, every {adaptive.every} steps, from safe_dt x "
            f"Rayleigh time to at most {dt_max_fraction:g} x Rayleigh time {t_crit:.4g} s"
            f"{at_masses}"),
            warning, adaptive, following)
    return Numerics(scale, safe_dt * t_crit, t_crit, how + (
        f"; dt = safe_dt {safe_dt:g} x Rayleigh time {t_crit:.4g} s{at_masses}"), warning,
        None, following)


def dp3d_numerics(*, r_min: float, d_mean: float, materials: dict[int, Material],
                  strain_rate: float, safe_dt: float, upscale: float, fixed_dt: float | None,
                  time_step: str) -> Numerics:
    """dp3D 3.6's masses (DP3D_MASS_CONSTANT): every particle's density K upscale(1)
    max(p, p_floor) / L0^2, as the factor s on the densest material's density (the callers
    give every material that density). The step is chosen at the floor's masses, the
    lightest the run can have, and kept as the masses follow p (dp3D keeps its fixed_dt):
    dp3D's adaptive step, where it runs, follows them itself."""
    rho_max = max(m.density for m in materials.values())
    mean_radius = d_mean / 2.0
    s_per_pascal = DP3D_MASS_CONSTANT * upscale / (mean_radius ** 2 * rho_max)
    scale = s_per_pascal * DP3D_MASS_PRESSURE_FLOOR
    following = MassFollowing(s_per_pascal, DP3D_MASS_PRESSURE_FLOOR, scale,
                              every=DP3D_MASS_EVERY, change_limit=0.0, dp3d=True,
                              keep_step=True)
    how = (f"dp3D's masses: every particle's density {DP3D_MASS_CONSTANT:g} s^2 x "
           f"max(p, {DP3D_MASS_PRESSURE_FLOOR:g} Pa) / L0^2, L0 = {mean_radius:.4g} m"
           + (f", x upscale(1)={upscale:g}" if upscale != 1.0 else "")
           + f", every {following.every} steps ({scale * rho_max:.4g} kg/m3 at the floor); "
           "the time step is not rescaled with them (an adaptive step's cap follows them)")
    # I = epsdot d sqrt(rho_eff / p) = 2 epsdot sqrt(K upscale): dp3D's own inertia
    inertial = 2.0 * strain_rate * math.sqrt(DP3D_MASS_CONSTANT * upscale)
    warning = ""
    if inertial > QUASI_STATIC_INERTIAL_NUMBER:
        warning = (f"WARNING: not quasi-static, as in dp3D 3.6: with dp3D's masses the strain "
                   f"rate {strain_rate:g} 1/s gives an inertial number {inertial:.3g} > "
                   f"{QUASI_STATIC_INERTIAL_NUMBER:g} at every pressure (docs/numerics.md)")
    return _with_step(scale, how, warning, following, materials=materials, r_min=r_min,
                      safe_dt=safe_dt, fixed_dt=fixed_dt, time_step=time_step,
                      masses="dp3D's masses at the floor", at_masses=" (at the floor's masses)",
                      step_period=DP3D_MASSES_STEP_PERIOD,
                      dt_max_fraction=DP3D_MASSES_DT_MAX_FRACTION)


# The viscoplastic mode (guide 2.19; docs/numerics.md "The viscoplasticity mode's step and
# masses"). No
# elasticity, so no Rayleigh time: the step is dp3D 3.6's largest, dt = safe_dt x
# VISCOPLASTIC_STEP_STRAIN / epsdot (a strain of 1e-5 a step at safe_dt 0.1; measured on a
# periodic chain, where dp3D keeps it), and the masses keep that step stable: a contact's
# force N_v of eq. (58) damps its relative motion with the coefficient c = dN_v/d(ddelta/dt)
# = N N_v / (ddelta/dt). Quasi-statically a particle's Z contacts close at about 2 R epsdot
# and carry N_v ~ 4 pi R^2 p / (rho Z), rho the relative density, so Z c ~ 2 pi N R p /
# (rho epsdot); the explicit step is stable below 2 m / (Z c), and the masses put it at
# VISCOPLASTIC_STEP_MARGIN of that: s rho_mat = 0.75 N_eff p dt / (margin rho epsdot R^2),
# following p (MassFollowing, the step kept), with N_eff = max(N, VISCOPLASTIC_N_FLOOR) (at
# N = 0 the law is rate-independent and c vanishes). The inertial number that follows,
# I^2 = 3 N_eff strain-per-step / (margin rho), is of order 1e-3. The estimate of c is that
# of a contact closing at the mean rate, and slower contacts damp more: measured, the step
# is unstable from a margin of about 0.05 (docs/numerics.md).
VISCOPLASTIC_STEP_STRAIN = 1.0e-4
VISCOPLASTIC_STEP_MARGIN = 0.01
VISCOPLASTIC_N_FLOOR = 0.3
VISCOPLASTIC_MASS_EVERY = 100
# below this fraction of sigma0 epsdot^N, the masses stay at their value there
VISCOPLASTIC_PRESSURE_FLOOR = 1.0e-3


def viscoplastic_numerics(*, mean_radius: float, materials: dict[int, Material],
                          strain_rate: float, safe_dt: float, rate_exponent: float,
                          sigma0: float, density: float, fixed_dt: float | None,
                          stress_target: float = 0.0) -> Numerics:
    """The step and the masses of the viscoplastic mode (the constants above); materials:
    those of the particles (each keeps its density ratio); density: the packing's relative
    density at the start; stress_target: the largest |stress| a control aims at (Pa), whose
    third is the masses' floor (a controlled run starts at rest, where the stress is 0)."""
    if strain_rate <= 0.0:
        raise ValueError("the viscoplastic mode needs a strain rate")
    dt = fixed_dt if fixed_dt is not None else safe_dt * VISCOPLASTIC_STEP_STRAIN / strain_rate
    rho_max = max(m.density for m in materials.values())
    n_eff = max(rate_exponent, VISCOPLASTIC_N_FLOOR)
    s_per_pascal = 0.75 * n_eff * dt / (VISCOPLASTIC_STEP_MARGIN * density * strain_rate
                                       * mean_radius ** 2 * rho_max)
    p_floor = max(VISCOPLASTIC_PRESSURE_FLOOR * sigma0 * strain_rate ** rate_exponent,
                  stress_target / 3.0)
    scale = s_per_pascal * p_floor
    following = MassFollowing(s_per_pascal, p_floor, scale, every=VISCOPLASTIC_MASS_EVERY,
                              keep_step=True, measure="stress_norm")
    how = (f"viscoplastic mode: dt = {dt:.4g} s ("
           + ("fixed_dt" if fixed_dt is not None else
              f"safe_dt {safe_dt:g} x {VISCOPLASTIC_STEP_STRAIN:g} / epsdot {strain_rate:g} 1/s")
           + f"); the masses follow the stress p (the root mean square of the three normal "
           f"stresses), every {following.every} steps: "
           f"the density times {s_per_pascal:.4g}/Pa x max(p, {p_floor:.4g} Pa), which keeps "
           f"the step at {VISCOPLASTIC_STEP_MARGIN:g} of the estimated stability limit of the "
           "viscous contacts (docs/numerics.md)")
    return Numerics(scale, dt, dt / safe_dt, how, "", None, following)


# The stiffness bond model (laws/bond_stiffness.h): dt = BOND_STEP_FACTOR safe_dt t_b with
# t_b = sqrt(m / (K R)), the time of one bond spring 2 K R* between spheres of the smallest
# radius R and mass m (R* = R/2), K the largest K_N or K_T. At safe_dt 0.1 that is 0.35 of
# the translational stability limit of a sphere with 12 such bonds, 2 sqrt(m / (12 K R)),
# and 0.55 of its rotational one, where the tangential springs act through the lever arm R
BOND_STEP_FACTOR = 2.0
# with fixed_dt= the masses are raised to make it the step of this safe_dt
BOND_FIXED_DT_SAFE = 0.1


def bond_step(numerics: Numerics, *, r_min: float, materials: dict[int, Material],
              stiffness_max: float, safe_dt: float, fixed_dt: float | None) -> Numerics:
    """The step of a bonded scene, from its springs in place of a Rayleigh time (the
    masses, and their following the pressure, as choose_numerics set them)."""
    density = min(m.density for m in materials.values()) * numerics.mass_scale
    mass = 4.0 / 3.0 * math.pi * r_min ** 3 * density
    t_bond = math.sqrt(mass / (stiffness_max * r_min))
    how = numerics.how.split("; dt = ")[0].split("; fixed_dt=")[0]
    if fixed_dt is not None:
        # the masses rise until fixed_dt is the step safe_dt = BOND_FIXED_DT_SAFE would give
        # (never lighter): dp3D's fixed_dt assumes its own upscaled masses (guide 2.13's
        # fiber: 0.1 s, where its real masses' bond time is 1e-8 s)
        needed = fixed_dt / (BOND_STEP_FACTOR * BOND_FIXED_DT_SAFE * t_bond)
        scale = numerics.mass_scale * max(1.0, needed * needed)
        t_scaled = t_bond * max(1.0, needed)
        more = (f"; the masses x {needed * needed:.4g} for fixed_dt={fixed_dt:g} s to be "
                f"{BOND_STEP_FACTOR * BOND_FIXED_DT_SAFE:g} of the bond time" if needed > 1.0
                else f"; fixed_dt={fixed_dt:g} s")
        return dataclasses.replace(
            numerics, mass_scale=scale, critical_time=t_scaled, warning="",
            how=how + more + f" (bond time sqrt(m / (K R)) {t_scaled:.4g} s)")
    return dataclasses.replace(
        numerics, timestep=BOND_STEP_FACTOR * safe_dt * t_bond, critical_time=t_bond,
        how=how + f"; dt = {BOND_STEP_FACTOR:g} safe_dt {safe_dt:g} x the bond time "
        f"sqrt(m / (K R)) {t_bond:.4g} s")
