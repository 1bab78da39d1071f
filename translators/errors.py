"""Errors raised for a user's input: they name the file, the line and the token."""

from __future__ import annotations

import difflib
import re
import unicodedata
from collections.abc import Iterable

# a token of an error message longer than this is cut (a 200 kB line is not echoed whole)
LONGEST_TOKEN = 80


def visible(text: str) -> str:
    """text as an error message shows it: characters that print as nothing or move the
    cursor (a byte-order mark, NUL, zero-width spaces, controls) as escapes such as \\ufeff
    and \\x00, and every token longer than LONGEST_TOKEN cut, with its length said."""
    out = []
    for ch in text:
        if ch in " \n" or (ch.isprintable() and unicodedata.category(ch) not in ("Cf", "Zs")):
            out.append(ch)
        else:
            code = ord(ch)
            out.append(f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}")
    shown = "".join(out)

    def cut(m: re.Match) -> str:
        token = m.group(0)
        return f"{token[:40]}...[{len(token)} characters]...{token[-20:]}"

    return re.sub(rf"\S{{{LONGEST_TOKEN + 1},}}", cut, shown)


class Dp3dInputError(Exception):
    """A mistake in a user's dp3D file. The CLI prints it without a traceback."""

    def __init__(self, message: str, path: str | None = None, line: int | None = None):
        self.path = path
        self.line = line
        message = visible(message)
        self.bare_message = message
        where = ""
        if path is not None:
            where = f"{path}:{line}: " if line is not None else f"{path}: "
        super().__init__(where + message)


class NotSupportedYet(Dp3dInputError):
    """A valid dp3D keyword that this version cannot translate yet."""


def nearest(token: str, choices: Iterable[str]) -> str | None:
    """The valid choice closest to a misspelt token, if any is close."""
    choices = list(choices)
    low = {c.lower(): c for c in choices}
    if token.lower() in low:
        return low[token.lower()]
    hits = difflib.get_close_matches(token.lower(), list(low), n=1, cutoff=0.5)
    return low[hits[0]] if hits else None


def did_you_mean(token: str, choices: Iterable[str]) -> str:
    best = nearest(token, choices)
    return f"; did you mean '{best}'?" if best else ""
