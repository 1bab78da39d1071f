"""What dp3D 3.6's vmax= control holds, and what its log's inertia is, read off its own runs.

    python benchmarks/dp3d_vmax_inertia.py RELEASE [--work DIR]

RELEASE: a copy of the public release (its dp3D/ executables and dp3D_examples/). On the
release's closedie_compact, with dp3D_seq:

- vmax=V, ctrl_fact=100 at epszdot=-1e-5 (so that the rate keeps off its bounds), to a
  density of 0.645 with a _coord every 0.0002: the largest particle speed of each _coord,
  |v| T0 / L0 with T0 = 1e6 s and L0 the mean radius (dp3D's units, translators/units.py),
  as a geometric mean, a median and the RMS of log10(speed / V), for V = 100 and 50. That
  speed is what the control holds (docs/numerics.md); the largest velocity component is
  printed beside it;
- the log's inertia of each block over |rate| L0 sqrt(rho_s / p), rho_s dp3D's scaled
  density from its printed ups(1) in the units its log prints (ups(1) ro(1) S0 T0^2 /
  (rho0 L0^2), docs/outputs.md): the factor F of dp3d_lmp/dp3d_log.py, for the release's
  input and for E(1) ten times, upscale(1)=2, and the rate a thousand times.

Each run takes 10-60 s on this 2-core machine.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_dp3d import prepare, run_dp3d, set_in_class  # noqa: E402

T0 = 1.0e6                       # s, dp3D's time unit with mass upscaling
RHO0 = 0.7e23                    # g/mm3, dp3D's density unit


def closedie(release: Path, folder: Path, control: str | None, edits: dict[str, str],
             end: float, coords: str) -> Path:
    """The release's closedie_compact in FOLDER, with its control of the rates, keyword
    values replaced (name -> value), its end density and _coord schedule."""
    prepare(release / "dp3D_examples" / "closedie_compact", folder, end)
    p = folder / "input_dp3D"
    text = p.read_bytes().decode("latin-1")
    text = set_in_class(text, "writing coordinate files", [coords])
    if control:
        text = set_in_class(text, "control of strain-rates for quasi-static conditions",
                            control.split())
    for name, value in edits.items():
        text, n = re.subn(rf"^{re.escape(name)}=\S+", f"{name}={value}", text, flags=re.M)
        if n != 1:
            raise SystemExit(f"{name}= is not once in the input")
    p.write_bytes(text.encode("latin-1"))
    return folder


def largest_speeds(folder: Path) -> tuple[np.ndarray, np.ndarray]:
    """Per _coord after the first: the largest |v| and the largest |v_k|, in L0 / T0."""
    speed, component = [], []
    for f in sorted(folder.glob("_coord[0-9][0-9][0-9][0-9]"))[1:]:
        lines = f.read_text().splitlines()
        mean_radius = float(lines[0].split()[-1])
        v = np.array([[float(x) for x in ln.split()[7:10]] for ln in lines[3:]
                      if len(ln.split()) > 20])
        speed.append(np.sqrt((v ** 2).sum(1)).max() * T0 / mean_radius)
        component.append(np.abs(v).max() * T0 / mean_radius)
    return np.array(speed), np.array(component)


def inertia_factors(folder: Path, ro: float) -> np.ndarray:
    """Each log block's inertia over |rate| L0 sqrt(rho_s / p), rho_s from its ups(1)."""
    log = (folder / "log").read_text()
    units = dict(re.findall(r"^(length|stress) \((?:mm|Pa)\):\s+(\S+)", log, re.M))
    length, stress = float(units["length"]) * 1e-3, float(units["stress"])
    out = []
    for block in re.split(r"^istep", log, flags=re.M)[1:]:
        m = {k: re.search(rf"{k}\s+(\S+)", block) for k in ("strnz", "ups\\(1\\)",
                                                           "pressure", "inertia")}
        if not all(m.values()):
            continue
        rate, ups, p, inertia = (float(m[k].group(1)) for k in m)
        if rate == 0.0 or p <= 0.0 or inertia == 0.0:
            continue
        scaled = ups * ro / RHO0 * stress * T0 ** 2 / length ** 2       # kg/m3
        out.append(inertia / (abs(rate) * length * math.sqrt(scaled / (p * 1e6))))
    return np.array(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("release", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_vmax_inertia"))
    args = ap.parse_args()
    exe = args.release / "dp3D"
    print("vmax= on the release's closedie_compact, epszdot=-1e-5, ctrl_fact=100:")
    print(f"{'vmax':>6s} {'files':>6s} {'geo mean':>9s} {'median':>8s} {'RMS log':>8s} "
          f"{'component':>10s}")
    for target in (100.0, 50.0):
        run = closedie(args.release, args.work / f"vmax{target:g}",
                       f"vmax={target:.1f} ctrl_fact=100.", {"epszdot": "-0.1000E-04"},
                       0.645, "density=0.0002")
        run_dp3d(run, exe)
        speed, component = largest_speeds(run)
        logs = np.log10(speed / target)
        print(f"{target:6.0f} {len(speed):6d} {np.exp(np.log(speed).mean()):9.2f} "
              f"{np.median(speed):8.2f} {np.sqrt((logs ** 2).mean()):8.3f} "
              f"{np.exp(np.log(component).mean()):10.2f}")
    print("\nthe log's inertia over |rate| L0 sqrt(rho_s / p) (F), its blocks to 0.64:")
    print(f"{'case':28s} {'blocks':>6s} {'median':>8s} {'min':>8s} {'max':>8s}")
    cases = {"the release's input": {}, "E(1) x 10": {"E(1)": "0.1200E+13"},
             "upscale(1)=2": {"upscale(1)": "0.2000E+01"},
             "epszdot x 1000": {"epszdot": "-0.1000E-02"}}
    for name, edits in cases.items():
        run = closedie(args.release, args.work / re.sub(r"\W+", "_", name), None, edits,
                       0.64, "density=0.01")
        run_dp3d(run, exe)
        f = inertia_factors(run, 0.8706e-2)
        print(f"{name:28s} {len(f):6d} {np.median(f):8.4f} {f.min():8.4f} {f.max():8.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
