"""The dp3D output schedules: 'write each increment of a quantity' (guide section 6)."""

from __future__ import annotations

from dataclasses import dataclass

# schedule quantity -> key of the macroscopic record
QUANTITY = {"density": "density", "epsilon": "epsmax", "pressure": "pressure", "time": "time",
            "timestep": "timestep", "sigxx": "sig_xx", "sigyy": "sig_yy", "sigzz": "sig_zz",
            "aoR": "aoR", "Temp": "temperature_c"}


@dataclass
class Schedule:
    what: str                 # a quantity, or 'none' / 'end'
    increment: float | None
    last: float | None = None

    def due(self, record: dict[str, float]) -> bool:
        """True when the quantity moved by one increment since the last write."""
        if self.what in ("none", "end") or self.increment is None:
            return False
        q = record[QUANTITY[self.what]]
        if self.last is None or abs(q - self.last) >= abs(self.increment) * (1 - 1e-9):
            self.last = q
            return True
        return False

    def first(self, record: dict[str, float]) -> None:
        if self.what not in ("none", "end"):
            self.last = record[QUANTITY[self.what]]
