"""dp3D coordinate files (guide section 4, Fig. 29): reader and writer.

Layout::

    particles: N objects: M bonded contacts: B mean radius: R
    xlo ylo zlo xhi yhi zhi
    <mat> <label>[*^+] x y z R [extra columns]      (N lines)
    list of objects:
    ** *****
    <mat> plane nx ny nz r
    . srate|irate|irota a b c d          (optional motion lines)
    . slave K
    . stress_ref
    ** *****
    <mat> cylin ax ay az radius
    C_cyl cx cy cz
    ** *****
    bonded contacts (i,j): B Coble|geom
      i j
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from .errors import Dp3dInputError
from .fortran import format_e, parse_int, parse_real

PARTICLE_LABELS = (
    "ac", "al", "ag", "am", "ar", "at", "au", "ba", "be", "bi", "bk", "br", "cd", "cu", "fe",
    "fr", "ge", "in", "li", "mg", "ni", "nb", "os", "pd", "po", "pt", "pu", "ra", "sn", "ti",
    "tm", "xi", "zn", "zr",
)
OBJECT_KINDS = ("plane", "cylin", "spher")
# spellings seen in the guide for the same objects
_OBJECT_ALIASES = {"plane": "plane", "cylin": "cylin", "cyl": "cylin", "spher": "spher",
                   "sphere": "spher"}
MOTION_KEYS = ("srate", "irate", "irota")
BOND_TYPES = ("Coble", "geom")


@dataclass(frozen=True)
class Particle:
    material: int
    label: str
    x: float
    y: float
    z: float
    radius: float
    tagged: bool = False
    spied: bool = False
    marked: bool = False
    extra: tuple[str, ...] = ()   # columns after R in _coord files, kept as written

    @property
    def flags(self) -> str:
        return ("+" if self.marked else "") + ("^" if self.spied else "") + (
            "*" if self.tagged else "")


@dataclass(frozen=True)
class Motion:
    kind: str                          # srate, irate or irota
    values: tuple[float, float, float, float]


@dataclass(frozen=True)
class CoordObject:
    material: int
    kind: str                          # plane, cylin or spher
    params: tuple[float, float, float, float]
    axis_point: tuple[float, float, float] | None = None   # C_cyl of a cylinder
    motions: tuple[Motion, ...] = ()
    slave_of: int | None = None        # number of the master object
    stress_ref: bool = False


@dataclass(frozen=True)
class CoordFile:
    box: tuple[float, float, float, float, float, float]
    particles: tuple[Particle, ...]
    objects: tuple[CoordObject, ...] = ()
    bonds: tuple[tuple[int, int], ...] = ()
    bond_type: str = "Coble"
    mean_radius: float | None = None   # as written in the header (information only)
    path: str | None = field(default=None, compare=False)

    @property
    def n_particles(self) -> int:
        return len(self.particles)

    def computed_mean_radius(self) -> float:
        return sum(p.radius for p in self.particles) / max(1, len(self.particles))


_HEADER = re.compile(
    r"particles:\s*(\S+)\s+objects:\s*(\S+)\s+bonded\s+contacts:\s*(\S+)\s+mean\s+radius:\s*(\S+)")


class _Reader:
    def __init__(self, path: str, text: str):
        self.path = path
        self.lines = text.splitlines()
        self.i = 0

    def error(self, msg: str, line: int | None = None) -> Dp3dInputError:
        return Dp3dInputError(msg, self.path, line if line is not None else self.i)

    def next(self, what: str) -> list[str]:
        while self.i < len(self.lines):
            self.i += 1
            toks = self.lines[self.i - 1].split()
            if toks:
                return toks
        raise self.error(f"file ends early: expected {what}", len(self.lines))

    def peek(self) -> list[str] | None:
        j = self.i
        while j < len(self.lines):
            toks = self.lines[j].split()
            if toks:
                return toks
            j += 1
        return None

    def real(self, text: str, what: str) -> float:
        try:
            return parse_real(text)
        except ValueError as exc:
            msg = f"{what}: expected a finite real number, found '{text}' ({exc})"
            raise self.error(msg) from None

    def int(self, text: str, what: str) -> int:
        try:
            return parse_int(text)
        except ValueError:
            raise self.error(f"{what}: expected an integer, found '{text}'") from None


def read_coord(path: str | Path) -> CoordFile:
    p = Path(path)
    if not p.is_file():
        raise Dp3dInputError("coordinate file not found", str(p))
    return parse_coord_text(p.read_text(errors="replace"), str(p))


def parse_coord_text(text: str, path: str = "coordinate file") -> CoordFile:
    r = _Reader(path, text)
    first = " ".join(r.next("the header line 'particles: N objects: M ...'"))
    m = _HEADER.search(first)
    if not m:
        raise r.error("expected the header 'particles: N objects: M bonded contacts: B mean "
                      f"radius: R', found '{first}'")
    n_part = r.int(m.group(1), "number of particles")
    n_obj = r.int(m.group(2), "number of objects")
    n_bond = r.int(m.group(3), "number of bonded contacts")
    mean_radius = r.real(m.group(4), "mean radius")

    box_toks = r.next("the box line 'xlo ylo zlo xhi yhi zhi'")
    if len(box_toks) != 6:
        raise r.error(f"box line: expected 6 numbers (xlo ylo zlo xhi yhi zhi), found "
                      f"{len(box_toks)}")
    box = tuple(r.real(t, "box line") for t in box_toks)
    for a in range(3):
        if box[a + 3] <= box[a]:
            raise r.error(f"box line: upper bound {box[a + 3]} <= lower bound {box[a]} on axis "
                          f"{'xyz'[a]}")

    particles: list[Particle] = []
    while True:
        toks = r.peek()
        if toks is None or toks[0] == "list" or toks[0] == "bonded":
            break
        toks = r.next("a particle line")
        particles.append(_particle(r, toks, len(particles) + 1))
    if len(particles) != n_part:
        raise r.error(f"the header announces {n_part} particles but {len(particles)} particle "
                      "lines follow", 1)

    objects: list[CoordObject] = []
    toks = r.peek()
    if toks is not None and toks[0] == "list":
        r.next("'list of objects:'")
        objects = _objects(r, n_part)
    if len(objects) != n_obj:
        raise r.error(f"the header announces {n_obj} objects but {len(objects)} are listed", 1)

    bonds: list[tuple[int, int]] = []
    bond_type = "Coble"
    toks = r.peek()
    if toks is not None:
        toks = r.next("'bonded contacts (i,j): B Coble|geom'")
        line = " ".join(toks)
        mb = re.match(r"bonded\s+contacts\s*\(i,j\):\s*(\S+)\s*(\S*)", line)
        if not mb:
            raise r.error(f"expected 'bonded contacts (i,j): B Coble|geom', found '{line}'")
        declared = r.int(mb.group(1), "number of bonded contacts")
        bond_type = mb.group(2) or "Coble"
        if bond_type not in BOND_TYPES:
            raise r.error(f"bond contact type: expected Coble or geom, found '{bond_type}'")
        total = n_part + len(objects)
        while r.peek() is not None:
            bt = r.next("a bond line 'i j'")
            if len(bt) != 2:
                raise r.error(f"bond line: expected two numbers 'i j', found '{' '.join(bt)}'")
            i, j = (r.int(t, "bond") for t in bt)
            for k in (i, j):
                if not 1 <= k <= total:
                    raise r.error(f"bond {i}-{j} names {k}, but there are only {n_part} "
                                  f"particles and {len(objects)} objects (1..{total})")
            if i == j:
                raise r.error(f"bond {i}-{j} joins a particle to itself")
            bonds.append((i, j))
        if declared != len(bonds):
            raise r.error(f"the bond list announces {declared} bonds but {len(bonds)} follow")
    if len(bonds) != n_bond:
        raise r.error(f"the header announces {n_bond} bonded contacts but {len(bonds)} are "
                      "listed", 1)
    return CoordFile(box=box, particles=tuple(particles), objects=tuple(objects),
                     bonds=tuple(bonds), bond_type=bond_type, mean_radius=mean_radius, path=path)


def _particle(r: _Reader, toks: list[str], number: int) -> Particle:
    if len(toks) < 6:
        raise r.error(f"particle {number}: expected 'material label x y z R', found "
                      f"'{' '.join(toks)}'")
    mat = r.int(toks[0], f"particle {number} material index")
    if not 0 <= mat <= 9:
        raise r.error(f"particle {number}: material index must be 0-9, found {mat}")
    raw = toks[1]
    label = raw.rstrip("*^+")
    flags = raw[len(label):]
    if label not in PARTICLE_LABELS:
        raise r.error(f"particle {number}: unknown label '{raw}' (permitted: "
                      f"{' '.join(PARTICLE_LABELS)}, optionally followed by * ^ +)")
    x, y, z, rad = (r.real(t, f"particle {number} coordinates and radius") for t in toks[2:6])
    if rad <= 0.0:
        raise r.error(f"particle {number}: radius must be > 0, found {toks[5]}")
    return Particle(mat, label, x, y, z, rad, tagged="*" in flags, spied="^" in flags,
                    marked="+" in flags, extra=tuple(toks[6:]))


def _objects(r: _Reader, n_part: int) -> list[CoordObject]:
    objects: list[CoordObject] = []
    cur: dict | None = None

    def flush() -> None:
        nonlocal cur
        if cur is not None:
            if cur["kind"] == "cylin" and cur["axis_point"] is None:
                raise r.error(f"object {n_part + len(objects) + 1} (cylin): missing its "
                              "'C_cyl x y z' line", cur["line"])
            objects.append(CoordObject(cur["mat"], cur["kind"], cur["params"],
                                       cur["axis_point"], tuple(cur["motions"]),
                                       cur["slave_of"], cur["stress_ref"]))
        cur = None

    while True:
        toks = r.peek()
        if toks is None or toks[0] == "bonded":
            break
        toks = r.next("an object line")
        head = toks[0]
        if set(head) <= {"*"}:               # '** *****' separators
            flush()
            continue
        if head == ".":
            if cur is None or len(toks) < 2:
                raise r.error(f"option line '{' '.join(toks)}' does not follow an object")
            key = toks[1]
            if key in MOTION_KEYS or key == "rate":
                if len(toks) != 6:
                    raise r.error(f"'. {key}': expected four numbers, found {len(toks) - 2}")
                vals = tuple(r.real(t, f"'. {key}' line") for t in toks[2:6])
                cur["motions"].append(Motion("srate" if key == "rate" else key, vals))
            elif key == "slave":
                if len(toks) != 3:
                    raise r.error("'. slave': expected the master object's number")
                cur["slave_of"] = r.int(toks[2], "'. slave' master object")
            elif key == "stress_ref":
                cur["stress_ref"] = True
            else:
                raise r.error(f"unknown object option '. {key}' (expected srate, irate, irota, "
                              "slave or stress_ref)")
            continue
        if head == "C_cyl":
            if cur is None or cur["kind"] != "cylin":
                raise r.error("'C_cyl' line does not follow a cylin object")
            if len(toks) != 4:
                raise r.error("'C_cyl': expected three coordinates")
            cur["axis_point"] = tuple(r.real(t, "C_cyl") for t in toks[1:4])
            continue
        # an object line: mat kind p1 p2 p3 p4
        if len(toks) != 6:
            raise r.error(f"object line: expected 'material kind a b c d', found "
                          f"'{' '.join(toks)}'")
        flush()
        mat = r.int(toks[0], "object material index")
        if not 0 <= mat <= 9:
            raise r.error(f"object material index must be 0-9, found {mat}")
        kind = _OBJECT_ALIASES.get(toks[1])
        if kind is None:
            raise r.error(f"unknown object label '{toks[1]}' (expected plane, cylin or spher)")
        params = tuple(r.real(t, f"{kind} parameters") for t in toks[2:6])
        if kind == "plane":
            norm = math.sqrt(sum(v * v for v in params[:3]))
            if abs(norm - 1.0) > 1e-6:
                raise r.error(f"plane normal ({', '.join(toks[2:5])}) is not a unit vector "
                              "(guide eq. 65)")
        if kind in ("cylin", "spher") and params[3] <= 0.0:
            raise r.error(f"{kind} radius must be > 0, found {toks[5]}")
        cur = {"mat": mat, "kind": kind, "params": params, "axis_point": None, "motions": [],
               "slave_of": None, "stress_ref": False, "line": r.i}
    flush()
    total = n_part + len(objects)
    for k, o in enumerate(objects, start=n_part + 1):
        if o.slave_of is not None and not n_part < o.slave_of <= total:
            raise r.error(f"object {k} is slave of {o.slave_of}, which is not an object "
                          f"({n_part + 1}..{total})")
    return objects


def format_coord(c: CoordFile) -> str:
    """The coordinate file text; write(read(write(c))) gives the same bytes."""
    mean = c.mean_radius if c.mean_radius is not None else c.computed_mean_radius()
    out = [
        f"particles: {len(c.particles):7d} objects: {len(c.objects):6d} bonded contacts: "
        f"{len(c.bonds):6d} mean radius:  {format_e(mean)}",
        " ".join(format_e(v) for v in c.box),
    ]
    for p in c.particles:
        cols = [f"{p.material}", f"{p.label + p.flags:<6s}"]
        cols += [f"{format_e(v):>19s}" for v in (p.x, p.y, p.z, p.radius)]
        cols += list(p.extra)
        out.append(" ".join(cols))
    if c.objects:
        out.append("list of objects:")
        out.append("** *****")
        for o in c.objects:
            out.append(f"{o.material} {o.kind:<5s} " + " ".join(
                f"{format_e(v):>19s}" for v in o.params))
            for mo in o.motions:
                out.append(f". {mo.kind} " + " ".join(format_e(v) for v in mo.values))
            if o.slave_of is not None:
                out.append(f". slave {o.slave_of}")
            if o.stress_ref:
                out.append(". stress_ref")
            if o.axis_point is not None:
                out.append("C_cyl " + " ".join(format_e(v) for v in o.axis_point))
            out.append("** *****")
    if c.bonds:
        out.append(f"bonded contacts (i,j): {len(c.bonds):6d} {c.bond_type}")
        out += [f"{i:6d} {j:6d}" for i, j in c.bonds]
    return "\n".join(out) + "\n"


def write_coord(c: CoordFile, path: str | Path, overwrite: bool = False) -> None:
    p = Path(path)
    if p.exists() and not overwrite:
        raise FileExistsError(f"{p} exists; refusing to overwrite it")
    p.write_text(format_coord(c))
