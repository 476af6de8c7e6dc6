"""Stage 2 of one candidate: the critic's style loop (or a blank canvas's styling), and its report."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from autosketch.adjust.api import is_adjustable
from autosketch.adjust.consolidate import consolidate_sketch
from autosketch.adjust.loop import Stage2Config, adjust_style
from autosketch.critic.base import Critic
from autosketch.pipeline.events import ProgressEvent
from autosketch.sketch import Sketch
from autosketch.style.spec import StyleSpec


@dataclass(frozen=True, eq=False)
class Styled:
    """One candidate after stage 2: its sketch, stage 2's report and seconds."""

    sketch: Sketch
    report: dict[str, Any]
    seconds: float


@dataclass(frozen=True, eq=False)
class StyleCritics:
    """The critics stage 2 runs with: ``critic`` (None: no stage 2) and its ``fallback``."""

    critic: Critic | None
    fallback: Critic | None = None


def guard_summary(rounds: list[dict[str, Any]]) -> dict[str, Any]:
    """The shape guard over all rounds: strokes rolled back (and why), ink deleted."""
    rolled: list[dict[str, Any]] = []
    share = 0.0
    for number, record in enumerate(rounds, 1):
        guard = record.get("fallback", record).get("guard")
        if guard:
            rolled += [dict(entry, round=number) for entry in guard["rolled_back"]]
            share = guard["deleted_share"]
    return {"rolled_back": rolled, "deleted_share": share}


def style_candidate(
    completed: Sketch,
    prompt: str,
    critics: StyleCritics,
    config: Stage2Config,
    emit: Callable[[ProgressEvent], None],
    number: int,
    count: int,
    blank: StyleSpec | None = None,
) -> Styled:
    """Stage 2 on candidate ``number`` of ``count`` (its progress steps follow the earlier ones';
    candidate 0's events carry previews: each round's starting sketch, then the result);
    on a blank canvas, ``blank_style_stage``."""

    def preview(sketch: Sketch) -> Sketch | None:
        return sketch if number == 0 else None

    if blank is not None:
        started = time.perf_counter()
        done, report = blank_style_stage(completed, blank, config)
        emit(ProgressEvent("stage2", number + 1, count, preview=preview(done)))
        return Styled(done, report, time.perf_counter() - started)
    if critics.critic is None:
        return Styled(completed, {"ran": False}, 0.0)
    rounds = config.max_rounds
    total, offset = rounds * count, rounds * number
    emit(ProgressEvent("stage2", offset, total))
    stage2 = adjust_style(
        completed,
        critics.critic,
        prompt,
        config,
        fallback=critics.fallback,
        on_round=lambda n, _, current: emit(ProgressEvent("stage2", offset + n - 1, total, preview=preview(current))),
    )
    emit(ProgressEvent("stage2", offset + rounds, total, preview=preview(stage2.sketch)))
    report = {
        "ran": True,
        "critic": critics.critic.name,
        "consolidation": stage2.consolidation,
        "rounds": stage2.rounds,
        "stopped": stage2.stopped.value,
        "strokes": len(stage2.sketch.generated_strokes),
        "guard": guard_summary(stage2.rounds),
    }
    return Styled(stage2.sketch, report, stage2.seconds)


def blank_style_stage(sketch: Sketch, spec: StyleSpec, config: Stage2Config) -> tuple[Sketch, dict[str, Any]]:
    """Stage 2 on a blank canvas: stage 1's strokes consolidated into clean strokes (when
    ``config.consolidate``), then given ``spec``'s width, opacity and colour.

    Returns:
        The sketch and stage 2's report (``ran``, ``consolidation``, ``styled_to``).
    """
    consolidation: dict[str, Any] = {"ran": False}
    if config.consolidate and sketch.generated_strokes:
        before = len(sketch.generated_strokes)
        sketch = consolidate_sketch(sketch)
        consolidation = {"ran": True, "strokes_before": before, "strokes_after": len(sketch.generated_strokes)}
    styled = [
        s.replace(width=spec.width, opacity=spec.opacity, color=spec.color) if is_adjustable(s) else s
        for s in sketch.strokes
    ]
    report = {"ran": True, "critic": None, "consolidation": consolidation, "styled_to": spec.as_dict(),
              "strokes": sum(map(is_adjustable, styled))}  # fmt: skip
    return sketch.with_strokes(styled), report
