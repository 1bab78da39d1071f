"""large_dens (guide 2.7, eqs. 14-23) on two particles in a periodic box, whose radical
Voronoi cells are each half the box (the two equal spheres are images of each other under
the inversion through their midpoint): the local density is rho = (4/3) pi R^3 / (V/2),
set by the box size alone.

The Harthong coefficients of most tests here are test values, chosen to exercise each term;
the published ones (docs/references.md section 3), dp3d-lmp's defaults, are checked
against the paper's values.
The law is dp3D 3.6's (docs/references.md section 8): slope min(k S, K), K = 2 E* f a,
a = sqrt(2 R* delta)."""

import math
import re

from mpi4py import MPI  # noqa: F401

import pytest

from scenes import sphere_scene

R = 1.0e-4
RSTAR = R / 2
ESTAR = 1.0e11
SIGMA = 1.0e8            # sigma* of eq. (16)
NU_FACTOR = 1.0          # dp3D's f(a/R, nu) at nu = 0.34
# dp3D 3.6's f(a/R) at nu = 0.34, measured (docs/references.md section 8)
F_POINTS = ((0.0, 1.0), (0.071, 1.035), (0.142, 1.075), (0.224, 1.129), (0.316, 1.200),
            (0.447, 1.320), (0.547, 1.470))
A1, B1, G1, D1C, A2 = 1.0, 2.0, 0.5, 3.0, 10.0     # alpha1 beta1 gamma1 delta1 alpha2
D1 = 0.5                 # large_dens=0.5: incompressible at a local density of 0.5
SIGMA_N = 5.0e8
RHO0 = 0.3


def local_density(ly: float) -> float:
    return (4.0 / 3.0) * math.pi * R ** 3 / (4.0 * R * ly * ly / 2.0)


def s1(delta, rstar=RSTAR):      # eq. (17)
    x = delta / (2 * rstar)
    return A1 * math.exp(B1 * x) + G1 * math.exp(-D1C * x)


def s2(rho, rho0=RHO0):          # eq. (18)
    return A2 * max(0.0, rho - rho0) ** 2 / (D1 - rho)


def dp3d_f(x, nu_factor=NU_FACTOR):
    """dp3D's f at a/R = x: linear between the measured points, the last slope beyond."""
    k = next((k for k in range(1, len(F_POINTS)) if x <= F_POINTS[k][0]), len(F_POINTS) - 1)
    (x0, f0), (x1, f1) = F_POINTS[k - 1], F_POINTS[k]
    return 1.0 + nu_factor * (f0 + (x - x0) / (x1 - x0) * (f1 - f0) - 1.0)


def bond_stiffness(delta_1, estar=ESTAR):     # eq. (20) as dp3D: 2 E* f a, a = sqrt(2R*d)
    a = math.sqrt(2.0 * RSTAR * delta_1)
    return 2.0 * estar * dp3d_f(a / R) * a


def two_particles(tmp_path, ly=2.2 * R, estar=ESTAR, coefficients=(A1, B1, G1, D1C, A2),
                  d1=D1, rho0=RHO0, slope=2.0, nu_factor=NU_FACTOR, every=1, style="",
                  delta=0.0, friction="", refresh=None, variables=()):
    dens = tmp_path / "p_voronoi_dens"
    dens.write_text(f"# test\n1 {rho0}\n2 {rho0}\n")
    return sphere_scene(
        [(1, -R + delta / 2, 0.0, 0.0, 2 * R), (1, R - delta / 2, 0.0, 0.0, 2 * R)],
        [f"pair_coeff * * hertz {estar!r} large_dens {SIGMA!r} 0 "
         + " ".join(f"{c!r}" for c in coefficients)
         + f" {d1!r} {SIGMA_N!r} {slope!r} {nu_factor!r}{friction}"],
        pair_style=f"dp3d {style}", boundary="p p p",
        region=(-2 * R, 2 * R, -ly / 2, ly / 2, -ly / 2, ly / 2),
        before_pair=["comm_modify cutoff 0.0008", "set group all density 7800",
                     "compute voro all dp3d/radical_cell cutoff 0.0007 box none",
                     *variables,
                     f"fix local all dp3d/local_density voro {refresh or f'every {every}'} "
                     f"density0_file {dens}"],
        after=["timestep 1e-12"])


def force_at(lmp, delta):
    """Repulsive normal force at overlap delta (particles along x, not moving)."""
    lmp.command(f"set atom 1 x {float(-R + delta / 2):.17g}")
    lmp.command(f"set atom 2 x {float(R - delta / 2):.17g}")
    lmp.command("run 1")
    return -lmp.numpy.extract_atom("f")[0][0]


def test_the_voronoi_density_of_two_particles(tmp_path):
    lmp = two_particles(tmp_path)
    assert lmp.extract_fix("local", 0, 1, 0) == pytest.approx(local_density(2.2 * R), rel=1e-9)
    lmp.close()


def test_the_densities_are_redone_each_time_the_volume_has_changed_by_the_strain(tmp_path):
    """dp3D 3.6 calls voro++ each time the packing's volume has changed by 0.005 (its count
    of calls on uniaxial, isostatic and cylinder compactions, docs/contact_laws.md): 'volume
    NAME strain S'. The box shrinks along y by 1e-4 a step (fix deform erate, which moves
    the box at the end of a step, so that step m's forces see V(m - 1)): the tessellations
    come at the first steps whose volume has changed by S since the last one, after the
    one at the start, and each gives the densities of the box then."""
    rate, dt, steps, strain = -1e8, 1e-12, 260, 0.005
    lmp = two_particles(tmp_path, refresh=f"volume v_vol strain {strain}",
                        variables=["variable vol equal vol"])
    for cmd in (f"fix shrink all deform 1 y erate {rate!r}",
                "fix record all vector 1 f_local[3] f_local[1] f_local[4]",
                f"run {steps} post no"):
        lmp.command(cmd)
    # a row for each step, from the run's first, step 0
    rows = [[lmp.extract_fix("record", 0, 2, k, c) for c in range(3)] for k in range(steps + 1)]

    def side(k):             # the box along y after step k
        return 2.2 * R * (1.0 + rate * dt * k)

    expected, last = [], 0
    for m in range(1, steps + 1):
        if abs(math.log(side(m - 1) / side(last))) >= strain:
            expected.append(m)
            last = m - 1
    assert len(expected) == 5
    assert sorted({int(r[0]) for r in rows} - {0}) == expected      # the steps of each
    for m in expected:
        rho = (4.0 / 3.0) * math.pi * R ** 3 / (4.0 * R * side(m - 1) * 2.2 * R / 2.0)
        assert rows[m][1] == pytest.approx(rho, rel=1e-9)           # the box then
        assert rows[m - 1][1] != pytest.approx(rho, rel=1e-6)       # and not before
    assert rows[-1][2] == 1 + len(expected)              # the start's, then these
    lmp.close()


def test_plastic_loading_stiffness_follows_eqs_14_to_18(tmp_path):
    """dN = 2 S d(delta), S = 2 sigma* R* (S1 + S2) while 2 S is below the bond stiffness:
    the increments of N match eq. (14) with S at the new overlap, to 1e-6."""
    lmp = two_particles(tmp_path)
    rho = local_density(2.2 * R)
    n_prev, d_prev = 0.0, 0.0
    for delta in (1e-7, 2e-7, 4e-7, 8e-7):
        n = force_at(lmp, delta)
        s = 2 * SIGMA * RSTAR * (s1(delta) + s2(rho))
        assert 2 * s < bond_stiffness(delta)        # the cap of eq. (20) is not reached
        assert n - n_prev == pytest.approx(2 * s * (delta - d_prev), rel=1e-6)
        n_prev, d_prev = n, delta
    lmp.close()


def test_stiffness_rises_without_bound_towards_d1_then_the_bond_caps_it(tmp_path):
    """Shrinking the box raises the local density towards d1 = 0.5: the loading stiffness
    follows S2 ~ 1/(d1 - rho) (eq. 18), growing without bound, until the bond's elastic
    stiffness K (eq. 20) caps the slope 2 S, as dp3D does; at rho >= d1 it loads at K."""
    stiff = []
    for ly in (2.2 * R, 2.1 * R, 2.06 * R, 2.055 * R, 2.0 * R):
        lmp = two_particles(tmp_path, ly)
        rho = local_density(ly)
        n1 = force_at(lmp, 4e-7)
        n2 = force_at(lmp, 4.001e-7)
        k = (n2 - n1) / 1e-10
        s = 2 * SIGMA * RSTAR * (s1(4.001e-7) + (s2(rho) if rho < D1 else math.inf))
        cap = bond_stiffness(4.001e-7)
        assert k == pytest.approx(min(2 * s, cap), rel=1e-5), (ly, rho)
        stiff.append((rho, k, 2 * s < cap))
        lmp.close()
    assert [r for r, _, _ in stiff] == sorted(r for r, _, _ in stiff)
    assert all(b[1] >= a[1] for a, b in zip(stiff, stiff[1:], strict=False))  # stiffer,
    assert all(b[1] > a[1] for a, b in zip(stiff, stiff[1:], strict=False) if b[2])  # S2
    assert stiff[0][2] and not stiff[-1][2] and stiff[-1][0] >= D1   # the cap at the end


def test_against_a_plane_the_particle_meets_its_mirror_image(tmp_path):
    """dp3D 3.6 against a plane (measured: a sphere pressed between two planes, its axial
    stress against the overlap, benchmarks/compare_dp3d_column.py): the loading slope is
    2 S with S = sigma* R (S1(2 delta/R) + S2), the pair law of the particle and its mirror
    image (overlap 2 delta, R*/2), half the sphere-plane reading S = 2 sigma* R S1(delta/2R)
    used before. One particle in a periodic x-y square of side 3R below a fixed plane
    (normal +z at z = 2R), the box face z = -2R below it: its cell is the square times 4R,
    whatever its height, so rho is fixed."""
    side, rho0 = 3 * R, 0.05
    dens = tmp_path / "p_voronoi_dens"
    dens.write_text(f"# test\n1 {rho0}\n")
    lmp = sphere_scene(
        [(2, 0.0, 0.0, R, 2 * R)],
        [f"pair_coeff * * hertz {ESTAR!r} large_dens {SIGMA!r} 0 "
         + " ".join(f"{c!r}" for c in (A1, B1, G1, D1C, A2))
         + f" {D1!r} {SIGMA_N!r} 2 {NU_FACTOR!r}"],
        types=2, boundary="p p f",
        region=(-side / 2, side / 2, -side / 2, side / 2, -2 * R, 2 * R),
        before_pair=["comm_modify cutoff 0.0008", "set atom 1 density 7800",
                     "fix dens all property/atom d_dp3d_rho d_dp3d_rho0 ghost yes"],
        after=["fix wall all dp3d/object plane 0 0 1 2e-4 1",
               "compute cells all dp3d/radical_cell cutoff 0.0007 extent none box z object wall",
               f"fix local all dp3d/local_density cells every 1 density0_file {dens}",
               "timestep 1e-12"])
    rho = (4.0 / 3.0) * math.pi * R ** 3 / (side * side * 4 * R)
    assert rho > rho0                                  # S2 of eq. (18) takes part
    assert lmp.extract_fix("local", 0, 1, 0) == pytest.approx(rho, rel=1e-12)
    n_prev, d_prev = 0.0, 0.0
    try:
        for delta in (1e-7, 2e-7, 4e-7, 8e-7, 1.6e-6):
            lmp.command(f"set atom 1 z {2 * R - R + delta:.17g}")
            lmp.command("run 1")
            n = -lmp.numpy.extract_atom("f")[0][2]
            s = SIGMA * R * (s1(2 * delta, rstar=R / 2) + s2(rho, rho0))
            assert n - n_prev == pytest.approx(2 * s * (delta - d_prev), rel=1e-6), delta
            n_prev, d_prev = n, delta
    finally:
        lmp.close()


def test_unloading_tension_break_and_snap_follow_eqs_19_to_23(tmp_path):
    """Below delta_1 the bond unloads elastically, N = N1 - K (delta_1 - delta) (eq. 19),
    K = 2 E* f a_b with dp3D's a_b^2 = 2 R* delta_1 and f(a_b/R); it holds tension down
    to -sigma_N pi a_b^2 (eq. 21), then breaks: N = 0 there, and later only compression,
    which returns for delta_1 - delta < delta_snap = N1/K (eq. 23)."""
    lmp = two_particles(tmp_path)
    d1 = 8e-7
    for delta in (2e-7, 4e-7, d1):
        n1 = force_at(lmp, delta)
    k = bond_stiffness(d1)
    a_b = math.sqrt(2 * RSTAR * d1)
    d_snap = n1 / k
    assert force_at(lmp, d1 - 0.5 * d_snap) == pytest.approx(n1 - k * 0.5 * d_snap, rel=1e-9)
    n_max = SIGMA_N * math.pi * a_b ** 2
    d_break = d1 - (n1 + n_max) / k          # where the tension reaches N_max
    assert d_break > 0
    just_before = force_at(lmp, d_break + 1e-3 * (d1 - d_break))
    assert just_before < 0 and -just_before == pytest.approx(n_max, rel=2e-3)
    assert force_at(lmp, d_break - 1e-3 * (d1 - d_break)) == 0.0     # broken
    assert force_at(lmp, d1 - 2 * d_snap) == 0.0
    back = d1 - 0.5 * d_snap
    assert force_at(lmp, back) == pytest.approx(n1 - k * 0.5 * d_snap, rel=1e-9)
    # past delta_1 it loads plastically again, from N1
    assert force_at(lmp, 1.2 * d1) > n1
    lmp.close()


def harthong_force(c, x):
    """F/(K2 R^2) of the paper's law integrated at h/R = x without S2 (references.md sec. 3):
    (alpha1/beta1)(exp(beta1 x) - 1) + (gamma1/delta1)(1 - exp(-delta1 x))."""
    return (c["alpha1"] / c["beta1"] * math.expm1(c["beta1"] * x)
            - c["gamma1"] / c["delta1"] * math.expm1(-c["delta1"] * x))


def test_the_published_coefficients_give_the_papers_check_values():
    """Harthong et al. (2009), docs/references.md section 3: at n = 0.24 the coefficients
    are 0.8308, 1.96,
    4.7209, 8, 13.2, and the integrated law F/(K2 R^2) is 0.417, 0.557, 1.285 and 3.175 at
    h/R = 0.10, 0.15, 0.5 and 1.0 (the paper's check values, to their 3 decimals)."""
    from dp3d_lmp.translators.large_dens import published_harthong_coefficients

    c = published_harthong_coefficients(0.24)
    assert [c[k] for k in ("alpha1", "beta1", "gamma1", "delta1", "alpha2")] == pytest.approx(
        [0.8308, 1.96, 4.7209, 8.0, 13.2], abs=5e-5)
    for x, f in ((0.10, 0.417), (0.15, 0.557), (0.5, 1.285), (1.0, 3.175)):
        assert harthong_force(c, x) == pytest.approx(f, abs=6e-4)


@pytest.mark.parametrize("n", [0.0, 0.24, 0.5])
def test_two_spheres_follow_the_papers_law_and_dp3d_twice_it(tmp_path, n):
    """Two equal spheres loaded from contact to h/R = 1 with the published coefficients
    for n, S2 = 0 (rho0 above rho) and a bond stiffness too large to cap: with k = 1 (the
    paper's dF = S dh) the force is the sum of S(h_i) dh over the 20 loading increments to
    1e-9 (the plugin's own quadrature), which tends to K2 R^2 times the paper's integral
    (0.2 % at 1000 increments); with k = 2 (eq. 14 as printed, dp3D 3.6's) it is twice
    that."""
    from dp3d_lmp.translators.large_dens import published_harthong_coefficients

    c = published_harthong_coefficients(n)
    coeffs = tuple(c[k] for k in ("alpha1", "beta1", "gamma1", "delta1", "alpha2"))

    def quadrature(count):
        return sum(SIGMA * R * (c["alpha1"] * math.exp(c["beta1"] * (k + 1) / count)
                                + c["gamma1"] * math.exp(-c["delta1"] * (k + 1) / count))
                   * R / count for k in range(count))

    assert quadrature(1000) / (SIGMA * R * R) == pytest.approx(harthong_force(c, 1.0),
                                                               rel=2e-3)
    forces = {}
    for slope in (1.0, 2.0):
        lmp = two_particles(tmp_path, estar=1e18, coefficients=coeffs, d1=1.0, rho0=0.99,
                            slope=slope, every=10000)     # rho is set by the box alone
        for k in range(20):
            last = force_at(lmp, R * (k + 1) / 20)
        forces[slope] = last
        lmp.close()
    assert forces[1.0] == pytest.approx(quadrature(20), rel=1e-9)
    assert forces[2.0] == pytest.approx(2.0 * forces[1.0], rel=1e-12)


@pytest.mark.parametrize("nu_factor", [1.0, 1.115])
def test_the_bond_stiffness_is_dp3ds_2_estar_f_a(tmp_path, nu_factor):
    """K = 2 E* f a at a = sqrt(2 R* delta_1), f dp3D's measured f(a/R): loaded to
    a/R = 0.316 (f = 1.200 at nu = 0.34), the unloading slope is 2 E* 1.2 a; at
    nu = 0.2 f - 1 is 1.115 times larger (f = 1.223, measured)."""
    lmp = two_particles(tmp_path, nu_factor=nu_factor)
    a = 0.316 * R
    d1 = a * a / (2 * RSTAR)
    for k in range(1, 21):
        n1 = force_at(lmp, d1 * k / 20)
    dd = 1e-6 * d1
    slope = (n1 - force_at(lmp, d1 - dd)) / dd
    assert slope == pytest.approx(2 * ESTAR * (1 + nu_factor * 0.2) * a, rel=1e-6)
    lmp.close()


# --- the translation of large_dens (input_dp3D) ----------------------------------------

def _large_dens_case(tmp_path, coefficients: str | None, densities: bool = True,
                     extra: tuple[tuple[str, str], ...] = ()):
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES

    case = tmp_path / "ld"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    text = p.read_text()
    for a, b in (("\njamming\n", "\nelasto_plasticity\n"),
                 ("# constant_velocity gravity thermal\nnone",
                  "# constant_velocity gravity thermal\nlarge_dens"),
                 ("# friction parameters:", "# plastic parameters (Pa for stress):\n"
                  "sigy(1)=0.1000E+09\nMstrain=0.5\n\n# bond strength in tension (Pa):\n"
                  "sig_N(1,1)=0.5000E+09\n\n# friction parameters:"), *extra):
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    if coefficients is not None:
        (case / "harthong_coefficients").write_text(coefficients)
    if densities:
        out = subprocess.run([str(BIN / "dp3d-lmp"), "voronoi", str(case / "gas200")],
                             capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
    return subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                           str(tmp_path / "t")], capture_output=True, text=True)


TEST_COEFFICIENTS = "# test values\nalpha1=1.5\nbeta1=2.\ngamma1=0.5\ndelta1=3.\nalpha2=10.\n"


@pytest.mark.scene
def test_large_dens_translates_to_the_law_and_the_local_densities(tmp_path):
    out = _large_dens_case(tmp_path, TEST_COEFFICIENTS)
    assert out.returncode == 0, out.stdout + out.stderr
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    # eq. (16) for identical particles: sigma* = 2^(1/m) (2 sigma^-m)^(-1/m) = sigma; the
    # bare keyword: d1 = 1; k = 2 (eq. 14); f - 1 scaled by 1 + 0.82 (0.34 - 0.3) at nu = 0.3
    nu_factor = 1 + (0.223 / 0.2 - 1) / 0.14 * (0.34 - 0.3)
    assert ("large_dens 1.0000000000e+08 5.0000000000e-01 1.5000000000e+00 2.0000000000e+00 "
            "5.0000000000e-01 3.0000000000e+00 1.0000000000e+01 1.0000000000e+00 "
            f"5.0000000000e+08 2 {nu_factor:.10e}") in lmp
    assert "harthong_coefficients" in out.stdout       # the log names their source
    assert "property/atom" not in lmp      # fix dp3d/local_density owns the densities
    # a periodic packing: no wall, no extent bounds the cells
    assert "compute dp3d_voronoi all dp3d/radical_cell cutoff " in lmp
    cells = next(ln for ln in lmp.splitlines() if ln.startswith("compute dp3d_voronoi"))
    assert cells.endswith(" extent none")
    # redone as dp3D 3.6 does, each time the volume has changed by 0.005
    assert ("dp3d/local_density dp3d_voronoi volume dp3d_volume strain 5.0000000000e-03"
            in lmp and "comm_modify cutoff" in lmp)
    rows = (tmp_path / "t" / "initial_density.si").read_text().split("\n")
    assert len([r for r in rows if r]) == 200


def test_under_large_dens_dp3ds_dynamics_fill_what_the_options_leave_open():
    """translators/dynamics.py: under large_dens every choice left open takes dp3D 3.6's
    dynamics and wall motions, and the log names them with the options that give dp3d-lmp's
    own; a choice given stays; elsewhere dp3d-lmp's own dynamics are the defaults."""
    from dp3d_lmp.translators.dynamics import LARGE_DENS_DYNAMICS, OWN_DYNAMICS, resolve_dynamics

    options: dict[str, str | None] = {"damping": None}
    notes = resolve_dynamics(options, large_dens=True)
    assert options == {"damping": "dp3d", "mass_scaling": "dp3d", "tangential_slip": "whole",
                       "wall_affine": "yes", "object_slip": "affine"} == LARGE_DENS_DYNAMICS
    assert len(notes) == 1 and "--damping dp3d --mass-scaling dp3d" in notes[0]
    assert "--damping cundall --mass-scaling pressure" in notes[0]
    options = {"damping": "cundall", "wall_affine": "no"}
    notes = resolve_dynamics(options, large_dens=True)
    assert options["damping"] == "cundall" and options["wall_affine"] == "no"
    assert options["mass_scaling"] == "dp3d" and "--damping" not in notes[0]
    assert notes[1].startswith("WARNING: large_dens: --damping cundall was given")
    both = {"damping": "cundall", "mass_scaling": "pressure"}
    assert not any(n.startswith("WARNING") for n in resolve_dynamics(both, large_dens=True))
    options = {"mass_scaling": "dp3d"}
    assert resolve_dynamics(options, large_dens=False) == []
    assert options == {**OWN_DYNAMICS, "mass_scaling": "dp3d"}


@pytest.mark.scene
def test_a_large_dens_case_runs_dp3ds_dynamics_by_default(tmp_path):
    """The translation of a large_dens case without options has dp3D's velocity reset, its
    masses and its time step (the same case.lmp as with those options given), and its log
    says so; with dp3d-lmp's own dynamics asked for, the log says what dp3D's cost and give
    on the release's case."""
    import subprocess

    from conftest import BIN

    out = _large_dens_case(tmp_path, TEST_COEFFICIENTS)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "large_dens: dp3D 3.6's dynamics and wall motions by default" in out.stdout
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    assert "dp3d/velocity_reset" in lmp and "timestep keep" in lmp    # dp3D's masses
    assert "damping/cundall" not in lmp

    def translated(name: str, *options: str) -> subprocess.CompletedProcess:
        run = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(tmp_path / "ld"), "-o",
                              str(tmp_path / name), *options], capture_output=True, text=True)
        assert run.returncode == 0, run.stdout + run.stderr
        return run

    translated("given", "--damping", "dp3d", "--mass-scaling", "dp3d", "--tangential-slip",
               "whole", "--wall-affine", "yes", "--object-slip", "affine")
    assert (tmp_path / "given" / "case.lmp").read_text() == lmp
    own = translated("own", "--damping", "cundall", "--mass-scaling", "pressure")
    assert "large_dens: dp3d-lmp's own dynamics, as asked" in own.stdout
    own_lmp = (tmp_path / "own" / "case.lmp").read_text()
    assert "damping/cundall" in own_lmp and "dp3d/velocity_reset" not in own_lmp
    assert "timestep keep" not in own_lmp


def test_harthong_sigma_star_is_eq_16():
    from dp3d_lmp.translators.strength import harthong_sigma_star

    m = 2.0
    assert harthong_sigma_star(1e8, 3e8, 1 / m) == pytest.approx(
        2 ** (1 / m) * (1e8 ** -m + 3e8 ** -m) ** (-1 / m), rel=1e-12)
    assert harthong_sigma_star(1e8, 2e34, 0.0) == 1e8          # M = 0: the weaker one


@pytest.mark.scene
def test_without_a_file_the_published_coefficients_are_used(tmp_path):
    """No harthong_coefficients: Harthong et al.'s for n = Mstrain = 0.5 (alpha1 = 0.68,
    beta1 = 2.1875, gamma1 = 2, delta1 = 8, alpha2 = 11.25), named in the log;
    --large-dens-slope paper gives k = 1."""
    out = _large_dens_case(tmp_path, None)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "Harthong et al. (2009) for n = Mstrain = 0.5" in out.stdout
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    assert ("6.8000000000e-01 2.1875000000e+00 2.0000000000e+00 8.0000000000e+00 "
            "1.1250000000e+01 1.0000000000e+00 5.0000000000e+08 2 ") in lmp
    import subprocess

    from conftest import BIN
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(tmp_path / "ld"), "-o",
                          str(tmp_path / "t1"), "--large-dens-slope", "paper"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "1.1250000000e+01 1.0000000000e+00 5.0000000000e+08 1 " in (
        tmp_path / "t1" / "case.lmp").read_text()


@pytest.mark.scene
@pytest.mark.parametrize("coefficients, densities, message", [
    ("alpha1=1.\nbeta1=2.\ngamma1=0.\n", True, "missing delta1, alpha2"),
    ("alpha1=1.\nbeta1=x\n", True, "beta1: expected a number, found 'x'"),
    (TEST_COEFFICIENTS, False, "make it with 'dp3d-lmp voronoi"),
])
def test_large_dens_without_its_inputs_is_a_clear_error(tmp_path, coefficients, densities,
                                                        message):
    out = _large_dens_case(tmp_path, coefficients, densities)
    assert out.returncode != 0
    assert message in out.stderr + out.stdout
    assert "Traceback" not in out.stderr


def test_a_voronoi_dens_as_dp3d_writes_it_is_read_past_1(tmp_path):
    """dp3D's own _coord0004_voronoi_dens of the release's large_dens run holds 1.0005 (its
    overlaps): such a file, in dp3D's layout, is read; a density above 2 is a clear error
    naming the file, the line and what was expected."""
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, read_coord, write_coord
    from dp3d_lmp.translators.errors import Dp3dInputError
    from dp3d_lmp.translators.large_dens import format_voronoi_dens, read_initial_densities

    particles = tuple(Particle(1, "cu", x, 0.0, 0.0, 0.5) for x in (-0.5, 0.5))
    write_coord(CoordFile((-1.0, -1.0, -1.0, 1.0, 1.0, 1.0), particles, ()), tmp_path / "p")
    coord = read_coord(tmp_path / "p")
    dens = tmp_path / "p_voronoi_dens"
    dens.write_text(format_voronoi_dens([0.826135055392, 1.00050045337]))
    assert dens.read_text() == ("       1  0.826135055392E+00\n"
                                "       2  0.100050045337E+01\n")      # dp3D's bytes
    assert read_initial_densities(coord).split() == ["1", "8.261350553920e-01",
                                                     "2", "1.000500453370e+00"]
    dens.write_text(format_voronoi_dens([0.8, 2.5]))
    with pytest.raises(Dp3dInputError, match=r"density 2.5: expected .* \(0, 2\]") as err:
        read_initial_densities(coord)
    assert "p_voronoi_dens:2:" in str(err.value)          # the file and the line


def test_a_d1_other_than_1_is_refused_as_dp3d_does(tmp_path):
    out = _large_dens_case(tmp_path, TEST_COEFFICIENTS, extra=(
        ("\nlarge_dens\n", "\nlarge_dens=0.9\n"),))
    assert out.returncode == 1 and "Traceback" not in out.stderr
    assert "large_dens=0.9: dp3D 3.6 accepts only 'large_dens'" in out.stdout + out.stderr


@pytest.mark.scene
def test_large_dens_without_a_bond_strength_is_refused_as_dp3d_does(tmp_path):
    out = _large_dens_case(tmp_path, TEST_COEFFICIENTS, extra=(
        ("sig_N(1,1)=0.5000E+09", "sig_N(1,1)=0."),))
    assert out.returncode == 1 and "Traceback" not in out.stderr
    assert "non-zero strength sig_N(i,j)" in out.stdout + out.stderr


def test_sig_n_without_large_dens_changes_nothing(tmp_path):
    """dp3D 3.6 ignores sig_N without large_dens or bonds (the same tstress with and without
    it on a plastic chain, docs/contact_laws.md): a warning says so, and the case translates."""
    out = _large_dens_case(tmp_path, TEST_COEFFICIENTS, extra=(
        ("\nlarge_dens\n", "\nnone\n"),))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "sig_N (bond strength in tension) changes nothing without large_dens" in (
        out.stdout + out.stderr)


def test_a_restart_carries_delta_1_and_n1(tmp_path):
    """A large_dens contact restarts on its unloading branch (eq. 19) from the delta_1, bond
    flag and N_1 that compute dp3d/contacts gives (the _histc columns, issue 16): the
    restarted pair's force equals the one that was never stopped. A history file without
    N_1 is refused rather than read past its rows."""
    lmp = two_particles(tmp_path)
    lmp.command("compute contacts all dp3d/contacts")
    for delta in (2e-7, 4e-7, 6e-7):
        force_at(lmp, delta)
    lmp.command("run 0")
    (row,) = lmp.numpy.extract_compute("contacts", 2, 2)
    d1, bond, n1 = (float(v) for v in (row[8], row[9], row[12]))
    assert d1 == pytest.approx(6e-7, rel=1e-9) and bond == 1.0 and n1 > 0.0
    back = d1 - 0.3 * n1 / bond_stiffness(d1)
    continued = force_at(lmp, back)
    lmp.close()
    rows = tmp_path / "history.si"
    rows.write_text(f"# test\n1 2 0 0 0 {d1!r} {bond!r} {n1!r}\n")
    # the restart's packing holds the contact where the run stopped
    again = two_particles(tmp_path, style=f"history_file {rows}", delta=back)
    assert force_at(again, back) == pytest.approx(continued, rel=1e-12)
    again.close()
    rows.write_text(f"# test\n1 2 0 0 0 {d1!r} {bond!r}\n")          # no N_1
    with pytest.raises(Exception, match="large_dens keeps 6"):
        two_particles(tmp_path, style=f"history_file {rows}", delta=back)


@pytest.mark.scene
def test_a_large_dens_run_restarts_from_its_histc(tmp_path):
    """The _histc of a large_dens run carries N1 (its last column): the run restarted from
    its last _coordNNNN and _NNNN_histc (guide 2.5) starts from the stress it ended with; a
    _histc without N1 is refused, naming why. As dp3D 3.6, the run also writes
    _coordNNNN_voronoi_dens beside its last _coord, the densities of that _coord's packing
    (those of 'dp3d-lmp voronoi' on it, to its 12 digits), its _coord files hold the local
    densities (their 'density' column), and its log counts the tessellations."""
    import shutil
    import subprocess

    from conftest import BIN, read_rows

    _large_dens_case(tmp_path, None, extra=(
        ("density>=0.6700E+00", "density>=0.6600E+00"),
        ("# density= epsilon= pressure= aoR= time= timestep= none end\nnone",
         "# density= epsilon= pressure= aoR= time= timestep= none end\nend")))
    case = tmp_path / "ld"
    run = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=900)
    assert run.returncode == 0, run.stdout + run.stderr
    out = case / "output"
    last = sorted(p for p in out.glob("_coord*") if p.name[6:].isdigit())[-1]
    histc = out / f"_{last.name[6:]}_histc"
    head = histc.read_text().splitlines()[1].split()      # dp3D's columns, then ours
    assert head[-1] == "N1(N)" and "C31_N1" in head
    written = (out / f"{last.name}_voronoi_dens").read_text()
    rows = written.splitlines()
    assert all(re.fullmatch(r" *\d+  0\.\d{12}E[+-]\d\d", r) for r in rows)   # dp3D's layout
    check = tmp_path / "check"
    check.mkdir()
    shutil.copy(last, check / last.name)
    shutil.copy(case / "input_dp3D", check / "input_dp3D")      # its periodicity
    subprocess.run([str(BIN / "dp3d-lmp"), "voronoi", str(check / last.name)], check=True,
                   capture_output=True)
    ours = [float(r.split()[1]) for r in rows]
    fresh = [float(r.split()[1]) for r in
             (check / f"{last.name}_voronoi_dens").read_text().splitlines()]
    assert ours == pytest.approx(fresh, rel=1e-8)
    coord_rows = last.read_text().splitlines()
    column = coord_rows[2].split().index("density")
    listed = [float(r.split()[column]) for r in coord_rows[3:3 + len(ours)]]
    assert listed == pytest.approx(ours, abs=5e-5)          # its 4 digits
    log = (out / "log").read_text()
    assert int(log.split("Number of calls to get_density_voronoi: ")[1].split()[0]) >= 2
    again = tmp_path / "again"
    again.mkdir()
    shutil.copy(last, again / "restart")
    shutil.copy(histc, again / "restart_histc")
    shutil.copy(case / "gas200_voronoi_dens", again / "restart_voronoi_dens")   # rho0
    text = (case / "input_dp3D").read_text().replace("\ngas200\n", "\nrestart\n")
    (again / "input_dp3D").write_text(text.replace("density>=0.6600E+00", "timestep>=10"))
    rerun = subprocess.run([str(BIN / "dp3d-lmp"), str(again)], capture_output=True,
                           text=True, timeout=900)
    assert rerun.returncode == 0, rerun.stdout + rerun.stderr
    end, start = read_rows(out / "tstress")[-1], read_rows(again / "output" / "tstress")[0]
    for k in ("sig_xx", "sig_yy", "sig_zz"):     # positions of 12 digits
        assert start[k] == pytest.approx(end[k], rel=1e-6, abs=1e-9 * abs(end["sig_zz"])), k
    # without N1 (a _histc of a run without large_dens, or an older one): refused
    lines = histc.read_text().splitlines()
    (again / "restart_histc").write_text("\n".join(
        " ".join(ln.split()[:-1]) for ln in lines) + "\n")
    refused = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(again)],
                             capture_output=True, text=True, timeout=120)
    assert refused.returncode == 1 and "has no N1(N) column" in refused.stderr


@pytest.mark.parametrize("limit", ["n1", "n"])
def test_an_unloading_bond_slides_at_mu_n1_as_dp3d_does(tmp_path, limit):
    """Below delta_1 an unbroken bond's friction is limited by mu N1, its largest plastic
    force, in compression and in tension alike (dp3D 3.6, measured on the release's
    large_dens case: every contact's |T| <= 0.300 |N1| to 4 digits, most above mu |N|,
    docs/contact_laws.md); 'large_dens_friction n' keeps eq. (4)'s mu N. Coulomb friction
    (always sliding): particle 2 slides along y, |T| is the limit itself."""
    mu = 0.3
    style = "" if limit == "n1" else "large_dens_friction n"
    lmp = two_particles(tmp_path, style=style, friction=f" coulomb {mu!r}")
    d1 = 8e-7
    for delta in (2e-7, 4e-7, d1):
        n1 = force_at(lmp, delta)
    k = bond_stiffness(d1)
    lmp.command("velocity all set 0 0 0")
    lmp.command("set atom 2 vy 1e-3")
    for delta, n in ((d1 - 0.5 * n1 / k, 0.5 * n1), (d1 - 1.5 * n1 / k, -0.5 * n1)):
        assert force_at(lmp, delta) == pytest.approx(n, rel=1e-6)   # eq. (19)
        t = abs(lmp.numpy.extract_atom("f")[0][1])
        assert t == pytest.approx(mu * (n1 if limit == "n1" else max(n, 0.0)), rel=1e-6,
                                  abs=1e-12 * n1)
    lmp.close()


def _pair_style(tmp_path, name: str = "t", *options: str) -> str:
    """The pair_style line of _large_dens_case's translation (name 't'), or of the same case
    translated again into tmp_path/name with dp3d-lmp's options."""
    import subprocess

    from conftest import BIN

    if options:
        out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(tmp_path / "ld"), "-o",
                              str(tmp_path / name), *options], capture_output=True, text=True)
        assert out.returncode == 0, out.stdout + out.stderr
    return next(x for x in (tmp_path / name / "case.lmp").read_text().splitlines()
                if x.startswith("pair_style"))


@pytest.mark.scene
def test_the_friction_limit_option_reaches_the_pair_style(tmp_path):
    """--large-dens-friction n writes 'large_dens_friction n'; the default (dp3D's mu N1)
    writes nothing: it is the pair's own default."""
    out = _large_dens_case(tmp_path, TEST_COEFFICIENTS,
                           extra=(("frict(1,1)=0.", "frict(1,1)=0.3"),))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "large_dens_friction" not in _pair_style(tmp_path)
    assert " large_dens_friction n" in _pair_style(tmp_path, "n", "--large-dens-friction", "n")


@pytest.mark.scene
def test_under_large_dens_the_slip_is_whole_by_default(tmp_path):
    """Under large_dens delta_t keeps the whole slip by default, as dp3D 3.6 (with the bonds'
    mu N1, guide 2.7's unloading and reloading follow dp3D's: docs/dp3d_laws_side_by_side.md);
    --tangential-slip elastic cuts it back."""
    out = _large_dens_case(tmp_path, TEST_COEFFICIENTS,
                           extra=(("frict(1,1)=0.", "frict(1,1)=0.3"),))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "by default (--damping dp3d --mass-scaling dp3d --tangential-slip whole" in out.stdout
    assert " slip whole" in _pair_style(tmp_path)
    assert " slip " not in _pair_style(tmp_path, "e", "--tangential-slip", "elastic")
