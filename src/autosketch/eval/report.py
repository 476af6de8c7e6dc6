"""The eval report: summary statistics, ``results.md``, ``sheet.png`` and ``variants.png``.

The summary is computed from the run records alone (``harness.run_eval`` results), so
it can be recomputed from a ``results.json``. Means and medians are over the runs that
finished and have the number (chamfer and style distance are undefined for a run that
drew nothing; such runs count in ``n_new`` and F1 as 0 but not in those two).

F1 is reported at two hit radii: the reference scorer's 3 % of the diagonal (``f1``) and
the strict 1 % (``f1_strict``, ``harness.STRICT_TAU_FRAC``). Where the eval ran both
``full`` and ``stage1-only``, the summary also compares them (``stage2_against_stage1``):
shape kept (``harness.add_shape_kept``) and the cases where stage 2 lost F1 at 1 %.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from autosketch.eval.cases import VARIANT_NAMES
from autosketch.eval.harness import SHAPE_KEPT_SETUPS, STRICT_TAU_FRAC
from autosketch.eval.metrics import TAU_FRAC
from autosketch.fileio import OutputWriter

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
# The plain ``full`` runs are "ours" in every comparison.
OURS = "full"
# Stage 2's result is compared with this set-up's (stage 1's result, the same up to stage 2).
STAGE1_ONLY = SHAPE_KEPT_SETUPS[1]
# ``full`` "loses" a case to ``stage1-only`` when its F1 at the strict radius is lower by
# more than this (stage 2 moved new lines off the artist's); results.md names each such case.
STRICT_F1_LOSS = 0.02

# Contact sheet geometry (px) and colours.
CELL = 180
PAD = 6
LABEL_H = 18
CAPTION_H = 16  # one line of a caption
# Caption lines under a cell: F1 at both radii; style distance and new strokes.
CAPTION_LINES = 2
ROW_LABEL_W = 120
NEW_STROKE_RED = (0.85, 0.1, 0.1)
FAILED_FILL = (1.0, 0.88, 0.88)


def _get(record: dict, path: tuple[str, ...]) -> float | None:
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
            entry[metric] = _stats([v for r in ok if (v := _get(r, path)) is not None])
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
        key: _stats([v for s in per_case.values() if (v := _get(s, (key,))) is not None])
        for key in ("style_dist_oracle", "redraw_oracle")
    }
    return {"setups": table, "oracle": oracle, "stage2_against_stage1": stage2_against_stage1(results)}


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
    kept = {case: _get(ours[case], ("shape_kept",)) for case in shared}
    pairs = {case: (a, b) for case in shared if (a := _get(ours[case], ("scores", "f1_strict"))) is not None
             and (b := _get(theirs[case], ("scores", "f1_strict"))) is not None}
    losses = [{"case": case, OURS: a, STAGE1_ONLY: b, "loss": b - a}
              for case, (a, b) in pairs.items() if b - a > STRICT_F1_LOSS]
    return {"shape_kept": _stats([v for v in kept.values() if v is not None]) | {"per_case": kept},
            "f1_strict_loss_limit": STRICT_F1_LOSS, "cases": len(pairs), "f1_strict_losses": losses}


def strict_f1_loss_line(comparison: dict[str, Any]) -> str:
    """One sentence naming each case where ``full`` loses F1 at the strict radius (or none)."""
    losses = comparison["f1_strict_losses"]
    head = (f"`{OURS}` loses more than {comparison['f1_strict_loss_limit']} F1 at {STRICT_RADIUS} to "
            f"`{STAGE1_ONLY}` on ")
    if not losses:
        return head + f"none of the {comparison['cases']} cases both finished."
    named = ", ".join(f"{d['case']} ({d[OURS]:.3f} vs {d[STAGE1_ONLY]:.3f})" for d in losses)
    return head + f"{len(losses)} of {comparison['cases']} cases: {named}."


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
        pairs = [(a, b) for c in shared if (a := _get(ours[c], path)) is not None and (b := _get(theirs[c], path)) is not None]
        if not pairs:
            continue
        mine, yours = float(np.mean([a for a, _ in pairs])), float(np.mean([b for _, b in pairs]))
        verdict = "better" if (mine - yours) * better > 0 else "worse" if (mine - yours) * better < 0 else "tied"
        comparison[metric] = {"ours": mine, "theirs": yours, "cases": len(pairs), "verdict": verdict}
    return comparison


def notes(results: dict) -> list[str]:
    """Short automatic remarks: where ours does not beat an ablation, broken inputs, failures."""
    lines = []
    names = list(results["ablations"])
    if OURS in names:
        for other in names:
            if other == OURS:
                continue
            comparison = paired_comparison(results, other)
            worse = {m: c for m, c in comparison.items() if c["verdict"] == "worse"}
            tied = [m for m, c in comparison.items() if c["verdict"] == "tied"]
            if worse or tied:
                parts = ", ".join(f"{m} ({c['ours']:.4g} vs {c['theirs']:.4g})" for m, c in worse.items())
                text = f"`full` does not beat `{other}`" + (f": worse on {parts}" if worse else "")
                if tied:
                    text += (";" if worse else ":") + f" tied on {', '.join(tied)}"
                cases = max(c["cases"] for c in comparison.values())
                lines.append(f"{text} (means over the {cases} cases both finished).")
    for record in results["runs"]:
        scores = record.get("scores") if record.get("ok") else None
        if scores and (scores.get("input_preserved") != 1.0 or not scores.get("input_verbatim")):
            lines.append(
                f"input not intact in {record['case']}/{record['run']}: preserved {scores.get('input_preserved')}, "
                f"verbatim {scores.get('input_verbatim')}."
            )
    styled = [r for r in results["runs"] if r.get("ok") and (r.get("stage2") or {}).get("ran")]
    idle = [r for r in styled if not r["stage2"].get("changed_rounds")]
    if idle:
        error = next((r["stage2"]["first_error"] for r in idle if r["stage2"].get("first_error")), None)
        lines.append(f"stage 2 ran in {len(styled)} runs and changed nothing in {len(idle)} of them"
                     + (f" (first error: {error})" if error else "") + ".")
    comparison = stage2_against_stage1(results)
    if comparison is not None and comparison["f1_strict_losses"]:
        lines.append(strict_f1_loss_line(comparison))
    failed = [r for r in results["runs"] if not r.get("ok")]
    if failed:
        lines.append(f"{len(failed)} of {len(results['runs'])} runs failed (listed under Failures).")
    settings = results["settings"]
    if "fixed-aug" in names and all(c.get("guide_used", "").startswith("image") for c in results["cases"]):
        lines.append("`fixed-aug` only changes the prompt, which the image guide (guide.png) does not read: "
                     "differences from `full` can come only from the critic's stage 2 reading the prompt.")
    if settings.get("critic") == "none":
        lines.append("run with `--critic none`: no set-up had a style description or stage 2 (`full` = `stage1-only`).")
    return lines


def _fmt(stats: dict, fmt: str) -> str:
    if stats["mean"] is None:
        return "–"
    return f"{fmt.format(stats['mean'])} / {fmt.format(stats['median'])}"


def markdown(results: dict) -> str:
    """``results.md``: the settings, the set-up table, the artist's row, variants and notes."""
    summary = results["summary"]
    settings = results["settings"]
    metrics = results.get("model_metrics") or {}
    computed = [c for c in MODEL_COLUMNS if (metrics.get(c[0]) or {}).get("status") == "computed"]
    columns = list(TABLE_COLUMNS) + computed
    lines = [
        "# autosketch eval",
        "",
        f"{len(results['cases'])} cases from `{results['cases_dir']}`; preset `{settings['preset']}`"
        f"{_overrides(settings)}, seed {settings['seed']}, critic `{settings['critic']}`, "
        f"{settings['jobs']} job(s) × {settings['threads']} torch thread(s); runs took {results['runs_wall_s']:.0f} s "
        f"in all. Each cell is mean / median over the cases; chamfer is a fraction of the canvas diagonal; "
        f"seconds is one completion (guide, stage 1, stage 2).",
        "",
        "| set-up | runs ok | " + " | ".join(h for _, h, _ in columns) + " | input intact |",
        "|---|---:|" + "---:|" * len(columns) + "---:|",
    ]
    for name, entry in summary["setups"].items():
        intact = entry["input_intact"]["verbatim_share"]
        cells = [_fmt(entry[m], f) for m, _, f in columns]
        lines.append(f"| `{name}` | {entry['ok']}/{entry['runs']} | " + " | ".join(cells)
                     + f" | {'–' if intact is None else f'{intact:.0%}'} |")
    oracle = summary["oracle"]
    perfect = "1.000 / 1.000"  # F1 at either radius
    artist = [perfect, perfect, "0 / 0", _fmt(oracle["redraw_oracle"], "{:.3f}"),
              _fmt(oracle["style_dist_oracle"], "{:.3f}")]
    lines.append("| artist (held-out strokes) | – | " + " | ".join(artist + ["–"] * (len(columns) - len(artist))) + " | – |")
    lines += ["", "Set-ups: " + "; ".join(f"`{n}`: {d}" for n, d in results["ablations"].items()) + "."]
    lines += _per_case_tables(results)
    if summary.get("stage2_against_stage1"):
        lines += _stage2_section(summary["stage2_against_stage1"], results)
    if results.get("variants"):
        lines += variant_table(results["variants"]) + _guide_shifts(results["runs"])
    lines += ["", "## Model metrics", ""]
    for name in ("clip", "dino", "dreamsim"):
        info = metrics.get(name) or {"status": "skipped", "reason": "not planned"}
        line = f"- {name}: " + (f"computed with `{info['model']}`" if info["status"] == "computed"
                                else f"skipped: {info['reason']}")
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
    sheet = (f"`sheet.png`: one row per case: input, guide, then each set-up (new strokes red; F1 at {STRICT_RADIUS} "
             f"and at {RADIUS}, style distance and new strokes under each).")
    if results.get("variants"):
        sheet += " `variants.png`: the `full` set-up on the plain partial and on each style variant."
    lines += ["", sheet, ""]
    return "\n".join(lines)


def _overrides(settings: dict) -> str:
    parts = [f"{k} {settings[k]}" for k in ("iterations", "strokes") if settings.get(k) is not None]
    return f" ({', '.join(parts)})" if parts else ""


def _per_case_tables(results: dict) -> list[str]:
    names = list(results["ablations"])
    cases = [c["id"] for c in results["cases"]]
    lines = []
    tables = (("f1_strict", f"F1 at {STRICT_RADIUS}", "{:.3f}"), ("f1", f"F1 at {RADIUS}", "{:.3f}"),
              ("style_dist", "Style distance", "{:.3f}"))
    for metric, heading, fmt in tables:
        lines += ["", f"## {heading} per case", "", "| case | " + " | ".join(f"`{n}`" for n in names) + " |",
                  "|---|" + "---:|" * len(names)]
        for case in cases:
            cells = []
            for name in names:
                run = next((r for r in plain_runs(results, name) if r["case"] == case), None)
                value = _get(run, ("scores", metric)) if run and run.get("ok") else None
                cells.append("failed" if run and not run.get("ok") else "–" if value is None else fmt.format(value))
            lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return lines


def _stage2_section(comparison: dict[str, Any], results: dict) -> list[str]:
    """Markdown lines of ``stage2_against_stage1``: the loss line, shape kept, the per-case table."""
    kept = comparison["shape_kept"]
    lines = ["", f"## Stage 2 against stage 1 (`{OURS}` vs `{STAGE1_ONLY}`)", "",
             f"**{strict_f1_loss_line(comparison)}**", "",
             f"Shape kept: the chamfer between the new strokes of `{OURS}` and those of `{STAGE1_ONLY}` in this run "
             f"(a fraction of the diagonal: how far stage 2 moved stage 1's content), mean / median "
             f"{_fmt(kept, '{:.4f}')} over {kept['n']} cases.", "",
             f"| case | F1 at {STRICT_RADIUS} `{OURS}` | F1 at {STRICT_RADIUS} `{STAGE1_ONLY}` | shape kept |",
             "|---|---:|---:|---:|"]
    runs = {(r["case"], r["setup"]): r for r in results["runs"] if r.get("ok") and r.get("variant") is None}
    for case, value in kept["per_case"].items():
        f1s = [_get(runs[(case, name)], ("scores", "f1_strict")) for name in (OURS, STAGE1_ONLY)]
        cells = ["–" if v is None else f"{v:.3f}" for v in f1s] + ["–" if value is None else f"{value:.4f}"]
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return lines


def variant_table(variants: dict) -> list[str]:
    """Markdown lines of the style-variant checks (what ``harness.variant_checks`` returns)."""
    tol = variants["width_tolerance"]
    lines = [
        "", "## Style variants (`full` on each variant)", "",
        f"thick/thin: the new strokes' median width is within ±{tol:.0%} of the variant input's. The others: "
        "the new strokes' statistic moved (from the plain partial's run) the way the variant's input moved "
        "(from the plain partial), each by more than the statistic's noise floor "
        + ", ".join(f"{k} {v}" for k, v in variants["move_floors"].items())
        + "; a check is not counted where the input did not move, or where the plain run's new strokes "
        "already were at or past where the variant's input moved to (no room to follow it). "
        "\"At the input's value\": counted checks whose "
        "new strokes ended within that floor of the variant input's value (moved or not; not a pass). "
        "\"Beyond the case's noise\": passed shape checks (wobble, cornerness) whose new strokes moved more than "
        "they did on the same case's thick, thin and faint variants, whose inputs keep the partial's shape "
        "(there, any move of the new strokes' shape is run-to-run noise).", "",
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
        lines.append(f"| {name} | {statistic} | {rule} | {rate['passed']}/{rate['checked']} | {skipped} | "
                     f"{_percent(rate)} | {matched} | {_beyond_noise(rate)} |")
    overall = variants["pass_rates"]["overall"]
    skipped = sum(1 for c in variants["checks"] if c["passed"] is None)
    moved = [c for c in variants["checks"] if c["passed"] is not None and c["rule"] != "match"]
    matched = f"{sum(bool(c.get('matches_input')) for c in moved)}/{len(moved)}" if moved else "–"
    lines.append(f"| **overall** | | | {overall['passed']}/{overall['checked']} | {skipped} | {_percent(overall)} | "
                 f"{matched} | {_beyond_noise(overall)} |")
    return lines


def _guide_shifts(runs: list[dict]) -> list[str]:
    """Which variant runs had the case's guide moved onto their input (``eval.register``)."""
    moved = {}
    for run in runs:
        if run.get("variant") and any(run.get("guide_shift") or ()):
            moved.setdefault(run["case"], []).append(f"{run['variant']} ({run['guide_shift'][0]:+.1f}, "
                                                     f"{run['guide_shift'][1]:+.1f})")
    if not moved:
        return []
    return ["", "Variant inputs drawn away from the partial's spot, with the case's guide moved onto them "
            "(user units, measured from the ink): " + "; ".join(f"{case}: {', '.join(v)}" for case, v in moved.items())
            + "."]


def _beyond_noise(rate: dict) -> str:
    """Passed checks beyond the case's shape noise, of the checks whose noise is known."""
    return f"{rate['beyond_noise']}/{rate['noise_known']}" if rate.get("noise_known") else "–"


def _matched(rate: dict) -> str:
    """Checks at the variant input's value (thick/thin, judged on it already, show –)."""
    return "–" if not rate["checked"] else f"{rate.get('matches_input', 0)}/{rate['checked']}"


def _percent(rate: dict) -> str:
    return "–" if rate["rate"] is None else f"{rate['rate']:.0%}"


# ----------------------------------------------------------------------------- contact sheet


def _font():
    import skia

    font = skia.Font(skia.Typeface(""), 12)
    return font if font.measureText("Mg") > 0 else None


def _rgba(image: np.ndarray) -> np.ndarray:
    array = np.asarray(image)
    if array.dtype != np.uint8:
        array = np.round(np.clip(array, 0.0, 1.0) * 255).astype(np.uint8)
    return np.ascontiguousarray(np.concatenate([array, np.full(array.shape[:2] + (1,), 255, np.uint8)], axis=-1))


def _draw_image(canvas, image: np.ndarray, x: float, y: float) -> None:
    import skia

    h, w = image.shape[:2]
    scale = min(CELL / w, CELL / h)
    dw, dh = w * scale, h * scale
    picture = skia.Image.fromarray(_rgba(image), colorType=skia.kRGBA_8888_ColorType)
    canvas.drawImageRect(picture, skia.Rect.MakeXYWH(x + (CELL - dw) / 2, y + (CELL - dh) / 2, dw, dh),
                         skia.SamplingOptions(skia.FilterMode.kLinear))


def _text(canvas, font, text: str, x: float, y: float, width: float) -> None:
    import skia

    if font is None:
        return
    while text and font.measureText(text) > width:
        text = text[:-1]
    canvas.drawString(text, x, y, font, skia.Paint(AntiAlias=True, Color=skia.ColorBLACK))


def _cell_box(canvas, x: float, y: float, fill: tuple[float, float, float] | None = None) -> None:
    import skia

    if fill is not None:
        canvas.drawRect(skia.Rect.MakeXYWH(x, y, CELL, CELL), skia.Paint(Color4f=skia.Color4f(*fill, 1.0)))
    canvas.drawRect(skia.Rect.MakeXYWH(x, y, CELL, CELL),
                    skia.Paint(Style=skia.Paint.kStroke_Style, Color=skia.ColorSetRGB(200, 200, 200), StrokeWidth=1))


def _completion_image(svg: str) -> np.ndarray:
    from autosketch.raster.preview import render_sketch
    from autosketch.svg import read_svg

    return render_sketch(read_svg(svg.encode("utf-8")), CELL, generated_color=NEW_STROKE_RED)


def contact_sheet(rows: list[tuple[str, list[tuple[str, np.ndarray | None, str]]]], headers: list[str]) -> bytes:
    """PNG bytes of a grid: ``rows`` of (row label, cells of (kind, image, caption)).

    kind is "image" (draw it), "failed" (a pink cell) or "empty"; a caption has up to
    CAPTION_LINES lines (split at newlines); ``headers`` label the columns. Labels are
    drawn with the system's default font, or left out without one.
    """
    import skia

    font = _font()
    columns = len(headers)
    width = ROW_LABEL_W + columns * (CELL + PAD) + PAD
    row_h = CELL + CAPTION_LINES * CAPTION_H + PAD
    height = LABEL_H + PAD + len(rows) * row_h
    surface = skia.Surface(width, height)
    canvas = surface.getCanvas()
    canvas.clear(skia.ColorWHITE)
    for j, header in enumerate(headers):
        _text(canvas, font, header, ROW_LABEL_W + j * (CELL + PAD) + PAD, LABEL_H - 4, CELL)
    for i, (label, cells) in enumerate(rows):
        y = LABEL_H + PAD + i * row_h
        _text(canvas, font, label, PAD, y + CELL / 2, ROW_LABEL_W - 2 * PAD)
        for j, (kind, image, caption) in enumerate(cells):
            x = ROW_LABEL_W + j * (CELL + PAD) + PAD
            if kind == "image" and image is not None:
                _draw_image(canvas, image, x, y)
                _cell_box(canvas, x, y)
            else:
                _cell_box(canvas, x, y, FAILED_FILL if kind == "failed" else None)
                _text(canvas, font, "failed" if kind == "failed" else "–", x + PAD, y + CELL / 2, CELL - 2 * PAD)
            for k, line in enumerate(caption.splitlines()[:CAPTION_LINES], start=1):
                _text(canvas, font, line, x, y + CELL + k * CAPTION_H - 3, CELL)
    return bytes(surface.makeImageSnapshot().encodeToData(skia.kPNG, 100))


def _caption(record: dict) -> str:
    """A run's caption: F1 at both radii (when scored), then style distance and new strokes."""
    scores = record.get("scores") or {}
    strict, f1, dist = scores.get("f1_strict"), scores.get("f1"), scores.get("style_dist")
    radii = [f"{value:.2f} at {radius}" for value, radius in ((strict, STRICT_RADIUS), (f1, RADIUS))
             if isinstance(value, (int, float))]
    style = [f"style {dist:.2f}" if isinstance(dist, (int, float)) else None, f"{scores.get('n_new', 0)} new"]
    lines = (["F1 " + ", ".join(radii)] if radii else []) + ["  ".join(p for p in style if p)]
    return "\n".join(lines)


def _run_cell(record: dict | None, svgs: dict[int, str], index: dict[int, int]) -> tuple[str, np.ndarray | None, str]:
    if record is None:
        return ("empty", None, "")
    if not record.get("ok"):
        return ("failed", None, (record.get("error") or "")[:40])
    return ("image", _completion_image(svgs[index[id(record)]]), _caption(record))


def sheets(results: dict, cases: list, guides: dict, svgs: dict[int, str]) -> dict[str, bytes]:
    """``sheet.png`` (and ``variants.png`` when variants ran) as PNG bytes."""
    from autosketch.raster.preview import render_sketch
    from autosketch.svg import read_svg

    runs = results["runs"]
    index = {id(r): i for i, r in enumerate(runs)}
    names = list(results["ablations"])
    lookup = {(r["case"], r["run"]): r for r in runs}
    rows, variant_rows = [], []
    for case in cases:
        try:
            partial = ("image", render_sketch(read_svg(case.partial), CELL), "")
        except Exception:  # noqa: BLE001 - a broken partial is drawn as a failed cell
            partial = ("failed", None, "unreadable partial.svg")
        guide = next((guides[(case.id, n)] for n in names if (case.id, n) in guides), None)
        guide_cell = ("image", guide, "") if guide is not None else ("empty", None, "")
        cells = [partial, guide_cell] + [_run_cell(lookup.get((case.id, n)), svgs, index) for n in names]
        rows.append((case.id, cells))
        if results.get("variants") and case.variants:
            variant_cells = [_run_cell(lookup.get((case.id, OURS)), svgs, index)]
            variant_cells += [_run_cell(lookup.get((case.id, f"variant-{v}")), svgs, index) for v in VARIANT_NAMES]
            variant_rows.append((case.id, variant_cells))
    out = {"sheet.png": contact_sheet(rows, ["input", "guide"] + names)}
    if variant_rows:
        out["variants.png"] = contact_sheet(variant_rows, ["plain (full)"] + list(VARIANT_NAMES))
    return out


def write_outputs(
    writer: OutputWriter, out: Path, results: dict, cases: list, guides: dict, svgs: dict[int, str]
) -> None:
    """Write ``results.md``, the sheets and (last) ``results.json`` into ``out``."""
    writer.write(out / "results.md", markdown(results).encode("utf-8"))
    for name, png in sheets(results, cases, guides, svgs).items():
        writer.write(out / name, png)
    writer.write(out / "results.json", json.dumps(results, indent=1, allow_nan=False).encode("utf-8"))
