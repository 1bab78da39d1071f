"""dp3d-lmp view / vdp3d / ovdp3d: vdp3D's pictures of a packing (guide 3.1).

For a `_coord` file and a per-particle property it writes an extended-XYZ file (OVITO
reads it: species, position, radius and the property as named columns, the periodic cell)
and renders a PNG with matplotlib: spheres drawn back to front in an oblique view, coloured
by the property, with a colour bar.

Properties: -z coordination; -disp, -dispx, -dispy, -dispz displacement from the first
_coord file of the folder; -force the largest normal contact force on the particle (its
contact law from the run's input, next to the output folder); -radius; -sigxx ... -sigyz
and -press the particle's stress (tension positive) and pressure, from the six stress
columns that dp3d-lmp writes after R in its _coord files (eq. 61, guide 3.1.30); -dens the
local density of each particle, its volume over that of its cell in the radical Voronoi
tessellation bounded by the objects (compute dp3d/radical_cell, guide 3.1.10).
"""

from __future__ import annotations

import ctypes
import math
import re
from pathlib import Path

import numpy as np

from dp3d_lmp.translators.coordfile import CoordFile, read_coord
from dp3d_lmp.translators.errors import Dp3dInputError
from dp3d_lmp.translators.lammps_syntax import compute, exact
from dp3d_lmp.translators.large_dens import (
    format_voronoi_dens,
    object_bounded_axes,
    static_cell_walls,
)
from dp3d_lmp.translators.periodic import nearest_image

from .info import periodicity, run_metadata
from .outlines import object_outlines, view_cell
from .own_files import MARK, PNG_METADATA, XYZ_MARK, check_replaceable
from .packing import box_size, coordination

STRESS = ("sigxx", "sigyy", "sigzz", "sigxy", "sigxz", "sigyz")
PROPERTIES = ("i", "object", "z", "disp", "dispx", "dispy", "dispz", "force", "radius", *STRESS,
              "press", "dens")
UNITS = {"max_normal_force": "max normal force (N)", "material": "material",
         "coordination": "coordination (contacts)", "pressure": "pressure (Pa)",
         "voronoi_density": "local (Voronoi) relative density (-)",
         **{f"sig_{c}": f"sigma_{c} (Pa)" for c in ("xx", "yy", "zz", "xy", "xz", "yz")}}
LENGTHS = ("displacement", "displacement_x", "displacement_y", "displacement_z", "radius")
LATER = {"class": "cluster ids (bonds work)", "Temp": "temperatures (thermal work)",
         "sigvor": "per-particle stress over the Voronoi volume, eq. (62)"}


def coord_files(folder: Path) -> list[Path]:
    """The _coordNNNN files of a run folder, in order (not the pictures made of them)."""
    return sorted(p for p in folder.glob("_coord*") if re.fullmatch(r"_coord\d+", p.name))


def _first_coord(path: Path) -> Path:
    coords = coord_files(path.parent)
    return coords[0] if coords else path


def particle_property(path: Path, name: str) -> tuple[np.ndarray, str]:
    c = read_coord(path)
    periodic, _ = periodicity(path)
    if name == "z":
        return coordination(c, periodic), "coordination"
    if name == "radius":
        return np.array([p.radius for p in c.particles]), "radius"
    if name in ("i", "object"):     # vdp3D -i: the packing; -object: with its objects
        return np.array([p.material for p in c.particles], dtype=int), "material"
    if name.startswith("disp"):
        ref = read_coord(_first_coord(path))
        if ref.n_particles != c.n_particles:
            raise Dp3dInputError(f"{_first_coord(path).name} has another particle count")
        x = np.array([[p.x, p.y, p.z] for p in c.particles])
        x0 = np.array([[p.x, p.y, p.z] for p in ref.particles])
        d = nearest_image(x - x0, box_size(c), periodic)   # periodic jumps are not moves
        if name == "disp":
            return np.linalg.norm(d, axis=1), "displacement"
        k = "xyz".index(name[-1])
        return d[:, k], f"displacement_{name[-1]}"
    if name == "force":
        return _max_normal_force(path, c), "max_normal_force"
    if name in STRESS or name == "press":
        return _particle_stress(path, c, name)
    if name == "dens":
        return voronoi_density(path, c), "voronoi_density"
    if name in LATER:
        raise Dp3dInputError(f"not supported yet: -{name}, {LATER[name]} (guide 3.1)")
    raise Dp3dInputError(f"unknown property -{name}; valid: " + " ".join(
        "-" + p for p in PROPERTIES))


def voronoi_density(path: Path, c: CoordFile) -> np.ndarray:
    """Each particle's volume over its cell's in the radical Voronoi tessellation of the
    packing (weights = radii), bounded as dp3D 3.6's is: by the file's objects and, on
    the non-periodic axes, by the particles' extent (compute dp3d/radical_cell). Neighbours
    up to 3 largest diameters cut a cell. Periodicity from an input_dp3D beside the file,
    else periodic."""
    from mpi4py import MPI  # noqa: F401  (before lammps)

    import lammps

    periodic, _ = periodicity(path)
    # what objects bound is not periodic (a cylinder needs the two axes across it free)
    periodic = tuple(f and k not in object_bounded_axes(c) for k, f in enumerate(periodic))
    r = np.array([p.radius for p in c.particles])
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    try:
        lo, hi = c.box[:3], c.box[3:]
        for cmd in ("units si", "atom_style sphere", "atom_modify map array",
                    "boundary " + " ".join("p" if f else "f" for f in periodic),
                    "region box block " + " ".join(
                        f"{float(lo[k]):.17g} {float(hi[k]):.17g}" for k in range(3)),
                    "create_box 1 box", f"comm_modify cutoff {6.3 * float(r.max()):.17g}",
                    # no pair interaction is needed: a skin of a particle diameter, not
                    # LAMMPS's 1 mm default for SI units (and bins not much finer: a
                    # tenth of a radius made 10^8 bins of a 4000-particle cylinder)
                    f"neighbor {2.0 * float(r.max()):.17g} bin"):
            lmp.command(cmd)
        # all particles in one library call (a create_atoms command each costs ~1 ms)
        n = len(c.particles)
        xyz = [v for p in c.particles for v in (p.x, p.y, p.z)]
        lmp.create_atoms(n, list(range(1, n + 1)), [1] * n, xyz)
        lmp.scatter_atoms("radius", 1, 1, (ctypes.c_double * n)(*r.tolist()))
        lmp.command(compute("dp3d_vor", "dp3d/radical_cell",
                            ("cutoff", exact(6.0 * float(r.max())),
                             static_cell_walls(c, tuple(periodic)))))
        lmp.command("pair_style zero 1e-30")
        lmp.command("pair_coeff * *")
        lmp.command("run 0 post no")
        # every rank gets all cells, in atom-id order (mpirun -np N dp3d-lmp voronoi ...)
        volume = np.array(lmp.gather("c_dp3d_vor", 1, 1))
    finally:
        lmp.close()
    return 4.0 / 3.0 * np.pi * r ** 3 / volume


def write_voronoi_densities(path: Path, overwrite: bool = False) -> Path:
    """FILE_voronoi_dens (docs/outputs.md): 'n density' for each particle n = 1..N, its
    local relative density in the radical Voronoi tessellation, as dp3D 3.6 writes it."""
    target = path.with_name(f"{path.name}_voronoi_dens")
    if target.exists() and not overwrite:
        raise FileExistsError(f"{target} exists; refusing to overwrite it")
    dens = voronoi_density(path, read_coord(path))
    from mpi4py import MPI

    if MPI.COMM_WORLD.Get_rank() != 0:
        return target                    # rank 0 writes
    target.write_text(format_voronoi_dens(dens))
    return target


def _particle_stress(path: Path, c: CoordFile, name: str) -> tuple[np.ndarray, str]:
    """A stress component (Pa) or the pressure of each particle, from the _coord file."""
    stresses = c.particle_stresses()
    if stresses is None:
        raise Dp3dInputError(f"-{name}: this coordinate file has no per-particle stress "
                             "columns (the _coord files of a run have them: sigxx_MPa ...)",
                             str(path))
    sig = np.array(stresses)
    if name == "press":
        return -sig[:, :3].mean(axis=1), "pressure"
    return sig[:, STRESS.index(name)], f"sig_{name[3:]}"


def _max_normal_force(path: Path, c: CoordFile) -> np.ndarray:
    """The largest normal force on each particle (vdp3D -force)."""
    rows = contact_rows(path, c, "-force")
    out = np.zeros(c.n_particles)
    for row in rows:
        for t in (int(row[0]), int(row[1])):
            out[t - 1] = max(out[t - 1], row[4])
    return out


def contact_rows(path: Path, c: CoordFile, asked: str) -> np.ndarray:
    """compute dp3d/contacts' rows (i j delta a N ..., SI units) for this configuration:
    the run's own contact law, evaluated by LAMMPS and pair dp3d (no second copy of the
    laws here). Plastified contacts count as loading: a _coord file has no contact
    history."""
    from mpi4py import MPI  # noqa: F401  (before lammps)

    import lammps
    from lammps import LMP_STYLE_LOCAL, LMP_TYPE_ARRAY

    from .driver import CONTACT_COLUMNS

    folder = path.parent / "lammps"
    meta = run_metadata(path)
    if meta is None:
        raise Dp3dInputError(f"{asked} needs the run's output folder (lammps/dp3d_case.json "
                             "beside the _coord file) to know the contact law", str(path))
    s = meta["length_scale_to_m"]
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none", "-var", "dp3d_dir",
                                 str(folder)])
    try:
        lmp.command(f"include {folder / 'case.lmp'}")
        lo, hi = np.array(c.box[:3]) * s, np.array(c.box[3:]) * s
        lmp.command("change_box all " + " ".join(
            f"{a} final {float(lo[k]):.17g} {float(hi[k]):.17g}" for k, a in enumerate("xyz"))
            + " units box")
        x = (np.array([[p.x, p.y, p.z] for p in c.particles]) * s).ravel()
        lmp.scatter_atoms("x", 1, 3, (len(x) * lammps.c_double)(*x))
        lmp.command(compute("dp3d_view", "dp3d/contacts"))
        lmp.command("run 0 post no")
        rows = lmp.numpy.extract_compute("dp3d_view", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
        n = CONTACT_COLUMNS          # compute dp3d/contacts' columns (driver.py)
        rows = np.zeros((0, n)) if rows is None else np.array(rows).reshape(-1, n)
    finally:
        lmp.close()
    return rows


def colour_bar_label(c: CoordFile, label: str) -> str:
    """The property with its unit; lengths in the coordinate file's own unit (its column
    header's, mm without one, as guide section 4 says)."""
    if label in LENGTHS:
        return f"{label.replace('_', ' ')} ({c.length_unit or 'mm'})"
    return UNITS.get(label, label)


def write_xyz(c: CoordFile, values: np.ndarray, name: str, target: Path,
              periodic: tuple[bool, bool, bool] = (True, True, True)) -> None:
    """Extended XYZ: the cell is the periodic box along periodic axes (pbc T), the
    container (the objects' walls) or the particles' extent along the others (pbc F)."""
    lo, hi = view_cell(c, periodic)
    size = hi - lo
    kind = "I" if values.dtype.kind in "iu" else "R"
    pbc = " ".join("T" if f else "F" for f in periodic)
    lines = [str(c.n_particles),
             f'Lattice="{size[0]:.12e} 0 0 0 {size[1]:.12e} 0 0 0 {size[2]:.12e}" '
             f'Origin="{lo[0]:.12e} {lo[1]:.12e} {lo[2]:.12e}" '
             f"Properties=species:S:1:pos:R:3:radius:R:1:{name}:{kind}:1 pbc=\"{pbc}\" "
             f"{XYZ_MARK}"]
    for p, v in zip(c.particles, values, strict=True):
        val = f"{int(v)}" if kind == "I" else f"{v:.12e}"
        lines.append(f"{p.label} {p.x:.12e} {p.y:.12e} {p.z:.12e} {p.radius:.12e} {val}")
    target.write_text("\n".join(lines) + "\n")


def render(c: CoordFile, values: np.ndarray, label: str, title: str, target: Path,
           pixels: tuple[int, int] = (900, 800),
           periodic: tuple[bool, bool, bool] = (True, True, True)) -> None:
    """Spheres in an oblique orthographic view, painted back to front, in their cell
    (grey), the objects drawn over them (red, dashed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    x = np.array([[p.x, p.y, p.z] for p in c.particles])
    r = np.array([p.radius for p in c.particles])
    az, el = math.radians(35.0), math.radians(25.0)
    right = np.array([math.cos(az), math.sin(az), 0.0])
    view = np.array([-math.sin(az) * math.cos(el), math.cos(az) * math.cos(el), math.sin(el)])
    up = np.cross(view, right)
    u, v, depth = x @ right, x @ up, x @ view
    order = np.argsort(-depth)                     # far first, near last
    dpi = 100
    fig, ax = plt.subplots(figsize=(pixels[0] / dpi, pixels[1] / dpi), dpi=dpi)
    patches = [Circle((u[k], v[k]), r[k]) for k in order]
    coll = PatchCollection(patches, cmap="viridis", edgecolor="k", linewidth=0.3)
    coll.set_array(np.asarray(values, float)[order])
    ax.add_collection(coll)
    lo, hi = view_cell(c, periodic)
    outlines = object_outlines(c, lo, hi)
    corners = np.array([[(lo, hi)[(k >> a) & 1][a] for a in range(3)] for k in range(8)])
    shown = np.vstack([x - r[:, None], x + r[:, None], corners, *outlines])
    su, sv = shown @ right, shown @ up
    pad = 0.02 * max(su.max() - su.min(), sv.max() - sv.min())
    ax.set_xlim(su.min() - pad, su.max() + pad)
    ax.set_ylim(sv.min() - pad, sv.max() + pad)
    ax.set_aspect("equal")
    ax.set_axis_off()
    for line in outlines:
        ax.plot(line @ right, line @ up, color="tab:red", linewidth=0.9, linestyle="--",
                zorder=3)
    # the edges of the cell, for orientation
    for a_ in range(8):
        for b_ in range(a_ + 1, 8):
            if bin(a_ ^ b_).count("1") == 1:
                seg = corners[[a_, b_]]
                ax.plot(seg @ right, seg @ up, color="0.5", linewidth=0.6, zorder=0)
    fig.colorbar(coll, ax=ax, label=colour_bar_label(c, label), shrink=0.8)
    ax.set_title(title, fontsize=11)
    fig.savefig(target, dpi=dpi, metadata=PNG_METADATA)
    plt.close(fig)


def view(path: Path, prop: str, out_dir: Path | None = None, overwrite: bool = False
         ) -> list[Path]:
    c = read_coord(path)
    values, name = particle_property(path, prop)
    folder = out_dir or path.parent
    xyz = folder / f"{path.name}_{prop}.xyz"
    png = folder / f"{path.name}_{prop}.png"
    for t in (xyz, png):
        check_replaceable(t, overwrite)
    periodic, _ = periodicity(path)
    write_xyz(c, values, name, xyz, periodic)
    render(c, values, name, f"{path.name}: {name}", png, periodic=periodic)
    written = [xyz, png]
    dens_file = path.with_name(f"{path.name}_voronoi_dens")
    if prop == "dens" and out_dir is None and not dens_file.exists():
        # as vdp3D -dens (guide 3.1.10): the file large_dens reads beside its packing
        dens_file.write_text(format_voronoi_dens(values))
        written.append(dens_file)
    return written


def animate(folder: Path, prop: str, overwrite: bool = False) -> list[Path]:
    """-anim: one picture per _coord file of a run, and an animated GIF of them."""
    from PIL import Image

    coords = coord_files(folder)
    if not coords:
        raise Dp3dInputError("no _coordNNNN file", str(folder))
    pngs = [view(c, prop, folder, overwrite)[1] for c in coords]
    gif = folder / f"anim_{prop}.gif"
    check_replaceable(gif, overwrite)
    frames = [Image.open(p).convert("P") for p in pngs]
    frames[0].save(gif, save_all=True, append_images=frames[1:], duration=500, loop=0,
                   comment=MARK.encode())
    return [*pngs, gif]


def run(args: list[str], overwrite: bool) -> str:
    args = [a for a in args if a != "--"]
    anim = "-anim" in args
    args = [a for a in args if a != "-anim"]
    props = [a[1:] for a in args if a.startswith("-")]
    files = [Path(a) for a in args if not a.startswith("-")]
    from .guide_tools import refusal

    for prop in props:
        refused = refusal("vdp3D", prop)
        if refused:
            raise refused
    if props in (["help"], ["h"]) or not args:
        return ("usage: vdp3d [-anim] -PROPERTY FILE (a _coord file, or with -anim a run's "
                "output folder, the current one by default); properties: "
                + " ".join("-" + p for p in PROPERTIES))
    if anim:                 # vdp3D -anim: the _coord files of the current folder, as -i
        props = props or ["i"]
        files = files or [Path(".")]
    if len(props) != 1 or len(files) != 1:
        raise Dp3dInputError("expected: [-anim] -PROPERTY FILE (a _coord file, or with -anim "
                             "a run's output folder); properties: "
                             + " ".join("-" + p for p in PROPERTIES))
    written = animate(files[0], props[0], overwrite) if anim else view(files[0], props[0],
                                                                        None, overwrite)
    said = "wrote " + " ".join(str(w) for w in written)
    alone = None if anim else displacement_without_reference(files[0], props[0])
    return f"{alone}\n{said}" if alone else said


def displacement_without_reference(path: Path, prop: str) -> str | None:
    """-disp of a _coord that is the first (or only) one of its folder: all zeros."""
    if prop.startswith("disp") and _first_coord(path).resolve() == path.resolve():
        return (f"warning: -{prop}: {path.name} is the first _coord file of its folder, "
                "so every displacement is zero (displacements are measured from the "
                "folder's first _coordNNNN file)")
    return None


def vdp3d_main(argv: list[str] | None = None) -> int:
    import sys

    from .cli import main

    return main(["view", *(sys.argv[1:] if argv is None else argv)])
