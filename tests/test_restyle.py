"""autosketch restyle: stage 2 alone on an earlier output after the user edited their strokes."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from autosketch import complete
from autosketch.cli import app
from autosketch.errors import InputError
from autosketch.eval.scoring import score_svg_text
from autosketch.restyle import restyle
from autosketch.svg import read_svg
from autosketch.svg.write import GROUP_OPEN
from bench_cases import FIXTURE_CASES

CASE = FIXTURE_CASES / "om_car"
GROUP = '<g xmlns="http://www.w3.org/2000/svg" data-autosketch='


@pytest.fixture(scope="module")
def edited():
    """The plain partial completed, then its strokes made thicker (the thick variant's text)."""
    done = complete(CASE / "partial.svg", "add the wheels", preset="fast", guide="image", path=str(CASE / "guide.png"))
    text = done.svg_text()
    start = text.index(GROUP)
    group = text[start : text.index("</g>", start) + len("</g>")]
    thick = (CASE / "variants" / "partial_thick.svg").read_text()
    end = thick.rindex("</svg>")
    return thick[:end] + group + thick[end:], thick[:end]


def test_the_new_strokes_follow_the_edited_width_and_keep_their_shapes(edited):
    text, kept_text = edited
    before = read_svg(text.encode())
    done = restyle(text.encode())
    widths = [s.width for s in done.sketch.generated_strokes]
    yours = np.median([s.width for s in before.input_strokes])
    assert all(abs(w - yours) <= 0.2 * yours for w in widths)
    assert done.report["width_before"] < 0.8 * yours  # it was thinner before
    out = done.svg_bytes().decode()
    assert out.startswith(kept_text) and out.count("data-autosketch") == 1  # the old group is replaced
    # The shapes stay: the restyled strokes against the pre-restyle ones, F1 at 1 % of the diagonal.
    old = type(before)(before.viewbox, tuple(s.replace(origin="input") for s in before.generated_strokes))
    partial = type(before)(before.viewbox, before.input_strokes)
    assert score_svg_text(partial, old, out)["f1_strict"] >= 0.9


def test_restyle_needs_generated_strokes_and_an_unrewritten_group(edited, tmp_path):
    with pytest.raises(InputError, match="no generated strokes"):
        restyle(CASE / "partial.svg")
    text, _ = edited
    # Another program wrote the same group with its attributes in another order.
    rewritten = text.replace(GROUP_OPEN, '<g data-autosketch="generated" fill="none" stroke-linecap="round">')
    with pytest.raises(InputError, match="rewritten by another program"):
        restyle(rewritten.encode())


def test_the_cli_restyles_and_never_writes_its_input(edited, tmp_path):
    text, _ = edited
    source = tmp_path / "edited.svg"
    source.write_text(text)
    runner = CliRunner()
    done = runner.invoke(
        app, ["restyle", str(source), "-o", str(tmp_path / "out.svg"), "--report", str(tmp_path / "r.json")]
    )
    assert done.exit_code == 0, done.output
    assert "restyled" in done.output and (tmp_path / "out.svg").is_file() and source.read_text() == text
    same = runner.invoke(app, ["restyle", str(source), "-o", str(source)])
    assert same.exit_code == 2 and source.read_text() == text
    bare = runner.invoke(app, ["restyle", str(CASE / "partial.svg"), "-o", str(tmp_path / "x.svg")])
    assert bare.exit_code == 2 and "complete it first" in bare.output and "Traceback" not in bare.output
