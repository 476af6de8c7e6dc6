"""Stage 1: optimise new strokes so that input ∪ new strokes looks like the guide.

Each step renders the new strokes over the fixed render of the input (soft rasterizer),
compares the darkness with the guide's, adds the overlap penalty on samples of every
new stroke, and takes one Adam step with separate learning rates for control points,
widths and opacities; widths and opacities are clamped after each step.

Several candidates (``optimize_candidates``: the same run from different seeds) are
optimised together, as one batch of strokes drawn on one canvas each: one rasterizer
call and one loss evaluation per step for all of them. The loss minimised is the sum of
the candidates' own losses, so each candidate's gradient, and so its Adam step, is the
one it would get alone.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, cast

import numpy as np
import torch

from autosketch.errors import InputError
from autosketch.limits import MAX_ITERATIONS, MAX_SEED, MAX_STROKES, check_range
from autosketch.optimize import losses as L
from autosketch.optimize.adam import Adam
from autosketch.optimize.init import sample_strokes, uniform_strokes
from autosketch.optimize.maps import CompletionMaps
from autosketch.raster.batch import StrokeBatch
from autosketch.raster.soft import rasterize_images


@dataclass(frozen=True)
class Stage1Config:
    """Every knob of stage 1 (pixel units are those of the optimisation canvas)."""

    num_strokes: int = 128  # strokes optimised (the paper uses 512)
    iterations: int = 300  # Adam steps (the paper: 1000)
    init: Literal["importance", "uniform"] = "importance"  # ours, or the paper's uniform scatter
    init_length_frac: float = 0.05  # initial stroke length, as a fraction of the canvas's longer side
    lr_points: float = 1.0  # Adam step for control points (px); diffvg's convention
    lr_width: float = 0.1  # Adam step for widths (px)
    lr_opacity: float = 0.01  # Adam step for opacities
    width_range: tuple[float, float] = (0.5, 2.0)  # allowed width, in multiples of the input's median
    min_opacity: float = 0.05  # opacity floor while optimising
    weight_l2: float = 1.0  # multi-scale blurred L2 between darkness maps
    weight_ssim: float = 0.2  # 1 - SSIM between darkness maps
    weight_guide_pull: float = 0.05  # pulls stroke samples onto the guide's new lines
    guide_pull_scale_frac: float = 0.02  # distance (fraction of the longer side) that costs 1
    input_aware: bool = True  # fit only the guide's new ink; False: DiffSketcher's whole-guide fit
    # Guide ink this near the input's lines (a share of the canvas's longer side, past their
    # half width) is the guide's copy of the input, not new ink. A guide is never drawn
    # exactly on the input: the bench's straightened and rounded inputs lie up to 1 % of
    # the diagonal (1.4 % of the side) off their guides; a narrower clearance leaves
    # slivers of the guide's copy along them, which new strokes then re-trace.
    guide_clearance_frac: float = 0.015
    thin_guide: bool = True  # pare guide lines thicker than the input's down to its width (one stroke per line)
    overlap_penalty: bool = True  # the paper's overlap term (eq. 3), made differentiable
    weight_overlap: float = 1.0  # γ in the paper
    overlap_clearance: float = 1.5  # keep-out distance, in multiples of the input's median width
    # With a region: the region penalty's weight, and its distance scale in input widths
    # (a sample one width outside pays as much as one on the input's centre line).
    weight_region: float = 1.0
    samples_per_stroke: int = 10  # points per stroke for the penalty and the pull (paper: 10)
    drop_opacity: float = 0.15  # strokes fainter than this are dropped at the end
    drop_length_px: float = 2.0  # strokes shorter than this are dropped
    preview_every: int = 25  # steps between progress previews (0: none)
    seed: int = 0  # fixes the initialisation

    def __post_init__(self) -> None:
        check_range("num_strokes", self.num_strokes, 1, MAX_STROKES)
        check_range("iterations", self.iterations, 0, MAX_ITERATIONS)
        check_range("seed", self.seed, 0, MAX_SEED)
        if self.init not in ("importance", "uniform"):
            raise InputError(f"init must be 'importance' or 'uniform', got {self.init!r}")
        low, high = self.width_range
        if not 0 < low <= high:
            raise InputError(f"width_range must be 0 < low <= high, got {self.width_range}")
        if not 0 <= self.guide_clearance_frac < 1:
            raise InputError(f"guide_clearance_frac must be in [0, 1), got {self.guide_clearance_frac}")


@dataclass(frozen=True, eq=False)
class Stage1Event:
    """Progress: step ``step`` of ``total``; ``batch`` is set every ``preview_every`` steps."""

    step: int
    total: int
    loss: float
    parts: dict[str, float]
    batch: StrokeBatch | None = None


@dataclass(frozen=True, eq=False)
class Stage1Result:
    """The surviving strokes (pixels) and how the run went."""

    batch: StrokeBatch
    dropped: dict[str, int]
    loss_curve: list[float]
    seconds: float


def _darkness(image: torch.Tensor) -> torch.Tensor:
    """(3, H, W) or (B, 3, H, W) RGB -> (B, 1, H, W) darkness (B = 1 for one image)."""
    luma = torch.tensor([0.299, 0.587, 0.114], device=image.device, dtype=image.dtype)
    images = image if image.dim() == 4 else image[None]
    return (1.0 - torch.einsum("bchw,c->bhw", images, luma))[:, None]


FitLoss = Callable[[torch.Tensor, torch.Tensor], tuple[torch.Tensor, dict[str, float]]]


class PixelLoss:
    """The embedded, weight-free fit: multi-scale blurred L2 + SSIM + guide pull."""

    def __init__(self, maps: CompletionMaps, config: Stage1Config) -> None:
        self.config = config
        self.target = torch.from_numpy(maps.target)[None, None]
        self.target_moments = L.target_moments(self.target)
        self.distance_to_guide = torch.from_numpy(maps.distance_to_guide)
        self.pull_scale = config.guide_pull_scale_frac * max(maps.target.shape)

    def __call__(self, image: torch.Tensor, points: torch.Tensor) -> tuple[torch.Tensor, dict[str, float]]:
        """image: (3, H, W) render of input ∪ new, or (B, 3, H, W) of B candidates;
        points: (N, 4, 2) of all their strokes -> loss (the mean over candidates), its parts."""
        c = self.config
        dark = _darkness(image)
        samples = L.bezier_samples(points, c.samples_per_stroke)
        parts = {
            "l2": c.weight_l2 * L.multiscale_l2(dark, self.target),
            "ssim": c.weight_ssim * L.ssim_loss(dark, self.target, moments=self.target_moments),
            "guide_pull": c.weight_guide_pull * L.guide_pull(samples, self.distance_to_guide, self.pull_scale),
        }
        total = cast(torch.Tensor, sum(parts.values()))  # three tensors: never the empty sum's 0
        return total, {k: float(v.detach()) for k, v in parts.items()}


def initial_points(maps: CompletionMaps, config: Stage1Config) -> np.ndarray:
    """(N, 4, 2) pixel control points by the configured initialisation (from ``config.seed``)."""
    rng = np.random.default_rng(config.seed)
    length = config.init_length_frac * max(maps.target.shape)
    if config.init == "uniform":
        return uniform_strokes(maps.target.shape, config.num_strokes, length, rng)
    return sample_strokes(maps, config.num_strokes, length, rng)


def candidate_seed(seed: int, candidate: int) -> int:
    """The stage-1 seed of candidate ``candidate`` (0 first) of a run from ``seed``:
    ``seed + candidate``, wrapping past MAX_SEED (candidate 0 is the run of ``seed`` alone)."""
    return (seed + candidate) % (MAX_SEED + 1)


def optimize_strokes(
    maps: CompletionMaps,
    background: torch.Tensor,
    config: Stage1Config,
    *,
    input_width_px: float,
    input_opacity: float = 1.0,
    color: tuple[float, float, float] = (0.0, 0.0, 0.0),
    loss_fn: FitLoss | None = None,
    on_event: Callable[[Stage1Event], None] | None = None,
) -> Stage1Result:
    """Run stage 1.

    Args:
        maps: the guide/input maps at the optimisation canvas size (H, W).
        background: (3, H, W) render of the input sketch.
        input_width_px: the input strokes' median width on this canvas (px).
        input_opacity: the input strokes' median opacity (new strokes start there).
        color: colour of the new strokes (the input's dominant colour).
        loss_fn: the fit to the guide, ``(image, points) -> (loss, parts)``; the embedded
            ``PixelLoss`` when None (CLIP + LPIPS with real weights). The overlap penalty is
            added to whichever fit is used.
    """
    (result,) = optimize_candidates(
        maps,
        background,
        config,
        1,
        input_width_px=input_width_px,
        input_opacity=input_opacity,
        color=color,
        loss_fn=loss_fn,
        on_event=on_event,
    )
    return result


def optimize_candidates(
    maps: CompletionMaps,
    background: torch.Tensor,
    config: Stage1Config,
    count: int,
    *,
    input_width_px: float,
    input_opacity: float = 1.0,
    color: tuple[float, float, float] = (0.0, 0.0, 0.0),
    loss_fn: FitLoss | None = None,
    on_event: Callable[[Stage1Event], None] | None = None,
) -> list[Stage1Result]:
    """Run stage 1 for ``count`` candidates, candidate k from ``candidate_seed(config.seed, k)``.

    They run in batches of as many as MAX_STROKES strokes allow (the rasterizer's and
    the optimiser's bound on one run), all of them in one batch when they fit. The
    arguments are ``optimize_strokes``'s; a custom ``loss_fn`` is called once per
    candidate image, the embedded ``PixelLoss`` once per batch. ``on_event`` hears the
    steps of the first batch, its previews showing candidate 0.

    Returns:
        One ``Stage1Result`` per candidate, in seed order; a batch's ``loss_curve`` (the
        mean over its candidates) and ``seconds`` are shared by its candidates.
    """
    check_range("candidates", count, 1, MAX_STROKES)
    per_batch = max(1, MAX_STROKES // config.num_strokes)
    results: list[Stage1Result] = []
    for first in range(0, count, per_batch):
        seeds = [candidate_seed(config.seed, k) for k in range(first, min(count, first + per_batch))]
        results += _optimize_batch(
            maps,
            background,
            config,
            seeds,
            input_width_px=input_width_px,
            input_opacity=input_opacity,
            color=color,
            loss_fn=loss_fn,
            on_event=on_event if first == 0 else None,
        )
    return results


def _optimize_batch(
    maps: CompletionMaps,
    background: torch.Tensor,
    config: Stage1Config,
    seeds: list[int],
    *,
    input_width_px: float,
    input_opacity: float,
    color: tuple[float, float, float],
    loss_fn: FitLoss | None,
    on_event: Callable[[Stage1Event], None] | None,
) -> list[Stage1Result]:
    """One batch of ``optimize_candidates``: a candidate per seed, optimised together."""
    start = time.perf_counter()
    h, w = maps.target.shape
    n, k = config.num_strokes, len(seeds)
    initial = [initial_points(maps, dataclasses.replace(config, seed=seed)) for seed in seeds]
    points = torch.from_numpy(np.concatenate(initial)).requires_grad_(True)
    low, high = (f * input_width_px for f in config.width_range)
    widths = torch.full((n * k,), float(np.clip(input_width_px, low, high))).requires_grad_(True)
    opacities = torch.full((n * k,), float(np.clip(input_opacity, 0.5, 1.0))).requires_grad_(True)
    colors = torch.tensor([color] * (n * k), dtype=torch.float32)
    index = torch.arange(n * k)
    image_of_stroke = index // n
    fit = _batch_fit(loss_fn, k, n) if loss_fn is not None else PixelLoss(maps, config)
    distance_to_input = torch.from_numpy(maps.distance_to_input)
    input_tangent = None if maps.input_tangent is None else torch.from_numpy(maps.input_tangent)
    outside = maps.distance_outside_region
    outside_region = None if outside is None else torch.from_numpy(outside)
    clearance = config.overlap_clearance * input_width_px
    optimizer = Adam([(points, config.lr_points), (widths, config.lr_width), (opacities, config.lr_opacity)])

    def current(candidate: int = 0, count: int = k) -> StrokeBatch:
        part = slice(candidate * n, (candidate + count) * n)
        return StrokeBatch(
            points.detach()[part].clone(),
            torch.arange(count * n),
            widths.detach()[part].clone(),
            opacities.detach()[part].clone(),
            colors[part],
        )

    curve: list[float] = []
    for step in range(1, config.iterations + 1):
        optimizer.zero_grad()
        strokes = StrokeBatch(points, index, widths, opacities, colors)
        images = rasterize_images(strokes, image_of_stroke, k, h, w, background=background)
        # Every term is a mean over the candidates' equal shares (images, samples).
        loss, parts = fit(images, points)
        if config.overlap_penalty or outside_region is not None:
            samples = L.bezier_samples(points, config.samples_per_stroke)
        if config.overlap_penalty:
            overlap = config.weight_overlap * L.overlap_penalty(samples, distance_to_input, clearance, input_tangent)
            loss = loss + overlap
            parts = {**parts, "overlap": float(overlap.detach())}
        if outside_region is not None:
            off = config.weight_region * L.region_penalty(samples, outside_region, input_width_px)
            loss = loss + off
            parts = {**parts, "region": float(off.detach())}
        (loss * k).backward()  # the sum of the candidates' losses: each gets its own gradient
        optimizer.step()
        with torch.no_grad():
            widths.clamp_(low, high)
            opacities.clamp_(config.min_opacity, 1.0)
        curve.append(float(loss.detach()))
        if on_event is not None:
            preview = config.preview_every and (step % config.preview_every == 0 or step == config.iterations)
            on_event(Stage1Event(step, config.iterations, curve[-1], parts, current(0, 1) if preview else None))
    seconds = time.perf_counter() - start
    results = []
    for candidate in range(k):
        kept, dropped = drop_dead_strokes(current(candidate, 1), (h, w), config)
        results.append(Stage1Result(kept, dropped, curve, seconds))
    return results


def _batch_fit(loss_fn: FitLoss, count: int, num_strokes: int) -> FitLoss:
    """``loss_fn`` of one image applied to each of ``count`` candidates: (B, 3, H, W)
    images and their (B * N, 4, 2) points -> the mean loss and mean parts."""

    def fit(images: torch.Tensor, points: torch.Tensor) -> tuple[torch.Tensor, dict[str, float]]:
        losses, parts = [], []
        for candidate in range(count):
            loss, part = loss_fn(images[candidate], points[candidate * num_strokes : (candidate + 1) * num_strokes])
            losses.append(loss)
            parts.append(part)
        mean_parts = {name: float(np.mean([p[name] for p in parts])) for name in parts[0]}
        return torch.stack(losses).mean(), mean_parts

    return fit


def drop_dead_strokes(
    batch: StrokeBatch, size: tuple[int, int], config: Stage1Config
) -> tuple[StrokeBatch, dict[str, int]]:
    """Remove strokes that ended transparent, tiny or off the canvas (one-segment batches)."""
    h, w = size
    samples = L.bezier_samples(batch.points, 16)
    length = (samples[:, 1:] - samples[:, :-1]).norm(dim=-1).sum(-1)
    inside = ((samples[..., 0] >= 0) & (samples[..., 0] <= w) & (samples[..., 1] >= 0) & (samples[..., 1] <= h)).any(-1)
    reasons = {
        "transparent": batch.opacities < config.drop_opacity,
        "tiny": length < config.drop_length_px,
        "off_canvas": ~inside,
    }
    dead = torch.zeros(batch.num_strokes, dtype=torch.bool)
    counts = {}
    for name, mask in reasons.items():
        counts[name] = int((mask & ~dead).sum())
        dead |= mask
    keep = torch.nonzero(~dead).squeeze(1)
    kept = StrokeBatch(
        batch.points[keep],
        torch.arange(keep.shape[0]),
        batch.widths[keep],
        batch.opacities[keep],
        batch.colors[keep],
    )
    return kept, counts
