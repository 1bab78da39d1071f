"""dp3D 3.6's own masses, --mass-scaling dp3d (docs/numerics.md, benchmarks/dp3d_masses.py):
every particle's density is K max(p, 0.7 MPa) / L0^2 (K = 2372 s^2, L0 the mean radius,
times upscale(1)), the same for every material, following p every 1000 steps with the
time step kept."""

import subprocess
import sys
from pathlib import Path

import pytest
from conftest import load_benchmark

from dp3d_lmp.case_io import load_case
from dp3d_lmp.translators.lammps_input import translate
from dp3d_lmp.translators.numerics import (
    ADAPTIVE_DT_MAX_FRACTION,
    DP3D_MASS_CONSTANT,
    DP3D_MASS_PRESSURE_FLOOR,
    DP3D_MASSES_DT_MAX_FRACTION,
    DP3D_MASSES_STEP_PERIOD,
    choose_numerics,
)
from dp3d_lmp.translators.scene import Material

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent

# The mass dp3D_seq 3.6 moves the third sphere of benchmarks/dp3d_masses.py's base case with
# (its p 6.71 MPa, above the floor), measured there on 2026-12-23 from that sphere's
# displacement over its first 10 steps: 6.666e6 kg (the law's K = 2372 s^2 fits it and eight
# variations of the case to 0.3 %).
DP3D_MEASURED_MASS = 6.666e6      # kg


def test_the_density_is_k_max_p_floor_over_the_mean_radius_squared_whatever_the_rate():
    mats = {1: Material(1.2e11, 0.34, 8706.0), 2: Material(2.0e11, 0.3, 17000.0)}
    kw = dict(r_min=1e-4, d_mean=3e-4, materials=mats, estar_max=1e11, safe_dt=0.01,
              fixed_dt=None, time_step="rayleigh", mass_scaling="dp3d")
    n = choose_numerics(strain_rate=1e-4, upscale=1.0, **kw)
    rho_max, mean_radius = 17000.0, 1.5e-4
    rho_floor = DP3D_MASS_CONSTANT * DP3D_MASS_PRESSURE_FLOOR / mean_radius ** 2
    assert n.mass_scale * rho_max == pytest.approx(rho_floor, rel=1e-12)
    mf = n.mass_following
    assert mf.dp3d and mf.every == 1000 and mf.change_limit == 0.0
    assert mf.p_floor == DP3D_MASS_PRESSURE_FLOOR
    assert mf.s_per_pascal * rho_max == pytest.approx(DP3D_MASS_CONSTANT / mean_radius ** 2,
                                                      rel=1e-12)
    # dp3D's masses do not depend on the strain rate (its inertia grows with it) ...
    slow = choose_numerics(strain_rate=1e-6, upscale=1.0, **kw)
    assert slow.mass_scale == n.mass_scale and "not quasi-static" not in slow.warning
    # ... I = 2 epsdot sqrt(K) = 0.0097 at 1e-4 /s: not quasi-static, as in dp3D
    assert "not quasi-static, as in dp3D" in n.warning and "0.00974" in n.warning
    # upscale(1) multiplies them
    twice = choose_numerics(strain_rate=1e-4, upscale=2.0, **kw)
    assert twice.mass_scale == pytest.approx(2.0 * n.mass_scale, rel=1e-12)
    # the step is taken at the floor's masses, the lightest of the run
    assert n.timestep == pytest.approx(0.01 * n.critical_time, rel=1e-12)


@pytest.mark.parametrize("safe_dt", [0.01, 0.1])
def test_with_dp3d_masses_the_adaptive_step_runs_whatever_safe_dt(safe_dt):
    """dp3D's step with its own masses (1.94 safe_dt sqrt(m/(2 E* a))) runs at safe_dt 0.1
    too, as dp3D's does: on the release's large_dens case dp3D's step reaches 0.6-1.3 of the
    Rayleigh time at the masses' floor, and the cap of dp3d-lmp's own masses (0.1 of it)
    took ten times dp3D's steps. The cap is then the Rayleigh time itself; with dp3d-lmp's
    masses safe_dt 0.1 keeps the fixed step of 0.1 Rayleigh time."""
    mats = {1: Material(1.0e11, 0.34, 8706.0)}
    kw = dict(r_min=3e-4, d_mean=7.2e-4, materials=mats, estar_max=5.65e10,
              safe_dt=safe_dt, fixed_dt=None, time_step="dp3d", strain_rate=1e-4, upscale=1.0)
    n = choose_numerics(mass_scaling="dp3d", **kw)
    assert n.adaptive is not None and n.adaptive.period == DP3D_MASSES_STEP_PERIOD
    assert n.adaptive.dt_max == pytest.approx(DP3D_MASSES_DT_MAX_FRACTION * n.critical_time,
                                              rel=1e-12)
    assert DP3D_MASSES_DT_MAX_FRACTION == 1.0
    own = choose_numerics(mass_scaling="fixed", **kw)
    assert (own.adaptive is None) == (safe_dt >= ADAPTIVE_DT_MAX_FRACTION)


def test_every_material_gets_the_one_density_and_the_fix_keeps_the_step():
    case_dir = ROOT / "examples" / "composite"
    case, coord = load_case(case_dir)
    tr = translate(case, coord, case_dir, plastic_options={"mass_scaling": "dp3d"})
    atoms = tr.data.split("Atoms # sphere")[1].split("\n\n")[1].splitlines()
    densities = {float(a.split()[3]) for a in atoms}
    types = {a.split()[1] for a in atoms}
    radii = [p.radius * 1e-3 for p in coord.particles]            # mm -> m
    mean_radius = sum(radii) / len(radii)
    assert len(types) == 2 and len(densities) == 1               # two materials, one density
    assert densities.pop() == pytest.approx(
        DP3D_MASS_CONSTANT * DP3D_MASS_PRESSURE_FLOOR / mean_radius ** 2, rel=1e-12)
    line = next(x for x in tr.case_lmp.splitlines() if "dp3d/mass_scale" in x).split()
    assert line[4:6] == ["1000", "v_dp3d_pressure"]
    assert line[-3:] == ["0", "timestep", "keep"]


@pytest.mark.scene
def test_a_sphere_moves_with_the_mass_dp3d_moves_it_with(tmp_path):
    """benchmarks/dp3d_masses.py's base case (a periodic chain of four spheres, the third
    one pushed by its two contacts' net Hertz force) run by dp3d-lmp with --mass-scaling
    dp3d: over the first 10 steps the third sphere moves as dp3D's does, with dp3D's mass
    (measured: DP3D_MEASURED_MASS) to 1 %, and with twice it at upscale(1)=2 (dp3D: 1.333e7
    kg). (The default masses, without a strain rate to scale them, are the real ones, 1e14
    times lighter: dp3D's fixed_dt=0.01 s blows them up.)"""
    bench = load_benchmark("dp3d_masses")
    masses = {}
    for upscale in (1.0, 2.0):
        case = tmp_path / f"upscale{upscale:g}"
        bench.write_case(case, upscale=upscale)
        out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), "--mass-scaling", "dp3d"],
                             capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stdout + out.stderr
        m = bench.measure(case / "output", 120.0e9, 8.706e-3, 0.01)
        assert m["p"] == pytest.approx(6.71e6, rel=1e-3)    # above the floor: it follows p
        masses[upscale] = m["mass"]
    assert masses[1.0] == pytest.approx(DP3D_MEASURED_MASS, rel=0.01)
    assert masses[2.0] == pytest.approx(2.0 * DP3D_MEASURED_MASS, rel=0.01)
