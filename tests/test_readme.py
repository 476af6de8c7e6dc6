"""The README's promises: its test command is what CI runs; its examples exist and run."""

import re
from pathlib import Path

import pytest

from autosketch.examples import example_path

ROOT = Path(__file__).resolve().parents[1]


def _bash_blocks(text):
    return re.findall(r"```bash\n(.*?)```", text, flags=re.S)


def test_ci_runs_the_readme_test_command():
    readme = (ROOT / "README.md").read_text()
    test_command = _bash_blocks(readme)[1].strip()
    assert "pytest" in test_command
    # .ci/run makes and activates the venv itself, then runs the rest verbatim.
    after_activate = test_command.split(". .venv/bin/activate && ", 1)[1]
    assert after_activate in (ROOT / ".ci" / "run").read_text()


def test_readme_main_command_uses_the_bundled_example():
    readme = (ROOT / "README.md").read_text()
    main_command = _bash_blocks(readme)[0]
    assert "autosketch complete examples/house.svg" in main_command
    assert (ROOT / "examples" / "house.svg").is_file()


def _python_blocks(text):
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


@pytest.mark.slow
def test_readme_python_quick_start_runs(tmp_path, monkeypatch):
    """The README's quick start, run as written from an empty folder (not the checkout's root)."""
    readme = (ROOT / "README.md").read_text()
    quick_start = [block for block in _python_blocks(readme) if "autosketch.complete(" in block]
    assert quick_start, "the README has no Python block calling autosketch.complete"
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__readme__"}
    exec(compile(quick_start[0], "README.md (Python quick start)", "exec"), namespace)

    written = (tmp_path / "house-done.svg").read_text()
    source = example_path("house").read_text()
    # The input verbatim plus one group of new strokes: without the group, the input's text.
    group = re.compile(r'<g\b[^>]*\bdata-autosketch="generated"[^>]*>.*?</g>\n?', flags=re.S)
    assert len(group.findall(written)) == 1
    assert group.sub("", written, count=1) == source
    done = namespace["done"]
    assert len(done.new_strokes) > 0
    assert namespace["png"][:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "house-done.png").read_bytes() == namespace["png"]  # saved, not only made
