"""Which way the input's lines run, and which guide ink crosses them (numpy + scipy).

A guide is never drawn exactly on the input, so the guide ink close to the input's lines is
mostly its own copy of them, running along them: that is not asked of new strokes. But a new
part often crosses the user's lines, as a wheel crosses a car's sill or a leg meets a body:
that ink runs across them. The two are told apart by direction. The input's direction is
known exactly, from its strokes' tangents; the guide's, from the structure tensor of the
guide ink the input does not explain (``ink_across``).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

# Guide ink counts as crossing when its gradient has more energy along the input's line
# than across it: the guide's line meets the input's at more than 45°, nearer across than along.
ACROSS_SHARE = 0.5
# The gradients are taken on the ink lightly smoothed (px), so that an aliased edge has a direction.
GRADIENT_SIGMA_PX = 1.0


def polyline_tangents(points: np.ndarray) -> np.ndarray:
    """Unit tangents of a polyline: points (P, 2) -> (P, 2); zeros where it does not move."""
    if len(points) < 2:
        return np.zeros_like(points, dtype=np.float64)
    step = np.gradient(np.asarray(points, np.float64), axis=0)
    length = np.linalg.norm(step, axis=1, keepdims=True)
    return np.divide(step, length, out=np.zeros_like(step), where=length > 0)


def canvas_cells(points: np.ndarray, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """The pixel cells (x, y) of ``points`` (P, 2) that lie on a canvas of ``shape`` (H, W):
    (M, 2) int cells and the (P,) bool mask of the points they come from."""
    h, w = shape
    cells = np.floor(np.asarray(points)).astype(int).reshape(-1, 2)
    on = (cells[:, 0] >= 0) & (cells[:, 0] < w) & (cells[:, 1] >= 0) & (cells[:, 1] < h)
    return cells[on], on


def tangent_field(points: np.ndarray, tangents: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """The unit tangent of the input line nearest each pixel: (H, W, 2) (x, y).

    points: (P, 2) pixel points densely along the input's centre lines; tangents: (P, 2)
    their unit tangents. Zeros everywhere without points on the canvas.
    """
    h, w = shape
    field = np.zeros((h, w, 2), np.float32)
    cells, on = canvas_cells(points, shape)
    if not on.any():
        return field
    tangents = np.asarray(tangents)[on]
    at_cell = np.zeros((h, w, 2), np.float32)
    at_cell[cells[:, 1], cells[:, 0]] = tangents
    centre = np.zeros((h, w), bool)
    centre[cells[:, 1], cells[:, 0]] = True
    _, (rows, cols) = ndimage.distance_transform_edt(~centre, return_indices=True)
    return at_cell[rows, cols]


def ink_across(ink: np.ndarray, tangents: np.ndarray, sigma_px: float) -> np.ndarray:
    """Where the lines of ``ink`` (H, W) run across the input's (``tangents``, (H, W, 2)): (H, W) bool.

    The structure tensor J of ``ink`` (its gradients' outer products, averaged over
    ``sigma_px``) holds the gradient energy each way; a line's gradient points across it. So
    ``uᵀ J u / tr J``, with u the input's tangent, is near 0 on ink running along the input
    and near 1 on ink crossing it at right angles. Pixels without gradient (or without an
    input tangent) are not across.
    """
    smooth = ndimage.gaussian_filter(np.asarray(ink, np.float64), GRADIENT_SIGMA_PX)
    gy, gx = np.gradient(smooth)
    jxx, jxy, jyy = (ndimage.gaussian_filter(g, sigma_px) for g in (gx * gx, gx * gy, gy * gy))
    ux, uy = tangents[..., 0].astype(np.float64), tangents[..., 1].astype(np.float64)
    along = ux * ux * jxx + 2.0 * ux * uy * jxy + uy * uy * jyy
    total = jxx + jyy
    share = np.divide(along, total, out=np.zeros_like(total), where=total > 1e-9 * max(float(total.max()), 1e-12))
    return share > ACROSS_SHARE
