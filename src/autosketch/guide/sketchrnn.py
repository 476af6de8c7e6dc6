"""The sketchrnn guide: a SketchRNN decoder continues the user's own strokes.

For "finish the bird" with a bird decoder in the cache folder (``data.sketchrnn``): the
user's strokes, in document order, become stroke-5 steps in the model's units and prime
the LSTM; K continuations are sampled from where the user stopped (seeded, one batch);
each is scored by how much of its ink lies on the canvas (or the region), off the user's
ink and in the plan's boxes; the best, weighted by how much the others agree with it (a
medoid of the samples: what the model draws most often, not its one odd ending), is the
guide. Only the continuation's strokes are drawn, on the input's render.

The model's units: the decoders were trained on drawings of one typical size (in model
units) and one typical step length, which ``Calibration`` reads off the decoder's own
unconditional samples. The user's strokes are resampled at that step length and scaled
so the finished drawing would have that size; how much of the finished drawing the
partial one already spans is not known, so ``PARTIAL_SPANS`` are tried together in one
batch and the one under which the model finds the user's strokes most likely wins
(maximum likelihood over the scale, the change of units counted).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from threadpoolctl import threadpool_limits

from autosketch.data.sketchrnn import CREDIT, cached_decoders, sketchrnn_folder
from autosketch.errors import InputError, NothingToDrawError
from autosketch.guide.base import GuideRequest, GuideResult
from autosketch.guide.clipart import estimate_line_width
from autosketch.guide.doodle import _draw
from autosketch.guide.doodle_fit import HIT_FRAC, agreement
from autosketch.guide.freespace import dilate
from autosketch.guide.matching import singular_forms
from autosketch.guide.plan import MARKS
from autosketch.guide.prompt import parse_prompt
from autosketch.guide.sketchrnn_model import PEN_DOWN, PEN_END, PEN_UP, Decoder, read_decoder

if TYPE_CHECKING:
    from autosketch.guide.plan import Plan

# Unconditional samples read to calibrate a decoder's units (its drawings' typical size
# and step): the median of 16 is stable to a few per cent, and costs ~0.1 s once.
CALIBRATION_SAMPLES = 16
CALIBRATION_SEED = 0
# How much of the finished drawing's longer side the user's strokes may already span: a
# partial drawing is most of its whole's width or height (a body before its legs) down
# to about half (a head first). Geometric steps; the most likely is taken.
PARTIAL_SPANS = (1.0, 0.84, 0.71, 0.59, 0.5)
# A continuation gets the steps the decoder's longest training drawing had left after the
# user's, and never fewer than this share of them (a long partial still gets an ending).
MIN_STEP_SHARE = 0.5
# Points of a continuation are scored every this many pixels along its lines.
SCORE_STEP_PX = 1.0
# The best continuations the report lists, with their scores.
REPORTED = 4
# BLAS threads for the LSTM: a (16, 517) x (517, 2048) product per step is too small to
# share across cores; threads only add synchronisation (measured here: 0.5 ms a step on
# one thread, 2.6-12 ms on two while other processes loaded the two cores).
LSTM_THREADS = 1


@dataclass(frozen=True)
class Calibration:
    """A decoder's drawings, measured on its own samples: ``size`` the median longer side
    and ``step`` the median drawn step length, both in model units."""

    size: float
    step: float


@dataclass(frozen=True, eq=False)
class Continuation:
    """One sampled ending: its strokes ((P, 2) canvas pixels, in the order drawn) and scores."""

    strokes: tuple[np.ndarray, ...]
    on_canvas: float
    free: float
    in_plan: float

    @property
    def score(self) -> float:
        return self.on_canvas * self.free * self.in_plan if self.strokes else 0.0


def decoder_for(prompt: str, names: Any) -> str | None:
    """The category in ``names`` (those with a decoder) that the prompt names word for word,
    what is drawn first ("finish the bird" -> "bird"), or None."""
    wholes = [p for p in parse_prompt(prompt).phrases if p.part_of is None and p.head not in MARKS]
    for phrase in sorted(wholes, key=lambda p: not p.drawn):
        for form in (phrase.text, phrase.head, *singular_forms(phrase.head)):
            if form in names:
                return str(form)
    return None


class SketchRNNGuide:
    """Continues the user's strokes with a cached SketchRNN decoder (module docstring)."""

    name = "sketchrnn"

    def __init__(self, settings: Any) -> None:
        self.settings = settings
        self.folder = Path(settings.folder) if settings.folder is not None else sketchrnn_folder()
        self.decoders = cached_decoders(self.folder)
        self._loaded: dict[str, tuple[Decoder, Calibration]] = {}

    @property
    def config(self) -> dict[str, Any]:
        return self.settings.as_dict()

    def decoder(self, name: str) -> tuple[Decoder, Calibration]:
        """The decoder of category ``name`` and its calibration (read once)."""
        if name not in self._loaded:
            decoder = read_decoder(self.decoders[name])
            with threadpool_limits(limits=LSTM_THREADS, user_api="blas"):
                self._loaded[name] = decoder, calibrate(decoder, self.settings.temperature)
        return self._loaded[name]

    def generate(self, request: GuideRequest) -> GuideResult:
        started = time.perf_counter()
        name = decoder_for(request.prompt, self.decoders)
        if name is None:
            have = ", ".join(sorted(self.decoders)) or "none"
            raise NothingToDrawError(
                f"no SketchRNN decoder for what {request.prompt!r} names (in {self.folder}: {have}); fetch one with "
                "`autosketch data fetch sketchrnn -c NAME`, or use the doodle guide"
            )
        strokes = user_strokes(request)
        if not strokes:
            raise NothingToDrawError("the sketchrnn guide continues a drawing and the canvas is blank; draw a start")
        decoder, calibration = self.decoder(name)
        line_width = request.line_width_px or estimate_line_width(request.input_mask, request.input_render)
        with threadpool_limits(limits=LSTM_THREADS, user_api="blas"):
            endings, fit = continue_drawing(
                decoder, calibration, strokes, self.settings.samples, self.settings.temperature, request.seed
            )
        ink = dilate(request.input_mask, int(np.ceil(line_width)))
        scored = [score_continuation(e, request, ink) for e in endings]
        ranks = rank(scored, HIT_FRAC * float(np.hypot(*request.size)))
        best = scored[ranks[0]]
        chosen, plan, planned = _planned(list(best.strokes), request.plan)
        image = _draw(request.input_render, chosen, line_width)
        details = {
            "backend": "sketchrnn",
            "category": name,
            "mode": "continues the drawing",
            "decoder": str(decoder.source) if decoder.source is not None else decoder.name,
            "samples": self.settings.samples,
            "temperature": self.settings.temperature,
            "partial_span": fit["span"],
            "model_units_per_px": round(fit["scale"], 5),
            "chosen": int(ranks[0]),
            "scores": [_scores(scored[k], k) for k in ranks[:REPORTED]],
            "new_strokes": len(chosen),
            **planned,
            "line_width_px": round(float(line_width), 3),
            "credit": CREDIT,
            "seconds": round(time.perf_counter() - started, 3),
        }
        return GuideResult(image, details, plan)


def _scores(c: Continuation, index: int) -> dict[str, Any]:
    return {"sample": index, "score": round(c.score, 4), "on_canvas": round(c.on_canvas, 4),
            "free": round(c.free, 4), "in_plan": round(c.in_plan, 4), "strokes": len(c.strokes)}  # fmt: skip


# ---------------------------------------------------------------------- the model's units


def calibrate(decoder: Decoder, temperature: float) -> Calibration:
    """The typical size and step of the decoder's own drawings (``Calibration``), from
    ``CALIBRATION_SAMPLES`` unconditional samples at ``temperature``."""
    from autosketch.guide.sketchrnn_model import START

    c, h = decoder.zero_state(CALIBRATION_SAMPLES)
    c, h = decoder.step(np.repeat(START[None], CALIBRATION_SAMPLES, axis=0), c, h)
    steps, lengths = decoder.sample(c, h, decoder.max_seq_len, temperature, np.random.default_rng(CALIBRATION_SEED))
    sizes, moves = [], []
    for k in range(CALIBRATION_SAMPLES):
        drawn = steps[k, : lengths[k]]
        if len(drawn) < 2:
            continue
        points = np.cumsum(drawn[:, :2], axis=0)
        sizes.append(float(np.ptp(points, axis=0).max()))
        after_down = np.r_[False, drawn[:-1, PEN_DOWN] > 0]
        moves.extend(np.hypot(drawn[after_down, 0], drawn[after_down, 1]).tolist())
    if not sizes or not moves:
        raise InputError(f"the SketchRNN decoder {decoder.name!r} draws nothing at temperature {temperature}")
    return Calibration(size=float(np.median(sizes)), step=float(np.median(moves)))


def user_strokes(request: GuideRequest) -> list[np.ndarray]:
    """The user's strokes in document order as (P, 2) canvas-pixel polylines."""
    from autosketch.raster.canvas import CanvasTransform

    if request.sketch is None:
        raise InputError("the sketchrnn guide needs the partial sketch's strokes (GuideRequest.sketch)")
    canvas = CanvasTransform.fit(request.sketch.viewbox, max(request.size))
    lines = [canvas.to_pixels(s.points()) for s in request.sketch.input_strokes]
    return [line for line in lines if len(line) >= 1]


def resample(line: np.ndarray, step: float) -> np.ndarray:
    """``line`` ((P, 2)) with points every ``step`` along it, its ends kept."""
    if len(line) < 2:
        return line
    lengths = np.hypot(*np.diff(line, axis=0).T)
    along = np.concatenate([[0.0], np.cumsum(lengths)])
    if along[-1] <= step:
        return line[[0, -1]]
    at = np.linspace(0.0, along[-1], int(np.ceil(along[-1] / step)) + 1)
    return np.column_stack([np.interp(at, along, line[:, 0]), np.interp(at, along, line[:, 1])])


def to_steps(lines: list[np.ndarray]) -> np.ndarray:
    """Stroke-5 steps (T, 5) of polylines (canvas units): each point's offset from the one
    before (0 for the first), pen down within a line and up at its last point."""
    rows = []
    last = lines[0][0]
    for line in lines:
        for k, point in enumerate(line):
            pen = PEN_UP if k == len(line) - 1 else PEN_DOWN
            row = np.zeros(5)
            row[:2] = point - last
            row[pen] = 1.0
            rows.append(row)
            last = point
    return np.asarray(rows, dtype=np.float64)


def continue_drawing(
    decoder: Decoder, calibration: Calibration, lines: list[np.ndarray], samples: int, temperature: float, seed: int
) -> tuple[list[list[np.ndarray]], dict[str, float]]:
    """``samples`` continuations of the polylines ``lines`` (canvas pixels), as lists of
    canvas-pixel polylines, and how the user's strokes were put in model units (``span``:
    the ``PARTIAL_SPANS`` chosen, ``scale``: model units per pixel)."""
    points = np.concatenate(lines)
    extent = max(float(np.ptp(points, axis=0).max()), 1.0)
    spans = np.asarray(PARTIAL_SPANS)
    scales = spans * calibration.size / extent  # model units per pixel, one per span
    step_px = calibration.step / float(np.median(scales))
    steps = to_steps([resample(line, step_px) for line in lines])
    batch = np.repeat(steps[None], len(scales), axis=0)
    batch[:, :, :2] *= scales[:, None, None]
    c, h, loglik = decoder.prime(batch)
    # The likelihood of the pixel offsets: the model-unit density times scale² per step.
    loglik = loglik + 2.0 * (len(steps) - 1) * np.log(scales)
    best = int(np.argmax(loglik))
    room = max(decoder.max_seq_len - len(steps), int(np.ceil(MIN_STEP_SHARE * decoder.max_seq_len)))
    rng = np.random.default_rng(seed)
    drawn, lengths = decoder.sample(
        np.repeat(c[best : best + 1], samples, axis=0),
        np.repeat(h[best : best + 1], samples, axis=0),
        room,
        temperature,
        rng,
    )
    start = lines[-1][-1]
    endings = [to_lines(drawn[k, : lengths[k]], start, 1.0 / scales[best]) for k in range(samples)]
    return endings, {"span": float(spans[best]), "scale": float(scales[best])}


def to_lines(steps: np.ndarray, start: np.ndarray, px_per_unit: float) -> list[np.ndarray]:
    """The drawn polylines (canvas pixels) of sampled steps (T, 5) that continue from
    ``start`` with the pen up (the user's last step lifted it)."""
    lines: list[np.ndarray] = []
    current: list[np.ndarray] = []
    at = np.asarray(start, dtype=np.float64)
    pen_down = False
    for row in steps:
        if row[PEN_END]:
            break
        at = at + row[:2].astype(np.float64) * px_per_unit
        if pen_down:
            current.append(at)
        else:
            if len(current) >= 2:
                lines.append(np.asarray(current))
            current = [at]
        pen_down = bool(row[PEN_DOWN])
    if len(current) >= 2:
        lines.append(np.asarray(current))
    return lines


# ---------------------------------------------------------------------- scoring


def score_continuation(lines: list[np.ndarray], request: GuideRequest, ink: np.ndarray) -> Continuation:
    """A continuation's shares of ink (points every ``SCORE_STEP_PX``): on the canvas (in
    the region, when given), off ``ink`` ((H, W) bool: the user's ink grown by a line
    width, where the two lines would overlap) and in a plan box (1 without boxes)."""
    if not lines:
        return Continuation((), 0.0, 0.0, 0.0)
    points = np.concatenate([resample(line, SCORE_STEP_PX) for line in lines])
    height, width = request.size
    inside = np.all((points >= 0.0) & (points < (width, height)), axis=1)
    xs = np.clip(points[:, 0].astype(int), 0, width - 1)
    ys = np.clip(points[:, 1].astype(int), 0, height - 1)
    if request.region is not None:
        inside &= request.region[ys, xs]
    free = inside & ~ink[ys, xs]
    boxes = request.plan.boxes if request.plan is not None else []
    if boxes:
        b = np.asarray(boxes, dtype=np.float64)
        in_box = ((points[:, None, 0] >= b[:, 0]) & (points[:, None, 0] <= b[:, 2])
                  & (points[:, None, 1] >= b[:, 1]) & (points[:, None, 1] <= b[:, 3])).any(axis=1)  # fmt: skip
        in_plan = float(in_box.mean())
    else:
        in_plan = 1.0
    return Continuation(tuple(lines), float(inside.mean()), float(free.sum() / max(inside.sum(), 1)), in_plan)


def rank(scored: list[Continuation], hit: float) -> list[int]:
    """The continuations best first: each by its score times the score-weighted agreement
    (F1 at the hit radius, of points half that radius apart) of the others with it, ties
    to the higher score."""
    points = [np.concatenate([resample(s, hit / 2) for s in c.strokes]) if c.strokes else np.zeros((0, 2))
              for c in scored]  # fmt: skip
    weights = [c.score for c in scored]
    total = sum(weights)
    support = []
    for i in range(len(scored)):
        others = sum(w * agreement(points[i], points[j], hit) for j, w in enumerate(weights) if j != i and w > 0)
        rest = total - weights[i]
        support.append(others / rest if rest > 0 else 1.0)
    return sorted(range(len(scored)), key=lambda i: (weights[i] * support[i], weights[i]), reverse=True)


def _planned(strokes: list[np.ndarray], plan: Plan | None) -> tuple[list[np.ndarray], Plan | None, dict[str, Any]]:
    """The strokes that enter the guide: those the plan keeps (``Plan.keep``), unless that
    leaves none (then all, and the report says so)."""
    if plan is None or not strokes:
        return strokes, plan, {}
    keep = plan.keep(strokes)
    if not any(keep):
        return strokes, plan, {"outside_plan": len(keep), "plan_note": "no stroke in a plan box: all drawn"}
    return [s for s, k in zip(strokes, keep) if k], plan, {"outside_plan": sum(not k for k in keep)}
