"""Write the numbers of ``docs/benchmarks.md`` (and the README's summary of them) from saved results.

    python tools/benchmarks_doc.py                          # the docs from docs/bench-results/*.json
    python tools/benchmarks_doc.py --eval eval-out/results.json   # take in an eval run, then write
    python tools/benchmarks_doc.py --run-speed              # run `autosketch bench complete` per preset first
    python tools/benchmarks_doc.py --check                  # exit 1 where a doc is not what the results give

Each generated block of a doc sits between ``<!-- generated: NAME -->`` and ``<!-- end: NAME -->``;
everything else (the prose, the tables of one-off studies) is kept as written, and so is a
block whose results are not saved. The results are small JSON files in ``docs/bench-results``:
``complete.json`` (``autosketch bench complete --json`` of each preset) and ``eval.json`` (an
``autosketch eval`` run's ``results.json`` without its completions), each with the date,
commit and machine it was measured on. Taking in an eval run needs no rerun: its saved
``results.json`` is enough.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "docs" / "bench-results"
DOCS = (ROOT / "docs" / "benchmarks.md", ROOT / "README.md")
BLOCK = re.compile(r"(<!-- generated: (?P<name>[\w-]+) -->\n)(?P<body>.*?)(<!-- end: (?P=name) -->)", re.S)
PRESETS = ("fast", "default", "paper")
# What an eval run's records keep in eval.json: the numbers, not the completions.
HEAVY_RUN_KEYS = ("svg", "report", "guide_image", "augmented_prompt")
# The eval set-ups the README's quality table shows, and its names for them.
README_SETUPS = {"full": "both stages", "stage1-only": "stage 1 only"}


def _commit() -> str:
    found = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    return found.stdout.strip() or "unknown"


def _machine() -> str:
    model = ""
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file():
        model = next((line.split(":", 1)[1].strip() for line in cpuinfo.read_text().splitlines()
                      if line.startswith("model name")), "")  # fmt: skip
    import torch

    gpu = torch.cuda.get_device_name(0) if torch.cuda.is_available() else "no GPU"
    return f"{os.cpu_count()}-core {model or platform.processor()}, {gpu}, torch {torch.__version__}"


def _stamp() -> dict[str, str]:
    return {"date": datetime.date.today().isoformat(), "commit": _commit(), "machine": _machine()}


def run_speed() -> None:
    """``autosketch bench complete --preset P --json`` for each preset, saved as ``complete.json``."""
    presets = {}
    for name in PRESETS:
        command = [sys.executable, "-m", "autosketch", "bench", "complete", "--preset", name, "--json"]
        presets[name] = json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)
    _save("complete.json", {**_stamp(), "presets": presets})


def take_eval(path: Path) -> None:
    """An eval run's ``results.json`` (its completions left out), saved as ``eval.json``."""
    results = json.loads(path.read_text())
    results["runs"] = [{k: v for k, v in run.items() if k not in HEAVY_RUN_KEYS} for run in results["runs"]]
    _save("eval.json", {**_stamp(), "results": results})


def _save(name: str, data: dict[str, Any]) -> None:
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / name).write_text(json.dumps(data, indent=1) + "\n")


def _load(name: str) -> dict[str, Any] | None:
    path = RESULTS / name
    return json.loads(path.read_text()) if path.is_file() else None


# ---------------------------------------------------------------------- the blocks


def _seconds(value: float | None) -> str:
    return "–" if value is None else f"{value:.2f} s"


def speed_block(saved: dict[str, Any]) -> str:
    head = (f"`autosketch bench complete --preset P --json` ({saved['date']}, commit {saved['commit']}, "
            f"{saved['machine']}): the bundled example, the default guide, analytic critic, both stages, timed "
            "from the backends' build to SVG text, without the ~2 s of imports. The paper reports about 5 "
            "minutes for stage 1 (1000 iterations, 512 strokes) on an RTX 4080.")  # fmt: skip
    rows = ["| preset | total | stage 1 | stage 2 | consolidation | stage 2 / stage 1 | new strokes | peak RSS |",
            "|---|---:|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for name, r in saved["presets"].items():
        rows.append(f"| `{name}` | {_seconds(r['total_s'])} | {_seconds(r['stage1_s'])} | {_seconds(r['stage2_s'])} | "
                    f"{_seconds(r['consolidate_s'])} | {r['stage2_per_stage1']} | {r['strokes_final']} | "
                    f"{r['peak_rss_mb']:.0f} MB |")  # fmt: skip
    return "\n".join([head, "", *rows]) + "\n"


def readme_speed_block(saved: dict[str, Any]) -> str:
    head = (f"`autosketch bench complete --preset P` (the bundled example, offline defaults, imports of about "
            f"2 s not counted; {saved['date']}, commit {saved['commit']}, {saved['machine']}):")  # fmt: skip
    rows = ["| preset | total | stage 1 | stage 2 | peak RSS |", "|---|---:|---:|---:|---:|"]
    for name, r in saved["presets"].items():
        rows.append(f"| `{name}` | {r['total_s']:.1f} s | {r['stage1_s']:.1f} s | {r['stage2_s']:.1f} s | "
                    f"{r['peak_rss_mb']:.0f} MB |")  # fmt: skip
    return "\n".join([head, "", *rows]) + "\n"


def eval_setups_block(saved: dict[str, Any]) -> str:
    from autosketch.eval.markdown import setup_table

    return "\n".join(setup_table(saved["results"])) + "\n"


def _per_case(metric: str) -> Callable[[dict[str, Any]], str]:
    def block(saved: dict[str, Any]) -> str:
        from autosketch.eval.markdown import PER_CASE_TABLES, per_case_table

        fmt = next(f for m, _, f in PER_CASE_TABLES if m == metric)
        return "\n".join(per_case_table(saved["results"], metric, fmt)) + "\n"

    return block


def readme_quality_block(saved: dict[str, Any]) -> str:
    summary = saved["results"]["summary"]
    rows = ["| set-up | F1 | style distance (lower: closer to yours) | new strokes |", "|---|---:|---:|---:|"]
    for name, words in README_SETUPS.items():
        entry = summary["setups"][name]
        rows.append(f"| {words} | {entry['f1_strict']['mean']:.3f} | {entry['style_dist']['mean']:.3f} | "
                    f"{entry['n_new']['mean']:.0f} |")  # fmt: skip
    oracle = summary["oracle"]
    rows.append(f"| the artist's own held-out strokes | 1 | {oracle['style_dist_oracle']['mean']:.3f} | – |")
    return "\n".join(rows) + "\n"


# block name -> (results file, renderer)
BLOCKS: dict[str, tuple[str, Callable[[dict[str, Any]], str]]] = {
    "speed": ("complete.json", speed_block),
    "readme-speed": ("complete.json", readme_speed_block),
    "eval-setups": ("eval.json", eval_setups_block),
    "eval-f1-strict": ("eval.json", _per_case("f1_strict")),
    "eval-f1": ("eval.json", _per_case("f1")),
    "eval-style-dist": ("eval.json", _per_case("style_dist")),
    "readme-quality": ("eval.json", readme_quality_block),
}


def written(text: str) -> str:
    """``text`` with every generated block whose results are saved rewritten from them."""

    def replace(match: re.Match[str]) -> str:
        name = match.group("name")
        if name not in BLOCKS:
            raise SystemExit(f"unknown generated block {name!r}; known: {', '.join(BLOCKS)}")
        source, render = BLOCKS[name]
        saved = _load(source)
        body = match.group("body") if saved is None else render(saved)
        return match.group(1) + body + match.group(4)

    return BLOCK.sub(replace, text)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--eval", type=Path, help="an eval run's results.json to take in first")
    parser.add_argument("--run-speed", action="store_true", help="run bench complete for each preset first")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 where a doc differs")
    args = parser.parse_args()
    if args.eval is not None:
        take_eval(args.eval)
    if args.run_speed:
        run_speed()
    stale = []
    for doc in DOCS:
        text = doc.read_text()
        new = written(text)
        if new != text:
            stale.append(doc)
            if not args.check:
                doc.write_text(new)
    for doc in stale:
        print(f"{'stale' if args.check else 'wrote'} {doc.relative_to(ROOT)}")
    return 1 if args.check and stale else 0


if __name__ == "__main__":
    sys.exit(main())
