"""The doodle guide: a human doodle of the prompt's category fitted to the user's strokes."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from autosketch.errors import InputError
from autosketch.guide import guide_config
from autosketch.guide.base import GuideRequest
from autosketch.guide.doodle_fit import (
    PREFIX_STARTS,
    SCREEN_STEP,
    START_ANCHORS,
    START_SCALES,
    Fit,
    Ink,
    agreement,
    consensus,
    fit_doodles,
    pack,
    place_share,
    resample,
    resample_all,
    screen,
    similarity,
)
from autosketch.guide.doodles import load_library
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox

SIZE = 256


def test_the_bundled_library_has_the_quickdraw_categories():
    library = load_library()
    assert len(library) == 344 and sum(len(v) for v in library.values()) > 8000
    cat = library["cat"][0]
    assert cat.category == "cat" and all(s.shape[1] == 2 and s.min() >= 0 and s.max() <= 255 for s in cat.strokes)


def test_similarity_recovers_a_scale_rotation_and_shift():
    rng = np.random.default_rng(0)
    source = rng.uniform(0, 100, (40, 2))
    angle = 0.2
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    target = 1.7 * source @ rotation.T + (12.0, -5.0)
    scale, found, shift = similarity(source, target)
    assert scale == pytest.approx(1.7) and found == pytest.approx(rotation) and shift == pytest.approx((12.0, -5.0))


def _placed(strokes, scale=0.6, shift=(40.0, 30.0)):
    return [scale * s + shift for s in strokes]


def _ink(strokes):
    sketch = Sketch(ViewBox(0, 0, SIZE, SIZE), tuple(Stroke.from_polyline(s, width=2.0) for s in strokes))
    return Ink.from_mask((1.0 - render_sketch(sketch, SIZE).mean(axis=-1)) > 0.25)


def test_a_doodle_fits_the_part_of_itself_the_user_drew_and_its_other_strokes_are_new():
    doodles = load_library()["house"]
    n = max(range(len(doodles)), key=lambda k: len(doodles[k].strokes))
    drawn = len(doodles[n].strokes) // 2 + 1
    ink = _ink(_placed(doodles[n].strokes[:drawn]))
    fits = fit_doodles(pack([d.strokes for d in doodles]), ink, count=4)
    fit = next(f for f in fits if f.index == n)  # the doodle drawn from screens among the best
    assert fit.explained > 0.95 and fit.stray < 0.1
    assert all(fit.matched[:drawn]) and not all(fit.matched)
    truth = cKDTree(np.concatenate([resample(s, 0.5) for s in _placed(doodles[n].strokes)]))
    gaps = truth.query(np.concatenate(fit.strokes))[0]
    assert gaps.max() < 0.05 * SIZE  # the whole doodle lands about where it was drawn from


def test_prefix_boxes_are_the_boxes_of_each_doodles_first_strokes():
    doodles = load_library()["cat"][:8]
    packed = pack([d.strokes for d in doodles])
    for n, doodle in enumerate(doodles):
        points, stroke = resample_all(doodle.strokes, SCREEN_STEP)
        for k in range(PREFIX_STARTS):
            first = points[stroke <= min(k, len(doodle.strokes) - 1)]
            assert packed.prefix_low[n, k] == pytest.approx(first.min(axis=0))
            assert packed.prefix_high[n, k] == pytest.approx(first.max(axis=0))


def test_a_drawing_of_a_doodles_first_stroke_alone_is_fitted_at_that_strokes_scale():
    # The cat whose first stroke (its head, not a dot) is smallest against its whole box:
    # drawn alone, large, its box is nothing like the doodle's; the drawing-order start fits it.
    def head_share(doodle):
        head, whole = np.ptp(doodle.strokes[0], axis=0).max(), np.ptp(np.concatenate(doodle.strokes), axis=0).max()
        return head / whole

    doodles = [d for d in load_library()["cat"] if len(d.strokes) >= 3 and head_share(d) >= 0.2]
    doodle = min(doodles, key=head_share)
    assert head_share(doodle) < 0.3
    head = doodle.strokes[0]
    scale = 0.5 * SIZE / np.ptp(head, axis=0).max()
    shift = np.array([SIZE / 2, SIZE / 4]) - scale * head.mean(axis=0)
    fit = fit_doodles(pack([doodle.strokes]), _ink([scale * head + shift]), count=1)[0]
    assert fit.matched[0] and not any(fit.matched[1:]) and fit.explained > 0.9
    truth = cKDTree(resample(scale * head + shift, 0.5))
    assert truth.query(fit.strokes[0])[0].max() < 0.03 * SIZE


def test_the_screen_scores_every_doodle_at_every_start_pose_like_the_exact_score():
    doodles = load_library()["house"][:6]
    packed = pack([d.strokes for d in doodles])
    ink = _ink(_placed(doodles[0].strokes[:2]))
    scores, scales, shifts = screen(packed, ink)
    poses = len(START_SCALES) * len(START_ANCHORS) + PREFIX_STARTS
    assert scores.shape == scales.shape == (6, poses) and shifts.shape[-1] == 2
    assert np.all(scores <= 1.0) and np.all(scores >= -1.0)
    # At the pose the exact fit ends at, the screen's estimate is close to the exact score.
    exact = fit_doodles(packed, ink, count=1)[0]
    assert exact.index == 0 and scores[0].max() == pytest.approx(exact.score, abs=0.25)


def test_the_threaded_screen_equals_one_screen_of_every_doodle(monkeypatch):
    from autosketch.guide import doodle_fit

    doodles = [d for name in ("cat", "house", "tree") for d in load_library()[name]]
    packed = pack([d.strokes for d in doodles])
    ink = _ink(_placed(doodles[3].strokes[:2]))
    alone = doodle_fit.screen_part(packed, ink)
    monkeypatch.setattr(doodle_fit, "SCREEN_THREADS", 3)
    monkeypatch.setattr(doodle_fit, "THREADED_DOODLES", 10)  # three threads of about 25 doodles
    threaded = screen(packed, ink)
    assert all(np.array_equal(a, b) for a, b in zip(alone, threaded))
    part = packed.subset(24, 50)
    assert len(part) == 26 and part.strokes == packed.strokes[24:50]
    assert np.array_equal(doodle_fit.screen_part(part, ink)[0], alone[0][24:50])


def test_a_doodle_that_adds_nothing_screens_zero():
    doodle = load_library()["house"][0]
    ink = _ink(_placed(doodle.strokes))  # all of it drawn
    scores = screen(pack([doodle.strokes]), ink)[0]
    # The first start pose puts it back where it was drawn: every stroke matched, nothing added.
    assert START_SCALES[0] == 1.0 and START_ANCHORS[0] == (0.5, 0.5)
    assert scores[0, 0] == 0.0


def test_refine_keeps_the_start_that_adds_strokes_over_a_doodle_shrunk_onto_the_ink(monkeypatch):
    from autosketch.guide import doodle_fit

    doodle = load_library()["cat"][0]
    doodles, ink = pack([doodle.strokes]), _ink(_placed(doodle.strokes[:2]))
    count = len(doodle.strokes)
    shrunk = Fit(0, (), (True,) * count, 0.95, 0.0, 0.95)  # all of it on the ink: adds nothing
    adding = Fit(0, (), (True, True) + (False,) * (count - 2), 0.8, 0.1, 0.7)
    answers = iter([shrunk, adding])
    monkeypatch.setattr(doodle_fit, "_score", lambda *args: next(answers))
    screened = (np.array([[1.0, 0.9]]), np.ones((1, 2)), np.zeros((1, 2, 2)))
    assert doodle_fit.refine(doodles, ink, screened, [0]) == [adding]


def test_consensus_prefers_what_most_fits_add_over_one_odd_extra():
    def fit(index, new):
        drawn = np.array([(0.0, 0.0), (10.0, 0.0)])
        return Fit(index, (drawn, new), (True, False), 1.0, 0.0, 1.0)

    body = np.column_stack([np.linspace(0, 100, 30), np.full(30, 50.0)])
    whiskers = np.column_stack([np.linspace(0, 10, 5), np.full(5, -20.0)])
    fits = [fit(0, whiskers), fit(1, body), fit(2, body + 1.0), fit(3, body - 1.0)]
    order = consensus(fits, [1.0, 0.9, 0.9, 0.9], hit=5.0)
    assert sorted(order) == [0, 1, 2, 3] and order[0] in (1, 2, 3) and order[-1] == 0
    assert consensus(fits[:1], [1.0], hit=5.0) == [0]
    assert consensus(fits[:2], [1.0, 0.5], hit=5.0) == [0, 1]  # no agreement: the heavier first
    assert agreement(body, body + 1.0, hit=5.0) == 1.0 and agreement(body, whiskers, hit=5.0) == 0.0


def _request(strokes, prompt):
    sketch = Sketch(ViewBox(0, 0, SIZE, SIZE), tuple(Stroke.from_polyline(s, width=2.0) for s in strokes))
    render = render_sketch(sketch, SIZE)
    return GuideRequest(prompt, render, (1.0 - render.mean(axis=-1)) > 0.25)


def test_the_guide_draws_the_strokes_the_user_has_not_drawn(tmp_path):
    doodle = max(load_library()["house"], key=lambda d: len(d.strokes))
    drawn = _placed(doodle.strokes[: len(doodle.strokes) // 2 + 1])
    guide = guide_config("doodle", semantic=False).build()
    request = _request(drawn, "a house")
    result = guide.generate(request)
    assert result.details["category"] == "house" and result.details["mode"] == "completes the drawing"
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~request.input_mask
    assert new_ink.sum() > 50
    assert result.image.shape == request.input_render.shape and result.image.dtype == np.float32


@pytest.mark.parametrize(("prompt", "side"), [("the sun on the right", "right"), ("the sun on top", "above")])
def test_a_doodle_the_drawing_is_no_part_of_is_drawn_whole_beside_it(tmp_path, prompt, side):
    # A library of one sun (a ring); the drawing is a long line, which no ring explains.
    import json

    t = np.linspace(0, 2 * np.pi, 40)
    ring = [[[round(128 + 100 * np.cos(a)) for a in t], [round(128 + 100 * np.sin(a)) for a in t]]]
    library = tmp_path / "sun.ndjson"
    library.write_text(json.dumps({"word": "sun", "key_id": "1", "drawing": ring}) + "\n")
    guide = guide_config("doodle", library=library, semantic=False).build()
    request = _request([np.array([(20.0, 200.0), (120.0, 200.0)])], prompt)
    result = guide.generate(request)
    assert result.details["category"] == "sun" and result.details["mode"] == "drawn whole beside it"
    ys, xs = np.nonzero((result.image.mean(axis=-1) < 0.5) & ~request.input_mask)
    assert xs.mean() > 120 if side == "right" else ys.mean() < 200  # beside the line, on the named side


def test_place_share_is_the_mean_over_named_parts_of_the_new_ink_in_each_place():
    ink = np.array([(100.0, 100.0), (150.0, 150.0)])  # the drawing's box
    below = np.column_stack([np.linspace(110, 140, 10), np.full(10, 200.0)])
    size = (256, 256)

    def fit(new):
        return Fit(0, (ink, new), (True, False), 1.0, 0.0, 1.0)

    assert place_share(fit(below), ink, ["below"], size) == 1.0
    assert place_share(fit(below), ink, ["below", "next_to"], size) == 0.5  # legs below, but no tail beside
    assert place_share(fit(below), ink, ["in"], size) == 0.0
    assert place_share(fit(below + (0.0, -75.0)), ink, ["in"], size) == 1.0
    assert place_share(fit(below), ink, [], size) == 1.0  # no place named: every fit in place
    assert place_share(Fit(0, (ink,), (True,), 1.0, 0.0, 1.0), ink, ["below"], size) == 0.0  # adds nothing
    # New ink off the canvas is never drawn: legs below the canvas's bottom are in no place.
    assert place_share(fit(below + (0.0, 80.0)), ink, ["below"], size) == 0.0
    assert place_share(fit(below), ink, ["below"], (190, 256)) == 0.0


@pytest.mark.parametrize(
    ("prompt", "places"),
    [
        ("draw the cat's body, four legs and tail attached to the head", ["below", "below", "next_to"]),
        ("add a door and the ground line", ["in"]),  # a line is a mark, no part
        ("finish drawing the snowman", []),
        ("add a tree to the left of the house", []),  # a new whole, no part
    ],
)
def test_the_new_parts_places_come_from_the_prompt(prompt, places):
    from autosketch.guide.doodle import new_part_places

    assert new_part_places(prompt) == places


@pytest.mark.parametrize(
    ("prompt", "chosen"), [("draw the cat's body and legs", "body"), ("add the cat's eyes", "eyes")]
)
def test_the_guide_picks_the_doodle_that_adds_the_named_parts_where_they_go(tmp_path, prompt, chosen):
    # Two cats that explain the drawn head equally well: one adds a body below it, one eyes in it.
    import json

    def ring(cx, cy, r):
        t = np.linspace(0, 2 * np.pi, 40)
        return [[round(cx + r * np.cos(a)) for a in t], [round(cy + r * np.sin(a)) for a in t]]

    head = ring(128, 70, 45)
    body = [[90, 80, 80, 180, 180, 166], [110, 130, 230, 230, 130, 110]]
    cats = {"body": [head, body], "eyes": [head, ring(110, 60, 8), ring(146, 60, 8)]}
    library = tmp_path / "cats.ndjson"
    library.write_text("".join(json.dumps({"word": "cat", "key_id": k, "drawing": d}) + "\n" for k, d in cats.items()))
    guide = guide_config("doodle", library=library, semantic=False).build()
    t = np.linspace(0, 2 * np.pi, 60)
    drawn = np.column_stack([128 + 45 * np.cos(t), 70 + 45 * np.sin(t)])
    result = guide.generate(_request([drawn], prompt))
    details = result.details
    assert details["mode"] == "completes the drawing" and details["doodle"] == chosen
    # The report says how it was chosen and names the other cat as the runner-up.
    (other,) = details["runners_up"]
    assert other["doodle"] == ({"body", "eyes"} - {chosen}).pop() and other["weight"] < details["weight"]
    assert details["parts_in_place"] > 0.5 and details["explained"] > 0.9
    assert details["blended"] == []  # the other cat draws something else: not blended in


def test_a_second_drawing_of_the_same_completion_is_blended_in(tmp_path):
    # Two cats add about the same body below the drawn head, one of them a tail as well; a
    # third adds eyes. The guide draws both bodies and the tail, not the eyes.
    import json

    def ring(cx, cy, r):
        t = np.linspace(0, 2 * np.pi, 40)
        return [[round(cx + r * np.cos(a)) for a in t], [round(cy + r * np.sin(a)) for a in t]]

    head = ring(128, 70, 45)
    body = [[90, 80, 80, 180, 180, 166], [110, 130, 230, 230, 130, 110]]
    shifted = [[x + 4 for x in body[0]], [y + 3 for y in body[1]]]
    tail = [[184, 200, 215, 225], [200, 190, 175, 150]]
    cats = {
        "body": [head, body],
        "body+tail": [head, shifted, tail],
        "eyes": [head, ring(110, 60, 8), ring(146, 60, 8)],
    }
    library = tmp_path / "cats.ndjson"
    library.write_text("".join(json.dumps({"word": "cat", "key_id": k, "drawing": d}) + "\n" for k, d in cats.items()))
    guide = guide_config("doodle", library=library, semantic=False).build()
    t = np.linspace(0, 2 * np.pi, 60)
    request = _request([np.column_stack([128 + 45 * np.cos(t), 70 + 45 * np.sin(t)])], "draw the cat's body and legs")
    result = guide.generate(request)
    details = result.details
    assert {details["doodle"], details["blended"][0]["doodle"]} == {"body", "body+tail"}
    assert [r["doodle"] for r in details["runners_up"]] == ["eyes"]
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~request.input_mask
    assert new_ink[150:190, 205:230].any()  # the tail, which only the second drawing has
    assert not new_ink[52:68, 102:118].any()  # no eyes


def test_bad_settings_and_prompts_are_clear_errors(tmp_path):
    with pytest.raises(InputError, match="library"):
        guide_config("doodle", library=tmp_path / "missing.ndjson").build()
    guide = guide_config("doodle", semantic=False).build()
    with pytest.raises(InputError, match="no doodle category matches"):
        guide.generate(_request([np.array([(10.0, 10.0), (60.0, 60.0)])], "zxqv blorp"))


def test_categories_fetched_into_the_cache_replace_the_bundled_ones(tmp_path, monkeypatch):
    import json

    from autosketch.data import CACHE_ENV, quickdraw_folder

    monkeypatch.setenv(CACHE_ENV, str(tmp_path))
    folder = quickdraw_folder()
    folder.mkdir(parents=True, exist_ok=True)
    line = {"word": "sun", "key_id": "ring-1", "countrycode": "GB", "recognized": True, "timestamp": None,
            "drawing": [[[10, 200, 200, 10, 10], [10, 10, 200, 200, 10]]]}  # fmt: skip
    (folder / "sun.ndjson").write_text(json.dumps(line) + "\n")
    cached = guide_config("doodle", semantic=False).build().library
    assert [d.key_id for d in cached["sun"]] == ["ring-1"]
    assert len(cached["cat"]) == len(load_library()["cat"])  # the others stay bundled
    bundled = guide_config("doodle", semantic=False, use_cache=False).build().library
    assert [d.key_id for d in bundled["sun"]] == [d.key_id for d in load_library()["sun"]]


def test_the_doodle_benchmark_times_load_pack_and_match_of_a_stand_in_category(tmp_path, monkeypatch):
    from autosketch.bench.doodle import bench_doodle
    from autosketch.data import CACHE_ENV

    monkeypatch.setenv(CACHE_ENV, str(tmp_path))  # an empty cache: the stand-in is timed
    result = bench_doodle("house", count=40)
    assert result["doodles"] == 40 and result["source"] == "stand-in"
    assert result["total_s"] >= result["match_s"] > 0 and result["best_explained"] > 0.5
    with pytest.raises(InputError, match="not a category"):
        bench_doodle("nope")


def test_categories_come_from_the_prompt_not_its_style_description_nor_parts_of_named_wholes():
    guide = guide_config("doodle").build()
    prompt = "add the right wing and the antennae"
    styled = f"{prompt}, drawn in medium uniform 5.6 px black lines, fully opaque, smooth and gently curved"
    assert guide.categories(styled) == guide.categories(prompt)
    assert "butterfly" in [name for name, _ in guide.categories(prompt)]  # a part of the drawing says what it is
    snowman = [name for name, _ in guide.categories("give the snowman a hat, a face and stick arms")]
    assert snowman[0] == "snowman" and "face" not in snowman  # the snowman's face is no face doodle
    assert "line" not in [name for name, _ in guide.categories("add a door and the ground line")]  # a mark
    # A drawn part word when a whole is named is that whole's: the dog's head, no skull or hat.
    dog = [name for name, _ in guide.categories("give the dog a body and four legs below the head")]
    assert dog[0] == "dog" and not {"skull", "hat", "helmet", "face"} & set(dog)
    # The drawing a new part goes on has the part; it is not one: no wheel doodle over a bicycle.
    wheel = [name for name, _ in guide.categories("add the missing front wheel")]
    assert "wheel" not in wheel and {"bicycle", "motorbike"} & set(wheel)
    # A whole named by another word than its category's: a sofa is a couch.
    assert guide_config("doodle", semantic=False).build().named_categories("the sofa needs its legs") == ["couch"]


def test_a_cached_category_is_read_only_when_asked_for(tmp_path, monkeypatch):
    from autosketch.data import CACHE_ENV, quickdraw_folder

    monkeypatch.setenv(CACHE_ENV, str(tmp_path))
    folder = quickdraw_folder()
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "zebra.ndjson").write_text("not a drawing\n")  # broken, but not asked for
    guide = guide_config("doodle", semantic=False).build()
    assert len(guide.library["cat"]) == len(load_library()["cat"]) and "zebra" in guide.library
    with pytest.raises(InputError, match="zebra"):
        guide.library["zebra"]


def test_resampling_every_stroke_at_once_matches_resampling_each():
    from autosketch.guide.doodle_fit import resample_all

    strokes = [np.asarray(s, float) for d in load_library()["cat"][:5] for s in d.strokes]
    strokes += [np.array([[3.0, 4.0]]), np.array([[1.0, 1.0], [1.0, 1.0]])]  # a dot, a zero-length line
    points, owner = resample_all(strokes, 4.0)
    assert all(np.allclose(points[owner == k], resample(s, 4.0)) for k, s in enumerate(strokes))
