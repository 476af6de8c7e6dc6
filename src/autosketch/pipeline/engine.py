"""The engine: a run's backends, built once per process and shared by every run.

``Engine`` holds the built guide, stage-1 fit loss and critic; nothing of a run stays on
it (``Engine.serving`` takes back what a run's critics wrote in their transcripts and
counts the run). ``shared_engine(backends)`` builds an engine the first time a process
asks for those backends and hands the same one out after that: the web app's workers,
batch and eval workers, ``autosketch.complete`` and the CLI all get theirs this way, so
models load once per process however many runs it serves.

Every run's report says ``engine: {"builds": N, "runs": M, "build_s": S}``: N backend
builds in this process so far, M runs this engine has served (this one included), and
the seconds its own build took.
"""

from __future__ import annotations

import json
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from autosketch.critic.base import Critic
from autosketch.guide.base import Guide

if TYPE_CHECKING:
    from autosketch.backends import BackendConfigs

# Engines a process keeps for backends asked for again (the least recently used goes):
# a face serves one set of backends; eval runs with each case's own guide image hold one each.
MAX_SHARED_ENGINES = 8


class _BuildCount:
    """How many times this process built a run's backends (``Engine.build``)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.value = 0

    def add(self) -> None:
        with self._lock:
            self.value += 1


BUILDS = _BuildCount()


@dataclass(frozen=True)
class EngineUse:
    """What one run took from its engine: its counts and where its critics' transcripts began."""

    builds: int
    runs: int
    build_s: float | None
    marks: tuple[int, ...]

    def as_dict(self) -> dict[str, Any]:
        """The run report's ``engine`` (``build_s``: seconds the engine's build took, None for
        an engine made of parts built elsewhere)."""
        return {"builds": self.builds, "runs": self.runs, "build_s": self.build_s}


class Engine:
    """A run's built backends: the guide, the fit loss (None: the embedded pixel fit) and the
    critic (None: no style description and no stage 2) with its fallback.

    One run at a time: a second thread's run waits for the first to end.
    """

    def __init__(
        self,
        guide: Guide,
        fit_loss: Callable[..., Any] | None = None,
        critic: Critic | None = None,
        fallback_critic: Critic | None = None,
        critic_choice: str = "",
    ) -> None:
        self.guide = guide
        self.fit_loss = fit_loss  # optional factory(maps, guide_image) -> loss_fn
        self.critic = critic
        self.fallback_critic = fallback_critic  # runs when the critic's answer or code fails
        self.critic_choice = critic_choice  # how the critic was chosen, for the report
        self.runs = 0
        self.build_s: float | None = None  # set by ``build``
        self._lock = threading.Lock()

    @classmethod
    def build(cls, backends: BackendConfigs) -> Engine:
        """An engine of newly built backends (model backends load here; counted in ``BUILDS``).

        Raises:
            BackendUnavailableError: a chosen backend's package cannot be imported.
        """
        started = time.perf_counter()
        made = backends.build()
        BUILDS.add()
        engine = cls(made.guide, made.fit_loss, made.critic.critic, made.critic.fallback, made.critic.note)
        engine.build_s = round(time.perf_counter() - started, 3)
        return engine

    @contextmanager
    def serving(self) -> Iterator[EngineUse]:
        """Hold the engine for one run: count it, and afterwards take the exchanges its critics
        recorded off their transcripts (the run's report has them; the next run starts clean)."""
        with self._lock:
            self.runs += 1
            critics = self._critics()
            use = EngineUse(BUILDS.value, self.runs, self.build_s, tuple(len(c.transcript) for c in critics))
            try:
                yield use
            finally:
                for critic, mark in zip(critics, use.marks):
                    del critic.transcript[mark:]

    def transcript(self, use: EngineUse) -> list[dict[str, Any]]:
        """The exchanges the critic recorded in the run ``use`` so far (a copy)."""
        if self.critic is None:
            return []
        return list(self.critic.transcript[use.marks[0] :])

    def _critics(self) -> list[Critic]:
        return [c for c in (self.critic, self.fallback_critic) if c is not None and hasattr(c, "transcript")]


_SHARED: OrderedDict[str, Engine] = OrderedDict()
_SHARED_LOCK = threading.Lock()


def backends_key(backends: BackendConfigs) -> str:
    """Text that is equal for equal backend settings (the shared engines' key)."""
    facts = {
        "guide": [type(backends.guide).__name__, backends.guide.as_dict()],
        "loss": [type(backends.loss).__name__, backends.loss.as_dict()],
        "critic": [backends.critic, backends.critic_options],
    }
    return json.dumps(facts, sort_keys=True, default=str)


def shared_engine(backends: BackendConfigs) -> Engine:
    """This process's engine of ``backends``: built on the first call, the same one after.

    Raises:
        BackendUnavailableError: a chosen backend's package cannot be imported.
    """
    key = backends_key(backends)
    with _SHARED_LOCK:
        if key in _SHARED:
            _SHARED.move_to_end(key)
            return _SHARED[key]
        engine = Engine.build(backends)
        _SHARED[key] = engine
        while len(_SHARED) > MAX_SHARED_ENGINES:
            _SHARED.popitem(last=False)
        return engine


def forget_shared_engines() -> None:
    """Drop this process's shared engines (the next ``shared_engine`` call builds anew)."""
    with _SHARED_LOCK:
        _SHARED.clear()
