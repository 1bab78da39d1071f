"""A terminal line that says what a run approaches and how far along it is."""

from __future__ import annotations

import math

from dp3d_lmp.translators.input_dp3d import Condition

# termination quantity -> key of the macroscopic record
RECORD_KEY = {"density": "density", "epsilon": "epsmax", "pressure": "pressure",
              "time": "time", "timestep": "timestep", "sigxx": "sig_xx", "sigyy": "sig_yy",
              "sigzz": "sig_zz", "epsvdot": "epsvdot", "aoR": "aoR", "Temp": "temperature_c"}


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


# a run whose terminations have all stopped approaching for this many steps, and for as many
# steps as it took to get where they are, is stopped with a diagnosis (docs/architecture.md)
STALL_MIN_STEPS = 200_000


class StallWatch:
    """Says when no termination condition has come closer to its target for a long time:
    the loading cannot reach them (guide 6 would run forever). Inactive when a time or
    timestep condition ends the run anyway."""

    def __init__(self, conditions: tuple[Condition, ...], start: dict[str, float]):
        watched = [c for c in conditions if c.name != "fracture"]
        self.conditions = [c for c in watched if c.name in RECORD_KEY]
        self.active = bool(self.conditions) and len(self.conditions) == len(watched) and not any(
            c.name in ("time", "timestep") for c in self.conditions)
        self.start_step = int(start["timestep"])
        # not the start's distances: a rate is 0 before the loading starts, which would
        # count as epsvdot<= met (gaz_to_pack was stopped as stalled: it never came closer
        # than that 0)
        self.best = {id(c): math.inf for c in self.conditions}
        self.improved_at = self.start_step
        # a rate or stress target (epsvdot<=, pressure>=) is only approached once the
        # packing jams: until then a density still rising is the run's progress (the gas
        # phases of gaz_to_pack and composite)
        self.densest = -math.inf

    @staticmethod
    def _distance(c: Condition, rec: dict[str, float]) -> float:
        v = Progress._value(c, rec)
        return max(0.0, c.value - v) if c.op == ">=" else max(0.0, v - c.value)

    def check(self, rec: dict[str, float]) -> str | None:
        """None while some condition approaches; else the diagnosis."""
        if not self.active:
            return None
        step = int(rec["timestep"])
        for c in self.conditions:
            d = self._distance(c, rec)
            if d < self.best[id(c)] * (1.0 - 1e-9):
                self.best[id(c)] = d
                self.improved_at = step
        if rec.get("density", -math.inf) > self.densest + 1e-9:
            self.densest = rec["density"]
            self.improved_at = step
        still = step - self.improved_at
        if still <= max(STALL_MIN_STEPS, self.improved_at - self.start_step):
            return None
        now = ", ".join(f"{c.name} {Progress._value(c, rec):.6g} (target {c.op}{c.value:g}, "
                        f"closest {self.best[id(c)]:.4g} away)" for c in self.conditions)
        return (f"no termination condition came closer to its target during the last {still} "
                f"steps (since step {self.improved_at}): {now}. The loading cannot reach "
                "them: check the strain rates, the stress targets and '# simulation "
                "termination:' (guide 6)")
