"""``autosketch eval``: run set-ups over bench cases, score them, write the report.

``run_eval`` checks its arguments, plans the runs and runs them on worker processes
(``runs``, ``worker``), adds the comparisons (``scoring.add_shape_kept``,
``variants.variant_checks``) and writes into ``out_dir``: ``results.json`` (every
number), ``results.md`` (the table, ``markdown``), ``sheet.png`` (contact sheet) and
``variants.png`` (with variants; ``sheets``) and, per run,
``completions/<case>/<set-up>.svg`` and ``.json`` (the pipeline's run report).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import time
from pathlib import Path
from typing import Any

import numpy as np

from autosketch import __version__
from autosketch.backends import DEFAULT_CRITIC
from autosketch.critic.registry import choose_critic
from autosketch.errors import InputError
from autosketch.eval.ablations import check_ablations
from autosketch.eval.cases import discover_cases
from autosketch.eval.markdown import markdown
from autosketch.eval.notes import notes
from autosketch.eval.runs import ProgressCallback, execute, plan_runs
from autosketch.eval.scoring import add_shape_kept
from autosketch.eval.sheets import sheets
from autosketch.eval.summary import summarize
from autosketch.eval.variants import VARIANT_SETUP, variant_checks
from autosketch.eval.worker import EvalSettings, guide_label
from autosketch.executor import make_executor
from autosketch.fileio import OutputWriter
from autosketch.limits import MAX_CANDIDATES, check_range

# The names eval writes under --out: results.*, the sheets, and per run <run>.svg/.json.
OUTPUT_NAMES = r"[\w.-]+\.(svg|json|md|png)"


def run_eval(
    cases_dir: str | os.PathLike,
    out_dir: str | os.PathLike,
    ablations: list[str] | tuple[str, ...] = ("full",),
    variants: bool = False,
    jobs: int = 1,
    preset: str = "default",
    seed: int = 0,
    *,
    critic: str = DEFAULT_CRITIC,
    guide: str = "auto",
    case_guides: bool = True,
    iterations: int | None = None,
    strokes: int | None = None,
    heldout_region: float | None = None,
    candidates: int = 1,
    clip_model: str | None = None,
    dino_model: str | None = None,
    executor: str = "local",
    ray_address: str | None = None,
    gpus_per_task: float = 0.0,
    on_progress: ProgressCallback | None = None,
) -> dict[str, Any]:
    """Run the set-ups over every case in ``cases_dir``; write and return the results.

    Args:
        cases_dir: a case folder, or a folder of them (``cases.discover_cases``).
        out_dir: where the outputs go (created; existing result files are replaced).
        ablations: set-up names (``ablations.ABLATIONS``), in table order.
        variants: also run ``full`` on every style variant and check the style moved.
            ``full`` is then run on the plain partials too, even if not asked for.
        jobs: runs at once (local: worker processes; ray: tasks in flight).
        preset, seed, critic, guide, case_guides, iterations, strokes, heldout_region,
            candidates: see ``EvalSettings``.
        clip_model, dino_model: ids or local folders for the optional model metrics
            (default: the AUTOSKETCH_CLIP_MODEL / AUTOSKETCH_DINO_MODEL variables).
        executor: "local" (a process pool) or "ray" (Ray tasks of one CPU each; the
            cases folder must be at the same path on every node).
        ray_address, gpus_per_task: the Ray cluster to join and each task's GPUs
            (``executor.make_executor``).
        on_progress: called after each run with (done, total, label, ok).

    Returns:
        The results (what ``results.json`` holds, NaN as null).

    Raises:
        InputError: an unknown ablation, critic, guide, preset or executor, bad ``jobs``,
            a missing cases folder, or an out_dir inside the cases folder.
        BackendUnavailableError: the ray executor without Ray installed.
    """
    from autosketch.eval import model_metrics
    from autosketch.eval.ablations import ABLATIONS
    from autosketch.guide import GUIDE_CONFIGS
    from autosketch.pipeline import PRESETS

    names = check_ablations(list(ablations))
    if any(ABLATIONS[n].uses_critic for n in names):
        choose_critic(critic)  # a bad name or a missing SDK fails here, before any run
    if preset not in PRESETS:
        raise InputError(f"unknown preset {preset!r}; choose one of: {', '.join(PRESETS)}")
    if guide not in GUIDE_CONFIGS or guide == "image":
        raise InputError(f"unknown guide {guide!r} for cases without guide.png; choose one of: clipart, controlnet")
    if heldout_region is not None and not 0.0 <= heldout_region < 1.0:
        raise InputError(f"heldout_region is a share of the canvas in [0, 1), got {heldout_region!r}")
    check_range("candidates", candidates, 1, MAX_CANDIDATES)
    pool = make_executor(executor, jobs=jobs, gpus_per_task=gpus_per_task, address=ray_address)
    cases = discover_cases(cases_dir)
    out = Path(out_dir)
    if out.resolve().is_relative_to(Path(cases_dir).resolve()):
        raise InputError(f"output folder {out} is inside the cases folder {cases_dir}; choose another out_dir")
    writer = OutputWriter(path for case in cases for path in case.files())
    writer.folder(out, writes=OUTPUT_NAMES, what="out_dir folder")
    metrics_plan = model_metrics.plan(clip_model, dino_model)
    if variants and VARIANT_SETUP not in names and any(c.variants for c in cases):
        names.insert(0, VARIANT_SETUP)
    settings = EvalSettings(
        preset=preset,
        seed=seed,
        critic=critic,
        guide=guide,
        case_guides=case_guides,
        iterations=iterations,
        strokes=strokes,
        threads=pool.threads,
        heldout_region=heldout_region,
        candidates=candidates,
    )
    specs = plan_runs(cases, names, variants, settings)
    started = time.perf_counter()
    records = execute(specs, pool, on_progress, critic)
    runs_s = time.perf_counter() - started

    add_shape_kept(records)
    guides, svgs = _save_completions(writer, out, records)
    metrics = model_metrics.evaluate(metrics_plan, cases, [(records[i], svg) for i, svg in svgs.items()])
    results: dict[str, Any] = {
        "autosketch": __version__,
        "cases_dir": str(Path(cases_dir).resolve()),
        "settings": dataclasses.asdict(settings) | {"jobs": jobs, "executor": executor, "cpu_count": os.cpu_count()},
        "ablations": {n: _description(n) for n in names},
        "cases": [c.as_dict() | {"guide_used": guide_label(c, settings)} for c in cases],
        "runs": records,
        "variants": variant_checks(records) if variants else None,
        "model_metrics": metrics,
        "runs_wall_s": round(runs_s, 2),
    }
    results["summary"] = summarize(results)
    results["notes"] = notes(results)
    results["wall_s"] = round(time.perf_counter() - started, 2)
    results = json_ready(results)
    write_outputs(writer, out, results, cases, guides, svgs)
    return results


def _description(name: str) -> str:
    from autosketch.eval.ablations import ABLATIONS

    return ABLATIONS[name].description


def _save_completions(
    writer: OutputWriter, out: Path, records: list[dict]
) -> tuple[dict[tuple[str, str], np.ndarray], dict[int, str]]:
    """Write each run's SVG and report; move the bulky parts out of the records.

    Returns:
        (case, run) -> guide image (H, W, 3) uint8, for the contact sheet, and
        record index -> completion SVG text.
    """
    guides, svgs = {}, {}
    for index, record in enumerate(records):
        svg = record.pop("svg", None)
        run_report = record.pop("report", None)
        guide = record.pop("guide_image", None)
        if guide is not None:
            guides[(record["case"], record["run"])] = guide
        if svg is None:
            continue
        svgs[index] = svg
        folder = out / "completions" / record["case"]
        writer.folder(folder, writes=OUTPUT_NAMES, what="completions folder")
        writer.write(folder / f"{record['run']}.svg", svg.encode("utf-8"))
        writer.write(folder / f"{record['run']}.json", json_bytes(run_report))
        record["completion"] = str((folder / f"{record['run']}.svg").relative_to(out))
    return guides, svgs


def json_ready(value: Any) -> Any:
    """``value`` with NaN/inf as None, numpy scalars as Python numbers, tuples as lists."""
    if isinstance(value, dict):
        return {str(k): json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, Path):
        return str(value)
    return value


def json_bytes(value: Any) -> bytes:
    """Strict JSON (no NaN) of ``value``, indented."""
    return json.dumps(json_ready(value), indent=1, allow_nan=False).encode("utf-8")


def write_outputs(
    writer: OutputWriter, out: Path, results: dict, cases: list, guides: dict, svgs: dict[int, str]
) -> None:
    """Write ``results.md``, the sheets and (last) ``results.json`` into ``out``."""
    writer.write(out / "results.md", markdown(results).encode("utf-8"))
    for name, png in sheets(results, cases, guides, svgs).items():
        writer.write(out / name, png)
    writer.write(out / "results.json", json.dumps(results, indent=1, allow_nan=False).encode("utf-8"))
