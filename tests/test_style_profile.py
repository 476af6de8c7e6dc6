"""Style profiles: measurement on known geometry, the bench's style variants, comparison,
description, and ``autosketch style``."""

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from autosketch import InputError, Stroke, ViewBox, read_svg, svg_text
from autosketch.cli import EXIT_USER_ERROR, app
from autosketch.measure.ink import INK_STEP_FRAC, stroke_ink
from autosketch.style import StyleProfile, color_name, compare_profiles, describe_profile
from autosketch.style.profile import stroke_shape
from bench_cases import case_params

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "house.svg"
# The copied cases in the fast lane, every shared case in the bench lane.
bench_cases = pytest.mark.parametrize("case", case_params("variants"))
runner = CliRunner()
KAPPA = 0.5522847498  # cubic control distance of a quarter circle, per unit radius


def _profile(path: Path) -> StyleProfile:
    sketch = read_svg(path)
    return StyleProfile.measure(sketch.input_strokes, sketch.viewbox)


def _variant(case: Path, kind: str) -> StyleProfile:
    return _profile(case / "variants" / f"partial_{kind}.svg")


def _by_property(reference, other):
    return {d.property: d for d in compare_profiles(reference, other)}


def _circle(cx, cy, r, **attributes) -> Stroke:
    """A closed circle of four cubic quarter arcs."""
    segments = []
    for k in range(4):
        a0, a1 = k * np.pi / 2, (k + 1) * np.pi / 2
        p0 = np.array([np.cos(a0), np.sin(a0)])
        p3 = np.array([np.cos(a1), np.sin(a1)])
        p1 = p0 + KAPPA * np.array([-np.sin(a0), np.cos(a0)])
        p2 = p3 - KAPPA * np.array([-np.sin(a1), np.cos(a1)])
        segments.append(np.array([p0, p1, p2, p3]) * r + (cx, cy))
    return Stroke(np.array(segments), **attributes)


# ----- known geometry --------------------------------------------------------------


def test_a_straight_line_has_no_curvature_wobble_or_corners():
    profile = StyleProfile.measure([Stroke.from_polyline(np.array([[10.0, 50], [90, 50]]))], ViewBox(0, 0, 100, 100))
    summary = profile.summary()
    assert summary["curvature"] == pytest.approx(0.0, abs=1e-9)
    assert summary["wobble"] == pytest.approx(0.0, abs=1e-9)
    assert summary["cornerness"] == 0.0
    assert summary["length"] == pytest.approx(80.0)
    assert summary["length_rel"] == pytest.approx(80.0 / np.hypot(100, 100))


@pytest.mark.parametrize("radius", [20.0, 50.0, 80.0])
def test_a_circle_of_radius_r_has_curvature_diag_over_r(radius):
    viewbox = ViewBox(0, 0, 200, 200)
    profile = StyleProfile.measure([_circle(100, 100, radius)], viewbox)
    assert profile.summary()["curvature"] == pytest.approx(viewbox.diagonal / radius, rel=0.02)
    assert profile.summary()["cornerness"] == 0.0


def test_a_zigzag_turns_at_corners_and_a_circle_does_not():
    viewbox = ViewBox(0, 0, 200, 200)
    xs = np.arange(11) * 15.0 + 20
    zigzag = Stroke.from_polyline(np.c_[xs, 100 + 13.0 * (np.arange(11) % 2)])  # 120 degree turns
    both = StyleProfile.measure([zigzag, _circle(100, 100, 50)], viewbox)
    zig, round_ = both.values("cornerness")
    assert zig > 0.8 and round_ == 0.0
    assert both.values("curvature")[0] > both.values("curvature")[1]


def test_widths_lengths_and_colours_are_per_stroke_and_scale_free_versions_agree():
    viewbox = ViewBox(0, 0, 300, 400)  # diagonal 500
    strokes = [
        Stroke.from_polyline(np.array([[0.0, 0], [100, 0]]), width=2.0, color=(1.0, 0.0, 0.0)),
        Stroke.from_polyline(np.array([[0.0, 10], [50, 10]]), width=4.0, opacity=0.5),
    ]
    profile = StyleProfile.measure(strokes, viewbox)
    np.testing.assert_allclose(profile.values("width"), [2.0, 4.0])
    np.testing.assert_allclose(profile.values("width_rel"), [2.0 / 500, 4.0 / 500])
    np.testing.assert_allclose(profile.values("length_rel"), [100.0 / 500, 50.0 / 500])
    np.testing.assert_allclose(profile.values("darkness"), [0.0, 0.5])  # red has HSV value 1
    assert profile.values("color").shape == (2, 3)
    np.testing.assert_allclose(profile.quantiles("width", [0.0, 0.5, 1.0]), [2.0, 3.0, 4.0])
    summary = profile.summary()
    assert summary["width_px"] == pytest.approx(3.0 * 512 / 400)
    assert summary["stroke_count"] == 2 and summary["ink_length"] == pytest.approx(150.0)


def test_dots_are_left_out_and_indices_say_which_strokes_were_measured():
    dot = Stroke(np.zeros((1, 4, 2)) + 5.0)
    line = Stroke.from_polyline(np.array([[0.0, 0], [10, 10]]))
    profile = StyleProfile.measure([dot, line, dot, line], ViewBox(0, 0, 20, 20))
    assert profile.indices.tolist() == [1, 3]
    assert profile.stroke_count == 2


@pytest.mark.parametrize("strokes", [[], [Stroke(np.zeros((1, 4, 2)))]], ids=["empty", "only-dots"])
def test_nothing_to_measure_is_a_clear_input_error(strokes):
    with pytest.raises(InputError, match="style profile"):
        StyleProfile.measure(strokes, ViewBox(0, 0, 10, 10))


def test_unknown_property_and_bad_quantile_levels_are_input_errors():
    profile = StyleProfile.measure([_circle(50, 50, 20)], ViewBox(0, 0, 100, 100))
    with pytest.raises(InputError, match="thickness"):
        profile.values("thickness")
    with pytest.raises(InputError, match="quantile"):
        profile.quantiles("width", [1.5])


def test_the_summary_is_plain_json_with_the_documented_keys():
    sketch = read_svg(EXAMPLE)
    summary = StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()
    expected = {
        "width", "width_q25", "width_q75", "width_rel", "width_px", "opacity", "opacity_q25", "opacity_q75",
        "darkness", "darkness_q25", "darkness_q75", "color", "length", "length_q25", "length_q75", "length_rel",
        "curvature", "curvature_q25", "curvature_q75", "wobble", "wobble_q25", "wobble_q75", "tremor",
        "tremor_q25", "tremor_q75", "cornerness",
        "cornerness_q25", "cornerness_q75", "stroke_count", "ink_length", "ink_length_rel", "density", "detail",
        "segments", "bbox", "diag",
    }  # fmt: skip
    assert set(summary) == expected
    assert json.loads(json.dumps(summary, allow_nan=False)) == summary


# ----- comparison and description ----------------------------------------------------


def test_identical_profiles_differ_in_nothing():
    sketch = read_svg(EXAMPLE)
    a = StyleProfile.measure(sketch.input_strokes, sketch.viewbox)
    b = StyleProfile.measure(list(sketch.input_strokes), sketch.viewbox)
    differences = compare_profiles(a, b)
    assert {d.property for d in differences} >= {"width", "opacity", "color", "curvature", "wobble", "density"}
    assert not any(d.significant for d in differences)
    assert all(d.direction == "same" and d.severity == 0.0 for d in differences)


def test_a_thicker_fainter_copy_is_described_in_one_sentence_per_property():
    sketch = read_svg(EXAMPLE)
    a = StyleProfile.measure(sketch.input_strokes, sketch.viewbox)
    b = StyleProfile.measure([s.replace(width=s.width * 3, opacity=0.5) for s in sketch.input_strokes], sketch.viewbox)
    differences = compare_profiles(a, b)
    assert [d.property for d in differences if d.significant] == ["width", "opacity", "darkness"]  # by severity
    width = differences[0]
    assert width.ratio == pytest.approx(3.0, rel=0.02) and width.direction == "higher"
    assert width.description.startswith("new strokes are 3x thicker than the input's (")
    assert differences[0].severity > differences[1].severity > 0
    assert all(0.0 <= d.severity <= 1.0 for d in differences)


def test_another_hue_of_the_same_lightness_is_a_different_colour():
    viewbox = ViewBox(0, 0, 100, 100)
    red, blue = (StyleProfile.measure([_circle(50, 50, 30, color=c)], viewbox) for c in [(1, 0, 0), (0, 0, 1)])
    colour = _by_property(red, blue)["color"]
    assert (colour.direction, colour.significant, colour.ratio) == ("different", True, None)
    assert colour.description == "new strokes are blue (#0000ff), the input's are red (#ff0000)"


def test_description_of_a_thin_black_sketch():
    # Canvas 512 wide: widths in user units are pixels of a 512 px render.
    profile = StyleProfile.measure([_circle(256, 256, 150, width=1.5)], ViewBox(0, 0, 512, 512))
    assert describe_profile(profile) == (
        "thin uniform 1.5 px black lines, fully opaque, smooth and gently curved, sparse, minimal detail"
    )


def test_description_of_a_thick_faint_grey_sketch():
    strokes = [_circle(256, 256, 150, width=12, color=(0.5, 0.5, 0.5), opacity=0.3)]
    description = describe_profile(StyleProfile.measure(strokes, ViewBox(0, 0, 512, 512)))
    assert description == "thick uniform 12 px grey lines, faint, smooth and gently curved, sparse, minimal detail"


def test_colour_names():
    assert [color_name(c) for c in [(0, 0, 0), (0.33, 0.33, 0.33), (0.6, 0.6, 0.6), (1, 0, 0), (0, 0, 0.4)]] == [
        "black", "dark grey", "grey", "red", "dark blue",
    ]  # fmt: skip


# ----- the bench's style variants --------------------------------------------------


def _as_sampled(path: Path) -> StyleProfile:
    """The profile of a file's strokes redrawn as the bench's variants draw them: each the
    polyline of its ink samples (``measure.ink.stroke_ink``), coordinates to 2 decimals."""
    sketch = read_svg(path)
    step = INK_STEP_FRAC * sketch.viewbox.diagonal
    strokes = [
        Stroke.from_polyline(np.round(stroke_ink(s, step), 2), width=s.width, opacity=s.opacity, color=s.color)
        for s in sketch.input_strokes
        if s.length() > 0.0
    ]
    return StyleProfile.measure(strokes, sketch.viewbox)


@bench_cases
@pytest.mark.parametrize("kind, ratio, tolerance", [("thick", 2.0, 0.05), ("thin", 0.4, 0.02)])
def test_thick_and_thin_variants_change_the_width_and_nothing_else(case, kind, ratio, tolerance):
    partial = _profile(case / "partial.svg")
    differences = _by_property(partial, _variant(case, kind))
    assert differences["width"].ratio == pytest.approx(ratio, abs=tolerance)
    # Every variant redraws each stroke through its ink samples, which cuts a corner by up
    # to half a sample step: a turn not far above SHARP_TURN becomes two below it. Where
    # that alone moves a statistic (om_car's two short bent polylines: median cornerness
    # 0.35 -> 0.08, as the reference measures too), the variant moves it as well.
    sampled = _as_sampled(case / "partial.svg")
    resampling = [p for p, d in _by_property(partial, sampled).items() if d.significant]
    assert [p for p, d in differences.items() if d.significant and p not in resampling] == ["width"]
    assert [p for p, d in _by_property(sampled, _variant(case, kind)).items() if d.significant] == ["width"]


@bench_cases
def test_faint_variant_is_less_opaque_and_described_as_faint(case):
    partial, faint = _profile(case / "partial.svg"), _variant(case, "faint")
    differences = _by_property(partial, faint)
    assert differences["opacity"].direction == "lower" and differences["opacity"].significant
    assert differences["darkness"].direction == "lower"
    assert differences["color"].significant and differences["color"].direction == "higher"  # #555: lighter
    assert "#555555" in differences["color"].description
    assert "fully opaque" in describe_profile(partial)
    assert any(word in describe_profile(faint) for word in ("faint", "semi-transparent"))


@bench_cases
def test_jittery_variant_wobbles_more_and_is_described_as_jittery(case):
    partial, jittery = _profile(case / "partial.svg"), _variant(case, "jittery")
    assert jittery.summary()["wobble"] > partial.summary()["wobble"]
    assert jittery.summary()["tremor"] > partial.summary()["tremor"]
    assert "jittery" in describe_profile(jittery)


@bench_cases
def test_straight_variant_bends_less_and_is_no_less_cornered(case):
    partial, straight = _profile(case / "partial.svg"), _variant(case, "straight")
    assert straight.summary()["curvature"] < partial.summary()["curvature"]
    # Mean over strokes: the median of a handful of strokes hides the change in some cases.
    assert np.nanmean(straight.values("cornerness")) >= np.nanmean(partial.values("cornerness")) - 1e-9


@bench_cases
def test_curvy_variant_is_smoother(case):
    partial, curvy = _profile(case / "partial.svg"), _variant(case, "curvy")
    assert curvy.summary()["cornerness"] <= partial.summary()["cornerness"]
    assert curvy.summary()["wobble"] < partial.summary()["wobble"] or partial.summary()["wobble"] == 0.0


# ----- autosketch style --------------------------------------------------------------


def _style(*args):
    return runner.invoke(app, ["style", *(str(a) for a in args)])


@bench_cases
def test_style_json_of_a_bench_partial(case):
    result = _style(case / "partial.svg", "--json")
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert out["input"]["stroke_count"] == len(read_svg(case / "partial.svg").input_strokes)
    assert "generated" not in out and out["differences"] == []
    assert out["description"].endswith("detail")


def _completed(tmp_path, source=EXAMPLE, factor=2.0):
    sketch = read_svg(source)
    thicker = [s.replace(width=s.width * factor) for s in sketch.input_strokes]
    path = tmp_path / "completed.svg"
    path.write_text(svg_text(sketch.with_generated(thicker)))
    return path


def test_style_json_of_a_completed_file_compares_the_new_strokes(tmp_path):
    result = _style(_completed(tmp_path), "--json")
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert out["generated"]["width"] == pytest.approx(2 * out["input"]["width"])
    first = out["differences"][0]
    assert (first["property"], first["direction"], first["significant"]) == ("width", "higher", True)
    assert "2x thicker" in first["description"]
    assert [d["property"] for d in out["differences"] if d["significant"]] == ["width"]
    assert out["description"] and out["generated_description"]


def test_style_table_shows_both_sets_and_the_differences(tmp_path):
    result = _style(_completed(tmp_path))
    assert result.exit_code == 0, result.output
    assert "generated" in result.stdout and "2x thicker" in result.stdout


@pytest.mark.parametrize("which", ["input", "generated", "all"])
def test_style_which_measures_one_set(tmp_path, which):
    out = json.loads(_style(_completed(tmp_path), "--json", "--which", which).stdout)
    assert which in out and out["differences"] == []
    sketch = read_svg(EXAMPLE)
    expected = {"input": 1, "generated": 1, "all": 2}[which] * len(sketch.input_strokes)
    assert out[which]["stroke_count"] == expected


@pytest.mark.parametrize(
    "args, message",
    [
        ([EXAMPLE, "--which", "new"], "--which"),
        ([EXAMPLE, "--which", "generated"], "no generated strokes"),
        (["missing.svg"], "missing.svg"),
    ],
)
def test_style_mistakes_give_one_line_and_exit_2(args, message):
    result = _style(*args)
    assert result.exit_code == EXIT_USER_ERROR, result.output
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0]


def test_a_stroke_of_no_length_has_no_shape_and_no_error():
    # Stage 2 can shrink a new stroke to a dot; measuring it must not fail the run.
    dot = Stroke.from_polyline(np.array([[10.0, 10.0], [10.0, 10.0]]), width=2.0)
    assert all(np.isnan(v) for v in stroke_shape(dot, 100.0))


def test_a_dot_drawn_as_several_coincident_curves_has_no_length_and_is_skipped():
    # an ink brush's dab: three cubic segments whose control points all coincide
    dot = Stroke(np.full((3, 4, 2), [191.99, 215.87]), width=2.6)
    assert dot.length() == 0.0
    line = Stroke(np.array([[[10.0, 10.0], [40.0, 10.0], [70.0, 10.0], [100.0, 10.0]]]), width=2.6)
    profile = StyleProfile.measure([line, dot], ViewBox(0.0, 0.0, 256.0, 256.0))
    assert list(profile.indices) == [0]  # the dot counts neither as ink nor as a stroke
