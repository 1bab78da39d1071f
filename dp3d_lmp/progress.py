"""A terminal line that says what a run approaches and how far along it is."""

from __future__ import annotations

from dp3d_lmp.translators.input_dp3d import Condition

# termination quantity -> key of the macroscopic record
RECORD_KEY = {"density": "density", "epsilon": "epsmax", "pressure": "pressure",
              "time": "time", "timestep": "timestep", "sigxx": "sig_xx", "sigyy": "sig_yy",
              "sigzz": "sig_zz", "epsvdot": "epsvdot", "aoR": "aoR"}


class Progress:
    def __init__(self, conditions: tuple[Condition, ...], start: dict[str, float]):
        self.conditions = [c for c in conditions if c.name in RECORD_KEY]
        self.start = {c.name: self._value(c, start) for c in self.conditions}

    @staticmethod
    def _value(c: Condition, rec: dict[str, float]) -> float:
        v = rec[RECORD_KEY[c.name]]
        return abs(v) if c.name == "epsvdot" else v

    def line(self, rec: dict[str, float]) -> str:
        parts = [f"step {int(rec['timestep'])}", f"density {rec['density']:.4f}",
                 f"pressure {rec['pressure']:.4e} Pa"]
        for c in self.conditions:
            v, v0 = self._value(c, rec), self.start[c.name]
            span = c.value - v0
            frac = (v - v0) / span if span else 1.0
            shown = f"{c.name} {v:.4g} -> {c.op}{c.value:g}"
            if c.name != "epsvdot":      # a rate falls by decades: no percentage
                shown += f" ({100 * max(0.0, min(1.0, frac)):.0f} %)"
            parts.append(shown)
        return "  ".join(parts)
