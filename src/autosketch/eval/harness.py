"""``autosketch eval``: run set-ups over bench cases, score them, write the report.

One *run* is one (case, set-up) pair: a set-up is an ablation (``ablations.ABLATIONS``)
on the case's ``partial.svg``, or the ``full`` set-up on one of its style variants.
Runs go to a ``ProcessPoolExecutor`` of ``jobs`` worker processes (``spawn``), each
with ``max(1, cores // jobs)`` torch threads; a run that fails records its error and
the others go on. Every run scores the SVG text it would write (read back with our
reader), so what is scored is what a user gets.

Each run records its scores, the pipeline's timings per stage and ``peak_rss_mb``: the
worker's peak resident memory during that run (reset before it through Linux
``clear_refs``; elsewhere the process's peak so far), without the stage-2 sandbox's child
processes. Workers warm up once (a tiny completion) so no run pays first-call costs.

Every run with a held-out sketch is scored at two hit radii: the reference scorer's 3 %
of the diagonal (``f1``, ``recall``, ``precision``) and a strict 1 % (the same names with
``_strict``). Where an eval has both the plain ``full`` and ``stage1-only`` runs of a
case, the ``full`` run also records ``shape_kept``: how far stage 2 moved the new strokes.

Outputs in ``out_dir``: ``results.json`` (every number), ``results.md`` (the table),
``sheet.png`` (contact sheet), ``variants.png`` (with variants) and, per run,
``completions/<case>/<set-up>.svg`` and ``.json`` (the pipeline's run report).
"""

from __future__ import annotations

import concurrent.futures as futures
import dataclasses
import json
import math
import multiprocessing
import os
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from autosketch import __version__
from autosketch.errors import AutosketchError, InputError
from autosketch.eval.ablations import DEFAULT_CRITIC, NO_CRITIC, build_critic, check_ablations
from autosketch.eval.cases import VARIANT_NAMES, Case, discover_cases
from autosketch.eval.ink import ink_points, ink_strokes
from autosketch.eval.metrics import completion_scores, input_verbatim, nearest_distances, touch_tolerance
from autosketch.eval.register import guide_shift
from autosketch.eval.style_stats import DISTANCE_FLOORS, style_stats
from autosketch.fileio import OutputWriter
from autosketch.sketch import Sketch, Stroke

# The set-up every style variant runs with, and the plain run it is compared against.
VARIANT_SETUP = "full"
# The names eval writes under --out: results.*, the sheets, and per run <run>.svg/.json.
OUTPUT_NAMES = r"[\w.-]+\.(svg|json|md|png)"
# Thick/thin pass when the new strokes' median width is within this share of the
# variant input's.
WIDTH_TOLERANCE = 0.20
# What each variant changes: (style statistic, how the bench's variant means to move it).
# "match": the new strokes' median must be within WIDTH_TOLERANCE of the variant
# input's. "lower"/"higher" is the nominal direction; the check itself asks whether the
# new strokes moved (against the new strokes of the plain partial's run) the way the
# variant's input strokes moved (against the plain partial's input strokes), beyond
# the statistic's noise floor. Where the input itself moved less than that (a partial
# that is already straight has nothing to straighten), there is nothing to follow and
# the check is not counted. Nor is it where the plain run's new strokes already were at
# the variant input's value, or past it the way the input moved (within the floor): new
# strokes already as round as a curvy input have nowhere to go that follows it, so the
# check cannot tell a critic that follows from one that does not. Each counted check also
# says whether the new strokes ended within the floor of the variant input's value
# (``matches_input``).
VARIANT_RULES: dict[str, tuple[str, str]] = {
    "thick": ("width", "match"),
    "thin": ("width", "match"),
    "faint": ("darkness", "lower"),
    "jittery": ("wobble", "higher"),
    "straight": ("cornerness", "higher"),
    "curvy": ("cornerness", "lower"),
}
# Smallest move of a statistic that counts: style_distance's floors (its typical noise).
MOVE_FLOORS = DISTANCE_FLOORS
# Variants that keep the partial's geometry (only width, opacity or colour change). How far
# the new strokes' shape statistics (wobble, cornerness) move on them from the plain run
# is that case's run-to-run noise for shape: nothing in the input asked for it.
SAME_SHAPE_VARIANTS = ("thick", "thin", "faint")
SHAPE_STATISTICS = ("wobble", "cornerness")
# Lines of a traceback kept in a failed run's record.
TRACEBACK_LINES = 12
# The strict hit radius (fraction of the diagonal) of the ``*_strict`` scores: about half
# an OpenMoji line width (2 units) on a 72-unit canvas, so a new line must lie on the
# held-out one, not beside it. The reference scorer's 3 % (``metrics.TAU_FRAC``) stays
# the radius of ``f1``, ``recall`` and ``precision``.
STRICT_TAU_FRAC = 0.01
# The scores computed again at STRICT_TAU_FRAC (stored as ``<name>_strict``).
STRICT_SCORES = ("f1", "recall", "precision")
# "Shape kept" compares the new strokes of the plain runs of these two set-ups: stage 2's
# result and stage 1's, the same up to stage 2 (same config, seed and guide).
SHAPE_KEPT_SETUPS = ("full", "stage1-only")

ProgressCallback = Callable[[int, int, str, bool], None]


@dataclass(frozen=True)
class EvalSettings:
    """How every run is set up (the same for all set-ups, so they compare).

    Attributes:
        preset: the completion preset (``paper``, ``default``, ``fast``).
        seed: fixes every random choice of every run.
        critic: the critic of the set-ups with a style stage: "analytic", a VLM
            (``autosketch.critic.make_critic`` names) or "none" (no style stage at all).
        guide: the guide of cases without ``guide.png`` (and of all cases when
            ``case_guides`` is False).
        case_guides: use each case's ``guide.png`` through the image guide.
        iterations, strokes: stage-1 overrides of the preset (None: the preset's).
        threads: torch threads per worker process.
    """

    preset: str = "default"
    seed: int = 0
    critic: str = DEFAULT_CRITIC
    guide: str = "clipart"
    case_guides: bool = True
    iterations: int | None = None
    strokes: int | None = None
    threads: int = 1


@dataclass(frozen=True)
class RunSpec:
    """One run: ``setup`` is an ablation name; ``variant`` a variant name or None."""

    case: Case
    setup: str
    variant: str | None
    settings: EvalSettings

    @property
    def label(self) -> str:
        return f"{self.case.id}/{self.run_name}"

    @property
    def run_name(self) -> str:
        return f"variant-{self.variant}" if self.variant else self.setup

    @property
    def partial_path(self) -> Path:
        return self.case.variants[self.variant] if self.variant else self.case.partial


# ----------------------------------------------------------------------------- scoring


def style_summary(strokes, diag: float) -> dict[str, float] | None:
    """``style_stats`` of ``strokes`` as a dict, or None when none has length."""
    stats = style_stats(strokes, diag)
    return stats.as_dict() if stats is not None else None


def score_completion(partial: Sketch, heldout: Sketch | None, completion: Sketch) -> dict[str, Any]:
    """Every score of one completion (what the harness records for each run).

    Args:
        partial: the input sketch.
        heldout: the held-out strokes, or None when the case has none.
        completion: the completed sketch as read back from its SVG text.

    Returns:
        ``completion_scores``'s numbers (with a held-out sketch) or input preservation,
        ``n_new`` and NaN for the rest (without), plus ``f1_strict``, ``recall_strict``
        and ``precision_strict`` (the same at STRICT_TAU_FRAC), ``redraw_oracle`` (the
        share of the held-out ink touching the input's: the artist's own redraw),
        ``style_new`` and ``style_input`` (``style_stats`` dicts).
    """
    diag = partial.viewbox.diagonal
    kept = ink_strokes(partial)
    if heldout is not None:
        scores = completion_scores(partial, heldout, completion)
        strict = completion_scores(partial, heldout, completion, tau_frac=STRICT_TAU_FRAC)
        scores |= {f"{name}_strict": strict[name] for name in STRICT_SCORES}
        held_ink = ink_points(ink_strokes(heldout), diag)
        tol = touch_tolerance(kept, diag)
        scores["redraw_oracle"] = float(np.mean(nearest_distances(ink_points(kept, diag), held_ink) <= tol))
    else:
        scores = _scores_without_heldout(partial, completion)
    scores["style_new"] = style_summary(new_ink_strokes(completion), diag)
    scores["style_input"] = style_summary(kept, diag)
    return scores


def new_ink_strokes(completion: Sketch) -> list[Stroke]:
    """The generated strokes of a completion as the scores read them (``ink.ink_strokes``)."""
    return [s for s in ink_strokes(completion) if s.origin == "generated"]


def _scores_without_heldout(partial: Sketch, completion: Sketch) -> dict[str, Any]:
    diag = partial.viewbox.diagonal
    kept = ink_strokes(partial)
    tol = touch_tolerance(kept, diag)
    completion_ink = ink_points(ink_strokes(completion), diag)
    input_ink = ink_points(kept, diag)
    new = new_ink_strokes(completion)
    preserved = float(np.mean(nearest_distances(completion_ink, input_ink) <= tol)) if len(completion_ink) else 0.0
    redraw = float(np.mean(nearest_distances(input_ink, ink_points(new, diag)) <= tol)) if new else 0.0
    nan = float("nan")
    return dict(protocol="marked" if new else "none", n_new=len(new), input_preserved=preserved,
                input_verbatim=input_verbatim(partial, completion), chamfer=nan, recall=nan, precision=nan,
                f1=nan, redraw=redraw, style_dist=nan, style_dist_oracle=nan, redraw_oracle=nan,
                **{f"{name}_strict": nan for name in STRICT_SCORES})


def score_svg_text(partial: Sketch, heldout: Sketch | None, svg: str) -> dict[str, Any]:
    """``score_completion`` of a completion given as SVG text (read with our reader)."""
    return score_completion(partial, heldout, _read_completion(svg, partial.viewbox))


def _read_completion(svg: str, viewbox) -> Sketch:
    """A completion's SVG text read with our reader; one with no stroke is an empty sketch on ``viewbox``."""
    from autosketch.errors import EmptySketchError
    from autosketch.svg import read_svg

    try:
        return read_svg(svg.encode("utf-8"))
    except EmptySketchError:
        return Sketch(viewbox)


def ink_chamfer(a: Sketch, b: Sketch) -> float:
    """Chamfer distance between the new strokes of two completions of one partial.

    The mean of the two mean nearest distances between their new strokes' ink samples,
    over ``a``'s canvas diagonal (``metrics.completion_scores``'s chamfer); NaN when
    either has no new stroke of positive length.
    """
    diag = a.viewbox.diagonal
    ink_a, ink_b = (ink_points(new_ink_strokes(s), diag) for s in (a, b))
    if not len(ink_a) or not len(ink_b):
        return float("nan")
    return float((nearest_distances(ink_b, ink_a).mean() + nearest_distances(ink_a, ink_b).mean()) / 2 / diag)


def add_shape_kept(records: list[dict]) -> None:
    """Add ``shape_kept`` to each plain ``full`` run whose case has a plain ``stage1-only`` run.

    ``shape_kept`` is the chamfer (``ink_chamfer``) between the two runs' new strokes, read
    from their ``svg`` text: how far stage 2 moved stage 1's content. NaN when either
    run drew nothing; left out when either run failed. Call it before
    ``_save_completions`` takes the SVG text out of the records.
    """
    from autosketch.svg import read_svg

    ours, theirs = ({r["case"]: r for r in records if r.get("ok") and r.get("variant") is None
                     and r["setup"] == setup and r.get("svg") is not None} for setup in SHAPE_KEPT_SETUPS)
    for case in ours.keys() & theirs.keys():
        full = read_svg(ours[case]["svg"].encode("utf-8"))  # never empty: it holds the input's strokes
        ours[case]["shape_kept"] = ink_chamfer(full, _read_completion(theirs[case]["svg"], full.viewbox))


# ----------------------------------------------------------------------------- worker


_GUIDES: dict[tuple[str, str | None], Any] = {}


def _guide_for(spec: RunSpec, shift: tuple[float, float] = (0.0, 0.0)):
    """The run's guide (cached per worker process: guides are stateless per request).

    shift: how far the case's ``guide.png`` is moved (``ImageGuide``'s ``shift``).
    """
    from autosketch.guide import make_guide

    settings = spec.settings
    if settings.case_guides and spec.case.guide is not None:
        key = ("image", str(spec.case.guide), shift)
    else:
        key = (settings.guide, None, shift)
    if key not in _GUIDES:
        _GUIDES[key] = make_guide("image", path=key[1], shift=shift) if key[0] == "image" else make_guide(key[0])
    return _GUIDES[key]


def variant_guide_shift(spec: RunSpec, variant: Sketch) -> tuple[float, float]:
    """The shift that lines the case's guide up with a variant's input (``register``).

    (0.0, 0.0) for plain runs and for runs without the case's guide.
    """
    from autosketch.svg import read_svg

    if spec.variant is None or not (spec.settings.case_guides and spec.case.guide is not None):
        return 0.0, 0.0
    return guide_shift(read_svg(spec.case.partial), variant)


def guide_label(case: Case, settings: EvalSettings) -> str:
    """Which guide a case's runs use, in words for the report."""
    if settings.case_guides and case.guide is not None:
        return "image (guide.png)"
    return settings.guide


def run_config(spec: RunSpec):
    """The ``CompletionConfig`` of a run and whether it gets the critic."""
    from autosketch.eval.ablations import configure
    from autosketch.pipeline import preset

    settings = spec.settings
    base = dataclasses.replace(preset(settings.preset), seed=settings.seed).with_overrides(
        iterations=settings.iterations, num_strokes=settings.strokes
    )
    return configure(spec.setup, base, settings.critic)


def _reset_peak_rss() -> bool:
    """Reset this process's peak RSS (Linux ``clear_refs``); False where that is impossible."""
    try:
        with open("/proc/self/clear_refs", "w") as handle:
            handle.write("5")
        return True
    except OSError:
        return False


def _peak_rss_mb() -> float:
    try:
        with open("/proc/self/status") as handle:
            for line in handle:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1e3
    except OSError:
        pass
    from autosketch.bench.complete import peak_rss_mb

    return peak_rss_mb()


def _failure(exc: BaseException) -> dict[str, Any]:
    message = " ".join(f"{type(exc).__name__}: {exc}".split())
    record: dict[str, Any] = {"ok": False, "error": message}
    if not isinstance(exc, AutosketchError):
        record["traceback"] = traceback.format_exc().strip().splitlines()[-TRACEBACK_LINES:]
    return record


def run_one(spec: RunSpec) -> dict[str, Any]:
    """Run and score one (case, set-up); never raises (a failure is recorded)."""
    started = time.perf_counter()
    per_run_peak = _reset_peak_rss()
    record: dict[str, Any] = {"case": spec.case.id, "setup": spec.setup, "variant": spec.variant, "run": spec.run_name}
    try:
        record.update(_complete_and_score(spec))
        record["ok"] = True
    except Exception as exc:  # noqa: BLE001 - any failure of one run is recorded; the rest go on
        record.update(_failure(exc))
    record["task_s"] = round(time.perf_counter() - started, 3)
    record["peak_rss_mb"] = round(_peak_rss_mb(), 1)
    record["peak_rss_scope"] = "run" if per_run_peak else "process"
    return record


def _complete_and_score(spec: RunSpec) -> dict[str, Any]:
    import torch

    from autosketch.eval.ablations import build_critic
    from autosketch.pipeline import SketchPipeline
    from autosketch.svg import read_svg, svg_text

    case = spec.case
    if case.problem:
        raise InputError(case.problem)
    partial = read_svg(spec.partial_path)
    heldout = read_svg(case.heldout) if case.heldout is not None else None
    config, with_critic = run_config(spec)
    critic, fallback = build_critic(spec.settings.critic) if with_critic else (None, None)
    shift = variant_guide_shift(spec, partial)
    pipeline = SketchPipeline(_guide_for(spec, shift), config, critic=critic, fallback_critic=fallback)
    result = pipeline(partial, case.prompt)
    svg = svg_text(result.sketch)
    scores = score_svg_text(partial, heldout, svg)
    report = result.report
    guide = np.round(np.clip(result.guide_image, 0.0, 1.0) * 255).astype(np.uint8)
    return {
        "scores": scores,
        "guide_shift": [round(v * side, 3) for v, side in zip(shift, (partial.viewbox.width, partial.viewbox.height))],
        "timings_s": report["timings_s"],
        "augmented_prompt": report.get("augmented_prompt"),
        "stage2": stage2_summary(report.get("stage2") or {}),
        "threads": torch.get_num_threads(),
        "svg": svg,
        "report": report,
        "guide_image": guide,
    }


def stage2_summary(stage2: dict[str, Any]) -> dict[str, Any]:
    """The pipeline's stage-2 report without its bulky rounds: how many ran, changed, failed."""
    rounds = stage2.get("rounds") or []
    errors = [r["error"] for r in rounds if isinstance(r, dict) and r.get("error")]
    changed = sum(bool(isinstance(r, dict) and (r.get("outcome") or {}).get("changed")) for r in rounds)
    summary = {k: v for k, v in stage2.items() if k != "rounds"}
    return summary | {"n_rounds": len(rounds), "changed_rounds": changed, "failed_rounds": len(errors),
                      "first_error": errors[0][:300] if errors else None}


class _LineGuide:
    """A guide of one horizontal line: for the worker's warm-up run only."""

    name = "line"

    def generate(self, request):
        from autosketch.guide.base import GuideResult

        height, width = request.size
        image = np.ones((height, width, 3), np.float32)
        image[height // 2 - 1 : height // 2 + 1, width // 8 : -width // 8] = 0.0
        return GuideResult(image=image, details={})


def _init_worker(threads: int, critic: str) -> None:
    """Set the worker's torch threads and warm it up, so no run pays first-call costs.

    The warm-up completes the bundled example once (a few strokes and steps, with the
    critic when the runs have one); lazy imports and first-call set-up then do not
    land in the first real run's timings. A failing warm-up is ignored: the runs report.
    """
    import torch

    torch.set_num_threads(threads)
    try:
        from autosketch.examples import example_path, example_prompt
        from autosketch.pipeline import SketchPipeline, preset
        from autosketch.svg import read_svg, svg_text

        config = preset("fast").with_overrides(num_strokes=4, iterations=3)
        # The analytic critic stands in for any critic: a warm-up never calls a VLM.
        warm_critic, _ = build_critic(DEFAULT_CRITIC if critic != NO_CRITIC else NO_CRITIC)
        pipeline = SketchPipeline(_LineGuide(), config, critic=warm_critic)
        svg_text(pipeline(read_svg(example_path("house")), example_prompt("house")).sketch)
    except Exception:  # noqa: BLE001 - the warm-up only saves time; real failures show in the runs
        pass


# ----------------------------------------------------------------------------- running


def plan_runs(cases: list[Case], ablations: list[str], variants: bool, settings: EvalSettings) -> list[RunSpec]:
    """Every run, case after case: the ablations, then (with ``variants``) each variant."""
    specs = []
    for case in cases:
        specs += [RunSpec(case, name, None, settings) for name in ablations]
        if variants:
            specs += [RunSpec(case, VARIANT_SETUP, name, settings) for name in case.variants]
    return specs


def execute(
    specs: list[RunSpec], jobs: int, threads: int, on_progress: ProgressCallback | None = None, critic: str = NO_CRITIC
) -> list[dict]:
    """Run ``specs`` on ``jobs`` worker processes; the records come back in ``specs`` order.

    A worker that dies (out of memory, a crash in native code) breaks the pool; the runs
    it took down are tried once more in a fresh pool, then recorded as failed.
    """
    records: dict[int, dict] = {}
    pending = list(range(len(specs)))
    context = multiprocessing.get_context("spawn")
    for attempt in range(2):
        broken: list[int] = []
        with futures.ProcessPoolExecutor(jobs, mp_context=context, initializer=_init_worker,
                                         initargs=(threads, critic)) as pool:
            submitted = {pool.submit(run_one, specs[i]): i for i in pending}
            for future in _completed(submitted, pool):
                i = submitted[future]
                try:
                    records[i] = future.result()
                except futures.process.BrokenProcessPool as exc:
                    if attempt == 0:
                        broken.append(i)
                        continue
                    records[i] = _lost(specs[i], exc)
                except Exception as exc:  # noqa: BLE001 - e.g. a result that cannot be pickled
                    records[i] = _lost(specs[i], exc)
                if on_progress is not None:
                    on_progress(len(records), len(specs), specs[i].label, bool(records[i].get("ok")))
        if not broken:
            break
        pending = sorted(broken)
    return [records[i] for i in range(len(specs))]


def _completed(submitted: dict, pool: futures.ProcessPoolExecutor):
    """``as_completed``; on Ctrl-C the runs not started yet are cancelled before it propagates."""
    try:
        yield from futures.as_completed(submitted)
    except KeyboardInterrupt:
        pool.shutdown(wait=False, cancel_futures=True)
        raise


def _lost(spec: RunSpec, exc: BaseException) -> dict:
    return {"case": spec.case.id, "setup": spec.setup, "variant": spec.variant, "run": spec.run_name, "ok": False,
            "error": " ".join(f"the worker process died or failed ({type(exc).__name__}: {exc})".split())}


def variant_checks(records: list[dict]) -> dict[str, Any]:
    """Did the new strokes move the way each variant's input did? Pass rates per property.

    Each variant run is compared with the plain ``full`` run of the same case (see
    ``VARIANT_RULES``). A check is not counted (``passed`` None, with a reason) when a
    run failed or drew nothing, when the variant's input did not move the statistic, or
    when the plain run's new strokes already were where the variant's input moved to.
    """
    plain = {r["case"]: r for r in records if r.get("ok") and r["variant"] is None and r["setup"] == VARIANT_SETUP}
    noise = shape_noise(records, plain)
    details = [_variant_check(record, plain.get(record["case"]), noise.get(record["case"], {}))
               for record in records if record.get("variant")]
    rates: dict[str, Any] = {}
    for name in VARIANT_NAMES:
        if any(d["variant"] == name for d in details):
            rates[name] = _rate([d for d in details if d["variant"] == name and d["passed"] is not None])
    rates["overall"] = _rate([d for d in details if d["passed"] is not None])
    return {"rules": {k: list(v) for k, v in VARIANT_RULES.items()}, "width_tolerance": WIDTH_TOLERANCE,
            "move_floors": dict(MOVE_FLOORS), "pass_rates": rates, "checks": details}


def shape_noise(records: list[dict], plain: dict[str, dict]) -> dict[str, dict[str, float]]:
    """Per case and shape statistic: the largest move of the new strokes' value between the
    plain run and a same-shape variant's run (``SAME_SHAPE_VARIANTS``); cases without such
    runs are left out."""
    noise: dict[str, dict[str, float]] = {}
    for record in records:
        base = plain.get(record["case"])
        if record.get("variant") not in SAME_SHAPE_VARIANTS or not record.get("ok") or base is None:
            continue
        new, plain_new = record["scores"].get("style_new"), base["scores"].get("style_new")
        if new is None or plain_new is None:
            continue
        case = noise.setdefault(record["case"], {})
        for statistic in SHAPE_STATISTICS:
            case[statistic] = max(case.get(statistic, 0.0), abs(new[statistic] - plain_new[statistic]))
    return noise


def _variant_check(record: dict, base: dict | None, noise: dict[str, float]) -> dict[str, Any]:
    variant = record["variant"]
    statistic, rule = VARIANT_RULES[variant]
    entry: dict[str, Any] = {"case": record["case"], "variant": variant, "statistic": statistic, "rule": rule}
    new = record["scores"].get("style_new") if record.get("ok") else None
    if new is None:
        return entry | {"passed": None, "reason": record.get("error") or "the variant's run drew no new strokes"}
    given = record["scores"]["style_input"][statistic]
    if rule == "match":
        ratio = new[statistic] / given
        return entry | {"new": new[statistic], "input": given, "ratio": ratio,
                        "passed": abs(ratio - 1.0) <= WIDTH_TOLERANCE}
    if base is None or base["scores"].get("style_new") is None:
        return entry | {"passed": None, "reason": "the plain partial's full run failed or drew nothing"}
    floor = MOVE_FLOORS[statistic]
    input_move = given - base["scores"]["style_input"][statistic]
    plain_new = base["scores"]["style_new"][statistic]
    new_move = new[statistic] - plain_new
    entry |= {"new": new[statistic], "plain_new": plain_new, "input": given,
              "plain_input": base["scores"]["style_input"][statistic], "input_move": input_move,
              "new_move": new_move, "input_moved_as_named": (input_move < 0) == (rule == "lower")}
    if abs(input_move) <= floor:
        return entry | {"passed": None, "reason": f"the variant's input moved {statistic} by {input_move:+.3f}, "
                                                  f"within the noise floor {floor}: nothing to follow"}
    if (plain_new - given) * np.sign(input_move) >= -floor:
        return entry | {"passed": None, "reason": f"the plain run's new strokes were already at {statistic} "
                                                  f"{plain_new:.3f}, at or past the variant input's {given:.3f}: "
                                                  "no room to follow it"}
    passed = bool(abs(new_move) > floor and (new_move > 0) == (input_move > 0))
    entry |= {"passed": passed, "matches_input": bool(abs(new[statistic] - given) <= floor)}
    if statistic in noise:
        # The same move on a run whose input kept its shape would be noise.
        entry |= {"noise": noise[statistic], "beyond_noise": passed and abs(new_move) > noise[statistic]}
    return entry


def _rate(checked: list[dict]) -> dict[str, Any]:
    passed = sum(bool(d["passed"]) for d in checked)
    matched = sum(bool(d.get("matches_input")) for d in checked)
    with_noise = [d for d in checked if "noise" in d]
    return {"passed": passed, "checked": len(checked), "rate": passed / len(checked) if checked else None,
            "matches_input": matched, "beyond_noise": sum(bool(d["beyond_noise"]) for d in with_noise),
            "noise_known": len(with_noise)}


def default_threads(jobs: int) -> int:
    """Torch threads per worker: the machine's cores shared among the workers."""
    return max(1, (os.cpu_count() or 1) // jobs)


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
    guide: str = "clipart",
    case_guides: bool = True,
    iterations: int | None = None,
    strokes: int | None = None,
    clip_model: str | None = None,
    dino_model: str | None = None,
    on_progress: ProgressCallback | None = None,
) -> dict[str, Any]:
    """Run the set-ups over every case in ``cases_dir``; write and return the results.

    Args:
        cases_dir: a case folder, or a folder of them (``cases.discover_cases``).
        out_dir: where the outputs go (created; existing result files are replaced).
        ablations: set-up names (``ablations.ABLATIONS``), in table order.
        variants: also run ``full`` on every style variant and check the style moved.
            ``full`` is then run on the plain partials too, even if not asked for.
        jobs: worker processes.
        preset, seed, critic, guide, case_guides, iterations, strokes: see ``EvalSettings``.
        clip_model, dino_model: ids or local folders for the optional model metrics
            (default: the AUTOSKETCH_CLIP_MODEL / AUTOSKETCH_DINO_MODEL variables).
        on_progress: called after each run with (done, total, label, ok).

    Returns:
        The results (what ``results.json`` holds, NaN as null).

    Raises:
        InputError: an unknown ablation, critic, guide or preset, bad ``jobs``, a
            missing cases folder, or an out_dir inside the cases folder.
    """
    from autosketch.eval import model_metrics, report
    from autosketch.eval.ablations import ABLATIONS
    from autosketch.guide import GUIDES
    from autosketch.pipeline import PRESETS

    names = check_ablations(list(ablations))
    if any(ABLATIONS[n].uses_critic for n in names):
        build_critic(critic)  # a bad name or a missing SDK fails here, before any run
    if preset not in PRESETS:
        raise InputError(f"unknown preset {preset!r}; choose one of: {', '.join(PRESETS)}")
    if guide not in GUIDES or guide == "image":
        raise InputError(f"unknown guide {guide!r} for cases without guide.png; choose one of: clipart, controlnet")
    if not isinstance(jobs, int) or jobs < 1:
        raise InputError(f"jobs must be a positive integer, got {jobs!r}")
    cases = discover_cases(cases_dir)
    out = Path(out_dir)
    if out.resolve().is_relative_to(Path(cases_dir).resolve()):
        raise InputError(f"output folder {out} is inside the cases folder {cases_dir}; choose another --out")
    writer = OutputWriter(path for case in cases for path in case.files())
    writer.folder(out, writes=OUTPUT_NAMES, what="--out folder")
    metrics_plan = model_metrics.plan(clip_model, dino_model)
    if variants and VARIANT_SETUP not in names and any(c.variants for c in cases):
        names.insert(0, VARIANT_SETUP)
    threads = default_threads(jobs)
    settings = EvalSettings(preset=preset, seed=seed, critic=critic, guide=guide, case_guides=case_guides,
                            iterations=iterations, strokes=strokes, threads=threads)
    specs = plan_runs(cases, names, variants, settings)
    started = time.perf_counter()
    records = execute(specs, jobs, threads, on_progress, critic)
    runs_s = time.perf_counter() - started

    add_shape_kept(records)
    guides, svgs = _save_completions(writer, out, records)
    metrics = model_metrics.evaluate(metrics_plan, cases, [(records[i], svg) for i, svg in svgs.items()])
    results = {
        "autosketch": __version__,
        "cases_dir": str(Path(cases_dir).resolve()),
        "settings": dataclasses.asdict(settings) | {"jobs": jobs, "cpu_count": os.cpu_count()},
        "ablations": {n: _description(n) for n in names},
        "cases": [c.as_dict() | {"guide_used": guide_label(c, settings)} for c in cases],
        "runs": records,
        "variants": variant_checks(records) if variants else None,
        "model_metrics": metrics,
        "runs_wall_s": round(runs_s, 2),
    }
    results["summary"] = report.summarize(results)
    results["notes"] = report.notes(results)
    results["wall_s"] = round(time.perf_counter() - started, 2)
    results = json_ready(results)
    report.write_outputs(writer, out, results, cases, guides, svgs)
    return results


def _description(name: str) -> str:
    from autosketch.eval.ablations import ABLATIONS

    return ABLATIONS[name].description


def _save_completions(writer: OutputWriter, out: Path, records: list[dict]) -> tuple[dict[tuple[str, str], np.ndarray], dict[int, str]]:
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
