"""Only the effects a scene calls for (design rule 2): the generated LAMMPS input of a
frictionless, non-adhesive jamming scene holds the Hertz law, the box loading, damping,
the measures its outputs need and the termination, and nothing else."""

import subprocess

from conftest import BIN, EXAMPLES


def code_lines(folder):
    text = (folder / "case.lmp").read_text()
    return [line.split("#")[0].strip() for line in text.splitlines()
            if line.split("#")[0].strip()]


def test_jamming_scene_without_adhesion_or_friction_is_minimal(tmp_path):
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(EXAMPLES / "elastic_compaction"),
                          "-o", str(tmp_path / "t")], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    code = code_lines(tmp_path / "t")
    # the pair: Hertz only; its one setting serves the scene's own _coord files (their
    # per-particle stress columns, tallied on output steps only)
    assert "pair_style dp3d particle_stress yes" in code
    assert all(c.split()[5:] == [] for c in code if c.startswith("pair_coeff"))
    # the fixes and computes, exactly
    fixes = sorted(c.split()[3] for c in code if c.startswith("fix "))
    # (dp3d/mass_scale: the default masses follow the pressure, read every 1000 steps,
    # docs/numerics.md)
    assert fixes == ["damping/cundall", "dp3d/box", "dp3d/halt", "dp3d/mass_scale",
                     "nve/sphere"]
    computes = sorted(c.split()[3] for c in code if c.startswith("compute "))
    # (dp3d/solid: the solid volume and radii, measured at neighbor-list builds only;
    # dp3d/kinetic_energy and dp3d/force_error: tstress's C25, C26 and C28 as dp3D counts
    # them, dp3d/particle_virial: the _coord stresses and tstress's C14, C15, C17, all on
    # output steps)
    assert computes == ["dp3d/force_error", "dp3d/kinetic_energy", "dp3d/particle_virial",
                        "dp3d/solid", "dp3d/state", "erotate/sphere", "ke", "pressure"]
    # no ghost velocities (only friction reads them), no history, no extra machinery
    words = " ".join(code)
    for absent in ("comm_modify", "dmt", "jkr", "mindlin", "coulomb", "shear", "plastic",
                   "coated", "bond", "voronoi", "temp", "heat", "material_stress", "matstress",
                   "history", "dump", "contacts", "affine yes", "rot_elast_only"):
        assert absent not in words, absent
