import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
BIN = Path(sys.executable).parent


# fixtures that run a case: the tests that use them are in the scene tier
CASE_FIXTURES = ("run_output", "dense_walled")


def pytest_collection_modifyitems(config, items):
    """Tiers (pyproject.toml markers): 'scene' marks the tests that run a case or a
    multi-step LAMMPS scene, by hand or through a fixture that runs one; the unit tier,
    pytest -m 'not scene', runs in seconds."""
    for item in items:
        if any(f in getattr(item, "fixturenames", ()) for f in CASE_FIXTURES):
            item.add_marker(pytest.mark.scene)


@pytest.fixture
def example_copy(tmp_path):
    """A copy of examples/elastic_compaction that a test may write into."""
    dst = tmp_path / "elastic_compaction"
    shutil.copytree(EXAMPLES / "elastic_compaction", dst,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    return dst


def load_benchmark(name: str):
    """A script of benchmarks/ as a module (its case writers serve tests too)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def read_rows(path: Path) -> list[dict[str, float]]:
    """A dp3D column file (tstress, zave, cstatus, _tag, ...) as one dict per row; a word
    (dp3D's C6cstatus of a _tag file) stays a string; Latin-1 headers are read."""
    from dp3d_lmp.translators.fortran import read_dp3d_text

    return read_rows_text(read_dp3d_text(path).splitlines())


def read_histc_rows(path: Path) -> list[dict[str, float]]:
    """A _NNNN_histc as dp3d-lmp writes it (dp3D 3.6's layout: a count line, then dp3D's 41
    named columns and ours): one dict per contact, by the header's names; the count line's
    first number is checked against the rows."""
    lines = path.read_text(encoding="latin-1").splitlines()
    rows = read_rows_text(lines[1:])
    assert int(lines[0].split()[0]) == len(rows)
    return rows


def read_rows_text(lines: list[str]) -> list[dict[str, float]]:
    def value(text: str):
        try:
            return float(text)
        except ValueError:
            return text

    head = lines[0].split()
    return [dict(zip(head, map(value, x.split()), strict=True)) for x in lines[1:]]


def run_edited_example(tmp_path: Path, edit) -> Path:
    """Copy examples/elastic_compaction, apply edit() to its input_dp3D, run dp3d-lmp."""
    import subprocess

    case = tmp_path / "case"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(edit(p.read_text()))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return case


def assert_halted_at(rows: list[dict[str, float]], target: float, key: str = "density") -> None:
    """The run stopped where its termination 'KEY>=TARGET' says: its last row (written at
    the halt) has reached the target and the row before it has not, so it neither stopped
    early (another reason) nor ran on past the target."""
    assert len(rows) >= 2, rows
    assert rows[-1][key] >= target > rows[-2][key], (rows[-2][key], rows[-1][key], target)


@pytest.fixture(scope="session")
def run_output(tmp_path_factory):
    """examples/elastic_compaction run once by dp3d-lmp: its output folder (tests may add
    files to it, never change the run's own)."""
    import subprocess

    case = tmp_path_factory.mktemp("run") / "case"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return case / "output"
