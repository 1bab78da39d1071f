"""Coated elastic particles, guide Fig. 30 (delta_c, fact_mult), on two particles.

Branch 1 is Hertz, eq. (1). Once the indentation reaches delta_c = t_i + t_j (t = delta_c R)
the moduli are multiplied by fact_mult and the force stays continuous:
N = 4/3 R*^1/2 [E2* d^3/2 - (E2* - E*) delta_c^3/2]; it vanishes at the guide's
delta_c^u = delta_c (1 - 1/fact_mult)^(2/3), below which the contact transmits nothing.
"""

import math

from mpi4py import MPI  # noqa: F401

import pytest

from dp3d_lmp.translators.numerics import effective_modulus

from scenes import sphere_scene

E1, E2, NU = 2.0e9, 7.0e10, 0.3          # moduli of the two particles' materials
R1, R2 = 1.0e-4, 0.6e-4
C1, C2 = 0.02, 0.05                      # delta_c of each material (fraction of R)
FACT = 4.0                               # fact_mult of both materials
RSTAR = R1 * R2 / (R1 + R2)
ESTAR = effective_modulus(E1, NU, E2, NU)
ESTAR2 = effective_modulus(FACT * E1, NU, FACT * E2, NU)
DELTA_C = C1 * R1 + C2 * R2              # Fig. 30a: t_i + t_j


def hertz(delta, es=ESTAR):
    return 4.0 / 3.0 * es * math.sqrt(RSTAR) * delta ** 1.5


def branch2(delta):
    return max(0.0, hertz(delta, ESTAR2) - (hertz(DELTA_C, ESTAR2) - hertz(DELTA_C)))


class CoatedPair:
    def __init__(self):
        self.lmp = sphere_scene(
            [(1, 0.0, 0.0, 0.0, 2 * R1), (2, R1 + R2, 0.0, 0.0, 2 * R2)],
            [f"pair_coeff 1 1 hertz {ESTAR!r} coated {ESTAR2!r} 0 {C1!r} {C1!r}",
             f"pair_coeff 2 2 hertz {ESTAR!r} coated {ESTAR2!r} 0 {C2!r} {C2!r}",
             f"pair_coeff 1 2 hertz {ESTAR!r} coated {ESTAR2!r} 0 {C1!r} {C2!r}"],
            types=2, after=["timestep 1e-9"])

    def force_at(self, delta):
        self.lmp.command(f"set atom 2 x {float(R1 + R2 - delta):.17g}")
        self.lmp.command("run 1")
        return self.lmp.numpy.extract_atom("f")[1][0]     # repulsive > 0 on atom 2 (at +x)

    def close(self):
        self.lmp.close()


def test_contact_fails_at_the_guides_indentation():
    # equal fact_mult: E2* = fact_mult E*, and the pair's force vanishes at the guide's
    # delta_c^u = delta_c (1 - 1/fact_mult)^(2/3) on unloading from branch 2 (Fig. 30b)
    assert ESTAR2 == pytest.approx(FACT * ESTAR, rel=1e-12)
    du = DELTA_C * (1 - 1 / FACT) ** (2 / 3)
    p = CoatedPair()
    try:
        p.force_at(1.2 * DELTA_C)
        assert p.force_at(du * (1 + 1e-6)) > 0.0
        assert p.force_at(du * (1 + 1e-6)) < 1e-5 * hertz(DELTA_C)
        assert p.force_at(du * (1 - 1e-6)) == 0.0
    finally:
        p.close()


def test_load_unload_reload_of_a_coated_contact():
    p = CoatedPair()
    try:
        # branch 1: Hertz with the unmultiplied moduli, to 1e-10
        for d in (0.2 * DELTA_C, 0.9 * DELTA_C):
            assert p.force_at(d) == pytest.approx(hertz(d), rel=1e-10)
        # branch 2 from delta_c on, continuous there
        assert p.force_at(DELTA_C * (1 + 1e-9)) == pytest.approx(hertz(DELTA_C), rel=1e-7)
        for d in (1.5 * DELTA_C, 3.0 * DELTA_C):
            assert p.force_at(d) == pytest.approx(branch2(d), rel=1e-10)
        # unloading stays on branch 2: stiffer than Hertz, below it in force
        d = 0.95 * DELTA_C
        assert p.force_at(d) == pytest.approx(branch2(d), rel=1e-10)
        assert p.force_at(d) < hertz(d)
        # below delta_c^u the contact has failed: no normal force
        du = DELTA_C * (1 - 1 / FACT) ** (2 / 3)
        assert p.force_at(0.9 * du) == 0.0
        # reloading follows branch 2 again (the coating stays crushed)
        assert p.force_at(2.0 * DELTA_C) == pytest.approx(branch2(2.0 * DELTA_C), rel=1e-10)
    finally:
        p.close()


def test_coating_is_crushed_only_once_delta_c_is_reached():
    p = CoatedPair()
    try:
        p.force_at(0.8 * DELTA_C)
        d = 0.5 * DELTA_C    # unloading from branch 1 follows Hertz
        assert p.force_at(d) == pytest.approx(hertz(d), rel=1e-10)
    finally:
        p.close()


def _coated(text: str, mode: str = "jamming") -> str:
    for a, b in (("poisson(1)=0.3000E+00", "poisson(1)=0.3000E+00\ndelta_c(1)=0.1000E-02\n"
                  "fact_mult(1)=0.3000E+01"), ("\njamming\n", f"\n{mode}\n")):
        assert a in text, a
        text = text.replace(a, b)
    return text


@pytest.mark.scene
def test_coated_scene_translates_and_compacts_stiffer(tmp_path):
    from conftest import read_rows, run_edited_example

    plain = read_rows(run_edited_example(tmp_path / "plain", lambda s: s) / "output" / "tstress")
    case = run_edited_example(tmp_path / "coated", _coated)
    lmp = (case / "output" / "lammps" / "case.lmp").read_text()
    es2 = effective_modulus(3 * 2e11, 0.3, 3 * 2e11, 0.3)
    assert f"coated {es2:.10e}" in lmp and "1.0000000000e-03 1.0000000000e-03" in lmp
    coated = read_rows(case / "output" / "tstress")
    # same density, contacts past delta_c = 0.002 R are three times stiffer
    assert coated[-1]["density"] == pytest.approx(plain[-1]["density"], abs=2e-3)
    assert coated[-1]["sig_zz"] < 1.5 * plain[-1]["sig_zz"] < 0.0


def test_coating_with_plasticity_is_not_supported_yet(tmp_path):
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES

    case = tmp_path / "c"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(_coated(p.read_text(), "elasto_plasticity"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case)], capture_output=True,
                         text=True)
    assert out.returncode == 1 and "Traceback" not in out.stderr + out.stdout
    assert "not supported yet: coated particles" in out.stderr + out.stdout
