"""1 and 2 MPI ranks give the same density and stress after 1000 steps of a dense scene.

Tolerance: the two runs differ only in the order in which contact forces are summed (other
neighbour orders and ghost atoms), a round-off of 1e-16 relative per step. A jammed packing
amplifies it, but over 1000 quasi-static steps the amplification stays far below 1e4, so
the stress must agree to 1e-9 relative (measured: equal to the 13 printed digits).
The density depends only on the box, which both runs move identically: it must agree
to 1e-14.
"""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dp3d_lmp.translators.coordfile import format_coord, read_coord

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def run(args):
    out = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr


def last_row(path):
    lines = path.read_text().splitlines()
    return dict(zip(lines[0].split(), map(float, lines[-1].split()), strict=True))


def test_one_and_two_ranks_agree(tmp_path):
    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    src = tmp_path / "pack"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", src,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = src / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.6700E+00", "density>=0.6500E+00")
                 .replace("frict(1,1)=0.", "frict(1,1)=0.3"))
    run([str(BIN / "dp3d-lmp"), str(src)])
    dense = read_coord(sorted((src / "output").glob("_coord*"))[-1])
    case = tmp_path / "dense"
    case.mkdir()
    (case / "gas200").write_text(format_coord(dense))
    (case / "input_dp3D").write_text(p.read_text().replace("density>=0.6500E+00",
                                                           "timestep>=1000"))
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    one, two = last_row(tmp_path / "one" / "tstress"), last_row(tmp_path / "two" / "tstress")
    assert one["timestep"] == two["timestep"] == 1000
    assert one["pressure"] > 1e5                          # a loaded, frictional packing
    assert two["density"] == pytest.approx(one["density"], rel=1e-14)
    scale = max(abs(one[k]) for k in ("sig_xx", "sig_yy", "sig_zz"))
    for k in ("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz", "pressure"):
        assert abs(two[k] - one[k]) <= 1e-9 * scale, k
    # the particles' stresses of the last _coord (eq. 61): each rank tallies its particles'
    # shares, the ghosts' go back to their owners; the same to 1e-9 as on one rank
    last = sorted(p for p in (tmp_path / "one").glob("_coord*") if p.name[6:].isdigit())[-1]
    c1, c2 = read_coord(last), read_coord(tmp_path / "two" / last.name)
    for p1, p2 in zip(c1.particles, c2.particles, strict=True):
        for a, b in zip(p1.extra, p2.extra, strict=True):
            assert abs(float(a) - float(b)) <= 1e-9 * scale
