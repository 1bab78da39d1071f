"""The unloading exercise of guide 2.7 in dp3D 3.6 and in dp3d-lmp, from a large_dens run.

    python benchmarks/unload_large_dens.py WORK [--dp3d-dir DIR] [--stop -50.E+06]
        [--reload-to 0.95] [--png FILE] [--lmp-options '--tangential-slip whole']

WORK is the folder of `benchmarks/compare_dp3d_large_dens.py` (its with/dp3d and with/lmp
runs of the release's large_dens case to 0.90, each with its last _coordNNNN and
_NNNN_histc). As the guide's exercise says, each code's last coordinate file becomes
`cloud`, the packing's initial densities `cloud_voronoi_dens`, and the input imposes a
tensile strain rate epszdot=0.1000E-04 until sigzz>=-50.E+06; the contact history goes
with it (`cloud_histc`; dp3D reads it as dp3d-lmp does). Three unloadings run: dp3D from
its own state, dp3d-lmp from its own, and dp3d-lmp from dp3D's (its dp3D 3.6 _histc). Prints
sigma_zz against the axial strain for each: an elastic unloading is a straight line whose
slope is the compact's unloading modulus, and the run stops at -50 MPa. Then the
guide's second exercise: each unloaded state is reloaded at epszdot=-0.1000E-04 to
density>=0.95 (--reload-to), and --png draws both stages.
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


def restart_case(src: Path, state: Path, folder: Path, stop: str, rate: str) -> None:
    """folder: a case from the last _coord and _histc of the run in state (its output
    folder), the packing's initial densities, and the source input with the termination
    stop and the axial strain rate rate."""
    coords = sorted(p for p in state.glob("_coord*") if p.name[6:].isdigit())
    last = coords[-1]
    folder.mkdir(parents=True)
    shutil.copy(last, folder / "cloud")
    shutil.copy(state / f"_{last.name[6:]}_histc", folder / "cloud_histc")
    shutil.copy(src / "pack_voronoi_dens", folder / "cloud_voronoi_dens")
    text = (src / "input_dp3D").read_bytes().decode("latin-1")
    text = set_in_class(text, "coordinate file", ["cloud"])
    text = set_in_class(text, "simulation termination", [stop])
    text = set_in_class(text, "writing output files", ["epsilon=0.5000E-03"])
    text = text.replace("epszdot=-0.1000E-03", f"epszdot={rate}")
    (folder / "input_dp3D").write_bytes(text.encode("latin-1"))


def run_case(case: Path, is_dp3d: bool, dp3d_dir: Path, options: tuple[str, ...] = ()
             ) -> Path:
    """Runs the case in its code (dp3d-lmp with options); returns its outputs' folder."""
    if is_dp3d:
        (case / "log").write_text("start\n")
        env = dict(os.environ, PATH=f"{dp3d_dir}:{os.environ.get('PATH', '')}")
        subprocess.run(f"ulimit -s unlimited; {dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                       shell=True, cwd=case, check=True, env=env)
        return case
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(case), *options],
                   check=True, capture_output=True)
    return case / "output"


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
    ap.add_argument("--reload-to", default="0.95", help="the reloading's end density")
    ap.add_argument("--png", type=Path)
    ap.add_argument("--lmp-options", default="",
                    help="dp3d-lmp's options, e.g. '--tangential-slip whole'")
    a = ap.parse_args()
    options = tuple(a.lmp_options.split())
    src, out = a.work / "with" / "src", a.work / "unload"
    if out.exists():
        shutil.rmtree(out)
    runs = {"dp3D from dp3D": (a.work / "with" / "dp3d", True),
            "dp3d-lmp from dp3d-lmp": (a.work / "with" / "lmp", False),
            "dp3d-lmp from dp3D": (a.work / "with" / "dp3d", False)}
    curves = {}
    for name, (state, is_dp3d) in runs.items():
        case = out / name.replace(" ", "_")
        restart_case(src, state, case, f"sigzz>={a.stop}", "0.1000E-04")
        unloaded = run_case(case, is_dp3d, a.dp3d_dir, options)
        # guide 2.7's second exercise: reload from the unloading's last state
        again = case / "reload"
        restart_case(src, unloaded, again, f"density>={a.reload_to}", "-0.1000E-04")
        reloaded = run_case(again, is_dp3d, a.dp3d_dir, options)
        unload, reload = curve(unloaded, is_dp3d), curve(reloaded, is_dp3d)
        end = unload[-1][0]
        curves[name] = (unload, [(end + e, sig) for e, sig in reload])
    for name, (unload, reload) in curves.items():
        (e0, s0), (e1, s1) = unload[0], unload[-1]
        print(f"{name:24s} unloading: sigma_zz {s0:9.2f} -> {s1:8.2f} MPa over eps_zz "
              f"{e0:.5f} -> {e1:.5f}: slope {(s1 - s0) / (e1 - e0) / 1e3:8.2f} GPa")
        (e2, s2), (e3, s3) = reload[0], reload[-1]
        print(f"{'':24s} reloading: sigma_zz {s2:9.2f} -> {s3:8.2f} MPa over eps_zz "
              f"{e2:.5f} -> {e3:.5f}; back at the start's stress at eps_zz "
              f"{next((e for e, sig in reload if sig <= s0), float('nan')):.5f}")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for (name, (unload, reload)), color in zip(curves.items(), ("k", "C0", "C1"),
                                                   strict=True):
            ax.plot([e for e, _ in unload], [-s for _, s in unload], color=color, label=name)
            ax.plot([e for e, _ in reload], [-s for _, s in reload], color=color, ls="--")
        ax.set_xlabel("axial strain from the state at 0.90 (true, tension positive)")
        ax.set_ylabel("axial stress, compression (MPa)")
        ax.set_title("guide 2.7: unloading to 50 MPa (solid), reloading to "
                     f"{a.reload_to} (dashed)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
