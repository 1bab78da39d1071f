"""What this version translates, keyword by keyword, and the errors for the rest.

The keyword table (translators/keywords.py) says it: each keyword's `support` (what
dp3d-lmp does with it; empty: not supported yet) and `not_yet` (why, when there is more to
say than "later"), each class's `later` (the guide sections the error cites).
A keyword given with its default value asks for nothing and is accepted.
Any other keyword that no translation implements yet raises NotSupportedYet:
never silence.
"""

from __future__ import annotations

import re

from .errors import NotSupportedYet
from .input_dp3d import Case
from .keywords import BY_KEY, Keyword, KeywordClass


def supported(cls_key: str, name: str) -> bool:
    """Whether this version translates keyword name of class cls_key."""
    kw = BY_KEY[cls_key].find(name)
    return kw is not None and bool(kw.support)


def _later(cls: KeywordClass) -> str:
    return cls.later or "guide " + cls.section


def support_note(cls: KeywordClass, kw: Keyword) -> str:
    if kw.support:
        return kw.support
    return f"not supported yet ({_later(cls)})" + (f": {kw.not_yet}" if kw.not_yet else "")


def _unsupported(case: Case, cls_key: str, token: str, line: int, why: str = "") -> None:
    cls = BY_KEY[cls_key]
    sec = _later(cls)
    if not why:
        kw = cls.find(re.split(r"[<>=(]", token)[0])
        why = kw.not_yet if kw is not None else ""
    extra = f": {why}" if why else ""
    raise NotSupportedYet(f"not supported yet: {token} in '# {cls_key}:' ({sec}){extra}",
                          case.path, line)


def check_supported(case: Case) -> None:
    """Raise NotSupportedYet for the first keyword this version cannot translate."""
    for b in case.blocks:
        cls = BY_KEY[b.key]
        for e in b.flags:
            if not supported(b.key, e.keyword):
                _unsupported(case, b.key, e.keyword, e.line)
        for name, e in b.values.items():
            kw = cls.find(name)
            if supported(b.key, name) or (kw is not None and kw.default == e.value):
                continue
            _unsupported(case, b.key, f"{name}={e.value}", e.line)
        for c in b.conditions:
            if not supported(b.key, c.name):
                _unsupported(case, b.key, f"{c.name}{c.op}{c.value}", c.line)
        for name, per in b.materials.items():
            kw = cls.find(name)
            for i, e in per.items():
                if supported(b.key, name) or (kw is not None and kw.default == e.value):
                    continue
                _unsupported(case, b.key, f"{name}({i})={e.value}", e.line)
        for name, per in b.pairs.items():
            kw = cls.find(name)
            for (i, j), e in per.items():
                if supported(b.key, name) or (kw is not None and kw.default == e.value):
                    continue
                _unsupported(case, b.key, f"{name}({i},{j})={e.value}", e.line)
        for name, pid, val, line in b.particles:
            if not supported(b.key, name):
                _unsupported(case, b.key, f"{name}={pid},{val}", line)
    ups = case.material_values("numerical parameters", "upscale")
    for i, v in ups.items():
        if i != 1 and v != 1.0:
            b = case.block("numerical parameters")
            _unsupported(case, "numerical parameters", f"upscale({i})={v}", b.line if b else 0,
                         "the guide defines upscale(1) only")
