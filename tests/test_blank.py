"""A blank canvas (``--blank WxH`` or an SVG that draws nothing): text to sketch in a given style."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from autosketch import SketchPipeline, blank_svg, read_svg
from autosketch.cli import app
from autosketch.errors import EmptySketchError, InputError
from autosketch.examples import example_path
from autosketch.raster.preview import render_sketch
from autosketch.style.describe import color_name
from autosketch.style.spec import WIDTH_FRACTIONS, StyleSpec
from autosketch.svg import svg_text

DIAG = float(np.hypot(512, 512))
GREY = 128 / 255


@pytest.mark.parametrize(
    "words, width, opacity, color",
    [
        ("thin grey pencil, 1.5 px", 1.5, 1.0, (GREY, GREY, GREY)),
        ("", WIDTH_FRACTIONS["thin"] * DIAG, 1.0, (0.0, 0.0, 0.0)),
        ("thick dark grey", WIDTH_FRACTIONS["thick"] * DIAG, 1.0, (0.33, 0.33, 0.33)),
        ("very thick red", WIDTH_FRACTIONS["very thick"] * DIAG, 1.0, (1.0, 0.0, 0.0)),
        ("faint blue ink", WIDTH_FRACTIONS["thin"] * DIAG, 0.35, (0.0, 0.0, 1.0)),
        ("60% #336699, 3px", 3.0, 0.6, (0.2, 0.4, 0.6)),
        ("semi-transparent black", WIDTH_FRACTIONS["thin"] * DIAG, 0.7, (0.0, 0.0, 0.0)),
    ],
)
def test_a_style_is_read_from_words(words, width, opacity, color):
    spec = StyleSpec.parse(words, DIAG)
    assert spec.width == pytest.approx(width)
    assert spec.opacity == pytest.approx(opacity)
    assert spec.color == pytest.approx(color, abs=1e-3)


def test_width_words_are_the_middles_of_the_describers_bands():
    # describe.WIDTH_WORDS: thin is 0.15 % to 0.5 % of the diagonal, thick 1 % to 2 %.
    assert 0.0015 < WIDTH_FRACTIONS["thin"] < 0.005 and 0.01 < WIDTH_FRACTIONS["thick"] < 0.02
    thin = StyleSpec.parse("thin", DIAG)
    assert "thin" in thin.describe(DIAG) and color_name(thin.color) == "black"


@pytest.mark.parametrize(
    "words, message",
    [
        ("sketchy pencil", "cannot read a style"),
        ("0 px", "does not fit this canvas"),
        ("400px", "does not fit this canvas"),
        ("150%", "not in (0 %, 100 %]"),
        ("x" * 300, "keep it under"),
    ],
)
def test_styles_that_cannot_be_drawn_are_clear_errors(words, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace("]", r"\]")):
        StyleSpec.parse(words, DIAG)


def test_a_blank_canvas_is_an_empty_document_that_writes_like_any_input():
    blank = blank_svg(512, 384)
    assert (blank.viewbox.width, blank.viewbox.height) == (512, 384) and not blank.strokes
    assert read_svg(svg_text(blank), blank_ok=True).viewbox == blank.viewbox


def test_only_a_document_that_draws_nothing_is_blank(tmp_path):
    empty = tmp_path / "empty.svg"
    empty.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 100"></svg>')
    fills = tmp_path / "fills.svg"
    fills.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 100"><rect width="5" height="5"/></svg>')
    assert not read_svg(empty, blank_ok=True).strokes
    with pytest.raises(EmptySketchError, match="no stroked paths"):
        read_svg(empty)  # without blank_ok, as before
    with pytest.raises(EmptySketchError, match="no stroked paths"):
        read_svg(fills, blank_ok=True)  # it draws something: not ours to draw over


@pytest.fixture(scope="module")
def cat():
    pipeline = SketchPipeline.from_names(preset="fast", iterations=30)
    return pipeline(blank_svg(512, 512), "a cat sitting on a mat", style="thin grey pencil, 1.5 px")


def test_text_to_sketch_draws_new_ink_inside_the_canvas(cat):
    new = cat.sketch.generated_strokes
    assert len(new) >= 3 and not cat.sketch.input_strokes
    image = render_sketch(cat.sketch, 512)
    inked = image.mean(axis=-1) < 0.9  # 1.5 px grey lines: 0.5 dark where they cover a pixel
    assert inked.sum() > 500  # the strokes put ink on the canvas
    for stroke in new:  # and lie on it (within a line width of its edge)
        points = stroke.points()
        assert (points >= -stroke.width).all() and (points <= 512 + stroke.width).all()


def test_the_new_strokes_take_the_given_style(cat):
    for stroke in cat.sketch.generated_strokes:
        assert stroke.width == 1.5 and stroke.opacity == 1.0
        assert stroke.color == pytest.approx((GREY,) * 3, abs=1e-3)
    assert cat.report.input["blank"]["text"] == "thin grey pencil, 1.5 px"
    assert "thin grey pencil, 1.5 px" in cat.report.augmented_prompt
    assert cat.report.stage2["styled_to"]["width"] == 1.5


def test_the_doodle_guide_draws_a_category_whole_on_a_blank_canvas():
    pipeline = SketchPipeline.from_names(guide="doodle", preset="fast", iterations=10)
    result = pipeline(blank_svg(300, 200), "a cat")
    assert result.report.guide["mode"] == "drawn whole on the blank canvas"
    assert result.sketch.generated_strokes


def test_a_style_with_the_users_own_strokes_is_refused():
    pipeline = SketchPipeline.from_names(preset="fast", iterations=2)
    with pytest.raises(InputError, match="a style is for a blank canvas"):
        pipeline(read_svg(example_path("house")), "a house", style="thick red")


def test_the_cli_draws_on_a_blank_canvas_and_an_empty_svg(tmp_path):
    runner = CliRunner()
    out = tmp_path / "out.svg"
    common = ["-o", str(out), "--preset", "fast", "--iterations", "10", "-q"]
    done = runner.invoke(app, ["complete", "--blank", "320x240", "-p", "a house", "--style", "thick blue", *common])
    assert done.exit_code == 0, done.output
    drawn = read_svg(out)
    assert (drawn.viewbox.width, drawn.viewbox.height) == (320, 240) and drawn.generated_strokes
    assert all(s.color == (0.0, 0.0, 1.0) for s in drawn.generated_strokes)
    empty = tmp_path / "empty.svg"
    empty.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 100"><!-- mine --></svg>')
    before = empty.read_bytes()
    done = runner.invoke(app, ["complete", str(empty), "-p", "a tree", *common])
    assert done.exit_code == 0, done.output
    assert out.read_text().startswith('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 100"><!-- mine -->')
    assert empty.read_bytes() == before


@pytest.mark.parametrize(
    "args, message",
    [
        (["--blank", "512"], "WIDTHxHEIGHT"),
        (["--blank", "0x512"], "between 1 and"),
        (["--blank", "99999x10"], "between 1 and"),
        ([str(example_path("house")), "--blank", "512x512"], "not both"),
        ([], "--blank WxH for a blank canvas"),
        ([str(example_path("house")), "--style", "thin red"], "a style is for a blank canvas"),
        (["--blank", "512x512", "--style", "wobbly"], "cannot read a style"),
    ],
)
def test_cli_mistakes_with_a_blank_canvas_are_one_line(tmp_path, args, message):
    out = tmp_path / "out.svg"
    done = CliRunner().invoke(app, ["complete", *args, "-p", "a cat", "-o", str(out), "--iterations", "2", "-q"])
    assert done.exit_code == 2, done.output
    assert message in " ".join(done.output.split()) and "Traceback" not in done.output
    assert not out.exists()
