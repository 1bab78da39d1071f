"""The stiffness bond model (guide 2.12-2.14, eqs. 35-37, 30 and 42; laws/bond_stiffness.h)
on two spheres against the equations, and on the periodic chains of
benchmarks/dp3d_bond_laws.py through dp3d-lmp against the equations and the figures dp3D
3.6 gave on the same chains (dp3D_seq of the public release, 2026-12-25, kept here as data).
"""

import math
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import numpy as np
import pytest
from conftest import load_benchmark, read_rows

from dp3d_lmp.translators.bonds import mixed_stiffness

from scenes import sphere_scene

R = 1.0e-4                  # m
RSTAR = R / 2
KN, KT = 1.0e9, 5.0e8       # Pa
DELTA0 = 0.01 * R           # the overlap when bonded
SECTION = math.pi * (2 * RSTAR) ** 2
CHAINS = load_benchmark("dp3d_bond_laws")


def _bonded_pair(tmp_path: Path, x2: float, coeff: str = f"{KN!r} {KT!r} 1e30 1e30 0.5 0",
                 fixes: tuple[str, ...] = (), bonded: bool = True, flag: int = 1):
    """Two spheres of radius R, the second at x2, bonded (flag 1) at the overlap DELTA0, or
    broken (flag 2), or not bonded; the pair's forces set ('run 0')."""
    history = tmp_path / "bond.si"
    history.write_text(f"1 2 0 0 0 0 {flag} 0 {DELTA0!r} 0 0 0 0\n" if bonded else "")
    return sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, x2, 0.0, 0.0, 2 * R)],
                        [f"pair_coeff 1 1 stiffness {coeff}"],
                        pair_style=f"dp3d bond_reach 0.1 history_file {history}",
                        after=["timestep 1e-6", "compute s all dp3d/state", *fixes,
                               "thermo_style custom step c_s[14]"])


@pytest.mark.parametrize("gap", [-0.004 * R, 0.003 * R, 0.05 * R])    # pulled, pushed, apart
def test_bond_normal_force_of_eq_35(tmp_path, gap):
    """N = 2 K_N R* (delta - delta_0), pulling as well as pushing, also once the spheres are
    apart (within bond_reach): to 1e-12."""
    x2 = 2 * R - DELTA0 - gap
    lmp = _bonded_pair(tmp_path, x2)
    f = lmp.numpy.extract_atom("f")[:2].copy()
    lmp.close()
    n_repulsive = 2 * KN * RSTAR * (2 * R - x2 - DELTA0)
    assert f[0][0] == pytest.approx(-n_repulsive, rel=1e-12)    # on 1, along -x when pushed
    assert f[1][0] == pytest.approx(n_repulsive, rel=1e-12)


def test_unbonded_and_broken_contacts_push_only(tmp_path):
    """A contact never bonded is the same spring from zero overlap; a broken bond pushes
    from delta_0 and pulls never (dp3D 3.6, measured on chains)."""
    x2 = 2 * R - 0.5 * DELTA0
    lmp = _bonded_pair(tmp_path, x2, bonded=False)
    assert lmp.numpy.extract_atom("f")[0][0] == pytest.approx(-2 * KN * RSTAR * 0.5 * DELTA0,
                                                              rel=1e-12)
    lmp.close()
    for x2, expected in ((2 * R - 1.5 * DELTA0, 2 * KN * RSTAR * 0.5 * DELTA0),
                         (2 * R - 0.5 * DELTA0, 0.0)):
        lmp = _bonded_pair(tmp_path, x2, flag=2)
        assert lmp.numpy.extract_atom("f")[0][0] == pytest.approx(-expected, rel=1e-12,
                                                                  abs=1e-30)
        lmp.close()


def _moving(tmp_path: Path, v: tuple[float, float, float], w: tuple[float, float, float],
            steps: int, coeff: str = f"{KN!r} {KT!r} 1e30 1e30 0.5 0", x2: float = 2 * R - DELTA0):
    """Sphere 1 held, sphere 2 moved at velocity v and turned at angular velocity w about
    its own centre for `steps` steps of 1e-6 s; returns the force and torque on 1."""
    lmp = _bonded_pair(tmp_path, x2, coeff, fixes=(
        "group one id 1", "group two id 2",
        "fix hold one move linear 0 0 0",
        f"fix drive two move linear {v[0]!r} {v[1]!r} {v[2]!r}",
        "velocity two set 0 0 0", "run 0", f"set atom 2 omega {w[0]!r} {w[1]!r} {w[2]!r}"))
    # fix move holds the velocity; the angular velocity stays as set: no torque is integrated
    lmp.command(f"run {steps}")
    f = lmp.numpy.extract_atom("f")[0].copy()
    t = lmp.numpy.extract_atom("torque")[0].copy()
    bonds = lmp.numpy.extract_compute("s", 0, 1)[13]     # [14]: the bonds that hold
    x = lmp.numpy.extract_atom("x")[:2].copy()
    lmp.close()
    n = (x[0] - x[1]) / np.linalg.norm(x[0] - x[1])
    tangential = f - (f @ n) * n
    return f, t, bonds, tangential


def test_tangential_spring_of_eq_35(tmp_path):
    """Sphere 2 slid along y by u_t: T on 1 = 2 K_T R* u_t along +y, with no Coulomb limit
    on a bond (its N is 0 here), and the torque of T about z on 1: (R - delta/2) T."""
    v, steps, dt = 1.0e-3, 100, 1.0e-6
    f, t, bonds, _ = _moving(tmp_path, (0.0, v, 0.0), (0.0, 0.0, 0.0), steps)
    u_t = v * steps * dt
    # the tangent plane turns a little as 2 moves: T to 1e-6 of eq. (35)
    assert f[1] == pytest.approx(2 * KT * RSTAR * u_t, rel=1e-5)
    assert t[2] == pytest.approx((R - DELTA0 / 2) * f[1], rel=1e-3)
    assert bonds == 1


def test_twisting_moment_of_eq_36(tmp_path):
    """Sphere 2 turned about the bond's axis by theta_N: M_N = 4 K_T R*^3 theta_N on 1 (eq.
    36 opposes the relative rotation theta = omega_1 - omega_2), no force."""
    w, steps, dt = 10.0, 100, 1.0e-6
    f, t, _, _ = _moving(tmp_path, (0.0, 0.0, 0.0), (w, 0.0, 0.0), steps)
    theta = w * steps * dt
    assert t[0] == pytest.approx(4 * KT * RSTAR ** 3 * theta, rel=1e-9)
    assert abs(f[1]) < 1e-12 and abs(f[2]) < 1e-12


def test_bending_moment_of_eq_37(tmp_path):
    """Sphere 2 turned about z by theta_T, with K_T negligible (no tangential spring): M_T =
    2 K_N R*^3 theta_T on 1 about z."""
    w, steps, dt = 10.0, 100, 1.0e-6
    f, t, _, _ = _moving(tmp_path, (0.0, 0.0, 0.0), (0.0, 0.0, w), steps,
                      coeff=f"{KN!r} 1e-6 1e30 1e30 0.5 0")
    theta = w * steps * dt
    assert t[2] == pytest.approx(2 * KN * RSTAR ** 3 * theta, rel=1e-6)


@pytest.mark.parametrize("rankine", [0, 1])
def test_bond_breaks_in_tension_at_sig_n(tmp_path, rankine):
    """Pulled apart at 1 mm/s: the bond holds while N / (pi (2 R*)^2) < sig_N (eq. 30, and
    Rankine's eq. 42 without shear), breaks after; broken and apart, no force."""
    sig_n, v, dt = 1.0e6, 1.0e-3, 1.0e-6
    u_break = sig_n * SECTION / (2 * KN * RSTAR)       # the stretch at sig_N
    steps_break = u_break / (v * dt)
    coeff = f"{KN!r} {KT!r} {sig_n!r} 1e30 0.5 {rankine}"
    for steps, held in ((int(steps_break) - 1, 1), (int(steps_break) + 2, 0)):
        f, _, bonds, _ = _moving(tmp_path, (v, 0.0, 0.0), (0.0, 0.0, 0.0), steps, coeff)
        assert bonds == held
        if not held:
            assert f[0] == 0.0


def test_bond_breaks_in_shear_at_sig_t(tmp_path):
    """Slid sideways: it breaks once |T| / (pi (2 R*)^2) reaches sig_T (eq. 30); then T
    starts again from zero, up to mu N (dp3D 3.6: the broken bonds of the chain)."""
    sig_t, v, dt = 1.0e6, 1.0e-3, 1.0e-6
    steps_break = sig_t * SECTION / (2 * KT * RSTAR) / (v * dt)
    coeff = f"{KN!r} {KT!r} 1e30 {sig_t!r} 0.5 0"
    x2 = 2 * R - 2 * DELTA0       # pushed by DELTA0 past delta_0: N = 2 K_N R* DELTA0
    for steps, held in ((int(steps_break) - 1, 1), (int(steps_break) + 3, 0)):
        _, _, bonds, tangential = _moving(tmp_path, (0.0, v, 0.0), (0.0, 0.0, 0.0), steps,
                                          coeff, x2=x2)
        assert bonds == held
    # broken a few steps ago: T from the slip since the break alone, far below mu N
    assert 0.0 < np.linalg.norm(tangential) <= 2 * KT * RSTAR * 4 * v * dt
    assert np.linalg.norm(tangential) < 0.01 * 0.5 * 2 * KN * RSTAR * DELTA0


def test_rankine_breaks_at_eq_42_under_compression_and_shear(tmp_path):
    """Pushed and slid: Rankine's (sigma_N + sqrt(sigma_N^2 + 4 sigma_T^2)) / 2, sigma_N < 0
    in compression, reaches sig_N before sigma_T reaches sig_T (eq. 42 as dp3D 3.6 signs
    it: its diagonal chain breaks at eq. 42's strain to 2e-3, benchmarks/dp3d_bond_laws.py)."""
    sig_n, v, dt = 0.5e6, 1.0e-3, 1.0e-6
    n = 2 * KN * RSTAR * DELTA0
    sn = -n / SECTION
    st = math.sqrt(sig_n ** 2 - sig_n * sn)        # eq. (42) = sig_N
    steps_break = st * SECTION / (2 * KT * RSTAR) / (v * dt)
    coeff = f"{KN!r} {KT!r} {sig_n!r} 1e30 0.5 1"
    for steps, held in ((int(steps_break) - 1, 1), (int(steps_break) + 2, 0)):
        _, _, bonds, _ = _moving(tmp_path, (0.0, v, 0.0), (0.0, 0.0, 0.0), steps, coeff,
                              x2=2 * R - 2 * DELTA0)
        assert bonds == held


def test_pair_stiffness_in_series():
    """K of materials 1 and 2, 2 K1 K2 / (K1 + K2): dp3D 3.6's chain of materials 1 and 2
    (K_N 1e9 and 2e9) pulled, N over 2 (1e9) R* u_n = 1.33324 on its _histc (four digits)."""
    assert mixed_stiffness(1e9, 2e9) / 1e9 == pytest.approx(1.33324, rel=1e-4)


# ---------------------------------------------------------------- chains through dp3d-lmp
# dp3D 3.6's stresses over eq. (35)'s on the same chains (first, middle, last output), and
# the strain at which their bonds broke (fract_bonds, at fixed_dt = 5e-4 s): dp3D_seq,
# benchmarks/dp3d_bond_laws.py, 2026-12-25
DP3D_CHAINS = {
    "x, K_N 1e9 K_T 5e8": (1.0000, 0.9997, 1.0000),
    "x, materials 1 2": (1.0001, 1.0001, 0.9999),
    "diagonal": (1.0003, 1.0000, 0.9999),
}
DP3D_BREAK_STRAIN = {"diagonal, sig_T 0.05 MPa": -3.310e-4, "diagonal, Rankine 0.02 MPa": -3.195e-4}


@pytest.mark.parametrize("name", [*DP3D_CHAINS, *DP3D_BREAK_STRAIN])
def test_chain_follows_eq_35_as_dp3d(tmp_path, name):
    """The chain's sigma_xx (and sigma_yy on the diagonal) over eq. (35)'s at every output
    before the bonds break, to 1e-3 (dp3D: DP3D_CHAINS, within 3e-4; ours at its equal-force
    equilibrium, 0.9995 of the affine field's); the bonds break where eq. (30) or (42) says
    (dp3D's to 1e-3 of the affine field's strain)."""
    case = CHAINS.CASES[name]
    run = CHAINS.run_case(tmp_path / "chain", case, None)
    t = run["tstress"]
    broke = CHAINS.break_strain(run)
    rows = [r for r in range(1, len(t["epsx"])) if broke is None or t["epsx"][r] > broke]
    assert len(rows) >= 5
    for r in rows:
        sxx, syy = CHAINS.law_stresses(case, t["epsx"][r])
        assert t["sigxx"][r] * 1e6 == pytest.approx(sxx, rel=1e-3)
        if case["shape"] == "diagonal":
            assert t["sigyy"][r] * 1e6 == pytest.approx(syy, rel=2e-3)
    # tstress C31-C39: the unbonded contact's, the bonds' and the broken bonds' parts of the
    # stress, as dp3D 3.6 splits it, adding up to C11 (at the equal-force equilibrium the
    # unbonded contact's share is its branch over the ring's, t / (3 s + t); dp3D's chain,
    # affine: 0.2689, t^2 / (3 s^2 + t^2))
    rows = read_rows(tmp_path / "chain" / "output" / "tstress")
    for r in rows[1:]:
        parts = (r["C31sigxx_0"], r["C34sigxx_1"], r["C37sigxx_2"])
        assert sum(parts) == pytest.approx(r["C11sigxx"], rel=2e-3)
    if name == "x, K_N 1e9 K_T 5e8":
        # C8elast_energy: dp3D 3.6's sum of 1/2 k u^2 (its 'mJ' is 1e-6 J: its chain, 0.02987
        # at 2.009e-3), here at the equilibrium each contact's u = Delta L / 4
        last = rows[-1]
        shortening = (3 * CHAINS.BONDED + CHAINS.TOUCHING) * 1e-3 * (1 - math.exp(last["C2epsx"]))
        energy = 4 * 0.5 * (2 * KN * RSTAR) * (shortening / 4) ** 2
        assert last["C8elast_energy(mJ)"] * 1e-6 == pytest.approx(energy, rel=3e-3)
        share = CHAINS.TOUCHING / (3 * CHAINS.BONDED + CHAINS.TOUCHING)
        assert rows[-1]["C31sigxx_0"] / rows[-1]["C11sigxx"] == pytest.approx(share, rel=2e-3)
        assert rows[-1]["C37sigxx_2"] == 0.0
    if name in DP3D_BREAK_STRAIN:        # all broken, still pushed: their part is _2
        assert rows[-1]["C34sigxx_1"] == 0.0 and rows[-1]["C37sigxx_2"] < 0.0
    if name in DP3D_BREAK_STRAIN:
        # dp3D's chain stays on the affine field and breaks where eq. (30) or (42) says for
        # it; ours relaxes to the equal-force equilibrium, whose bonds shorten faster by
        # (3 s + t) / (4 s) = 1.013, and breaks within the output (5e-5) after that strain
        affine = CHAINS.law_break_strain(case)
        assert DP3D_BREAK_STRAIN[name] == pytest.approx(affine, rel=1e-3)
        law = affine / CHAINS.equilibrium_factor()
        assert law - 5.0e-5 <= broke <= law
        cstatus = read_rows(tmp_path / "chain" / "output" / "cstatus")
        assert cstatus[0]["C17bonded"] == 3 and cstatus[-1]["C17bonded"] == 0
        assert cstatus[-1]["C19broken_bond"] == 3     # still pushed: in contact
        # rupt: the breaks by mode (Rankine's counted in tension, as dp3D's fract_bonds
        # says), and four clusters of one sphere left
        rupt = read_rows(tmp_path / "chain" / "output" / "rupt")
        assert (rupt[0]["C5bonds"], rupt[0]["C8nclust"], rupt[0]["C9nmax1"]) == (3, 1, 4)
        tension, shear = (3, 0) if case.get("rankine") else (0, 3)
        assert (rupt[-1]["C5bonds"], rupt[-1]["C6Nrupt"], rupt[-1]["C7Trupt"]) == (0, tension,
                                                                                  shear)
        assert (rupt[-1]["C8nclust"], rupt[-1]["C9nmax1"], rupt[-1]["C10nmax2"]) == (4, 1, 1)
        assert rupt[-1]["C11npercluster"] == 1.0
        # fract_bonds: one row per bond, its mode and the strength it reached (MPa), at a
        # step where the strain is eq. (30)'s or (42)'s (dt 5e-4 s at 1e-3 /s: 5e-7 a step)
        breaks = read_rows(tmp_path / "chain" / "output" / "fract_bonds")
        assert [(int(b["C6i"]), int(b["C7j"])) for b in breaks] == [(1, 2), (2, 3), (3, 4)]
        strength = case["sig_n"] if case.get("rankine") else case["sig_t"]
        for b in breaks:
            assert b["C8mode"] == ("tension" if case.get("rankine") else "shear")
            assert b["C10sigrbond(MPa)"] == pytest.approx(strength * 1e-6, rel=1e-9)
            assert b["C5istep"] * 5.0e-7 == pytest.approx(-law, rel=3e-3)
            assert b["C9aoRpmean"] == pytest.approx(1.0)


# ---------------------------------------------------------------- what this version runs
def _chain_case(tmp_path: Path, edits: list[tuple[str, str]] = (), name: str = "case",
                objects: bool = False, bonds: tuple[tuple[int, int], ...] = ((1, 2), (2, 3),
                                                                             (3, 4))):
    """The x chain of benchmarks/dp3d_bond_laws.py, its input_dp3D edited (old, new)."""
    from dp3d_lmp.case_io import translate_case
    from dp3d_lmp.translators.coordfile import CoordObject, ObjectKind

    case = CHAINS.CASES["x, K_N 1e9 K_T 5e8"]
    folder = tmp_path / name
    box, spheres = CHAINS.geometry(case)
    folder.mkdir(parents=True)
    coord = CHAINS.CoordFile(box=box, particles=tuple(CHAINS.Particle(m, "cu", x, y, 0.0,
                                                                      CHAINS.R)
                                                      for m, x, y in spheres),
                             bonds=bonds, bond_type="geom",
                             objects=(CoordObject(0, ObjectKind.PLANE, (0.0, 0.0, 1.0, 0.15)),)
                             if objects else ())
    (folder / "chain4").write_text(CHAINS.format_coord(CHAINS.in_millimetres(coord, "mm")))
    text = CHAINS.input_text(case)
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new)
    (folder / "input_dp3D").write_text(text)
    return translate_case(folder)


def test_a_bonded_chain_translates_to_the_stiffness_law(tmp_path):
    t = _chain_case(tmp_path)
    # material 1 is atom type 2
    assert ("pair_coeff 2 2 stiffness 1.0000000000e+09 5.0000000000e+08 1.0000000000e+30 "
            "1.0000000000e+30 1.0000000000e+00 0\n") in t.case_lmp
    assert "bond_reach 0.1" in t.case_lmp and "history_file" in t.case_lmp
    rows = [r.split() for r in t.extra_files["contact_history.si"].splitlines()[1:]]
    assert [(int(r[0]), int(r[1]), r[6]) for r in rows] == [(1, 2, "1"), (2, 3, "1"),
                                                             (3, 4, "1")]
    # delta_0: the overlap of the coordinate file, 0.01 mm
    assert [float(r[8]) for r in rows] == pytest.approx([1.0e-5] * 3, rel=1e-9)


@pytest.mark.parametrize("edits, error, said", [
    ([("\nstiffness\n", "\nlarge_bonds_full\n")], "NotSupportedYet",
     "large_bonds_full .*f_N of eq. \\(25\\).*f_T"),
    ([("# bond key words:\nstiffness\n", "")], "NotSupportedYet", "bonds without 'stiffness'"),
    ([("\nstiffness\n", "\nstiffness\nbeam\n")], "NotSupportedYet", "beam"),
    ([("elasto_plasticity\n", "jamming\n")], "NotSupportedYet",
     "bonds in the jamming mode"),
    ([("K_T(1)=5.0000E+08", "K_T(1)=5.0000E+08\n"
       "______________________________________________________________________\n"
       "# elastic parameters (Pa for stress):\nE(1)=1.0E+11")], "Dp3dInputError",
     "refuses a material with both K_N and E"),
    ([("K_T(1)=5.0000E+08", "K_T(1)=0.0")], "Dp3dInputError", r"K_T\(1\) must be > 0"),
    ([("sig_T(1,1)=1.0000E+30", "")], "Dp3dInputError", r"sig_T\(1,1\) is needed"),
    ([("adhes(1,1)=0.0000E+00", "adhes(1,1)=0.1")], "NotSupportedYet", "adhesion"),
    # dp3D 3.6 stops on the first: "The fracture criterion part_hydrostatic does not use
    # any bond strength in shear"
    ([("\nstiffness\n", "\nstiffness\npart_hydrostatic\n")], "Dp3dInputError",
     "does not use any bond strength in shear"),
    ([("\nstiffness\n", "\nstiffness\npart_hydrostatic\nRankine\n"),
      ("sig_T(1,1)=1.0000E+30", "sig_T(1,1)=0.")], "NotSupportedYet", "Rankine with part_hydro"),
    ([("\nstiffness\n", "\nstiffness\npart_hydrostatic\n"),
      ("sig_T(1,1)=1.0000E+30", "sig_T(1,1)=0."), ("sig_N(1,1)=1.0000E+30", "sig_N(1,1)=0.")],
     "Dp3dInputError", r"sig_N\(1,1\) must be > 0"),
])
def test_what_bonds_do_not_run_yet_is_refused(tmp_path, edits, error, said):
    from dp3d_lmp.translators import errors

    with pytest.raises(getattr(errors, error), match=said):
        _chain_case(tmp_path, edits)


def test_i_range_bonds_run_as_geom_bonds(tmp_path):
    """A coordinate file whose bonds are 'i_range' (the release's thermal_dilatation): dp3D
    3.6 runs the stiffness model on them as on geom bonds (byte-identical tstress on this
    chain, measured), and so does the translation; Coble stays refused (dp3D: "geom option
    in input_dp3D but Coble bonds in coordinate file", with the stiffness model alone)."""
    chain = tmp_path / "case" / "chain4"
    t = _chain_case(tmp_path)
    geom_lmp = t.case_lmp
    chain.write_text(chain.read_text().replace(" geom\n", " i_range\n"))
    from dp3d_lmp.case_io import translate_case

    assert " i_range\n" in chain.read_text()
    i_range_lmp = translate_case(tmp_path / "case").case_lmp
    assert i_range_lmp.split("\n", 1)[1] == geom_lmp.split("\n", 1)[1]


def test_an_object_needs_its_bond_stiffness(tmp_path):
    """A plane of material 0 pushes with the stiffness model too: it needs K_N(0), K_T(0)."""
    from dp3d_lmp.translators.errors import Dp3dInputError

    with pytest.raises(Dp3dInputError, match=r"K_N\(0\) must be > 0"):
        _chain_case(tmp_path, objects=True)


def test_bonds_with_planes_pull_as_springs_in_series(tmp_path):
    """Two bonded spheres, each bonded to a plane too (bonds i-j with j the plane's number,
    as the release's buckling bar has them), the planes pulled apart: in equilibrium the
    planes' force is that of the three springs in series (walls 2 K R from their delta_0,
    K mixed with the plane's; the bond 2 K R/2), to 3e-3 (dp3D 3.6's wall bonds follow eq.
    35 to its four digits, benchmarks/dp3d_bond_laws.py; its spheres stay on the affine
    field, ours relax to equilibrium)."""
    import subprocess
    import sys

    folder = tmp_path / "glued"
    CHAINS.write_walls(folder, 3e9, glued=True)
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder), "--damping",
                    "dp3d"], check=True, capture_output=True)
    rows = read_rows(folder / "output" / "object")
    assert len(rows) > 10
    for r in rows[len(rows) // 2:]:
        assert -r["1forcex(N)"] == pytest.approx(CHAINS.glued_force(3e9, r["epsx"]), rel=3e-3)
        assert r["2forcex(N)"] == pytest.approx(-r["1forcex(N)"], rel=1e-6)
    assert rows[-1]["1forcex(N)"] < 0.0       # pulled: the planes hold the spheres
    # the elastic energy (tstress C8, 1e-6 J as dp3D 3.6 writes it, walls included: dp3D's
    # 0.01940 is the sum of its three springs'): here 1/2 F^2 (2 / k_wall + 1 / k_bond)
    last = read_rows(folder / "output" / "tstress")[-1]
    force = CHAINS.glued_force(3e9, last["C2epsx"])
    k_wall, k_bond = 2 * 1.5e9 * R, 2 * KN * RSTAR
    energy = 0.5 * force ** 2 * (2 / k_wall + 1 / k_bond)
    assert last["C8elast_energy(mJ)"] * 1e-6 == pytest.approx(energy, rel=3e-3)


def test_coble_bonds_are_refused_as_dp3d_refuses_them(tmp_path):
    """dp3D 3.6 stops on stiffness bonds not marked geom in the coordinate file ("geom
    option in input_dp3D but Coble bonds in coordinate file", measured): so do we."""
    from dp3d_lmp.translators.errors import Dp3dInputError

    folder = tmp_path / "coble"
    _chain_case(tmp_path, name="coble")
    coord = folder / "chain4"
    coord.write_text(coord.read_text().replace(" geom", " Coble"))
    from dp3d_lmp.case_io import translate_case

    with pytest.raises(Dp3dInputError, match="takes 'geom' bonds"):
        translate_case(folder)


@pytest.mark.parametrize("k_wall", [1e9, 3e9])
def test_bonded_spheres_between_planes(tmp_path, k_wall):
    """Two bonded spheres pressed by two planes: the bond's N = 2 K R* u_n and the walls'
    unbonded springs 2 K R delta, K = 2 K0 K1 / (K0 + K1) (dp3D 3.6 on the same case: 1.0000
    on every contact, and 1.5001 for K0 = 3 K1), to 1e-6 in the _histc; zave's a/(2R*) is 1
    and cstatus counts one bond and two hertzian contacts, as dp3D's."""
    import subprocess
    import sys

    folder = tmp_path / "walls"
    CHAINS.write_walls(folder, k_wall)
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder), "--damping",
                    "dp3d"], check=True, capture_output=True)
    ratios, a_ratio = CHAINS.walls_ratios(folder / "output", k_wall)
    assert ratios == pytest.approx([1.0, 1.0, 1.0], rel=1e-6)
    assert a_ratio == pytest.approx(1.0, rel=1e-4)
    last = read_rows(folder / "output" / "cstatus")[-1]
    assert (last["C5kn1"], last["C06hertzian"], last["C17bonded"]) == (3, 2, 1)
    histc = sorted((folder / "output").glob("_*_histc"))[-1].read_text().splitlines()
    bond = next(w.split() for w in histc[2:] if "bonded" in w)
    assert float(bond[18]) == pytest.approx(0.01, rel=1e-9)       # C19_hinit (mm)
    assert bond[15] == "1"                                         # C16_clust
    assert float(bond[28]) == pytest.approx(1e30, rel=1e-6)        # C29: sig_N (Pa)


@pytest.mark.parametrize("name", ["diagonal", "lattice"])
def test_bonds_restart_from_their_coord_and_histc(tmp_path, name):
    """A bonded scene restarted from its last _coord and _histc (guide 2.5): the diagonal
    chain run to 1e-3 of strain, and the lattice of tests/test_mpi.py pulled until a plane
    of its bonds has broken (192 bonds, 148 left). The restart's first stresses are those it
    stopped at, to 1e-6, its bonds held or broken as they were (the _coord lists those that
    hold, as dp3D's does; the _histc the broken ones). (A scene whose bonds have all broken
    restarts in neither code: dp3D 3.6 stops, "felast_mean=0.")"""
    import shutil
    import subprocess
    import sys

    from test_mpi import write_bonded_lattice

    first = tmp_path / "first"
    if name == "lattice":
        write_bonded_lattice(first)
        end, again = "epsilon>=2.6000E-03", "epsilon>=1.0000E-04"
    else:
        first.mkdir()
        case = dict(CHAINS.CASES[name], strain=-1e-3)
        box, spheres = CHAINS.geometry(case)
        coord = CHAINS.CoordFile(box=box, particles=tuple(
            CHAINS.Particle(m, "cu", x, y, 0.0, CHAINS.R) for m, x, y in spheres),
            bonds=((1, 2), (2, 3), (3, 4)), bond_type="geom")
        (first / "chain4").write_text(CHAINS.format_coord(CHAINS.in_millimetres(coord, "mm")))
        (first / "input_dp3D").write_text(CHAINS.input_text(case))
        end, again = "epsilon>=1.0000E-03", "epsilon>=2.0000E-04"
    text = (first / "input_dp3D").read_text().replace(
        "# writing contact history files:\nnone", "# writing contact history files:\nend")
    assert end in text
    (first / "input_dp3D").write_text(text)
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(first)], check=True,
                   capture_output=True)
    out = first / "output"
    coord_file = sorted(out.glob("_coord[0-9][0-9][0-9][0-9]"))[-1]
    histc = out / f"_{coord_file.name[6:]}_histc"
    second = tmp_path / "second"
    second.mkdir()
    shutil.copy(coord_file, second / "restart")
    shutil.copy(histc, second / "restart_histc")
    (second / "input_dp3D").write_text(
        text.replace("# coordinate file:\nchain4", "# coordinate file:\nrestart")
        .replace(end, again))
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(second)], check=True,
                   capture_output=True)
    before = read_rows(out / "tstress")[-1]
    after = read_rows(second / "output" / "tstress")
    scale = max(abs(before[k]) for k in ("sig_xx", "sig_yy", "sig_zz"))
    for k in ("sig_xx", "sig_yy", "sig_zz", "sig_xy"):
        assert after[0][k] == pytest.approx(before[k], rel=1e-6, abs=1e-6 * scale)
    c_before = read_rows(out / "cstatus")[-1]
    c_after = read_rows(second / "output" / "cstatus")[0]
    for k in ("C17bonded", "C19broken_bond", "C06hertzian"):
        assert c_after[k] == c_before[k]
    held = c_before["C17bonded"]
    assert held == (3 if name == "diagonal" else 148)
    listed = (second / "restart").read_text().split("bonded contacts (i,j):")[1].split()[0]
    assert int(listed) == held


def test_geom_changes_nothing_with_the_stiffness_model(tmp_path):
    """dp3D 3.6 gives byte-identical tstress and fract_bonds with and without geom under the
    stiffness model (the diagonal chains, intact and breaking; measured): the translation is
    the same."""
    plain = _chain_case(tmp_path, name="plain").case_lmp.replace(str(tmp_path / "plain"), "C")
    geom = _chain_case(tmp_path, [("\nstiffness\n", "\nstiffness\ngeom\n")], name="geom")
    assert geom.case_lmp.replace(str(tmp_path / "geom"), "C") == plain


def test_a_bond_with_a_plane_breaks_into_fract_bonds(tmp_path):
    """The glued spheres with weak bonds to their planes (sig_N(0,1) 0.1 MPa): both break in
    tension, and fract_bonds names each with the plane's dp3D number (3 and 4), rupt counts
    them."""
    import subprocess
    import sys

    folder = tmp_path / "glued"
    CHAINS.write_walls(folder, 3e9, glued=True)
    p = folder / "input_dp3D"
    p.write_text(p.read_text().replace("sig_N(0,1)=1.0000E+30", "sig_N(0,1)=1.0000E+05"))
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder), "--damping",
                    "dp3d"], check=True, capture_output=True)
    breaks = read_rows(folder / "output" / "fract_bonds")
    assert sorted((int(b["C6i"]), int(b["C7j"])) for b in breaks) == [(1, 4), (2, 3)]
    assert {b["C8mode"] for b in breaks} == {"tension"}
    assert {b["c13_matj"] for b in breaks} == {0}
    rupt = read_rows(folder / "output" / "rupt")
    assert (rupt[-1]["C5bonds"], rupt[-1]["C6Nrupt"]) == (1, 2)


@pytest.mark.scene
def test_fracture_between_planes_stops_after_the_bond_breaks(tmp_path):
    """fracture= with the loading done by planes (the release's crushing: fracture=0.05,
    dp3D's output 'Starting to look for macroscopic fracture ! on axis 1', 'sample
    fractured, nfailure axis 1'): the glued pair pulled apart, its middle bond at sig_N =
    0.5 MPa, which eq. (30) reaches at a strain of 6.7e-4 (the force of the three springs in
    series over pi (2 R*)^2); once it breaks the load falls to nothing and the run stops
    there, long before epsilon>=2e-3, on the stress of x, the axis the planes load."""
    import subprocess
    import sys

    folder = tmp_path / "glued"
    CHAINS.write_walls(folder, 3e9, glued=True)
    p = folder / "input_dp3D"
    text = p.read_text()
    for old, new in (("sig_N(1,1)=1.0000E+30", "sig_N(1,1)=5.0000E+05"),
                     ("epsilon>=2.0000E-03", "epsilon>=2.0000E-03\nfracture=0.05")):
        assert old in text, old
        text = text.replace(old, new, 1)
    p.write_text(text)
    out = subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder),
                          "--damping", "dp3d"], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    lmp_in = (folder / "output" / "lammps" / "case.lmp").read_text()
    assert "fracture_axis x stress_variables dp3d_sig_xx" in lmp_in
    rows = read_rows(folder / "output" / "tstress")
    peak = max(abs(r["C11sigxx"]) for r in rows)
    # eq. (30): the series force reaches sig_N pi (2 R*)^2 at this strain (to first order)
    break_strain = 5.0e5 * math.pi * (2 * RSTAR) ** 2 / (
        CHAINS.glued_force(3e9, 1e-6) / 1e-6)
    assert break_strain == pytest.approx(6.75e-4, rel=1e-2)
    assert break_strain < rows[-1]["C2epsx"] < 1.5 * break_strain
    assert abs(rows[-1]["C11sigxx"]) <= 0.05 * peak


@pytest.mark.scene
@pytest.mark.parametrize("r2", [CHAINS.R, 0.06])
def test_part_hydrostatic_breaks_a_particle_bonds_at_its_stress(tmp_path, r2):
    """part_hydrostatic with only_bonds (dp3D 3.6's 'particle strength bond model'): the
    ring of four bonded spheres pulled along x breaks when a particle's hydrostatic stress,
    sum N_t (R - delta/2) / (3 V), V = 4/3 pi R^3 / rho, reaches sig_N = 0.3 MPa; all of
    that particle's bonds at once. Equal radii: every particle at 4.254e-3; radii 0.1 and
    0.06 mm: the small ones first, at 3.478e-3, and with them all four bonds. dp3D 3.6 breaks
    the same rings 3 steps later (steps 8512 and 6959 at fixed_dt 5e-4 s, measured
    2026-12-25: benchmarks/dp3d_bond_laws.py); here within 2 steps of the law."""
    import subprocess
    import sys

    folder = tmp_path / "ring"
    CHAINS.write_ring(folder, r2)
    out = subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder)],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "particle_strength v_dp3d_density" in (folder / "output" / "lammps"
                                                  / "case.lmp").read_text()
    steps = CHAINS.ring_break_steps(folder / "output")
    assert len(steps) == 4 and len(set(steps)) == 1
    per_step = CHAINS.RING_RATE * CHAINS.RING_DT
    assert steps[0] * per_step == pytest.approx(CHAINS.ring_break_strain(r2), abs=2 * per_step)
    assert CHAINS.ring_break_strain(r2) == pytest.approx(4.254e-3 if r2 == CHAINS.R
                                                          else 3.478e-3, rel=1e-3)
    # fract_bonds names the particle that broke each bond (the lower if both did) and its
    # centre (micron), as dp3D 3.6 on the same rings: 1 1 2 3 at -286.2, -286.2, -95.41,
    # 95.41; 2 4 2 4 at -75.26, 225.8, -75.26, 225.8
    rows = read_rows(folder / "output" / "fract_bonds")
    expected = ({(1, 2): (1, -286.2), (1, 4): (1, -286.2), (2, 3): (2, -95.41),
                 (3, 4): (3, 95.41)} if r2 == CHAINS.R else
                {(1, 2): (2, -75.26), (1, 4): (4, 225.8), (2, 3): (2, -75.26),
                 (3, 4): (4, 225.8)})
    for r in rows:
        particle, x = expected[(int(r["C6i"]), int(r["C7j"]))]
        assert int(r["C15ijrm"]) == particle
        assert r["C16xrm_micron"] == pytest.approx(x, rel=1e-3)
        assert r["C10sigrbond(MPa)"] == pytest.approx(0.3)


def test_only_bonds_silences_contacts_never_bonded(tmp_path):
    """only_bonds (dp3D 3.6, measured on chains and between planes): a contact never bonded
    carries no force; a broken bond still pushes from delta_0."""
    from scenes import sphere_scene

    for flag, x2, expected in ((0, 2 * R - 0.5 * DELTA0, 0.0),
                               (2, 2 * R - 1.5 * DELTA0, 2 * KN * RSTAR * 0.5 * DELTA0)):
        history = tmp_path / f"bond{flag}.si"
        history.write_text(f"1 2 0 0 0 0 {flag} 0 {DELTA0!r} 0 0 0 0\n" if flag else "")
        lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, x2, 0.0, 0.0, 2 * R)],
                           [f"pair_coeff 1 1 stiffness {KN!r} {KT!r} 1e30 1e30 0.5 0"],
                           pair_style=f"dp3d bond_reach 0.1 only_bonds yes history_file {history}",
                           after=["timestep 1e-6", "run 0"])
        assert lmp.numpy.extract_atom("f")[0][0] == pytest.approx(-expected, rel=1e-12,
                                                                  abs=1e-30)
        lmp.close()


def test_only_bonds_silences_the_planes_not_bonded(tmp_path):
    """only_bonds against objects: the two bonded spheres pressed by the planes they are
    not bonded to feel nothing from them (dp3D 3.6 on the same case: the planes' force 0,
    their contacts' indentation 0 in its _histc); their bond still holds them together."""
    import subprocess
    import sys

    folder = tmp_path / "walls"
    CHAINS.write_walls(folder, 1e9)
    p = folder / "input_dp3D"
    p.write_text(p.read_text().replace("# bond key words:\nstiffness",
                                       "# bond key words:\nstiffness\nonly_bonds"))
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder), "--damping",
                    "dp3d"], check=True, capture_output=True)
    rows = read_rows(folder / "output" / "object")
    assert rows[-1]["epsx"] < -1e-3
    assert len(rows) > 5 and all(r[k] == 0.0 for r in rows for k in r
                                 if "force" in k or k.startswith("f"))
    last = read_rows(folder / "output" / "cstatus")[-1]
    assert last["C17bonded"] == 1


def test_a_bond_apart_holds_through_neighbor_list_builds(tmp_path):
    """A bond whose spheres are apart (the release's thermal_dilatation and Brazilian_test
    packings have a sixth of their bonds so, up to 7.5 % of R_i + R_j) keeps its law after
    LAMMPS rebuilds its neighbor lists: the lists that carry contact history keep it only for
    pairs closer than R_i + R_j at the build, and fix dp3d/bond_reach, which pair dp3d adds,
    widens that to (R_i + R_j)(1 + bond_reach) for the build. The pair, 0.02 R apart and
    bonded at 0.03 R apart, carried along x over 40 skins (a build at every step): it pushes
    with 2 K_N R* 0.01 R at the end (lost, it would give nothing)."""
    from scenes import sphere_scene

    gap, delta0 = 0.02 * R, -0.03 * R
    history = tmp_path / "bond.si"
    history.write_text(f"1 2 0 0 0 0 1 0 {delta0!r} 0 0 0 0\n")
    lmp = sphere_scene([(1, -0.5 * (2 * R + gap), 0.0, 0.0, 2 * R),
                        (1, 0.5 * (2 * R + gap), 0.0, 0.0, 2 * R)],
                       [f"pair_coeff 1 1 stiffness {KN!r} {KT!r} 1e30 1e30 0.5 0"],
                       pair_style=f"dp3d bond_reach 0.1 history_file {history}",
                       half_edge=1e-3,
                       after=["neighbor 1e-6 bin", "neigh_modify delay 0 every 1 check yes",
                              "timestep 1e-6", "fix carry all move linear 1.0 0 0"])
    lmp.command("run 40")
    builds = lmp.extract_global("ntimestep")
    f = lmp.numpy.extract_atom("f")[:2].copy()
    lmp.close()
    assert builds == 40
    push = 2 * KN * RSTAR * (-gap - delta0)          # u_n = delta - delta_0 = 0.01 R
    assert f[0][0] == pytest.approx(-push, rel=1e-9)
    assert f[1][0] == pytest.approx(push, rel=1e-9)


@pytest.mark.scene
@pytest.mark.parametrize("betas, r2, overlap", [((5e-6,), CHAINS.R, 0.05),
                                                ((1e-4, 3e-4), 0.05, 0.01)])
def test_a_heated_bond_expands_as_dp3d(tmp_path, betas, r2, overlap):
    """T_expansion of a stiffness bond (dp3D 3.6, measured on the same free pairs heated from
    100 to 200 degC: its _histc's hinit is delta_0 - d_0 beta (T - T_init) to all its
    digits, 0.049925 mm at 200 degC for beta 5e-6, and with two materials of 1e-3 and 3e-3
    beta their mean, -0.018 mm for d_0 0.14 mm): each _histc's C19_hinit is that law at the
    _coord's temperature (printed to 4 digits: to the shift of 0.05 K), and the pair,
    heated in 0.01 s here, follows it (C4_indent, the bond's u_n, within 1e-2 of the whole
    shift)."""
    import subprocess
    import sys

    folder = tmp_path / "pair"
    CHAINS.write_heated_pair(folder, betas, r2, overlap, duration=0.01)
    out = subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder)],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = CHAINS.heated_references(folder / "output")
    assert len(rows) >= 10 and rows[-1][0] == pytest.approx(200.0)
    beta = sum(betas) / len(betas)
    d0 = CHAINS.R + r2 - overlap
    for temp, hinit, u_n in rows:
        shift = d0 * beta * (temp - CHAINS.HEATED_T_INIT)
        assert hinit == pytest.approx(overlap - shift, abs=d0 * beta * 0.05)
        assert abs(u_n) <= 1e-2 * d0 * beta * 100.0
    tstress = read_rows(folder / "output" / "tstress")
    assert tstress[-1]["C29Temp(C)"] == pytest.approx(200.0)
