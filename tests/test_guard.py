"""The shape guard: whatever a critic's program does, stage 2 keeps stage 1's content.

A wrong program (moving every stroke, deleting everything, smoothing corners away,
returning NaN or far-off coordinates) is rolled back stroke by stroke; the report says
so; the input strokes stay the identical objects; the completion still draws what
stage 1 drew.
"""

from __future__ import annotations

import numpy as np
import pytest

from autosketch import Sketch, Stroke, ViewBox
from autosketch.adjust.api import AdjustableSketch, assemble, derived_strokes
from autosketch.adjust.guard import ShapeGuard
from autosketch.adjust.loop import Stage2Config, adjust_style
from autosketch.critic.base import Difference
from autosketch.errors import InputError

CANVAS = ViewBox(0.0, 0.0, 200.0, 200.0)  # diagonal 283: the guard's 1 % is 2.83 units


def _line(points, width=2.0, origin="generated"):
    return Stroke.from_polyline(np.asarray(points, dtype=float), width=width, origin=origin)


def _sketch() -> Sketch:
    """Two input lines and three new strokes: a long line, an L and a short tick."""
    given = [_line([(10, 10), (190, 10)], origin="input"), _line([(10, 190), (190, 190)], origin="input")]
    new = [
        _line(np.c_[np.linspace(20, 180, 81), np.full(81, 60.0)]),
        _line([(40, 100), (40, 160), (120, 160)]),
        _line([(150, 120), (170, 120)]),
    ]
    return Sketch(CANVAS, tuple(given)).with_generated(new)


def _run(sketch: Sketch, body: str, guard: ShapeGuard | None = None):
    """Run ``body`` (the inside of adjust_sketch) on the host and check the result."""
    adjustable = AdjustableSketch.from_sketch(sketch, {"width": 2.0})
    namespace: dict = {}
    exec("def adjust_sketch(sketch):\n" + "".join(f"    {line}\n" for line in body.splitlines()), namespace)
    namespace["adjust_sketch"](adjustable)
    guard = guard or ShapeGuard(sketch)
    groups, record = guard.check(sketch, derived_strokes(sketch, adjustable.result()))
    return assemble(sketch, groups), record


def test_a_program_that_moves_every_stroke_is_rolled_back_stroke_by_stroke():
    sketch = _sketch()
    done, record = _run(sketch, "for s in sketch.new_strokes():\n    s.translate(15, 0)\n    s.width = 3.0")
    assert [r["reason"] for r in record["rolled_back"]] == ["moved"] * 3
    assert all(r["distance"] > record["tolerance"] for r in record["rolled_back"])
    for before, after in zip(sketch.generated_strokes, done.generated_strokes):
        assert np.array_equal(before.segments, after.segments)  # the shape came back ...
        assert after.width == 3.0  # ... drawn in the style the program gave it
    assert all(a is b for a, b in zip(done.input_strokes, sketch.input_strokes))


def test_a_small_move_within_the_tolerance_and_a_style_change_stay():
    sketch = _sketch()
    # 1.0 is within every object's tolerance: the canvas's 2.83 for the long line and the L,
    # the short tick's own 1.25 (a sixteenth of its 20 units).
    done, record = _run(sketch, "for s in sketch.new_strokes():\n    s.translate(1.0, 0)\n    s.opacity = 0.5")
    assert record["rolled_back"] == []
    assert [s.opacity for s in done.generated_strokes] == [0.5] * 3
    assert done.generated_strokes[0].segments[0, 0, 0] == pytest.approx(21.0)


def test_an_end_carried_on_until_its_ink_touches_an_input_line_stays():
    # Input line y = 10, 2 wide; a new post 2 wide whose end stops short of it. Carried on
    # straight to the line's centre, the bridge's worst sample is (gap - a width) / 2 from
    # both the old end and the input's ink, its ink to the input's ink: within the 2.83 of
    # the tolerance at a gap of 7.2 (2.6), not at 9 (3.5).
    for gap, kept in ((7.2, True), (9.0, False)):
        start = 10.0 + gap
        sketch = Sketch(CANVAS, (_line([(10, 10), (190, 10)], origin="input"),)).with_generated(
            [_line([(100.0, start), (100.0, 100.0)])]
        )
        done, record = _run(
            sketch,
            "stroke = sketch.new_strokes()[0]\n"
            f"stroke.points = [(100.0, 10.0), (100.0, 10.0), (100.0, {start}), (100.0, {start})]"
            " + stroke.points[1:]",
        )
        assert bool(done.generated_strokes[0].segments[0, 0, 1] == pytest.approx(10.0)) is kept, record
        assert bool(record["rolled_back"]) is not kept


def test_one_bad_stroke_is_rolled_back_and_the_others_keep_their_changes():
    sketch = _sketch()
    done, record = _run(sketch, "strokes = sketch.new_strokes()\nstrokes[1].translate(0, -30)\nstrokes[0].width = 4.0")
    assert [(r["stroke"], r["reason"]) for r in record["rolled_back"]] == [(1, "moved")]
    assert done.generated_strokes[0].width == 4.0
    assert np.array_equal(done.generated_strokes[1].segments, sketch.generated_strokes[1].segments)


def test_smoothing_a_corner_away_is_a_move_not_a_deletion():
    sketch = _sketch()
    # The L's corner at (40, 160) cut 20 units short: the line is still there, elsewhere.
    done, record = _run(sketch, "s = sketch.new_strokes()[1]\ns.points = [(40, 100), (40, 140), (60, 160), (120, 160)]")
    assert [(r["stroke"], r["reason"]) for r in record["rolled_back"]] == [(1, "moved")]
    assert record["deleted"] == []
    assert np.array_equal(done.generated_strokes[1].segments, sketch.generated_strokes[1].segments)


def test_trimming_an_end_is_a_deletion_within_its_objects_budget():
    sketch = _sketch()
    done, record = _run(sketch, "first, rest = sketch.new_strokes()[0].split(0.1)\nfirst.remove()")
    assert record["rolled_back"] == []
    assert {d["stroke"] for d in record["deleted"]} == {0}
    total = sum(s.length() for s in sketch.generated_strokes)
    # What is lost: the 16 units cut, less the stretch still within the tolerance of the rest.
    assert record["deleted_share"] == pytest.approx((16.0 - record["tolerance"]) / total, rel=0.05)
    assert len(done.generated_strokes) == 3


def test_a_small_object_is_never_deleted_whole_issue_29():
    # The tick is 12 % of the new ink: within the drawing's 25 %, but all of its own.
    sketch = _sketch()
    done, record = _run(sketch, "sketch.new_strokes()[2].remove()")
    assert [(r["stroke"], r["reason"]) for r in record["rolled_back"]] == [(2, "deleted too much")]
    assert record["deleted"] == []
    assert np.array_equal(done.generated_strokes[2].segments, sketch.generated_strokes[2].segments)


def test_a_program_that_deletes_everything_keeps_three_quarters_of_the_ink():
    sketch = _sketch()
    done, record = _run(sketch, "for s in sketch.new_strokes():\n    s.remove()")
    kept = sum(s.length() for s in done.generated_strokes) / sum(s.length() for s in sketch.generated_strokes)
    assert kept >= 0.75
    assert any(r["reason"] == "deleted too much" for r in record["rolled_back"])
    assert record["deleted_share"] <= 0.25 + 1e-9
    # The budget is for the whole loop: once spent, a later round may delete nothing.
    guard = ShapeGuard(sketch)
    _run(sketch, "for s in sketch.new_strokes():\n    s.remove()", guard)
    after, second = _run(done, "for s in sketch.new_strokes():\n    s.remove()", guard)
    assert second["deleted"] == [] and len(after.generated_strokes) == len(done.generated_strokes)


def test_a_stroke_merged_into_a_rolled_back_one_comes_back_too():
    sketch = _sketch()
    done, record = _run(sketch, "a, b, c = sketch.new_strokes()\nsketch.merge(a, c)\na.translate(0, 20)")
    reasons = sorted(r["reason"] for r in record["rolled_back"])
    assert reasons == ["merged into a rolled-back stroke", "moved"]
    assert len(done.generated_strokes) == 3


def test_a_small_ring_is_judged_at_its_own_scale_issue_29():
    # A ring 5 across, 1 wide, beside the long line: squashed flat it moves 2.5, within the
    # canvas's 2.83, but far past its own tolerance (half its line width): a blob, rolled back.
    ring = np.c_[100 + 2.5 * np.cos(np.linspace(0, 2 * np.pi, 33)), 130 + 2.5 * np.sin(np.linspace(0, 2 * np.pi, 33))]
    sketch = Sketch(CANVAS, _sketch().input_strokes).with_generated(
        [_line(np.c_[np.linspace(20, 180, 81), np.full(81, 60.0)]), _line(ring, width=1.0)]
    )
    done, record = _run(
        sketch, "s = sketch.new_strokes()[1]\ns.points = [(97.5, 130), (99, 130), (101, 130), (102.5, 130)]"
    )
    assert [(r["stroke"], r["reason"]) for r in record["rolled_back"]] == [(1, "moved")]
    assert np.array_equal(done.generated_strokes[1].segments, sketch.generated_strokes[1].segments)


def test_the_guard_checks_its_settings():
    with pytest.raises(InputError, match="tolerance_frac"):
        ShapeGuard(_sketch(), tolerance_frac=0.0)
    with pytest.raises(InputError):
        Stage2Config(max_deleted_share=1.5)


class _ScriptedCritic:
    """A critic that always finds a difference and answers one fixed program (a test double)."""

    name = "scripted"

    def __init__(self, code: str) -> None:
        self.code = code
        self.transcript: list = []

    def describe_style(self, request) -> str:
        return "thin lines"

    def find_differences(self, request) -> list[Difference]:
        return [Difference("width", "the new strokes are wrong")]

    def write_adjustment(self, request, differences) -> str:
        return self.code


HOSTILE = {
    "moves everything": "def adjust_sketch(sketch):\n    for s in sketch.new_strokes():\n        s.translate(40, 40)\n",
    "deletes everything": "def adjust_sketch(sketch):\n    for s in sketch.new_strokes():\n        s.remove()\n",
    "returns NaN": "def adjust_sketch(sketch):\n    for s in sketch.new_strokes():\n        s.points = [(float('nan'), 0.0)] * 4\n",
    "goes far off": "def adjust_sketch(sketch):\n    for s in sketch.new_strokes():\n        s.translate(1e9, 0)\n",
    "scribbles far": "def adjust_sketch(sketch):\n    for s in sketch.new_strokes():\n        s.points = [(0, 0), (400, 0), (0, 400), (399, 399)]\n",
}


@pytest.mark.parametrize("what", sorted(HOSTILE))
def test_no_critic_however_wrong_wrecks_the_content(what):
    sketch = _sketch()
    result = adjust_style(
        sketch, _ScriptedCritic(HOSTILE[what]), "lines", Stage2Config(max_rounds=3, consolidate=False)
    )
    assert all(a is b for a, b in zip(result.sketch.input_strokes, sketch.input_strokes))
    before = sum(s.length() for s in sketch.generated_strokes)
    after = sum(s.length() for s in result.sketch.generated_strokes)
    assert after >= 0.75 * before
    new_ink = np.concatenate([s.resample(1.0) for s in result.sketch.generated_strokes])
    old_ink = np.concatenate([s.resample(1.0) for s in sketch.generated_strokes])
    gaps = np.min(np.linalg.norm(new_ink[:, None] - old_ink[None], axis=2), axis=1)
    assert gaps.max() <= 0.01 * CANVAS.diagonal + 1e-6  # nothing drawn away from stage 1's lines
    rounds = result.rounds
    said = [r.get("error") or r.get("guard", {}).get("rolled_back") for r in rounds]
    assert all(said), rounds  # every round's report says what was refused or rolled back
