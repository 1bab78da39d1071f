"""The guide's examples that the supported physics covers, end to end."""

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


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
