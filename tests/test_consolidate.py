"""Consolidation: stage 1's soup of short, overlapping strokes becomes the few clean strokes
an artist would have drawn (``adjust.consolidate`` on ``geometry.centerline``).

Geometry is built by hand: the true curves are known, the soup is laid along them, and
what comes back is measured against them in widths of the soup's lines.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from autosketch import Sketch, Stroke, ViewBox
from autosketch.adjust.api import AdjustableSketch
from autosketch.adjust.consolidate import (
    MAX_SIDE,
    ConsolidatedStroke,
    Raster,
    consolidate_chains,
    consolidate_sketch,
    fit_line,
)
from autosketch.adjust.sandbox import run_adjustment
from autosketch.errors import AdjustmentError
from autosketch.geometry.bezier import cubic_points
from autosketch.style import StyleProfile

CANVAS = ViewBox(0.0, 0.0, 100.0, 100.0)
BOX = (CANVAS.x, CANVAS.y, CANVAS.width, CANVAS.height)
# The artist's line width, and stage 1's: a third of it, drawn faint and overlapping.
ARTIST = 1.5
SOUP_WIDTH = ARTIST / 3.0
SOUP_OPACITY = 0.6


# --- helpers -----------------------------------------------------------------------------


def circle(cx: float, cy: float, r: float):
    return lambda t: np.column_stack([cx + r * np.cos(2 * np.pi * t), cy + r * np.sin(2 * np.pi * t)])


def segment(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return lambda t: a + np.asarray(t, float)[:, None] * (b - a)


def truth(curve, count: int = 4000) -> np.ndarray:
    return curve(np.linspace(0.0, 1.0, count))


def soup(
    curve,
    *,
    closed: bool,
    rng,
    pieces: int = 40,
    cover: float = 2.5,
    width: float = SOUP_WIDTH,
    opacity: float = SOUP_OPACITY,
    jitter: float = 0.15,
) -> list[Stroke]:
    """Short strokes along ``curve`` (t in 0..1), each point covered about ``cover`` times,
    each piece shifted sideways and its points jittered by ``jitter`` widths."""
    span = cover / pieces
    out = []
    for k in range(pieces):
        if closed:
            t0 = k / pieces + rng.uniform(-0.3, 0.3) / pieces
        else:
            jitter_t = rng.uniform(-0.3, 0.3) / pieces if 0 < k < pieces - 1 else 0.0  # the ends stay put
            t0 = np.clip(k / (pieces - 1) * (1.0 - span) + jitter_t, 0.0, 1.0 - span)
        ts = np.linspace(t0, t0 + span, 7)
        points = curve(ts % 1.0 if closed else ts)
        tangent = np.gradient(points, axis=0)
        normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
        normal /= np.linalg.norm(normal, axis=1, keepdims=True)
        shift = rng.normal(0.0, jitter * width)
        points = points + shift * normal + rng.normal(0.0, 0.5 * jitter * width, points.shape)
        out.append(Stroke.from_polyline(points, width=width, opacity=opacity, origin="generated"))
    return out


def run(strokes: list[Stroke], artist_width: float | None = ARTIST, canvas=BOX) -> list[ConsolidatedStroke]:
    return consolidate_chains(
        [s.segments for s in strokes], [s.width for s in strokes], [s.opacity for s in strokes],
        [s.color for s in strokes], canvas, artist_width=artist_width,
    )  # fmt: skip


def points_of(stroke) -> np.ndarray:
    return cubic_points(stroke.segments, 256)  # dense: gaps between samples well under a pixel


def length(stroke) -> float:
    return float(np.linalg.norm(np.diff(points_of(stroke), axis=0), axis=1).sum())


def is_closed(stroke, tol: float = 1e-6) -> bool:
    p = points_of(stroke)
    return float(np.linalg.norm(p[0] - p[-1])) <= tol


def farthest(points: np.ndarray, reference: np.ndarray) -> float:
    """The largest distance from any of ``points`` to the polyline samples ``reference``."""
    return float(cKDTree(reference).query(points)[0].max())


def direction(points: np.ndarray) -> np.ndarray:
    """Unit principal direction of ``points``."""
    centred = points - points.mean(axis=0)
    return np.linalg.svd(centred, full_matrices=False)[2][0]


def polyline(*points, width: float = 2.0, opacity: float = 1.0) -> Stroke:
    return Stroke.from_polyline(np.array(points, float), width=width, opacity=opacity, origin="generated")


def sketch_of(generated: list[Stroke], inputs: list[Stroke] | None = None) -> Sketch:
    if inputs is None:
        inputs = [
            Stroke.from_polyline(np.array([[10.0, 10.0], [40.0, 12.0], [60.0, 8.0]]), width=ARTIST),
            Stroke.from_polyline(np.array([[10.0, 90.0], [50.0, 95.0]]), width=ARTIST),
        ]
    return Sketch(CANVAS, tuple(inputs)).with_generated(generated)


# --- what a user sees ---------------------------------------------------------------------

CIRCLE = circle(30.0, 40.0, 15.0)
LINE = segment((55.0, 80.0), (90.0, 30.0))


def test_a_soup_along_a_circle_and_a_line_becomes_one_closed_and_one_open_stroke():
    rng = np.random.default_rng(0)
    strokes = soup(CIRCLE, closed=True, rng=rng, pieces=40) + soup(LINE, closed=False, rng=rng, pieces=25)
    made = run(strokes)
    assert len(made) == 2
    assert sorted(is_closed(m) for m in made) == [False, True]
    ring = next(m for m in made if is_closed(m))
    line = next(m for m in made if not is_closed(m))
    for stroke, curve in ((ring, CIRCLE), (line, LINE)):
        drawn, true = points_of(stroke), truth(curve)
        assert farthest(drawn, true) <= 0.5 * SOUP_WIDTH  # nothing drawn off the true curve
        assert farthest(true, drawn) <= 0.5 * SOUP_WIDTH  # and all of the true curve drawn
        assert np.mean(cKDTree(drawn).query(true)[0]) <= 0.25 * SOUP_WIDTH
        # As thick as the soup's ink, not a hairline nor a smear.
        assert 0.5 * SOUP_WIDTH <= stroke.width <= 3.0 * SOUP_WIDTH
        assert stroke.opacity == pytest.approx(SOUP_OPACITY)
    # Far fewer segments than the soup had strokes.
    assert sum(len(m.segments) for m in made) < len(strokes)


def test_two_parallel_strokes_closer_than_a_width_become_one_line_between_them():
    width = 2.0
    strokes = [polyline((10, 50), (90, 50), width=width), polyline((12, 52.5), (88, 52.5), width=width)]
    made = run(strokes, artist_width=width)
    assert len(made) == 1
    drawn = points_of(made[0])
    middle = drawn[(drawn[:, 0] > 20) & (drawn[:, 0] < 80)]
    assert np.all(np.abs(middle[:, 1] - 51.25) <= 0.25 * width)
    # One line of the pair's thickness (2 + 2.5 apart): wider than either.
    assert made[0].width > width


def test_a_t_junction_keeps_the_bar_whole_and_the_stem_apart():
    width = 2.0
    bar, stem = segment((10, 50), (90, 50)), segment((50, 50), (50, 90))
    strokes = [polyline((10, 50), (90, 50), width=width), polyline((50, 50), (50, 90), width=width)]
    made = run(strokes, artist_width=width)
    assert len(made) == 2
    along = [abs(direction(points_of(m))[0]) for m in made]
    bar_stroke = made[int(np.argmax(along))]
    stem_stroke = made[int(np.argmin(along))]
    bar_points, stem_points = points_of(bar_stroke), points_of(stem_stroke)
    # The bar runs through the junction from end to end ...
    assert farthest(bar_points, truth(bar)) <= 0.5 * width
    assert farthest(truth(bar), bar_points) <= 0.5 * width
    # ... and the stem is the other stroke, reaching from the bar to its far end.
    assert farthest(stem_points, truth(stem)) <= 0.5 * width
    assert farthest(truth(stem)[truth(stem)[:, 1] > 50 + width], stem_points) <= 0.5 * width


def test_an_x_crossing_becomes_two_straight_strokes():
    width = 2.0
    first, second = segment((15, 15), (85, 85)), segment((15, 85), (85, 15))
    strokes = [polyline((15, 15), (85, 85), width=width), polyline((15, 85), (85, 15), width=width)]
    made = run(strokes, artist_width=width)
    assert len(made) == 2
    for m in made:
        drawn = points_of(m)
        true = min((truth(first), truth(second)), key=lambda t: farthest(drawn, t))
        assert farthest(drawn, true) <= 0.5 * width
        assert farthest(true, drawn) <= 0.5 * width
        assert len(m.segments) <= 2  # straight: one cubic (or two) through the crossing


def test_a_thick_v_corner_is_not_cut_short():
    width = 3.0
    apex = np.array([50.0, 85.0])
    left, right = segment((20, 20), apex), segment(apex, (80, 20))
    rng = np.random.default_rng(3)
    strokes = []
    for arm in (left, right):  # each arm: overlapping strokes, the last ones reaching the apex
        for t0 in np.linspace(0.0, 0.7, 6):
            points = arm(np.linspace(t0, t0 + 0.3, 5)) + rng.normal(0.0, 0.05 * width, (5, 2))
            strokes.append(Stroke.from_polyline(points, width=width, opacity=0.8, origin="generated"))
    strokes[5] = polyline(*left(np.array([0.7, 1.0])), width=width, opacity=0.8)
    strokes[6] = polyline(*right(np.array([0.0, 0.3])), width=width, opacity=0.8)
    made = run(strokes, artist_width=width)
    assert len(made) == 1
    drawn = points_of(made[0])
    assert float(np.min(np.linalg.norm(drawn - apex, axis=1))) <= 0.5 * width
    true = np.concatenate([truth(left), truth(right)])
    assert farthest(drawn, true) <= 0.5 * width
    assert farthest(true, drawn) <= 0.5 * width


def test_a_speck_goes_and_an_open_lines_ends_stay_where_they_were():
    width = 2.0
    start, end = np.array([20.0, 30.0]), np.array([80.0, 60.0])
    for speck in (((50.0, 80.0), (50.3, 80.1)), ((50.0, 80.0), (50.0, 80.0)), ((50.2, 80.1), (50.6, 80.3))):
        strokes = [
            polyline((20, 30), (45, 42.5), width=width),
            polyline((40, 40), (80, 60), width=width),
            polyline(*speck, width=width),  # a speck: a dab of ink about a width across
        ]
        made = run(strokes, artist_width=width)
        assert len(made) == 1
        drawn = points_of(made[0])
        assert np.all(drawn[:, 1] < 70)  # nothing of the speck
        ends = sorted([drawn[0], drawn[-1]], key=lambda p: p[0])
        assert np.linalg.norm(ends[0] - start) <= 0.5 * width
        assert np.linalg.norm(ends[1] - end) <= 0.5 * width


def test_no_dab_of_ink_one_width_across_survives_wherever_it_lies():
    rng = np.random.default_rng(0)
    dabs = []
    for gx in range(8):  # 40 zero-length strokes, well apart, each at its own sub-pixel offset
        for gy in range(5):
            at = np.array([10.0 + 10.0 * gx, 55.0 + 9.0 * gy]) + rng.uniform(0.0, 1.0, 2)
            dabs.append(polyline(at, at, width=2.0))
    made = run([*dabs, polyline((20, 30), (80, 40), width=2.0)], artist_width=2.0)
    assert len(made) == 1


def blob(centre, radius: float, width: float, seed: int = 5, chords: int = 30) -> list[Stroke]:
    """A disc of ink ``radius`` in radius scribbled with strokes ``width`` wide: chords
    across it and rings inside it."""
    rng = np.random.default_rng(seed)
    centre, inner = np.asarray(centre, float), radius - 0.5 * width
    strokes = []
    for _ in range(chords):
        a, b = rng.uniform(0, 2 * np.pi, 2)
        p, q = centre + inner * np.array([np.cos(a), np.sin(a)]), centre + inner * np.array([np.cos(b), np.sin(b)])
        strokes.append(polyline(p, q, width=width, opacity=0.8))
    for r in np.arange(inner, 0.0, -0.8 * width):
        strokes.append(polyline(*circle(*centre, r)(np.linspace(0.0, 1.0, 40)), width=width, opacity=0.8))
    return strokes


def test_a_filled_blob_becomes_its_outline():
    centre, radius = np.array([50.0, 50.0]), 5.0
    made = run(blob(centre, radius, 1.5), artist_width=0.4)  # much thicker than the artist's lines
    assert len(made) == 1 and is_closed(made[0])
    distance = np.linalg.norm(points_of(made[0]) - centre, axis=1)
    # An outline inside the blob's edge, within about a line of it: not a scribble through its middle.
    assert distance.min() >= radius - 3 * 0.4 and distance.max() <= radius
    assert made[0].width <= 2 * 0.4
    # A blob no thicker than AREA_WIDTHS of its own lines is not an area when no artist's
    # width is given (it is a line of its own thickness, or a dot): no outline of it.
    small = blob(centre, 1.8, 1.5)
    assert not any(is_closed(m) and length(m) > m.width for m in run(small, artist_width=None))
    outline = run(small, artist_width=0.4)
    assert len(outline) == 1 and is_closed(outline[0])


def test_a_filled_dot_a_few_widths_across_stays():
    centre = np.array([50.0, 50.0])
    for radius in (1.0, 1.5, 2.0):  # two to six soup widths across, under three artist widths
        made = run(blob(centre, radius, SOUP_WIDTH, chords=20), artist_width=ARTIST)
        assert made, f"a filled dot {2 * radius:g} across vanished"
        assert farthest(np.concatenate([points_of(m) for m in made]), centre[None]) <= radius


def test_consolidate_sketch_keeps_every_input_stroke_the_identical_object_in_place():
    rng = np.random.default_rng(1)
    inputs = [
        Stroke.from_polyline(np.array([[5.0, 5.0], [20.0, 5.0]]), width=ARTIST),
        Stroke.from_polyline(np.array([[5.0, 95.0], [20.0, 95.0]]), width=ARTIST),
    ]
    generated = soup(LINE, closed=False, rng=rng, pieces=20)
    sketch = Sketch(CANVAS, (inputs[0], *generated[:10], inputs[1], *generated[10:]))
    done = consolidate_sketch(sketch)
    assert done.strokes[0] is inputs[0]
    assert len(done.input_strokes) == 2
    assert all(a is b for a, b in zip(done.input_strokes, sketch.input_strokes))
    new = done.generated_strokes
    assert len(new) == 1 and new[0] is not generated[0]
    # The consolidated strokes take the first new stroke's place: before the second input.
    assert done.strokes[1] is new[0] and done.strokes[2] is inputs[1] and len(done.strokes) == 3
    assert farthest(new[0].points(), truth(LINE)) <= 0.5 * SOUP_WIDTH
    # No new strokes: the very same sketch.
    plain = Sketch(CANVAS, tuple(inputs))
    assert consolidate_sketch(plain) is plain


# A 45-degree line that skeletonize alone thins to a dot (see the 45-degree test below),
# moved by a whole number of pixels: in the sandbox, thinning takes over for it.
DIAGONAL = segment((9.01182081, 50.95661963), (9.01182081 + 20 * math.sqrt(2), 50.95661963 + 20 * math.sqrt(2)))


def _api_sketch() -> Sketch:
    rng = np.random.default_rng(2)
    soups = soup(CIRCLE, closed=True, rng=rng, pieces=30) + soup(LINE, closed=False, rng=rng, pieces=20)
    return sketch_of([*soups, polyline(*DIAGONAL(np.array([0.0, 1.0])), width=SOUP_WIDTH)])


def _assert_consolidated(strokes) -> None:
    assert len(strokes) == 3
    for curve in (CIRCLE, LINE, DIAGONAL):
        true = truth(curve)
        drawn = cubic_points(min(strokes, key=lambda s: farthest(cubic_points(s.segments, 64), true)).segments, 256)
        assert farthest(drawn, true) <= 0.5 * SOUP_WIDTH and farthest(true, drawn) <= 0.5 * SOUP_WIDTH


def test_the_stroke_api_consolidates_in_the_sandbox():
    sketch = _api_sketch()
    profile = StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()
    outcome = run_adjustment("def adjust_sketch(sketch):\n    sketch.consolidate()\n", sketch, profile)
    assert outcome.error is None, outcome.error
    new = outcome.sketch.generated_strokes
    assert len(new) < len(sketch.generated_strokes)
    _assert_consolidated(new)
    assert all(s.origin == "generated" for s in new)
    assert outcome.sketch.input_strokes == sketch.input_strokes
    assert all(a is b for a, b in zip(outcome.sketch.input_strokes, sketch.input_strokes))


def test_the_stroke_api_consolidates_without_the_sandbox():
    sketch = _api_sketch()
    profile = StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()
    adjustable = AdjustableSketch.from_sketch(sketch, profile)
    before = adjustable.new_strokes()
    made = adjustable.consolidate()
    assert adjustable.new_strokes() == made
    assert all(s not in made for s in before)
    with pytest.raises(AdjustmentError):
        before[0].translate(1.0, 0.0)  # the old strokes are gone
    _assert_consolidated(adjustable.to_strokes())
    assert len(adjustable.input_strokes()) == len(sketch.input_strokes)
    assert AdjustableSketch.from_sketch(sketch_of([]), profile).consolidate() == []


# --- robustness ---------------------------------------------------------------------------


def test_nothing_to_consolidate():
    assert run([]) == []
    assert run([], artist_width=None) == []


def test_a_dot_does_not_break_it():
    dot = Stroke(np.full((1, 4, 2), 50.0), width=2.0, origin="generated")
    assert run([dot]) == []  # a dot is a speck
    made = run([dot, polyline((10, 20), (90, 20))], artist_width=2.0)
    assert len(made) == 1


def test_strokes_partly_outside_the_canvas():
    width = 2.0
    made = run(
        [polyline((-30, 50), (50, 50), width=width), polyline((50, 50), (50, 150), width=width)], artist_width=width
    )
    assert 1 <= len(made) <= 2
    drawn = np.concatenate([points_of(m) for m in made])
    assert np.all((drawn >= 0.0) & (drawn <= 100.0))  # what is drawn lies on the canvas
    pixel = Raster.fit(BOX, width).pixel
    # The part on the canvas is all there, up to the canvas's edge (less half a line).
    inside = np.concatenate([truth(segment((0, 50), (50, 50))), truth(segment((50, 50), (50, 100)))])
    assert farthest(inside, drawn) <= 0.5 * width + pixel
    # Wholly outside: nothing.
    assert run([polyline((-50, -50), (-10, -20))]) == []


def test_a_huge_canvas_with_a_hairline_is_capped():
    side, width = 1.0e5, 0.01
    canvas = (0.0, 0.0, side, side)
    raster = Raster.fit(canvas, width)
    assert raster.width == MAX_SIDE and raster.height == MAX_SIDE
    pixel = raster.pixel  # about ten thousand line widths
    lines = [
        segment((0.1 * side, 0.9 * side), (0.9 * side, 0.9 * side)),
        segment((0.1 * side, 0.1 * side), (0.8 * side, 0.6 * side)),
    ]
    made = run(
        [polyline(*line(np.array([0.0, 1.0])), width=width) for line in lines], artist_width=width, canvas=canvas
    )
    assert len(made) == 2  # not lost, nor broken up, on a picture far too coarse for them
    for line in lines:
        true = truth(line)
        drawn = points_of(min(made, key=lambda m: farthest(points_of(m), true)))
        assert farthest(drawn, true) <= 2 * pixel and farthest(true, drawn) <= 2 * pixel
    for m in made:
        assert 0.5 * width <= m.width <= 2 * width  # as wide as drawn, not a pixel wide


def test_a_thin_line_on_a_large_canvas_stays_whole_and_as_wide_as_drawn():
    # 1000 units across, stage 1's lines half a unit wide (a third of the artist's 1.5):
    # the picture is capped at MAX_SIDE pixels, about two pixels per line width.
    side, width = 1000.0, 0.5
    canvas = (0.0, 0.0, side, side)
    line = segment((100, 150), (900, 700))
    made = run(
        soup(line, closed=False, rng=np.random.default_rng(0), pieces=30, width=width),
        artist_width=3 * width,
        canvas=canvas,
    )
    assert len(made) == 1  # one line, not a dashed one
    drawn, true = points_of(made[0]), truth(line)
    pixel = Raster.fit(canvas, width).pixel
    assert farthest(drawn, true) <= 2 * pixel and farthest(true, drawn) <= 2 * pixel
    assert 0.5 * width <= made[0].width <= 1.5 * width


@pytest.mark.parametrize(
    ("width", "start"),
    [
        (0.5, (34.01182081, 50.95661963)),
        (1.3, (31.88119251, 52.10460697)),
        (0.7, (34.27613487, 54.30641748)),
        (1.3, (31.56523929, 52.88349858)),
    ],
)
def test_a_line_at_45_degrees_does_not_vanish(width, start):
    # skimage's skeletonize thins these bands of ink to a dot, or to half their length
    # (scikit-image issue #6321): found among random offsets, kept as they were found.
    start = np.array(start)
    end = start + 40.0 * np.array([1.0, 1.0]) / math.sqrt(2.0)
    made = run([polyline(start, end, width=width)], artist_width=width)
    assert len(made) == 1
    drawn, true = points_of(made[0]), truth(segment(start, end))
    assert farthest(true, drawn) <= 0.5 * width and farthest(drawn, true) <= 0.5 * width


def test_a_single_straight_stroke_comes_back_as_one_stroke_along_it():
    width = 2.0
    start, end = np.array([15.0, 25.0]), np.array([85.0, 70.0])
    made = run([polyline(start, end, width=width, opacity=0.7)], artist_width=width)
    assert len(made) == 1
    m = made[0]
    drawn = points_of(m)
    assert farthest(drawn, truth(segment(start, end))) <= 0.25 * width
    ends = sorted([drawn[0], drawn[-1]], key=lambda p: p[0])
    assert np.linalg.norm(ends[0] - start) <= 0.5 * width
    assert np.linalg.norm(ends[1] - end) <= 0.5 * width
    assert m.width == pytest.approx(width, rel=0.25)
    assert m.opacity == pytest.approx(0.7)
    assert m.source == 0


def test_fit_line_drops_specks_and_keeps_a_square_s_corners():
    assert fit_line(np.array([[0.0, 0.0], [0.5, 0.0]]), False, 1.0, 0.1) is None
    square = np.array([[0.0, 0.0], [20.0, 0.0], [20.0, 20.0], [0.0, 20.0], [0.0, 0.0]])
    chain = fit_line(square, True, 1.0, 0.1)
    drawn = cubic_points(chain, 32)
    for corner in square[:4]:
        assert float(np.min(np.linalg.norm(drawn - corner, axis=1))) <= 0.25
    assert math.isclose(float(np.linalg.norm(drawn[0] - drawn[-1])), 0.0, abs_tol=1e-9)


# --- each object at its own scale (issue 29) ----------------------------------------------


def _stick_figure(cx: float, top: float, height: float, width: float, rng) -> dict[str, tuple]:
    """A stick figure ``height`` tall: head ring, body, arms, legs: {part: (curve, closed)}."""
    r = 0.12 * height
    hip, shoulder = top + 0.65 * height, top + 0.35 * height
    return {
        "head": (circle(cx, top + r, r), True),
        "body": (segment((cx, top + 2 * r), (cx, hip)), False),
        "arms": (segment((cx - 0.3 * height, shoulder), (cx + 0.3 * height, shoulder)), False),
        "left leg": (segment((cx, hip), (cx - 0.22 * height, top + height)), False),
        "right leg": (segment((cx, hip), (cx + 0.22 * height, top + height)), False),
    }


def test_a_small_figure_and_a_faint_thin_line_beside_a_big_object_stay_issue_29():
    # A big ring and a ground line drawn in the artist's width; beside them a stick figure
    # eight artist widths tall drawn in thinner strokes, and a faint thin line. Judged by
    # the big object's lines, the figure's head closed into a blob and the faint line was
    # not ink; judged at its own scale each keeps every part.
    rng = np.random.default_rng(0)
    big = soup(circle(35, 50, 25), closed=True, rng=rng, pieces=60, width=ARTIST, opacity=0.8)
    big += soup(segment((10, 85), (60, 85)), closed=False, rng=rng, pieces=20, width=ARTIST, opacity=0.8)
    figure_width, thin_width = 0.6, 0.4
    figure = _stick_figure(82.0, 20.0, 8 * ARTIST * 1.2, figure_width, rng)
    strokes = list(big)
    for curve, closed in figure.values():
        strokes += soup(curve, closed=closed, rng=rng, pieces=10 if closed else 5, width=figure_width, opacity=0.8)
    thin = segment((70, 70), (95, 90))
    strokes += soup(thin, closed=False, rng=rng, pieces=10, width=thin_width, opacity=0.3, cover=1.5)
    made = run(strokes)
    drawn = np.concatenate([points_of(m) for m in made])
    for part, (curve, _) in {**figure, "thin line": (thin, False)}.items():
        assert farthest(truth(curve), drawn) <= figure_width, f"the {part} is lost"
    head_curve = figure["head"][0]
    head = [m for m in made if farthest(points_of(m), truth(head_curve)) <= figure_width]
    assert len(head) == 1 and is_closed(head[0]), "the head is a ring, not a blob"
    assert len(made) <= 8  # still consolidated: the ring, the ground, the figure's lines, the thin line
