"""_histc contact-history files (guide 5.10): the format dp3d-lmp writes (docs/outputs.md)
and reads back to restart a case with its contact history (guide 2.5)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from .errors import Dp3dInputError
from .fortran import format_e_column, parse_int, parse_real, read_dp3d_text
from .scene import Material

COLUMNS = ("i", "j", "delta", "a", "N", "h_x", "h_y", "h_z", "delta_max", "plastic")
# the stiffness bonds' columns after those (docs/outputs.md)
BOND_COLUMNS = ("delta_0", "theta_N", "theta_Tx", "theta_Ty", "theta_Tz")
# the friction models whose history h is the accumulated tangential displacement (eq. 4)
DISPLACEMENT_HISTORY = ("Hertz_Mindlin", "shear", "Coulomb")


@dataclass(frozen=True)
class ContactHistory:
    i: int
    j: int
    h: tuple[float, float, float]     # tangential history on particle i
    delta_max: float
    plastic: int      # 0 elastic, 1 plastic, 2 adhesive plastic contact that snapped off
    delta: float = 0.0    # the overlap when it was written (the file's length unit)
    a: float = 0.0        # the contact radius when it was written (the same unit)
    n1: float | None = None   # large_dens: N_1 of eqs. (14)-(19) (N); None if not written
    # stiffness bonds: delta_0 of eq. (35) (the file's length unit), and theta_N, theta_T
    # (3) of eqs. (36)-(37), of i relative to j (rad); None without bonds
    delta0: float | None = None
    theta: tuple[float, float, float, float] | None = None


def header(length_unit: str, tangential_unit: str = "", large_dens: bool = False,
           bonds: bool = False) -> str:
    """The first line; tangential_unit: that of h (the length unit for Hertz_Mindlin, shear
    and Coulomb, whose history is the accumulated tangential displacement; '' without one).
    large_dens adds the N1(N) column (its delta_max is delta_1 and its flag the bond's);
    bonds (the stiffness model, whose flag is 1 bonded, 2 broken) delta_0 and the relative
    rotations theta_N theta_Tx theta_Ty theta_Tz (rad)."""
    u, t = length_unit, f"({tangential_unit})" if tangential_unit else ""
    names = ("i", "j", f"delta({u})", f"a({u})", "N(N)", f"h_x{t}", f"h_y{t}", f"h_z{t}",
             f"delta_max({u})", "plastic") + (("N1(N)",) if large_dens else ()) + (
        (f"delta_0({u})", "theta_N", "theta_Tx", "theta_Ty", "theta_Tz") if bonds else ())
    return " ".join(f"{n:>8s}" if k < 2 else f"{n:>20s}" for k, n in enumerate(names))


def tangential_unit(path: str | Path) -> str:
    """The unit the header gives h ('mm'); '' in files written before 2026-12-15, whose h
    was the Mindlin force (N) for Hertz_Mindlin and the displacement for Coulomb; 'dp3D'
    for dp3D 3.6's own layout (a displacement)."""
    head = read_dp3d_text(path).splitlines()[:2]
    if len(head) > 1 and head[1].split()[:1] == ["C1_idpt"]:
        return "dp3D"         # dp3D 3.6's deltax: the displacement, in the file's unit
    words = head[0].split() if head else []
    return words[5].partition("(")[2].rstrip(")") if len(words) > 5 else ""


def read_histc(path: str | Path, n_particles: int, n_objects: int = 0,
               length_unit: str | None = None) -> list[ContactHistory]:
    """The contacts of a _histc file; j > n_particles is a contact with object j.
    length_unit: the coordinate file's, which the header's 'delta(UNIT)' must name."""
    p = Path(path)
    lines = read_dp3d_text(p).splitlines()
    if len(lines) > 1 and lines[1].split()[:1] == ["C1_idpt"]:
        return read_dp3d_histc(p, lines, n_particles, n_objects, length_unit)
    names = [w.split("(")[0] for w in lines[0].split()] if lines else []
    if names not in (list(COLUMNS), [*COLUMNS, "N1"]):
        raise Dp3dInputError("expected the _histc header line '" + " ".join(COLUMNS)
                             + " [N1]' (docs/outputs.md)", str(p), 1)
    ncols = len(names)
    written = lines[0].split()[2].partition("(")[2].rstrip(")")
    if length_unit is not None and written != length_unit:
        raise Dp3dInputError(f"its lengths are in {written}, its coordinate file's in "
                             f"{length_unit}: they must be the same", str(p), 1)
    out = []
    for k, line in enumerate(lines[1:], start=2):
        w = line.split()
        if not w:
            continue
        if len(w) != ncols:
            raise Dp3dInputError(f"expected {ncols} columns, found {len(w)}", str(p), k)
        try:
            i, j = parse_int(w[0]), parse_int(w[1])
            v = [parse_real(x) for x in w[2:]]
        except ValueError as exc:
            raise Dp3dInputError(f"not a number: {exc}", str(p), k) from None
        _check_pair(i, j, n_particles, n_objects, p, k)
        out.append(_our_row(i, j, v, p, k))
    return out


def _si_rows(rows: list[ContactHistory], length_scale: float, tangential_is_length: bool,
             with_j: bool) -> list[str]:
    hs = length_scale if tangential_is_length else 1.0
    bonds = any(r.delta0 is not None for r in rows)

    def bond_values(r: ContactHistory) -> str:     # delta_0 and the rotations (stiffness)
        theta = r.theta or (0.0, 0.0, 0.0, 0.0)
        return (f" {(r.delta0 or 0.0) * length_scale:.16e} "
                + " ".join(f"{t:.16e}" for t in theta))

    return [f"{r.i}" + (f" {r.j}" if with_j else "")
            + f" {r.h[0] * hs:.16e} {r.h[1] * hs:.16e} {r.h[2] * hs:.16e} "
              f"{r.delta_max * length_scale:.16e} {r.plastic} {r.n1 or 0.0:.16e}"
            + (bond_values(r) if bonds else "") for r in rows]


def si_object_history_text(rows: list[ContactHistory], length_scale: float,
                           tangential_is_length: bool) -> str:
    """The file fix dp3d/object reads: tag h_x h_y h_z delta_max plastic, in SI."""
    out = ["# tag h_x h_y h_z delta_max plastic N1 (SI; contacts with this object, from "
           "_histc)"]
    return "\n".join(out + _si_rows(rows, length_scale, tangential_is_length, False)) + "\n"


def si_history_text(rows: list[ContactHistory], length_scale: float,
                    tangential_is_length: bool) -> str:
    """The file pair dp3d reads: tag_i tag_j h_x h_y h_z delta_max plastic, in SI."""
    out = ["# tag_i tag_j h_x h_y h_z delta_max plastic N1 (SI; from a _histc file)"]
    return "\n".join(out + _si_rows(rows, length_scale, tangential_is_length, True)) + "\n"


def mindlin_displacements(rows: list[ContactHistory], friction: str, h_unit: str,
                          coord, mats: dict[int, Material],
                          scale: float) -> list[ContactHistory]:
    """Rows whose h is the accumulated tangential displacement. A _histc written before
    2026-12-15 (no unit on h) with Hertz_Mindlin holds the tangential force T (N): eq. (4),
    T = -8 G* a delta_t, gives delta_t = T / (8 G* a) with the row's own a (its file unit)."""
    from dataclasses import replace

    from .numerics import effective_shear_modulus

    if friction != "Hertz_Mindlin" or h_unit:
        return rows
    n = coord.n_particles
    out = []
    for r in rows:
        mi = coord.particles[r.i - 1].material
        mj = coord.particles[r.j - 1].material if r.j <= n else coord.objects[r.j - n - 1].material
        gs = effective_shear_modulus(mats[mi].young, mats[mi].poisson, mats[mj].young,
                                     mats[mj].poisson)
        k = 8.0 * gs * r.a * scale * scale      # N per file length unit of delta_t
        out.append(replace(r, h=tuple(v / k if k > 0.0 else 0.0 for v in r.h)))
    return out


# dp3D's own _histc (docs/outputs.md, measured 2026-12-15 with dp3D_seq): a first line
# 'N 0 0 version', then named columns C1_idpt C2_jdpt C3_snap C4_indent C5_h1 ... whose
# numbers vary with the version (3.2: 41 columns; the release's unl_rel example has a 1.22
# file of 31); lengths in the coordinate file's unit, forces in uN with compression
# negative. The names without their 'Cnn_' prefix are what is read.


def _dp3d_name(column: str) -> str:
    return re.sub(r"^C\d+_?", "", column)


def _our_columns(header: list[str]) -> list[str] | None:
    """Our named columns after dp3D's C41cstatus (COLUMNS without i j, [N1]), without their
    units; None where the file has only dp3D's."""
    names = [w.split("(")[0] for w in header]
    if "C41cstatus" not in names:
        return None
    ours = names[names.index("C41cstatus") + 1:]
    if ours in (list(COLUMNS[2:]), [*COLUMNS[2:], "N1"], [*COLUMNS[2:], *BOND_COLUMNS]):
        return ours
    return None if not ours else []


def read_dp3d_histc(p: Path, lines: list[str], n_particles: int, n_objects: int,
                    length_unit: str | None = None) -> list[ContactHistory]:
    """The touching contacts of a dp3D _histc (C4_indent > 0): delta_t from C7-C9_deltax
    (eq. 4), delta_max from C5_h1 (the largest indentation; delta_1 under large_dens), the
    flag from C5_h1 > 0 (1: yielded, as dp3D reads it) and C3_snap (2: snapped, a broken
    large_dens bond), N1 from C31_N1 (uN, compression negative). A
    _histc dp3d-lmp wrote in that layout is read from its own columns after C41cstatus."""
    ours = _our_columns(lines[1].split())
    if ours == []:
        raise Dp3dInputError("unknown columns after C41cstatus (expected none, or dp3d-lmp's "
                             + " ".join(COLUMNS[2:]) + " [N1], docs/outputs.md)", str(p), 2)
    names = [_dp3d_name(c) for c in lines[1].split()]
    if ours:
        names = names[:len(names) - len(ours)] + ours
        written = lines[1].split()[len(names) - len(ours)].partition("(")[2].rstrip(")")
        if length_unit is not None and written != length_unit:
            raise Dp3dInputError(f"its lengths are in {written}, its coordinate file's in "
                                 f"{length_unit}: they must be the same", str(p), 2)
    need = ("idpt", "jdpt", "snap", "indent", "h1", "deltax_x", "deltax_y", "deltax_z",
            "cstatus")
    missing = [n for n in need if n not in names]
    if missing:
        raise Dp3dInputError("a dp3D 3.6 _histc without the column(s) " + ", ".join(missing)
                             + " (expected C1_idpt C2_jdpt C3_snap C4_indent C5_h1 "
                             "C7_deltax_x ... cstatus)", str(p), 2)
    col = {n: k for k, n in enumerate(names)}
    out = []
    for k, line in enumerate(lines[2:], start=3):
        w = line.split()
        if not w:
            continue
        if len(w) != len(names):
            raise Dp3dInputError(f"expected {len(names)} columns, found {len(w)}", str(p), k)
        try:
            i, j = parse_int(w[col["idpt"]]), parse_int(w[col["jdpt"]])
            if ours:                    # dp3d-lmp's own: its columns, at full precision
                _check_pair(i, j, n_particles, n_objects, p, k)
                out.append(_our_row(i, j, [parse_real(w[col[n]]) for n in ours], p, k))
                continue
            indent = parse_real(w[col["indent"]])
            status = w[col["cstatus"]]
            hinit = parse_real(w[col["hinit"]]) if "hinit" in col else 0.0
            if status in DP3D_BOND_WORDS or (status == "unknown" and hinit > 0.0):
                # a stiffness bond (dp3D 3.6: its indent is u_n = delta - hinit), held or
                # broken; a broken one dp3D no longer sees ('unknown') pushes again from hinit
                out.append(_dp3d_bond_row(i, j, w, col, indent, hinit, status, p, k,
                                          n_particles, n_objects))
                continue
            if indent <= 0.0:           # a neighbour that does not touch now
                continue
            h = tuple(parse_real(w[col[f"deltax_{c}"]]) for c in "xyz")
            h1, snap = parse_real(w[col["h1"]]), parse_int(w[col["snap"]])
            n1 = -parse_real(w[col["N1"]]) * 1e-6 if "N1" in col else None
        except ValueError as exc:
            raise Dp3dInputError(f"not a number: {exc}", str(p), k) from None
        _check_pair(i, j, n_particles, n_objects, p, k)
        # yielded: dp3D reads C5_h1 (0 on a contact that never yielded), not the status
        # word, which its older files (version 1.22) write as 'unknown' throughout
        flag = 2 if snap == 2 else 1 if h1 > 0.0 else 0
        out.append(ContactHistory(i, j, h, h1, flag, indent, 0.0, n1))
    return out


# dp3D 3.6's status words of the stiffness bonds (its _histc of a chain of four spheres)
DP3D_BOND_WORDS = ("bonded", "broken_bond")


def _dp3d_bond_row(i: int, j: int, w: list[str], col: dict[str, int], indent: float,
                   hinit: float, status: str, p: Path, line: int, n_particles: int,
                   n_objects: int) -> ContactHistory:
    """A stiffness bond of dp3D's _histc: flag 1 held (bonded), 2 broken; delta_0 = hinit
    (C19), delta = indent + hinit, delta_t from C7-C9, theta_N and theta_T from C20 and
    C25-C27 (dp3D's signs taken as its deltax's: on i; not measured, the chains do not turn)."""
    _check_pair(i, j, n_particles, n_objects, p, line)
    h = tuple(parse_real(w[col[f"deltax_{c}"]]) for c in "xyz")
    names = ("deltathetaN", "deltathetaT_x", "deltathetaT_y", "deltathetaT_z")
    theta = tuple(parse_real(w[col[n]]) if n in col else 0.0 for n in names)
    flag = 1 if status == "bonded" else 2
    return ContactHistory(i, j, h, 0.0, flag, indent + hinit, 0.0, None, hinit, theta)


def _our_row(i: int, j: int, v: list[float], p: Path, line: int) -> ContactHistory:
    """A row from our columns delta a N h_x h_y h_z delta_max plastic [N1] (those of the
    older layout after i j, and those after dp3D's C41cstatus)."""
    if v[7] not in (0.0, 1.0, 2.0):
        raise Dp3dInputError(f"contact {i}-{j}: expected the plastic flag 0, 1 or 2 "
                             f"(2: snapped off), found {v[7]:g}", str(p), line)
    if len(v) == 8 + len(BOND_COLUMNS):      # the stiffness bonds' delta_0 and rotations
        return ContactHistory(i, j, (v[3], v[4], v[5]), v[6], int(v[7]), v[0], v[1], None,
                              v[8], (v[9], v[10], v[11], v[12]))
    return ContactHistory(i, j, (v[3], v[4], v[5]), v[6], int(v[7]), v[0], v[1],
                          v[8] if len(v) > 8 else None)


def _check_pair(i: int, j: int, n_particles: int, n_objects: int, p: Path,
                line: int) -> None:
    if not (1 <= i <= n_particles and i < j <= n_particles + n_objects):
        raise Dp3dInputError(f"contact {i}-{j}: expected 1 <= i < j <= "
                             f"{n_particles + n_objects} and i <= {n_particles} (particles "
                             "first, then objects)", str(p), line)


# dp3D 3.6's 41 columns of its own _histc files, each a Fortran field of the width
# measured on them (dp3D_seq's files of 2026-12-15; dp3D reads them back with a fixed
# format: a row with other widths stops it with 'input conversion error'). Kinds: I
# integer, E number (dp3D writes 4 digits; 7 here, which dp3D reads: it uses C5_h1,
# C7-C9_deltax and C31_N1), G number with 12 digits, L logical, A the status word.
DP3D_HISTC_FIELDS: tuple[tuple[str, str, int], ...] = (
    ("C1_idpt", "I", 8), ("C2_jdpt", "I", 8), ("C3_snap", "I", 8),
    *((name, "E", 15) for name in (
        "C4_indent", "C5_h1", "C6_hsnap", "C7_deltax_x", "C8_deltax_y", "C9_deltax_z",
        "C10_cxold_x", "C11_cxold_y", "C12_cxold_z", "C13_Surf", "C14_Migr")),
    ("C15_s_eat_l", "L", 10), ("C16_clust", "I", 15), ("C17_f", "I", 6), ("C18_f", "I", 6),
    ("C19_hinit", "G", 20),
    *((name, "E", 15) for name in (
        "C20_deltathetaN", "C21_Ncon", "C22_Tconx", "C23_Tcony", "C24_Tconz",
        "C25_deltathetaT_x", "C26_deltathetaT_y", "C27_deltathetaT_z")),
    ("C28_transmitf", "L", 10), ("C29_sigrbond(1)", "E", 24), ("C30_sigrbond(2)", "E", 15),
    ("C31_N1", "E", 15), ("C32mati", "I", 5), ("C33matj", "I", 9), ("C34x0i", "G", 27),
    *((name, "G", 20) for name in ("C35x0i", "C36x0i", "C37x0j", "C38x0j", "C39x0j",
                                   "C40rpeq")),
    ("C41cstatus", "A", 19))
# what dp3D writes in the columns of bonds, sintering and clusters we do not have
DP3D_HISTC_UNUSED = {"C15_s_eat_l": "F", "C28_transmitf": "T",
                     **{f"C{k}x0{c}": 1.0e33 for k, c in zip(range(34, 40), "iiijjj", strict=True)}}


@dataclass(frozen=True)
class WrittenContact:
    """A contact as a _histc row holds it: its history, and what dp3D's columns add."""
    history: ContactHistory
    normal_force: float                          # N (N), repulsive > 0
    tangential_force: tuple[float, float, float]  # T on particle i (N)
    normal: tuple[float, float, float]           # unit vector from i to j (or the object)
    materials: tuple[int, int]
    rstar: float                                 # R* (the file's length unit)
    status: str                                  # dp3D's word: hertzian, plastic, ...
    strengths: tuple[float, float] = (0.0, 0.0)  # a bond's sig_N, sig_T (Pa)
    cluster: int = 0                             # a bond's cluster (0: not bonded)


# the stiffness bond model's status words, by the contact's flag (dp3D 3.6's _histc: a chain
# of four spheres, bonded, broken and never bonded)
BOND_STATUSES = ("hertzian", "bonded", "broken_bond")


def _dp3d_column(kind: str, width: int, values: list[float | int | str]) -> list[str]:
    """The cells of one of dp3D's fields, for every row (numbers: a column at a time)."""
    if kind == "I":
        return [f"{int(v):{width}d}" for v in values]
    if kind == "L":
        return [f"{v:>{width}s}" for v in values]
    if kind == "A":
        return [f"{'':7s}{v:<12s}" for v in values]
    return format_e_column([float(v) for v in values], 12 if kind == "G" else 7, width)


def dp3d_histc_text(rows: list[WrittenContact], length_unit: str, large_dens: bool) -> str:
    """A _histc in dp3D 3.6's layout (so that dp3D restarts from it: guide 2.5), then our
    columns at full precision, which dp3d-lmp reads back (docs/outputs.md). dp3D's
    lengths are in the coordinate file's unit, its forces in uN with compression negative;
    h1 is 0 on a contact that never yielded, as in dp3D's files."""
    bonds = any(c.history.delta0 is not None for c in rows)
    ours = header(length_unit, length_unit, large_dens, bonds).split()[2:]
    head = "".join(f"{n:>{w}s}" if len(n) < w else f" {n}" for n, _, w in DP3D_HISTC_FIELDS)
    out = [f"{len(rows):12d}{0:12d}{0:12d} 3.2 ", head + "".join(f" {n:>20s}" for n in ours)]
    hist = [c.history for c in rows]
    # each of dp3D's columns over the rows (forces: tangential T = -8G*a deltax, eq. 4)
    columns: dict[str, list[float | int | str]] = {
        "C1_idpt": [r.i for r in hist], "C2_jdpt": [r.j for r in hist],
        "C3_snap": [2 if r.plastic == 2 and not bonds else 0 for r in hist],
        # a bond's indent is u_n = delta - delta_0 of eq. (35), as dp3D 3.6 writes it
        "C4_indent": [r.delta - (r.delta0 if bonds and r.plastic else 0.0) for r in hist],
        "C5_h1": [r.delta_max if r.plastic > 0 or large_dens else 0.0 for r in hist],
        **{f"C{7 + k}_deltax_{x}": [r.h[k] for r in hist] for k, x in enumerate("xyz")},
        **{f"C{10 + k}_cxold_{x}": [c.normal[k] for c in rows] for k, x in enumerate("xyz")},
        "C21_Ncon": [-1e6 * c.normal_force for c in rows],
        **{f"C{22 + k}_Tcon{x}": [1e6 * c.tangential_force[k] for c in rows]
           for k, x in enumerate("xyz")},
        "C31_N1": [-1e6 * (r.n1 or 0.0) for r in hist],
        "C32mati": [c.materials[0] for c in rows], "C33matj": [c.materials[1] for c in rows],
        "C40rpeq": [c.rstar for c in rows], "C41cstatus": [c.status for c in rows]}
    if bonds:    # the stiffness bonds' columns, as dp3D 3.6 fills them
        theta = [r.theta or (0.0, 0.0, 0.0, 0.0) for r in hist]
        columns.update({
            "C5_h1": [0.0] * len(rows),
            "C16_clust": [c.cluster for c in rows],
            "C19_hinit": [r.delta0 if r.plastic else 0.0 for r in hist],
            "C20_deltathetaN": [t[0] for t in theta],
            **{f"C{25 + k}_deltathetaT_{x}": [t[1 + k] for t in theta]
               for k, x in enumerate("xyz")},
            "C29_sigrbond(1)": [c.strengths[0] for c in rows],
            "C30_sigrbond(2)": [c.strengths[1] for c in rows]})
    # a column of one value (unused by us, or 0) is formatted once
    cells = [_dp3d_column(k, w, columns[n]) if n in columns
             else _dp3d_column(k, w, [DP3D_HISTC_UNUSED.get(n, 0)]) * len(rows)
             for n, k, w in DP3D_HISTC_FIELDS]
    ours_text = ["".join(f" {x:20.12e}" if not isinstance(x, int) else f" {x:20d}"
                         for x in [r.delta, r.a, c.normal_force, *r.h, r.delta_max, r.plastic]
                         + ([r.n1 or 0.0] if large_dens else [])
                         + ([r.delta0 or 0.0, *(r.theta or (0.0,) * 4)] if bonds else []))
                 for c, r in zip(rows, hist, strict=True)]
    out += ["".join(row) + tail for *row, tail in zip(*cells, ours_text, strict=True)]
    return "\n".join(out) + "\n"
