"""Numbers as dp3D's Fortran writes and reads them."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from pathlib import Path

# 0.1000E+12, 1.E-07, .3, 20.5E+33, 1810.E+09, -0., 7.89D-03, 10
_REAL = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([EeDd][+-]?\d+)?$")
_INT = re.compile(r"^[+-]?\d+$")


def parse_real(text: str) -> float:
    """Parse a Fortran real. Raises ValueError on anything else, NaN and Inf included."""
    t = text.strip()
    if not _REAL.match(t):
        raise ValueError(f"'{text}' is not a number")
    value = float(t.replace("D", "E").replace("d", "e"))
    if not math.isfinite(value):
        raise ValueError(f"'{text}' is not a finite number")
    return value


def parse_int(text: str) -> int:
    t = text.strip()
    if not _INT.match(t):
        raise ValueError(f"'{text}' is not an integer")
    return int(t)


def parse_count(text: str) -> int:
    """An integer keyword value as dp3D reads it: '3', '3.' or '1.2E+05' (an integral real)."""
    if _INT.match(text.strip()):
        return int(text.strip())
    value = parse_real(text)
    if value != int(value):
        raise ValueError(f"'{text}' is not a whole number")
    return int(value)


def format_e(value: float, digits: int = 12) -> str:
    """Fortran E format with a leading '0.' mantissa, e.g. 0.209994526031E-04."""
    if value == 0.0:
        return f"0.{'0' * digits}E+00"
    mant, exp = f"{abs(value):.{digits - 1}e}".split("e")
    exp10 = int(exp) + 1
    digits_str = mant.replace(".", "")
    sign = "-" if value < 0 else ""
    return f"{sign}0.{digits_str}E{exp10:+03d}"


def format_e_column(values: Sequence[float], digits: int, width: int) -> list[str]:
    """format_e of each value, right-justified in WIDTH: the same strings, made by one
    C-level printf of the whole column and a rearrangement of its bytes (the outputs'
    columns of thousands of rows). A WIDTH with no room for a sign, values whose exponent
    needs three digits, and values that are not finite take format_e itself."""
    import numpy as np

    v = np.asarray(values, dtype=float).ravel()
    n = v.size
    cell = digits + 7                              # -0.DDDDE+XX, a space for the sign
    if n == 0:
        return []
    printed = (f"%+.{digits - 1}e" * n) % tuple(v.tolist())   # +D.DDDe+XX, correctly rounded
    if (digits < 2 or width < cell or not np.isfinite(v).all()
            or len(printed) != n * (digits + 6)):
        return [f"{format_e(x, digits):>{width}s}" for x in v.tolist()]
    b = np.frombuffer(printed.encode("ascii"), np.uint8).reshape(n, digits + 6)
    exp10 = (b[:, -2].astype(int) - 48) * 10 + (b[:, -1] - 48)
    exp10 = np.where(b[:, -3] == ord("-"), -exp10, exp10) + 1
    exp10[v == 0.0] = 0                            # 0.000E+00, either sign
    out = np.full((n, width), ord(" "), np.uint8)
    c = width - cell                               # where the sign goes
    out[:, c] = np.where((b[:, 0] == ord("-")) & (v != 0.0), ord("-"), ord(" "))
    out[:, c + 1] = ord("0")
    out[:, c + 2] = ord(".")
    out[:, c + 3] = b[:, 1]                        # the first digit, then the others
    out[:, c + 4:c + 3 + digits] = b[:, 3:2 + digits]
    out[:, c + 3 + digits] = ord("E")
    out[:, c + 4 + digits] = np.where(exp10 < 0, ord("-"), ord("+"))
    out[:, c + 5 + digits] = 48 + np.abs(exp10) // 10
    out[:, c + 6 + digits] = 48 + np.abs(exp10) % 10
    text = out.tobytes().decode("ascii")
    cells = [text[k:k + width] for k in range(0, n * width, width)]
    for k in np.flatnonzero(np.abs(exp10) > 99).tolist():    # E+100: three digits
        cells[k] = f"{format_e(v[k], digits):>{width}s}"
    return cells


def read_dp3d_text(path: str | Path) -> str:
    """A dp3D text file: ASCII, but comments of real files hold Latin-1 bytes (a 'µ'). A
    file with NUL bytes is binary data, not a dp3D file: refused with where the first is."""
    from .errors import Dp3dInputError

    data = Path(path).read_bytes()
    nul = data.find(b"\x00")
    if nul >= 0:
        line = data.count(b"\n", 0, nul) + 1
        raise Dp3dInputError(f"not a text file: it holds binary data (a NUL byte at byte "
                             f"{nul}, line {line})", str(path), line)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")
