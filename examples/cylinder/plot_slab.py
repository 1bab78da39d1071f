"""Top view of the mid-height slab of a _coord file of this example (guide Fig. 9b):
the particles whose centre lies within one mean radius of z = 0, coloured by the largest
normal force of their contacts, and the two cylinder walls.

Run: python plot_slab.py output/_coord0061   (writes output/_coord0061_slab.png)
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

from dp3d_lmp.translators.coordfile import ObjectKind, read_coord  # noqa: E402
from dp3d_lmp.view import particle_property  # noqa: E402


def main(path: Path) -> Path:
    c = read_coord(path)
    force, _ = particle_property(path, "force")
    zmid = 0.5 * (c.box[2] + c.box[5])
    slab = [k for k, p in enumerate(c.particles) if abs(p.z - zmid) < c.computed_mean_radius()]
    fig, ax = plt.subplots(figsize=(6.5, 5.5), dpi=110)
    discs = PatchCollection([Circle((c.particles[k].x * 1e3, c.particles[k].y * 1e3),
                                    c.particles[k].radius * 1e3) for k in slab],
                            cmap="viridis", edgecolor="k", linewidth=0.4)
    discs.set_array(force[slab])
    ax.add_collection(discs)
    for o in c.objects:
        if o.kind == ObjectKind.CYLINDER:
            centre = (o.axis_point or (0.0, 0.0, 0.0))[:2]
            ax.add_patch(Circle((centre[0] * 1e3, centre[1] * 1e3), o.params[3] * 1e3,
                                fill=False, color="tab:red", linewidth=1.5))
    fig.colorbar(discs, ax=ax, label="largest normal contact force (N)")
    r = max(o.params[3] for o in c.objects) * 1e3 * 1.05
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"{path.name}: slab |z| < R at mid-height, {len(slab)} particles")
    fig.tight_layout()
    target = path.with_name(path.name + "_slab.png")
    fig.savefig(target)
    plt.close(fig)
    return target


if __name__ == "__main__":
    print("wrote", main(Path(sys.argv[1])))
