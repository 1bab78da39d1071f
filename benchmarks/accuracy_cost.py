"""What accuracy costs: sweep one numerical knob at a time around the defaults, record
wall time, step count and the error against a converged reference run; regenerates
docs/accuracy_cost.md and its Pareto plots (issue: accuracy, cost and throughput).

Scenes (small enough for a sweep on a laptop core):
- jamming (guide 2.2): a gas of N spheres (examples/elastic_compaction's gas200 for
  N = 200, the same recipe otherwise) compacted under a pressure of 1 MPa until the
  volumetric rate falls below 1e-8 /s; error: final relative density and mean
  coordination against the reference.
- closedie (guide 2.3): the jammed packing of the default jamming run, compacted in a
  close die in the elasto_plasticity mode (sigy 400 MPa, shear friction 0.1) to 0.70;
  error: max and RMS relative deviation of sigma_zz(rho) on a density grid.

    python benchmarks/accuracy_cost.py [--particles N] [--write-doc]
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from machine import describe

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
DEFAULTS = {"safe_dt": 0.1, "upscale": 1.0, "rate": 1.0e-4, "damping": 0.05,
            "kin_energy": 0.0}
CTRL_FACT = 100.0       # the guide's value (2.9) for the kin_energy variants
# one knob at a time; the reference is the converged corner (smaller step, lighter mass)
VARIANTS = [
    ("default", {}),
    ("reference", {"safe_dt": 0.025, "upscale": 0.1}),
    ("safe_dt 0.05", {"safe_dt": 0.05}),
    ("safe_dt 0.2", {"safe_dt": 0.2}),
    ("upscale(1) 0.3", {"upscale": 0.3}),
    ("upscale(1) 10", {"upscale": 10.0}),
    ("strain rate x10", {"rate": 1.0e-3}),
    ("damping 0.01", {"damping": 0.01}),
    ("damping 0.2", {"damping": 0.2}),
    ("kin_energy 1e-8", {"kin_energy": 1.0e-8}),
    ("kin_energy 1e-7", {"kin_energy": 1.0e-7}),
    # the open question of docs/accuracy_cost.md: a three times slower loading with the
    # masses held (the computed upscaling grows as 1/rate^2, upscale(1) takes it back)
    ("rate /3, masses held", {"rate": 1.0e-4 / 3.0, "upscale": 1.0 / 9.0}),
]
# above 400 spheres, left out unless --all: the kin_energy 1e-8 close die (55 times the
# default's steps at 200 and 400 spheres: hours at 4000) and the kin_energy runs from a
# gas, which stall at 1/ctrl_fact until their time limit at every size measured; and the
# slower loading at held masses of the jamming (the open question is the close die's)
LARGE_SKIP = {("closedie", "kin_energy 1e-8"), ("jamming", "kin_energy 1e-8"),
              ("jamming", "kin_energy 1e-7"), ("jamming", "rate /3, masses held")}
# --quick (for large packings): the cheaper knobs only, against a reference of half the
# default's time step (2 times its steps, not 12), so its errors are lower bounds; the
# kin_energy variants, which the smaller sweeps show to be slower (and to stall from a
# gas), are left out
QUICK_VARIANTS = [
    ("default", {}),
    ("reference", {"safe_dt": 0.05}),
    ("safe_dt 0.2", {"safe_dt": 0.2}),
    ("upscale(1) 10", {"upscale": 10.0}),
]


def edit(text: str, pairs: list[tuple[str, str]]) -> str:
    for a, b in pairs:
        assert a in text, a
        text = text.replace(a, b)
    return text


def knobs(k: dict[str, float]) -> list[tuple[str, str]]:
    v = {**DEFAULTS, **k}
    return [("safe_dt=0.1000E+00", f"safe_dt={v['safe_dt']:.4E}"),
            ("upscale(1)=0.1000E+01", f"upscale(1)={v['upscale']:.4E}"),
            ("damping=0.5000E-01", f"damping={v['damping']:.4E}")]


def with_control(text: str, k: dict[str, float]) -> str:
    """The kin_energy= control (guide 2.9) in place of the 'none' of its block."""
    target = {**DEFAULTS, **k}["kin_energy"]
    if not target:
        return text
    lines = text.splitlines()
    start = next(i for i, x in enumerate(lines) if x.startswith("# control of strain-rates"))
    i = next(i for i in range(start, len(lines)) if lines[i].strip() == "none")
    lines[i] = f"kin_energy={target:.4E}\nctrl_fact={CTRL_FACT:.4E}"
    return "\n".join(lines) + "\n"


def gas(n: int, path: Path, seed: int = 2) -> None:
    """A random gas of n non-overlapping spheres at relative density 0.30, the recipe of
    examples/elastic_compaction/make_coord.py (random sequential placement in a periodic
    cube, radius 50 microm +-5 %)."""
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, in_millimetres, write_coord

    rng = np.random.default_rng(seed)
    radii = np.sort(50.0e-6 * (1.0 + 0.05 * (2.0 * rng.random(n) - 1.0)))[::-1]
    side = float((np.sum(4.0 / 3.0 * np.pi * radii ** 3) / 0.30) ** (1.0 / 3.0))
    xs = np.zeros((n, 3))
    for k, r in enumerate(radii):
        while True:
            x = (rng.random(3) - 0.5) * side
            d = xs[:k] - x
            d -= side * np.round(d / side)
            if not np.any(np.einsum("ij,ij->i", d, d) < (r + radii[:k]) ** 2):
                xs[k] = x
                break
    parts = tuple(Particle(1, "cu", *map(float, xs[k]), float(radii[k]), tagged=(k < 2))
                  for k in range(n))
    h = side / 2.0
    packing = CoordFile(box=(-h, -h, -h, h, h, h), particles=parts)
    write_coord(in_millimetres(packing, "m"), str(path))          # dp3D 3.6's layout, mm


def slug(name: str) -> str:
    return "".join(c if c.isalnum() or c in "._" else "_" for c in name)


def rate(k: dict[str, float]) -> str:
    return f"{-{**DEFAULTS, **k}['rate']:.4E}"


def run(case: Path) -> tuple[float, int, Path]:
    """Run a case on one core; a case that finished before (its done.json, under --keep)
    is not run again."""
    done = case / "done.json"
    if done.exists():
        d = json.loads(done.read_text())
        return d["wall"], d["steps"], case / "output"
    t0 = time.perf_counter()
    # the fixed step and masses: safe_dt is the knob swept (below 0.1 the default step is
    # dp3D's adaptive one, and the default masses follow the pressure, docs/numerics.md)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), "--overwrite", "--time-step",
                          "rayleigh", "--mass-scaling", "fixed"], capture_output=True,
                         text=True)
    wall = time.perf_counter() - t0
    if out.returncode != 0:
        raise SystemExit(out.stdout + out.stderr)
    rows = (case / "output" / "tstress").read_text().splitlines()
    steps = int(float(rows[-1].split()[rows[0].split().index("timestep")]))
    done.write_text(json.dumps({"wall": wall, "steps": steps}))
    return wall, steps, case / "output"


def jamming_case(work: Path, name: str, k: dict[str, float], packing: Path | None) -> Path:
    case = work / "jam" / slug(name)
    if (case / "done.json").exists():
        return case
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(ROOT / "examples" / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    if packing is not None:
        (case / "gas200").write_text(packing.read_text())
    p = case / "input_dp3D"
    pairs = knobs(k) + [("density>=0.6700E+00", "epsvdot<=0.1000E-07\ntime>=0.2000E+05"),
                        ("epsxdot=-0.1000E-03", f"epsxdot={rate(k)}"),
                        ("epsydot=-0.1000E-03", f"epsydot={rate(k)}"),
                        ("epszdot=-0.1000E-03", f"epszdot={rate(k)}\npressure=0.1000E+07")]
    p.write_text(with_control(edit(p.read_text(), pairs), k))
    return case


def closedie_case(work: Path, name: str, k: dict[str, float], packing: Path) -> Path:
    case = work / "closedie" / slug(name)
    if (case / "done.json").exists():
        return case
    shutil.rmtree(case, ignore_errors=True)
    case.mkdir(parents=True)
    (case / "gas200").write_text(packing.read_text())
    text = (ROOT / "examples" / "elastic_compaction" / "input_dp3D").read_text()
    text = edit(text, knobs(k) + [
        ("\njamming\n", "\nelasto_plasticity\n"), ("density>=0.6700E+00", "density>=0.7000E+00"),
        ("density=0.2000E-02", "density=0.1000E-02"), ("\nHertz_Mindlin\n", "\nshear\n"),
        ("E(1)=0.2000E+12", "E(1)=0.1200E+12"), ("poisson(1)=0.3000E+00", "poisson(1)=0.3400E+00"),
        ("frict(1,1)=0.", "frict(1,1)=0.1"),
        ("epsxdot=-0.1000E-03\nepsydot=-0.1000E-03\nepszdot=-0.1000E-03",
         f"epsxdot=0.\nepsydot=0.\nepszdot={rate(k)}"),
        ("# friction parameters:", "# plastic parameters (Pa for stress):\nsigy(1)=0.4000E+09\n"
         "Mstrain=0.\n\n# friction parameters:")])
    (case / "input_dp3D").write_text(with_control(text, k))
    return case


def table_of(path: Path) -> dict[str, np.ndarray]:
    lines = path.read_text().splitlines()
    head = lines[0].split()
    rows = np.array([list(map(float, x.split())) for x in lines[1:]])
    return {h: rows[:, i] for i, h in enumerate(head)}


def curve_error(out: Path, ref: Path) -> tuple[float, float]:
    """Max and RMS of |sigma_zz - ref| / |ref| on a density grid where the reference carries
    at least 5 % of its final stress."""
    a, b = table_of(out / "tstress"), table_of(ref / "tstress")
    lo = b["density"][np.argmax(np.abs(b["sig_zz"]) > 0.05 * abs(b["sig_zz"][-1]))]
    grid = np.linspace(max(lo, a["density"][0]), min(a["density"][-1], b["density"][-1]), 50)
    sa = np.interp(grid, a["density"], a["sig_zz"])
    sb = np.interp(grid, b["density"], b["sig_zz"])
    rel = np.abs(sa - sb) / np.abs(sb)
    return float(rel.max()), float(math.sqrt(np.mean(rel ** 2)))


def last_packing(out: Path) -> Path:
    """The last _coordNNNN file a run wrote: the packing the next scene starts from."""
    return sorted(p for p in out.glob("_coord*") if p.name[6:].isdigit())[-1]


def final_state(out: Path) -> tuple[float, float]:
    z = table_of(out / "zave")
    return float(z["density"][-1]), float(z["z_mean"][-1])


def pareto_png(rows: list[dict], key: str, label: str, path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5), dpi=110)
    for r in rows:
        if r["name"] == "reference":
            continue
        ax.scatter(r["wall"], max(r[key], 1e-6), s=40,
                   color="tab:red" if r["name"] == "default" else "tab:blue")
        ax.annotate(r["name"], (r["wall"], max(r[key], 1e-6)), textcoords="offset points",
                    xytext=(5, -12) if r["name"] == "default" else (5, 4), fontsize=9)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time (s, one core)", fontsize=11)
    ax.set_ylabel(label, fontsize=11)
    ax.set_title(title, fontsize=11)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--particles", type=int, default=200)
    ap.add_argument("--quick", action="store_true",
                    help="the cheaper variants only, against a safe_dt 0.05 reference")
    ap.add_argument("--all", action="store_true",
                    help="above 400 spheres, also the variants of LARGE_SKIP")
    ap.add_argument("--jobs", type=int, default=1,
                    help="cases run at once, each on one core")
    ap.add_argument("--keep", type=Path,
                    help="work in this folder and keep it; finished cases are not rerun")
    ap.add_argument("--write-doc", action="store_true")
    args = ap.parse_args()
    n = args.particles
    variants = QUICK_VARIANTS if args.quick else VARIANTS
    skip = LARGE_SKIP if n > 400 and not args.all and not args.quick else set()
    jam_variants = [(a, k) for a, k in variants if ("jamming", a) not in skip]
    die_variants = [(a, k) for a, k in variants if ("closedie", a) not in skip]
    with tempfile.TemporaryDirectory() as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        start = None
        if n != 200:
            start = work / f"gas{n}"
            if not start.exists():
                gas(n, start)
        jam_rows, die_rows, outs, die_outs = sweep(work, jam_variants, die_variants, start,
                                                   args.jobs)
        ref_phi, ref_z = final_state(outs["reference"])
        for r in jam_rows:
            phi, z = final_state(outs[r["name"]])
            r.update(phi=phi, z=z, err_phi=abs(phi - ref_phi), err_z=abs(z - ref_z))
        for r in die_rows:
            r["max"], r["rms"] = curve_error(die_outs[r["name"]], die_outs["reference"])
    docs = ROOT / "docs"
    suffix = "" if n == 200 else f"_{n}"
    pareto_png(jam_rows, "err_phi", "|phi - phi_ref| at the end",
               docs / f"accuracy_jamming{suffix}.png",
               f"jamming ({n} spheres, 1 MPa): error against cost")
    pareto_png(die_rows, "rms", "RMS relative error of sigma_zz(rho)",
               docs / f"accuracy_closedie{suffix}.png",
               f"close-die to 0.70 ({n} spheres): error against cost")
    jam = ["| run | wall (s) | steps | final phi | final Z | abs(phi - phi_ref) | abs(Z - Z_ref) |",
           "|---|---|---|---|---|---|---|"]
    jam += [f"| {r['name']} | {r['wall']:.1f} | {r['steps']} | {r['phi']:.4f} | {r['z']:.3f} | "
            f"{r['err_phi']:.1e} | {r['err_z']:.2f} |" for r in jam_rows]
    die = ["| run | wall (s) | steps | max rel. error of sigma_zz | RMS rel. error |",
           "|---|---|---|---|---|"]
    die += [f"| {r['name']} | {r['wall']:.1f} | {r['steps']} | {r['max']:.1e} | {r['rms']:.1e} |"
            for r in die_rows]
    note = ("\n\nQuick sweep: the reference is safe_dt 0.05 (half the default's time step, "
            "the computed upscaling), not the converged corner, so the errors are lower "
            "bounds." if args.quick else "")
    text = (f"### Jamming, {n} spheres{note}\n\n" + "\n".join(jam)
            + f"\n\n### Close-die compaction, {n} spheres\n\n" + "\n".join(die))
    print(text)
    if args.write_doc:
        command = ("python benchmarks/accuracy_cost.py"
                   + (f" --particles {n}" if n != 200 else "") + (" --quick" if args.quick else "")
                   + (f" --jobs {args.jobs}" if args.jobs > 1 else ""))
        cores = "one core" if args.jobs == 1 else f"{args.jobs} cases at once, one core each"
        write_doc(docs / "accuracy_cost.md", n, text, command, cores)


def sweep(work: Path, jam_variants: list, die_variants: list, start: Path | None,
          jobs: int) -> tuple[list[dict], list[dict], dict, dict]:
    """Run every case, jobs at a time; the close-die cases start from the default jamming
    run's last packing, so they are queued once it has ended. Longest cases first."""
    def timed(scene: str, name: str, case: Path) -> tuple[float, int, Path]:
        wall, steps, out = run(case)
        print(f"{scene} {name}: {wall:.1f} s, {steps} steps", file=sys.stderr, flush=True)
        return wall, steps, out

    def by_cost(v: list) -> list:
        # steps grow as 1/safe_dt and 1/sqrt(upscale), the kin_energy runs' by far most
        cost = {a: (1e3 if k.get("kin_energy") else 1.0) / k.get("safe_dt", 0.1)
                / math.sqrt(k.get("upscale", 1.0)) for a, k in v}
        return sorted(v, key=lambda x: (x[0] != "default", -cost[x[0]]))

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        jam = {a: pool.submit(timed, "jamming", a, jamming_case(work, a, k, start))
               for a, k in by_cost(jam_variants)}
        default_out = jam["default"].result()[2]
        packing = last_packing(default_out)
        die = {a: pool.submit(timed, "closedie", a, closedie_case(work, a, k, packing))
               for a, k in by_cost(die_variants)}
        jam_res = {a: f.result() for a, f in jam.items()}
        die_res = {a: f.result() for a, f in die.items()}
    order = [a for a, _ in jam_variants]
    jam_rows = [{"name": a, "wall": jam_res[a][0], "steps": jam_res[a][1]} for a in order]
    order = [a for a, _ in die_variants]
    die_rows = [{"name": a, "wall": die_res[a][0], "steps": die_res[a][1]} for a in order]
    return (jam_rows, die_rows, {a: r[2] for a, r in jam_res.items()},
            {a: r[2] for a, r in die_res.items()})


def write_doc(doc: Path, key: str | int, text: str, command: str,
              cores: str = "one core") -> None:
    """Replace the measured section `key` (between its two markers) in the doc."""
    begin, end = f"<!-- measured {key} -->", f"<!-- end {key} -->"
    old = doc.read_text()
    if begin not in old:
        raise SystemExit(f"{doc} has no '{begin}' marker")
    head, _, rest = old.partition(begin)
    _, _, tail = rest.partition(end)
    doc.write_text(f"{head}{begin}\n\nMeasured {time.strftime('%Y-%m-%d')} by `{command} "
                   f"--write-doc`, {cores} of: {describe()}.\n\n"
                   f"{text}\n\n{end}{tail}")


if __name__ == "__main__":
    main()
