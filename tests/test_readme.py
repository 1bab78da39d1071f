from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _commands():
    text = (ROOT / "README.md").read_text()
    blocks = text.split("```")[1::2]
    return [b.strip() for b in blocks[:2]]


def test_ci_runs_the_readme_test_command():
    main_job, tests = _commands()
    assert "dp3d-lmp examples/" in main_job and ".venv" in main_job
    assert tests in (ROOT / ".ci" / "run").read_text()
