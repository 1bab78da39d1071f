"""The translators layer (translators/, installed as dp3d_lmp.translators) never imports
LAMMPS or MPI, nor the driver's package above it (docs/architecture.md): it must run where
neither is installed."""

import ast
from pathlib import Path

TRANSLATORS = Path(__file__).resolve().parents[1] / "translators"


def imported_modules(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            inside = node.module.startswith("dp3d_lmp.translators")    # the layer itself
            names |= set() if inside else {node.module.split(".")[0]}
    return names


def test_the_translators_import_neither_lammps_nor_mpi():
    files = sorted(TRANSLATORS.glob("*.py"))
    assert len(files) > 20
    offenders = {f.name: imported_modules(f) & {"lammps", "mpi4py", "dp3d_lmp"}
                 for f in files}
    assert {k: v for k, v in offenders.items() if v} == {}
