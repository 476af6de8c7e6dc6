"""Stage 2: consolidate, then find differences → write adjustment code → run it → guard,
until nothing changes.

First stage 1's soup of short overlapping strokes is consolidated into the clean strokes
an artist would have drawn (``adjust.consolidate``; both critics get its result). Then,
each round, the critic sees the intermediate sketch (input strokes blue, new strokes
black), its compacted SVG, the augmented prompt and the code skeleton; it lists the style
differences and completes the skeleton; the code runs in the sandbox and may change only
generated strokes. A round whose critic or code fails is recorded and, when a fallback
critic is given (the analytic one), that critic's program is run instead. After each
round the shape guard (``adjust.guard``) rolls back every stroke the program moved off
the drawn shape, and deletions past a share of the ink: stage 2 restyles, it never
redraws.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from autosketch.adjust.consolidate import consolidate_sketch
from autosketch.adjust.guard import ShapeGuard
from autosketch.adjust.payload import assemble
from autosketch.adjust.sandbox import run_adjustment
from autosketch.adjust.skeleton import SKELETON
from autosketch.critic.base import Critic, CritiqueRequest, Difference
from autosketch.critic.svgcompact import compact_svg
from autosketch.errors import AutosketchError, InputError
from autosketch.limits import MAX_STYLE_ROUNDS, check_range
from autosketch.raster.preview import encode_png, render_sketch
from autosketch.sketch import Sketch
from autosketch.style import StyleProfile

# The paper's critic view: input strokes in blue (rgb(51, 102, 178)), new strokes in black.
INPUT_BLUE = (51 / 255, 102 / 255, 178 / 255)
NEW_BLACK = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Stage2Config:
    """Every knob of the style-adjustment loop."""

    max_rounds: int = 3  # the paper repeats until the sketch stops changing; this caps it
    render_size: int = 512  # longer side (px) of the picture the critic sees
    max_svg_chars: int = 12_000  # beyond this the critic gets a per-stroke summary (token limits)
    time_limit_s: float = 10.0  # wall-clock limit of one adjustment program, process start included
    memory_limit_mb: int = 512  # address space the program may use on top of the sandbox's own
    settle: float = 0.03  # stop once no style measure of the new strokes moves by more than this share
    consolidate: bool = True  # redraw stage 1's strokes as clean centre-line strokes before the first round
    # The shape guard: a new stroke may move at most this fraction of the canvas diagonal
    # from where stage 2 found it: the most a restyle moves a line (the straightening and
    # steadying tolerance; about half a line width of 72-unit icon art) ...
    guard_tolerance: float = 0.01
    # ... and the whole loop may delete at most this share of the new strokes' ink (an
    # abstraction may drop details; three quarters of what stage 1 drew stay).
    max_deleted_share: float = 0.25

    def __post_init__(self) -> None:
        check_range("max_rounds", self.max_rounds, 0, MAX_STYLE_ROUNDS)
        if self.max_rounds < 0 or self.render_size < 16 or self.time_limit_s <= 0 or self.memory_limit_mb < 64:
            raise InputError(
                "stage 2 needs max_rounds >= 0, render_size >= 16, time_limit_s > 0 and memory_limit_mb >= 64; "
                f"got {self.max_rounds}, {self.render_size}, {self.time_limit_s}, {self.memory_limit_mb}"
            )
        if not 0.0 < self.guard_tolerance < 1.0 or not 0.0 <= self.max_deleted_share <= 1.0:
            raise InputError(
                "stage 2 needs 0 < guard_tolerance < 1 and 0 <= max_deleted_share <= 1; "
                f"got {self.guard_tolerance} and {self.max_deleted_share}"
            )


class StopReason(str, Enum):
    """Why the style loop stopped (its value is what the run report says)."""

    MAX_ROUNDS = "max rounds reached"
    NO_ROUNDS = "no rounds asked for"
    NO_STROKES = "no generated strokes left"
    NO_DIFFERENCES = "no style differences left"
    SETTLED = "the sketch no longer changes (style settled)"
    UNCHANGED = "the sketch no longer changes"


@dataclass(frozen=True, eq=False)
class Stage2Result:
    """The adjusted sketch, what consolidation and each round did, and why the loop stopped."""

    sketch: Sketch
    rounds: list[dict[str, Any]] = field(default_factory=list)
    stopped: StopReason = StopReason.NO_ROUNDS
    seconds: float = 0.0
    consolidation: dict[str, Any] = field(default_factory=dict)


# Style measures compared between rounds to tell whether the sketch still changes.
_SETTLE_KEYS = ("width", "opacity", "length", "wobble", "cornerness", "curvature", "stroke_count", "density")


def _new_style(sketch: Sketch) -> dict[str, float] | None:
    strokes = sketch.generated_strokes
    if not strokes:
        return None
    summary = StyleProfile.measure(strokes, sketch.viewbox).summary()
    return {k: float(summary[k]) for k in _SETTLE_KEYS}


def _settled(before: dict[str, float] | None, after: dict[str, float] | None, tolerance: float) -> bool:
    """True when no style measure moved by more than ``tolerance`` (relative)."""
    if before is None or after is None:
        return before == after
    return all(abs(after[k] - before[k]) <= tolerance * max(abs(before[k]), 1e-9) for k in _SETTLE_KEYS)


def critique_request(
    sketch: Sketch, prompt: str, config: Stage2Config, round_: int, notes: tuple[str, ...]
) -> CritiqueRequest:
    """What the critic is shown in one round."""

    def picture() -> bytes:
        return encode_png(render_sketch(sketch, config.render_size, input_color=INPUT_BLUE, generated_color=NEW_BLACK))

    return CritiqueRequest(
        sketch=sketch,
        render_png=picture,  # made when a critic first looks at it
        svg=lambda: compact_svg(sketch, config.max_svg_chars),
        prompt=prompt,
        skeleton=SKELETON,
        round=round_,
        notes=notes,
    )


def _attempt(
    critic: Critic, request: CritiqueRequest, sketch: Sketch, profile: dict, config: Stage2Config, guard: ShapeGuard
) -> dict[str, Any]:
    """One critic's differences, code, its run and the guard's check. Never raises for the
    critic's mistakes."""
    record: dict[str, Any] = {"critic": critic.name}
    try:
        differences: list[Difference] = critic.find_differences(request)
        record["differences"] = [d.as_dict() for d in differences]
        if not differences:
            record["outcome"] = {"changed": False, "error": None}
            return record
        code = critic.write_adjustment(request, differences)
    except AutosketchError as exc:
        record["error"] = f"{type(exc).__name__}: {exc}"
        return record
    record["code"] = code
    outcome = run_adjustment(
        code, sketch, profile, time_limit_s=config.time_limit_s, memory_limit_mb=config.memory_limit_mb
    )
    adjusted = outcome.sketch
    if outcome.derived is not None:
        derived, record["guard"] = guard.check(sketch, outcome.derived)
        adjusted = assemble(sketch, derived)
    record["outcome"] = {
        "changed": adjusted is not sketch,
        "error": outcome.error,
        "log": outcome.log,
        "seconds": round(outcome.seconds, 3),
    }
    record["sketch"] = adjusted  # removed before the report is written
    if outcome.error:
        record["error"] = outcome.error
    return record


def adjust_style(
    sketch: Sketch,
    critic: Critic,
    prompt: str,
    config: Stage2Config = Stage2Config(),
    *,
    fallback: Critic | None = None,
    on_round: Callable[[int, int, Sketch], None] | None = None,
) -> Stage2Result:
    """Run the loop on ``sketch`` (input strokes are never changed).

    Args:
        critic: who finds differences and writes code (a VLM or the analytic critic).
        prompt: the augmented prompt.
        fallback: run this critic's program for a round whose critic or code failed.
        on_round: called with (round, max_rounds, the sketch the round starts from) as
            each round starts (round 1's is the consolidated sketch).
    """
    started = time.perf_counter()
    consolidation: dict[str, Any] = {"ran": False}
    if config.consolidate and sketch.generated_strokes:
        before = len(sketch.generated_strokes)
        sketch = consolidate_sketch(sketch)
        consolidation = {
            "ran": True,
            "strokes_before": before,
            "strokes_after": len(sketch.generated_strokes),
            "seconds": round(time.perf_counter() - started, 3),
        }
    guard = ShapeGuard(sketch, config.guard_tolerance, config.max_deleted_share)
    profile = StyleProfile.measure(sketch.input_strokes, sketch.viewbox).summary()
    rounds: list[dict[str, Any]] = []
    notes: tuple[str, ...] = ()
    stopped = StopReason.MAX_ROUNDS if config.max_rounds else StopReason.NO_ROUNDS
    for number in range(1, config.max_rounds + 1):
        if on_round is not None:
            on_round(number, config.max_rounds, sketch)
        if not sketch.generated_strokes:
            stopped = StopReason.NO_STROKES
            break
        request = critique_request(sketch, prompt, config, number, notes)
        record = _attempt(critic, request, sketch, profile, config, guard)
        if "error" in record and fallback is not None and fallback is not critic:
            record["fallback"] = _attempt(fallback, request, sketch, profile, config, guard)
            used = record["fallback"]
        else:
            used = record
        if "error" in record:
            notes += (f"round {number}: {record['error']}",)
        rounds.append(record)
        new_sketch = used.pop("sketch", None)
        if "fallback" in record:
            record.pop("sketch", None)
        if not used.get("differences") and "error" not in used:
            stopped = StopReason.NO_DIFFERENCES
            break
        if new_sketch is not None and used["outcome"]["changed"]:
            settled = _settled(_new_style(sketch), _new_style(new_sketch), config.settle)
            sketch = new_sketch
            if settled:
                stopped = StopReason.SETTLED
                break
        elif "error" not in used:
            stopped = StopReason.UNCHANGED
            break
    return Stage2Result(sketch, rounds, stopped, time.perf_counter() - started, consolidation)
