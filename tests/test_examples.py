"""The guide's examples that the supported physics covers, end to end."""

import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import assert_halted_at, read_rows

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


@pytest.mark.scene
def test_gaz_to_pack(tmp_path):
    """Guide 2.2 as transcribed, but stopped at density 0.55 instead of epsvdot<=1e-10
    (documented in examples/gaz_to_pack/README.md) to keep the suite short."""
    case = tmp_path / "gaz_to_pack"
    shutil.copytree(ROOT / "examples" / "gaz_to_pack", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    text = p.read_text()
    assert "epsvdot<=0.1000E-09" in text
    p.write_text(text.replace("epsvdot<=0.1000E-09", "density>=0.5500E+00"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    o = case / "output"
    rows = (o / "tstress").read_text().splitlines()
    head = rows[0].split()
    last = dict(zip(head, map(float, rows[-1].split()), strict=True))
    assert 0.55 <= last["density"] < 0.551
    assert last["pressure"] <= 2.0e4 * 1.01       # the controller never overshoots much
    assert list(o.glob("_*_histc"))               # 'end' under contact history files
    assert len(list(o.glob("_coord*"))) >= 25     # density=0.01 from 0.30 to 0.55


def edited_example(tmp_path, name, edits, folder=None):
    """A copy of examples/NAME in tmp_path (or tmp_path/folder), its input_dp3D with each
    (old, new) of edits replaced (old must be there)."""
    case = tmp_path / (folder or name)
    shutil.copytree(ROOT / "examples" / name, case,
                    ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
    p = case / "input_dp3D"
    text = p.read_text()
    for a, b in edits:
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    return case


def _run_example(tmp_path, name, edits):
    case = edited_example(tmp_path, name, edits)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return case / "output"


def _rows(path):
    return read_rows(path)


@pytest.mark.scene
def test_unl_rel(tmp_path):
    """Guide 2.5 on the packing and _histc of closedie_compact at 0.85 (README), stopped at
    100 MPa instead of 1 MPa. The unloading starts from the compacted state (380.55 MPa at
    the end of that compaction, the axial stress the largest, as the close die left it),
    reads the contact history, and unloads the plastified contacts elastically."""
    o = _run_example(tmp_path, "unl_rel", [("pressure<=1.E+06", "pressure<=1.E+08")])
    assert "contact history: 1915 contacts from" in (o / "log").read_text()
    rows = _rows(o / "tstress")
    first, last = rows[0], rows[-1]
    assert first["pressure"] == pytest.approx(380.55e6, rel=1e-3)
    assert first["sig_zz"] < first["sig_yy"] < 0 and first["sig_zz"] < first["sig_xx"] < 0
    assert last["pressure"] <= 1.0e8 and last["density"] < first["density"]
    status = _rows(o / "cstatus")[-1]
    assert status["plastic"] == 0 and status["plast_unl"] > 0.95 * (
        status["plast_unl"] + status["hertzian"])


@pytest.mark.scene
def test_composite(tmp_path):
    """Guide 2.4 stopped at 10 MPa instead of 200 MPa: isostatic compaction of the 20 %
    composite (make_coord.py); the per-material stresses add up to the total (eq. 64), and
    the three tagged contacts behave as their materials say: the 1-1 and 1-2 contacts
    yield and load along eq. (7) with sigma* = sigy(1) (eq. 6 as dp3D 3.6 mixes it: the
    weaker yield stress at M = 0), the 2-2 contact (sigy(2) = 0.2E+12) stays Hertzian."""
    o = _run_example(tmp_path, "composite", [("pressure>=200.E+06", "pressure>=10.E+06")])
    last = _rows(o / "tstress")[-1]
    assert last["pressure"] >= 1.0e7
    for c in ("xx", "yy", "zz"):
        assert abs(last[f"sig_{c}_mat_1"] + last[f"sig_{c}_mat_2"] - last[f"sig_{c}"]) <= \
            1e-9 * abs(last[f"sig_{c}"])
    tags = {p.name: _rows(p) for p in o.glob("_tag*")}
    assert {"_tag0000075_0000319", "_tag0000241_0000317", "_tag0000103_0000364"} <= set(tags)
    assert tags["_tag0000075_0000319"][-1]["status"] == 1.0       # 1-1: plastic
    assert all(r["status"] == 0.0 for r in tags["_tag0000103_0000364"])   # 2-2: hertzian
    from dp3d_lmp.translators.coordfile import read_coord

    radius = [q.radius * 1e-3 for q in read_coord(ROOT / "examples" / "composite" /
                                                   "p400p6365pct20_tag").particles]   # m
    for name in ("_tag0000075_0000319", "_tag0000241_0000317"):            # 1-1 and 1-2
        i, j = (int(n) - 1 for n in name[4:].split("_"))
        rstar = radius[i] * radius[j] / (radius[i] + radius[j])
        plastic = [r for r in tags[name] if r["status"] == 1.0]
        assert plastic
        for r in plastic:      # eq. (7) at M = 0: N = 6 pi c^2 sigma* R* delta, c^2 = 1.43
            n = 6 * math.pi * 1.43 * 0.2e9 * rstar * r["indentation"] * 1e-3
            assert r["force_n"] == pytest.approx(n, rel=1e-6), name


@pytest.mark.scene
def test_large_dens_example(tmp_path):
    """Guide 2.7 on a 300-particle version of the example's packing (make_coord.py 300),
    to 0.55 with safe_dt for the listing's fixed_dt (far from quasi-static with dp3d-lmp's
    mass upscaling: README): with large_dens (Harthong et al.'s coefficients for
    Mstrain = 0, named in the log) and in without_large_dens/ (the same listing without
    large_dens and sig_N) the particles compact in the cylinder between the pistons, the
    stresses being those of the stress_ref objects (guide 4.5): the axial stress of the
    top piston is more compressive than the radial stress of the cylinder (a die), and
    both are the object file's."""
    case = tmp_path / "large_dens"
    shutil.copytree(ROOT / "examples" / "large_dens", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "*.png", "p4kpartp5*"))
    made = subprocess.run([sys.executable, str(case / "make_coord.py"), "300"], cwd=case,
                          capture_output=True, text=True, timeout=300)
    assert made.returncode == 0, made.stderr
    subprocess.run([str(BIN / "dp3d-lmp"), "voronoi", str(case / "p4kpartp5")], check=True,
                   capture_output=True)
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.95", "density>=0.55")
                 .replace("fixed_dt=0.05", "safe_dt=0.1000E+00"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=900)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "Harthong et al. (2009) for n = Mstrain = 0" in (case / "output" / "log").read_text()
    last = _rows(case / "output" / "tstress")[-1]
    obj = _rows(case / "output" / "object")[-1]
    assert_halted_at(_rows(case / "output" / "tstress"), 0.55)
    assert last["sig_zz"] == obj["sig_302"] and last["sig_xx"] == obj["sig_301"]
    assert last["sig_zz"] < last["sig_xx"] < 0
    plain = case / "without_large_dens"
    p = plain / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.95", "density>=0.55"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(plain)], capture_output=True, text=True,
                         timeout=900)
    assert out.returncode == 0, out.stdout + out.stderr
    last = _rows(plain / "output" / "tstress")[-1]
    obj = _rows(plain / "output" / "object")[-1]
    assert_halted_at(_rows(plain / "output" / "tstress"), 0.55)
    assert last["sig_zz"] == obj["sig_302"] and last["sig_xx"] == obj["sig_301"]
    assert last["sig_zz"] < last["sig_xx"] < 0


@pytest.mark.scene
def test_fiber_bends_as_dp3d(tmp_path):
    """examples/fiber (guide 2.13, the project's files): the free end's deflection z/(L-r)
    at normalised loads F (L-r)^2/(EI) of 1 and 2 against dp3D 3.6's on the release's fiber
    (the same spheres, bonds and laws: 0.2784 and 0.4633, benchmarks/compare_dp3d_fiber.py,
    2026-12-25), to 1 %: large deformations, a third below the small-deformation theory."""
    import numpy as np

    case = tmp_path / "fiber"
    shutil.copytree(ROOT / "examples" / "fiber", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / "_spy0000020")
    ei = 2.0 * 3.1416e9 / math.pi * math.pi / 4.0 * 1.0e-5 ** 4
    length = 2 * 19 * 1.0e-5
    load = np.array([1.25e-9 * r["time(s)"] * length ** 2 / ei for r in rows])
    z = np.array([r["z(micron)"] * 1e-6 / length for r in rows])
    assert load[-1] >= 1.99
    for at, dp3d in ((1.0, 0.2784), (2.0, 0.4633)):
        assert float(np.interp(at, load, z)) == pytest.approx(dp3d, rel=1e-2)
