"""The sintering mode (guide 2.16-2.17): the necks of eqs. (43)-(44) and (50) on two spheres,
periodic chains of four against the neck's law integrated in Python, and dp3D 3.6's figures
on the same chains (benchmarks/dp3d_sintering_laws.py, run with dp3D_seq on 2026-12-25), as
docs/contact_laws.md "The sintering mode" gives them: F_s with R = 2 R*, a^2 = 2 c^2 R*
delta when first seen and d(a^2) = 4 R* d(delta) after, Delta_b with R = 8.314 J/(mol K) and
T = T(degC) + 273. The reference functions (LAWS) are written from those equations, not from
the plugin."""

import math
import shutil
import subprocess
import sys
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import pytest
from conftest import load_benchmark, read_rows

from dp3d_lmp.translators.errors import Dp3dInputError, NotSupportedYet
from dp3d_lmp.translators.sintering import KELVIN_OFFSET, temperature_formula

from scenes import sphere_scene

BIN = Path(sys.executable).parent
ROOT = Path(__file__).resolve().parents[1]
LAWS = load_benchmark("dp3d_sintering_laws")
M = LAWS.MATERIAL
T_C = 1100.0
R = 1.0e-5                                        # m


def _mobility_words() -> tuple[float, float]:
    """A = Omega delta_b D_0b / k and Q_b / R of the pair_coeff, dp3D's constants."""
    return M["omega"] * M["d0b"] / LAWS.BOLTZMANN, M["qb"] * 1e3 / LAWS.GAS_CONSTANT


def _pair(model: int, r1: float, r2: float, overlap: float, vx: float = 0.0, vy: float = 0.0,
          mu: float = 0.0, chi: float = M["chi"], then: tuple[str, ...] = ()):
    """Two spheres along x overlapped by `overlap` (m), the second moving at (vx, vy): the
    force on the first after run 0 (and after the commands `then`)."""
    a_coef, q_r = _mobility_words()
    words = (f"sinter {model} {M['gamma']!r} {chi!r} {M['alpha']!r} {a_coef!r} {q_r!r} 1.43 "
             f"{mu!r}")
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * r1), (1, r1 + r2 - overlap, 0.0, 0.0, 2 * r2)],
                       [f"pair_coeff 1 1 {words}"],
                       pair_style="dp3d temperature v_T",
                       before_pair=[f"variable T equal {T_C + KELVIN_OFFSET!r}"],
                       after=["timestep 1e-12", "velocity all set 0 0 0",
                              f"set atom 2 vx {vx!r} vy {vy!r}"])
    for c in then:
        lmp.command(c)
    f = lmp.numpy.extract_atom("f")[0].copy()
    lmp.close()
    return f


def _delta_b() -> float:
    return LAWS.delta_b(T_C, M["d0b"], M["qb"], M["omega"])


@pytest.mark.parametrize("model, name", [(1, "Parhami_Mc_Meeking"), (2, "Bouvard_Pan")])
@pytest.mark.parametrize("r2", [R, 0.6 * R])
def test_a_neck_at_rest_pulls_with_its_driving_force(model, name, r2):
    """At rest the neck pulls sphere 1 towards sphere 2 with F_s of eq. (43) or (44), R =
    2 R*, its first neck a^2 = 2 c^2 R* delta (c^2 = 1.43): to 1e-12."""
    delta = 2.0e-7
    rstar = R * r2 / (R + r2)
    a = LAWS.neck_radius(rstar, delta, delta)
    f = _pair(model, R, r2, delta)
    assert f[0] == pytest.approx(LAWS.driving_force(name, rstar, a, M["gamma"], M["chi"],
                                                    M["alpha"]), rel=1e-12)
    assert f[1] == f[2] == 0.0


def test_a_closing_neck_resists_with_its_viscosity():
    """Sphere 2 approaching at 1e-8 m/s and sliding at 3e-9 m/s: N = pi a^4 / (8 Delta_b)
    d(delta)/dt - F_s along x, T = mu pi a^2 (2 R*)^2 / (8 Delta_b) v_t along the slip
    (eq. 50), to 1e-12."""
    delta, mu = 2.0e-7, 0.01
    rstar = R / 2
    a = LAWS.neck_radius(rstar, delta, delta)
    f = _pair(1, R, R, delta, vx=-1.0e-8, vy=3.0e-9, mu=mu)
    fs = LAWS.driving_force("Parhami_Mc_Meeking", rstar, a, M["gamma"], M["chi"], M["alpha"])
    cn = math.pi * a ** 4 / (8.0 * _delta_b())
    assert -f[0] == pytest.approx(cn * 1.0e-8 - fs, rel=1e-12)
    assert f[1] == pytest.approx(mu * math.pi * a * a * (2 * rstar) ** 2 / (8.0 * _delta_b())
                                 * 3.0e-9, rel=1e-12)


def test_the_neck_grows_by_cobles_rule():
    """Seen first at an overlap of 2e-7 m, then pushed 1e-7 m further in: a^2 = 2 c^2 R*
    delta_0 + 4 R* (delta - delta_0), which F_s of eq. (43) follows (to 1e-12); the overlap
    of eq. (8) alone would give another a."""
    d0, push = 2.0e-7, 1.0e-7
    f = _pair(1, R, R, d0, then=("displace_atoms all move 0 0 0 units box",
                                 f"set atom 2 x {2 * R - d0 - push!r}", "run 0"))
    rstar = R / 2
    a = LAWS.neck_radius(rstar, d0 + push, d0)
    fs = LAWS.driving_force("Parhami_Mc_Meeking", rstar, a, M["gamma"], M["chi"], M["alpha"])
    assert f[0] == pytest.approx(fs, rel=1e-12)
    geometric = LAWS.neck_radius(rstar, d0 + push, d0 + push)
    assert abs(a - geometric) > 1e-3 * a


def test_the_driving_force_stops_at_the_equilibrium_neck():
    """Eq. (49): a neck at or past a_eq = 2 R* sin(psi / 2) is not pulled (psi = 20 degrees,
    a_eq = 0.17 R, the neck 0.26 R)."""
    delta = 5.0e-7                                  # a = sqrt(1.43 R delta) = 0.267 R
    assert _pair(2, R, R, delta, chi=20.0)[0] == 0.0
    assert _pair(2, R, R, delta, chi=60.0)[0] > 0.0


# ---------------------------------------------------------------- chains through dp3d-lmp
def _chain(tmp_path: Path, case: dict) -> dict:
    return LAWS.run_case(tmp_path / "chain", case, None)


def _at(rows: dict, name: str, t: float) -> float:
    """rows[name] at the time t, interpolated between the outputs around it."""
    import numpy as np

    return float(np.interp(t, rows["time"], rows[name]))


# dp3D 3.6 on the same chains (dp3d_sintering_laws.py, its tstress): eps_x at 5 and 10 s
DP3D_BOUVARD_PAN = {5.001: -0.1307e-2, 10.0: -0.2305e-2}
# the ramp 1000 -> 1100 degC over 5 s, then 1100 -> 900 degC over 5 s: time, eps_x, Temp,
# and the tolerance on eps_x (dp3D's box starts from rest: its first second lags ours by 1 %)
DP3D_RAMP = [(1.0, -0.1692e-3, 1020.0, 0.02), (5.002, -0.1001e-2, 1100.0, 0.01),
             (10.01, -0.1616e-2, 900.0, 0.01), (15.0, -0.1860e-2, 900.0, 0.01)]


@pytest.mark.scene
@pytest.mark.parametrize("name", ["Parhami_Mc_Meeking", "Bouvard_Pan, radii 0.01, 0.006",
                                  "Mstrain 0.5"])
def test_a_chain_shrinks_as_one_neck_of_the_law(tmp_path, name):
    """Free sintering of a periodic chain of four: the box holds dp3D's small pressure
    (4e-3 gamma_s / R, R the mean radius, as dp3D) and the chain's strain follows one neck
    of the law, integrated with that force, to 0.3 % at every output (dp3D 3.6: 0.2 %)."""
    case = LAWS.CASES[name]
    rows = _chain(tmp_path, case)
    mean_radius = sum(case.get("radii", (0.01, 0.01))) / 2 * 1e-3
    assert rows["sigma"][-1] == pytest.approx(-4e-3 * M["gamma"] / mean_radius, rel=1e-3)
    for r in LAWS.law_ratios(case, rows, False):
        assert r == pytest.approx(1.0, abs=3e-3)


@pytest.mark.scene
def test_a_chain_shrinks_as_dp3ds(tmp_path):
    """The Bouvard_Pan chain at 1100 degC: dp3D 3.6's strains at 5 and 10 s to 0.3 %."""
    rows = _chain(tmp_path, LAWS.CASES["Bouvard_Pan"])
    for t, eps in DP3D_BOUVARD_PAN.items():
        assert _at(rows, "eps", t) == pytest.approx(eps, rel=3e-3)


@pytest.mark.scene
def test_a_temperature_ramp_drives_the_chain_as_dp3ds(tmp_path):
    """Two stages, up 100 degC in 5 s then down 200 degC in 5 s, then held: tstress's
    C29Temp follows the stages as dp3D's, and the strain dp3D 3.6's to 1 % (2 % in the
    first second, where dp3D's box starts from rest and lags ours by 1 %)."""
    rows = _chain(tmp_path, LAWS.CASES["ramp 1000-1100 C, then 1100-900 C"])
    for t, eps, temp, tol in DP3D_RAMP:
        # 3 K where the outputs around t straddle a stage's end
        assert _at(rows, "temp", t) == pytest.approx(temp, abs=0.5 if t < 2.0 else 3.0)
        assert _at(rows, "eps", t) == pytest.approx(eps, rel=tol)


@pytest.mark.scene
def test_temperature_schedules_and_termination(tmp_path):
    """Outputs every 20 degC (Temp=20. for both writing classes) and a stop at Temp<=950 on the
    ramp's descending stage (1100 -> 900 degC from 5 to 10 s): the run stops at 8.75 s, its
    rows about 20 degC apart, and its _coord files give each particle the temperature."""
    case = LAWS.CASES["ramp 1000-1100 C, then 1100-900 C"]
    folder = _case(tmp_path, {"time>=1.5000E+01": "Temp<=950.", "time=1.0000E+00": "Temp=20."},
                   case=case)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(folder)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(folder / "output" / "tstress")
    temps = [r["C29Temp(C)"] for r in rows]
    assert temps[-1] <= 950.0 and temps[-1] > 945.0
    assert rows[-1]["time"] == pytest.approx(8.75, abs=0.05)
    steps = [abs(b - a) for a, b in zip(temps, temps[1:], strict=False)]
    assert len(rows) >= 10 and all(15.0 < d < 25.0 for d in steps[1:-1])
    coords = sorted((folder / "output").glob("_coord*"))
    last = coords[-1].read_text().splitlines()[3].split()
    assert float(last[6]) == pytest.approx(temps[-1], abs=0.1)


def test_temp_outside_the_sintering_mode_is_refused(tmp_path):
    folder = _case(tmp_path, {"# mode key word:\nsintering": "# mode key word:\nelasto_plasticity",
                              "time>=1.0000E+01": "Temp>=950."})
    text = (folder / "input_dp3D").read_text()
    i = text.index("# temperatures (deg C)")
    j = text.index("# elastic parameters")
    (folder / "input_dp3D").write_text(text[:i] + text[j:])
    with pytest.raises(NotSupportedYet, match="Temp in the elasto_plasticity mode"):
        _translate(folder)


def test_the_temperature_stages_as_a_formula():
    """T(K) of the stages, evaluated as LAMMPS would (ternary as Python's conditional)."""
    f = temperature_formula([(300.0, 1100.0, 600.0), (1100.0, 1100.0, 600.0),
                             (1100.0, 900.0, 1000.0)])

    def at(t: float) -> float:
        def ternary(c, a, b):
            return a if c else b
        return eval(f, {"ternary": ternary, "time": t})      # noqa: S307 (our own formula)
    assert at(0.0) == pytest.approx(573.0)
    assert at(300.0) == pytest.approx(973.0)
    assert at(900.0) == pytest.approx(1373.0)
    assert at(1700.0) == pytest.approx(1273.0)
    assert at(5000.0) == pytest.approx(1173.0)
    assert temperature_formula([(1100.0, 1100.0, 0.0)]) == "1373.0"


# ---------------------------------------------------------------- translation
def _case(tmp_path: Path, edits: dict[str, str] | None = None, case: dict | None = None):
    folder = LAWS.write_chain(tmp_path / "c", case or LAWS.CASES["Bouvard_Pan"])
    text = (folder / "input_dp3D").read_text()
    for old, new in (edits or {}).items():
        assert old in text, old
        text = text.replace(old, new)
    (folder / "input_dp3D").write_text(text)
    return folder


def _translate(folder: Path):
    from dp3d_lmp.case_io import translate_case

    return translate_case(folder)


def test_the_translation_writes_the_solve_and_the_temperature(tmp_path):
    tr = _translate(_case(tmp_path))
    lmp = tr.case_lmp
    assert "pair_style dp3d affine yes temperature v_dp3d_temperature" in lmp
    assert "fix dp3d_viscous_solve all dp3d/viscous_solve dp3d_box" in lmp
    assert "sinter dp3d_viscous_solve" in lmp and "fix dp3d_integrate" not in lmp
    assert "variable dp3d_temperature equal 1373.0" in lmp
    assert any("4e-3 gamma_s / R" in n for n in tr.notes)


@pytest.mark.parametrize("edits, said", [
    ({"Bouvard_Pan\n": "viscous\n"}, "viscous"),
    ({"1x1y1z\n______": "1x1y0z\n______"}, "periodic conditions on every axis"),
    ({"omega(1)=1.18e-29": "omega(1)=1.18e-29\ncoarsen(1)=1."}, "grain growth"),
])
def test_what_the_mode_does_not_run_yet_is_refused(tmp_path, edits, said):
    with pytest.raises(NotSupportedYet, match=said):
        _translate(_case(tmp_path, edits))


@pytest.mark.scene
def test_a_pressure_target_presses_the_chain_as_the_law(tmp_path):
    """pressure=1e5 Pa: the three rates alike and the mean stress at -1e5 Pa (the chain
    along x carries it all: sigma_xx = -3e5 Pa), the chain shrinking as one neck of the law
    under that force, to 0.5 %; dp3D 3.6 refuses pressure= outside the jamming mode, which
    the log says."""
    folder = _case(tmp_path, {"sigxx=0.0\nsigyy=0.0\nsigzz=0.0": "pressure=1.0E+05"})
    assert any("dp3D 3.6 refuses it outside the jamming mode" in n
               for n in _translate(folder).notes)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(folder)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    t = read_rows(folder / "output" / "tstress")
    assert t[-1]["sig_xx"] == pytest.approx(-3.0e5, rel=1e-4)
    assert t[-1]["pressure"] == pytest.approx(1.0e5, rel=1e-4)
    rows = {"time": [r["time"] for r in t], "eps": [r["C2epsx"] for r in t],
            "sigma": [r["sig_xx"] for r in t]}
    for r in LAWS.law_ratios(LAWS.CASES["Bouvard_Pan"], rows, False):
        assert r == pytest.approx(1.0, abs=5e-3)


def test_an_inclusion_that_does_not_sinter_is_refused(tmp_path):
    folder = _case(tmp_path, {"# sintering material(s):\n1\n2": "# sintering material(s):\n1"},
                   case=LAWS.CASES["radii 0.01, 0.006"])
    with pytest.raises(NotSupportedYet, match="material 2, which does not sinter"):
        _translate(folder)


@pytest.mark.parametrize("edits, said", [
    ({"gamma_s(1,1)=1.72": "gamma_s(1,1)=0."}, r"gamma_s\(1,1\) must be given"),
    ({"alpha(1,1)=4.5": "alpha(1,1)=0."}, r"alpha\(1,1\) must be given"),
    ({"T_init=1100.0\nT_final=1100.0": "T_init=-273.0\nT_final=-273.0"},
     "needs a temperature"),
])
def test_a_missing_parameter_is_an_error(tmp_path, edits, said):
    with pytest.raises(Dp3dInputError, match=said):
        _translate(_case(tmp_path, edits))


def test_rates_and_adhesion_are_said_to_change_nothing(tmp_path):
    tr = _translate(_case(tmp_path, {"sigxx=0.0": "epsxdot=-1.0E-04\nsigxx=0.0",
                                     "adhes(1,1)=0.": "adhes(1,1)=1.72"}))
    assert any("strain rates eps?dot= change nothing" in n for n in tr.notes)
    assert any("work of adhesion (adhes)" in n for n in tr.notes)


def test_temperatures_outside_the_sintering_mode_are_refused(tmp_path):
    folder = _case(tmp_path, {"# mode key word:\nsintering": "# mode key word:\nelasto_plasticity"})
    with pytest.raises(NotSupportedYet, match="temperature stages or T_expansion in the "
                       "elasto_plasticity mode without bonds"):
        _translate(folder)


# ---------------------------------------------------------------- the example
# dp3D 3.6 (dp3D_seq) on examples/sinter_velocity's packing and input, to 0.80: the time (s)
# at which it reached each density (its tstress, interpolated; 2026-12-25)
TIMES = {0.645: 1.0052, 0.66: 6.5589}


@pytest.mark.scene
def test_sinter_velocity_example(tmp_path):
    """Guide 2.16 on the project's packing (examples/sinter_velocity, README), stopped at
    0.66: the stresses stay at dp3D's small pressure, the necks all start small_sinter and
    turn sinter, the density grows ever more slowly; dp3D 3.6 on the same packing and input
    reached 0.645 and 0.66 at TIMES (s), ours within 1.5 %."""
    src = ROOT / "examples" / "sinter_velocity"
    case = tmp_path / "sv"
    shutil.copytree(src, case)
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.9000E+00", "density>=0.6600E+00"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / "tstress")
    for r in rows[1:]:
        for c in ("sig_xx", "sig_yy", "sig_zz"):
            assert r[c] == pytest.approx(-4e-3 * 1.72 / 6.75e-6, rel=1e-3)
    status = read_rows(case / "output" / "cstatus")
    assert status[0]["C30small_sinter"] == status[0]["C5kn1"] > 0
    assert status[-1]["C29sinter"] > 0.9 * status[-1]["C5kn1"]
    assert rows[-1]["density"] >= 0.66 and rows[-1]["C29Temp(C)"] == 1100.0
    rates = [r["C24Ddot"] for r in rows[1:]]
    assert rates[-1] < 0.1 * rates[0]
    for rho, t in TIMES.items():
        k = min(range(len(rows)), key=lambda q: abs(rows[q]["density"] - rho))
        assert rows[k]["time"] == pytest.approx(t, rel=0.015)
