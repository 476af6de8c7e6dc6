"""The report of one completion: what ran, with which settings, what it made, how long it took."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class CompletionReport:
    """One completion's run report (``as_dict()`` is the JSON the CLI's ``--report`` writes).

    Attributes:
        autosketch: the package version that ran.
        prompt, augmented_prompt: the prompt as given, and with the style description
            (stage 1a) appended; style_description: that description, or None.
        config: the ``CompletionConfig`` as a dict.
        canvas: the optimisation canvas (``height``, ``width`` px, ``scale`` px per unit).
        input: the input strokes' count and the style stage 1 starts from.
        guide: the guide's name and what it says about its image.
        stage1: strokes optimised and kept, dropped ones, the loss curve.
        stage2: ``{"ran": False}``, or consolidation, rounds, why it stopped, the shape guard.
        critic_transcript: a VLM critic's exchanges (images as digests), else empty.
        timings_s: seconds for ``augment``, ``guide``, ``stage1``, ``stage2`` and ``total``.
        machine: python, torch and thread count.
        critic_choice: which critic was chosen and why (``critic.CriticChoice.note``).
        outputs: the files a command wrote (empty from the Python API).
        region: where new strokes were asked to go (``Region.as_dict``) and the share of
            the new ink inside it (``inside_share``), or None.
        candidates: with several candidates, each one's rank, seed, strokes and score
            (``candidates.CandidateScore``), best first; None for one.
        plan: what was to be drawn and where (``guide.plan.Plan.as_dict``, boxes in the
            SVG's user units), as the guide filled it; None where no plan was made.
        engine: ``{"builds": N, "runs": M, "build_s": S}``: backend builds in this process
            so far, the runs its engine has served (this one included) and the seconds
            its build took (``pipeline.engine``).
    """

    autosketch: str
    prompt: str
    augmented_prompt: str
    style_description: str | None
    config: dict[str, Any]
    canvas: dict[str, Any]
    input: dict[str, Any]
    guide: dict[str, Any]
    stage1: dict[str, Any]
    stage2: dict[str, Any]
    critic_transcript: list[dict[str, Any]]
    timings_s: dict[str, float]
    machine: dict[str, Any]
    critic_choice: str = ""
    outputs: list[str] = field(default_factory=list)
    region: dict[str, Any] | None = None
    candidates: list[dict[str, Any]] | None = None
    plan: dict[str, Any] | None = None
    engine: dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        """The report as plain JSON-ready data."""
        return dataclasses.asdict(self)

    def replace(self, **changes: Any) -> CompletionReport:
        """A copy with some fields changed (e.g. ``outputs``)."""
        return dataclasses.replace(self, **changes)
