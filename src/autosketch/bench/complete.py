"""``autosketch bench complete``: the bundled example end to end, with the offline defaults."""

from __future__ import annotations

import resource
import statistics
import sys
import time

import torch

from autosketch.examples import example_path, example_prompt
from autosketch.pipeline import SketchPipeline
from autosketch.svg import read_svg, svg_text


def peak_rss_mb() -> float:
    """This process's peak resident memory so far, in MB."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / 1e6 if sys.platform == "darwin" else peak / 1e3  # bytes on macOS, KiB on Linux


def bench_complete(
    preset_name: str = "default", *, example: str = "house", guide: str = "auto", critic: str = "analytic"
) -> dict:
    """Time one completion of a bundled example, both stages (guide and critic set-up included)."""
    started = time.perf_counter()
    pipeline = SketchPipeline.from_names(guide=guide, critic=critic, preset=preset_name)
    config = pipeline.config
    result = pipeline(read_svg(example_path(example)), example_prompt(example))
    svg_text(result.sketch)  # writing is part of the job
    total = time.perf_counter() - started
    timings = result.report.timings_s
    return {
        "preset": preset_name,
        "example": example,
        "guide": guide,
        "critic": critic,
        "strokes": config.stage1.num_strokes,
        "strokes_kept": result.report.stage1["strokes_kept"],
        "iterations": config.stage1.iterations,
        "canvas": config.canvas_size,
        "total_s": round(total, 2),
        "guide_s": timings["guide"],
        "stage1_s": timings["stage1"],
        "stage2_s": timings["stage2"],
        # Stage 2's cost against stage 1's (consolidation, every round and its sandbox run).
        "stage2_per_stage1": round(timings["stage2"] / timings["stage1"], 3) if timings["stage1"] else None,
        "consolidate_s": (result.report.stage2.get("consolidation") or {}).get("seconds"),
        "strokes_final": len(result.sketch.generated_strokes),
        "peak_rss_mb": round(peak_rss_mb(), 1),
        "threads": torch.get_num_threads(),
    }


def bench_candidates(
    preset_name: str = "fast", candidates: int = 4, *, example: str = "house", guide: str = "auto", repeats: int = 2
) -> dict:
    """Time one candidate against ``candidates`` on a bundled example (medians of ``repeats``).

    One untimed completion first pays the set-up (imports, the guide's data, first calls),
    so both timings are of warm runs; the two are then timed in turn, ``repeats`` times.
    """
    pipeline = SketchPipeline.from_names(guide=guide, critic="analytic", preset=preset_name)
    sketch, prompt = read_svg(example_path(example)), example_prompt(example)
    pipeline(sketch, prompt)
    timings: dict[int, list[dict]] = {1: [], candidates: []}
    for _ in range(repeats):
        for count in timings:
            started = time.perf_counter()
            result = pipeline(sketch, prompt, candidates=count)
            svg_text(result.sketch)
            for other in result.alternatives:
                svg_text(other.sketch)
            timings[count].append({**result.report.timings_s, "wall": time.perf_counter() - started})

    def median(count: int, key: str) -> float:
        return round(statistics.median(t.get(key, 0.0) for t in timings[count]), 2)

    one, many = median(1, "wall"), median(candidates, "wall")
    return {
        "preset": preset_name,
        "example": example,
        "candidates": candidates,
        "repeats": repeats,
        "one_s": one,
        "candidates_s": many,
        "ratio": round(many / one, 2),
        "stage1_one_s": median(1, "stage1"),
        "stage1_candidates_s": median(candidates, "stage1"),
        "stage2_one_s": median(1, "stage2"),
        "stage2_candidates_s": median(candidates, "stage2"),
        "peak_rss_mb": round(peak_rss_mb(), 1),
        "threads": torch.get_num_threads(),
    }
