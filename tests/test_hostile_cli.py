"""Issue 31's findings outside the web server: hostile but valid inputs, signals and faults
give a result or one clear line, bounded in time and memory, and leave nothing behind."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from autosketch.cli import EXIT_USER_ERROR, app
from autosketch.errors import InputError
from autosketch.measure import ink_strokes
from autosketch.restyle import restyle
from autosketch.sketch import Stroke, canvas_runs
from autosketch.svg import read_svg, svg_text

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "house.svg"
runner = CliRunner()
# Four lines between (-9e6, -9e6) and (9e6, 9e6) through the house's 256-unit canvas: 991 bytes
# whose centre line is 1e8 units long, of which about 4 x 362 units are on the canvas.
ZIGZAG = '<path d="M-9e6 -9e6 L9e6 9e6 L-9e6 -9e6 L9e6 9e6 L-9e6 -9e6"/>'


def _with_input_path(path: str) -> str:
    text = EXAMPLE.read_text()
    return text.replace("  </g>", f"    {path}\n  </g>", 1)


def _one_error(result) -> str:
    assert result.exit_code == EXIT_USER_ERROR, result.output
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), result.stderr
    return lines[0]


# --- 2: strokes are measured on the canvas, never along their whole reach ---------------------


def _canvas_bound(sketch) -> float:
    """Longest centre line a stroke's parts on the canvas can have: each of its segments
    crosses the canvas (grown by the stroke's width on every side) at most once."""
    v = sketch.viewbox
    return 2.0 * (v.diagonal + 4 * max(s.width for s in sketch.strokes))


def test_the_zigzag_is_measured_on_the_canvas_only():
    sketch = read_svg(_with_input_path(ZIGZAG).encode())
    zigzag = sketch.strokes[-1]
    assert zigzag.length() > 1e8
    runs = canvas_runs(zigzag, sketch.viewbox)
    assert 1 <= len(runs) <= zigzag.num_segments
    assert sum(run.length() for run in runs) <= zigzag.num_segments * _canvas_bound(sketch)
    # Held-out scoring samples the same parts: one element, as long as its part on the canvas.
    scored = ink_strokes(sketch)[-1]
    assert scored.element_index == zigzag.element_index
    assert scored.length() <= len(runs) * _canvas_bound(sketch) * 2  # runs joined: jumps between them count too


def test_style_on_the_zigzag_file_answers(tmp_path):
    source = tmp_path / "zigzag.svg"
    source.write_text(_with_input_path(ZIGZAG))
    result = runner.invoke(app, ["style", str(source), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["input"]["ink_length"] < 8 * _canvas_bound(read_svg(source))


def _completed(text: str) -> str:
    """``text`` with one new line in a generated group, as complete writes it."""
    new = Stroke.from_polyline(np.array([[200.0, 40], [230, 80]]), width=2.5)
    return svg_text(read_svg(text.encode()).with_generated([new]))


def test_restyle_with_a_far_zigzag_among_the_input_keeps_that_stroke_whole():
    zigzag = ZIGZAG.replace("L9e6 9e6 L-9e6 -9e6", " ".join(["L9e6 9e6 L-9e6 -9e6"] * 10))
    edited = _completed(_with_input_path(zigzag))
    out = restyle(edited)
    assert zigzag in out.svg_bytes().decode()
    assert out.sketch.input_strokes == read_svg(edited).input_strokes  # the user's strokes come back whole


def test_restyle_refuses_a_generated_stroke_wider_than_stage_2_may_draw(tmp_path):
    text = _completed(EXAMPLE.read_text())
    huge = '<path transform="scale(1e6)" d="M1 1 L9 9 L1 9" stroke="#000" stroke-width="2.5"/>'
    end = text.rindex("</g>")
    source = tmp_path / "edited.svg"
    source.write_text(text[:end] + huge + text[end:])
    with pytest.raises(InputError, match="wide, more than 0.25 of the canvas diagonal"):
        restyle(source)
    line = _one_error(runner.invoke(app, ["restyle", str(source), "-o", str(tmp_path / "out.svg")]))
    assert "generated stroke" in line and not (tmp_path / "out.svg").exists()
