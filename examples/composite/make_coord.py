"""Make this example's coordinate file, p400p6365pct20_tag (guide 2.4).

1. cdp3D -mixture: 20 % of the particles of ../closedie_compact/p400p6365ur (our jammed
   packing, see its README) become material 2, label "ni" (dp3d-lmp mixture, seed 1);
   the file is then named p400p6365pct20 as in the guide.
2. vdp3D -tag: one contact of each kind, 1-1, 1-2 and 2-2 (the touching pair of that kind
   with the largest overlap), has its two particles tagged (dp3d-lmp tag), so that the run
   writes a _tag file for each of them.
Run: python make_coord.py  (refuses to overwrite the files it writes).
"""

import shutil
from pathlib import Path

import numpy as np

from dp3d_lmp.editing import flag_particles, mixture
from dp3d_lmp.packing import contact_pairs
from dp3d_lmp.translators.coordfile import read_coord

HERE = Path(__file__).resolve().parent
source = HERE / "p400p6365ur"
if source.exists():
    raise SystemExit(f"{source} exists: remove it first")
shutil.copy(HERE.parent / "closedie_compact" / "p400p6365ur", source)
mixed = mixture(source, 0.2, 2, "ni", 1)
pct20 = HERE / "p400p6365pct20"
if pct20.exists():
    raise SystemExit(f"{pct20} exists: remove it first")
mixed.rename(pct20)
source.unlink()

c = read_coord(pct20)
x = np.array([[p.x, p.y, p.z] for p in c.particles])
r = np.array([p.radius for p in c.particles])
size = np.array(c.box[3:]) - np.array(c.box[:3])
best: dict[tuple[int, int], tuple[float, int, int]] = {}
for i, j in contact_pairs(c):
    d = x[i] - x[j]
    d -= size * np.round(d / size)                 # periodic images
    overlap = r[i] + r[j] - float(np.sqrt(d @ d))
    kind = tuple(sorted((c.particles[i].material, c.particles[j].material)))
    if kind not in best or overlap > best[kind][0]:
        best[kind] = (overlap, int(i), int(j))
numbers = sorted({k + 1 for _, i, j in best.values() for k in (i, j)})
for kind, (_overlap, i, j) in sorted(best.items()):
    print(f"contact {kind[0]}-{kind[1]}: particles {i + 1} and {j + 1}")
print("tagged:", flag_particles(pct20, numbers, "tag"))
