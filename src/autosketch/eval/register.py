"""How far one drawing's ink lies from another's: a translation-only registration.

The bench's style variants are meant to be the case's partial in another style, on the
same spot. The Quick, Draw! cases' variants are not: each is the partial moved by
(+8, +8) user units (the variant generator applied the viewBox's transform to the
points and kept the viewBox), so the case's ``guide.png``, which lines up with
``partial.svg``, does not line up with them, and stage 1 redraws the guide's copy of
the input next to the variant's. ``ink_offset`` measures such a shift from the ink
itself (nothing about the bench is assumed), so that the eval can move the guide with
the variant (``harness``).

The estimate starts from the difference of the two ink centroids and refines it by
iterative closest points (each point of the moved ink to its nearest reference point,
translation only), which also holds where a variant reshapes the lines (jitter,
straightening, rounding) while keeping them on the same spot.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from autosketch.eval.ink import ink_points
from autosketch.sketch import Sketch

# The reference ink is sampled this finely (share of the diagonal): a nearest sample is
# then within half of it of the nearest point on the line, the estimate's resolution.
FINE_STEP_FRAC = 0.0005
# Closest-point refinements of the centroid estimate.
REFINE_STEPS = 20
# Refinement stops once a step moves the estimate by less than this share of the diagonal.
CONVERGED_FRAC = 1e-5
# Nearest-point pairs farther apart than this share of the diagonal are not the same
# line (a variant that lost or added a piece); they are left out of a refinement step.
PAIR_REACH_FRAC = 0.05


def ink_offset(reference: Sketch, moved: Sketch) -> tuple[float, float]:
    """The translation (dx, dy), user units, that carries ``reference``'s ink onto ``moved``'s.

    Both sketches are measured on the same canvas (``reference``'s viewBox diagonal).
    Returns (0.0, 0.0) when either has no ink.
    """
    diag = reference.viewbox.diagonal
    fixed = ink_points(list(reference.strokes), diag, FINE_STEP_FRAC)
    mobile = ink_points(list(moved.strokes), diag)
    if not len(fixed) or not len(mobile):
        return 0.0, 0.0
    offset = mobile.mean(axis=0) - fixed.mean(axis=0)
    tree = cKDTree(fixed)
    for _ in range(REFINE_STEPS):
        distances, nearest = tree.query(mobile - offset)
        paired = distances <= PAIR_REACH_FRAC * diag
        if not paired.any():
            break
        step = np.mean(mobile[paired] - offset - fixed[nearest[paired]], axis=0)
        offset = offset + step
        if np.hypot(*step) < CONVERGED_FRAC * diag:
            break
    return float(offset[0]), float(offset[1])


# A measured offset shorter than this share of the diagonal is registration noise (the
# reshaped variants of the aligned TU-Berlin cases measure up to 0.2 %), not a shift.
ALIGNED_FRAC = 0.005


def guide_shift(reference: Sketch, moved: Sketch) -> tuple[float, float]:
    """How far a guide that lines up with ``reference`` must move to line up with ``moved``.

    Returns:
        (right, down) as fractions of ``reference``'s viewBox width and height (the
        ``shift`` of ``ImageGuide``); (0.0, 0.0) when the two are aligned within
        ALIGNED_FRAC of the diagonal.
    """
    dx, dy = ink_offset(reference, moved)
    box = reference.viewbox
    if np.hypot(dx, dy) < ALIGNED_FRAC * box.diagonal:
        return 0.0, 0.0
    return dx / box.width, dy / box.height
