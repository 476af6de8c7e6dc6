"""The eval's summary statistics per set-up, and ``full`` against each other set-up.

The summary is computed from the run records alone (``harness.run_eval`` results), so
it can be recomputed from a ``results.json``. Means and medians are over the runs that
finished and have the number (chamfer and style distance are undefined for a run that
drew nothing; such runs count in ``n_new`` and F1 as 0 but not in those two).

F1 is reported at two hit radii: the reference scorer's 3 % of the diagonal (``f1``) and
the strict 1 % (``f1_strict``, ``scoring.STRICT_TAU_FRAC``). Where the eval ran both
``full`` and ``stage1-only``, the summary also compares them (``stage2_against_stage1``):
shape kept (``scoring.add_shape_kept``) and the cases where stage 2 lost F1 at 1 %.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from autosketch.eval.metrics import TAU_FRAC
from autosketch.eval.scoring import SHAPE_KEPT_SETUPS, STRICT_TAU_FRAC

# Metrics summarised per set-up: name -> (where in a run record, better: +1 higher, -1 lower, 0 neither).
METRICS: dict[str, tuple[tuple[str, ...], int]] = {
    "f1": (("scores", "f1"), +1),
    "recall": (("scores", "recall"), +1),
    "precision": (("scores", "precision"), +1),
    "f1_strict": (("scores", "f1_strict"), +1),
    "recall_strict": (("scores", "recall_strict"), +1),
    "precision_strict": (("scores", "precision_strict"), +1),
    "chamfer": (("scores", "chamfer"), -1),
    "redraw": (("scores", "redraw"), -1),
    "style_dist": (("scores", "style_dist"), -1),
    "n_new": (("scores", "n_new"), 0),
    "input_preserved": (("scores", "input_preserved"), 0),  # must be 1.0: checked, not compared
    "seconds": (("timings_s", "total"), -1),
    "stage1_s": (("timings_s", "stage1"), 0),
    "stage2_s": (("timings_s", "stage2"), 0),
    "peak_rss_mb": (("peak_rss_mb",), 0),
    "clip": (("model_metrics", "clip"), +1),
    "dino": (("model_metrics", "dino"), +1),
    "dreamsim": (("model_metrics", "dreamsim"), -1),
}
# The hit radii of F1 in headings: "1 %" and "3 %" of the diagonal.
STRICT_RADIUS = f"{STRICT_TAU_FRAC * 100:g} %"
RADIUS = f"{TAU_FRAC * 100:g} %"
# The plain ``full`` runs are "ours" in every comparison.
OURS = "full"
# Stage 2's result is compared with this set-up's (stage 1's result, the same up to stage 2).
STAGE1_ONLY = SHAPE_KEPT_SETUPS[1]
# ``full`` "loses" a case to ``stage1-only`` when its F1 at the strict radius is lower by
# more than this (stage 2 moved new lines off the artist's); results.md names each such case.
STRICT_F1_LOSS = 0.02


def metric_value(record: dict, path: tuple[str, ...]) -> float | None:
    """The finite number at ``path`` (keys) in ``record``, or None (missing, not a number, NaN)."""
    value: Any = record
    for key in path:
        if not isinstance(value, dict) or key not in value:
            return None
        value = value[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)


def _stats(values: list[float]) -> dict[str, Any]:
    if not values:
        return {"mean": None, "median": None, "n": 0}
    return {"mean": float(np.mean(values)), "median": float(np.median(values)), "n": len(values)}


def plain_runs(results: dict, setup: str) -> list[dict]:
    """The runs of ``setup`` on the plain partial sketches (variants excluded)."""
    return [r for r in results["runs"] if r["setup"] == setup and r.get("variant") is None]


def summarize(results: dict) -> dict[str, Any]:
    """Per set-up: runs, failures and mean/median/n of every metric; the artist's row."""
    table: dict[str, Any] = {}
    for name in results["ablations"]:
        runs = plain_runs(results, name)
        ok = [r for r in runs if r.get("ok")]
        entry: dict[str, Any] = {"runs": len(runs), "ok": len(ok), "failed": len(runs) - len(ok)}
        for metric, (path, _) in METRICS.items():
            entry[metric] = _stats([v for r in ok if (v := metric_value(r, path)) is not None])
        entry["input_intact"] = {
            "verbatim_share": _share([bool(r["scores"].get("input_verbatim")) for r in ok]),
            "preserved_min": min((r["scores"]["input_preserved"] for r in ok), default=None),
        }
        table[name] = entry
    # What the true held-out strokes score (the same in every run of a case).
    per_case: dict[str, dict] = {}
    for record in results["runs"]:
        if record.get("ok") and record.get("variant") is None:
            per_case.setdefault(record["case"], record["scores"])
    oracle = {
        key: _stats([v for s in per_case.values() if (v := metric_value(s, (key,))) is not None])
        for key in ("style_dist_oracle", "redraw_oracle")
    }
    return {
        "setups": table,
        "oracle": oracle,
        "stage2_against_stage1": stage2_against_stage1(results),
        "candidates": candidate_ranking(results),
    }


def candidate_ranking(results: dict) -> dict[str, Any] | None:
    """Does the ranking of ``--candidates`` mean something? Over the plain ``full`` runs with
    candidates: the runs, and those whose ranked best has F1 (at both radii) at least
    the median candidate's, with each run's best, median and F1s by rank.

    None when no run made several candidates.
    """
    runs = [r for r in plain_runs(results, OURS) if r.get("ok") and r["scores"].get("candidates")]
    if not runs:
        return None
    per_case = {}
    for record in runs:
        ranked = record["scores"]["candidates"]
        entry = {}
        for metric in ("f1", "f1_strict"):
            values = [c[metric] for c in ranked if c[metric] is not None and math.isfinite(c[metric])]
            if len(values) == len(ranked):  # every candidate scored (a held-out file)
                entry[metric] = {"best": values[0], "median": float(np.median(values)), "by_rank": values}
        per_case[record["case"]] = entry
    return {
        "runs": len(runs),
        "best_at_least_median": {
            metric: sum(e[metric]["best"] >= e[metric]["median"] for e in per_case.values() if metric in e)
            for metric in ("f1", "f1_strict")
        },
        "per_case": per_case,
    }


def stage2_against_stage1(results: dict) -> dict[str, Any] | None:
    """``full`` against ``stage1-only`` per case: shape kept and F1 at the strict radius.

    Returns:
        None when the eval did not run both set-ups; else ``shape_kept`` (mean, median,
        n and ``per_case``: the ``full`` run's ``shape_kept``, None where undefined),
        ``f1_strict_loss_limit`` (STRICT_F1_LOSS), ``cases`` (how many cases have both
        F1s) and ``f1_strict_losses``: the cases where ``full``'s F1 at the strict
        radius is lower by more than the limit, each with both F1s and the loss.
    """
    if OURS not in results["ablations"] or STAGE1_ONLY not in results["ablations"]:
        return None
    ours = {r["case"]: r for r in plain_runs(results, OURS) if r.get("ok")}
    theirs = {r["case"]: r for r in plain_runs(results, STAGE1_ONLY) if r.get("ok")}
    shared = [c["id"] for c in results["cases"] if c["id"] in ours and c["id"] in theirs]
    kept = {case: metric_value(ours[case], ("shape_kept",)) for case in shared}
    pairs = {
        case: (a, b)
        for case in shared
        if (a := metric_value(ours[case], ("scores", "f1_strict"))) is not None
        and (b := metric_value(theirs[case], ("scores", "f1_strict"))) is not None
    }
    losses = [
        {"case": case, OURS: a, STAGE1_ONLY: b, "loss": b - a}
        for case, (a, b) in pairs.items()
        if b - a > STRICT_F1_LOSS
    ]
    return {
        "shape_kept": _stats([v for v in kept.values() if v is not None]) | {"per_case": kept},
        "f1_strict_loss_limit": STRICT_F1_LOSS,
        "cases": len(pairs),
        "f1_strict_losses": losses,
    }


def _share(flags: list[bool]) -> float | None:
    return sum(flags) / len(flags) if flags else None


def paired_comparison(results: dict, other: str) -> dict[str, dict[str, Any]]:
    """``full`` against ``other`` on the cases where both finished: metric -> means and who wins."""
    ours = {r["case"]: r for r in plain_runs(results, OURS) if r.get("ok")}
    theirs = {r["case"]: r for r in plain_runs(results, other) if r.get("ok")}
    shared = sorted(ours.keys() & theirs.keys())
    comparison = {}
    for metric, (path, better) in METRICS.items():
        if better == 0:
            continue
        pairs = [
            (a, b)
            for c in shared
            if (a := metric_value(ours[c], path)) is not None and (b := metric_value(theirs[c], path)) is not None
        ]
        if not pairs:
            continue
        mine, yours = float(np.mean([a for a, _ in pairs])), float(np.mean([b for _, b in pairs]))
        verdict = "better" if (mine - yours) * better > 0 else "worse" if (mine - yours) * better < 0 else "tied"
        comparison[metric] = {"ours": mine, "theirs": yours, "cases": len(pairs), "verdict": verdict}
    return comparison
