"""The viscoplastic mode (guide 2.19): eqs. (58)-(60) on two spheres and on periodic chains
of four, against the equations as dp3D 3.6 computes them (measured on the same chains with
dp3D_seq, docs/contact_laws.md "The viscoplastic mode"): eq. (59) with M = 0 whatever
Mstrain, c^2 = 1.43 exp(-0.97 N), sigma0 by Storakers's mixing of exponent 1/N, and eq. (60)
times 2/sqrt(3) with material 1's sigma1 whatever the pair (with large_dens, M = Mstrain
and sigma0 2^-M times eq. (59)'s). The reference functions (LAWS) are written from those
equations, not from the plugin."""

import math
import subprocess
import sys
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import pytest
from conftest import load_benchmark, read_rows
from dp3d_cases import write_case

from dp3d_lmp.translators.coordfile import CoordFile, Particle

from scenes import sphere_scene

BIN = Path(sys.executable).parent
ROOT = Path(__file__).resolve().parents[1]
R = 1.0e-4                                       # m
SIGY, NVISCO = 4.0e8, 0.3                         # Pa s^N, -


# the equations as dp3D 3.6 computes them, written once in Python, from the equations and
# not from the plugin: the reference of these tests and of benchmarks/dp3d_viscoplastic_laws.py
LAWS = load_benchmark("dp3d_viscoplastic_laws")
c2, sigma0 = LAWS.c2, LAWS.sigma0
normal_force, shear_force = LAWS.normal_force, LAWS.shear_force


def _pair(vx: float, vy: float, n: float = NVISCO, mu: float = 0.0, m: float = 0.0):
    """Two spheres of radius R, 1 % overlapped along x, the second moving at (vx, vy)."""
    shear = f"viscous_shear {SIGY!r} {n!r} {mu!r} {m!r}" if mu else ""
    s0 = sigma0(SIGY, SIGY, n, m)
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 1.99 * R, 0.0, 0.0, 2 * R)],
                       [f"pair_coeff 1 1 hertz 1e11 viscoplastic {s0!r} {n!r} {m!r} {shear}"],
                       after=["timestep 1e-12", "velocity all set 0 0 0",
                              f"set atom 2 vx {vx!r} vy {vy!r}"])
    f = lmp.numpy.extract_atom("f")[0].copy()
    lmp.close()
    return f, s0


@pytest.mark.parametrize("n, m", [(0.0, 0.0), (0.3, 0.0), (0.5, 0.0), (0.3, 0.5), (0.0, 1.0)])
@pytest.mark.parametrize("vx", [-1.0e-7, 2.0e-8])      # closing, opening (m/s)
def test_normal_force_of_eq_58(n, m, vx):
    """Closing, N_v pushes sphere 1 away (-x); opening, it pulls it along: the same law in
    compression and in tension, eqs. (58)-(59) to 1e-12, with M as given (dp3D's large_dens
    case) or 0."""
    f, s0 = _pair(vx, 0.0, n, m=m)
    expected = normal_force(0.01 * R, -vx, R / 2, s0, n, m)    # d(delta)/dt = -vx
    assert f[0] == pytest.approx(-expected, rel=1e-12)
    assert f[1] == f[2] == 0.0


@pytest.mark.parametrize("m", [0.0, 0.5])
def test_shear_force_of_eq_60(m):
    """A tangential slip of 3e-8 m/s: T on sphere 1 along the slip of 2 relative to it, of
    eq. (60)'s magnitude times 2/sqrt(3) (c at M + N), its normal force unchanged."""
    f, s0 = _pair(-1.0e-7, 3.0e-8, mu=0.7, m=m)
    r = 1.99 * R
    assert f[1] == pytest.approx(shear_force(0.01 * R, 3.0e-8, r, R / 2, SIGY, NVISCO, 0.7, m),
                                 rel=1e-12)
    assert f[0] == pytest.approx(-normal_force(0.01 * R, 1.0e-7, R / 2, s0, NVISCO, m),
                                 rel=1e-12)


def test_a_viscoplastic_pair_takes_no_other_friction():
    with pytest.raises(Exception, match="goes with 'viscoplastic'"):
        sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 1.99 * R, 0.0, 0.0, 2 * R)],
                     ["pair_coeff 1 1 hertz 1e11 viscoplastic 1e8 0.3 0 mindlin 1e10 0.3"])


# ---------------------------------------------------------------- chains through dp3d-lmp

SEP = "_" * 70


def viscoplastic_input(*, rate: float, strain: float, sigy: dict[int, float],
                       frict: float = 0.0, mstrain: float = 0.5, general: str = "no_rotation",
                       extra: dict[str, str] | None = None) -> dict[str, str]:
    """write_case's classes for the viscoplastic mode: a periodic box compressed along x
    with affine motion, the materials of sigy (1, 2, ...), every pair's frict."""
    mats = sorted(sigy)
    every = f"{strain / 10:.4E}"
    pairs = [(i, j) for i in mats for j in mats if i <= j]
    return {
        "# mode key word:": "viscoplasticity",
        "# general key words:": general,
        "# viscoplastic model:": "standard",
        "# friction model:": "shear",
        "# adhesion model:": "JKR",
        "# simulation termination:": f"epsilon>={strain:.4E}",
        "# writing coordinate files:": f"epsilon={every}",
        "# writing output files:": f"epsilon={every}",
        "# writing contact history files:": "end",
        "# periodic conditions:": "1x1y1z",
        "# loading conditions (Pa for stress):":
            f"epsxdot={rate:.4E}\nepsydot=0.0000E+00\nepszdot=0.0000E+00",
        "# elastic parameters (Pa for stress):":
            "\n".join(f"E({m})=2.0000E+11\npoisson({m})=0.3400E+00" for m in mats),
        "# plastic parameters (Pa for stress):":
            "\n".join(f"sigy({m})={s:.4E}" for m, s in sigy.items())
            + f"\nMstrain={mstrain:.4E}\nNvisco={NVISCO:.4E}",
        "# friction parameters:": "\n".join(f"frict({i},{j})={frict:.4E}" for i, j in pairs),
        "# work of adhesion parameters (J.m-2):":
            "\n".join(f"adhes({i},{j})=0.0000E+00" for i, j in pairs),
        "# density (g.mm-3):": "\n".join(f"ro({m})=0.7890E-02" for m in mats),
        "# numerical parameters:": "safe_dt=0.1000E+00\nupscale(1)=0.1000E+01\n"
                                   "damping=0.0000E+00",
        **(extra or {}),
    }


def run_chain(tmp_path: Path, spheres: list[tuple[int, float, float]], box: tuple[float, ...],
              classes: dict[str, str], name: str = "chain") -> list[dict]:
    """dp3d-lmp on spheres (material, x, y) of radius R in the box (mm); its tstress rows."""
    coord = CoordFile(box=box, particles=tuple(Particle(m, "cu", x, y, 0.0, R * 1e3)
                                               for m, x, y in spheres))
    case = write_case(tmp_path / name, coord, classes, base="viscoplastic")
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return read_rows(case / "output" / "tstress")[1:]


BOND_CLASS = "# bond strength in tension (Pa):"


@pytest.mark.scene
@pytest.mark.parametrize("materials, dense", [((1, 1), False), ((1, 2), False),
                                              ((1, 1), True), ((1, 2), True)])
def test_chain_of_four_follows_eq_58(tmp_path, materials, dense):
    """Four spheres along x, periodic, compressed at 1e-3 /s with affine motion: every
    contact closes at |epsdot| r and carries N = -sigma_xx Ly Lz; it follows eqs.
    (58)-(59) to 2e-3 from the first output on (dp3d-lmp followed dp3D_seq to 3e-4 on this
    chain, docs/contact_laws.md). Materials 1 and 2 alternating (sigy 4e8 and 1.2e9) take
    sigma0 from Storakers's mixing. Without large_dens Mstrain 0.5 changes nothing (M = 0),
    as in dp3D 3.6; with it, M = 0.5 and sigma0 2^-M times eq. (59)'s, as dp3D 3.6 (its sig_N
    changes nothing)."""
    sigy = {1: SIGY, 2: 3 * SIGY}
    lx, lyz = 0.8, 0.3
    spheres = [(materials[k % 2], -0.3 + 0.2 * k, 0.0) for k in range(4)]
    mats = sorted(set(materials))
    extra = {"# general key words:": "no_rotation\nlarge_dens",
             BOND_CLASS: "\n".join(f"sig_N({i},{j})=0.5000E+10" for i in mats for j in mats
                                    if i <= j)} if dense else None
    rows = run_chain(tmp_path, spheres, (-lx / 2, -lyz / 2, -lyz / 2, lx / 2, lyz / 2, lyz / 2),
                     viscoplastic_input(rate=-1.0e-3, strain=0.05,
                                        sigy={m: sigy[m] for m in mats}, extra=extra))
    m = 0.5 if dense else 0.0
    s0 = sigma0(sigy[materials[0]], sigy[materials[1]], NVISCO, m) * 2.0 ** -m
    assert len(rows) >= 9
    for row in rows:
        r = lx * 1e-3 * math.exp(row["eps_xx"]) / 4
        n = -row["sig_xx"] * (lyz * 1e-3) ** 2
        assert n == pytest.approx(normal_force(2 * R - r, 1.0e-3 * r, R / 2, s0, NVISCO, m),
                                  rel=2e-3), row["eps_xx"]


@pytest.mark.scene
def test_chain_in_tension_pulls_with_eq_58(tmp_path):
    """Spheres 0.19 mm apart (overlap 0.01 mm) pulled apart at 1e-3 /s: each contact pulls
    with eq. (58)'s force of its opening rate, tensile, as its overlap goes (it is gone at a
    strain of ln(0.2/0.19) = 0.051; dp3D 3.6 measured the same law up to there).

    Checked to a strain of 0.046: a chain in tension is unstable (a contact that opens faster
    pulls less, so neighbours pair up, at a rate (1 - N/2) r / (N delta) per unit strain,
    which grows as the overlap goes); here its symmetry breaks in the last 0.005 of strain,
    where dp3D's held, and two pairs are left touching."""
    s, lyz = 0.19, 0.3
    rows = run_chain(tmp_path, [(1, -1.5 * s + s * k, 0.0) for k in range(4)],
                     (-2 * s, -lyz / 2, -lyz / 2, 2 * s, lyz / 2, lyz / 2),
                     viscoplastic_input(rate=1.0e-3, strain=0.06, sigy={1: SIGY}))
    opened = math.log(0.2 / 0.19)
    s0 = sigma0(SIGY, SIGY, NVISCO)
    checked = 0
    for row in rows:
        r = 4 * s * 1e-3 * math.exp(row["eps_xx"]) / 4
        n = -row["sig_xx"] * (lyz * 1e-3) ** 2
        if row["eps_xx"] < opened - 5e-3:
            checked += 1
            assert n == pytest.approx(normal_force(2 * R - r, -1.0e-3 * r, R / 2, s0, NVISCO),
                                      rel=2e-3), row["eps_xx"]
    assert checked >= 6


@pytest.mark.scene
@pytest.mark.parametrize("dense", [False, True])
def test_inclined_chain_shears_with_material_one(tmp_path, dense):
    """Four spheres along the box's xy diagonal, compressed along x without rotations: each
    contact also slides, its slip the affine field's tangential part, and shears with eq.
    (60) times 2/sqrt(3); its materials 2 and 3 shear with sigy(1) = 1e9, which no particle
    has, as dp3D 3.6 does (measured: docs/contact_laws.md). N and T come from sigma_xx and
    sigma_yy (each contact's F_x l_x and F_y l_y). With large_dens, M = Mstrain = 0.5 in
    both, c at M + N in eq. (60) (dp3D 3.6 measured the same on this chain)."""
    d = math.sqrt(2) * R * 1e3 * 0.999                # mm: the spheres overlap a little
    side, lz = 4 * d, 0.3
    spheres = [(2 + k % 2, -side / 2 + d * (k + 0.5), -side / 2 + d * (k + 0.5))
               for k in range(4)]
    sigy = {1: 1.0e9, 2: 3.0e8, 3: 1.0e8}
    extra = {"# general key words:": "no_rotation\nlarge_dens",
             BOND_CLASS: "\n".join(f"sig_N({i},{j})=0.5000E+10" for i in (1, 2, 3)
                                    for j in (1, 2, 3) if i <= j)} if dense else None
    rows = run_chain(tmp_path, spheres, (-side / 2, -side / 2, -lz / 2, side / 2, side / 2, lz / 2),
                     viscoplastic_input(rate=-1.0e-3, strain=0.03, sigy=sigy, frict=1.0,
                                        extra=extra))
    m = 0.5 if dense else 0.0
    s0 = sigma0(3.0e8, 1.0e8, NVISCO, m) * 2.0 ** -m
    for row in rows:
        lx, ly = d * 1e-3 * math.exp(row["eps_xx"]), d * 1e-3
        volume = 16 * lx * ly * lz * 1e-3
        fx, fy = -row["sig_xx"] * volume / (4 * lx), -row["sig_yy"] * volume / (4 * ly)
        r = math.hypot(lx, ly)
        nx, ny = lx / r, ly / r
        normal = fx * nx + fy * ny
        tangential = abs(-fx * ny + fy * nx)
        vx = 1.0e-3 * lx                             # the closing of the affine field
        closing, slip = vx * nx, vx * ny
        assert normal == pytest.approx(normal_force(2 * R - r, closing, R / 2, s0, NVISCO, m),
                                       rel=3e-3), row["eps_xx"]
        assert tangential == pytest.approx(
            shear_force(2 * R - r, slip, r, R / 2, 1.0e9, NVISCO, 1.0, m), rel=3e-3), \
            row["eps_xx"]


# dp3D_seq 3.6 on this packing (examples/closedie_viscoplast/p400p6365ur, the project's) with
# the release's closedie_viscoplast input in dp3D 3.6's layout, 'none' in place of its
# large_dens and density>=0.85 as termination (2026-12-25): p, sigma_xx, sigma_zz (MPa) of
# its tstress, interpolated at these densities
DP3D_VISCOPLAST = {0.64: (1.0867, -0.7862, -1.6111), 0.65: (1.9706, -1.3565, -3.0516),
                   0.66: (2.8092, -1.8978, -4.4286), 0.68: (4.3903, -2.9305, -6.9647),
                   0.70: (5.9480, -3.9197, -9.5454)}


@pytest.mark.scene
def test_closedie_viscoplast_against_dp3d(tmp_path):
    """The guide's example 2.19 (examples/closedie_viscoplast) to 0.70: its stresses are
    dp3D's within 1 % at each density (0.1-0.3 % RMS measured to 0.85,
    docs/dp3d_comparison.md); every contact is counted in cstatus's C33viscoplast, and each
    contact of the _histc has eq. (8)'s radius a^2 = 2 c^2 R* delta, as dp3D 3.6's zave says
    (its a/(2 R*) follows c at N = 0, 0.1, 0.3 and 0.5)."""
    import numpy as np
    from conftest import read_histc_rows
    from test_examples import _run_example

    o = _run_example(tmp_path, "closedie_viscoplast",
                     [("density>=0.8500E+00", "density>=0.7000E+00")])
    rows = read_rows(o / "tstress")
    rho = np.array([r["C1rou"] for r in rows])
    for density, expected in DP3D_VISCOPLAST.items():
        for name, value in zip(("C9pmean", "C11sigxx", "C13sigzz"), expected, strict=True):
            ours = float(np.interp(density, rho, [r[name] for r in rows]))
            assert ours == pytest.approx(value, rel=0.01), (density, name)
    for status in read_rows(o / "cstatus"):
        assert status["C33viscoplast"] == status["C5kn1"] > 1000
        assert status["C24plastic"] == status["C06hertzian"] == 0
    (histc,) = o.glob("_*_histc")
    contacts = read_histc_rows(histc)
    assert len(contacts) > 1000
    for c in contacts:
        assert c["C41cstatus"] == "viscoplast"
        assert c["a(mm)"] == pytest.approx(
            math.sqrt(2 * c2(NVISCO) * c["C40rpeq"] * c["delta(mm)"]), rel=1e-9)


def _translated(tmp_path: Path, edits: list[tuple[str, str]], name: str = "case"):
    from test_examples import edited_example

    from dp3d_lmp.case_io import translate_case

    return translate_case(edited_example(tmp_path, "closedie_viscoplast", edits, name))


def test_the_friction_model_changes_nothing(tmp_path):
    """dp3D 3.6 gives the same tstress with shear, Hertz_Mindlin and Coulomb in this mode
    (the inclined chain, frict 1): eq. (60) whatever the model; the translation is the same."""
    lmp = {model: _translated(tmp_path, [("\nshear\n", f"\n{model}\n")], model).case_lmp
           .replace(str(tmp_path / model), "CASE")
           for model in ("shear", "Hertz_Mindlin", "Coulomb")}
    assert lmp["shear"] == lmp["Hertz_Mindlin"] == lmp["Coulomb"]
    assert "viscous_shear" in lmp["shear"] and "mindlin" not in lmp["shear"]


@pytest.mark.parametrize("edits, said", [
    ([("epszdot=-0.1000E-03", "epszdot=0.0000E+00")], "without a strain rate"),
    ([("vmax= ctrl_fact=\nnone", "vmax= ctrl_fact=\nvmax=100.\nctrl_fact=100.")],
     "with the control of strain-rates"),
    ([("rot_elast_only\nnone", "rot_elast_only\nrot_elast_only")], "with rot_elast_only"),
    ([("# standard oriented\nstandard\n", "# standard oriented\nstandard\n\n"
       "# elasto_plasticiy and jamming key words:\nlinear_elasticity\n")],
     "with linear_elasticity: there is no elasticity"),
    ([("poisson(1)=0.3400E+00", "poisson(1)=0.3400E+00\ndelta_c(1)=0.1")],
     "with coated particles"),
])
def test_what_the_mode_does_not_run_yet_is_refused(tmp_path, edits, said):
    from dp3d_lmp.translators.errors import NotSupportedYet

    with pytest.raises(NotSupportedYet, match=said):
        _translated(tmp_path, edits)


@pytest.mark.scene
def test_an_axis_stress_holds_while_the_packing_creeps(tmp_path):
    """sigzz=-0.5 MPa without epszdot= on the example's packing (jammed at 0.629), x and y
    held: compressed at dp3D's controller rate of 1e-4 /s until the stress is reached (about
    500 steps), then fix dp3d/box's viscous control (the rate goes by the power 0.5/N of the
    stress error each step) holds sigma_zz within 1 % while the packing creeps, ever more
    slowly as it densifies; the log warns that the creep rate follows the masses, as in
    dp3D."""
    from test_examples import _run_example

    o = _run_example(tmp_path, "closedie_viscoplast", [
        ("density>=0.8500E+00", "timestep>=2000"),
        ("epszdot=-0.1000E-03", "sigzz=-0.5000E+06"),
        ("density=0.1000E-02", "timestep=100")])
    assert "creep under a stress control depends on the particles' masses" in (
        o / "log").read_text()
    rows = [r for r in read_rows(o / "tstress") if r["timestep"] >= 800]
    assert len(rows) >= 12
    for r in rows:
        assert r["sig_zz"] == pytest.approx(-0.5e6, rel=0.01), r["timestep"]
        assert -1.0e-4 < r["C22epszdot"] < 0.0 and r["eps_xx"] == r["eps_yy"] == 0.0
    assert rows[-1]["density"] > rows[0]["density"]
    assert abs(rows[-1]["C22epszdot"]) < 0.8 * abs(rows[0]["C22epszdot"])


def test_large_dens_gives_the_law_its_hardening(tmp_path):
    """large_dens in this mode (the release's closedie_viscoplast): eq. (58)-(59) with M =
    Mstrain = 0.5 and sigma0 2^-M times eq. (59)'s, c at M + N in eq. (60); dp3D 3.6 asks for
    a sig_N, which then changes nothing, and refuses E/sigy >= 1000 (the guide's E = 2e21
    here): warnings say both, and no local densities are computed (no density term); no
    particle turns (dp3D's chain sliding along the box's diagonal gives the same tstress with
    and without no_rotation)."""
    tr = _translated(tmp_path, [
        ("rot_elast_only\nnone", "rot_elast_only\nlarge_dens"),
        ("# density (g.mm-3):", "# bond strength in tension (Pa):\nsig_N(1,1)=0.2000E+10\n\n"
                                "# density (g.mm-3):")])
    s0 = sigma0(SIGY, SIGY, NVISCO, 0.5) * 2 ** -0.5
    coeff = next(ln for ln in tr.case_lmp.splitlines() if ln.startswith("pair_coeff 2 2"))
    words = coeff.split()
    k = words.index("viscoplastic")
    assert float(words[k + 1]) == pytest.approx(s0, rel=1e-9)
    assert words[k + 2:k + 4] == ["3.0000000000e-01", "5.0000000000e-01"]
    assert words[words.index("viscous_shear") + 4] == "5.0000000000e-01"
    assert "dp3d/local_density" not in tr.case_lmp
    # dp3D turns no particle in this mode with large_dens (measured on the inclined chain)
    assert "all nve\n" in tr.case_lmp + "\n" and "nve/sphere" not in tr.case_lmp
    assert any("hardening at large densities" in n for n in tr.notes)
    assert any("sig_N changes nothing in the viscoplasticity mode" in n for n in tr.notes)
    assert any("E/sigy >= 1000" in n for n in tr.notes)
    assert not any("Mstrain changes nothing" in n for n in tr.notes)
