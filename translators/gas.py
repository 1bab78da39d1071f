"""input_gas (guide sections 2.1 and 3.4) and the gas of particles of ``cdp3D -gas``.

Particles of each class, in class order and within a class from the largest down, are
placed at random positions where they touch no particle placed before (random sequential
addition). Sizes:

- ``particle_size`` is a **diameter** in micrometres: "particle size" is a diameter in
  powder practice (sieve and laser sizes), and the guide's 2.1 classes of 1000, 700 and
  200 microm give a packing whose mean *radius* `cdp3D -info` reports separately;
- ``plus_minus``: uniform on d (1 +- sqrt(3) dev), whose standard deviation is dev * d
  (the guide: "the standard deviation normalized by the mean particle size");
- ``normal``: Gaussian of standard deviation dev * d, cut at 3 deviations and above 0;
- ``lognormal``: of mean d and standard deviation ``deviation`` (microm), as the guide says
  ("use the mean size and the standard deviation").

``relative_overlap`` r: two particles may be placed at a distance >= (Ri + Rj)(1 - r)
(r > 0 lets them overlap, r < 0 keeps a gap).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .coordfile import (
    PARTICLE_LABELS,
    CoordFile,
    CoordObject,
    ObjectKind,
    Particle,
    in_millimetres,
    write_coord,
)
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case, parse_input_text
from .keywords import AXES, FLAG, INT, STR, TEXT, VALUE, KeywordClass
from .keywords import spec as _k
from .periodic import nearest_image

MICRON = 1.0e-6
MAX_TRIES = 20000           # random positions tried for one particle before giving up


GAS_CLASSES: tuple[KeywordClass, ...] = (
    KeywordClass("coordinate file", "general conditions", "2.1", False,
                 (_k("file", TEXT, STR, meaning="name of the coordinate file to write"),),
                 required=True),
    KeywordClass("packing density to reach", "general conditions", "2.1", True, (
        _k("packing_density", VALUE, unit="-", meaning="relative density of the gas",
           valid="(0, 1)"),
        _k("relative_overlap", VALUE, default=0.0, unit="-", meaning="allowed overlap"),
    ), required=True),
    KeywordClass("boundary conditions", "general conditions", "2.1", True, (
        _k("periodicity", AXES, STR, default="1x1y1z", meaning="periodic axes"),
        _k("cyl_x", FLAG, meaning="cylindrical box along x"),
        _k("cyl_y", FLAG, meaning="cylindrical box along y"),
        _k("cyl_z", FLAG, meaning="cylindrical box along z"),
    )),
    KeywordClass("simulation box size ratios", "general conditions", "2.1", True, (
        _k("x", VALUE, default=1.0, valid="> 0"), _k("y", VALUE, default=1.0, valid="> 0"),
        _k("z", VALUE, default=1.0, valid="> 0"),
    )),
    KeywordClass("size distribution", "general conditions", "2.1", False, (
        _k("plus_minus", FLAG), _k("normal", FLAG), _k("lognormal", FLAG),
    ), default_flag="plus_minus"),
    KeywordClass("options", "general conditions", "2.1", True, (
        _k("none", FLAG), _k("initial_file", VALUE, STR), _k("attach", VALUE, STR),
    )),
    KeywordClass("prop. of class", "classes", "2.1, 3.4", True, (
        _k("number", VALUE, INT, meaning="number of particles", valid="> 0"),
        _k("mat", VALUE, INT, default=1, meaning="material index 0-9"),
        _k("name", VALUE, STR, default="cu", meaning="particle label"),
        _k("particle_size", VALUE, unit="microm", meaning="mean diameter", valid="> 0"),
        _k("deviation", VALUE, default=0.0, meaning="size deviation", valid=">= 0"),
        _k("Temp", VALUE, meaning="temperature of the class"),
        _k("motif", VALUE, STR, meaning="bonded motif (3.4)"),
        _k("max_angle", VALUE, meaning="motif angle (3.4)"),
    ), repeated_blocks=True),
    KeywordClass("random seed", "numerics", "2.1", False,
                 (_k("random_seed", VALUE, INT, default=0, meaning="seed"),)),
)


@dataclass(frozen=True)
class GasClass:
    number: int
    material: int
    label: str
    diameter: float      # m
    deviation: float


def parse_input_gas(path: str | Path) -> Case:
    p = Path(path)
    if not p.is_file():
        raise Dp3dInputError("input_gas file not found", str(p))
    return parse_input_text(p.read_text(errors="replace"), str(p), GAS_CLASSES)


def _check(case: Case) -> Case:
    for b in case.all_blocks("prop. of class"):
        for name in ("Temp", "motif", "max_angle"):
            if name in b.values:
                raise NotSupportedYet(f"not supported yet: {name}= in '# prop. of class:' "
                                      "(guide 3.4, motifs and temperatures)", case.path,
                                      b.values[name].line)
        for name in ("number", "particle_size"):
            if name not in b.values:
                raise Dp3dInputError(f"'# prop. of class:' (line {b.line}) needs {name}=",
                                     case.path, b.line)
    for name in ("initial_file", "attach"):
        v = case.value("options", name)
        if v is not None:
            raise NotSupportedYet(f"not supported yet: {name}= in '# options:' (guide 2.1)",
                                  case.path)
    return case


def gas_classes(case: Case) -> list[GasClass]:
    out = []
    for b in case.all_blocks("prop. of class"):
        number, mat = int(case.block_value(b, "number")), int(case.block_value(b, "mat"))
        label = str(case.block_value(b, "name"))
        if number < 1:
            raise Dp3dInputError(f"number={number}: expected at least 1 particle", case.path,
                                 b.line)
        if not 0 <= mat <= 9:
            raise Dp3dInputError(f"mat={mat}: expected a material index 0-9", case.path, b.line)
        if label not in PARTICLE_LABELS:
            raise Dp3dInputError(f"name={label}: not a permitted label (guide 4.2)", case.path,
                                 b.line)
        size = case.block_value(b, "particle_size")
        if size <= 0:
            raise Dp3dInputError("particle_size must be > 0", case.path, b.line)
        out.append(GasClass(number, mat, label, float(size) * MICRON,
                            float(case.block_value(b, "deviation"))))
    if not out:
        raise Dp3dInputError("no '# prop. of class N:' block", case.path)
    return out


def draw_diameters(c: GasClass, distribution: str, rng: np.random.Generator) -> np.ndarray:
    d, dev, n = c.diameter, c.deviation, c.number
    if distribution == "plus_minus":
        half = math.sqrt(3.0) * dev
        return d * (1.0 + half * (2.0 * rng.random(n) - 1.0))
    if distribution == "normal":
        z = np.clip(rng.standard_normal(n), -3.0, 3.0)
        return np.maximum(d * (1.0 + dev * z), 1e-3 * d)
    # lognormal of mean d and standard deviation dev (microm)
    s = dev * MICRON
    sigma2 = math.log(1.0 + (s / d) ** 2)
    mu = math.log(d) - 0.5 * sigma2
    return rng.lognormal(mu, math.sqrt(sigma2), n)


class _Grid:
    """Cells of side >= the largest diameter: a new sphere meets only the 27 cells around."""

    def __init__(self, lo: np.ndarray, size: np.ndarray, cell: float, periodic: tuple[bool, ...]):
        self.lo, self.size, self.periodic = lo, size, periodic
        self.n = np.maximum(1, np.floor(size / cell).astype(int))
        self.cells: dict[tuple[int, int, int], list[int]] = {}

    def key(self, x: np.ndarray) -> tuple[int, int, int]:
        c = np.floor((x - self.lo) / self.size * self.n).astype(int)
        return tuple(int(min(max(v, 0), n - 1)) for v, n in zip(c, self.n, strict=True))

    def near(self, x: np.ndarray) -> list[int]:
        k = self.key(x)
        out: list[int] = []
        ranges = []
        for a in range(3):
            r = {k[a] + o for o in (-1, 0, 1)}
            if self.periodic[a]:
                r = {v % self.n[a] for v in r}
            else:
                r = {v for v in r if 0 <= v < self.n[a]}
            ranges.append(r)
        for i in ranges[0]:
            for j in ranges[1]:
                for m in ranges[2]:
                    out.extend(self.cells.get((i, j, m), ()))
        return out

    def add(self, index: int, x: np.ndarray) -> None:
        self.cells.setdefault(self.key(x), []).append(index)


def make_gas(case: Case) -> CoordFile:
    classes = gas_classes(_check(case))
    distribution = case.choice("size distribution")
    seed = int(case.value("random seed", "random_seed"))
    rng = np.random.default_rng(seed & 0xFFFFFFFF)
    target = case.value("packing density to reach", "packing_density")
    if target is None or not 0.0 < target < 1.0:
        raise Dp3dInputError(f"packing_density={target}: expected a value in (0, 1)", case.path)
    overlap = float(case.value("packing density to reach", "relative_overlap"))
    flags = case.flags("boundary conditions")
    cyl_axis = next(("xyz".index(f[-1]) for f in flags if f.startswith("cyl_")), None)
    per_token = case.value("boundary conditions", "periodicity")
    periodic = tuple(per_token[2 * a] == "1" for a in range(3))
    ratios = np.array([float(case.value("simulation box size ratios", a)) for a in "xyz"])
    if (ratios <= 0).any():
        raise Dp3dInputError("box size ratios must be > 0", case.path)

    # within a class the largest go first: small ones then find room between them (2.1)
    diam = [np.sort(draw_diameters(c, distribution, rng))[::-1] for c in classes]
    solid = sum(float(np.sum(math.pi / 6.0 * d ** 3)) for d in diam)
    shape_volume = float(np.prod(ratios))
    if cyl_axis is not None:            # inscribed cylinder of the ratio box
        others = [a for a in range(3) if a != cyl_axis]
        shape_volume *= math.pi / 4.0
        if ratios[others[0]] != ratios[others[1]]:
            raise Dp3dInputError("a cylindrical box needs equal ratios across its axis",
                                 case.path)
    scale = (solid / target / shape_volume) ** (1.0 / 3.0)
    size = ratios * scale
    lo = -0.5 * size
    dmax = max(float(d.max()) for d in diam)
    grid = _Grid(lo, size, dmax, periodic)
    xs = np.empty((sum(len(d) for d in diam), 3))
    rs = np.empty(len(xs))
    mats: list[tuple[int, str]] = []
    n = 0
    placed_volume = 0.0
    for c, d in zip(classes, diam, strict=True):
        for di in d:
            r = 0.5 * di
            for _ in range(MAX_TRIES):
                x = lo + rng.random(3) * size
                if cyl_axis is not None:
                    o = [a for a in range(3) if a != cyl_axis]
                    rc = math.hypot(x[o[0]], x[o[1]])
                    if rc + r > 0.5 * size[o[0]]:
                        continue
                for a in range(3):   # free faces: the sphere stays inside the box
                    if not periodic[a] and (x[a] - r < lo[a] or x[a] + r > lo[a] + size[a]):
                        break
                else:
                    near = grid.near(x)
                    if near:
                        dv = nearest_image(xs[near] - x, size, periodic)
                        lim = (rs[near] + r) * (1.0 - overlap)
                        if np.any(np.einsum("ij,ij->i", dv, dv) < lim * lim):
                            continue
                    break
            else:
                reached = placed_volume / (shape_volume * scale ** 3)
                raise Dp3dInputError(
                    f"could not place particle {n + 1} of {len(xs)} after {MAX_TRIES} random "
                    f"tries: the gas reached a relative density of {reached:.4f}, not the "
                    f"packing_density={target} asked for (random sequential placement jams "
                    "near 0.38 for equal spheres)", case.path)
            xs[n], rs[n] = x, r
            grid.add(n, x)
            mats.append((c.material, c.label))
            placed_volume += 4.0 / 3.0 * math.pi * r ** 3
            n += 1
    particles = tuple(Particle(m, lab, float(x[0]), float(x[1]), float(x[2]), float(r))
                      for (m, lab), x, r in zip(mats, xs, rs, strict=True))
    objects: tuple[CoordObject, ...] = ()
    if cyl_axis is not None:
        axis = tuple(1.0 if a == cyl_axis else 0.0 for a in range(3))
        other = next(a for a in range(3) if a != cyl_axis)
        objects = (CoordObject(0, ObjectKind.CYLINDER, (*axis, 0.5 * float(size[other])),
                               (0.0, 0.0, 0.0)),)
    box = (*map(float, lo), *map(float, lo + size))
    return CoordFile(box=box, particles=particles, objects=objects)  # type: ignore[arg-type]


def generate_gas(folder: str | Path, overwrite: bool = False) -> tuple[Path, CoordFile]:
    d = Path(folder)
    case = parse_input_gas(d / "input_gas")
    target = d / case.coordinate_file
    if target.resolve() == (d / "input_gas").resolve():
        raise Dp3dInputError("the coordinate file to write is input_gas itself: name another "
                             "file under '# coordinate file:'", case.path)
    coord = in_millimetres(make_gas(case), "m")     # written as dp3D 3.6 writes it (mm)
    write_coord(coord, target, overwrite=overwrite)
    return target, coord
