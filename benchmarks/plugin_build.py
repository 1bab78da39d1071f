"""Compile time and size of the plugin: each source of lammps_plugins/ compiled alone with
the flags of lammps_plugins/CMakeLists.txt, one after the other on one core, then linked.
Compare two source trees (another checkout's lammps_plugins/) in one run:

    python benchmarks/plugin_build.py [--src OTHER/lammps_plugins ...]

Prints a table: seconds per source file, the total, and the size of the linked plugin.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def include_dirs() -> list[str]:
    out = subprocess.run([sys.executable, str(ROOT / "lammps_plugins" / "locate_wheels.py")],
                         capture_output=True, text=True, check=True).stdout.strip()
    return out.split(";")


def sources(src: Path) -> list[str]:
    cmake = (src / "CMakeLists.txt").read_text()
    block = re.search(r"add_library\(dp3dplugin MODULE(.*?)\)", cmake, re.S)
    return block.group(1).split() if block else []


def build(src: Path) -> tuple[dict[str, float], int]:
    flags = ["-std=c++17", "-O3", "-Wall", "-fno-semantic-interposition", "-fPIC",
             "-DLAMMPS_SMALLBIG", '-DDP3D_LAMMPS_VERSION="22 Jul 2025"', f"-I{src}"]
    flags += [f"-I{d}" for d in include_dirs()]
    times: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        objects = []
        for name in sources(src):
            obj = Path(tmp) / (name + ".o")
            t0 = time.perf_counter()
            r = subprocess.run(["c++", *flags, "-c", str(src / name), "-o", str(obj)],
                               capture_output=True, text=True)
            if r.returncode != 0:
                raise SystemExit(r.stderr)
            times[name] = time.perf_counter() - t0
            objects.append(str(obj))
        so = Path(tmp) / "dp3dplugin.so"
        subprocess.run(["c++", "-shared", *objects, "-o", str(so)], check=True)
        return times, so.stat().st_size


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--src", type=Path, action="append", default=[],
                    help="another lammps_plugins/ folder to compare (repeatable)")
    args = ap.parse_args()
    trees = [ROOT / "lammps_plugins", *args.src]
    results = [build(t) for t in trees]
    names = sorted({n for times, _ in results for n in times},
                   key=lambda n: -max(r[0].get(n, 0.0) for r in results))
    print("| source | " + " | ".join(str(t) for t in trees) + " |")
    print("|---|" + "---|" * len(trees))
    for n in names:
        row = " | ".join(f"{r[0][n]:.1f} s" if n in r[0] else "-" for r in results)
        print(f"| {n} | {row} |")
    print("| total | " + " | ".join(f"{sum(r[0].values()):.1f} s" for r in results) + " |")
    print("| plugin size | " + " | ".join(f"{r[1] / 1e3:.0f} kB" for r in results) + " |")


if __name__ == "__main__":
    main()
