"""Stage 1's weight-free losses and the overlap penalty (kornia-style functions).

Images are (B, 1, H, W) darkness maps (0 = white, 1 = full ink), B = 1 unless several
candidates are fitted at once; a loss of a batch is the mean of its images' losses.
Stroke samples are (N, K, 2) pixel coordinates (x right, y down).
"""

from __future__ import annotations

import functools

import torch
import torch.nn.functional as F

# SSIM's stabilising constants for signals in [0, 1] (Wang et al. 2004: (0.01 L)², (0.03 L)²).
_SSIM_C1 = 0.01**2
_SSIM_C2 = 0.03**2


def sample_map(field: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """Bilinear lookup of a map at pixel positions.

    Args:
        field: (H, W) float map.
        points: (..., 2) pixel coordinates.
    Returns:
        (...) values; points outside the canvas read the nearest border value.
    """
    h, w = field.shape
    flat = points.reshape(1, 1, -1, 2)
    # grid_sample's align_corners=False maps -1 and 1 to the outer pixel edges.
    grid = torch.stack([flat[..., 0] / w * 2.0 - 1.0, flat[..., 1] / h * 2.0 - 1.0], dim=-1)
    values = F.grid_sample(field[None, None], grid, mode="bilinear", padding_mode="border", align_corners=False)
    return values.reshape(points.shape[:-1])


def multiscale_l2(raster: torch.Tensor, target: torch.Tensor, levels: int = 4) -> torch.Tensor:
    """Mean squared difference at full resolution and ``levels - 1`` average-pooled halvings.

    Coarse levels give strokes a gradient towards ink that they do not yet touch.
    raster: (B, 1, H, W), target: (1, 1, H, W) or (B, 1, H, W) -> scalar (mean over B).
    """
    target = target.expand_as(raster)
    loss = raster.new_zeros(())
    for level in range(levels):
        if level:
            raster, target = F.avg_pool2d(raster, 2, ceil_mode=True), F.avg_pool2d(target, 2, ceil_mode=True)
        loss = loss + F.mse_loss(raster, target) * (4.0**level) ** 0.5
    return loss / levels


def _gaussian_taps(size: int, sigma: float, device, dtype) -> torch.Tensor:
    """A normalised 1-D Gaussian: (size,)."""
    coords = torch.arange(size, device=device, dtype=dtype) - (size - 1) / 2.0
    g = torch.exp(-(coords**2) / (2.0 * sigma**2))
    return g / g.sum()


@functools.lru_cache(maxsize=8)
def _blur_matrix(n: int, window: int, sigma: float, device: torch.device, dtype: torch.dtype) -> torch.Tensor:
    """The 1-D Gaussian blur of a length-``n`` signal with replicated edges, as a matrix:
    (n, n), row i holding the taps that pixel i gathers (taps past an edge fall on it)."""
    taps = _gaussian_taps(window, sigma, device, dtype)
    pad = window // 2
    rows = torch.arange(n, device=device).repeat_interleave(window)
    columns = (rows + torch.arange(window, device=device).repeat(n) - pad).clamp(0, n - 1)
    matrix = torch.zeros(n, n, device=device, dtype=dtype)
    return matrix.index_put_((rows, columns), taps.repeat(n), accumulate=True)


def _blur(channels: torch.Tensor, window: int, sigma: float) -> torch.Tensor:
    """Gaussian blur of each channel. channels: (B, C, H, W) -> (B, C, H, W), edges replicated.

    The blur is separable, so it is ``Bh @ X @ Bw^T`` with ``_blur_matrix``'s banded
    matrices: two batched matrix products whose backward pass is two more. On a 2-core
    CPU this is ~3x faster forward and backward than a depthwise convolution of the
    replicate-padded channels, which gives the same image.
    """
    h, w = channels.shape[-2:]
    rows = _blur_matrix(h, window, sigma, channels.device, channels.dtype)
    columns = rows if w == h else _blur_matrix(w, window, sigma, channels.device, channels.dtype)
    return rows @ channels @ columns.T


def target_moments(target: torch.Tensor, window: int = 11, sigma: float = 1.5) -> torch.Tensor:
    """The target's local mean and mean square for ``ssim_loss``, computed once for a fixed
    target: (1, 1, H, W) -> (1, 2, H, W)."""
    y = target[:, 0]
    return _blur(torch.stack([y, y * y], dim=1), window, sigma)


def ssim_loss(
    raster: torch.Tensor,
    target: torch.Tensor,
    window: int = 11,
    sigma: float = 1.5,
    moments: torch.Tensor | None = None,
) -> torch.Tensor:
    """1 - mean SSIM with a Gaussian window, in [0, 1].

    raster: (B, 1, H, W), target: (1, 1, H, W) or (B, 1, H, W) -> scalar (mean over B).
    moments: ``target_moments(target, window, sigma)`` when the target is fixed (stage 1
    calls this every step against one target); None computes them here.
    """
    x, y = raster[:, 0], target.expand_as(raster)[:, 0]
    mu_y, yy = (
        (moments if moments is not None else target_moments(target, window, sigma))
        .expand(raster.shape[0], 2, *raster.shape[2:])
        .unbind(dim=1)
    )
    mu_x, xx, xy = _blur(torch.stack([x, x * x, x * y], dim=1), window, sigma).unbind(dim=1)
    var_x, var_y, cov = xx - mu_x**2, yy - mu_y**2, xy - mu_x * mu_y
    ssim = ((2 * mu_x * mu_y + _SSIM_C1) * (2 * cov + _SSIM_C2)) / (
        (mu_x**2 + mu_y**2 + _SSIM_C1) * (var_x + var_y + _SSIM_C2)
    )
    return 1.0 - ssim.mean()


def guide_pull(samples: torch.Tensor, distance_to_guide: torch.Tensor, scale_px: float) -> torch.Tensor:
    """Pull stroke samples onto guidance lines: mean of (d / scale)² with d the distance map.

    samples: (N, K, 2) pixels; distance_to_guide: (H, W) pixels -> scalar.
    """
    return (sample_map(distance_to_guide, samples) / scale_px).pow(2).mean()


def overlap_penalty(
    samples: torch.Tensor,
    distance_to_input: torch.Tensor,
    clearance_px: float,
    input_tangent: torch.Tensor | None = None,
) -> torch.Tensor:
    """The paper's overlap penalty (eq. 3), made differentiable.

    The paper counts sample points that fall on the input's ink, 1[M(x) = 1]. That count is
    piecewise constant in x: its derivative is zero almost everywhere, so by itself it
    cannot move a stroke off the input. Here each sample pays a hinge on its signed
    distance to the input ink instead, ``relu(1 - d / clearance)²``: zero cost beyond the
    clearance, a growing cost closer in and deeper inside the ink (d < 0 there), and a
    gradient that always points away from the ink.

    With ``input_tangent`` each sample's cost is weighted by cos² of the angle between its
    stroke and the input line nearest it: a stroke running along the user's line retraces
    it and pays in full, one crossing it (a wheel over a car's sill) pays nothing there.

    samples: (N, K, 2) pixels; distance_to_input: (H, W) signed distance in pixels
    (negative on the ink); input_tangent: (H, W, 2) unit tangents (x, y) -> scalar (mean
    per sample).
    """
    d = sample_map(distance_to_input, samples)
    cost = F.relu(1.0 - d / clearance_px).pow(2)
    if input_tangent is not None:
        cost = cost * _alignment(samples, input_tangent)
    return cost.mean()


def _alignment(samples: torch.Tensor, input_tangent: torch.Tensor) -> torch.Tensor:
    """cos² of the angle between each sample's stroke direction and the input tangent at its
    nearest pixel: samples (N, K, 2) pixels, input_tangent (H, W, 2) -> (N, K)."""
    step = torch.gradient(samples, dim=1)[0]
    direction = step / step.norm(dim=-1, keepdim=True).clamp_min(1e-6)
    h, w = input_tangent.shape[:2]
    col = samples[..., 0].detach().round().long().clamp(0, w - 1)
    row = samples[..., 1].detach().round().long().clamp(0, h - 1)
    return (direction * input_tangent[row, col]).sum(dim=-1).pow(2)


def region_penalty(samples: torch.Tensor, distance_outside: torch.Tensor, scale_px: float) -> torch.Tensor:
    """Keeps strokes in a region: each sample pays ``(d / scale)²`` for its distance ``d``
    outside it (nothing inside), a gradient pointing back in.

    samples: (N, K, 2) pixels; distance_outside: (H, W) px, 0 inside -> scalar (mean per sample).
    """
    return (sample_map(distance_outside, samples) / scale_px).pow(2).mean()


def bezier_samples(points: torch.Tensor, count: int) -> torch.Tensor:
    """Points along one-segment cubics. points: (N, 4, 2) -> (N, count, 2), ends included."""
    t = torch.linspace(0.0, 1.0, count, device=points.device, dtype=points.dtype)[:, None]
    s = 1.0 - t
    basis = torch.cat([s**3, 3 * s * s * t, 3 * s * t * t, t**3], dim=1)  # (count, 4)
    return torch.einsum("kc,ncd->nkd", basis, points)
