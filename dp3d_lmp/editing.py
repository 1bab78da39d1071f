"""Editing coordinate files, as cdp3D does (guide 3.3): -tag, -spy, -mixture.

Each writes a new file beside the input (FILE_tag, FILE_spy, FILE_mixt) and never touches
the input itself.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from dp3d_lmp.translators.coordfile import PARTICLE_LABELS, read_coord, write_coord
from dp3d_lmp.translators.errors import Dp3dInputError


def _numbers(c, numbers: list[int]) -> set[int]:
    bad = [n for n in numbers if not 1 <= n <= c.n_particles]
    if bad or not numbers:
        raise Dp3dInputError(f"particle numbers must be 1..{c.n_particles}, found "
                             + (" ".join(map(str, bad)) if bad else "none"))
    return set(numbers)


def flag_particles(path: Path, numbers: list[int], flag: str, overwrite: bool = False) -> Path:
    """cdp3D -tag / -spy: FILE_tag or FILE_spy with particles nn mm ... tagged or spied."""
    c = read_coord(path)
    chosen = _numbers(c, numbers)
    parts = tuple(dataclasses.replace(p, **{{"tag": "tagged", "spy": "spied"}[flag]: True})
                  if k + 1 in chosen else p for k, p in enumerate(c.particles))
    target = path.with_name(f"{path.name}_{flag}")
    write_coord(dataclasses.replace(c, particles=parts), target, overwrite)
    return target


def mixture(path: Path, fraction: float, material: int, label: str, seed: int,
            overwrite: bool = False) -> Path:
    """cdp3D -mixture, homogeneous arrangement: a random fraction of the particles (by
    number) becomes material `material` with label `label` (FILE_mixt)."""
    if not 0.0 < fraction < 1.0:
        raise Dp3dInputError(f"--fraction {fraction}: expected a value in (0, 1)")
    if not 0 <= material <= 9:
        raise Dp3dInputError(f"--material {material}: expected 0-9")
    if label not in PARTICLE_LABELS:
        raise Dp3dInputError(f"--label {label}: not a permitted label (guide 4.2)")
    c = read_coord(path)
    n = int(round(fraction * c.n_particles))
    chosen = set(np.random.default_rng(seed & 0xFFFFFFFF).choice(c.n_particles, n,
                                                                replace=False).tolist())
    parts = tuple(dataclasses.replace(p, material=material, label=label) if k in chosen else p
                  for k, p in enumerate(c.particles))
    target = path.with_name(f"{path.name}_mixt")
    write_coord(dataclasses.replace(c, particles=parts), target, overwrite)
    return target


def write_reference(path: Path, kind: str, i: int, j: int, normal: str | None,
                    overwrite: bool = False) -> Path:
    """vdp3D -ref_sphere / -ref_rect: FILE_ref, the reference sphere centred on particle i
    through particle j, or the slice with corners at particles i and j (docs/outputs.md)."""
    from dp3d_lmp.translators.reference_volume import (
        format_reference,
        read_reference,
        reference_from_particles,
    )

    c = read_coord(path)
    target = path.with_name(f"{path.name}_ref")
    if target.exists() and not overwrite:
        raise FileExistsError(f"{target} exists; refusing to overwrite it")
    axis = None if normal is None else tuple(1.0 if a == normal else 0.0 for a in "xyz")
    ref = reference_from_particles(c, "sphere" if kind == "sphere" else "slice", i, j, axis)
    target.write_text(format_reference(ref))
    read_reference(target)     # what was written reads back (a slice of no volume fails)
    return target
