from pathlib import Path

from dp3d_lmp.translators.keywords import CLASSES, keywords_markdown

ROOT = Path(__file__).resolve().parents[1]


def test_keywords_doc_is_generated_from_the_table():
    assert (ROOT / "docs" / "keywords.md").read_text() == keywords_markdown()


def test_every_section6_class_is_in_the_table():
    keys = {c.key for c in CLASSES}
    for k in ("coordinate file", "mode key word", "general key words", "friction model",
              "adhesion model", "bond key words", "simulation termination",
              "writing contact history files", "periodic conditions", "loading conditions",
              "temperatures and duration for stage", "properties of marked particles",
              "elastic parameters", "plastic parameters", "dilatation parameter",
              "dissipation parameter", "affine motion conditions", "numerical parameters"):
        assert k in keys
