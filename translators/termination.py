"""Terminations (guide 6, '# simulation termination:') that the loading cannot reach, said
before the run starts (docs/architecture.md, "Inputs checked before a run")."""

from __future__ import annotations

from .input_dp3d import Case

STRESS_TARGETS = ("sigxx", "sigyy", "sigzz", "pressure")


def termination_warnings(case: Case, rates: tuple[float, float, float], has_objects: bool,
                         density0: float | None) -> list[str]:
    """WARNING lines for the termination conditions this case's loading cannot reach (its
    box strain rates alone, without stress control or objects that move), or reaches at
    its first step. density0: the initial relative density when the box gives it."""
    loading = case.block("loading conditions")
    stress_controlled = loading is not None and any(k in loading.values for k in STRESS_TARGETS)
    box_only = not stress_controlled and not has_objects
    shrinks, grows = all(r <= 0.0 for r in rates) and any(rates), all(r >= 0.0 for r in rates)
    out = []
    for c in case.termination:
        where = f"{case.path}:{c.line}: {c.name}{c.op}{c.value:g}"
        if c.name == "density" and c.op == ">=":
            if c.value > 1.0:
                out.append(f"{where} lies above 1: only large overlaps reach it, the run may "
                           "never end")
            if box_only and grows:
                out.append(f"{where} can never be reached: the box does not shrink (epsxdot, "
                           "epsydot, epszdot >= 0) and nothing else loads the packing")
            if density0 is not None and density0 >= c.value:
                out.append(f"{where} holds at the start (relative density {density0:.4f}): "
                           "the run stops at its first step")
        elif c.name == "density" and c.op == "<=":
            if box_only and shrinks:
                out.append(f"{where} can never be reached: the box only shrinks (epsxdot, "
                           "epsydot, epszdot <= 0) and nothing else loads the packing")
            if density0 is not None and density0 <= c.value:
                out.append(f"{where} holds at the start (relative density {density0:.4f}): "
                           "the run stops at its first step")
        elif c.name == "epsilon" and box_only and not any(rates):
            out.append(f"{where} can never be reached: every strain rate is 0 and nothing "
                       "else loads the packing")
    return ["WARNING: " + w for w in out]


def opposed_stress_targets(case: Case, rates: tuple[float, float, float]) -> list[str]:
    """A stress target whose sign is opposite to its axis's strain rate (sigzz= tension with
    epszdot= compressing, or the reverse): said, since the rate's sign does not act (its
    magnitude only bounds the controller, which strains the axis either way)."""
    loading = case.block("loading conditions")
    if loading is None:
        return []
    out = []
    for k, a in enumerate("xyz"):
        entry = loading.values.get(f"sig{a}{a}")
        if entry is None or entry.value == 0.0 or rates[k] == 0.0:
            continue
        if (entry.value > 0.0) == (rates[k] > 0.0):
            continue
        pull = "tension" if entry.value > 0.0 else "compression"
        move = "stretches" if rates[k] > 0.0 else "compresses"
        out.append(f"WARNING: {case.path}:{entry.line}: sig{a}{a}={entry.value:g} asks for "
                   f"{pull} while eps{a}dot={rates[k]:g} {move}: under stress control only "
                   "the rate's magnitude acts (the largest rate of the controller, which "
                   "strains the axis either way to reach the target)")
    return out
