"""``autosketch bench sketchrnn``: K SketchRNN continuations of one partial sketch.

Times what the sketchrnn guide does for "finish the <category>": reading the decoder and
calibrating it (once per process: ``load_s``), then one request (``guide_s``: priming the
LSTM with the user's strokes at every candidate scale, sampling K continuations in one
batch, scoring them and drawing the guide). The partial is the first 60 % of a bundled
drawing's strokes. When the cache holds no decoder of the category (``autosketch data
fetch sketchrnn``), a stand-in of a published decoder's size (``STAND_IN_UNITS`` LSTM
units, 20 components, random weights, drawings that never end before their
``STAND_IN_STEPS``) is written to a temporary folder in the published
format and timed: the arithmetic is the same, and each runs to its last step: the slower case.
"""

from __future__ import annotations

import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from autosketch.data.sketchrnn import cached_decoders, decoder_stem, tiny_decoder_json
from autosketch.errors import InputError
from autosketch.guide.base import GuideRequest
from autosketch.guide.config import DEFAULT_SKETCHRNN_SAMPLES, DEFAULT_SKETCHRNN_TEMPERATURE, SketchRNNGuideConfig
from autosketch.guide.doodles import load_library
from autosketch.guide.plan import make_plan
from autosketch.raster.preview import ink_mask, render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox

# The published "large" decoders' LSTM size, and sketch-rnn's default longest drawing
# (the published ones have 129-164 steps: the stand-in is the slower).
STAND_IN_UNITS, STAND_IN_STEPS = 512, 250
# The partial sketch: this share of a bundled drawing's strokes, in drawing order.
PARTIAL_SHARE = 0.6
# The bench's Quick, Draw! cases: a 3-unit line on a viewBox 8 units wider than the grid.
LINE_WIDTH, VIEWBOX = 3.0, ViewBox(-8.0, -8.0, 272.0, 272.0)
# Requests timed after the first; the median is reported.
REPEATS = 3


def bench_sketchrnn(
    category: str = "bird",
    samples: int = DEFAULT_SKETCHRNN_SAMPLES,
    temperature: float = DEFAULT_SKETCHRNN_TEMPERATURE,
    size: int = 256,
) -> dict:
    """Seconds to load a decoder and to make one sketchrnn guide of ``samples`` continuations."""
    library = load_library()
    if category not in library:
        raise InputError(f"{category!r} is not a category of the bundled doodles; try bird, dog or bicycle")
    strokes = library[category][0].strokes
    keep = max(1, round(PARTIAL_SHARE * len(strokes)))
    sketch = Sketch(VIEWBOX, tuple(Stroke.from_polyline(s, width=LINE_WIDTH) for s in strokes[:keep] if len(s) >= 2))
    render = render_sketch(sketch, size)
    mask = ink_mask(render)
    prompt = f"finish the {category}"
    request = GuideRequest(prompt, render, mask, plan=make_plan(prompt, mask), sketch=sketch.on_canvas())
    with tempfile.TemporaryDirectory() as scratch:
        cached = cached_decoders().get(category)
        folder = cached.parent if cached is not None else Path(scratch)
        if cached is None:
            stand_in = tiny_decoder_json(category, hidden=STAND_IN_UNITS, max_seq_len=STAND_IN_STEPS, ends=False)
            (folder / f"{decoder_stem(category)}.gen.json").write_text(json.dumps(stand_in))
        guide = SketchRNNGuideConfig(folder=folder, samples=samples, temperature=temperature).build()
        started = time.perf_counter()
        guide.decoder(category)
        loaded = time.perf_counter()
        times, result = [], None
        for _ in range(1 + REPEATS):
            t0 = time.perf_counter()
            result = guide.generate(request)
            times.append(time.perf_counter() - t0)
    assert result is not None
    return {
        "category": category,
        "decoder": "cache" if cached is not None else "stand-in",
        "samples": samples,
        "temperature": temperature,
        "load_s": round(loaded - started, 3),
        "guide_s": round(float(np.median(times[1:])), 3),
        "first_guide_s": round(times[0], 3),
        "best_score": result.details["scores"][0]["score"],
        "cpus": len(os.sched_getaffinity(0)),
    }
