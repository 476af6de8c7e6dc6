"""Style-variant checks over several seeds: ``autosketch eval-seeds``.

One completion's shape statistics depend on its seed as much as on its input (a median
over the three or four new strokes long enough to measure), so a single ``autosketch
eval --variants`` run cannot tell a small move of the input from noise. This module
combines the ``results.json`` of runs with different seeds: each run's new-stroke and
input statistics are averaged over the seeds in which it drew measurable strokes, and
the harness's own checks (``variants.variant_checks``, noise floor and same-shape noise
included) are made on those means.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from autosketch.errors import InputError
from autosketch.eval.variants import variant_checks
from autosketch.jsontext import read_json

# The score entries that are averaged (the style statistics the checks read).
AVERAGED_SCORES = ("style_new", "style_input")


def load_results(path: str | Path) -> dict[str, Any]:
    """One ``results.json`` written by ``autosketch eval``.

    Raises:
        InputError: the file is missing, is not JSON, or is not an eval's results.
    """
    path = Path(path)
    try:
        text = path.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{path}: no such file (give the results.json of an autosketch eval run)") from None
    except OSError as exc:
        raise InputError(f"{path}: not a readable results.json ({type(exc).__name__})") from None
    results = read_json(text, str(path))
    if not isinstance(results, dict) or not isinstance(results.get("runs"), list) or "settings" not in results:
        raise InputError(f"{path}: not the results.json of an autosketch eval run")
    return results


def seed_mean_records(results: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One record per (case, set-up, variant) with its style statistics averaged over seeds.

    A run counts in a seed's mean only where it finished and drew measurable strokes;
    a record with no such seed is not ``ok``.
    """
    grouped: dict[tuple, list[dict]] = {}
    for result in results:
        for run in result["runs"]:
            key = (run.get("case"), run.get("setup"), run.get("variant"))
            grouped.setdefault(key, []).append(run)
    records = []
    for (case, setup, variant), runs in grouped.items():
        usable = [r for r in runs if r.get("ok") and all((r.get("scores") or {}).get(k) for k in AVERAGED_SCORES)]
        record: dict[str, Any] = {
            "case": case,
            "setup": setup,
            "variant": variant,
            "seeds": len(usable),
            "ok": bool(usable),
        }
        if usable:
            record["scores"] = {
                name: {
                    stat: float(np.mean([r["scores"][name][stat] for r in usable]))
                    for stat in usable[0]["scores"][name]
                }
                for name in AVERAGED_SCORES
            }
        else:
            record["error"] = "no seed's run drew measurable new strokes"
        records.append(record)
    return records


def variant_checks_over_seeds(results: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """``variants.variant_checks`` on the seed means of several eval results.

    Raises:
        InputError: fewer than two results, the same seed twice, or no variant runs.
    """
    if len(results) < 2:
        raise InputError("give the results.json of at least two autosketch eval runs with different seeds")
    seeds = [r["settings"].get("seed") for r in results]
    if len(set(seeds)) < len(seeds):
        raise InputError(f"the results repeat a seed ({', '.join(str(s) for s in seeds)}); each run needs its own seed")
    if not all(any(record.get("variant") for record in r["runs"]) for r in results):
        raise InputError("every results.json must come from an eval run with the style variants (variants=True)")
    checks = variant_checks(seed_mean_records(results))
    return {"seeds": seeds, **checks}
