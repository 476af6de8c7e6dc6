"""Fixed per-run maps computed once from the guide and the input render (numpy + scipy)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from autosketch.optimize.crossing import canvas_cells, ink_across, tangent_field

# Guide lines at most this much (px, per side) thicker than the new strokes are left as
# they are: thinning them would only blur their edges.
THIN_ENOUGH_PX = 1.0
# Guide lines are not thinned below this width (px): narrower, a diagonal line falls apart
# into separate pixels.
THINNEST_PX = 1.5
# A pixel darker than this is ink (the masks of the input, the guide and new strokes).
INK_THRESHOLD = 0.25
# Rec. 601 luma weights: how dark a pixel looks.
_LUMA = np.array([0.299, 0.587, 0.114], dtype=np.float32)


def darkness(image: np.ndarray) -> np.ndarray:
    """Ink amount of an RGB image. image: (H, W, 3) in [0, 1] -> (H, W) float32, 0 = white."""
    return (1.0 - np.asarray(image, np.float32) @ _LUMA).clip(0.0, 1.0)


@dataclass(frozen=True, eq=False)
class CompletionMaps:
    """What stage 1 knows about where ink belongs, all (H, W) float32 in pixels.

    Attributes:
        guide_ink: darkness of the guidance image.
        input_ink: darkness of the rendered input sketch.
        input_mask: True where the input has ink (``input_ink`` above ``ink_threshold``).
        distance_to_input: signed distance (px) to the edge of the input's ink: positive
            outside it, negative inside (so a penalty on it has a gradient on the ink too).
        distance_to_guide: distance (px) to the nearest guide ink pixel outside the input.
        new_ink: guide ink that the input does not already draw (where new strokes belong),
            its lines thinned to the new strokes' width when ``line_width_px`` is given.
        target: what the completed raster should look like: the input's own ink near the
            input, the guide's elsewhere (the guide's copy of the input is not asked for).
        distance_outside_region: distance (px) to the region new strokes must stay in, 0
            inside it; None without a region.
        input_tangent: (H, W, 2) unit tangent (x, y) of the input line nearest each pixel;
            None without the input's centre lines and their tangents.
        ink_threshold: the darkness above which these maps count a pixel as ink.
    """

    guide_ink: np.ndarray
    input_ink: np.ndarray
    input_mask: np.ndarray
    distance_to_input: np.ndarray
    distance_to_guide: np.ndarray
    new_ink: np.ndarray
    target: np.ndarray
    distance_outside_region: np.ndarray | None = None
    input_tangent: np.ndarray | None = None
    ink_threshold: float = INK_THRESHOLD


def completion_maps(
    guide: np.ndarray,
    input_render: np.ndarray,
    *,
    input_centerlines: np.ndarray | None = None,
    input_tangents: np.ndarray | None = None,
    input_half_width_px: float = 0.0,
    ink_threshold: float = INK_THRESHOLD,
    clearance_px: float = 2.0,
    input_aware: bool = True,
    line_width_px: float | None = None,
    region: np.ndarray | None = None,
) -> CompletionMaps:
    """Maps for stage 1 from the guide (H, W, 3) and input render (H, W, 3), both in [0, 1].

    Args:
        input_centerlines: (P, 2) pixel points densely along the input strokes. With them
            the distance to the input is measured to the centre lines (minus
            ``input_half_width_px``), which has a slope everywhere inside the ink; without
            them it is the signed distance to the ink mask, flat inside thin lines.
        input_tangents: (P, 2) unit tangents of the strokes at ``input_centerlines``. With
            them, guide ink within the clearance that crosses the input's lines (a wheel
            over a car's sill) stays new ink; only the ink along them is the guide's copy.
        clearance_px: widens the input's ink when deciding which guide ink is new, so
            that a guide drawn slightly off the input's lines does not ask for a second
            copy of them.
        input_aware: False fits the whole guide, its copy of the input included, and
            samples strokes from all of its ink (DiffSketcher's set-up, for ablations).
        line_width_px: the width new strokes will have (the input's). Guide lines
            thicker than this are thinned to it in ``new_ink`` (``thinned_ink``), so that
            one stroke fills a guide line instead of a bundle of parallel ones. None
            keeps the guide's ink as it is.
        region: (H, W) bool, where new strokes must stay: ``new_ink`` (and so ``target``)
            is cut to it, after thinning (the guide's line widths are measured on all of
            it), and ``distance_outside_region`` measures how far a point is out of it.
    """
    if guide.shape != input_render.shape:
        raise ValueError(f"guide {guide.shape} and input render {input_render.shape} differ in size")
    guide_ink, input_ink = darkness(guide), darkness(input_render)
    input_mask = input_ink > ink_threshold
    if input_centerlines is not None and len(input_centerlines):
        cells, _ = canvas_cells(input_centerlines, input_mask.shape)
        centre = np.zeros_like(input_mask)
        centre[cells[:, 1], cells[:, 0]] = True
        distance_to_input = _distance_to(centre, guide_ink.shape) - np.float32(input_half_width_px)
    else:
        distance_to_input = _distance_to(input_mask, guide_ink.shape) - _distance_to(~input_mask, guide_ink.shape)
    # Thinned before the input's copy is cut out: a guide line wider than the clearance
    # would leave fringes along the input that ask for strokes of their own.
    wanted = guide_ink if line_width_px is None else thinned_ink(guide_ink, line_width_px, ink_threshold)
    tangent = None
    if input_tangents is not None and input_centerlines is not None and len(input_centerlines):
        tangent = tangent_field(input_centerlines, input_tangents, guide_ink.shape)
    new_ink = wanted
    if input_aware:
        keep = distance_to_input > clearance_px
        if tangent is not None:  # the guide's own ink that crosses the input's lines is new too
            own = np.clip(guide_ink - input_ink, 0.0, 1.0)  # the guide's ink less the input's copy
            across = ink_across(own, tangent, max(1.0, line_half_width(own, ink_threshold)))
            keep |= across & (distance_to_input > 0) & (own > ink_threshold)
        new_ink = np.where(keep, wanted, 0.0).astype(np.float32)
    if region is not None:  # the guide's content outside the region is not asked for
        new_ink = np.where(region, new_ink, 0.0).astype(np.float32)
    distance_to_guide = _distance_to(new_ink > ink_threshold, guide_ink.shape)
    target = np.maximum(new_ink, input_ink).astype(np.float32) if input_aware else guide_ink
    outside = None if region is None else _distance_to(region, guide_ink.shape)
    return CompletionMaps(
        guide_ink,
        input_ink,
        input_mask,
        distance_to_input,
        distance_to_guide,
        new_ink,
        target,
        outside,
        tangent,
        ink_threshold,
    )


def line_half_width(ink: np.ndarray, threshold: float) -> float:
    """Typical half width (px) of the lines in ``ink`` (H, W): the median depth of their centres.

    A pixel's depth is its distance to the nearest pixel outside the ink; the centre
    pixels are the local maxima of depth (the medial axis), where depth is the local
    half width plus half a pixel (depth counts from pixel centres). 0.0 without ink.
    """
    mask = ink > threshold
    if not mask.any():
        return 0.0
    depth = ndimage.distance_transform_edt(mask)
    centre = mask & (depth >= ndimage.maximum_filter(depth, size=3))
    return max(0.0, float(np.median(depth[centre])) - 0.5)


def thinned_ink(ink: np.ndarray, width_px: float, threshold: float) -> np.ndarray:
    """``ink`` (H, W) with its lines pared down to about ``width_px`` wide: (H, W) float32.

    Every line loses the same depth from both sides (its typical half width, less half of
    ``width_px`` or of THINNEST_PX), with a one-pixel soft edge; lines no thicker than
    that (to within THIN_ENOUGH_PX per side) are returned unchanged. Parts of a line
    thinner than the typical one thin more and may vanish; ends shorten by the depth
    removed.
    """
    cut = line_half_width(ink, threshold) - max(width_px, THINNEST_PX) / 2.0
    if cut <= THIN_ENOUGH_PX:
        return ink
    depth = ndimage.distance_transform_edt(ink > threshold)
    return (ink * np.clip(depth - cut, 0.0, 1.0)).astype(np.float32)


def _distance_to(mask: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Distance (px) of every pixel to the nearest True pixel; the diagonal where none is True."""
    if not mask.any():
        return np.full(shape, float(np.hypot(*shape)), np.float32)
    return ndimage.distance_transform_edt(~mask).astype(np.float32)
