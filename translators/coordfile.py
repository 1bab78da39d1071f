"""dp3D coordinate files (guide section 4, Fig. 29): reader and writer.

Layout (dp3D 3.6 writes 'bonded_contacts:', 'mean_radius:', the column header line naming
each column with its unit, indented option lines without the '.', a temperature after each
object's parameters; the guide's Fig. 29 shows the older layout, which is read too)::

    particles: N objects: M bonded contacts: B mean radius: R
    [mat type  xcenter_mm ycenter_mm zcenter_mm radius_mm Temp_degC ux_mmps ...]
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

import dataclasses
import math
import re
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path

from .errors import Dp3dInputError
from .fortran import format_e, format_e_column, parse_int, parse_real, read_dp3d_text

PARTICLE_LABELS = (
    "ac", "al", "ag", "am", "ar", "at", "au", "ba", "be", "bi", "bk", "br", "cd", "cu", "fe",
    "fr", "ge", "in", "li", "mg", "ni", "nb", "os", "pd", "po", "pt", "pu", "ra", "sn", "ti",
    "tm", "xi", "zn", "zr",
)


class ObjectKind(StrEnum):
    """The one vocabulary of object kinds in dp3d-lmp (guide 4.3); only the coordinate file
    spells them its own way (FILE_WORDS)."""

    PLANE = "plane"
    CYLINDER = "cylinder"
    SPHERE = "sphere"


OBJECT_KINDS = tuple(ObjectKind)
# the words of the coordinate file, as dp3D writes them
FILE_WORDS = {ObjectKind.PLANE: "plane", ObjectKind.CYLINDER: "cylin",
              ObjectKind.SPHERE: "spher"}
# the spellings read, those of the guide for the same objects
_OBJECT_ALIASES = {"plane": ObjectKind.PLANE, "cylin": ObjectKind.CYLINDER,
                   "cyl": ObjectKind.CYLINDER, "spher": ObjectKind.SPHERE,
                   "sphere": ObjectKind.SPHERE}
MOTION_KEYS = ("srate", "irate", "irota")
BOND_TYPES = ("Coble", "geom")   # the guide's; dp3D 3.6 files also say i_range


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
    flags_as_written: str = field(default="", compare=False)

    @property
    def flags(self) -> str:
        made = ("+" if self.marked else "") + ("^" if self.spied else "") + (
            "*" if self.tagged else "")
        return self.flags_as_written if sorted(self.flags_as_written) == sorted(made) else made


@dataclass(frozen=True)
class Motion:
    kind: str                          # srate, irate or irota
    values: tuple[float, float, float, float]


@dataclass(frozen=True)
class CoordObject:
    material: int
    kind: ObjectKind
    params: tuple[float, float, float, float]
    axis_point: tuple[float, float, float] | None = None   # C_cyl of a cylinder
    motions: tuple[Motion, ...] = ()
    slave_of: int | None = None        # number of the master object
    stress_ref: bool = False
    extra: tuple[str, ...] = ()        # dp3D 3.6: the object's temperature, kept as written
    line: int = field(default=0, compare=False)   # its first line in the coordinate file

    def __post_init__(self) -> None:
        # a kind given in the file's words (CoordObject(0, "cylin", ...)) is one of ours
        kind = _OBJECT_ALIASES.get(self.kind, self.kind)
        if kind not in OBJECT_KINDS:
            raise ValueError(f"object kind {self.kind!r}: expected plane, cylinder or sphere "
                             "(or the coordinate file's cylin, spher)")
        object.__setattr__(self, "kind", ObjectKind(kind))


@dataclass(frozen=True)
class CoordFile:
    box: tuple[float, float, float, float, float, float]
    particles: tuple[Particle, ...]
    objects: tuple[CoordObject, ...] = ()
    bonds: tuple[tuple[int, int], ...] = ()
    bond_type: str = "Coble"
    mean_radius: float | None = None   # as written in the header (information only)
    path: str | None = field(default=None, compare=False)
    # dp3D 3.6's column header line (None in the older layout) and its column names
    column_header: str | None = None
    bond_rule_as_written: str | None = field(default=None, compare=False)  # ' geom', '  geom'
    # lines after the announced bond pairs, which dp3D 3.6 ignores (the release's toughness)
    ignored_bond_lines: int = field(default=0, compare=False)

    @property
    def columns(self) -> tuple[str, ...]:
        return tuple(self.column_header.split()) if self.column_header else ()

    @property
    def length_unit(self) -> str | None:
        """The unit the column header names for the positions ('mm'), None without one."""
        for name in self.columns:
            if name.startswith("xcenter_"):
                return name[len("xcenter_"):]
        return None

    def column(self, name: str) -> list[float]:
        """The values of a column after the radius (e.g. 'ux_mmps'), one per particle."""
        k = self.columns.index(name) - 6
        return [parse_real(p.extra[k]) for p in self.particles]

    def particle_stresses(self) -> list[tuple[float, ...]] | None:
        """Each particle's stress (Pa, tension positive: xx yy zz xy xz yz) from the columns
        a run writes (docs/outputs.md): dp3D 3.6's sigxx_MPa ..., or the older layout's six
        columns in Pa after R; None where the file has neither."""
        if "sigxx_MPa" in self.columns:
            cols = [self.column(f"sig{c}_MPa") for c in ("xx", "yy", "zz", "xy", "xz", "yz")]
            return [tuple(v[k] * 1.0e6 for v in cols) for k in range(self.n_particles)]
        if self.column_header is None and self.particles and \
                all(len(p.extra) >= 6 for p in self.particles):
            return [tuple(parse_real(v) for v in p.extra[:6]) for p in self.particles]
        return None

    @property
    def n_particles(self) -> int:
        return len(self.particles)

    def computed_mean_radius(self) -> float:
        return sum(p.radius for p in self.particles) / max(1, len(self.particles))


_HEADER = re.compile(
    r"particles:\s*(\S+)\s+objects:\s*(\S+)\s+bonded[_\s]+contacts:\s*(\S+)\s+"
    r"mean[_\s]+radius:\s*(\S+)")
# units a column header may give the positions and radii in, and the velocities in
LENGTH_COLUMN_UNITS = ("mm",)   # dp3D reads every file in mm, whatever its header says
POSITION_COLUMNS = ("mat", "type", "xcenter", "ycenter", "zcenter", "radius")
# the column header of the _coord files dp3D 3.6 writes (its own spacing, copied from a run)
DP3D_COORD_HEADER = (
    "mat type  xcenter_mm          ycenter_mm          zcenter_mm          radius_mm           "
    "Temp_degC   ux_mmps     uy_mmps     uz_mmps     max_force_N deltats     sigxx_MPa   "
    "sigyy_MPa   sigzz_MPa   sigxy_MPa   sigxz_MPa   sigyx_MPa   sigyz_MPa   sigzx_MPa   "
    "sigzy_MPa    density     epsxx       epsyy       epszz")
# dp3D 3.6's layout: the separator between objects
OBJECT_SEPARATOR_36 = ("** *****  ******************   ******************  ******************  "
                       "*****************  **********")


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
    return parse_coord_text(read_dp3d_text(p), str(p))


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
    column_header = None
    toks = r.peek()
    if toks is not None and toks[0] == "mat":
        r.next("the column header")
        column_header = r.lines[r.i - 1].rstrip()
        _check_columns(r, toks)

    particles: list[Particle] = []
    while True:
        toks = r.peek()
        if toks is None or toks[0] == "list" or toks[0] == "bonded":
            break
        toks = r.next("a particle line")
        particles.append(_particle(r, toks, len(particles) + 1))
        if column_header is not None and len(toks) != len(column_header.split()):
            raise r.error(f"particle {len(particles)}: the column header names "
                          f"{len(column_header.split())} columns, the line has {len(toks)}")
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
    ignored = 0
    bond_type = "Coble"
    rule_text = None
    toks = r.peek()
    if toks is not None:
        toks = r.next("'bonded contacts (i,j): B Coble|geom'")
        line = " ".join(toks)
        mb = re.match(r"bonded\s+contacts\s*\(i,j\):\s*(\S+)\s*(\S*)", line)
        rule_text = re.sub(r"^\s*bonded\s+contacts\s*\(i,j\):\s*\S+", "",
                           r.lines[r.i - 1].rstrip())
        if not mb:
            raise r.error(f"expected 'bonded contacts (i,j): B Coble|geom', found '{line}'")
        declared = r.int(mb.group(1), "number of bonded contacts")
        bond_type = mb.group(2) or "Coble"
        if not re.fullmatch(r"[A-Za-z_]+", bond_type):
            raise r.error(f"bond contact type: expected a word such as {' or '.join(BOND_TYPES)}, "
                          f"found '{bond_type}'")
        total = n_part + len(objects)
        while r.peek() is not None:
            bt = r.next("a bond line 'i j'")
            if len(bonds) == declared:    # dp3D 3.6 reads as many as announced (measured)
                ignored += 1
                continue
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
                     bonds=tuple(bonds), bond_type=bond_type, mean_radius=mean_radius, path=path,
                     column_header=column_header, bond_rule_as_written=rule_text,
                     ignored_bond_lines=ignored)


def _check_columns(r: _Reader, names: list[str]) -> None:
    """dp3D 3.6's column header: mat type xcenter_U ycenter_U zcenter_U radius_U ..."""
    stems = [n.rsplit("_", 1)[0] if "_" in n else n for n in names[:6]]
    if stems != list(POSITION_COLUMNS):
        raise r.error("column header: expected 'mat type xcenter_mm ycenter_mm zcenter_mm "
                      f"radius_mm ...' (dp3D 3.6), found '{' '.join(names[:6])}'")
    units = {n.rsplit("_", 1)[1] for n in names[2:6]}
    if len(units) != 1 or not units <= set(LENGTH_COLUMN_UNITS):
        raise r.error("column header: positions and radius must share one length unit, one of "
                      f"{', '.join(LENGTH_COLUMN_UNITS)}; found '{' '.join(names[2:6])}'")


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
    # dp3D 3.6 files also number labels ('cu1', 'cu2' in the release's buckling bar)
    if label not in PARTICLE_LABELS and not (label[:2] in PARTICLE_LABELS
                                             and label[2:].isdigit()):
        raise r.error(f"particle {number}: unknown label '{raw}' (permitted: "
                      f"{' '.join(PARTICLE_LABELS)}, optionally followed by * ^ +)")
    x, y, z, rad = (r.real(t, f"particle {number} coordinates and radius") for t in toks[2:6])
    if rad <= 0.0:
        raise r.error(f"particle {number}: radius must be > 0, found {toks[5]}")
    return Particle(mat, label, x, y, z, rad, tagged="*" in flags, spied="^" in flags,
                    marked="+" in flags, extra=tuple(toks[6:]), flags_as_written=flags)


def _objects(r: _Reader, n_part: int) -> list[CoordObject]:
    objects: list[CoordObject] = []
    cur: dict | None = None

    def flush() -> None:
        nonlocal cur
        if cur is not None:
            if cur["kind"] == ObjectKind.CYLINDER and cur["axis_point"] is None:
                raise r.error(f"object {n_part + len(objects) + 1} (cylin): missing its "
                              "'C_cyl x y z' line", cur["line"])
            objects.append(CoordObject(cur["mat"], cur["kind"], cur["params"],
                                       cur["axis_point"], tuple(cur["motions"]),
                                       cur["slave_of"], cur["stress_ref"], cur["extra"],
                                       cur["line"]))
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
        if head in MOTION_KEYS or head in ("rate", "slave", "stress_ref"):
            toks = [".", *toks]              # dp3D 3.6 writes option lines without the '.'
            head = "."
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
            if cur is None or cur["kind"] != ObjectKind.CYLINDER:
                raise r.error("'C_cyl' line does not follow a cylin object")
            if len(toks) != 4:
                raise r.error("'C_cyl': expected three coordinates")
            cur["axis_point"] = tuple(r.real(t, "C_cyl") for t in toks[1:4])
            continue
        # an object line: mat kind p1 p2 p3 p4 [T] (dp3D 3.6 adds the temperature)
        if len(toks) not in (6, 7):
            raise r.error(f"object line: expected 'material kind a b c d [T]', found "
                          f"'{' '.join(toks)}'")
        flush()
        mat = r.int(toks[0], "object material index")
        if not 0 <= mat <= 9:
            raise r.error(f"object material index must be 0-9, found {mat}")
        kind = _OBJECT_ALIASES.get(toks[1])
        if kind is None:
            raise r.error(f"unknown object label '{toks[1]}' (expected plane, cylin or spher)")
        word = FILE_WORDS[kind]          # the file's word, in its messages
        params = tuple(r.real(t, f"{word} parameters") for t in toks[2:6])
        if kind == "plane":
            norm = math.sqrt(sum(v * v for v in params[:3]))
            if abs(norm - 1.0) > 1e-6:
                raise r.error(f"plane normal ({', '.join(toks[2:5])}) is not a unit vector "
                              "(guide eq. 65)")
        if kind in (ObjectKind.CYLINDER, ObjectKind.SPHERE) and params[3] <= 0.0:
            raise r.error(f"{word} radius must be > 0, found {toks[5]}")
        if len(toks) == 7:
            r.real(toks[6], f"{word} temperature")
        cur = {"mat": mat, "kind": kind, "params": params, "axis_point": None, "motions": [],
               "slave_of": None, "stress_ref": False, "line": r.i, "extra": tuple(toks[6:])}
    flush()
    total = n_part + len(objects)
    for k, o in enumerate(objects, start=n_part + 1):
        if o.slave_of is not None and not n_part < o.slave_of <= total:
            raise r.error(f"object {k} is slave of {o.slave_of}, which is not an object "
                          f"({n_part + 1}..{total})")
    return objects


def _centres_and_radii(c: CoordFile) -> list[list[str]]:
    """The particles' x, y, z and R columns, format_e right-justified in 19."""
    return [format_e_column([getattr(p, a) for p in c.particles], 12, 19)
            for a in ("x", "y", "z", "radius")]


def format_coord(c: CoordFile) -> str:
    """The coordinate file text; write(read(write(c))) gives the same bytes."""
    if c.column_header is not None:
        return _format_coord_36(c)
    mean = c.mean_radius if c.mean_radius is not None else c.computed_mean_radius()
    out = [
        f"particles: {len(c.particles):7d} objects: {len(c.objects):6d} bonded contacts: "
        f"{len(c.bonds):6d} mean radius:  {format_e(mean)}",
        " ".join(format_e(v) for v in c.box),
    ]
    for p, *place in zip(c.particles, *_centres_and_radii(c), strict=True):
        out.append(" ".join([f"{p.material}", f"{p.label + p.flags:<6s}", *place, *p.extra]))
    if c.objects:
        out.append("list of objects:")
        out.append("** *****")
        for o in c.objects:
            out.append(f"{o.material} {FILE_WORDS[o.kind]:<5s} " + " ".join(
                f"{format_e(v):>19s}" for v in (*o.params, *map(parse_real, o.extra))))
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


def column_header_36(length_unit: str = "mm", extra: tuple[str, ...] = ()) -> str:
    """dp3D 3.6's column header line for the given unit and the columns after ux uy uz."""
    v = "mmps" if length_unit == "mm" else "mps"
    names = [f"{a}_{length_unit}" for a in ("xcenter", "ycenter", "zcenter", "radius")]
    rest = ["Temp_degC", f"ux_{v}", f"uy_{v}", f"uz_{v}", *extra]
    return "mat type  " + "".join(f"{n:<20s}" for n in names) + "".join(
        f"{n:<12s}" for n in rest).rstrip()


def _format_coord_36(c: CoordFile) -> str:
    """The layout dp3D 3.6 reads and writes (widths measured on its own files)."""
    mean = c.mean_radius if c.mean_radius is not None else c.computed_mean_radius()
    out = [
        f"particles: {len(c.particles):8d} objects: {len(c.objects):8d} bonded_contacts: "
        f"{len(c.bonds):10d}  mean_radius:   {format_e(mean)}",
        "".join(f"{format_e(v):>20s}" for v in c.box),
        c.column_header,
    ]
    for p, *place in zip(c.particles, *_centres_and_radii(c), strict=True):
        out.append(f"{p.material}  {p.label + p.flags:<5s} " + " ".join(place)
                   + "".join(f"{x:>12s}" for x in p.extra))
    out.append("  list of objects:")
    for k, o in enumerate(c.objects):
        if k == 0:
            out.append(OBJECT_SEPARATOR_36)
        out.append(f"{o.material}  {FILE_WORDS[o.kind]:<5s} " + " ".join(
            f"{format_e(v):>19s}" for v in o.params)
            + "".join(f"{x:>12s}" for x in o.extra or (format_e(0.0, 4),)))   # its Temp, degC
        for mo in o.motions:
            out.append(f"   {mo.kind}  " + " ".join(f"{format_e(v):>19s}" for v in mo.values))
        if o.slave_of is not None:
            out.append(f"   slave {o.slave_of}")
        if o.stress_ref:
            out.append("   stress_ref")
        if o.axis_point is not None:
            out.append("   C_cyl " + " ".join(f"{format_e(v):>19s}" for v in o.axis_point))
        out.append(OBJECT_SEPARATOR_36)
    rule = c.bond_rule_as_written
    if rule is None or rule.split() != ([c.bond_type] if rule.split() else []):
        rule = f" {c.bond_type}"
    out.append(f"   bonded contacts (i,j): {len(c.bonds):9d}{rule}")
    out += [f"{i:8d}{j:8d}" for i, j in c.bonds]
    return "\n".join(out) + ("\n" if c.bonds else "\n\n")


def in_millimetres(c: CoordFile, unit: str) -> CoordFile:
    """The same packing in dp3D 3.6's layout and unit (mm, guide section 4), from metres or
    millimetres: lengths scaled, each particle given its temperature 0 degC and velocity 0
    unless it has those columns already, objects their temperature 0."""
    from .units import LENGTH_SCALES  # units imports this module

    k = LENGTH_SCALES[unit] / LENGTH_SCALES["mm"]
    zero = format_e(0.0, 4)

    def moved(o: CoordObject) -> CoordObject:
        if o.kind == ObjectKind.SPHERE:
            params = tuple(v * k for v in o.params)
        else:                               # a plane's or cylinder's normal stays
            params = (*o.params[:3], o.params[3] * k)
        axis = tuple(v * k for v in o.axis_point) if o.axis_point is not None else None
        return dataclasses.replace(o, params=params, axis_point=axis, extra=o.extra or (zero,))

    parts = tuple(dataclasses.replace(
        p, x=p.x * k, y=p.y * k, z=p.z * k, radius=p.radius * k,
        extra=p.extra if c.column_header is not None else (zero,) * 4) for p in c.particles)
    return dataclasses.replace(
        c, box=tuple(v * k for v in c.box), particles=parts,
        objects=tuple(moved(o) for o in c.objects),
        mean_radius=c.mean_radius * k if c.mean_radius is not None else None,
        column_header=c.column_header or column_header_36("mm"))


def write_coord(c: CoordFile, path: str | Path, overwrite: bool = False) -> None:
    p = Path(path)
    if p.exists() and not overwrite:
        raise FileExistsError(f"{p} exists; refusing to overwrite it")
    p.write_text(format_coord(c))
