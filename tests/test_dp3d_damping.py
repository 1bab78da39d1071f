"""dp3D 3.6's damping, --damping dp3d (docs/numerics.md, Damping; benchmarks/dp3d_damping.py):
each particle's velocity set to zero where the force on it stops pushing it along
(F . v <= 0), and a viscous contact damping, c_t = 2 sqrt(2) damping safe_dt m_min / dt on the
slip (in the stress) and c_n = 2 c_t on the normal motion (not in the stress)."""

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import load_benchmark

from dp3d_lmp.case_io import load_case
from dp3d_lmp.translators.lammps_input import translate

bench = load_benchmark("dp3d_damping")

# dp3D_seq 3.6 on benchmarks/dp3d_damping.py's chains (fixed_dt 0.01 s), measured on
# 2026-12-24 from its _coord files: the x displacements (nm) of spheres A, B and C at 1.0 and
# 1.5 s. B stops on its own at 0.81 s (damping 0.05) while A and C go on.
DP3D_CHAIN_NM = {
    "damping 0": ((-37.5730, 31.6629, 5.9101), (-76.0366, 50.1256, 15.2754)),
    "damping 0.05": ((-32.2394, 24.6065, 7.6329), (-62.5579, 27.8901, 17.8592)),
    "damping 0.2": ((-23.3555, 9.3778, 4.7881), (-43.5861, 10.1377, 7.6381)),
    "smaller C, damping 0.05": ((-26.2238, 23.2831, 23.5256), (-54.0043, 47.4623, 52.3355)),
}
# and on its sheared lattice at damping 0.05: N and T in stress units (MPa) at 0.2 and 0.5 s
DP3D_LATTICE_MPA = {
    "mu 10 (sticks)": ((1.7676, 1.3724), (1.5616, 2.1464)),
    "mu 0.1 (slides)": ((1.7674, 0.9946), (1.5613, 0.9727)),
}
E, NU, K_MASS, P_FLOOR = 120.0e9, 0.34, 2372.0, 0.7e6


@pytest.mark.scene
@pytest.mark.parametrize("name", list(DP3D_CHAIN_NM))
def test_a_chain_of_three_spheres_moves_and_stops_as_in_dp3d(name, tmp_path):
    """Within 1 % of the largest displacement at 1.0 and 1.5 s, through the resets (B's at
    0.81 s; without them B would not slow down before 1.5 s)."""
    bench.write_chain(tmp_path / "case", **bench.CHAINS[name])
    out = bench.run_lmp(tmp_path / "case")
    for t, reference in zip((1.0, 1.5), DP3D_CHAIN_NM[name], strict=True):
        ours = bench.displacements(out, t)
        scale = max(map(abs, reference))
        for got, want in zip(ours, reference, strict=True):
            assert got == pytest.approx(want, abs=0.01 * scale), (t, ours, reference)


def _chain_by_the_law(radii: list[float], x0: list[float], damping: float, steps: int):
    """The chain integrated here as LAMMPS's velocity Verlet does, with the law's forces:
    Hertz N = 4/3 E* sqrt(R*) d^3/2 (E* = E / 2(1 - nu^2), dp3D's), the normal damping
    c_n = 4 sqrt(2) damping safe_dt m_min / dt on the approach velocity, dp3D's masses at the
    floor, and each sphere stopped where F . v <= 0 after the forces of a step."""
    dt = bench.FIXED_DT
    estar = E / (2 * (1 - NU ** 2))
    rho = K_MASS * P_FLOOR / np.mean(radii) ** 2
    m = np.array([4 / 3 * math.pi * r ** 3 * rho for r in radii])
    c_n = 4 * math.sqrt(2) * damping * 0.01 * m.min() / dt
    x, v = np.array(x0), np.zeros(3)

    def forces(x, v):
        f = np.zeros(3)
        for i in (0, 1):
            j = i + 1
            d = radii[i] + radii[j] - (x[j] - x[i])
            if d > 0:
                rs = radii[i] * radii[j] / (radii[i] + radii[j])
                n = 4 / 3 * estar * math.sqrt(rs) * d ** 1.5 + c_n * (v[i] - v[j])
                f[i] -= n
                f[j] += n
        return f

    f = forces(x, v)
    for _ in range(steps):
        v = v + 0.5 * dt * f / m
        x = x + dt * v
        f = forces(x, v)
        v = np.where(f * v <= 0.0, 0.0, v)
        v = v + 0.5 * dt * f / m
    return x


@pytest.mark.scene
@pytest.mark.parametrize("name", ["damping 0.2", "smaller C, damping 0.05"])
def test_the_chain_follows_the_reset_and_the_normal_damping_to_the_digit(name, tmp_path):
    """dp3d-lmp's positions after 150 steps are the law's (above) to 1e-6 of the motion:
    the damping takes the lightest sphere's mass (C's, in 'smaller C')."""
    bench.write_chain(tmp_path / "case", steps=150, **bench.CHAINS[name])
    out = bench.run_lmp(tmp_path / "case")
    from dp3d_lmp.translators.coordfile import read_coord

    coords = sorted(p for p in out.glob("_coord*") if p.name[6:].isdigit())
    first, last = read_coord(coords[0]), read_coord(coords[-1])
    assert len(coords) == 151
    radii = [p.radius * 1e-3 for p in first.particles]
    x0 = [p.x * 1e-3 for p in first.particles]
    law = _chain_by_the_law(radii, x0, bench.CHAINS[name]["damping"], 150)
    moved = np.array([p.x * 1e-3 for p in last.particles]) - x0
    assert np.abs(moved).max() > 1e-8
    np.testing.assert_allclose(moved, law - x0, rtol=0, atol=1e-6 * np.abs(moved).max())


@pytest.mark.scene
@pytest.mark.parametrize("name", list(DP3D_LATTICE_MPA))
def test_the_sheared_lattice_carries_dp3ds_viscous_tangential_force(name, tmp_path):
    """N and T as dp3D's to 0.2 %; sliding (mu = 0.1), T - mu N is the viscous force
    c_t v_t, c_t = 2 sqrt(2) damping safe_dt m / dt, v_t the affine slip rate of a contact,
    in the stress (its 16 contacts, branch length l, over the box volume), to 1 %."""
    mu = bench.LATTICES[name]
    bench.write_lattice(tmp_path / "case", mu)
    out = bench.run_lmp(tmp_path / "case")
    for t, (n_ref, t_ref) in zip((0.2, 0.5), DP3D_LATTICE_MPA[name], strict=True):
        n, tang = bench.lattice_forces(out / "tstress", t)
        assert n == pytest.approx(n_ref, rel=2e-3) and tang == pytest.approx(t_ref, rel=2e-3)
        if mu < 1:
            r = bench.R_MM * 1e-3
            b = 2 * r / math.sqrt(2) * 0.999                  # the lattice step
            volume = 4 * b * 0.3e-3 * 4 * b
            mass = 4 / 3 * math.pi * r ** 3 * K_MASS * P_FLOOR / r ** 2
            c_t = 2 * math.sqrt(2) * 0.05 * 0.01 * mass / bench.FIXED_DT
            v_t = (1.0e-3 + 1.5e-3) * b / math.sqrt(2)       # (epsdot_z - epsdot_x) b / sqrt 2
            viscous = 16 * (2 * r) * c_t * v_t / volume * 1e-6    # MPa
            assert tang - mu * n == pytest.approx(viscous, rel=0.01)


def test_the_option_writes_the_reset_after_the_objects_and_the_viscous_damping():
    """On the bundled cylinder example (two cylinder objects, damping=0.05, safe_dt=0.01)."""
    case_dir = Path(__file__).resolve().parents[1] / "examples" / "cylinder"
    case, coord = load_case(case_dir)
    text = translate(case, coord, case_dir, plastic_options={"damping": "dp3d"}).case_lmp
    damping = case.value("numerical parameters", "damping")
    safe_dt = case.value("numerical parameters", "safe_dt")
    assert "damping/cundall" not in text
    lines = text.splitlines()
    reset = [k for k, s in enumerate(lines) if "dp3d/velocity_reset" in s]
    objects = [k for k, s in enumerate(lines) if " dp3d/object " in s]
    assert len(reset) == 1 and objects and reset[0] > max(objects)
    pair = next(s for s in lines if s.startswith("pair_style dp3d"))
    assert damping > 0
    value = float(pair.split("viscous_damping ")[1].split()[0])
    assert value == pytest.approx(damping * safe_dt, rel=1e-9)
    default = translate(case, coord, case_dir).case_lmp
    assert "dp3d/velocity_reset" not in default and "viscous_damping" not in default


@pytest.mark.scene
def test_one_and_two_ranks_move_the_chain_alike(tmp_path):
    """The reset is per particle and the damping reads the ghosts' velocities (a frictionless
    scene gets comm_modify vel yes for it): on 2 ranks, which split the chain between them,
    the spheres end where they do on 1, to 1e-9 of the motion."""
    import subprocess
    import sys

    from dp3d_lmp.translators.coordfile import read_coord

    mpirun = Path(sys.executable).parent / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    ends = []
    for ranks in (1, 2):
        case = tmp_path / f"np{ranks}"
        bench.write_chain(case, steps=150, **bench.CHAINS["damping 0.2"])
        launch = [str(mpirun), "-np", "2"] if ranks == 2 else []
        subprocess.run([*launch, str(Path(sys.executable).parent / "dp3d-lmp"), str(case),
                        "--mass-scaling", "dp3d", "--damping", "dp3d"], check=True,
                       capture_output=True, timeout=300)
        coords = sorted(p for p in (case / "output").glob("_coord*") if p.name[6:].isdigit())
        assert "comm_modify vel yes" in (case / "output" / "lammps" / "case.lmp").read_text()
        ends.append([p.x for p in read_coord(coords[-1]).particles])
    start = [p.x for p in read_coord(tmp_path / "np1" / "chain3").particles]
    motion = max(abs(a - b) for a, b in zip(ends[0], start, strict=True))
    for a, b in zip(*ends, strict=True):
        assert abs(a - b) <= 1e-9 * motion


def test_dp3d_dynamics_stands_for_dp3ds_damping_masses_step_and_slip(tmp_path, capsys):
    """--dp3d-dynamics: --damping dp3d --mass-scaling dp3d --tangential-slip whole, whose
    step is dp3D's, 1.94 safe_dt sqrt(m/(2 E* a)) (docs/dp3d_comparison.md: with them
    dp3d-lmp follows dp3D's closedie_compact to 0.1 % RMS on p); the same translation as the
    three options, and a clear error where one of them is given another value."""
    import shutil

    from conftest import EXAMPLES

    from dp3d_lmp.cli import main

    case = tmp_path / "case"
    shutil.copytree(EXAMPLES / "closedie_compact", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
    inputs = {}
    for name, options in (("preset", ["--dp3d-dynamics"]),
                          ("options", ["--damping", "dp3d", "--mass-scaling", "dp3d",
                                       "--tangential-slip", "whole"])):
        assert main(["translate", str(case), "-o", str(tmp_path / name), *options]) == 0
        inputs[name] = (tmp_path / name / "case.lmp").read_text()
    assert inputs["preset"] == inputs["options"]
    lmp = inputs["preset"]
    assert "dp3d/velocity_reset" in lmp and "slip whole" in lmp
    assert "period 1.9400000000e+00" in lmp and "dp3d/mass_scale" in lmp
    capsys.readouterr()
    assert main(["translate", str(case), "-o", str(tmp_path / "bad"), "--dp3d-dynamics",
                 "--damping", "cundall"]) != 0
    err = capsys.readouterr().err
    assert "--dp3d-dynamics takes --damping dp3d, and --damping cundall was given" in err
