"""One batch row on a worker: complete the SVG text it was sent, score it against its held-out strokes.

``complete_task`` never raises: a row that fails (a hostile SVG, a backend missing on
this worker) comes back as ``ok: False`` with its error on one line. The completed SVG
and the run report come back as text; the driver writes the files.
"""

from __future__ import annotations

import os
import socket
import time
from typing import Any

from autosketch.batch.manifest import Task


def complete_task(task: Task) -> dict[str, Any]:
    """Complete and (with a held-out SVG) score one row; never raises."""
    from autosketch.eval.worker import failure_record

    started = time.perf_counter()
    try:
        record = _complete(task) | {"ok": True}
    except Exception as exc:  # noqa: BLE001 - a failing row is recorded; the rest go on
        record = failure_record(exc)
    record["task_s"] = round(time.perf_counter() - started, 3)
    record["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return record


def _complete(task: Task) -> dict[str, Any]:
    from autosketch.completion import complete
    from autosketch.eval.harness import json_ready
    from autosketch.eval.scoring import score_svg_text
    from autosketch.svg import read_svg

    sketch = read_svg(task.svg, blank_ok=True)  # an SVG that draws nothing: the prompt alone
    heldout = read_svg(task.heldout) if task.heldout is not None else None
    done = complete(sketch, task.prompt, **task.options)
    svg = done.svg_text()
    scores = None
    if heldout is not None:
        # The numbers of eval's scores (its style_stats dicts are left to the report).
        scores = {k: v for k, v in score_svg_text(sketch, heldout, svg).items() if not isinstance(v, dict)}
    return {
        "svg": svg,
        "report": json_ready(done.report.as_dict()),
        "n_new": len(done.new_strokes),
        "scores": json_ready(scores),
        "timings_s": done.report.timings_s,
    }
