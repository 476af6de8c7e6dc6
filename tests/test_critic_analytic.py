"""The analytic critic: describes, finds differences, writes programs the sandbox runs,
and moves new strokes the way the input's style goes (the bench's style variants)."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from autosketch import Sketch, Stroke, ViewBox, read_svg
from autosketch.adjust import ops
from autosketch.adjust.guard import ShapeGuard
from autosketch.adjust.loop import Stage2Config, StopReason, adjust_style, critique_request
from autosketch.adjust.sandbox import run_adjustment
from autosketch.adjust.validate import validate_source
from autosketch.critic.analytic import AnalyticCritic
from autosketch.critic.base import StyleRequest
from autosketch.eval.register import guide_shift
from autosketch.guide import make_guide
from autosketch.measure.stats import DISTANCE_FLOORS, style_stats
from autosketch.pipeline import SketchPipeline, preset
from autosketch.style import StyleProfile
from bench_cases import fixture_case, needs_shared, shared_case


def _thick_copies(sketch, factor=3.0, opacity=0.6):
    """Generated strokes: the input's strokes shifted, thicker and fainter (a stage-1-like result)."""
    return sketch.with_generated(
        [Stroke(s.segments + 40.0, width=s.width * factor, opacity=opacity) for s in sketch.input_strokes]
    )


def test_describes_the_input_and_finds_the_differences():
    sketch = read_svg(fixture_case("qd_cat") / "partial.svg")
    critic = AnalyticCritic()
    text = critic.describe_style(StyleRequest(sketch, b"", "a cat"))
    assert "px" in text and "black" in text
    request = critique_request(_thick_copies(sketch), "a cat", Stage2Config(), 1, ())
    found = {d.property for d in critic.find_differences(request)}
    assert {"width", "opacity"} <= found
    code = critic.write_adjustment(request, critic.find_differences(request))
    validate_source(code)  # the sandbox's validator accepts what the critic writes
    assert [step["step"] for step in critic.transcript][-1] == "write_adjustment"


@pytest.mark.parametrize("case", ["qd_cat", "om_car"])
def test_its_program_maps_width_and_opacity_onto_the_inputs_in_the_sandbox(case):
    sketch = _thick_copies(read_svg(fixture_case(case) / "partial.svg"))
    profile = StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()
    done, _ = _run_program(sketch)
    new = done.generated_strokes
    assert np.median([s.width for s in new]) == pytest.approx(profile["width"], rel=0.05)
    assert np.median([s.opacity for s in new]) == pytest.approx(profile["opacity"], rel=0.05)
    assert done.input_strokes == sketch.input_strokes


@pytest.mark.parametrize("case", ["qd_cat", "om_car"])
def test_the_loop_stops_when_nothing_changes_and_keeps_input_strokes(case):
    sketch = _thick_copies(read_svg(fixture_case(case) / "partial.svg"))
    result = adjust_style(sketch, AnalyticCritic(), f"a {case[3:]}", Stage2Config(max_rounds=4))
    assert result.stopped in (StopReason.NO_DIFFERENCES, StopReason.UNCHANGED)
    assert len(result.rounds) < 4
    assert result.sketch.input_strokes == sketch.input_strokes
    assert all(s is t for s, t in zip(result.sketch.input_strokes, sketch.input_strokes))


VARIANTS = ("thick", "thin", "faint", "jittery", "straight", "curvy")


def _complete(partial_svg, guide_png, plain_svg=None, seed=0):
    """Completed with the case's guide, moved onto the input where a variant is drawn elsewhere."""
    sketch = read_svg(partial_svg)
    shift = guide_shift(read_svg(plain_svg), sketch) if plain_svg is not None else (0.0, 0.0)
    config = dataclasses.replace(preset("fast").with_overrides(iterations=60), seed=seed)
    pipeline = SketchPipeline(make_guide("image", path=guide_png, shift=shift), config, critic=AnalyticCritic())
    result = pipeline(sketch, "complete the sketch")
    return sketch, result.sketch


def _stats(strokes, sketch):
    return style_stats(list(strokes), sketch.viewbox.diagonal)


# Which style statistic each variant changes in the input. When the variant's input moves
# that statistic by more than INPUT_MOVED (either way), the new strokes must move it the
# same way; where the input barely moves (the cat's eyes already wobble, a house of
# straight lines has no corners to sharpen) there is nothing to follow.
MOVES = {"faint": "darkness", "jittery": "wobble", "straight": "cornerness", "curvy": "cornerness"}
INPUT_MOVED = 1.3
# ... and the new strokes must move by more than this factor, unless they are already
# within the statistic's noise floor (``DISTANCE_FLOORS``) of the variant input's value.
NEW_MOVED = 1.1


def follow_table(case):
    """Per variant: (input ratio, new-stroke ratio) of its statistic against the plain run,
    and the new strokes' median width against the variant input's."""
    folder = shared_case(case)
    plain_input, plain = _complete(folder / "partial.svg", folder / "guide.png")
    plain_in, plain_new = _stats(plain_input.input_strokes, plain_input), _stats(plain.generated_strokes, plain)
    rows = {}
    for name in VARIANTS:
        variant_input, done = _complete(
            folder / "variants" / f"partial_{name}.svg", folder / "guide.png", folder / "partial.svg"
        )
        width_ratio = np.median([s.width for s in done.generated_strokes]) / np.median(
            [s.width for s in variant_input.input_strokes]
        )
        row = {"width_ratio": float(width_ratio)}
        if name in MOVES:
            key = MOVES[name]
            eps = 1e-3
            row["input_ratio"] = (getattr(_stats(variant_input.input_strokes, variant_input), key) + eps) / (
                getattr(plain_in, key) + eps
            )
            row["new_ratio"] = (getattr(_stats(done.generated_strokes, done), key) + eps) / (
                getattr(plain_new, key) + eps
            )
            row["new"] = getattr(_stats(done.generated_strokes, done), key)
            row["input"] = getattr(_stats(variant_input.input_strokes, variant_input), key)
            row["floor"] = DISTANCE_FLOORS[key]
        rows[name] = row
    return rows


@pytest.fixture(scope="module")
def follow_tables():
    """``follow_tables(case)``: the case's ``follow_table``, computed once for this module's
    tests (seven completions each) and dropped after them."""
    tables = {}

    def table(case):
        if case not in tables:
            tables[case] = follow_table(case)
        return tables[case]

    return table


@pytest.mark.slow
@pytest.mark.bench
@needs_shared
@pytest.mark.parametrize("case", ["qd_bicycle", "qd_house"])
def test_new_strokes_take_the_width_of_every_variant(follow_tables, case):
    for name, row in follow_tables(case).items():
        assert row["width_ratio"] == pytest.approx(1.0, abs=0.2), (name, row)


def _follows(row):
    """The new strokes moved the way the input did, or are already at the variant input's value."""
    moved = max(row["input_ratio"], 1 / row["input_ratio"]) > INPUT_MOVED
    same_way = row["new_ratio"] > NEW_MOVED if row["input_ratio"] > 1 else row["new_ratio"] < 1 / NEW_MOVED
    return (not moved) or same_way or abs(row["new"] - row["input"]) <= row["floor"]


@pytest.mark.slow
@pytest.mark.bench
@needs_shared
@pytest.mark.parametrize("variant", ["faint", "curvy", "jittery"])
def test_new_strokes_follow_faint_curvy_and_jittery_inputs(follow_tables, variant):
    row = follow_tables("qd_bicycle")[variant]
    assert _follows(row), row


# One completion's median cornerness is mostly its seed's: the median of a few strokes of
# which some have corners, a spread larger than the move a straight variant makes in its
# input. So the straight check compares means over seeds. It runs on the cat: its missing
# strokes (back, belly, legs, tail) bend, and straightening gives the artist's own held-out
# strokes corners too (bench/score.py's variant_svg on heldout.svg moves their median
# cornerness by about +0.2). The bicycle's missing strokes are straight lines (frame,
# handlebars): the same straightening moves the artist's own by 0.00, so no faithful
# completion follows it there.
SEEDS = (0, 1, 2, 3)


def _seed_mean_cornerness(folder, partial_svg):
    values = []
    for seed in SEEDS:
        _, done = _complete(partial_svg, folder / "guide.png", folder / "partial.svg", seed=seed)
        values.append(_stats(done.generated_strokes, done).cornerness)
    return float(np.mean(values))


@pytest.mark.slow
@pytest.mark.bench
@needs_shared
def test_new_strokes_follow_straight_inputs_over_seeds():
    # Once a known limitation (the cat's gently bent new lines turned too little to count as
    # corners); it holds since stage 2 consolidates and guards each new object at its own
    # scale (adjust.objects).
    folder = shared_case("qd_cat")
    plain, straight = read_svg(folder / "partial.svg"), read_svg(folder / "variants" / "partial_straight.svg")
    input_move = _stats(straight.strokes, straight).cornerness - _stats(plain.strokes, plain).cornerness
    new_move = _seed_mean_cornerness(folder, folder / "variants" / "partial_straight.svg") - _seed_mean_cornerness(
        folder, folder / "partial.svg"
    )
    floor = DISTANCE_FLOORS["cornerness"]
    assert input_move > floor
    assert new_move > floor, (input_move, new_move)


def _polyline(points, width=2.0):
    return Stroke.from_polyline(np.asarray(points, dtype=float), width=width)


def _run_program(sketch):
    critic = AnalyticCritic()
    request = critique_request(sketch, "lines", Stage2Config(), 1, ())
    code = critic.write_adjustment(request, critic.find_differences(request))
    profile = StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()
    outcome = run_adjustment(code, sketch, profile)
    assert outcome.error is None, outcome.error
    return outcome.sketch, StyleProfile.measure(outcome.sketch.generated_strokes, sketch.viewbox)


def _line_input(tremble=0.0):
    """Input strokes: long horizontal lines across a 200 x 200 canvas, steady or trembling."""
    rng = np.random.default_rng(0)
    xs = np.arange(10.0, 190.0, 1.0)
    lines = [_polyline(np.c_[xs, y + tremble * rng.normal(size=xs.size)]) for y in (20.0, 40.0, 60.0)]
    return Sketch(viewbox=ViewBox(0.0, 0.0, 200.0, 200.0), strokes=tuple(lines))


def test_its_program_is_the_restyle_module_and_only_restyles():
    from autosketch.critic import restyle_program

    plain = _line_input()
    rng = np.random.default_rng(1)
    xs = np.arange(20.0, 180.0, 1.0)
    shaky = _polyline(np.c_[xs, 150 + 0.8 * rng.normal(size=xs.size)], width=5.0)
    hairpin = _polyline([(20, 100), (150, 100), (30, 103)], width=5.0)  # out and nearly straight back
    speck = _polyline([(100, 180), (101, 180)], width=5.0)
    sketch = plain.with_generated([shaky, hairpin, speck])
    request = critique_request(sketch, "lines", Stage2Config(), 1, ())
    code = AnalyticCritic().write_adjustment(request, AnalyticCritic().find_differences(request))
    assert code.startswith(Path(restyle_program.__file__).read_text())  # the module's own text
    done, _ = _run_program(sketch)
    # Nothing is chained, cut or dropped (consolidation's job): every stroke is restyled.
    assert len(done.generated_strokes) == 3
    assert {s.width for s in done.generated_strokes} == {2.0}
    steady = StyleProfile.measure([s for s in done.generated_strokes if s.bbox()[1] > 120], sketch.viewbox)
    before = StyleProfile.measure([shaky], sketch.viewbox)
    assert steady.summary()["tremor"] < before.summary()["tremor"] / 3
    assert done.input_strokes == sketch.input_strokes


def test_later_rounds_only_map_width_opacity_and_colour():
    from autosketch.critic.analytic import STEP_ORDER, plan_steps
    from autosketch.critic.base import Difference

    differences = [Difference("cornerness", "new strokes are rounder"), Difference("width", "thicker")]
    assert plan_steps(differences, 1) == STEP_ORDER
    assert plan_steps(differences, 2) == ("width",)
    assert plan_steps([Difference("darkness", "fainter"), Difference("color", "redder")], 3) == ("opacity", "color")


def test_its_program_steadies_a_shaky_stroke_without_rounding_off_its_shape():
    sketch = _line_input()  # steady straight lines: no tremor, no corners; diagonal 283
    rng = np.random.default_rng(2)
    notch = np.array([(20.0, 130.0), (110.0, 130.0), (40.0, 160.0), (130.0, 185.0)])  # a deep, sharp notch
    drawn = np.concatenate(
        [np.linspace(a, b, 60, endpoint=False) for a, b in zip(notch[:-1], notch[1:])] + [notch[-1:]]
    )
    drawn[1:-1] += rng.normal(0.0, 0.6, drawn[1:-1].shape)
    shaky = _polyline(drawn)
    done, new = _run_program(sketch.with_generated([shaky]))
    (steady,) = done.generated_strokes
    ink = steady.resample(0.25)
    # The tremor is gone, but every part of the shape stays within the smoothing's drift
    # (1 % of the diagonal) of where it was drawn: the notch is not rounded off.
    assert new.summary()["tremor"] < StyleProfile.measure([shaky], sketch.viewbox).summary()["tremor"] / 3
    for corner in notch[1:3]:
        assert np.min(np.linalg.norm(ink - corner, axis=1)) < 0.012 * sketch.viewbox.diagonal, corner


def test_its_program_gives_steady_new_strokes_a_trembling_inputs_tremor():
    curve = _polyline(np.c_[np.linspace(20, 180, 200), 120 + 30 * np.sin(np.linspace(0, np.pi, 200))])
    sketch = _line_input(tremble=0.35).with_generated([curve])
    reference = StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()["tremor"]
    assert reference > 0.025  # a trembling input by the critic's own rule
    _, new = _run_program(sketch)
    assert new.summary()["tremor"] == pytest.approx(reference, rel=0.35)


def test_its_program_keeps_a_round_new_stroke_round_beside_an_angular_input():
    # An artist who draws squares sharp still draws a wheel round: simplifying a circle to
    # the squares' cornerness drew a polygon (a small wheel came out a diamond).
    squares = [_polyline([(x, 20), (x + 30, 20), (x + 30, 50), (x, 50), (x, 20)]) for x in (10.0, 60.0, 110.0)]
    angular = Sketch(viewbox=ViewBox(0.0, 0.0, 200.0, 200.0), strokes=tuple(squares))
    assert StyleProfile.measure(angular.input_strokes, angular.viewbox).summary()["cornerness"] > 0.6
    t = np.linspace(0, 2 * np.pi, 200)
    circle = _polyline(np.c_[100 + 30 * np.cos(t), 130 + 30 * np.sin(t)])
    arc = _polyline(np.c_[100 + 20 * np.cos(t[:80]), 60 + 20 * np.sin(t[:80])])  # a smile: 144 degrees
    bent = _polyline([(20.0, 150.0), (40.0, 190.0), (60.0, 150.0)])  # a sharp V still takes corners
    oval = _polyline(np.c_[40 + 25 * np.cos(t), 150 + 20 * np.sin(t)])  # a hand's ring: 5:4
    _, new = _run_program(angular.with_generated([circle, arc, oval]))
    assert new.summary()["cornerness"] < 0.1
    # A hook's round bend under a straight shaft (an umbrella's handle) stays round beside
    # angular open lines, while a bent line takes their corners.
    ells = [_polyline([(x, 20.0), (x, 60.0), (x + 30, 60.0)]) for x in (10.0, 60.0, 110.0)]
    open_angular = Sketch(viewbox=ViewBox(0.0, 0.0, 200.0, 200.0), strokes=tuple(ells))
    bend = np.linspace(np.pi, 0.0, 60)
    hook = _polyline(np.r_[np.c_[np.full(40, 150.0), np.linspace(100.0, 160.0, 40)],
                           np.c_[158 + 8 * np.cos(bend), 160 + 8 * np.sin(bend)]])  # fmt: skip
    _, kept = _run_program(open_angular.with_generated([hook]))
    assert kept.summary()["cornerness"] < 0.1
    # So does a shackle's crown, the half of it between its two straight legs.
    crown = np.linspace(np.pi, 2 * np.pi, 80)
    shackle = _polyline(np.r_[np.c_[np.full(30, 120.0), np.linspace(160.0, 130.0, 30)],
                              np.c_[145 + 25 * np.cos(crown), 130 + 25 * np.sin(crown)],
                              np.c_[np.full(30, 170.0), np.linspace(130.0, 160.0, 30)]])  # fmt: skip
    _, kept = _run_program(open_angular.with_generated([shackle]))
    assert kept.summary()["cornerness"] < 0.1
    # A ring that is not one circle (a rounded square) is sharpened as before.
    rounded = _polyline(np.c_[160 + 20 * np.sign(np.cos(t)) * np.abs(np.cos(t)) ** 0.3,
                              150 + 20 * np.sign(np.sin(t)) * np.abs(np.sin(t)) ** 0.3])  # fmt: skip
    before = StyleProfile.measure([rounded, bent], angular.viewbox).summary()["cornerness"]
    _, sharpened = _run_program(angular.with_generated([rounded, bent]))
    assert sharpened.summary()["cornerness"] > before + 0.1


def test_its_program_rounds_the_corners_of_new_strokes_where_the_input_draws_none():
    # Smooth input waves; a new zigzag and an L, whose corners the bench counts: rounded
    # until it counts none, each line within the guard's 1 % of where it was.
    t = np.linspace(0.0, 2.0 * np.pi, 200)
    waves = [_polyline(np.c_[np.linspace(20, 180, 200), y + 8 * np.sin(t)]) for y in (20.0, 50.0)]
    sketch = Sketch(viewbox=ViewBox(0.0, 0.0, 200.0, 200.0), strokes=tuple(waves))
    assert StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()["cornerness"] < 0.05
    ell = _polyline([(30.0, 100.0), (30.0, 170.0), (90.0, 170.0)])
    zigzag = _polyline([(110.0, 100.0), (130.0, 120.0), (150.0, 100.0), (170.0, 120.0)])  # right angles
    assert StyleProfile.measure([ell, zigzag], sketch.viewbox).summary()["cornerness"] > 0.9
    done, new = _run_program(sketch.with_generated([ell, zigzag]))
    assert new.summary()["cornerness"] < 0.05
    guard = ShapeGuard(sketch.with_generated([ell, zigzag]))
    for before, after in zip((ell, zigzag), done.generated_strokes):
        gap = ops.deviation(before.points(), after.points())
        assert max(gap, ops.deviation(after.points(), before.points())) <= guard.tolerance


def test_its_program_carries_an_end_that_stops_just_short_of_an_input_line_on_to_touch_it():
    sketch = _line_input()  # lines at y = 20, 40, 60, 2 wide; diagonal 283: reach 0.0175 * 283 + 2 = 7.0
    post = _polyline([(100.0, 64.5), (100.0, 140.0)])  # heads up at the y = 60 line, 4.5 short
    beside = _polyline([(30.0, 64.5), (90.0, 64.5)])  # as close, but running along it
    far = _polyline([(150.0, 75.0), (150.0, 140.0)])  # heads at it from 15 away
    done, _ = _run_program(sketch.with_generated([post, beside, far]))
    ends = sorted((s.segments[0, 0].tolist(), s.segments[-1, 3].tolist()) for s in done.generated_strokes)
    assert len(ends) == 3
    (beside_start, beside_end), (post_start, post_end), (far_start, far_end) = ends
    assert post_start == pytest.approx([100.0, 60.0], abs=1.0) and post_end == pytest.approx([100.0, 140.0])
    assert (beside_start, beside_end) == (pytest.approx([30.0, 64.5]), pytest.approx([90.0, 64.5]))
    assert (far_start, far_end) == (pytest.approx([150.0, 75.0]), pytest.approx([150.0, 140.0]))
    assert done.input_strokes == sketch.input_strokes
