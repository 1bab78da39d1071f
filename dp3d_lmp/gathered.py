"""Per-particle values of every rank, gathered on rank 0 by particle id.

The _coord, _histc, _tag and _spy writers take the particles LAMMPS holds now, each with
its id (the number of its line in the input coordinate file), rather than assuming that
particle k of the input file is still there: particles may leave a run (lost through a
free boundary, removed by a law to come). Collective: every rank calls gather_particles.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class GatheredParticles:
    """The particles of all ranks in ascending id order, and their values by name."""

    ids: np.ndarray
    values: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.values[name]

    def rows(self, ids) -> np.ndarray:
        """The rows of the particles of ids (each must be present)."""
        wanted = np.asarray(ids, dtype=np.int64)
        at = np.searchsorted(self.ids, wanted)
        if wanted.size and (at.max() >= len(self.ids) or np.any(self.ids[at] != wanted)):
            missing = sorted(set(wanted.ravel().tolist()) - set(self.ids.tolist()))
            raise KeyError(f"particles {missing[:5]} are not in the run")
        return at

    def row(self, pid: int) -> int:
        return int(self.rows([pid])[0])


def _local_values(lmp, name: str, nlocal: int) -> np.ndarray:
    """This rank's values of a per-atom property (x, v, f, radius, rmass, id) or of a
    per-atom compute c_ID, one row per owned particle."""
    if name.startswith("c_"):
        from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR

        values = lmp.numpy.extract_compute(name[2:], LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
        if values is None:
            values = lmp.numpy.extract_compute(name[2:], LMP_STYLE_ATOM, LMP_TYPE_VECTOR)
    else:
        values = lmp.numpy.extract_atom(name)
    if values is None:       # a rank without particles
        return np.zeros((0,))
    return np.array(values[:nlocal])


def gather_particles(lmp, world, names: Sequence[str]) -> GatheredParticles | None:
    """The values names of every particle, on rank 0 (None on the other ranks)."""
    nlocal = lmp.extract_global("nlocal")
    mine = {name: _local_values(lmp, name, nlocal) for name in ("id", *names)}
    parts = world.gather(mine, root=0)
    if world.Get_rank() != 0:
        return None

    def joined(name: str) -> np.ndarray:
        pieces = [p[name] for p in parts if len(p[name])]
        return np.concatenate(pieces) if pieces else np.zeros((0,))

    ids = joined("id").astype(np.int64)
    order = np.argsort(ids, kind="stable")
    return GatheredParticles(ids[order], {name: joined(name)[order] for name in names})
