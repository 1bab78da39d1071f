"""The unloading exercise of guide 2.7 in dp3D 3.6 and in dp3d-lmp, from a large_dens run.

    python benchmarks/unload_large_dens.py WORK [--dp3d-dir DIR] [--stop -50.E+06]

WORK is the folder of `benchmarks/compare_dp3d_large_dens.py` (its with/dp3d and with/lmp
runs of the release's large_dens case to 0.90, each with its last _coordNNNN and
_NNNN_histc). As the guide's exercise says, each code's last coordinate file becomes
`cloud`, the packing's initial densities `cloud_voronoi_dens`, and the input imposes a
tensile strain rate epszdot=0.1000E-04 until sigzz>=-50.E+06; the contact history goes
with it (`cloud_histc`; dp3D reads it as dp3d-lmp does). Three unloadings run: dp3D from
its own state, dp3d-lmp from its own, and dp3d-lmp from dp3D's (its dp3D 3.6 _histc). Prints
sigma_zz against the axial strain for each: an elastic unloading is a straight line whose
slope is the compact's unloading modulus, and the run stops at -50 MPa.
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
from compare_dp3d import set_in_class  # noqa: E402


def unloading_case(src: Path, state: Path, folder: Path, stop: str) -> None:
    """folder: the exercise's case from the run in state (its last _coord and _histc)."""
    coords = sorted(p for p in state.glob("_coord*") if p.name[6:].isdigit())
    last = coords[-1]
    folder.mkdir(parents=True)
    shutil.copy(last, folder / "cloud")
    shutil.copy(state / f"_{last.name[6:]}_histc", folder / "cloud_histc")
    shutil.copy(src / "pack_voronoi_dens", folder / "cloud_voronoi_dens")
    text = (src / "input_dp3D").read_bytes().decode("latin-1")
    text = set_in_class(text, "coordinate file", ["cloud"])
    text = set_in_class(text, "simulation termination", [f"sigzz>={stop}"])
    text = set_in_class(text, "writing output files", ["epsilon=0.5000E-03"])
    text = text.replace("epszdot=-0.1000E-03", "epszdot=0.1000E-04")
    (folder / "input_dp3D").write_bytes(text.encode("latin-1"))


# dp3D 3.6 prints C4epsz as (1 + the cylinders along z) times the strain (docs/outputs.md,
# "Strains"), dp3d-lmp too: this case has one cylinder
PRINTED_PER_STRAIN = 2.0


def curve(folder: Path, dp3d: bool) -> list[tuple[float, float]]:
    """(axial strain, sigma_zz in MPa) per row: the strain from the printed C4epsz of
    either code, the stress of the top piston."""
    lines = (folder / "tstress").read_text().splitlines()
    head = lines[0].split()
    rows = [[float(v) for v in ln.split()] for ln in lines[1:] if ln.strip()]
    eps = [r[head.index("C4epsz")] / PRINTED_PER_STRAIN for r in rows]
    if dp3d:     # the piston's stress, from dp3D's object file (walls against walls)
        obj = (folder / "object").read_text().splitlines()
        oh = obj[0].split()
        orows = [[float(v) for v in ln.split()] for ln in obj[1:] if ln.strip()]
        assert len(orows) == len(rows)      # one object row per tstress row
        return [(e, -o[oh.index("2sigz(MPa)")]) for e, o in zip(eps, orows, strict=True)]
    return [(e, r[head.index("sig_zz")] * 1e-6) for e, r in zip(eps, rows, strict=True)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("work", type=Path)
    ap.add_argument("--dp3d-dir", type=Path, default=Path("/work/dp3d_release/dp3D"))
    ap.add_argument("--stop", default="-50.E+06")
    a = ap.parse_args()
    src, out = a.work / "with" / "src", a.work / "unload"
    if out.exists():
        shutil.rmtree(out)
    runs = {"dp3D from dp3D": (a.work / "with" / "dp3d", True),
            "dp3d-lmp from dp3d-lmp": (a.work / "with" / "lmp", False),
            "dp3d-lmp from dp3D": (a.work / "with" / "dp3d", False)}
    curves = {}
    for name, (state, is_dp3d) in runs.items():
        case = out / name.replace(" ", "_")
        unloading_case(src, state, case, a.stop)
        if is_dp3d:
            (case / "log").write_text("start\n")
            env = dict(os.environ, PATH=f"{a.dp3d_dir}:{os.environ.get('PATH', '')}")
            subprocess.run(f"ulimit -s unlimited; {a.dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                           shell=True, cwd=case, check=True, env=env)
            curves[name] = curve(case, True)
        else:
            subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(case)],
                           check=True, capture_output=True)
            curves[name] = curve(case / "output", False)
    for name, pts in curves.items():
        (e0, s0), (e1, s1) = pts[0], pts[-1]
        print(f"{name:24s} sigma_zz {s0:9.2f} -> {s1:8.2f} MPa over eps_zz {e0:.5f} -> "
              f"{e1:.5f}: slope {(s1 - s0) / (e1 - e0) / 1e3:8.2f} GPa, {len(pts)} rows")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
