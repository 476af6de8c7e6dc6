"""Run one function over many payloads on worker processes: a local pool or a Ray cluster.

``make_executor("local" | "ray", ...)`` gives an ``Executor``; its ``run(fn, payloads,
setup)`` yields ``(index, result)`` as tasks finish, or ``(index, Lost)`` for a task
whose worker died twice (out of memory, a crash in native code). ``fn`` and
``setup.function`` are module-level functions, so workers import them by name; ``fn``
should record its own failures. ``autosketch batch`` and ``autosketch eval`` use it.
"""

from __future__ import annotations

from autosketch.executor.base import EXECUTORS, Executor, Lost, WorkerSetup, make_executor

__all__ = ["EXECUTORS", "Executor", "Lost", "WorkerSetup", "make_executor"]
