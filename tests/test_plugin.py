"""The dp3d plugin is found by lammps.lammps() and by lmp, and checks the LAMMPS version."""

import re
import subprocess
import sys
from pathlib import Path

from mpi4py import MPI  # noqa: F401  (before lammps)

import lammps
import pytest

from dp3d_lmp.plugin import plugin_path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def _box(lmp):
    for c in ("units si", "atom_style sphere", "region b block 0 1 0 1 0 1",
              "create_box 1 b"):
        lmp.command(c)


def test_loads_from_python():
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    _box(lmp)
    lmp.command("pair_style dp3d")
    assert lmp.has_style("pair", "dp3d")
    lmp.close()


def test_loads_from_lmp(tmp_path):
    inp = tmp_path / "in.test"
    inp.write_text("units si\natom_style sphere\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"
                   "pair_style dp3d\nprint DP3D_PAIR_OK\n")
    out = subprocess.run([str(BIN / "lmp"), "-in", str(inp), "-log", "none"],
                         capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "DP3D_PAIR_OK" in out.stdout


def test_every_style_name_starts_with_dp3d():
    """The styles LAMMPS itself reports as loaded from our plugin (not read from our
    source): each named dp3d..., each usable, and each style the translator writes among
    them."""
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    _box(lmp)
    loaded = [(kind, name) for kind, name in lmp.available_plugins()]
    usable = all(lmp.has_style(kind, name) for kind, name in loaded)
    lmp.close()
    assert loaded and all(name.startswith("dp3d") for _, name in loaded), loaded
    assert usable
    names = {name for _, name in loaded}
    used = {w for path in (ROOT / "translators").glob("*.py")
            for w in re.findall(r"\b(dp3d/[a-z_]+)\b", path.read_text())}
    assert len(used) >= 4 and used <= names, sorted(used - names)


@pytest.mark.scene
def test_refuses_other_lammps_version(tmp_path):
    """A plugin built for another version logs a clear refusal and registers nothing."""
    cxx = "g++"
    paths = subprocess.run([sys.executable, str(ROOT / "lammps_plugins" / "locate_wheels.py")],
                           capture_output=True, text=True, check=True).stdout.split(";")
    so = tmp_path / "dp3dwrongplugin.so"
    src = ROOT / "lammps_plugins"
    cmd = [cxx, "-shared", "-fPIC", "-std=c++17", "-O0", f"-I{src}", f"-I{paths[0]}",
           f"-I{paths[1]}", "-DLAMMPS_SMALLBIG", '-DDP3D_LAMMPS_VERSION="1 Jan 2000"',
           *map(str, sorted(src.glob("*.cpp"))), "-o", str(so)]
    try:
        subprocess.run(cmd, check=True, capture_output=True, timeout=300)
    except FileNotFoundError:
        pytest.skip("no C++ compiler")
    log = tmp_path / "log.lammps"
    inp = tmp_path / "in.test"
    inp.write_text(f"plugin load {so}\nunits si\natom_style sphere\n"
                   "region b block 0 1 0 1 0 1\ncreate_box 1 b\npair_style dp3d\n")
    # the installed plugin would register pair dp3d: keep it out of this run
    env = {"LAMMPS_PLUGIN_PATH": str(tmp_path / "none"), "PATH": str(BIN)}
    out = subprocess.run([str(Path(lammps.__file__).parent / "lmp"), "-in", str(inp),
                          "-log", str(log)], capture_output=True, text=True, cwd=tmp_path,
                         timeout=120, env={**env, "LD_LIBRARY_PATH": str(BIN.parent / "lib")})
    text = out.stdout + out.stderr
    assert "dp3d plugin refused: it was built for LAMMPS version '1 Jan 2000'" in text
    assert "Unrecognized pair style 'dp3d'" in text   # nothing was registered
    assert "Segmentation" not in text


def test_plugin_file_installed():
    assert plugin_path().name == "dp3dplugin.so"
