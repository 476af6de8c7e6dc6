"""How big a run may be: every bound on options and sizes, named in one place.

Each bound keeps a run on a 2-core machine within seconds-to-minutes and well under
1 GB, and each is checked before any work starts, with an error that names the option
and the range. (What an *input file* may hold is ``svg.limits.ReadLimits``; what a
stage-2 program may do is in ``adjust.sandbox`` and ``adjust.api``.)
"""

from __future__ import annotations

import operator

from autosketch.errors import InputError, show

# Strokes optimised in stage 1: 8x the paper's 512. The rasterizer's work grows with the
# ink, so 4096 strokes is already minutes per hundred steps on a CPU.
MAX_STROKES = 4096
# Stage-1 optimisation steps: 10x the paper's 1000.
MAX_ITERATIONS = 10_000
# Stage-2 rounds: the paper stops when the sketch stops changing, in a few rounds;
# 10x our default of 3 rounds (a round can cost a VLM call).
MAX_STYLE_ROUNDS = 30
# Longer side (px) of any render (``render --size``, previews, the optimisation canvas):
# a 4096 px render's float32 RGB image is 4096**2 * 12 bytes = 201 MB.
MAX_RENDER_SIZE = 4096
# Pixels of a supersampled preview surface (RGBA, 4 bytes each): 64 MB, so supersampling
# thin lines never costs more than a 4096 px render itself.
MAX_SUPERSAMPLED_PIXELS = MAX_RENDER_SIZE**2
# Pixels of a region mask image (--region-mask), checked from its header before it is
# decoded: a 50 Mpx RGBA decode is 200 MB, and the mask is then shrunk to the optimisation
# canvas (at most MAX_RENDER_SIZE**2 = 16.8 Mpx) anyway. The guide image's bound
# (guide.config.DEFAULT_MAX_PIXELS) is the same.
MAX_MASK_PIXELS = 50_000_000
# Seeds: torch.manual_seed takes unsigned 64-bit values, numpy any non-negative int;
# the narrower of the two.
MAX_SEED = 2**64 - 1
# Candidate completions of one run (``--candidates``): each gets its own stage 2 and
# output file; CLIPasso keeps the best of 3 seeds, and 16 is past where a person still
# compares the results side by side.
MAX_CANDIDATES = 16
# Longest prompt accepted, in characters (a VLM prompt, not an essay).
MAX_PROMPT_CHARS = 2000
# Strokes and cubic segments of a sketch to complete (input and earlier generated). Every
# stage reads, samples, measures and renders each input stroke: end to end about 2 ms a
# stroke and 0.15 ms a segment with --preset fast on the 2-core reference machine, so
# either bound at its limit adds 1.5-2 s to the 7 s of a fast run, inside the 10 s any
# input must finish in. A partial sketch is tens to hundreds of strokes (Quick, Draw!
# drawings have under 30); reading a document allows far more (svg.limits.ReadLimits),
# for render and style, but completing that much would not finish in reasonable time.
MAX_INPUT_STROKES = 1000
MAX_INPUT_SEGMENTS = 10_000


def check_range(name: str, value: object, low: int, high: int) -> int:
    """``value`` as an int if it is an integer in [low, high], else an ``InputError`` naming ``name``."""
    try:
        number = operator.index(value)  # type: ignore[arg-type]
    except TypeError:
        raise InputError(f"{name} must be an integer in [{low}, {high}], got {show(value)}") from None
    if isinstance(value, bool) or not low <= number <= high:
        raise InputError(f"{name} must be an integer in [{low}, {high}], got {show(value)}")
    return number
