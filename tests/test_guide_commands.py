"""The guide's own tool commands, as printed (issue 18 d.4): every ddp3D, vdp3D, ovdp3D and
cdp3D command line of the guide's text (tests/data/guide_commands.txt, each with its
section) runs in a run's output folder through our ddp3d, vdp3d, ovdp3d and cdp3d, or
stops with 'not supported yet' and its reason; never an unknown option, never a
traceback."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import EXAMPLES, ROOT

from dp3d_lmp.guide_tools import cdp3d_main
from dp3d_lmp.plot import ddp3d_main
from dp3d_lmp.view import vdp3d_main

BIN = Path(sys.executable).parent
LIST = ROOT / "tests" / "data" / "guide_commands.txt"
ENTRY = {"cdp3D": cdp3d_main, "vdp3D": vdp3d_main, "ovdp3D": vdp3d_main, "ddp3D": ddp3d_main}
# the files the guide's commands name, made as copies of the run's last _coord (file_init
# is the gas cdp3D -gas makes, as in guide 2.1)
GUIDE_FILES = ("coordfile", "p400p6365ur", "_coordiiii", "_coord0020",
               "_coord0030", "_coord0040", "p400p6365pct20", "p4kpartp5", "cylp85",
               "_coordxxxx", "filename", "file", "filename1", "filename2", "fiber20",
               "ivdp3D_90")


def guide_commands() -> list[tuple[str, str, str]]:
    rows = []
    for line in LIST.read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            section, expected, command = line.split("#")[0].rstrip().split("\t")
            rows.append((section, expected, command))
    return rows


def _cli(*args: str, cwd: Path) -> None:
    done = subprocess.run([str(BIN / "dp3d-lmp"), *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.fixture(scope="module")
def guide_folder(tmp_path_factory) -> Path:
    """A run with what the guide's commands look for: two materials (the composite's
    stress columns), two planes normal to x (an object file), tagged and spied particles
    (_tag and _spy files); then the guide's file names beside its outputs, and an input_gas
    (a small one) for cdp3D -gas."""
    case = tmp_path_factory.mktemp("guide") / "case"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    _cli("mixture", "gas200", "--fraction", "0.3", "--material", "2", cwd=case)
    _cli("bc", "gas200_mixt", "--axis", "x", cwd=case)
    _cli("tag", "gas200_mixt_bc", *map(str, range(1, 61)), cwd=case)
    _cli("spy", "gas200_mixt_bc_tag", "1", "2", "3", cwd=case)
    text = (case / "input_dp3D").read_text()
    for old, new in (("\ngas200\n", "\ngas200_mixt_bc_tag_spy\n"),
                     ("0x0y1z 0x0y0z\n1x1y1z\n\n# loading", "0x0y1z 0x0y0z\n0x1y1z\n\n# loading"),
                     ("E(1)=0.2000E+12", "E(0)=0.2000E+12\nE(1)=0.2000E+11\nE(2)=0.2000E+12"),
                     ("poisson(1)=0.3000E+00",
                      "poisson(0)=0.3\npoisson(1)=0.3000E+00\npoisson(2)=0.25"),
                     ("ro(1)=0.7890E-02", "ro(0)=0.789E-02\nro(1)=0.7890E-02\nro(2)=0.89E-02")):
        assert old in text, old
        text = text.replace(old, new, 1)
    (case / "input_dp3D").write_text(text)
    _cli(str(case), cwd=case)
    out = case / "output"
    assert (out / "object").is_file() and list(out.glob("_tag*")) and list(out.glob("_spy*"))
    last = sorted(out.glob("_coord0*"))[-1]
    for name in GUIDE_FILES:
        if not (out / name).exists():
            shutil.copy(last, out / name)
    gas = (EXAMPLES / "generate_gas_particles" / "input_gas").read_text(encoding="latin-1")
    gas = re.sub(r"number=\d+", "number=20", gas)
    (out / "input_gas").write_text(gas, encoding="latin-1")
    return out


def _state(folder: Path) -> dict[str, float]:
    return {p.name: p.stat().st_mtime_ns for p in folder.iterdir()}


@pytest.mark.scene
def test_the_list_holds_every_command_of_the_guide_text():
    """Each tool command in a code span of the guide's text (before its index) is listed,
    alternatives expanded; no command twice in one section."""
    guide = (ROOT.parent / "shared" / "dp3D_user_guide.txt")
    if not guide.is_file():
        pytest.skip("the guide is not beside the checkout")
    text = guide.read_text(encoding="utf-8", errors="replace").split("\nIndex")[0]
    printed = {re.sub(r"\s+", " ", m.group(1)).strip() for m in re.finditer(
        r"`((?:c|d|v|ov)dp3D -[^`]*)`", text)}
    listed = [c for _, _, c in guide_commands()]
    assert len({(s, c) for s, _, c in guide_commands()}) == len(listed)
    # an option printed without its file is listed with the file of its section 3 entry
    missing = [c for c in printed if c not in listed and " and " not in c
               and "(" not in c and "..." not in c and "[" not in c
               and not any(m.startswith(c + " ") for m in listed)]
    assert not missing, missing


@pytest.mark.scene
@pytest.mark.parametrize("section, expected, command", guide_commands(),
                         ids=[f"{s} {c}" for s, _, c in guide_commands()])
def test_a_guide_command_runs_or_says_why_not(guide_folder, monkeypatch, capsys, section,
                                              expected, command):
    monkeypatch.chdir(guide_folder)
    tool, *args = command.split()
    before = _state(guide_folder)
    rc = ENTRY[tool](args)
    said = capsys.readouterr()
    assert "Traceback" not in said.err + said.out
    if expected == "runs":
        assert rc == 0, said.err
        wrote = _state(guide_folder) != before
        assert wrote or said.out.strip(), "neither wrote nor printed anything"
    else:
        assert rc == 1 and "not supported yet" in said.err, (rc, said.err)
        assert re.search(r"not supported yet: \S+ -\S+: \w", said.err), said.err
