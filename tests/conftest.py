import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
BIN = Path(sys.executable).parent


@pytest.fixture
def example_copy(tmp_path):
    """A copy of examples/elastic_compaction that a test may write into."""
    dst = tmp_path / "elastic_compaction"
    shutil.copytree(EXAMPLES / "elastic_compaction", dst,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    return dst
