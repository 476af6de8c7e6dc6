"""``autosketch bench doodle``: load a category of doodles and match one partial sketch to it.

Times what the doodle guide does for one category: reading the category file from the
fetch cache, packing the doodles (resampling, distance fields) and fitting them to the
partial sketch's ink (the screen of every doodle at every start pose, then ICP for the
best ``doodle.REFINED_DOODLES``). When the cache does not hold ``count`` drawings of the
category (``autosketch data fetch quickdraw``), it times a stand-in written to a temporary
cache in the same format: the bundled drawings of the category, each copied under random
similarity transforms and jitter until there are ``count`` of them.
"""

from __future__ import annotations

import json
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from autosketch.data import quickdraw_folder
from autosketch.errors import InputError
from autosketch.guide.doodle import REFINED_DOODLES
from autosketch.guide.doodle_fit import Ink, fit_doodles, pack
from autosketch.guide.doodles import GRID, Doodle, cached_doodles, load_library
from autosketch.raster.preview import ink_mask, render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox

# The stand-in's copies: scaled by up to this factor either way, turned up to this angle
# (radians), their points moved by up to this many grid units (a hand's wobble).
COPY_SCALE, COPY_TURN, COPY_JITTER = 1.25, 0.2, 3.0
# The partial sketch: this share of a held-out bundled drawing's strokes, in drawing order.
PARTIAL_SHARE = 0.6


def bench_doodle(category: str = "cat", count: int = 2000, size: int = 256, seed: int = 0) -> dict:
    """Seconds to load ``count`` doodles of ``category`` and fit them to a partial sketch."""
    library = load_library()
    if category not in library:
        raise InputError(f"{category!r} is not a category of the bundled doodles; try cat, tree or house")
    if count < 1:
        raise InputError(f"count must be at least 1, got {count}")
    bundled = library[category]
    held_out, rest = bundled[0], bundled[1:]
    with tempfile.TemporaryDirectory() as scratch:
        cached = _cached_count(category, count)
        cache = None if cached else scratch
        if not cached:
            _write_stand_in(category, rest, count, Path(scratch), np.random.default_rng(seed))
        started = time.perf_counter()
        doodles = cached_doodles(category, count, cache=cache)
        loaded = time.perf_counter()
        packed = pack([d.strokes for d in doodles])
        packed_at = time.perf_counter()
        ink = Ink.from_mask(_partial_mask(held_out, size), seed)
        fits = fit_doodles(packed, ink, REFINED_DOODLES)
        done = time.perf_counter()
    best = max(fits, key=lambda f: f.score)
    return {
        "category": category,
        "doodles": len(doodles),
        "source": "cache" if cached else "stand-in",
        "canvas": size,
        "load_s": round(loaded - started, 3),
        "pack_s": round(packed_at - loaded, 3),
        "match_s": round(done - packed_at, 3),
        "total_s": round(done - started, 3),
        "best_explained": round(best.explained, 3),
        "threads": torch.get_num_threads(),
    }


def _cached_count(category: str, count: int) -> bool:
    """Whether the fetch cache holds at least ``count`` drawings of ``category``."""
    from autosketch.data import cached_categories

    fetched = cached_categories().get(category)
    return fetched is not None and fetched.drawings >= count


def _write_stand_in(category: str, doodles: tuple[Doodle, ...], count: int, cache: Path, rng) -> None:
    """``count`` transformed copies of ``doodles`` as the category's cache file under ``cache``."""
    folder = quickdraw_folder(cache)
    folder.mkdir(parents=True)
    lines = []
    for k in range(count):
        doodle = doodles[k % len(doodles)]
        angle = rng.uniform(-COPY_TURN, COPY_TURN)
        turn = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
        scale = np.exp(rng.uniform(-np.log(COPY_SCALE), np.log(COPY_SCALE)))
        centre = GRID / 2
        strokes = []
        for s in doodle.strokes:
            moved = scale * (s - centre) @ turn.T + centre + rng.uniform(-COPY_JITTER, COPY_JITTER, s.shape)
            xy = np.clip(np.round(moved), 0, GRID - 1).astype(int)
            strokes.append([xy[:, 0].tolist(), xy[:, 1].tolist()])
        lines.append(json.dumps({"word": category, "key_id": f"copy-{k}", "countrycode": "", "recognized": True,
                                 "timestamp": None, "drawing": strokes}))  # fmt: skip
    (folder / f"{category}.ndjson").write_text("\n".join(lines) + "\n")


def _partial_mask(doodle: Doodle, size: int) -> np.ndarray:
    """(size, size) bool ink of the first ``PARTIAL_SHARE`` of the doodle's strokes."""
    kept = doodle.strokes[: max(1, round(PARTIAL_SHARE * len(doodle.strokes)))]
    lines = tuple(Stroke.from_polyline(s, width=3.0) for s in kept if len(s) >= 2)
    render = render_sketch(Sketch(ViewBox(-8, -8, GRID + 16, GRID + 16), lines), size)
    return ink_mask(render)
