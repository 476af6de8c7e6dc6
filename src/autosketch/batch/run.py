"""``run_batch``: every row of a manifest through an executor, outputs written as rows finish.

For each finished row the driver writes ``<id>.svg`` and ``<id>.json`` (the run report
and the row's key) atomically, then appends its line to ``results.jsonl``; a row that
failed gets its line only. A kill therefore loses at most the rows running then: a
rerun skips the rows whose line is there (``ledger``). Ctrl-C stops the workers and
raises ``KeyboardInterrupt`` once the finished rows are recorded.
"""

from __future__ import annotations

import hashlib
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from autosketch.batch.ledger import OUTPUT_NAMES, Ledger
from autosketch.batch.manifest import Row, read_manifest
from autosketch.batch.task import complete_task
from autosketch.eval.harness import json_bytes
from autosketch.executor import Executor, Lost, WorkerSetup, make_executor
from autosketch.fileio import OutputWriter

# (done, total, row id, ok) after each row of this run.
ProgressCallback = Callable[[int, int, str, bool], None]


@dataclass
class BatchSummary:
    """What a batch did: ``rows`` in the manifest, ``skipped`` (done before), ``ok``, ``failed`` (id, error)."""

    rows: int
    skipped: int
    ok: int = 0
    failed: list[tuple[str, str]] = field(default_factory=list)
    wall_s: float = 0.0


def run_batch(
    manifest: str | os.PathLike,
    out_dir: str | os.PathLike,
    *,
    executor: str = "local",
    jobs: int | None = None,
    cpus_per_task: int | None = None,
    gpus_per_task: float = 0.0,
    ray_address: str | None = None,
    defaults: dict[str, Any] | None = None,
    on_progress: ProgressCallback | None = None,
) -> BatchSummary:
    """Complete every row of ``manifest`` not done yet into ``out_dir``.

    Args:
        manifest: the JSONL file (``manifest`` module).
        out_dir: the output folder (created).
        executor, jobs, cpus_per_task, gpus_per_task, ray_address: where the rows run
            (``executor.make_executor``).
        defaults: options for rows that do not set them (``preset``, ``seed``...).
        on_progress: called after each row of this run.

    Raises:
        InputError: a bad executor option, a missing or empty manifest, an output folder
            that cannot be written or would replace an input, or one another batch holds.
        KeyboardInterrupt: on Ctrl-C, after the finished rows are recorded.
    """
    pool = make_executor(executor, jobs=jobs, cpus_per_task=cpus_per_task, gpus_per_task=gpus_per_task,
                         address=ray_address)  # fmt: skip
    rows = read_manifest(manifest, defaults)
    writer = OutputWriter([Path(manifest), *(path for row in rows for path in row.inputs)])
    out = writer.folder(out_dir, writes=OUTPUT_NAMES, what="--out folder")
    started = time.perf_counter()
    with Ledger(out, writer) as ledger:
        done = ledger.finished(rows)
        ledger.start([done[row.id] for row in rows if row.problem is None and row.id in done])
        todo = [row for row in rows if row.problem is not None or row.id not in done]
        summary = BatchSummary(len(rows), len(rows) - len(todo))

        def record(finished: list[tuple[Row, dict[str, Any]]]) -> None:
            lines = [_finish(row, result, writer, out) for row, result in finished]
            ledger.append(lines)  # one write and one sync for them all
            for (row, _), line in zip(finished, lines):
                if line["status"] == "ok":
                    summary.ok += 1
                else:
                    summary.failed.append((row.id, line["error"]))
                if on_progress is not None:
                    on_progress(summary.ok + len(summary.failed), len(todo), row.id, line["status"] == "ok")

        record([(row, {"ok": False, "error": row.problem}) for row in todo if row.problem is not None])
        runnable = [row for row in todo if row.task is not None]
        for index, result in _results(pool, runnable):
            record([(runnable[index], result)])
    summary.wall_s = round(time.perf_counter() - started, 2)
    return summary


def _results(pool: Executor, rows: list[Row]):
    """(index into ``rows``, result dict) as the rows finish on ``pool``'s workers."""
    from autosketch.backends import DEFAULT_CRITIC
    from autosketch.eval.worker import init_worker

    setup = WorkerSetup(init_worker, (pool.threads, DEFAULT_CRITIC))
    for index, result in pool.run(complete_task, [row.task for row in rows], setup):
        yield index, ({"ok": False, "error": result.message} if isinstance(result, Lost) else result)


def _finish(row: Row, result: dict[str, Any], writer: OutputWriter, out: Path) -> dict[str, Any]:
    """Write a finished row's files (when it succeeded); return its ``results.jsonl`` line."""
    line: dict[str, Any] = {"id": row.id, "line": row.line, "key": row.key}
    if result.get("ok"):
        svg = result["svg"].encode("utf-8")
        report = result["report"] | {"batch": {"id": row.id, "key": row.key, "line": row.line}}
        writer.write(out / f"{row.id}.svg", svg)
        writer.write(out / f"{row.id}.json", json_bytes(report))
        line |= {"status": "ok", "error": None, "svg": f"{row.id}.svg", "report": f"{row.id}.json"}
        line |= {"svg_sha256": hashlib.sha256(svg).hexdigest(), "n_new": result["n_new"], "scores": result["scores"]}
        line["timings_s"] = result["timings_s"]
    else:
        line |= {"status": "failed", "error": result.get("error", "unknown error")}
        if result.get("traceback"):
            line["traceback"] = result["traceback"]
    line |= {k: result[k] for k in ("task_s", "worker") if k in result}
    line["finished"] = datetime.now(UTC).isoformat(timespec="seconds")
    return line
