"""A sparse differentiable soft rasterizer for stroked cubic Béziers, in plain PyTorch.

How it works (and why it is fast):

1. Without autograd, each cubic segment is cut into short straight *pieces* (at most
   ``piece_length`` pixels of control polygon each) and every piece lists the pixels of
   its own small box, grown by the stroke's coverage radius. Work therefore grows with
   the ink, not with strokes × pixels.
2. For every (pixel, stroke) pair only the nearest piece is kept: one integer sort of
   ``(pixel, stroke, quantised distance)`` keys does both the de-duplication and the
   ordering the compositing needs.
3. With autograd, only those nearest pieces' distances are recomputed. The gradient is
   exact for the rendered image (the minimum's derivative is its argmin's derivative)
   and autograd's memory is one distance per covered (pixel, stroke) pair.

Coverage is a 1-pixel box filter across a round-capped stroke of width ``w`` at distance
``d`` from its centre line: the length of ``[-w/2, w/2]`` inside ``[d - 1/2, d + 1/2]``
(so lines thinner than a pixel get fainter, not wider), times the stroke's opacity.
Strokes are composited with ordered "over" (higher index on top), which is exact for
coloured strokes too; within a stroke the coverage is the union, so self-overlaps and
joins between segments are not darkened twice.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, overload

import torch
from torch import nn

from autosketch.errors import InputError, ShapeError
from autosketch.raster.batch import StrokeBatch

# Bits of the sort key that hold the quantised distance (the rest hold pixel and stroke).
_DISTANCE_BITS = 20
# Opacity is capped below 1 before log1p(-alpha); a fully opaque pixel then lets through
# 1e-6 of what lies beneath, far below 8-bit resolution.
_MAX_ALPHA = 1.0 - 1e-6
# Added under square roots so the distance's gradient stays finite on the centre line.
_SQRT_EPS = 1e-12
# Cap on pieces per cubic segment (a segment longer than this many piece lengths gets
# proportionally longer pieces).
_MAX_PIECES_PER_SEGMENT = 256


@dataclass(frozen=True)
class RasterStats:
    """What one call did: candidate pairs tested, covered (pixel, stroke) pairs kept."""

    pieces: int
    candidate_pairs: int
    covered_pairs: int


def _bezier_at(points: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
    """Evaluate cubics. points: (Q, 4, 2), t: (Q,) -> (Q, 2)."""
    t = t.unsqueeze(-1)
    s = 1.0 - t
    return (
        s * s * s * points[:, 0]
        + 3.0 * s * s * t * points[:, 1]
        + 3.0 * s * t * t * points[:, 2]
        + t * t * t * points[:, 3]
    )


def _distance_to_piece(px: torch.Tensor, py: torch.Tensor, a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Distance from points (px, py) to line pieces a-b. px, py: (E,), a, b: (E, 2) -> (E,)."""
    ax, ay = a[:, 0], a[:, 1]
    abx, aby = b[:, 0] - ax, b[:, 1] - ay
    apx, apy = px - ax, py - ay
    t = ((apx * abx + apy * aby) / (abx * abx + aby * aby + _SQRT_EPS)).clamp(0.0, 1.0)
    ox, oy = apx - t * abx, apy - t * aby
    return torch.sqrt(ox * ox + oy * oy + _SQRT_EPS)


def _pieces(points: torch.Tensor, piece_length: float) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Cut segments into pieces. points: (M, 4, 2) -> segment id (Q,), t0 (Q,), t1 (Q,)."""
    polygon = (points[:, 1:] - points[:, :-1]).norm(dim=-1).sum(-1)
    counts = torch.ceil(polygon / piece_length).clamp(1, _MAX_PIECES_PER_SEGMENT).long()
    segment = torch.repeat_interleave(torch.arange(points.shape[0], device=points.device), counts)
    first = torch.cumsum(counts, 0) - counts
    step = torch.arange(segment.shape[0], device=points.device) - first.index_select(0, segment)
    n = counts.index_select(0, segment).to(points.dtype)
    return segment, step / n, (step + 1) / n


def _candidate_pairs(
    a: torch.Tensor, b: torch.Tensor, radius: torch.Tensor, height: int, width: int
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Pixels in each piece's box grown by its radius. a, b: (Q, 2), radius: (Q,) ->
    piece id (T,), pixel column (T,), pixel row (T,), all int64."""
    lo = torch.minimum(a, b) - radius.unsqueeze(-1) - 0.5
    hi = torch.maximum(a, b) + radius.unsqueeze(-1) - 0.5
    x0 = torch.ceil(lo[:, 0]).clamp(0, width).long()
    y0 = torch.ceil(lo[:, 1]).clamp(0, height).long()
    box_w = (torch.floor(hi[:, 0]).clamp(-1, width - 1).long() - x0 + 1).clamp(min=0)
    box_h = (torch.floor(hi[:, 1]).clamp(-1, height - 1).long() - y0 + 1).clamp(min=0)
    counts = box_w * box_h
    piece = torch.repeat_interleave(torch.arange(a.shape[0], device=a.device), counts)
    # Per piece, the offset that turns a running pair number into its local box index.
    local = torch.arange(piece.shape[0], device=a.device) - (torch.cumsum(counts, 0) - counts).index_select(0, piece)
    bw = box_w.clamp(min=1).index_select(0, piece)
    row = torch.div(local, bw, rounding_mode="floor")
    column = local - row * bw
    return piece, x0.index_select(0, piece) + column, y0.index_select(0, piece) + row


@overload
def rasterize(
    batch: StrokeBatch,
    height: int,
    width: int,
    background: torch.Tensor | None = None,
    piece_length: float = 4.0,
    return_stats: Literal[False] = False,
) -> torch.Tensor: ...


@overload
def rasterize(
    batch: StrokeBatch,
    height: int,
    width: int,
    background: torch.Tensor | None = None,
    piece_length: float = 4.0,
    *,
    return_stats: Literal[True],
) -> tuple[torch.Tensor, RasterStats]: ...


@overload
def rasterize(
    batch: StrokeBatch,
    height: int,
    width: int,
    background: torch.Tensor | None = None,
    piece_length: float = 4.0,
    return_stats: bool = False,
) -> torch.Tensor | tuple[torch.Tensor, RasterStats]: ...


def rasterize(
    batch: StrokeBatch,
    height: int,
    width: int,
    background: torch.Tensor | None = None,
    piece_length: float = 4.0,
    return_stats: bool = False,
) -> torch.Tensor | tuple[torch.Tensor, RasterStats]:
    """Render strokes over a background, differentiably.

    Args:
        batch: the strokes (points (M, 4, 2) in pixels, widths (N,), opacities (N,), colors (N, 3)).
        height, width: canvas size in pixels.
        background: (3, H, W) in [0, 1] drawn under the strokes (e.g. the rendered input
            sketch); white when None.
        piece_length: longest straight piece, in control-polygon pixels, a cubic is cut into.
        return_stats: also return a ``RasterStats``.

    Returns:
        image: (3, H, W) float in [0, 1], differentiable with respect to the control
        points, widths, opacities, colours and the background.
    """
    _check_canvas(height, width, piece_length)
    if background is not None and tuple(background.shape) != (3, height, width):
        raise ShapeError(f"background must have shape (3, {height}, {width}), got {tuple(background.shape)}")
    image_of_stroke = torch.zeros(batch.num_strokes, dtype=torch.int64, device=batch.points.device)
    backgrounds = None if background is None else background[None]
    images, stats = _render(batch, image_of_stroke, 1, height, width, backgrounds, piece_length)
    return (images[0], stats) if return_stats else images[0]


def rasterize_images(
    batch: StrokeBatch,
    image_of_stroke: torch.Tensor,
    num_images: int,
    height: int,
    width: int,
    background: torch.Tensor | None = None,
    piece_length: float = 4.0,
) -> torch.Tensor:
    """Render strokes onto ``num_images`` separate canvases in one call (one batch of work).

    Each stroke is drawn on its own image only: ink past an image's edge is cut there,
    as in ``rasterize``, never spilled into a neighbour.

    Args:
        batch: the strokes of every image; stroke ``i`` is drawn on ``image_of_stroke[i]``.
        image_of_stroke: (N,) int64 in [0, num_images).
        background: (3, H, W) under every image or (K, 3, H, W), one each; white when None.

    Returns:
        (K, 3, H, W) float in [0, 1], differentiable as ``rasterize``'s image.
    """
    _check_canvas(height, width, piece_length)
    if tuple(image_of_stroke.shape) != (batch.num_strokes,):
        raise ShapeError(f"image_of_stroke must have shape ({batch.num_strokes},), got {tuple(image_of_stroke.shape)}")
    if num_images < 1:
        raise InputError(f"num_images must be at least 1, got {num_images}")
    if batch.num_strokes and not 0 <= int(image_of_stroke.min()) <= int(image_of_stroke.max()) < num_images:
        raise InputError(f"image_of_stroke must lie in [0, {num_images})")
    backgrounds = background
    if background is not None:
        if tuple(background.shape) == (3, height, width):
            backgrounds = background[None].expand(num_images, 3, height, width)
        elif tuple(background.shape) != (num_images, 3, height, width):
            raise ShapeError(
                f"background must have shape (3, {height}, {width}) or ({num_images}, 3, {height}, {width}), "
                f"got {tuple(background.shape)}"
            )
    return _render(batch, image_of_stroke, num_images, height, width, backgrounds, piece_length)[0]


def _check_canvas(height: int, width: int, piece_length: float) -> None:
    if height < 1 or width < 1:
        raise InputError(f"canvas must be at least 1x1 pixels, got {height}x{width}")
    if piece_length <= 0:
        raise InputError(f"piece_length must be positive, got {piece_length}")


def _render(
    batch: StrokeBatch,
    image_of_stroke: torch.Tensor,
    num_images: int,
    height: int,
    width: int,
    backgrounds: torch.Tensor | None,
    piece_length: float,
) -> tuple[torch.Tensor, RasterStats]:
    """The rasterizer (module docstring) over K canvases: backgrounds (K, 3, H, W) or None
    (white) -> images (K, 3, H, W) and the call's ``RasterStats``."""
    points, device, dtype = batch.points, batch.points.device, batch.points.dtype
    n_strokes, n_pixels = batch.num_strokes, height * width
    if n_strokes * n_pixels * num_images >= 2 ** (62 - _DISTANCE_BITS):
        raise InputError(
            f"{n_strokes} strokes on {num_images} canvas(es) of {height}x{width} is more than this rasterizer indexes"
        )

    radius_of_stroke = batch.widths / 2.0 + 0.5  # coverage is zero beyond this distance
    with torch.no_grad():
        segment, t0, t1 = _pieces(points.detach(), piece_length)
        seg_points = points.detach().index_select(0, segment)
        a, b = _bezier_at(seg_points, t0), _bezier_at(seg_points, t1)
        stroke = batch.stroke_index.index_select(0, segment)
        radius = radius_of_stroke.detach().index_select(0, stroke).clamp(min=0.5)
        pair_piece, column, row = _candidate_pairs(a, b, radius, height, width)
        cx, cy = column.to(dtype) + 0.5, row.to(dtype) + 0.5
        dist = _distance_to_piece(cx, cy, a.index_select(0, pair_piece), b.index_select(0, pair_piece))
        pair_radius = radius.index_select(0, pair_piece)
        covered = torch.nonzero(dist < pair_radius).squeeze(1)
        n_candidates = int(pair_piece.shape[0])
        pair_piece = pair_piece.index_select(0, covered)
        pair_stroke = stroke.index_select(0, pair_piece)
        # Pixels are numbered across the images: image k's come after image k - 1's.
        image_offset = image_of_stroke.index_select(0, pair_stroke) * n_pixels
        pixel = (row * width + column).index_select(0, covered) + image_offset
        # One sort orders pairs by pixel, then stroke (the compositing order), then distance;
        # the first pair of each (pixel, stroke) run is its nearest piece.
        quantised = (
            dist.index_select(0, covered) / pair_radius.index_select(0, covered) * (2**_DISTANCE_BITS - 1)
        ).long()
        keys = ((pixel * n_strokes + pair_stroke) << _DISTANCE_BITS) | quantised
        keys, order = torch.sort(keys)
        keys >>= _DISTANCE_BITS
        nearest = torch.ones_like(keys, dtype=torch.bool)
        nearest[1:] = keys[1:] != keys[:-1]
        chosen = order.index_select(0, torch.nonzero(nearest).squeeze(1))
        entry_piece = pair_piece.index_select(0, chosen)
        entry_pixel = pixel.index_select(0, chosen)
        entry_stroke = pair_stroke.index_select(0, chosen)
        entry_cx = cx.index_select(0, covered).index_select(0, chosen)
        entry_cy = cy.index_select(0, covered).index_select(0, chosen)
        pixel_ids, entry_group, group_size = torch.unique_consecutive(
            entry_pixel, return_inverse=True, return_counts=True
        )
        group_last = torch.cumsum(group_size, 0) - 1
        stats = RasterStats(int(segment.shape[0]), n_candidates, int(chosen.shape[0]))

    # Differentiable part: only the chosen pieces of the chosen pairs.
    piece_points = points.index_select(0, segment)
    a, b = _bezier_at(piece_points, t0), _bezier_at(piece_points, t1)
    dist = _distance_to_piece(entry_cx, entry_cy, a.index_select(0, entry_piece), b.index_select(0, entry_piece))
    half = batch.widths.index_select(0, entry_stroke) / 2.0
    # Area of the stroke's cross-section [-w/2, w/2] inside the pixel's [d - 1/2, d + 1/2].
    coverage = (torch.minimum(half, dist + 0.5) - torch.maximum(-half, dist - 0.5)).clamp(min=0.0)
    alpha = (batch.opacities.index_select(0, entry_stroke) * coverage).clamp(0.0, _MAX_ALPHA)

    # Ordered "over": pixel = bg * prod(1 - a_j) + sum_i c_i a_i prod_{j > i}(1 - a_j).
    # Cumulative sums in float64: a global cumsum of logs loses precision in float32.
    log_clear = torch.log1p(-alpha).double()
    inclusive = torch.cumsum(log_clear, 0)
    group_total = torch.zeros(pixel_ids.shape[0], dtype=torch.float64, device=device)
    group_total = group_total.index_add(0, entry_group, log_clear)
    # Sum over the later entries of the same pixel: its last inclusive sum minus this one's.
    last_inclusive = inclusive.index_select(0, group_last).index_select(0, entry_group)
    above = torch.exp(last_inclusive - inclusive).to(dtype)
    ink = batch.colors.index_select(0, entry_stroke) * (alpha * above).unsqueeze(-1)  # (E, 3)

    total_pixels = num_images * n_pixels
    if backgrounds is None:
        flat_bg = torch.ones(total_pixels, 3, device=device, dtype=dtype)
    else:  # (K, 3, H, W) -> (K * H * W, 3)
        flat_bg = backgrounds.reshape(num_images, 3, n_pixels).permute(0, 2, 1).reshape(total_pixels, 3)
    clear = torch.ones(total_pixels, device=device, dtype=dtype)
    clear = clear.index_put((pixel_ids,), torch.exp(group_total).to(dtype))
    image = flat_bg * clear.unsqueeze(-1)
    image = image.index_add(0, entry_pixel, ink)
    images = image.reshape(num_images, height, width, 3).permute(0, 3, 1, 2)
    return images, stats


class SoftRasterizer(nn.Module):
    """Module wrapper of :func:`rasterize` holding only the canvas size and settings."""

    def __init__(self, height: int, width: int, piece_length: float = 4.0) -> None:
        super().__init__()
        self.height, self.width, self.piece_length = height, width, piece_length

    def forward(self, batch: StrokeBatch, background: torch.Tensor | None = None) -> torch.Tensor:
        """(3, H, W) image of ``batch`` over ``background`` (white when None)."""
        return rasterize(batch, self.height, self.width, background, self.piece_length)
