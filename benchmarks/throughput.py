"""Throughput of dp3d-lmp's paths, as ratios measured in one run; regenerates
docs/performance.md (issue: accuracy, cost and throughput).

Scene: the end of examples/elastic_compaction (jammed at a relative density of 0.67),
replicated REP^3 times (REP=4: 12,800 spheres), periodic, under fix deform (isostatic
compression), fix nve/sphere and fix damping/cundall, 1 core unless said.

    python benchmarks/throughput.py [--rep 4] [--steps 1000] [--write-doc] [--profile]

Tables: particle-steps/s of each pair path against native pair granular; the cost of an
all-on translation against the minimal one; memory per particle (LAMMPS's own count of
its allocations, neighbour lists and contact history included); the driver's overhead
over lmp -in; 1 against 2 MPI ranks; with --profile, where the time goes (valgrind
callgrind, which counts instructions and is not disturbed by a noisy machine).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from machine import describe

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
E, NU, MU = 2.0e11, 0.3, 0.3
ESTAR = E / (2.0 * (1.0 - NU * NU))
GSTAR = E / (4.0 * (2.0 - NU) * (1.0 + NU))
SIGY = 4.0e8                   # plastic paths: yield stress of the material (Pa)
# (name, setup lines, pair lines); the native twin of each of ours is the row before it
PATHS = [
    ("native hertz/material, frictionless", ["comm_modify vel yes"],   # granular needs it
     ["pair_style granular", f"pair_coeff * * hertz/material {E!r} 0.0 {NU!r} tangential "
      "linear_nohistory 0.0 0.0 damping velocity"]),
    ("dp3d hertz, frictionless", [], ["pair_style dp3d", f"pair_coeff * * hertz {ESTAR!r}"]),
    ("native hertz/material + mindlin/force", ["comm_modify vel yes"],
     ["pair_style granular", f"pair_coeff * * hertz/material {E!r} 0.0 {NU!r} tangential "
      f"mindlin/force NULL 0.0 {MU} damping velocity"]),
    ("dp3d hertz + mindlin (affine slip)", ["comm_modify vel yes"],
     ["pair_style dp3d affine yes", f"pair_coeff * * hertz {ESTAR!r} mindlin {GSTAR!r} {MU}"]),
    ("native mdr + mindlin (plastic)", ["comm_modify vel yes", "newton off"],
     ["pair_style granular", f"pair_coeff * * mdr {E!r} {NU!r} {SIGY!r} 0.0 0.5 0.5 "
      f"tangential mindlin NULL 0.0 {MU} damping mdr 1"]),
    ("dp3d plastic + mindlin (affine slip)", ["comm_modify vel yes"],
     ["pair_style dp3d affine yes", f"pair_coeff * * hertz {ESTAR!r} plastic {SIGY / 2!r} 0.0 "
      f"mindlin {GSTAR!r} {MU}"]),
]
# the scene's own translation against a deliberately all-on one of the same scene
ALL_ON = ("dp3d all on: mindlin + jkr + material stress, statistics every step",
          ["comm_modify vel yes"],
          ["pair_style dp3d affine yes material_stress yes",
           f"pair_coeff * * hertz {ESTAR!r} jkr 0.01 mindlin {GSTAR!r} {MU}",
           "compute st all dp3d/state", "compute ms all dp3d/material_stress",
           "compute ct all dp3d/contacts", "compute erot all erotate/sphere",
           "thermo_style custom step press c_st[1] c_ms[3] c_erot", "thermo 1"])


# laws without a kernel of their own (issue 15): the release's closedie_compact uses the
# first; with the hot paths of PATHS, timed with 'kernel generic' too
GENERIC_PATHS = [
    ("dp3d plastic + shear (affine slip)", ["comm_modify vel yes"],
     ["pair_style dp3d affine yes", f"pair_coeff * * hertz {ESTAR!r} plastic {SIGY / 2!r} 0.0 "
      f"shear {GSTAR!r} {MU}"]),
    ("dp3d hertz + jkr + mindlin (affine slip)", ["comm_modify vel yes"],
     ["pair_style dp3d affine yes",
      f"pair_coeff * * hertz {ESTAR!r} jkr 0.01 mindlin {GSTAR!r} {MU}"]),
]


def generic(pair: list[str]) -> list[str]:
    return [p + " kernel generic" if p.startswith("pair_style dp3d") else p for p in pair]


def kernel_rows(data: Path, work: Path, steps: int, n: int,
                baseline: Path | None) -> list[list[str]]:
    """particle-steps/s of each dp3d path with the kernel it runs, with the generic kernel,
    and with the baseline install's plugin."""
    rows = []
    for k, (name, setup, pair) in enumerate([*PATHS[1::2], *GENERIC_PATHS]):
        script = work / f"k{k}.in"
        script.write_text(bench_input(data, setup, pair, steps))
        own = n * steps / run_lmp(script)[0]
        script.write_text(bench_input(data, setup, generic(pair), steps))
        gen = n * steps / run_lmp(script)[0]
        row = [name, "generic" if k >= len(PATHS) // 2 else "its own", f"{own:.3e}",
               f"{gen / own:.2f}"]
        if baseline is not None:
            script.write_text(bench_input(data, setup, pair, steps))
            base = n * steps / run_lmp(script, bin_dir=baseline)[0]
            row.append(f"{own / base:.2f}")
        rows.append(row)
    return rows


def callgrind(script: Path, out_dir: Path, bin_dir: Path = BIN) -> Path:
    """The callgrind profile of a run of script, counted inside LAMMPS's time integration
    only (not start-up and setup). The wheel's lmp starts the LAMMPS binary as a child
    process: children are traced, and the largest profile is LAMMPS's."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    subprocess.run(["valgrind", "--tool=callgrind", "--trace-children=yes",
                    f"--callgrind-out-file={out_dir}/callgrind.%p.out",
                    "--toggle-collect=LAMMPS_NS::Verlet::run*", str(bin_dir / "lmp"), "-in",
                    str(script), "-log", "none", "-screen", "none"], check=True, env=env,
                   capture_output=True)
    return max(out_dir.glob("callgrind.*.out"), key=lambda f: f.stat().st_size)


def run_instructions(script: Path, work: Path, bin_dir: Path = BIN) -> int:
    """Instructions (callgrind) inside LAMMPS's time integration of a run of script."""
    out = callgrind(script, Path(tempfile.mkdtemp(dir=work)), bin_dir)
    totals = re.findall(r"^(?:summary|totals): ([0-9]+)", out.read_text(), re.M)
    return int(totals[-1])


def kernel_instruction_rows(data: Path, work: Path, steps: int, n: int,
                            baseline: Path | None) -> list[list[str]]:
    """Instructions per particle-step of each dp3d path (callgrind, which the machine's
    noise does not touch): its own kernel, the generic one, the baseline build."""
    rows = []
    for k, (name, setup, pair) in enumerate([*PATHS[1::2], *GENERIC_PATHS]):
        script = work / f"ki{k}.in"
        script.write_text(bench_input(data, setup, pair, steps))
        own = run_instructions(script, work) / (n * steps)
        row = [name, "generic" if k >= len(PATHS) // 2 else "its own", f"{own:.0f}"]
        script.write_text(bench_input(data, setup, generic(pair), steps))
        row.append(f"{run_instructions(script, work) / (n * steps) / own:.3f}")
        if baseline is not None:
            script.write_text(bench_input(data, setup, pair, steps))
            row.append(f"{run_instructions(script, work, baseline) / (n * steps) / own:.3f}")
        rows.append(row)
    return rows


def packed_data(rep: int, work: Path) -> Path:
    from mpi4py import MPI  # noqa: F401

    import lammps

    from dp3d_lmp.case_io import translate_case

    tr = translate_case(ROOT / "examples" / "elastic_compaction")
    folder = tr.write(work / "tr")
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none", "-var", "dp3d_dir",
                                 str(folder)])
    lmp.command(f"include {folder}/case.lmp")
    lmp.command("run 5000000")      # fix dp3d/halt of case.lmp ends it at density 0.67
    lmp.command(f"replicate {rep} {rep} {rep}")
    lmp.command(f"write_data {work}/packed.data")
    lmp.close()
    return work / "packed.data"


def bench_input(data: Path, setup: list[str], pair: list[str], steps: int) -> str:
    atom_style = "sphere 1" if any("mdr" in p for p in pair) else "sphere"
    newton = "off" if "newton off" in setup else "on"
    lines = ["units si", f"atom_style {atom_style}", "boundary p p p", f"newton {newton}",
             *[s for s in setup if not s.startswith("newton")], f"read_data {data}",
             "neighbor 1e-5 bin", "neigh_modify delay 0 every 1 check yes", *pair,
             "timestep 1e-2", "fix i all nve/sphere", "fix c all damping/cundall 0.05 0.05",
             "fix d all deform 1 x trate -1e-5 y trate -1e-5 z trate -1e-5 remap x",
             "run 100", 'variable t0 equal "time"', "print TIMER_START",
             f"run {steps}", "print TIMER_END", "print PRESSURE=$(press)"]
    return "\n".join(lines) + "\n"


def run_lmp(script: Path, ranks: int = 1, bin_dir: Path = BIN) -> tuple[float, float, float]:
    """(seconds of the timed run, avg MB per rank of LAMMPS's allocations, pressure);
    bin_dir: the folder of the lmp to run (another install's, for --baseline)."""
    log = script.with_suffix(".log")
    cmd = [str(bin_dir / "lmp"), "-in", str(script), "-log", str(log), "-screen", "none"]
    if ranks > 1:
        cmd = [str(BIN / "mpirun"), "-np", str(ranks), *cmd]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    done = subprocess.run(cmd, env=env, capture_output=True, text=True)
    text = log.read_text() if log.exists() else ""
    if done.returncode != 0:
        raise SystemExit(f"{script.name} failed:\n{text[-2000:]}{done.stderr[-2000:]}")
    # the timed run is the second 'Loop time' of the log
    loops = [float(m) for m in re.findall(r"Loop time of ([0-9.eE+-]+)", text)]
    mem = [float(m) for m in re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = "
                                        r"[0-9.eE+-]+ \| ([0-9.eE+-]+)", text)]
    press = float(re.findall(r"PRESSURE=([0-9.eE+-]+)", text)[-1])
    return loops[-1], mem[-1], press


def natoms(data: Path) -> int:
    for line in data.read_text().splitlines()[:10]:
        if line.strip().endswith("atoms"):
            return int(line.split()[0])
    raise ValueError(data)


def replicated_case(work: Path, rep: int, steps: int) -> Path:
    """examples/elastic_compaction with its gas replicated rep^3 times, stopped after steps."""
    import dataclasses

    from dp3d_lmp.translators.coordfile import read_coord, write_coord

    case = work / f"case{rep}"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    if rep > 1:
        c = read_coord(case / "gas200")
        lo, hi = c.box[:3], c.box[3:]
        size = [h - low for low, h in zip(lo, hi, strict=True)]
        parts = [dataclasses.replace(p, x=p.x + i * size[0], y=p.y + j * size[1],
                                     z=p.z + k * size[2])
                 for i in range(rep) for j in range(rep) for k in range(rep)
                 for p in c.particles]
        box = (*lo, *(low + rep * d for low, d in zip(lo, size, strict=True)))
        write_coord(dataclasses.replace(c, particles=tuple(parts), box=box), case / "gas200",
                    overwrite=True)
        text = (case / "input_dp3D").read_text()
        (case / "input_dp3D").write_text(text.replace("density>=0.6700E+00",
                                                      f"timestep>={steps}"))
    return case


def dense_case(work: Path, steps: int) -> Path:
    """examples/closedie_compact (400 jammed plastic spheres, dense), stopped after steps."""
    case = work / "dense"
    shutil.copytree(ROOT / "examples" / "closedie_compact", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "make_packing", "*.png"))
    text = (case / "input_dp3D").read_text()
    (case / "input_dp3D").write_text(text.replace("density>=0.8500E+00", f"timestep>={steps}"))
    return case


def driver_overhead(work: Path, rep: int = 1, steps: int = 0,
                    case: Path | None = None) -> list[list[str]]:
    """A case run by dp3d-lmp and by lmp -in on the same generated input (best of 2 each):
    whole commands (Python start-up and imports included), and in one process
    (run_translation against lammps.file(in.dp3d)), which is what a long run pays."""
    from mpi4py import MPI  # noqa: F401

    import lammps

    from dp3d_lmp.case_io import translate_case
    from dp3d_lmp.driver import run_translation

    case = case or replicated_case(work, rep, steps)
    work = work / f"overhead{case.name}"
    subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o", str(work / "tr2")],
                   check=True, capture_output=True)
    best = {"cmd_driver": 1e30, "cmd_lmp": 1e30, "in_driver": 1e30, "in_lmp": 1e30}

    def clock(key, fn, *args, **kwargs):
        t0 = time.perf_counter()
        fn(*args, **kwargs)
        best[key] = min(best[key], time.perf_counter() - t0)

    def plain_lmp(folder):
        lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none", "-var", "dp3d_dir",
                                     str(folder)])
        lmp.file(str(folder / "in.dp3d"))
        lmp.close()

    for k in range(2):
        clock("cmd_driver", subprocess.run, [str(BIN / "dp3d-lmp"), str(case), "--out",
                                             str(work / f"o{k}")], check=True,
              capture_output=True)
        clock("cmd_lmp", subprocess.run, [str(BIN / "lmp"), "-in", "in.dp3d",
                                          "-log", str(work / f"l{k}.log"), "-screen", "none"],
              check=True, capture_output=True, cwd=work / "tr2")
        shutil.rmtree(work / "tr2" / "dumps", ignore_errors=True)
        tr = translate_case(case)
        folder = tr.write(work / f"in{k}")
        clock("in_driver", run_translation, tr, folder, work / f"io{k}",
              progress=lambda line: None)
        clock("in_lmp", plain_lmp, folder)
    return [["whole commands: lmp -in in.dp3d", f"{best['cmd_lmp']:.2f}", ""],
            ["whole commands: dp3d-lmp", f"{best['cmd_driver']:.2f}",
             f"{(best['cmd_driver'] / best['cmd_lmp'] - 1) * 100:.1f} %"],
            ["in one process: lammps.file(in.dp3d)", f"{best['in_lmp']:.2f}", ""],
            ["in one process: dp3d_lmp.driver.run_translation", f"{best['in_driver']:.2f}",
             f"{(best['in_driver'] / best['in_lmp'] - 1) * 100:.1f} %"]]


def profile(data_small: Path, work: Path, steps: int) -> list[tuple[float, str]]:
    """Share of instructions (callgrind, exclusive) of the top functions of the HM path."""
    name, setup, pair = PATHS[3]
    script = work / "profile.in"
    script.write_text(bench_input(data_small, setup, pair, steps))
    out = callgrind(script, Path(tempfile.mkdtemp(dir=work)))
    text = subprocess.run(["callgrind_annotate", "--inclusive=no", str(out)], check=True,
                          capture_output=True, text=True).stdout
    rows = []
    for line in text.splitlines():
        m = re.match(r"\s*([0-9,]+) \(\s*([0-9.]+)%\)\s+(\S.*)", line)
        if m:
            where = m.group(3).split(" [")[0]
            head, _, rest = where.partition(":")     # 'file:function', '???:function'
            if rest and not rest.startswith(":") and (head == "???" or "/" in head):
                where = rest
            rows.append((float(m.group(2)), where[:90]))
    return rows[1:9]   # the first row is the program total


def table(header: list[str], rows: list[list[str]]) -> str:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rep", type=int, default=4)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--write-doc", action="store_true")
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--baseline", type=Path, default=None,
                    help="bin folder of another install (its lmp and plugin), e.g. the "
                         "build before a change, to time the dp3d paths against")
    ap.add_argument("--kernel-instructions", action="store_true",
                    help="only the kernels table, in instructions (callgrind; needs valgrind)")
    args = ap.parse_args()
    if args.kernel_instructions:
        with tempfile.TemporaryDirectory() as tmp:
            data = packed_data(args.rep, Path(tmp))
            n = natoms(data)
            header = ["path", "kernel", "instructions per particle-step",
                      "generic kernel / this"]
            if args.baseline is not None:
                header.append(f"{args.baseline} / this")
            print(f"### Kernels in instructions ({n} spheres, {args.steps} steps)\n")
            print(table(header, kernel_instruction_rows(data, Path(tmp), args.steps, n,
                                                        args.baseline)))
        return
    sections = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        data = packed_data(args.rep, work)
        n = natoms(data)
        rates, mems = {}, {}
        for k, (name, setup, pair) in enumerate([*PATHS, ALL_ON]):
            script = work / f"p{k}.in"
            script.write_text(bench_input(data, setup, pair, args.steps))
            seconds, mem, _ = run_lmp(script)
            rates[name], mems[name] = n * args.steps / seconds, mem
            print(f"{name}: {rates[name]:.3e} particle-steps/s", file=sys.stderr)
        rows = []
        for k, (name, _, _) in enumerate(PATHS):
            native = PATHS[k - k % 2][0]
            rows.append([name, f"{rates[name]:.3e}", f"{rates[name] / rates[native]:.2f}"])
        sections.append((f"Pair paths ({n} spheres, {args.steps} steps, 1 core)",
                         table(["path", "particle-steps/s", "ratio to its native twin"], rows)))
        minimal, allon = PATHS[1][0], ALL_ON[0]
        sections.append(("Only what the scene calls for", table(
            ["translation", "particle-steps/s", "ratio"],
            [[minimal + " (the jamming scene's own)", f"{rates[minimal]:.3e}", "1.00"],
             [allon, f"{rates[allon]:.3e}", f"{rates[allon] / rates[minimal]:.2f}"]])))
        header = ["path", "kernel", "particle-steps/s", "generic kernel / this"]
        if args.baseline is not None:
            header.append(f"this / {args.baseline}")
        sections.append((f"Kernels by work, not by law ({n} spheres, {args.steps} steps)",
                         table(header, kernel_rows(data, work, args.steps, n, args.baseline))))
        sections.append(("Memory per particle (LAMMPS's count: atoms, neighbour lists, "
                         "contact history)", table(
            ["path", "MB per rank", "bytes per particle"],
            [[name, f"{mems[name]:.1f}", f"{mems[name] * 1048576 / n:.0f}"]
             for name in [p[0] for p in PATHS] + [allon]])))
        sections.append(("Driver overhead (examples/elastic_compaction, whole run: 200 "
                         "spheres, the worst case for a per-chunk cost)",
                         table(["path", "s", "overhead"], driver_overhead(work))))
        sections.append(("Driver overhead (the same gas replicated 3x3x3: 5400 spheres, first "
                         "20000 steps)",
                         table(["path", "s", "overhead"], driver_overhead(work, 3, 20000))))
        sections.append(("Driver overhead (examples/closedie_compact: 400 jammed plastic "
                         "spheres, dense, first 100000 steps)",
                         table(["path", "s", "overhead"],
                               driver_overhead(work, case=dense_case(work, 100000)))))
        if (BIN / "mpirun").exists():
            name, setup, pair = PATHS[3]
            script = work / "mpi.in"     # longer: a 2-rank run of 1-2 s is all noise
            script.write_text(bench_input(data, setup, pair, 3 * args.steps))
            t1, _, p1 = run_lmp(script, 1)
            t2, _, p2 = run_lmp(script, 2)
            sections.append((f"MPI ({name}, {n} spheres, {3 * args.steps} steps)", table(
                ["ranks", "s", "speed-up", "parallel efficiency", "final pressure (Pa)"],
                [["1", f"{t1:.2f}", "1.00", "100 %", f"{p1:.10e}"],
                 ["2", f"{t2:.2f}", f"{t1 / t2:.2f}", f"{t1 / t2 / 2 * 100:.0f} %",
                  f"{p2:.10e}"]])))
        if args.profile:
            small = packed_data(2, work / "small") if (work / "small").mkdir() is None else None
            rows = profile(small, work, 300)
            sections.append(("Where the time goes (callgrind, exclusive instructions, "
                             f"{PATHS[3][0]}, {natoms(small)} spheres, 300 steps)",
                             table(["share", "function"], [[f"{s:.1f} %", f"`{f}`"]
                                                          for s, f in rows])))
    text = "\n\n".join(f"### {title}\n\n{body}" for title, body in sections)
    print(text)
    if args.write_doc:
        doc = ROOT / "docs" / "performance.md"
        head, sep, _ = doc.read_text().partition("<!-- measured -->")
        if not sep:
            raise SystemExit("docs/performance.md has no '<!-- measured -->' marker")
        stamp = time.strftime("%Y-%m-%d")
        doc.write_text(f"{head}<!-- measured -->\n\nMeasured {stamp} by "
                       f"`python benchmarks/throughput.py --rep {args.rep} --steps "
                       f"{args.steps}{' --profile' if args.profile else ''} --write-doc` on "
                       f"{describe()}.\n\n"
                       + text + "\n")


if __name__ == "__main__":
    main()
