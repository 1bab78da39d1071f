"""Does the close-die curve converge with the time step? The close die of
accuracy_cost.py (200 spheres, guide 2.3's `shear` friction) run at safe_dt 0.2, 0.1,
0.05 and 0.025 with each tangential law (`shear`, `Hertz_Mindlin`, frictionless), and the
inertial-number check of the open question of docs/accuracy_cost.md (a three times slower
loading at held masses against ten times lighter particles at the default rate).
Rewrites its section of docs/accuracy_cost.md and docs/friction_dt.png.

    python benchmarks/friction_dt.py [--keep DIR] [--write-doc]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import accuracy_cost as ac

SAFE_DTS = (0.2, 0.1, 0.05, 0.025)
STEPS = tuple(zip(SAFE_DTS, SAFE_DTS[1:], strict=False))  # neighbouring time steps
# friction keyword of the input, and the friction coefficient
LAWS = {"shear": ("shear", "0.1"), "Hertz_Mindlin": ("Hertz_Mindlin", "0.1"),
        "frictionless": ("shear", "0.")}


def law_case(work: Path, law: str, k: dict[str, float], packing: Path) -> Path:
    """The close die of accuracy_cost.py with its tangential law replaced."""
    keyword, mu = LAWS[law]
    name = f"{law} " + " ".join(f"{a} {v:.4g}" for a, v in sorted(k.items()))
    case = ac.closedie_case(work, name, k, packing)
    p = case / "input_dp3D"
    if not (case / "done.json").exists():
        p.write_text(ac.edit(p.read_text(), [("\nshear\n", f"\n{keyword}\n"),
                                             ("frict(1,1)=0.1", f"frict(1,1)={mu}")]))
    return case


def rms(out: Path, ref: Path) -> float:
    return ac.curve_error(out, ref)[1]


def curves_png(outs: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.4), dpi=110, sharey=True)
    for ax, law in zip(axes, LAWS, strict=True):
        for sdt in SAFE_DTS:
            t = ac.table_of(outs[law, sdt] / "tstress")
            ax.plot(t["density"], -t["sig_zz"] / 1e6, lw=1.2, label=f"safe_dt {sdt}")
        ax.set_title(f"{law}", fontsize=11)
        ax.set_xlim(0.645, 0.70)
        ax.set_yscale("log")
        ax.set_ylim(8, 80)
        ax.set_xlabel("relative density", fontsize=11)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("-sigma_zz (MPa)", fontsize=11)
    axes[0].legend(fontsize=9)
    fig.suptitle("close die, 200 spheres: sigma_zz(rho) at four time steps, per tangential law",
                 fontsize=11)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", type=Path, help="work in this folder and keep it")
    ap.add_argument("--write-doc", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        packing = ac.last_packing(ac.run(ac.jamming_case(work, "default", {}, None))[2])
        outs = {(law, sdt): ac.run(law_case(work, law, {"safe_dt": sdt}, packing))[2]
                for law in LAWS for sdt in SAFE_DTS}
        runs = {"default": ac.run(law_case(work, "shear", {"safe_dt": 0.1}, packing)),
                "rate /3, masses held": ac.run(law_case(
                    work, "shear", {"rate": 1e-4 / 3, "upscale": 1 / 9}, packing)),
                "upscale(1) 0.1 (lighter)": ac.run(law_case(work, "shear", {"upscale": 0.1},
                                                            packing)),
                "reference (upscale(1) 0.1, safe_dt 0.025)": ac.run(law_case(
                    work, "shear", {"safe_dt": 0.025, "upscale": 0.1}, packing))}
        head = "| tangential law | " + " | ".join(
            f"{a} vs {b}" for a, b in STEPS) + " | 0.2 vs 0.025 |"
        rows = [head, "|---" * (len(SAFE_DTS) + 1) + "|"]
        for law in LAWS:
            pairs = [rms(outs[law, a], outs[law, b]) for a, b in STEPS]
            pairs.append(rms(outs[law, SAFE_DTS[0]], outs[law, SAFE_DTS[-1]]))
            rows.append(f"| {law} | " + " | ".join(f"{x:.1e}" for x in pairs) + " |")
        names = list(runs)
        inertia = ["| run (shear, safe_dt 0.1 unless said) | steps | "
                   + " | ".join(f"RMS vs {a}" for a in names) + " |",
                   "|---|---|" + "---|" * len(names)]
        for a, (_, steps, out) in runs.items():
            inertia.append(f"| {a} | {steps} | "
                           + " | ".join(f"{rms(out, runs[b][2]):.1e}" for b in names) + " |")
        # what the knobs cost where the law converges: the Hertz_Mindlin close die
        mindlin_ref = ac.run(law_case(work, "Hertz_Mindlin", {"safe_dt": 0.025, "upscale": 0.1},
                                      packing))
        knobs = [("safe_dt 0.2", {"safe_dt": 0.2}), ("default", {"safe_dt": 0.1}),
                 ("safe_dt 0.05", {"safe_dt": 0.05}), ("upscale(1) 10", {"upscale": 10.0}),
                 ("upscale(1) 0.3", {"upscale": 0.3})]
        mindlin = ["| run (Hertz_Mindlin) | wall (s) | steps | max rel. error of sigma_zz "
                   "| RMS rel. error |", "|---|---|---|---|---|"]
        for a, k in knobs:
            wall, steps, out = ac.run(law_case(work, "Hertz_Mindlin", k, packing))
            worst, mean = ac.curve_error(out, mindlin_ref[2])
            mindlin.append(f"| {a} | {wall:.1f} | {steps} | {worst:.1e} | {mean:.1e} |")
        mindlin.append(f"| reference (safe_dt 0.025, upscale(1) 0.1) | {mindlin_ref[0]:.1f} | "
                       f"{mindlin_ref[1]} | 0 | 0 |")
        docs = ac.ROOT / "docs"
        curves_png(outs, docs / "friction_dt.png")
    text = ("### sigma_zz(rho) between time steps (RMS relative difference, default masses)\n\n"
            + "\n".join(rows) + "\n\nEach entry is relative to the second run of its pair."
            + "\n\n### The inertial number (shear)\n\nEach entry is relative to its column's run."
            "\n\n" + "\n".join(inertia)
            + "\n\n### The knobs where the law converges: the Hertz_Mindlin close die\n\n"
            + "\n".join(mindlin))
    print(text)
    if args.write_doc:
        ac.write_doc(docs / "accuracy_cost.md", "friction_dt", text,
                     command="python benchmarks/friction_dt.py")


if __name__ == "__main__":
    main()
