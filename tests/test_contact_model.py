"""The typed contact model of the translator (translators/contact_model.py) against the
plugin: the words each law writes are those pair dp3d parses, and what the model says of
history and friction is what the pair does with them."""

from mpi4py import MPI  # noqa: F401

import pytest

from dp3d_lmp.translators.contact_model import (
    Adhesion,
    Coated,
    ContactModel,
    Coulomb,
    Hertz,
    LargeDens,
    LinearElasticity,
    Mindlin,
    PairLaws,
    Plastic,
)

from scenes import sphere_scene

HERTZ = Hertz(5.5e8)
MODELS = {
    "hertz": (),
    "jkr": (Adhesion(False, 0.1),),
    "dmt": (Adhesion(True, 0.1),),
    "linear": (LinearElasticity(),),
    "plastic": (Plastic(1e7, 0.2),),
    "plastic jkr mindlin": (Plastic(1e7, 0.2), Adhesion(False, 0.1), Mindlin(2e8, 0.3)),
    "coated": (Coated(1e9, 4e8, 0.02, 0.03),),
    "large_dens": (LargeDens(1e7, 0.2, (0.85, 1.9, 10.0, 8.0, 13.5), 1.0, 1e6, 2.0, 1.0),),
    "shear": (Mindlin(2e8, 0.3, shear=True),),
    "coulomb": (Coulomb(0.3),),
}


@pytest.mark.parametrize("name", MODELS)
def test_the_model_says_what_the_pair_keeps(name):
    model = ContactModel({(1, 1): PairLaws(HERTZ, MODELS[name])})
    words = model[(1, 1)].words()
    assert words.startswith("hertz 5.5000000000e+08")
    before = (["fix rho all property/atom d_dp3d_rho d_dp3d_rho0 ghost yes"]
              if "large_dens" in words else [])
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2e-3), (1, 1.99e-3, 0.0, 0.0, 2e-3)],
                       [f"pair_coeff 1 1 {words}"], before_pair=before)
    assert lmp.has_id("fix", "NEIGH_HISTORY_DP3D") == model.keeps_history
    lmp.close()
    assert model.has_friction == any(w in words.split() for w in ("mindlin", "shear", "coulomb"))


def test_friction_of_any_pair_makes_the_scene_frictional():
    model = ContactModel({(1, 1): PairLaws(HERTZ), (1, 2): PairLaws(HERTZ, (Coulomb(0.1),))})
    assert model.has_friction and model.keeps_history
    assert not ContactModel({(1, 1): PairLaws(HERTZ)}).keeps_history
