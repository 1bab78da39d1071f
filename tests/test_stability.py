"""Hard cases that must stay bounded, or stop early with a diagnosis that names the cause.

Bounded: no NaN, no lost atoms (the driver checks both every 100 steps and stops with a
diagnosis otherwise), finite stresses, and a normalised kinetic energy, eq. (24), below 1
(the gas phase reaches ~1e-2: max(NR) is tiny there) and below 5e-3 on the last rows
(measured up to 1.5e-3: rearrangements make it change by orders of magnitude when the
packing changes at the level of its rounding).
Each case starts from examples/elastic_compaction (200 spheres, R = 50 microm, isostatic
compaction from a gas at 0.30 to 0.67) and changes one thing. Longer variants belong to
benchmarks/.
"""

import dataclasses
import math
import shutil
import subprocess

import numpy as np
import pytest
from conftest import BIN, EXAMPLES, assert_halted_at, read_histc_rows, read_rows

from dp3d_lmp.translators.coordfile import read_coord, write_coord


def run_case(tmp_path, edit, coord=None):
    """Copy the example, edit its input_dp3D (and its gas200 with coord(CoordFile)), run."""
    case = tmp_path / "case"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(edit(p.read_text()))
    if coord is not None:
        write_coord(coord(read_coord(case / "gas200")), case / "gas200", overwrite=True)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    return out.returncode, out.stdout + out.stderr, case


def replace(*pairs):
    def edit(text):
        for a, b in pairs:
            assert a in text, a
            text = text.replace(a, b)
        return text
    return edit


def assert_bounded(case):
    rows = read_rows(case / "output" / "tstress")
    assert len(rows) > 5
    for r in rows:
        assert all(math.isfinite(v) for v in r.values()), r
        assert r["ekin_norm"] < 1.0
    for r in rows[-3:]:
        assert r["ekin_norm"] < 5e-3
    return rows


@pytest.mark.scene
def test_stiffness_contrast_of_1000(tmp_path):
    """A composite whose material 2 is 1000 times stiffer than material 1: the time step
    follows the stiffer material, and the compaction ends at its target like the
    one-material case, each material carrying part of the stress (eq. 64)."""
    def coord(c):
        parts = tuple(dataclasses.replace(p, material=2, label="ni") if k % 3 == 0 else p
                      for k, p in enumerate(c.particles))
        return dataclasses.replace(c, particles=parts)

    rc, text, case = run_case(tmp_path, replace(
        ("E(1)=0.2000E+12", "E(1)=0.2000E+09\nE(2)=0.2000E+12"),
        ("poisson(1)=0.3000E+00", "poisson(1)=0.3000E+00\npoisson(2)=0.3000E+00"),
        ("ro(1)=0.7890E-02", "ro(1)=0.7890E-02\nro(2)=0.7890E-02")), coord)
    assert rc == 0, text
    rows = assert_bounded(case)
    assert_halted_at(rows, 0.67)
    last = rows[-1]
    assert last["sig_zz_mat_1"] < 0.0 and last["sig_zz_mat_2"] < 0.0
    assert last["sig_zz_mat_1"] + last["sig_zz_mat_2"] == pytest.approx(last["sig_zz"],
                                                                         rel=1e-9)


@pytest.mark.scene
def test_purely_elastic_plastic_material_to_high_density(tmp_path):
    """sigy = 1e33 in the elasto_plasticity mode (the guide's exercise) compacted to 0.75:
    no contact yields, and the Hertzian packing stays bounded at large overlaps."""
    rc, text, case = run_case(tmp_path, replace(
        ("\njamming\n", "\nelasto_plasticity\n"), ("density>=0.6700E+00", "density>=0.7500E+00"),
        ("# friction parameters:", "# plastic parameters (Pa for stress):\nsigy(1)=0.1000E+34\n"
         "Mstrain=0.\n\n# friction parameters:")))
    assert rc == 0, text
    rows = assert_bounded(case)
    assert_halted_at(rows, 0.75)
    status = read_rows(case / "output" / "cstatus")
    assert all(r["plastic"] == 0 and r["plast_unl"] == 0 for r in status)


@pytest.mark.scene
def test_very_small_particles_in_si_units(tmp_path):
    """R = 1e-7 m: the same packing 500 times smaller. Quasi-static Hertzian stresses
    depend on delta/R only, and with the computed upscaling the step sequence is the same:
    the run jams at the same density and reaches the same stress level as at R = 5e-5 m.
    Only the same level: jamming is chaotic, rounding differences move the jamming density
    by ~1e-3, and the stress shortly above jamming, ~(phi - phi_c)^1.5, by tens of %
    (a unit error would show as a factor of hundreds)."""
    def small(c):
        k = 0.002
        parts = tuple(dataclasses.replace(p, x=p.x * k, y=p.y * k, z=p.z * k,
                                          radius=p.radius * k) for p in c.particles)
        return dataclasses.replace(c, box=tuple(v * k for v in c.box), particles=parts,
                                   mean_radius=None)

    rc, text, case = run_case(tmp_path / "small", lambda s: s, small)
    assert rc == 0, text
    rows = assert_bounded(case)
    rc, text, ref = run_case(tmp_path / "ref", lambda s: s)
    assert rc == 0, text
    reference = read_rows(ref / "output" / "tstress")
    assert_halted_at(rows, 0.67)
    assert rows[-1]["sig_zz"] == pytest.approx(reference[-1]["sig_zz"], rel=0.5)

    def jamming_density(folder):
        return next(r["density"] for r in read_rows(folder / "output" / "zave")
                    if r["z_mean"] >= 4.0)

    assert jamming_density(case) == pytest.approx(jamming_density(ref), abs=0.01)


@pytest.mark.scene
def test_strain_rate_far_too_fast_warns_and_stays_bounded(tmp_path):
    """epsdot = 1000 /s with real masses (upscale(1)=0): the inertial number is far above
    the quasi-static limit 1e-3; the run says so in its warnings and does not blow up."""
    rc, text, case = run_case(tmp_path, replace(
        ("epsxdot=-0.1000E-03", "epsxdot=-0.1000E+04"),
        ("epsydot=-0.1000E-03", "epsydot=-0.1000E+04"),
        ("epszdot=-0.1000E-03", "epszdot=-0.1000E+04"),
        ("upscale(1)=0.1000E+01", "upscale(1)=0.")))
    assert rc == 0, text
    warnings = (case / "output" / "warnings").read_text()
    assert "WARNING: not quasi-static" in warnings and "inertial number" in warnings
    rows = read_rows(case / "output" / "tstress")
    assert all(math.isfinite(v) for r in rows for v in r.values())
    assert_halted_at(rows, 0.67)


@pytest.mark.scene
def test_polydisperse_packing_with_size_ratio_10(tmp_path):
    """Nine particles in ten of the example's gas shrink tenfold, so that radii span a
    ratio of 10 (the gas stays free of overlaps). The neighbour lists follow the large
    particles, the time step the small ones; compacted to 0.60."""
    def bidisperse(c):
        parts = tuple(p if k % 10 == 0 else dataclasses.replace(p, radius=p.radius / 10)
                      for k, p in enumerate(c.particles))
        return dataclasses.replace(c, particles=parts, mean_radius=None)

    rc, text, case = run_case(tmp_path, replace(("density>=0.6700E+00", "density>=0.6000E+00"),
                                                ("density=0.2000E-02", "density=0.5000E-02")),
                              bidisperse)
    assert rc == 0, text
    rows = assert_bounded(case)
    assert_halted_at(rows, 0.60)
    radii = np.array([p.radius for p in read_coord(case / "gas200").particles])
    assert radii.max() / radii.min() > 9.0


def test_time_step_above_the_stable_limit_stops_with_advice(tmp_path):
    """safe_dt = 3 (thirty times the example's): the run must stop with a diagnosis that
    names the time step, and leave no non-finite number in its output files."""
    rc, text, case = run_case(tmp_path, replace(("safe_dt=0.1000E+00", "safe_dt=0.3000E+01")))
    assert rc == 3 and "Traceback" not in text
    assert "time step" in text and "check safe_dt and upscale(1)" in text
    assert "fixed_dt" not in text           # the input imposes no fixed_dt
    out = case / "output"
    assert "RUN FAILED" in (out / "log").read_text()
    for name in ("tstress", "zave", "cstatus"):
        for r in read_rows(out / name):
            assert all(math.isfinite(v) for v in r.values()), (name, r)


@pytest.mark.scene
def test_strong_adhesion_with_snap_off_on_unloading(tmp_path):
    """Plastic particles compacted in a close die, then unloaded from the last _coord and
    _histc with a strong work of adhesion switched on (w = 2 J/m2, JKR; chi ~ 0.06 here,
    below the guide's 0.1): the adhesive plastified contacts hold on (eq. 10) until they
    snap off (eqs. 11-12); snapped, they carry no force, as in dp3D 3.6, though the spheres
    still overlap (flag 2 in the _histc). Switching adhesion on at the restart is a sudden
    load, the hardest way in: the run must stay bounded. (With dp3D's law the compact opens
    with no tension at the output rows, measured: the largest sigma_zz is -650 Pa, from
    -142 MPa; the older law's MJ repulsion after the snap held it at 0.34 MPa of tension.)"""
    from conftest import run_edited_example
    from test_elastoplastic_scene import closedie

    jam = run_edited_example(tmp_path / "jam", lambda s: s.replace(
        "density>=0.6700E+00", "epsvdot<=0.1000E-07\ntime>=0.2000E+05").replace(
        "epszdot=-0.1000E-03", "epszdot=-0.1000E-03\npressure=0.1000E+07"))
    jammed = sorted((jam / "output").glob("_coord*"))[-1]
    compact = tmp_path / "compact"
    closedie(jammed, compact, "0.4000E+09", "Hertz_Mindlin")
    # the compaction above has no adhesion; the unloading turns it on (w = 2 J/m2)
    out = compact / "output"
    last = sorted(p for p in out.glob("_coord*") if p.name[6:].isdigit())[-1]
    case = tmp_path / "unload"
    case.mkdir()
    (case / "p200").write_text(last.read_text())
    (case / "p200_histc").write_text((out / f"_{last.name[6:]}_histc").read_text())
    text = (compact / "input_dp3D").read_text()
    for a, b in (("density>=0.7000E+00", "timestep>=60000"),
                 ("epszdot=-0.1000E-03", "epszdot=0.1000E-03"),
                 ("adhes(1,1)=0.", "adhes(1,1)=0.2000E+01"), ("\nDMT\n", "\nJKR\n")):
        assert a in text, a
        text = text.replace(a, b)
    (case / "input_dp3D").write_text(text)
    r = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    rows = assert_bounded(case)
    assert rows[0]["sig_zz"] < 0.0                 # starts compressed
    # any tension stays far below the compaction stress
    assert max(row["sig_zz"] for row in rows) < 0.05 * abs(rows[0]["sig_zz"])
    assert abs(rows[-1]["sig_zz"]) < 1e-3 * abs(rows[0]["sig_zz"])   # unloaded
    zave = read_rows(case / "output" / "zave")
    assert zave[-1]["n_contacts"] < 0.9 * zave[0]["n_contacts"]   # snapped and opened
    histc = read_histc_rows(sorted((case / "output").glob("_*_histc"))[-1])
    flags = [int(r["plastic"]) for r in histc]
    assert flags.count(2) > 0.1 * len(flags)       # snapped, still overlapping (138 of 586)
    assert all((r["C3_snap"] == 2) == (r["plastic"] == 2) for r in histc)   # dp3D's C3_snap


@pytest.mark.scene
def test_large_dens_compaction_to_095(tmp_path):
    """large_dens (guide 2.7, d1 = 1) from the gas to a relative density of 0.95, with
    Harthong et al.'s coefficients for n = Mstrain = 0 (the defaults, docs/references.md
    section 3), whose eq.
    (18) term hardens the packing as the local densities approach 1: the compaction reaches
    0.95 bounded, its pressure rising all the way and faster at the end (the density
    hardening), with the local densities refreshed along the run."""
    def edit(text):
        return replace(
            ("\njamming\n", "\nelasto_plasticity\n"),
            ("# constant_velocity gravity thermal\nnone",
             "# constant_velocity gravity thermal\nlarge_dens"),
            ("density>=0.6700E+00", "density>=0.9500E+00"),
            ("E(1)=0.2000E+12", "E(1)=0.1200E+12"), ("poisson(1)=0.3000E+00",
                                                      "poisson(1)=0.3400E+00"),
            ("# friction parameters:", "# plastic parameters (Pa for stress):\n"
             "sigy(1)=0.1000E+09\nMstrain=0.\n\n# bond strength in tension (Pa):\n"
             "sig_N(1,1)=0.5000E+09\n\n# friction parameters:"))(text)

    case = tmp_path / "case"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    (case / "input_dp3D").write_text(edit((case / "input_dp3D").read_text()))
    out = subprocess.run([str(BIN / "dp3d-lmp"), "voronoi", str(case / "gas200")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=900)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = assert_bounded(case)
    assert_halted_at(rows, 0.95)
    dense = [r for r in rows if r["density"] > 0.75]
    p = [r["pressure"] for r in dense]
    assert all(b > a for a, b in zip(p, p[1:], strict=False))
    # d p / d rho between 0.85 and 0.95 above that between 0.75 and 0.85
    def at(d):
        return min(dense, key=lambda r: abs(r["density"] - d))["pressure"]
    assert at(0.95) - at(0.85) > at(0.85) - at(0.75) > 0
