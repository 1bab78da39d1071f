"""Parser of dp3D's ``input_dp3D`` file (guide section 6) into an immutable Case."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

from .errors import Dp3dInputError, did_you_mean
from .fortran import parse_count, parse_int, parse_real, read_dp3d_text
from .keywords import (
    AXES,
    AXES_TOKENS,
    CLASSES,
    CONDITION,
    FLAG,
    INT,
    MATERIAL,
    MATERIALS,
    PAIR,
    PARTICLE,
    STR,
    TEXT,
    VALUE,
    Keyword,
    KeywordClass,
    canonical_header,
    find_class,
    in_range,
    range_text,
)

_INDEXED = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\(([^)]*)\)$")
# dp3D 3.6 closes each class with a line of underscores
_SEPARATOR = re.compile(r"^_{3,}$")


@dataclass(frozen=True)
class Condition:
    name: str
    op: str          # ">=", "<=" or "=" (fracture=)
    value: float
    line: int


@dataclass(frozen=True)
class Entry:
    """One keyword as given, with where it was given."""

    keyword: str
    value: Any
    line: int


@dataclass(frozen=True)
class ClassBlock:
    """The keywords given under one ``# name:`` line."""

    key: str
    line: int
    flags: tuple[Entry, ...] = ()
    values: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))
    materials: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))
    pairs: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))
    particles: tuple[tuple[str, int, float, int], ...] = ()
    conditions: tuple[Condition, ...] = ()


@dataclass(frozen=True)
class Case:
    """A typed, immutable description of one input_dp3D file."""

    path: str
    blocks: tuple[ClassBlock, ...]
    warnings: tuple[str, ...] = ()
    classes: tuple[KeywordClass, ...] = CLASSES    # the keyword table it was read with

    # --- generic access -------------------------------------------------
    def block(self, key: str) -> ClassBlock | None:
        """The last block of a class (the guide: for one-keyword classes the last wins)."""
        found = [b for b in self.blocks if b.key == key]
        return found[-1] if found else None

    def all_blocks(self, key: str) -> tuple[ClassBlock, ...]:
        return tuple(b for b in self.blocks if b.key == key)

    def flags(self, key: str) -> tuple[str, ...]:
        return tuple(e.keyword for b in self.all_blocks(key) for e in b.flags)

    def keyword(self, key: str, name: str) -> Keyword:
        """The table's entry of keyword name in class key; a name the table does not have
        is a programming error (KeyError), not a user's."""
        for k in self.keyword_class(key).keywords:
            if k.name == name:
                return k
        raise KeyError(f"class '{key}' has no keyword '{name}' in the keyword table")

    def value(self, key: str, name: str) -> Any:
        """The value given last in class key, else the keyword table's default."""
        default = self.keyword(key, name).default
        for b in reversed(self.all_blocks(key)):
            if name in b.values:
                return b.values[name].value
        return default

    def keyword_class(self, key: str) -> KeywordClass:
        """The table's class key; a key the table does not have is a programming error."""
        for c in self.classes:
            if c.key == key:
                return c
        raise KeyError(f"no class '{key}' in the keyword table")

    def choice(self, key: str) -> str:
        """The flag given last in a one-keyword class (friction model, adhesion model, ...),
        else the table's default_flag of the class."""
        given = self.flags(key)
        if given:
            return given[-1]
        default = self.keyword_class(key).default_flag
        if not default:
            raise KeyError(f"class '{key}' has no default_flag in the keyword table")
        return default

    def block_value(self, block: ClassBlock, name: str) -> Any:
        """name as given in this block of a class with repeated blocks, else the table's
        default."""
        if name in block.values:
            return block.values[name].value
        return self.keyword(block.key, name).default

    def material_value(self, key: str, name: str, material: int) -> Any:
        """name(material) as given last in class key, else the keyword table's default."""
        return self.material_values(key, name).get(material, self.keyword(key, name).default)

    def material_values(self, key: str, name: str) -> dict[int, float]:
        """The materials for which name(i) is given, and their values (no defaults)."""
        out: dict[int, float] = {}
        for b in self.all_blocks(key):
            for i, e in b.materials.get(name, {}).items():
                out[i] = e.value
        return out

    def material_line(self, key: str, name: str, material: int) -> int | None:
        """The line that gives name(material) in class key (else that class's header line)."""
        for b in reversed(self.all_blocks(key)):
            if material in b.materials.get(name, {}):
                return b.materials[name][material].line
        blocks = self.all_blocks(key)
        return blocks[-1].line if blocks else None

    def pair_values(self, key: str, name: str) -> dict[tuple[int, int], float]:
        out: dict[tuple[int, int], float] = {}
        for b in self.all_blocks(key):
            for ij, e in b.pairs.get(name, {}).items():
                out[ij] = e.value
        return out

    # --- the dp3D vocabulary ---------------------------------------------
    @property
    def coordinate_file(self) -> str:
        return self.value("coordinate file", "file")

    @property
    def mode(self) -> str:
        (mode,) = self.flags("mode key word")[-1:]
        return "elasto_plasticity" if mode == "elasto-plasticity" else mode

    @property
    def periodic(self) -> tuple[bool, bool, bool]:
        return axes_flags(self.value("periodic conditions", "periodicity"))

    @property
    def affine(self) -> tuple[bool, bool, bool]:
        return axes_flags(self.value("affine motion conditions", "affine"))

    @property
    def strain_rates(self) -> tuple[float, float, float]:
        return tuple(  # type: ignore[return-value]
            float(self.value("loading conditions", f"eps{a}dot")) for a in "xyz"
        )

    @property
    def termination(self) -> tuple[Condition, ...]:
        return tuple(c for b in self.all_blocks("simulation termination") for c in b.conditions)

    def schedule(self, key: str) -> tuple[str, float | None]:
        """A ``writing ... files`` class as (quantity, increment), or ('none'|'end', None)."""
        b = self.block(key)
        if b is None:
            return ("none", None)
        if b.values:
            name, e = list(b.values.items())[-1]
            return (name, e.value)
        return (b.flags[-1].keyword, None)

    def stages(self) -> tuple[ClassBlock, ...]:
        return self.all_blocks("temperatures and duration for stage")


def axes_flags(token: str) -> tuple[bool, bool, bool]:
    return (token[0] == "1", token[2] == "1", token[4] == "1")


class _Builder:
    def __init__(self, path: str, cls: KeywordClass, line: int):
        self.path = path
        self.cls = cls
        self.line = line
        self.flags: list[Entry] = []
        self.values: dict[str, Entry] = {}
        self.materials: dict[str, dict[int, Entry]] = {}
        self.pairs: dict[str, dict[tuple[int, int], Entry]] = {}
        self.particles: list[tuple[str, int, float, int]] = []
        self.conditions: list[Condition] = []
        self.count = 0

    def freeze(self) -> ClassBlock:
        return ClassBlock(
            key=self.cls.key,
            line=self.line,
            flags=tuple(self.flags),
            values=MappingProxyType(dict(self.values)),
            materials=MappingProxyType({k: MappingProxyType(v) for k, v in self.materials.items()}),
            pairs=MappingProxyType({k: MappingProxyType(v) for k, v in self.pairs.items()}),
            particles=tuple(self.particles),
            conditions=tuple(self.conditions),
        )


def _tokens(line: str) -> list[str]:
    """Split a value line into keyword tokens; 'kw>= 0.3' and 'kw= 3' stay together."""
    raw = line.split()
    out: list[str] = []
    for tok in raw:
        if out and out[-1].endswith("="):
            out[-1] += tok
        else:
            out.append(tok)
    return out


def _number(kw: Keyword, text: str, path: str, line: int, token: str) -> float | int | str:
    if kw.type == STR:
        if not text:
            raise Dp3dInputError(f"keyword {token}: expected a name after '='", path, line)
        return text
    try:
        value = parse_count(text) if kw.type == INT else parse_real(text)
    except ValueError as exc:
        expected = "an integer" if kw.type == INT else "a real number (e.g. 0.1000E+12)"
        raise Dp3dInputError(
            f"keyword {token}: expected {expected}, found '{text}' ({exc})", path, line,
        ) from None
    if not in_range(kw.valid, value):
        raise Dp3dInputError(f"keyword {token}: expected a value {range_text(kw.valid)}, found "
                             f"'{text}'", path, line)
    return value


def _material_index(text: str, path: str, line: int, token: str) -> int:
    try:
        i = parse_int(text)
    except ValueError:
        i = -1
    if not 0 <= i <= 9:
        raise Dp3dInputError(
            f"'{token}': expected a material index 0-9, found '{text}'", path, line)
    return i


def parse_input_dp3d(path: str | Path) -> Case:
    """Read an input_dp3D file. Raises Dp3dInputError naming file, line and token."""
    p = Path(path)
    if not p.is_file():
        raise Dp3dInputError("input_dp3D file not found", str(p))
    return parse_input_text(read_dp3d_text(p), str(p))


def parse_input_text(text: str, path: str = "input_dp3D",
                     classes: tuple[KeywordClass, ...] = CLASSES) -> Case:
    """Parse keyword-class text (input_dp3D, or input_gas with its own table)."""
    blocks: list[ClassBlock] = []
    warnings: list[str] = []
    current: _Builder | None = None
    known_headers = [c.key for c in classes]

    def close() -> None:
        nonlocal current
        if current is not None:
            blocks.append(current.freeze())
        current = None

    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            body = line.lstrip("#").strip()
            if body.endswith(":") and body[:-1].strip():
                key = canonical_header(body)
                cls = find_class(key, classes)
                if cls is None:
                    raise Dp3dInputError(
                        f"unknown keyword class '# {body}'" + did_you_mean(key, known_headers),
                        path, lineno)
                close()
                earlier = next((b for b in blocks if b.key == cls.key), None)
                # dp3D's own files repeat only a class made of repeated blocks (one per
                # sintering stage, one per class of particles in input_gas)
                if earlier is not None and not cls.repeated_blocks:
                    raise Dp3dInputError(
                        f"class '# {cls.key}:' is given twice (lines {earlier.line} and "
                        f"{lineno}): give it once, with all its keywords", path, lineno)
                current = _Builder(path, cls, lineno)
            # other '#' lines are banners or the lists of allowed options: documentation
            continue
        if _SEPARATOR.match(line):
            close()
            continue
        line = line.split("#", 1)[0].strip()       # 'K_N(0)=902.4E+09  # wall'
        if current is None:
            after = "the separator line before it" if blocks else "the file's start"
            raise Dp3dInputError(
                f"'{line.split()[0]}' comes after {after} with no '# name:' line that says "
                "which keyword class it belongs to", path, lineno)
        for token in _tokens(line):
            _add_token(current, token, lineno, path, warnings)

    close()
    case = Case(path=path, blocks=tuple(blocks), warnings=tuple(warnings), classes=classes)
    _check_required(case, path, classes)
    return case


def _add_token(b: _Builder, token: str, lineno: int, path: str, warnings: list[str]) -> None:
    cls = b.cls
    b.count += 1
    form = cls.keywords[0].form
    if form == TEXT:
        if b.values:
            raise Dp3dInputError(
                f"'# {cls.key}:' takes one name, found a second one '{token}'", path, lineno)
        b.values["file"] = Entry("file", token, lineno)
        return
    if form == MATERIALS:
        b.values.setdefault("materials", Entry("materials", (), lineno))
        idx = _material_index(token, path, lineno, f"# {cls.key}:")
        prev = b.values["materials"]
        b.values["materials"] = Entry("materials", prev.value + (idx,), lineno)
        return
    if form == AXES and (token in AXES_TOKENS or cls.find(token) is None):
        if token not in AXES_TOKENS:
            raise Dp3dInputError(
                f"'# {cls.key}:' expects one of {' '.join(AXES_TOKENS)}, found '{token}'"
                + did_you_mean(token, AXES_TOKENS), path, lineno)
        kw = cls.keywords[0]
        if kw.name in b.values and not cls.multiple:
            warnings.append(f"{path}:{lineno}: '# {cls.key}:' takes one keyword; "
                            f"'{token}' replaces the earlier one")
        b.values[kw.name] = Entry(kw.name, token, lineno)
        return

    name, op, rhs = _split(token)
    index_text = None
    m = _INDEXED.match(name)
    if m:
        name, index_text = m.group(1), m.group(2)
    bare = token.rstrip(":")
    if op is None and not index_text:
        name = bare
    kw = cls.find(name)
    if kw is None:
        raise Dp3dInputError(
            f"unknown keyword '{token}' in class '# {cls.key}:'"
            + did_you_mean(name, cls.names()), path, lineno)
    where = f"'{kw.name}' in '# {cls.key}:'"

    if not cls.multiple and b.count > 1:
        warnings.append(f"{path}:{lineno}: '# {cls.key}:' takes one keyword; "
                        f"'{token}' replaces the earlier one (guide section 6)")
        b.flags.clear()
        b.values.clear()

    if kw.form == VALUE and op is None and index_text is None and kw.bare is not None:
        b.values[kw.name] = Entry(kw.name, kw.bare, lineno)   # bare 'large_dens'
        return
    if kw.form == FLAG:
        if op is not None or index_text is not None:
            raise Dp3dInputError(f"keyword '{kw.name}' takes no value, found '{token}'",
                                 path, lineno)
        b.flags.append(Entry(kw.name, True, lineno))
        return
    if kw.form == CONDITION:
        allowed = kw.ops
        if op not in allowed:
            forms = " or ".join(f"{kw.name}{o}value" for o in allowed)
            raise Dp3dInputError(f"'{token}': expected {forms}", path, lineno)
        val = _number(kw, rhs, path, lineno, where)
        b.conditions.append(Condition(kw.name, op, float(val), lineno))
        return
    if kw.form in (VALUE, MATERIAL, PAIR, PARTICLE) and op != "=":
        expected = {VALUE: f"{kw.name}=value", MATERIAL: f"{kw.name}(i)=value",
                    PAIR: f"{kw.name}(i,j)=value", PARTICLE: f"{kw.name}=i,value"}[kw.form]
        raise Dp3dInputError(f"'{token}': expected {expected}", path, lineno)
    if kw.form == VALUE:
        if index_text is not None:
            raise Dp3dInputError(f"'{token}': {kw.name} takes no index; expected {kw.name}=value",
                                 path, lineno)
        if cls.key == "simulation termination":  # fracture=
            b.conditions.append(Condition(kw.name, "=", float(_number(kw, rhs, path, lineno,
                                                                      where)), lineno))
            return
        _once(b.values.get(kw.name), token, cls.key, path, lineno)
        b.values[kw.name] = Entry(kw.name, _number(kw, rhs, path, lineno, where), lineno)
        return
    if kw.form == MATERIAL:
        if index_text is None:
            raise Dp3dInputError(f"'{token}': expected {kw.name}(i)=value with i in 0-9",
                                 path, lineno)
        i = _material_index(index_text, path, lineno, token)
        _once(b.materials.get(kw.name, {}).get(i), token, cls.key, path, lineno)
        b.materials.setdefault(kw.name, {})[i] = Entry(
            kw.name, _number(kw, rhs, path, lineno, where), lineno)
        return
    if kw.form == PAIR:
        parts = (index_text or "").split(",")
        if index_text is None or len(parts) != 2:
            raise Dp3dInputError(f"'{token}': expected {kw.name}(i,j)=value with i, j in 0-9",
                                 path, lineno)
        i, j = (_material_index(t, path, lineno, token) for t in parts)
        _once(b.pairs.get(kw.name, {}).get((min(i, j), max(i, j))), token, cls.key, path,
              lineno)
        b.pairs.setdefault(kw.name, {})[(min(i, j), max(i, j))] = Entry(
            kw.name, _number(kw, rhs, path, lineno, where), lineno)
        return
    if kw.form == PARTICLE:
        parts = rhs.split(",")
        if len(parts) != 2:
            raise Dp3dInputError(f"'{token}': expected {kw.name}=i,value (particle i)",
                                 path, lineno)
        try:
            pid = parse_int(parts[0])
        except ValueError:
            pid = 0
        if pid < 1:
            raise Dp3dInputError(f"'{token}': expected a particle number >= 1, found "
                                 f"'{parts[0]}'", path, lineno)
        b.particles.append((kw.name, pid, float(_number(kw, parts[1], path, lineno, where)),
                            lineno))
        return
    raise AssertionError(kw.form)


def _once(earlier: Entry | None, token: str, key: str, path: str, lineno: int) -> None:
    """A keyword (of one material, or pair) given twice: which value is meant?"""
    if earlier is not None:
        raise Dp3dInputError(f"'{token}': {earlier.keyword} is already given in '# {key}:' on "
                             f"line {earlier.line}; give it once", path, lineno)


def _split(token: str) -> tuple[str, str | None, str]:
    for op in (">=", "<="):
        if op in token:
            name, rhs = token.split(op, 1)
            return name, op, rhs
    if "=" in token:
        name, rhs = token.split("=", 1)
        return name, "=", rhs
    return token, None, ""


def _check_required(case: Case, path: str, classes: tuple[KeywordClass, ...]) -> None:
    for c in classes:
        if c.required and case.block(c.key) is None:
            raise Dp3dInputError(f"required keyword class '# {c.key}:' is missing", path)
        if c.required:
            b = case.block(c.key)
            if b is not None and not (b.flags or b.values or b.conditions):
                raise Dp3dInputError(
                    f"'# {c.key}:' is given no keyword (dp3D 3.6 stops on such a file too); "
                    "expected one of " + ", ".join(c.names()), path, b.line)
