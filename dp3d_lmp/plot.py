"""dp3d-lmp plot / ddp3d: ddp3D's curves (guide 3.5) as PNG files made with matplotlib.

    ddp3d -dens -sigzz -sigxx [xrange/a:b/] [yrange/a:b/]      curves of a run's outputs
    ddp3d -histo -z _coord0009                                  coordination histogram
    ddp3d -dens -sigzz anim      the curves with a point that follows the _coord files (GIF)

Labels come from the headers of the run's `tstress`, `zave` and `cstatus` files: a column
`sig_xx` is `-sigxx` (underscores dropped); dp3D's own spellings are kept as aliases
(`-dens`, `-dgeom`, `-epsx`, `-z`, `-p`, `-time_s`, `-time_h`, `-time_y`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dp3d_lmp.translators.errors import Dp3dInputError

from .own_files import PNG_METADATA, check_replaceable, mark_gif

DATA_FILES = ("tstress", "zave", "cstatus", "object")
# dp3D spelling -> (column, factor, axis label)
ALIASES = {
    "dens": ("density", 1.0, "relative density"),
    "dgeom": ("density_geom", 1.0, "relative density (geometric contacts)"),
    "epsx": ("eps_xx", 1.0, "strain xx"),
    "epsy": ("eps_yy", 1.0, "strain yy"),
    "epsz": ("eps_zz", 1.0, "strain zz"),
    "time_s": ("time", 1.0, "time (s)"),
    "time_h": ("time", 1.0 / 3600.0, "time (h)"),
    "time_y": ("time", 1.0 / (3600.0 * 24.0 * 365.25), "time (year)"),
    "timestep": ("timestep", 1.0, "time step"),
    "p": ("pressure", 1.0e-6, "pressure (MPa)"),
    "z": ("z_mean", 1.0, "mean coordination"),
}
# the same quantities in dp3D 3.6's own columns (dp3d_tables.py), for dp3D's own files
# (in the units of ALIASES' labels: MPa, h, ...)
DP3D_ALIASES = {"dens": "C1rou", "dgeom": "C23dgeom", "epsx": "C2epsx", "epsy": "C3epsy",
                "epsz": "C4epsz", "time_s": "C6time(s)", "time_h": "C7time(h)",
                "timestep": "C5istep", "p": "C9pmean", "z": "C5zaver"}
# ddp3D's y labels for dp3D's columns whose names differ (dp3D 3.6's ddp3D_valid_y_labels)
DP3D_Y_ALIASES = {"Mises": "C10q(Mises)", "kin_n": "C25kin_n", "Ddot": "C24Ddot"}
DP3D_COLUMN = re.compile(r"C\d+(.*?)(\((.*)\))?")
X_LABELS = ("dens", "dgeom", "epsx", "epsy", "epsz", "time_s", "time_h", "time_y", "timestep",
            "p")
UNITS = {"sig": "Pa", "pressure": "Pa", "time": "s", "dt": "s", "epsvdot": "1/s",
         "kin_energy": "J", "force": "N", "fx_": "N", "fy_": "N", "fz_": "N"}


@dataclass
class Series:
    column: str
    factor: float
    label: str


def read_table(path: Path) -> dict[str, np.ndarray]:
    """A column file (ours or dp3D's: Latin-1 bytes in a header, a status word in a
    _tag column): its numeric columns by name; a column of words is left out."""
    from dp3d_lmp.translators.fortran import read_dp3d_text

    lines = read_dp3d_text(path).splitlines()
    if not lines:
        raise Dp3dInputError("empty file", str(path))
    head = lines[0].split()
    cells = [x.split() for x in lines[1:] if x.strip()]
    out: dict[str, np.ndarray] = {}
    for k, h in enumerate(head):
        try:
            out[h] = np.array([float(row[k]) for row in cells])
        except (ValueError, IndexError):
            continue                  # dp3D's C6cstatus: hertzian, plastic, ...
    return out


def load_run(folder: Path) -> dict[str, dict[str, np.ndarray]]:
    tables = {n: read_table(folder / n) for n in DATA_FILES if (folder / n).is_file()}
    if not tables:
        raise Dp3dInputError(f"no {', '.join(DATA_FILES)} file: not the output folder of a run "
                             "(use --dir)", str(folder))
    return tables


def _column_series(col: str) -> Series:
    """A column as plotted: stresses in MPa (readable), the rest in the file's unit."""
    m = DP3D_COLUMN.fullmatch(col)
    if m:                 # dp3D's own columns are in dp3D's units: MPa, s, h, mJ, microns
        name, unit = m.group(1), m.group(3) or ""
        if name.startswith(("sig", "pmean", "q")):
            unit = "MPa"
        elif name.endswith("dot"):             # the strain rates, Ddot
            unit = "1/s"
        unit = {"mic": "microns"}.get(unit, unit)
        return Series(col, 1.0, f"{name} ({unit})" if unit else name)
    unit = next((u for k, u in UNITS.items() if col.startswith(k)), "")
    if unit == "Pa":
        return Series(col, 1.0e-6, f"{col} (MPa)")
    return Series(col, 1.0, f"{col} ({unit})" if unit else col)


def dp3d_label(col: str) -> str:
    """ddp3D's label of a column: underscores dropped, except in the composites' columns,
    which dp3D spells -sigzz_mat_1 (guide 3.6)."""
    dp3d = DP3D_COLUMN.fullmatch(col)
    if dp3d:              # dp3D's own: C13sigzz is -sigzz, C6time(s) is -time
        return dp3d.group(1)
    m = re.fullmatch(r"sig_(\w\w)_mat_(\d+)", col)
    return f"sig{m.group(1)}_mat_{m.group(2)}" if m else col.replace("_", "")


def _ours_first(columns: set[str]) -> list[str]:
    """Our columns (SI, named) before dp3D's numbered ones, which repeat them in dp3D's
    units: a label both have is ours."""
    return sorted(c for c in columns if not DP3D_COLUMN.fullmatch(c)) + sorted(
        (c for c in columns if DP3D_COLUMN.fullmatch(c)),
        key=lambda c: (int(re.match(r"C(\d+)", c).group(1)), c))


def series_for(name: str, tables: dict[str, dict[str, np.ndarray]]) -> Series:
    columns = {c for t in tables.values() for c in t}
    if name in ALIASES and ALIASES[name][0] in columns:
        col, f, label = ALIASES[name]
        return Series(col, f, label)
    if name in DP3D_ALIASES and DP3D_ALIASES[name] in columns:       # dp3D's own file
        return Series(DP3D_ALIASES[name], 1.0, ALIASES[name][2])
    if name in DP3D_Y_ALIASES and DP3D_Y_ALIASES[name] in columns:
        return _column_series(DP3D_Y_ALIASES[name])
    for col in _ours_first(columns):
        if dp3d_label(col) == name or col == name:
            return _column_series(col)
    raise Dp3dInputError(f"unknown label -{name}; valid labels: " + " ".join(
        "-" + n for n in valid_y_labels(tables)))


def _has(name: str, columns: set[str]) -> bool:
    return ALIASES[name][0] in columns or DP3D_ALIASES.get(name) in columns


def valid_x_labels(tables: dict[str, dict[str, np.ndarray]]) -> list[str]:
    columns = {c for t in tables.values() for c in t}
    return [n for n in X_LABELS if _has(n, columns)]


def valid_y_labels(tables: dict[str, dict[str, np.ndarray]]) -> list[str]:
    columns = {c for t in tables.values() for c in t}
    out = [n for n in ALIASES if (n not in X_LABELS or n == "p") and _has(n, columns)]
    for c in _ours_first(columns):
        lab = dp3d_label(c)
        if lab not in out and c not in ("timestep", "C5istep"):
            out.append(lab)
    return out


def row_keys(tables: list[dict[str, np.ndarray]]) -> list[np.ndarray]:
    """What joins the rows of several files: the time step where every file has it (ours),
    else the row number (dp3D's own zave and cstatus have no step column; their rows are
    tstress's, one per output)."""
    if all("timestep" in t for t in tables):
        return [t["timestep"] for t in tables]
    if all("C5istep" in t for t in tables):
        return [t["C5istep"] for t in tables]
    return [np.arange(len(next(iter(t.values())))) for t in tables]


def _values(s: Series, tables: dict[str, dict[str, np.ndarray]], steps: np.ndarray) -> np.ndarray:
    listed = list(tables.values())
    for t, keys in zip(listed, row_keys(listed), strict=True):
        if s.column in t:
            index = {int(v): k for k, v in enumerate(keys)}
            return np.array([t[s.column][index[int(v)]] for v in steps]) * s.factor
    raise AssertionError(s.column)


def _range(text: str) -> tuple[float, float]:
    m = re.fullmatch(r"[xy]range/([^:]+):([^/]+)/", text)
    if not m:
        raise Dp3dInputError(f"'{text}': expected xrange/min:max/ or yrange/min:max/")
    try:
        return float(m.group(1)), float(m.group(2))
    except ValueError:
        raise Dp3dInputError(f"'{text}': min and max must be numbers") from None


def curves(folder: Path, labels: list[str], xrange: tuple[float, float] | None = None,
           yrange: tuple[float, float] | None = None):
    """The matplotlib figure of y labels against an x label, from a run's output folder."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tables = load_run(folder)
    if labels[0] not in valid_x_labels(tables):
        raise Dp3dInputError(f"unknown x label -{labels[0]}; valid x labels: "
                             + " ".join("-" + n for n in valid_x_labels(tables)))
    xs = series_for(labels[0], tables)
    ys = [series_for(n, tables) for n in labels[1:]]
    # the rows that every needed file shares (tstress, zave and cstatus share time steps)
    needed = [t for t in tables.values() if any(s.column in t for s in (xs, *ys))]
    keys = row_keys(needed)
    steps = keys[0]
    for k in keys[1:]:
        steps = np.intersect1d(steps, k)
    tables = {str(i): t for i, t in enumerate(needed)}
    x = _values(xs, tables, steps)
    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=110)
    for s in ys:
        ax.plot(x, _values(s, tables, steps), label=s.label, linewidth=1.6)
    ax.set_xlabel(xs.label, fontsize=12)
    units = sorted({m.group(1) for s in ys if (m := re.search(r"\((.*)\)", s.label))})
    ylabel = ys[0].label if len(ys) == 1 else ("value" + (f" ({', '.join(units)})"
                                                          if units else ""))
    ax.set_ylabel(ylabel, fontsize=12)
    if xrange:
        ax.set_xlim(*xrange)
    if yrange:
        ax.set_ylim(*yrange)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=11)
    ax.set_title(f"{folder.resolve().name}: " + " ".join("-" + n for n in labels), fontsize=11)
    fig.tight_layout()
    return fig


def coord_steps(folder: Path) -> list[tuple[str, int]]:
    """(_coord file, time step) of each coordinate file of a run, from its log."""
    log = folder / "log"
    if not log.is_file():
        raise Dp3dInputError("anim needs the run's log (which says when each _coord was "
                             "written)", str(folder))
    return [(m.group(1), int(m.group(2))) for m in
            re.finditer(r"wrote (_coord\d+) at step (\d+)", log.read_text())]


def animate(fig, folder: Path, labels: list[str], target: Path) -> int:
    """ddp3D's anim: the figure's curves with a marker, per curve, at the state of each
    _coord file in turn, written as an animated GIF; returns the number of frames."""
    from matplotlib.animation import PillowWriter

    tables = load_run(folder)
    xs = series_for(labels[0], tables)
    steps_of = coord_steps(folder)
    if not steps_of:
        raise Dp3dInputError("the log names no _coord file with its time step (runs before "
                             "this version did not log it)", str(folder / "log"))
    (ax,) = fig.axes
    lines = list(ax.lines)
    markers = [ax.plot([], [], "o", color=ln.get_color(), markersize=9)[0] for ln in lines]
    title = ax.get_title()
    table = next(t for t in tables.values() if xs.column in t)
    writer = PillowWriter(fps=4)
    with writer.saving(fig, str(target), dpi=80):
        for name, step in steps_of:
            k = int(np.argmin(np.abs(table["timestep"] - step)))    # the row of that step
            for ln, mk in zip(lines, markers, strict=True):
                x, y = ln.get_xdata(), ln.get_ydata()
                kk = min(k, len(x) - 1)
                mk.set_data([x[kk]], [y[kk]])
            ax.set_title(f"{title}  ({name}, step {step})", fontsize=10)
            writer.grab_frame()
    return len(steps_of)


# dp3D's spellings for the _tag and _spy columns (guide 3.5: ddp3D -tag -indent -forceN)
TRACK_ALIASES = {"indent": "indentation", "forceN": "force_n", "forceT": "force_t",
                 "a": "contact_radius", "dens": "density", "time_s": "time",
                 "timestep": "timestep"}
# the same in dp3D 3.6's own _tag columns (dp3D's files, which have no column of ours),
# and what only dp3D's columns hold: sigN, the normal contact stress N/(pi a^2)
DP3D_TRACK_ALIASES = {"indent": "C18indent/2Rstar", "forceN": "C8forceN(N)",
                      "a": "C15a/2Rstar", "dens": "C1rou", "time_s": "C28time(s)",
                      "timestep": "C5istep", "sigN": "C9sigN(MPa)", "sigT": "C10sigT",
                      "epsx": "C2epsx", "epsy": "C3epsy", "epsz": "C4epsz"}


def track_labels(table: dict[str, np.ndarray]) -> list[str]:
    """dp3D's spellings for the columns present, then the other columns."""
    out = [a for a, c in TRACK_ALIASES.items() if c in table]
    taken = {TRACK_ALIASES[a] for a in out}
    for a, c in DP3D_TRACK_ALIASES.items():
        if c in table and a not in out:
            out.append(a)
            taken.add(c)
    return out + [c.replace("_", "") for c in table
                  if c not in taken and not DP3D_COLUMN.fullmatch(c)]


def tracked_curves(folder: Path, kind: str, xlabel: str, ylabels: list[str],
                   xrange: tuple[float, float] | None = None,
                   yrange: tuple[float, float] | None = None):
    """ddp3D -tag / -spy: one curve per _tag (contact) or _spy (particle) file."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = sorted(folder.glob(f"_{kind}*"))
    if not files:
        raise Dp3dInputError(f"no _{kind} file", str(folder))

    def column(name: str, table: dict[str, np.ndarray]) -> str:
        for col in (TRACK_ALIASES.get(name, name), DP3D_TRACK_ALIASES.get(name, name)):
            for c in table:
                if c == col or c.replace("_", "") == name:
                    return c
        raise Dp3dInputError(f"unknown label -{name} for -{kind}; valid labels: " + " ".join(
            "-" + n for n in track_labels(table)))

    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=110)
    for f in files:
        t = read_table(f)
        xc = column(xlabel, t)
        for yl in ylabels:
            yc = column(yl, t)
            tail = f"{yc} " if len(ylabels) > 1 else ""
            ax.plot(t[xc], t[yc], label=f"{tail}{f.name.lstrip('_')}", linewidth=1.4)
    ax.set_xlabel(_column_series(xc).label, fontsize=12)
    ax.set_ylabel(", ".join(_column_series(column(y, t)).label for y in ylabels), fontsize=12)
    if xrange:
        ax.set_xlim(*xrange)
    if yrange:
        ax.set_ylim(*yrange)
    ax.grid(alpha=0.3)
    if len(files) * len(ylabels) <= 12:
        ax.legend(fontsize=9)
    ax.set_title(f"{folder.resolve().name}: -{kind} -{xlabel} " +
                 " ".join("-" + y for y in ylabels), fontsize=11)
    fig.tight_layout()
    return fig


def histogram(coord_file: Path, label: str):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from dp3d_lmp.translators.coordfile import read_coord

    from .info import periodicity
    from .packing import coordination

    if label not in ("z", "a"):
        raise Dp3dInputError(f"unknown histogram label -{label}; valid: -z -a")
    c = read_coord(coord_file)
    if label == "a":
        return _contact_size_histogram(coord_file, c, plt)
    z = coordination(c, periodicity(coord_file)[0])
    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=110)
    ax.hist(z, bins=np.arange(z.max() + 2) - 0.5,
            label=f"file {coord_file.name}: mean {z.mean():.3f}")
    ax.set_xlabel("coordination number", fontsize=12)
    ax.set_ylabel("number of particles", fontsize=12)
    ax.legend(fontsize=11)
    fig.tight_layout()
    return fig


def expand_groups(labels: list[str], tables: dict[str, dict[str, np.ndarray]]) -> list[str]:
    """ddp3D's group labels (dp3D 3.6's ddp3D script): -sig is -sigxx -sigyy -sigzz,
    -epsdot -epsxdot -epsydot -epszdot, and -forcex (-forcey, -forcez) the x force on each
    object of the object file."""
    out: list[str] = []
    for k, name in enumerate(labels):
        if k and name == "sig":
            out += ["sigxx", "sigyy", "sigzz"]
        elif k and name == "epsdot":       # dp3D's C20epsxdot C21epsydot C22epszdot
            out += ["epsxdot", "epsydot", "epszdot"]
        elif k and re.fullmatch(r"force[xyz]", name):
            columns = [c for c in tables.get("object", {}) if re.fullmatch(
                rf"f{name[-1]}_\d+", c)]
            if not columns:
                raise Dp3dInputError(f"-{name}: the forces on the objects come from the "
                                     "object file, which a run writes when its packing has "
                                     "objects; this run has none")
            out += [dp3d_label(c) for c in columns]
        else:
            out.append(name)
    return out


def ddp3d_help(folder: Path) -> str:
    """ddp3D -help (guide 3.5): the synopsis, the x labels and the data types."""
    try:
        xs = valid_x_labels(load_run(folder))
        where = f"in {folder.resolve()}"
    except Dp3dInputError:
        xs, where = list(X_LABELS), "(no run output here: every x label ddp3d knows)"
    return "\n".join([
        "usage: ddp3d [-tag|-spy|-histo] -X -Y1 -Y2 ... [xrange/min:max/] [yrange/min:max/] "
        "[anim]   (guide 3.5; in a run's output folder, or --dir FOLDER)",
        f"valid x labels {where}: " + " ".join("-" + n for n in xs),
        "ddp3d -X lists the y labels; ddp3d -tag, ddp3d -spy list the labels of the _tag and "
        "_spy files; ddp3d -histo -z FILE and -histo -a FILE draw histograms of a _coord file",
        "group labels: -sig (-sigxx -sigyy -sigzz), -epsdot (-epsxdot -epsydot -epszdot), "
        "-forcex|y|z (the object file's forces)"])


def _contact_size_histogram(coord_file: Path, c, plt):
    """ddp3D -histo -a (guide 2.3, Fig. 5b): the contacts' radii a over the particles' mean
    radius, from the run's contact law on this configuration."""
    from .view import contact_rows

    rows = contact_rows(coord_file, c, "-histo -a")
    if not len(rows):
        raise Dp3dInputError("no contact in this packing: no contact size to plot",
                             str(coord_file))
    from .info import run_metadata

    s = run_metadata(coord_file)["length_scale_to_m"]      # contact_rows needed it too
    from dp3d_lmp.translators.plugin_columns import CONTACT_COLUMNS

    ratio = rows[:, CONTACT_COLUMNS.index("a")] / (s * c.computed_mean_radius())
    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=110)
    ax.hist(ratio, bins=30, label=f"file {coord_file.name}: {len(rows)} contacts, mean "
            f"{ratio.mean():.4f}")
    ax.set_xlabel("contact radius a / mean particle radius (-)", fontsize=12)
    ax.set_ylabel("number of contacts", fontsize=12)
    ax.legend(fontsize=11)
    fig.tight_layout()
    return fig


def run(args: list[str], folder: Path, out: Path | None, overwrite: bool) -> str:
    """Parse ddp3D-style arguments; return what to print."""
    args = [a for a in args if a != "--"]
    labels = [a[1:] for a in args if a.startswith("-")]
    rest = [a for a in args if not a.startswith("-")]
    xr = yr = None
    files = []
    anim = "anim" in rest
    rest = [a for a in rest if a != "anim"]
    for a in rest:
        if a.startswith("xrange/"):
            xr = _range(a)
        elif a.startswith("yrange/"):
            yr = _range(a)
        else:
            files.append(a)
    if labels[:1] == ["help"]:
        return ddp3d_help(folder)
    from .guide_tools import refusal

    for name in labels:
        refused = refusal("ddp3D", name)
        if refused:
            raise refused
    if labels and labels[0] == "histo":
        if len(labels) != 2 or len(files) != 1:
            raise Dp3dInputError("expected: -histo -z COORDFILE or -histo -a COORDFILE")
        fig = histogram(Path(files[0]), labels[1])
        target = out or Path(files[0]).with_name(f"histo_{labels[1]}_{Path(files[0]).name}.png")
    elif labels and labels[0] in ("tag", "spy"):
        if len(labels) < 3:
            kind = labels[0]
            files_ = sorted(folder.glob(f"_{kind}*"))
            if not files_:
                raise Dp3dInputError(f"no _{kind} file", str(folder))
            cols = read_table(files_[0])
            return f"valid labels for -{kind}: " + " ".join("-" + n for n in track_labels(cols))
        fig = tracked_curves(folder, labels[0], labels[1], labels[2:], xr, yr)
        target = out or folder / ("plot_" + "_".join(labels) + ".png")
    else:
        tables = load_run(folder)
        if not labels:
            return "valid x labels: " + " ".join("-" + n for n in valid_x_labels(tables))
        if len(labels) == 1:
            series_for(labels[0], tables)
            return f"valid y labels for -{labels[0]}: " + " ".join(
                "-" + n for n in valid_y_labels(tables))
        if files:
            raise Dp3dInputError(f"unexpected argument '{files[0]}'")
        labels = expand_groups(labels, tables)
        fig = curves(folder, labels, xr, yr)
        target = out or folder / ("plot_" + "_".join(labels) + ".png")
        if anim:
            target = target.with_suffix(".gif")
            check_replaceable(target, overwrite)
            frames = animate(fig, folder, labels, target)
            _close(fig)
            mark_gif(target)
            return f"wrote {target} ({frames} frames, one per _coord file)"
    check_replaceable(target, overwrite)
    fig.savefig(target, metadata=PNG_METADATA)
    _close(fig)
    return f"wrote {target}"


def _close(fig) -> None:
    """A figure written is let go (pyplot keeps every figure it made until closed)."""
    import matplotlib.pyplot as plt

    plt.close(fig)


def ddp3d_main(argv: list[str] | None = None) -> int:
    """The `ddp3d` console command: ddp3D's spelling, in the current folder (or --dir)."""
    import sys

    from .cli import main

    argv = list(sys.argv[1:] if argv is None else argv)
    return main(["plot", *argv])
