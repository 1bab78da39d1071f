"""A dp3D 3.6 run restarted in dp3d-lmp from its own last _coordNNNN and _NNNN_histc.

    python benchmarks/restart_from_dp3d.py DP3D_DIR [--law large_dens|plastic] [--work DIR]

The chain of four spheres of benchmarks/compare_dp3d_chain.py is compressed in dp3D_seq to
a strain of 0.1 with its contact history written at the end; dp3d-lmp then runs ten steps
from dp3D's last _coord and _histc (its dp3D 3.6 layout: C4_indent, C5_h1, C7-C9_deltax,
C31_N1, cstatus). Prints dp3D's last sigma_xx and dp3d-lmp's first: the restart starts from
the state dp3D ended in when they agree (to dp3D's 4 digits); and the same restart without
the _histc, whose contacts start afresh.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from compare_dp3d_chain import write_case  # noqa: E402


def first_sigma_xx(folder: Path) -> float:
    lines = (folder / "output" / "tstress").read_text().splitlines()
    return float(lines[1].split()[lines[0].split().index("sig_xx")]) * 1e-6      # MPa


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--law", choices=("large_dens", "plastic"), default="large_dens")
    ap.add_argument("--work", type=Path, default=Path("/tmp/restart_from_dp3d"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    d = a.work / "dp3D"
    write_case(d, a.law, 0.1, 0.0, 120e9)
    text = (d / "input_dp3D").read_text().replace(
        "# writing contact history files:\nnone", "# writing contact history files:\nend")
    (d / "input_dp3D").write_text(text)
    (d / "log").write_text("start\n")
    env = dict(os.environ, PATH=f"{a.dp3d_dir}:{os.environ.get('PATH', '')}")
    subprocess.run(f"ulimit -s unlimited; {a.dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                   shell=True, cwd=d, check=True, env=env)
    histc = sorted(d.glob("_*_histc"))[-1]
    coord = d / f"_coord{histc.name[1:5]}"
    rows = (d / "tstress").read_text().splitlines()
    end = float(rows[-1].split()[rows[0].split().index("C11sigxx")])
    results = {}
    for name, with_history in (("with its _histc", True), ("without it", False)):
        case = a.work / name.replace(" ", "_")
        case.mkdir()
        shutil.copy(coord, case / "restart")
        if with_history:
            shutil.copy(histc, case / "restart_histc")
        shutil.copy(d / "chain4_voronoi_dens", case / "restart_voronoi_dens")
        lines = []
        for ln in text.splitlines():
            lines.append("restart" if ln == "chain4" else
                         "timestep>=10" if ln.startswith("epsilon>=") else ln)
        (case / "input_dp3D").write_text("\n".join(lines) + "\n")
        subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(case)], check=True,
                       capture_output=True)
        results[name] = first_sigma_xx(case)
    print(f"{a.law}: dp3D 3.6's last sigma_xx {end:.4f} MPa ({coord.name}, {histc.name})")
    for name, value in results.items():
        print(f"  dp3d-lmp restarted {name}: first sigma_xx {value:.4f} MPa "
              f"({value / end:.5f} of dp3D's)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
