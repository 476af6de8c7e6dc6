"""``results.md``: the settings, the set-up table, per-case tables, stage 2 against stage 1,
the style-variant checks, the model metrics, notes and failures."""

from __future__ import annotations

from typing import Any

import numpy as np

from autosketch.eval.notes import strict_f1_loss_line
from autosketch.eval.summary import OURS, RADIUS, STAGE1_ONLY, STRICT_RADIUS, metric_value, plain_runs

# The table's columns: (metric, heading, number format).
TABLE_COLUMNS = (
    ("f1_strict", f"F1 at {STRICT_RADIUS}", "{:.3f}"),
    ("f1", f"F1 at {RADIUS}", "{:.3f}"),
    ("chamfer", "chamfer (/diag)", "{:.4f}"),
    ("redraw", "redraw", "{:.3f}"),
    ("style_dist", "style dist", "{:.3f}"),
    ("n_new", "new strokes", "{:.0f}"),
    ("seconds", "seconds", "{:.1f}"),
    ("peak_rss_mb", "peak MB", "{:.0f}"),
)
MODEL_COLUMNS = (("clip", "CLIP score", "{:.3f}"), ("dino", "DINO sim", "{:.3f}"), ("dreamsim", "DreamSim", "{:.3f}"))


def _fmt(stats: dict, fmt: str) -> str:
    if stats["mean"] is None:
        return "–"
    return f"{fmt.format(stats['mean'])} / {fmt.format(stats['median'])}"


def markdown(results: dict) -> str:
    """``results.md``: the settings, the set-up table, the artist's row, variants and notes."""
    summary = results["summary"]
    settings = results["settings"]
    metrics = results.get("model_metrics") or {}
    lines = [
        "# autosketch eval",
        "",
        f"{len(results['cases'])} cases from `{results['cases_dir']}`; preset `{settings['preset']}`"
        f"{_overrides(settings)}, seed {settings['seed']}, critic `{settings['critic']}`, "
        f"{settings['jobs']} job(s) × {settings['threads']} torch thread(s); runs took {results['runs_wall_s']:.0f} s "
        f"in all. Each cell is mean / median over the cases; chamfer is a fraction of the canvas diagonal; "
        f"seconds is one completion (guide, stage 1, stage 2).",
        "",
        *setup_table(results),
    ]
    lines += ["", "Set-ups: " + "; ".join(f"`{n}`: {d}" for n, d in results["ablations"].items()) + "."]
    lines += _per_case_tables(results)
    if summary.get("stage2_against_stage1"):
        lines += _stage2_section(summary["stage2_against_stage1"], results)
    if results.get("variants"):
        lines += variant_table(results["variants"]) + _guide_shifts(results["runs"])
    lines += ["", "## Model metrics", ""]
    for name in ("clip", "dino", "dreamsim"):
        info = metrics.get(name) or {"status": "skipped", "reason": "not planned"}
        line = f"- {name}: " + (
            f"computed with `{info['model']}`" if info["status"] == "computed" else f"skipped: {info['reason']}"
        )
        reference = info.get("reference") or {}
        for which in ("full", "partial"):
            values = [r[which] for r in reference.values() if which in r]
            if values:
                line += f"; the {which} sketches score {np.mean(values):.3f} (mean)"
        lines.append(line)
    lines += ["", "## Notes", ""] + [f"- {n}" for n in results["notes"] or ["none."]]
    failed = [r for r in results["runs"] if not r.get("ok")]
    if failed:
        lines += ["", "## Failures", ""] + [f"- {r['case']}/{r['run']}: {r['error']}" for r in failed]
    sheet = (
        f"`sheet.png`: one row per case: input, guide, then each set-up (new strokes red; F1 at {STRICT_RADIUS} "
        f"and at {RADIUS}, style distance and new strokes under each)."
    )
    if results.get("variants"):
        sheet += " `variants.png`: the `full` set-up on the plain partial and on each style variant."
    lines += ["", sheet, ""]
    return "\n".join(lines)


def setup_table(results: dict) -> list[str]:
    """The set-up table: each set-up's runs and metrics (mean / median), then the artist's row."""
    summary = results["summary"]
    metrics = results.get("model_metrics") or {}
    computed = [c for c in MODEL_COLUMNS if (metrics.get(c[0]) or {}).get("status") == "computed"]
    columns = list(TABLE_COLUMNS) + computed
    lines = [
        "| set-up | runs ok | " + " | ".join(h for _, h, _ in columns) + " | input intact |",
        "|---|---:|" + "---:|" * len(columns) + "---:|",
    ]
    for name, entry in summary["setups"].items():
        intact = entry["input_intact"]["verbatim_share"]
        cells = [_fmt(entry[m], f) for m, _, f in columns]
        lines.append(
            f"| `{name}` | {entry['ok']}/{entry['runs']} | "
            + " | ".join(cells)
            + f" | {'–' if intact is None else f'{intact:.0%}'} |"
        )
    oracle = summary["oracle"]
    perfect = "1.000 / 1.000"  # F1 at either radius
    artist = [
        perfect,
        perfect,
        "0 / 0",
        _fmt(oracle["redraw_oracle"], "{:.3f}"),
        _fmt(oracle["style_dist_oracle"], "{:.3f}"),
    ]
    lines.append(
        "| artist (held-out strokes) | – | " + " | ".join(artist + ["–"] * (len(columns) - len(artist))) + " | – |"
    )
    return lines


def _overrides(settings: dict) -> str:
    parts = [f"{k} {settings[k]}" for k in ("iterations", "strokes") if settings.get(k) is not None]
    return f" ({', '.join(parts)})" if parts else ""


# The per-case tables: (metric, heading, number format).
PER_CASE_TABLES = (
    ("f1_strict", f"F1 at {STRICT_RADIUS}", "{:.3f}"),
    ("f1", f"F1 at {RADIUS}", "{:.3f}"),
    ("style_dist", "Style distance", "{:.3f}"),
)


def _per_case_tables(results: dict) -> list[str]:
    lines = []
    for metric, heading, fmt in PER_CASE_TABLES:
        lines += ["", f"## {heading} per case", "", *per_case_table(results, metric, fmt)]
    return lines


def per_case_table(results: dict, metric: str, fmt: str) -> list[str]:
    """One metric of every case (rows) under each set-up (columns), on the plain partial sketches."""
    names = list(results["ablations"])
    lines = ["| case | " + " | ".join(f"`{n}`" for n in names) + " |", "|---|" + "---:|" * len(names)]
    for case in (c["id"] for c in results["cases"]):
        cells = []
        for name in names:
            run = next((r for r in plain_runs(results, name) if r["case"] == case), None)
            value = metric_value(run, ("scores", metric)) if run and run.get("ok") else None
            cells.append("failed" if run and not run.get("ok") else "–" if value is None else fmt.format(value))
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return lines


def _stage2_section(comparison: dict[str, Any], results: dict) -> list[str]:
    """Markdown lines of ``stage2_against_stage1``: the loss line, shape kept, the per-case table."""
    kept = comparison["shape_kept"]
    lines = [
        "",
        f"## Stage 2 against stage 1 (`{OURS}` vs `{STAGE1_ONLY}`)",
        "",
        f"**{strict_f1_loss_line(comparison)}**",
        "",
        f"Shape kept: the chamfer between the new strokes of `{OURS}` and those of `{STAGE1_ONLY}` in this run "
        f"(a fraction of the diagonal: how far stage 2 moved stage 1's content), mean / median "
        f"{_fmt(kept, '{:.4f}')} over {kept['n']} cases.",
        "",
        f"| case | F1 at {STRICT_RADIUS} `{OURS}` | F1 at {STRICT_RADIUS} `{STAGE1_ONLY}` | shape kept |",
        "|---|---:|---:|---:|",
    ]
    runs = {(r["case"], r["setup"]): r for r in results["runs"] if r.get("ok") and r.get("variant") is None}
    for case, value in kept["per_case"].items():
        f1s = [metric_value(runs[(case, name)], ("scores", "f1_strict")) for name in (OURS, STAGE1_ONLY)]
        cells = ["–" if v is None else f"{v:.3f}" for v in f1s] + ["–" if value is None else f"{value:.4f}"]
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return lines


def variant_table(variants: dict) -> list[str]:
    """Markdown lines of the style-variant checks (what ``variants.variant_checks`` returns)."""
    tol = variants["width_tolerance"]
    lines = [
        "",
        "## Style variants (`full` on each variant)",
        "",
        f"thick/thin: the new strokes' median width is within ±{tol:.0%} of the variant input's. The others: "
        "the new strokes' statistic moved (from the plain partial's run) the way the variant's input moved "
        "(from the plain partial), each by more than the statistic's noise floor "
        + ", ".join(f"{k} {v}" for k, v in variants["move_floors"].items())
        + "; a check is not counted where the input did not move, or where the plain run's new strokes "
        "already were at or past where the variant's input moved to (no room to follow it). "
        '"At the input\'s value": counted checks whose '
        "new strokes ended within that floor of the variant input's value (moved or not; not a pass). "
        '"Beyond the case\'s noise": passed shape checks (wobble, cornerness) whose new strokes moved more than '
        "they did on the same case's thick, thin and faint variants, whose inputs keep the partial's shape "
        "(there, any move of the new strokes' shape is run-to-run noise).",
        "",
        "| property | statistic | named direction | passed | not counted | rate | at the input's value "
        "| beyond the case's noise |",
        "|---|---|---|---:|---:|---:|---:|---:|",
    ]
    for name, rate in variants["pass_rates"].items():
        if name == "overall":
            continue
        statistic, rule = variants["rules"][name]
        skipped = sum(1 for c in variants["checks"] if c["variant"] == name and c["passed"] is None)
        matched = "–" if rule == "match" else _matched(rate)
        lines.append(
            f"| {name} | {statistic} | {rule} | {rate['passed']}/{rate['checked']} | {skipped} | "
            f"{_percent(rate)} | {matched} | {_beyond_noise(rate)} |"
        )
    overall = variants["pass_rates"]["overall"]
    skipped = sum(1 for c in variants["checks"] if c["passed"] is None)
    moved = [c for c in variants["checks"] if c["passed"] is not None and c["rule"] != "match"]
    matched = f"{sum(bool(c.get('matches_input')) for c in moved)}/{len(moved)}" if moved else "–"
    lines.append(
        f"| **overall** | | | {overall['passed']}/{overall['checked']} | {skipped} | {_percent(overall)} | "
        f"{matched} | {_beyond_noise(overall)} |"
    )
    return lines


def _guide_shifts(runs: list[dict]) -> list[str]:
    """Which variant runs had the case's guide moved onto their input (``eval.register``)."""
    moved: dict[str, list[str]] = {}
    for run in runs:
        if run.get("variant") and any(run.get("guide_shift") or ()):
            moved.setdefault(run["case"], []).append(
                f"{run['variant']} ({run['guide_shift'][0]:+.1f}, {run['guide_shift'][1]:+.1f})"
            )
    if not moved:
        return []
    return [
        "",
        "Variant inputs drawn away from the partial's spot, with the case's guide moved onto them "
        "(user units, measured from the ink): "
        + "; ".join(f"{case}: {', '.join(v)}" for case, v in moved.items())
        + ".",
    ]


def _beyond_noise(rate: dict) -> str:
    """Passed checks beyond the case's shape noise, of the checks whose noise is known."""
    return f"{rate['beyond_noise']}/{rate['noise_known']}" if rate.get("noise_known") else "–"


def _matched(rate: dict) -> str:
    """Checks at the variant input's value (thick/thin, judged on it already, show –)."""
    return "–" if not rate["checked"] else f"{rate.get('matches_input', 0)}/{rate['checked']}"


def _percent(rate: dict) -> str:
    return "–" if rate["rate"] is None else f"{rate['rate']:.0%}"
