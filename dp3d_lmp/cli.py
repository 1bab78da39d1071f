"""The dp3d-lmp command line."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from dp3d_lmp.translators.dynamics import option_word
from dp3d_lmp.translators.errors import Dp3dInputError

SUBCOMMANDS = ("run", "translate", "coord", "gas", "plot", "info", "view", "tag", "spy",
               "mixture", "rmobj", "bc", "cut_cyl", "voronoi", "ref_sphere", "ref_rect",
               "signal", "jobs")

EPILOG = """examples:
  dp3d-lmp examples/elastic_compaction             translate and run; outputs in CASE/output/
  mpirun -np 2 dp3d-lmp examples/elastic_compaction --out /tmp/run2
  dp3d-lmp translate examples/elastic_compaction   write CASE/lammps/in.dp3d for 'lmp -in'
  dp3d-lmp coord CASE/lammps/dumps/coord.*.lammpsdump -o coords/
  dp3d-lmp gas examples/generate_gas_particles     write the gas of DIR/input_gas (cdp3D -gas)
  dp3d-lmp plot --dir CASE/output -dens -sigzz -sigxx   PNG of curves (ddp3D); also: ddp3d
  dp3d-lmp info CASE/gas200                        what cdp3D -info tells
  dp3d-lmp view -z CASE/output/_coord0009          picture + OVITO file (vdp3D); also: vdp3d
  dp3d-lmp tag p400 20 33 213                      p400_tag with particles 20 33 213 tagged
  dp3d-lmp spy fiber20 20                          fiber20_spy with particle 20 spied
  dp3d-lmp mixture p400 --fraction 0.2 --material 2 --label ni   p400_mixt (cdp3D -mixture)
  dp3d-lmp rmobj cylp85                            cylp85_rm without objects (cdp3D -rmobj)
  dp3d-lmp bc cylp85_rm --axis z                   two z planes instead of periodicity (-bc)
  dp3d-lmp cut_cyl p4000 --radius 8e-3 --inner 2e-3   a hollow cylinder of particles (-cut_cyl)
  dp3d-lmp voronoi p4kpartp5                       p4kpartp5_voronoi_dens (vdp3D -dens)
  dp3d-lmp ref_sphere p400 12 57                   p400_ref: a reference sphere (-ref_sphere)
  dp3d-lmp ref_rect p400 12 57 --normal z          p400_ref: a reference slice (-ref_rect)
  dp3d-lmp signal CASE/output clean_stop           ask a running case to stop cleanly
  dp3d-lmp jobs                                    the cases running, and those of the last day
"""


# The example of each subcommand's --help (the top-level --help lists them all).
EXAMPLES = {
    "run": "dp3d-lmp run examples/elastic_compaction --out /tmp/run1   (same as dp3d-lmp CASE)",
    "translate": "dp3d-lmp translate examples/elastic_compaction -o /tmp/lmp; "
                 "lmp -in /tmp/lmp/in.dp3d",
    "coord": "dp3d-lmp coord CASE/lammps/dumps/coord.*.lammpsdump -o coords/",
    "gas": "dp3d-lmp gas examples/generate_gas_particles",
    "tag": "dp3d-lmp tag p400 20 33 213      (writes p400_tag; cdp3D -tag p400 20 33 213)",
    "spy": "dp3d-lmp spy fiber20 20          (writes fiber20_spy; cdp3D -spy fiber20 20)",
    "mixture": "dp3d-lmp mixture p400 --fraction 0.2 --material 2 --label ni   "
               "(writes p400_mixt; cdp3D -mixture)",
    "info": "dp3d-lmp info examples/elastic_compaction/gas200",
    "rmobj": "dp3d-lmp rmobj cylp85      (writes cylp85_rm; cdp3D -rmobj cylp85)",
    "bc": "dp3d-lmp bc cylp85_rm --axis z   (writes cylp85_rm_bc; cdp3D -bc)",
    "cut_cyl": "dp3d-lmp cut_cyl p4000 --radius 8e-3 --inner 2e-3   (writes p4000_rm; "
               "cdp3D -cut_cyl)",
    "voronoi": "dp3d-lmp voronoi p4kpartp5   (writes p4kpartp5_voronoi_dens; vdp3D -dens)",
    "signal": "dp3d-lmp signal CASE/output write_coord   (dp3D's -write_coord, guide 7.2)",
    "jobs": "dp3d-lmp jobs --hours 48   (dp3D's mydp3D and lastdp3D, guide 7.2)",
    "ref_sphere": "dp3d-lmp ref_sphere p400 12 57   (writes p400_ref: centre particle 12, "
                  "through particle 57; vdp3D -ref_sphere)",
    "ref_rect": "dp3d-lmp ref_rect p400 12 57 --normal z   (writes p400_ref: corners at "
                "particles 12 and 57; vdp3D -ref_rect)",
}


def _example(command: str) -> dict:
    return {"epilog": f"example:\n  {EXAMPLES[command]}",
            "formatter_class": argparse.RawDescriptionHelpFormatter}


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="dp3d-lmp", description="Run dp3D cases on LAMMPS.",
                                epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    from importlib.metadata import PackageNotFoundError, version

    from dp3d_lmp.translators.lammps_input import VERSION

    try:
        wheel = f"lammps {version('lammps')}"
    except PackageNotFoundError:
        wheel = "lammps not installed"
    p.add_argument("--version", action="version", version=f"dp3d-lmp {VERSION} ({wheel})")
    sub = p.add_subparsers(dest="command", required=True)
    unit_help = ("length unit of a coordinate file without dp3D 3.6's column header: mm "
                 "(default, as dp3D reads it) or m; a 3.6 file's header names its unit (mm); "
                 "docs/units.md")
    plastic_help = {
        "--plastic-prefactor": "guide eq. (6)'s prefactor: storakers (2^(1-M/2), what dp3D "
                               "3.6 computes, default) or printed (2^(1-M), the guide's "
                               "text); docs/contact_laws.md",
        "--sigma-mixing": "guide eq. (6)'s sigma* of two materials: storakers ((s1^-m + "
                          "s2^-m)^(-1/m), dp3D 3.6's, default) or printed ((1/s1+1/s2)^-1); "
                          "docs/contact_laws.md"}

    def translation_options(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("--length-unit", choices=("m", "mm"), default=None, help=unit_help)
        for opt, text in plastic_help.items():
            sp.add_argument(opt, choices=("printed", "storakers"), default="storakers",
                            help=text)
        sp.add_argument("--large-dens-slope", choices=("dp3d", "paper"), default="dp3d",
                        help="large_dens's loading slope, guide eq. (14): dp3d (2 S, as "
                             "printed and as dp3D 3.6 computes it, default) or paper (S, "
                             "Harthong et al. 2009's dF = S dh); docs/contact_laws.md")
        sp.add_argument("--large-dens-friction", choices=("n1", "n"), default="n1",
                        help="what limits the friction of a large_dens bond below its largest "
                             "overlap: n1 (mu N1, its largest plastic force, in tension too, "
                             "as dp3D 3.6, measured; default) or n (mu N, eq. 4); "
                             "docs/contact_laws.md")
        sp.add_argument("--time-step", choices=("dp3d", "rayleigh"), default="dp3d",
                        help="the time step: dp3d (dp3D's adaptive step, 4 pi safe_dt "
                             "sqrt(m/(2 E* a)) with a the mean contact radius, at most 0.1 "
                             "Rayleigh time: from safe_dt=0.1 on, the fixed step, default) "
                             "or rayleigh (safe_dt x the Rayleigh time of the smallest "
                             "particle, fixed); fixed_dt= overrides both; docs/numerics.md")
        sp.add_argument("--tangential-slip", choices=("elastic", "whole"), default=None,
                        help="what delta_t keeps while a contact slides (Hertz_Mindlin, "
                             "shear): elastic (cut back to mu N/(8 G* a), the default) or "
                             "whole (the whole slip up to the contact radius a, as dp3D "
                             "3.6; the default under large_dens); docs/contact_laws.md")
        sp.add_argument("--object-slip", choices=("particle", "affine", "affine-planes"),
                        default=None,
                        help="the slip of a particle against an object (friction): particle "
                             "(its velocity and the affine field's, default), affine (the "
                             "affine field's alone, as dp3D 3.6 against planes, measured; "
                             "the default under large_dens) or affine-planes (that against "
                             "planes only); docs/contact_laws.md")
        sp.add_argument("--wall-affine", choices=("yes", "no"), default=None,
                        help="the particles' affine motion along an affine axis between two "
                             "planes: yes (as dp3D 3.6 moves them, measured; the default "
                             "under large_dens) or no (the planes push them, default); "
                             "docs/contact_laws.md")
        sp.add_argument("--damping", choices=("cundall", "dp3d"), default=None,
                        help="what damping= does: cundall (LAMMPS's fix damping/cundall, "
                             "default) or dp3d (dp3D 3.6's scheme, measured: each particle's "
                             "velocity set to zero where the force on it stops pushing it "
                             "along, at any damping=; the default under large_dens); "
                             "docs/numerics.md")
        sp.add_argument("--mass-scaling", choices=("pressure", "fixed", "dp3d"),
                        default=None,
                        help="the mass upscaling: pressure (from 10 times the reference "
                             "stress 1e-4 E* on, it follows the mean pressure, keeping the "
                             "inertial number at 1e-4, as dp3D's follows it; the time step with "
                             "it; default), fixed (that of the reference stress throughout) or "
                             "dp3d (dp3D 3.6's own masses, measured: density 2372 s^2 max(p, "
                             "0.7 MPa)/L0^2, L0 the mean radius, and its inertia: I = 97 s x "
                             "the strain rate, and its time step, 1.94 safe_dt sqrt(m/(2 E* "
                             "a)); the default under large_dens); docs/numerics.md")
        sp.add_argument("--dp3d-dynamics", action="store_true",
                        help="dp3D 3.6's dynamics: its damping, masses, time step and slip "
                             "(--damping dp3d --mass-scaling dp3d --tangential-slip whole): "
                             "follows a dp3D run within its own noise, at 1-3 times dp3D_seq's "
                             "speed where the defaults run 20-30 times faster within 0.5-4 %%; "
                             "under large_dens the defaults are dp3D's dynamics and wall "
                             "motions; docs/dp3d_comparison.md")

    r = sub.add_parser("run", help="translate CASE_DIR and run it (the default command)",
                       **_example("run"))
    r.add_argument("case_dir", type=Path,
                   help="the case's folder: its input_dp3D and the coordinate file it names")
    r.add_argument("--out", type=Path, help="output folder (default CASE_DIR/output)")
    r.add_argument("--overwrite", action="store_true", help="reuse a non-empty output folder")
    translation_options(r)
    t = sub.add_parser("translate", help="write the LAMMPS input of CASE_DIR",
                       **_example("translate"))
    t.add_argument("case_dir", type=Path,
                   help="the case's folder: its input_dp3D and the coordinate file it names")
    t.add_argument("-o", "--out", type=Path, help="folder (default CASE_DIR/lammps)")
    t.add_argument("--overwrite", action="store_true",
                   help="replace an in.dp3d that differs from the one this writes")
    translation_options(t)
    c = sub.add_parser("coord", help="convert LAMMPS dumps of our inputs to _coordNNNN files",
                       **_example("coord"))
    c.add_argument("dumps", type=Path, nargs="+",
                   help="dump files of a translated folder (lammps/dumps/coord.*.lammpsdump)")
    c.add_argument("-o", "--out", type=Path, default=Path("."), help="folder for _coord files")
    c.add_argument("--overwrite", action="store_true",
                   help="replace _coordNNNN files already in the folder")
    g = sub.add_parser("gas", help="make the gas of particles of DIR/input_gas, like cdp3D -gas "
                       "(guide 2.1); e.g. dp3d-lmp gas examples/generate_gas_particles",
                       **_example("gas"))
    g.add_argument("folder", type=Path, nargs="?", default=Path("."),
                   help="the folder of the input_gas file (default: the current folder)")
    g.add_argument("--overwrite", action="store_true", help="replace an existing file")
    pl = sub.add_parser(
        "plot", formatter_class=argparse.RawDescriptionHelpFormatter,
        help="curves of a run's outputs as PNG, like ddp3D (guide 3.5)",
        description="Plot y labels against an x label from tstress, zave and cstatus, as "
                    "ddp3D does. Without labels: list the x labels; with one: list the y "
                    "labels.",
        epilog="examples:\n  dp3d-lmp plot --dir out -dens -sigzz -sigxx\n"
               "  dp3d-lmp plot --dir out -dens -z xrange/0.6:0.7/ yrange/4:8/\n"
               "  dp3d-lmp plot -histo -z out/_coord0009\n  ddp3d -dens -p   (in an output "
               "folder)")
    pl.add_argument("--dir", type=Path, default=Path("."), help="the run's output folder")
    pl.add_argument("-o", "--out", dest="png", type=Path, help="PNG file to write")
    pl.add_argument("--overwrite", action="store_true",
                    help="replace a file of that name that dp3d-lmp did not write (our own "
                    "earlier pictures are replaced anyway)")
    pl.add_argument("labels", nargs=argparse.REMAINDER, help="-x -y1 -y2 ... [xrange/a:b/]")
    vw = sub.add_parser(
        "view", formatter_class=argparse.RawDescriptionHelpFormatter,
        help="picture and OVITO file of a _coord file coloured by a property, like vdp3D",
        description="Write FILE_PROP.xyz (extended XYZ for OVITO) and FILE_PROP.png. "
                    "Properties: -i -object -z -disp -dispx -dispy -dispz -force -radius "
                    "-sigxx -sigyy -sigzz -sigxy -sigxz -sigyz -press -dens.",
        epilog="examples:\n  dp3d-lmp view -z out/_coord0009\n"
               "  dp3d-lmp view -dispz out/_coord0009\n"
               "  dp3d-lmp view -anim -z out      (every _coord of the run, and a GIF)\n"
               "  vdp3d -force out/_coord0009")
    vw.add_argument("--overwrite", action="store_true",
                    help="replace files of those names that dp3d-lmp did not write (our own "
                    "earlier pictures are replaced anyway)")
    vw.add_argument("items", nargs=argparse.REMAINDER, help="[-anim] -PROPERTY FILE")
    for flag, verb in (("tag", "tagged"), ("spy", "spied")):
        fp = sub.add_parser(flag, help=f"FILE_{flag} with particles nn mm ... {verb}, like "
                            f"cdp3D -{flag}; e.g. dp3d-lmp {flag} p400 20 33",
                            **_example(flag))
        fp.add_argument("file", type=Path, help="the coordinate file (never written to)")
        fp.add_argument("numbers", type=int, nargs="+", help="particle numbers (1-based)")
        fp.add_argument("--overwrite", action="store_true", help=f"replace an existing FILE_{flag}")
    mx = sub.add_parser("mixture", help="FILE_mixt: a random fraction of the particles made "
                        "of another material, like cdp3D -mixture (homogeneous); e.g. dp3d-lmp "
                        "mixture p400 --fraction 0.2 --material 2 --label ni",
                        **_example("mixture"))
    mx.add_argument("file", type=Path, help="the coordinate file (never written to)")
    mx.add_argument("--fraction", type=float, required=True, help="number fraction, e.g. 0.2")
    mx.add_argument("--material", type=int, required=True, help="material index 0-9")
    mx.add_argument("--label", default="ni", help="particle label (guide 4.2), default ni")
    mx.add_argument("--seed", type=int, default=1, help="random seed, default 1")
    mx.add_argument("--overwrite", action="store_true", help="replace an existing FILE_mixt")
    rm = sub.add_parser("rmobj", help="FILE_rm without the objects, like cdp3D -rmobj",
                        **_example("rmobj"))
    rm.add_argument("file", type=Path, help="the coordinate file (never written to)")
    rm.add_argument("--overwrite", action="store_true", help="replace an existing FILE_rm")
    bc = sub.add_parser("bc", help="FILE_bc: two planes normal to an axis, tangent to the "
                        "furthest particles, like cdp3D -bc", **_example("bc"))
    bc.add_argument("file", type=Path, help="the coordinate file (never written to)")
    bc.add_argument("--axis", default="z", help="x, y or z (default z)")
    bc.add_argument("--gap", type=float, default=0.0, help="extra distance to the particles")
    bc.add_argument("--material", type=int, default=0, help="the planes' material, default 0")
    bc.add_argument("--overwrite", action="store_true", help="replace an existing FILE_bc")
    cc = sub.add_parser("cut_cyl", help="FILE_rm: the particles inside a cylinder (and outside "
                        "an inner one), with the cylinders as objects, like cdp3D -cut_cyl",
                        **_example("cut_cyl"))
    cc.add_argument("file", type=Path, help="the coordinate file (never written to)")
    cc.add_argument("--radius", type=float, required=True, help="outer radius (file's unit)")
    cc.add_argument("--inner", type=float, default=0.0, help="inner radius, 0 for none")
    cc.add_argument("--axis", default="z", help="x, y or z (default z)")
    cc.add_argument("--material", type=int, default=0, help="the cylinders' material")
    cc.add_argument("--overwrite", action="store_true", help="replace an existing FILE_rm")
    sg = sub.add_parser("signal", help="ask a running case, by its output folder, to write its "
                        "result rows (write_log), a _coord with its _histc (write_coord), or "
                        "both and stop (clean_stop), like dp3D's -write_log, -write_coord, "
                        "-clean_stop (guide 7.2)", **_example("signal"))
    sg.add_argument("out", type=Path, help="the running case's output folder")
    sg.add_argument("request", choices=("write_log", "write_coord", "clean_stop"),
                    help="write_log: the result rows now; write_coord: a _coord and its "
                    "_histc now; clean_stop: both, then stop")
    jb = sub.add_parser("jobs", help="the cases running and those that ended lately, like "
                        "dp3D's mydp3D and lastdp3D (guide 7.2)", **_example("jobs"))
    jb.add_argument("--hours", type=float, default=24.0,
                    help="list the runs that ended in the last HOURS (default 24)")
    vo = sub.add_parser("voronoi", help="FILE_voronoi_dens: each particle's local density in "
                        "the radical Voronoi tessellation, like vdp3D -dens",
                        **_example("voronoi"))
    vo.add_argument("file", type=Path, help="the coordinate file (never written to)")
    vo.add_argument("--overwrite", action="store_true",
                    help="replace an existing FILE_voronoi_dens")
    rs = sub.add_parser("ref_sphere", help="FILE_ref: a reference sphere centred on particle I "
                        "through particle J, like vdp3D -ref_sphere (docs/outputs.md)",
                        **_example("ref_sphere"))
    rr = sub.add_parser("ref_rect", help="FILE_ref: a reference slice with corners at particles "
                        "I and J, like vdp3D -ref_rect (docs/outputs.md)",
                        **_example("ref_rect"))
    for q, i_is, j_is in ((rs, "the sphere's centre", "on the sphere"),
                          (rr, "a corner of the slice", "at the opposite corner")):
        q.add_argument("file", type=Path, help="the coordinate file (never written to)")
        q.add_argument("i", type=int, help=f"the particle at {i_is} (number, 1-based)")
        q.add_argument("j", type=int, help=f"the particle {j_is} (number, 1-based)")
        q.add_argument("--overwrite", action="store_true", help="replace an existing FILE_ref")
    rr.add_argument("--normal", choices=("x", "y", "z"), required=True,
                    help="the axis normal to the slice")
    inf = sub.add_parser("info", help="numbers of a coordinate file, like cdp3D -info; e.g. "
                         "dp3d-lmp info examples/elastic_compaction/gas200",
                         **_example("info"))
    inf.add_argument("file", type=Path, help="the coordinate file")
    inf.add_argument("--length-unit", choices=("m", "mm"), default=None, help=unit_help)
    return p


# --dp3d-dynamics: the options it stands for, and their values
DP3D_DYNAMICS = {"damping": "dp3d", "mass_scaling": "dp3d", "tangential_slip": "whole"}


def _dynamics(args: argparse.Namespace) -> dict[str, str | None]:
    """--damping, --mass-scaling and --tangential-slip as given (None: left to the
    translation, translators/dynamics.py), or --dp3d-dynamics's values (a given value that
    differs from those is an error)."""
    given = {k: getattr(args, k) for k in DP3D_DYNAMICS}
    if not getattr(args, "dp3d_dynamics", False):
        return given
    for k, v in given.items():
        if v is not None and v != DP3D_DYNAMICS[k]:
            option = option_word(k)
            raise Dp3dInputError(f"--dp3d-dynamics takes {option} {DP3D_DYNAMICS[k]}, and "
                                 f"{option} {v} was given: leave one of them out")
    return dict(DP3D_DYNAMICS)


def _plastic(args: argparse.Namespace) -> dict[str, str]:
    return {"prefactor": args.plastic_prefactor, "sigma_mixing": args.sigma_mixing,
            "large_dens_slope": args.large_dens_slope,
            "large_dens_friction": args.large_dens_friction, "time_step": args.time_step,
            "wall_affine": args.wall_affine, "object_slip": args.object_slip,
            **_dynamics(args)}


# the rank variables of the MPI launchers (MPICH/Hydra, Open MPI, PMIx)
LAUNCHER_RANK = ("PMI_RANK", "OMPI_COMM_WORLD_RANK", "PMIX_RANK")


def _rank() -> int:
    """This process's MPI rank, without starting MPI for the commands that never run LAMMPS
    (info, plot, ...): MPI's own once a command has started it, else the launcher's."""
    if "mpi4py.MPI" in sys.modules:
        return sys.modules["mpi4py.MPI"].COMM_WORLD.Get_rank()
    for name in LAUNCHER_RANK:
        if os.environ.get(name, "").isdigit():
            return int(os.environ[name])
    return 0


def _say(text: str) -> None:
    if _rank() == 0:
        print(text, flush=True)


def _err(text: str) -> None:
    """An error, on stderr, once (rank 0: the error is every rank's)."""
    if _rank() == 0:
        print(text, file=sys.stderr, flush=True)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] not in SUBCOMMANDS and not argv[0].startswith("-"):
        argv.insert(0, "run")
    wants_help = any(a in ("-h", "--help") for a in argv[1:2])
    if argv and argv[0] == "view" and not wants_help:   # vdp3D options start with '-' too
        opts = ["--overwrite"] if "--overwrite" in argv else []
        argv = ["view", *opts, "--", *[a for a in argv[1:] if a != "--overwrite"]]
    if argv and argv[0] == "plot" and not wants_help:   # ddp3D labels start with '-' too
        known = {"--dir", "-o", "--out", "--overwrite"}
        opts, labels, k = [], [], 1
        while k < len(argv):
            if argv[k] in known:
                take = 1 if argv[k] == "--overwrite" else 2
                opts += argv[k:k + take]
                k += take
            else:
                labels.append(argv[k])
                k += 1
        argv = ["plot", *opts, "--", *labels]
    args = _parser().parse_args(argv)
    try:
        if args.command == "translate":
            from .case_io import translate_case

            tr = translate_case(args.case_dir, args.length_unit, _plastic(args))
            out = Path(args.out or args.case_dir / "lammps").resolve()
            _usable_folder(out)
            earlier = out / "in.dp3d"
            if earlier.is_file() and earlier.read_text() != tr.in_dp3d(out) and \
                    not args.overwrite:
                raise Dp3dInputError("differs from the in.dp3d this translation writes (edited "
                                     "by hand?): use --overwrite to replace it, or -o another "
                                     "folder", str(earlier))
            if _rank() == 0:
                out = tr.write(out)
            for n in tr.notes:
                _say(n)
            _say(f"wrote {out}/in.dp3d; run it with: lmp -in {out}/in.dp3d")
            return 0
        if args.command == "gas":
            from dp3d_lmp.translators.gas import generate_gas

            path, coord = generate_gas(args.folder, args.overwrite)
            _say(f"wrote {path}: {coord.n_particles} particles, mean radius "
                 f"{coord.computed_mean_radius() * 1e3:.4g} microm")  # mm -> microm
            return 0
        if args.command == "plot":
            from .plot import run as plot_run

            _say(plot_run(args.labels, args.dir, args.png, args.overwrite))
            return 0
        if args.command in ("tag", "spy"):
            from .editing import flag_particles

            target = flag_particles(args.file, args.numbers, args.command, args.overwrite)
            _say(f"wrote {target}")
            return 0
        if args.command == "jobs":
            from .jobs import job_lines

            for line in job_lines(args.hours):
                _say(line)
            return 0
        if args.command == "signal":
            from .interrupts import write_request

            _say(f"wrote {write_request(args.out, args.request)}: the case reads it within "
                 "a few hundred steps")
            return 0
        if args.command == "voronoi":
            from .view import write_voronoi_densities

            _say(f"wrote {write_voronoi_densities(args.file, args.overwrite)}")
            return 0
        if args.command in ("ref_sphere", "ref_rect"):
            from .editing import write_reference

            normal = getattr(args, "normal", None)
            target = write_reference(args.file, args.command[4:], args.i, args.j, normal,
                                     args.overwrite)
            _say(f"wrote {target}")
            return 0
        if args.command in ("rmobj", "bc", "cut_cyl"):
            from . import boundaries

            if args.command == "rmobj":
                target = boundaries.remove_objects(args.file, args.overwrite)
            elif args.command == "bc":
                target = boundaries.planes_for_axis(args.file, args.axis, args.gap,
                                                    args.material, args.overwrite)
            else:
                target = boundaries.cut_cylinder(args.file, args.radius, args.inner, args.axis,
                                                 args.material, args.overwrite)
            _say(f"wrote {target}")
            return 0
        if args.command == "mixture":
            from .editing import mixture

            target = mixture(args.file, args.fraction, args.material, args.label, args.seed,
                             args.overwrite)
            _say(f"wrote {target}")
            return 0
        if args.command == "view":
            from .view import run as view_run

            _say(view_run(args.items, args.overwrite))
            return 0
        if args.command == "info":
            from .info import info_lines

            for line in info_lines(args.file, args.length_unit):
                _say(line)
            return 0
        if args.command == "coord":
            from .dumps import dumps_to_coords

            written = dumps_to_coords(args.dumps, args.out, args.overwrite, report=_say)
            _say(f"wrote {len(written)} _coord files in {args.out}")
            return 0
        return _run(args)
    except Dp3dInputError as exc:
        _err(f"dp3d-lmp: error: {exc}")
        return EXIT_INPUT_ERROR
    except FileExistsError as exc:
        _err(f"dp3d-lmp: error: {exc}")
        return EXIT_INPUT_ERROR
    except KeyboardInterrupt:    # before the run's loop, which stops cleanly by itself
        _err("dp3d-lmp: interrupted before the run started; nothing was written")
        return 128 + 2
    except OSError as exc:       # a file-system condition, on one rank or all
        return _fail(f"dp3d-lmp: error: {exc}", EXIT_OS_ERROR)
    except Exception:            # a bug: its traceback, and no rank left waiting
        import traceback

        return _fail("dp3d-lmp: internal error (please report):\n" + traceback.format_exc(),
                     EXIT_INTERNAL)


EXIT_INPUT_ERROR = 1    # the user's input: a file, line and keyword, or a folder refused
EXIT_OS_ERROR = 4      # a file or folder could not be read or written (docs/architecture.md)
EXIT_INTERNAL = 5
ABORT_GRACE_S = 0.5     # s between a rank's error message and its MPI abort


def _fail(message: str, code: int) -> int:
    """An error that may have struck one MPI rank alone: that rank says it (naming itself
    when it is not rank 0) and, under MPI, aborts every rank, so that none waits forever in
    a collective call for the one that failed."""
    if "mpi4py.MPI" not in sys.modules:    # a command that never started MPI
        print(message, file=sys.stderr, flush=True)
        return code
    world = sys.modules["mpi4py.MPI"].COMM_WORLD
    rank = world.Get_rank()
    where = f" (MPI rank {rank} of {world.Get_size()})" if world.Get_size() > 1 else ""
    print(message.replace("dp3d-lmp: ", f"dp3d-lmp{where}: ", 1), file=sys.stderr, flush=True)
    if world.Get_size() > 1:
        # the launcher forwards a rank's output through a pipe, which an abort can cut before
        # the message is through (measured: 1 run in 12 of tests/test_mpi.py's faults lost it)
        time.sleep(ABORT_GRACE_S)
        world.Abort(code)
    return code


def _usable_folder(folder: Path) -> None:
    if folder.exists() and not folder.is_dir():
        raise Dp3dInputError(f"the output folder '{folder}' is a file, not a folder: give "
                             "--out (or -o) a folder")
    if any(ch.isspace() for ch in str(folder)):
        raise Dp3dInputError(f"the output folder '{folder}' has a space in its path, which "
                             "LAMMPS's input commands (include, read_data) cannot take; give "
                             "--out (or -o) a path without spaces")


def _run(args: argparse.Namespace) -> int:
    from mpi4py import MPI

    from .case_io import translate_case
    from .driver import RunFailed, run_translation
    from .output_folder import case_inputs, check_output_folder, clear_earlier_run

    comm = MPI.COMM_WORLD
    out = (args.out or args.case_dir / "output").resolve()
    _usable_folder(out)
    if out.exists() and any(out.iterdir()) and not args.overwrite:
        _err(f"dp3d-lmp: error: output folder {out} is not empty; use --overwrite or --out")
        return EXIT_INPUT_ERROR
    comm.Barrier()
    tr = translate_case(args.case_dir, args.length_unit, _plastic(args))
    # never write where the case's inputs are; --overwrite clears an earlier run's files only
    check_output_folder(out, case_inputs(Path(args.case_dir), tr.case.coordinate_file))
    if out.exists() and comm.Get_rank() == 0:
        removed = clear_earlier_run(out)
        if removed:
            _say(f"--overwrite: removed {len(removed)} outputs of an earlier run from {out} ("
                 + ", ".join(removed[:6]) + (", ..." if len(removed) > 6 else "") + ")")
    comm.Barrier()
    lammps_dir = out / "lammps"
    if comm.Get_rank() == 0:
        tr.write(lammps_dir)
    comm.Barrier()
    for n in tr.notes:
        _say(n)
    _say(f"running {args.case_dir} on {comm.Get_size()} MPI rank(s); LAMMPS input in "
         f"{lammps_dir}")
    from . import jobs

    if comm.Get_rank() == 0:
        jobs.record_start(args.case_dir, out, comm.Get_size())   # for 'dp3d-lmp jobs'
    status = "failed"
    try:
        rec = run_translation(tr, lammps_dir, out, comm, progress=_say)
        status = f"stopped by {rec['stopped_by']}" if rec.get("stopped_by") else "done"
    except RunFailed as exc:
        _err(f"dp3d-lmp: run failed: {exc}\n(see {out / 'log'})")
        return 3
    finally:
        if comm.Get_rank() == 0:
            jobs.record_end(status)
    if rec.get("stopped_by"):
        from .interrupts import SIGNAL_EXIT

        _say(f"stopped by {rec['stopped_by']} at step {int(rec['timestep'])}: density "
             f"{rec['density']:.4f}; the last _coordNNNN and its _NNNN_histc in {out} are "
             "the state to restart from")
        return SIGNAL_EXIT.get(str(rec["stopped_by"]), 0)
    _say(f"done at step {int(rec['timestep'])}: density {rec['density']:.4f}, pressure "
         f"{rec['pressure']:.4e} Pa")
    _say(f"dp3D outputs (log, tstress, zave, _coordNNNN) are in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
