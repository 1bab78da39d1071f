"""Make the coordinate file p400p6365R6p75 of this example and of ../sinter_ramp_temperature
(guide 2.16-2.17): 400 equal spheres of 6.75 microm radius, jammed.

The guide's p400p6365R6p75 (400 particles jammed at 0.6365, mean radius 6.75 microm) is not
distributed with the guide. Ours is ../closedie_compact/p400p6365ur (400 equal particles of
145 microm radius jammed at 0.629, see its README) with every length, the box's, the centres'
and the radii, multiplied by 6.75 / 145: the same packing at the guide's particle size.
Run: python make_coord.py  (refuses to overwrite the files it writes).
"""

import dataclasses
from pathlib import Path

from dp3d_lmp.translators.coordfile import read_coord, write_coord

HERE = Path(__file__).resolve().parent
SCALE = 6.75e-3 / 0.145            # mm: the guide's mean radius over closedie_compact's

c = read_coord(HERE.parent / "closedie_compact" / "p400p6365ur")
scaled = dataclasses.replace(
    c, box=tuple(v * SCALE for v in c.box), mean_radius=None,
    particles=tuple(dataclasses.replace(p, x=p.x * SCALE, y=p.y * SCALE, z=p.z * SCALE,
                                        radius=p.radius * SCALE) for p in c.particles))
for folder in (HERE, HERE.parent / "sinter_ramp_temperature"):
    write_coord(scaled, folder / "p400p6365R6p75")
    print(f"wrote {folder / 'p400p6365R6p75'}")
