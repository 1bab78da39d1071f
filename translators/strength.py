"""The strength sigma* of a pair of plastic particles: the mixing rules of guide eqs. (6)
and (16) (docs/references.md section 1)."""

from __future__ import annotations

# dp3D 3.6's readings of eq. (6), measured (docs/references.md section 8): prefactor 2^(1-M/2) and
# Storakers' mixing; "printed" (2^(1-M), (1/s1+1/s2)^-1) is the guide's text, an option
EQ6_DEFAULTS = {"prefactor": "storakers", "sigma_mixing": "storakers"}


def sigma_star(s1: float, s2: float, hardening: float, mixing: str) -> float:
    """The pair's Storakers strength: eq. (6) as printed, (1/s1 + 1/s2)^-1, or Storakers'
    (s1^-m + s2^-m)^(-1/m), m = 1/M (docs/references.md section 1), which tends to
    min(s1, s2) as M -> 0."""
    if mixing == "printed":
        return 1.0 / (1.0 / s1 + 1.0 / s2)
    if hardening == 0.0:
        return min(s1, s2)
    m = 1.0 / hardening
    lo = min(s1, s2)     # scaled to keep s^-m finite for the 1e33 'elastic' strengths
    return lo * ((s1 / lo) ** -m + (s2 / lo) ** -m) ** (-1.0 / m)


def harthong_sigma_star(s1: float, s2: float, hardening: float) -> float:
    """Eq. (16), large_dens: sigma* = 2^(1/m) (s1^-m + s2^-m)^(-1/m), m = 1/M, Storakers'
    mixing times 2^M; min(s1, s2) at M = 0."""
    return 2.0 ** hardening * sigma_star(s1, s2, hardening, "storakers")
