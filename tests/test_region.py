"""Where new strokes may go: --region / --region-mask, Region, and the pipeline keeping ink inside."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from autosketch.cli import app
from autosketch.errors import InputError
from autosketch.examples import example_path
from autosketch.pipeline import SketchPipeline
from autosketch.raster.canvas import CanvasTransform
from autosketch.region import Region
from autosketch.sketch import ViewBox
from autosketch.svg import read_svg

HOUSE = example_path("house")  # viewBox 0 0 256 256; the house spans about x 58-150, y 110-214
PROMPT = "a house with a tree and the sun"


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        ("10,20,30,40", Region(box=(10.0, 20.0, 30.0, 40.0))),
        ((1, 2, 3, 4), Region(box=(1.0, 2.0, 3.0, 4.0))),
        (None, None),
    ],
)
def test_a_region_is_parsed_from_a_box_or_a_mask_path(value, expected):
    assert Region.parse(value) == expected


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("10,20,30", "x0,y0,x1,y1"),
        ("a,b,c,d", "x0,y0,x1,y1"),
        ("30,20,10,40", "empty"),
        ("0,0,nan,5", "finite"),
        ("missing-mask.png", "does not exist"),
    ],
)
def test_bad_regions_are_clear_errors(value, message):
    with pytest.raises(InputError, match=message):
        Region.parse(value)


def test_a_box_and_a_mask_become_the_same_canvas_pixels(tmp_path):
    canvas = CanvasTransform.fit(ViewBox(0, 0, 200, 100), 100)  # 100 x 50 px, 0.5 px per unit
    inside = Region(box=(100, 0, 200, 50)).pixels(canvas)
    assert inside.shape == (50, 100) and inside[:25, 50:].all() and not inside[:, :49].any() and not inside[26:].any()
    picture = np.zeros((100, 200), np.uint8)  # the mask spans the viewBox at any resolution
    picture[:50, 100:] = 255
    Image.fromarray(picture).save(tmp_path / "mask.png")
    from_mask = Region.parse(tmp_path / "mask.png").pixels(canvas)
    assert (from_mask == inside).mean() > 0.97
    with pytest.raises(InputError, match="outside the canvas"):
        Region(box=(300, 300, 400, 400)).pixels(canvas)
    (tmp_path / "bad.png").write_bytes(b"not a png")
    with pytest.raises(InputError, match="cannot read the region mask"):
        Region.parse(tmp_path / "bad.png").pixels(canvas)


@pytest.fixture(scope="module")
def pipeline():
    return SketchPipeline.from_names(preset="fast", iterations=40)


@pytest.mark.parametrize("box", [(170, 10, 250, 110), (5, 5, 110, 100)])
def test_the_new_ink_stays_inside_the_region(pipeline, box):
    result = pipeline(read_svg(HOUSE), PROMPT, region=box)
    assert result.report.region["box"] == list(box)
    assert result.report.region["inside_share"] >= 0.95
    x0, y0, x1, y1 = box
    for stroke in result.sketch.generated_strokes:
        points = stroke.points()
        assert (
            (points[:, 0] > x0 - 8) & (points[:, 0] < x1 + 8) & (points[:, 1] > y0 - 8) & (points[:, 1] < y1 + 8)
        ).all()


def test_a_region_covered_by_the_drawing_is_refused_before_any_work(pipeline):
    with pytest.raises(InputError, match="covered by the drawing's ink"):
        pipeline(read_svg(HOUSE), PROMPT, region=(57, 146, 59, 214))  # the house's left wall


def test_the_cli_takes_a_region_and_refuses_two(tmp_path):
    runner = CliRunner()
    out = tmp_path / "out.svg"
    args = ["complete", str(HOUSE), "-p", PROMPT, "-o", str(out), "--preset", "fast", "--iterations", "20", "-q"]
    done = runner.invoke(app, [*args, "--region", "170,10,250,110"])
    assert done.exit_code == 0, done.output
    both = runner.invoke(app, [*args, "--region", "1,1,9,9", "--region-mask", str(tmp_path / "m.png")])
    assert both.exit_code == 2 and "not both" in both.output
    outside = runner.invoke(app, [*args, "--region", "300,300,400,400"])
    assert outside.exit_code == 2 and "outside the canvas" in outside.output and "Traceback" not in outside.output


def test_the_eval_region_is_the_held_out_box_widened_by_a_share_of_the_canvas():
    from autosketch.eval.worker import heldout_box
    from autosketch.sketch import Sketch, Stroke

    heldout = Sketch(
        ViewBox(0, 0, 200, 100), (Stroke.from_polyline(np.array([(50.0, 20.0), (80.0, 60.0)]), width=2.0),)
    )
    assert heldout_box(heldout, 0.05) == pytest.approx((40.0, 10.0, 90.0, 70.0))
