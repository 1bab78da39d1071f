"""Separations across periodic axes."""

from __future__ import annotations

import numpy as np


def nearest_image(d: np.ndarray, lengths, periodic) -> np.ndarray:
    """The separations d (shape (..., 3)) to the nearest periodic image along each periodic
    axis of the box lengths; the other axes unchanged."""
    d = np.array(d, dtype=float)
    for a in range(3):
        if periodic[a]:
            d[..., a] -= lengths[a] * np.round(d[..., a] / lengths[a])
    return d
