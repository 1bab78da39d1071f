"""Errors raised for a user's input: they name the file, the line and the token."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class Dp3dInputError(Exception):
    """A mistake in a user's dp3D file. The CLI prints it without a traceback."""

    def __init__(self, message: str, path: str | None = None, line: int | None = None):
        self.path = path
        self.line = line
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
