"""The doodle guide: a real human drawing of the prompt's category, fitted to the user's strokes.

The prompt's noun phrases (and the prompt itself) are matched to the library's
categories by MiniLM similarity (exact names first); the best ``CANDIDATE_CATEGORIES``
categories' doodles are screened against the input's ink and the best
``REFINED_DOODLES`` of each fitted (``doodle_fit``). A fit that explains at least
``EXPLAINED_MIN`` of the ink and has strokes the user has not drawn completes the
drawing; each is weighted by its score, its category's similarity and how much of its
new ink lies where the prompt's new parts go (``doodle_fit.place_share``: legs below,
a tail beside), and the one whose new strokes the others agree with most is chosen
(``doodle_fit.consensus``); its new strokes, placed, and those of the next ranked fit
when that one draws mostly the same (``BLENDED``) are the guide. When no fit
explains the drawing, the user's strokes are not part of any candidate: the best
category's first doodle is drawn whole beside the drawing, at its scale, on the side a
spatial word names (else where there is most room). A completing fit's part that floats
just off the drawing is moved onto it (``doodle_fit.attach``).

Before any fit, the plan's sibling parts are mirrored from the user's own ink
(``mirror``) and its parts with a simple shape (wheels, legs, a handle, a crown...) are
drawn on the drawing's outline (``part_shapes``); the doodle draws only what is left.
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np

from autosketch.errors import NothingToDrawError
from autosketch.guide.base import GuideRequest, GuideResult
from autosketch.guide.clipart import estimate_line_width
from autosketch.guide.doodle_art import category_names
from autosketch.guide.doodle_fit import (
    DoodlePack,
    Ink,
    agreement,
    attach,
    consensus,
    fit_doodles,
    new_points,
    pack,
    place_share,
)
from autosketch.guide.doodles import GRID, load_library, with_cache
from autosketch.guide.freespace import Box, dilate
from autosketch.guide.layout import reference_height
from autosketch.guide.matching import singular_forms
from autosketch.guide.mirror import OWN_STROKES, draw_siblings, near_radius
from autosketch.guide.part_shapes import SHAPE_SOURCE, draw_shapes
from autosketch.guide.plan import MARKS, OBJECT
from autosketch.guide.prompt import (
    ABOVE,
    BELOW,
    DRAWING,
    LEFT_OF,
    ON,
    RIGHT_OF,
    content_text,
    is_part,
    parse_prompt,
    part_place,
)

if TYPE_CHECKING:
    from autosketch.guide.plan import Plan, PlanItem

# Categories whose doodles are fitted: the best this many by text similarity.
CANDIDATE_CATEGORIES = 6
# A fit explaining at least half of the user's ink means the user drew part of that doodle.
EXPLAINED_MIN = 0.5
# Doodles of each category fitted by ICP after the screen: its best this many.
REFINED_DOODLES = 8
# The guide draws the new strokes of the best-ranked fit and of the next ranked up to
# this many in all, each that has weight and is a second drawing of the same completion:
# at least ``BLEND_AGREEMENT`` of their new ink agrees (F1 at the hit radius: a majority).
# Where the two agree a line is drawn twice and stage 1 fits one stroke to it; the second
# adds what its drawer drew and the first did not (a cat's body to its legs). ShadowDraw's
# shadow blends many; past two, the strokes pile up (docs/benchmarks.md).
BLENDED = 2
BLEND_AGREEMENT = 0.5
# The next best fits the report names (category and doodle), for a user who wants another.
RUNNERS_UP = 3
# Sides a whole doodle may go to, relative to the drawing's box (dx, dy in box sizes).
SIDES = {LEFT_OF: (-1.0, 0.0), RIGHT_OF: (1.0, 0.0), BELOW: (0.0, 1.0), ABOVE: (0.0, -1.0), ON: (0.0, -1.0)}


class DoodleGuide:
    """Completes the user's drawing with a fitted human doodle (module docstring)."""

    name = "doodle"

    def __init__(self, settings: Any) -> None:
        self.settings = settings
        library = load_library(str(settings.library) if settings.library is not None else None)
        self.library = with_cache(library, settings.per_category) if settings.use_cache else library
        self._names = sorted(self.library)
        self._vectors: np.ndarray | None = None
        self._embedder: Any = None
        self._packs: dict[str, DoodlePack] = {}

    @property
    def config(self) -> dict[str, Any]:
        """The options, for the run report."""
        return self.settings.as_dict()

    # ------------------------------------------------------------------ categories

    def named_categories(self, prompt: str) -> list[str]:
        """The library categories the prompt names word for word, what is drawn first."""
        exact: list[str] = []
        # A part the prompt adds (a cat's legs) is no category to fit: what it is part of is.
        wholes = [p for p in parse_prompt(prompt).phrases if p.part_of is None and p.head not in MARKS]
        for phrase in sorted(wholes, key=lambda p: not p.drawn):
            for form in category_names(phrase):  # a sofa: a couch
                if form in self.library and form not in exact:
                    exact.append(form)
        return exact

    def categories(self, prompt: str) -> list[tuple[str, float]]:
        """The library categories the prompt names, best first, with their similarity."""
        exact = self.named_categories(prompt)
        ranked = [(name, 1.0) for name in exact]
        if self.settings.semantic:
            # A part of a named whole is no category to fit (a snowman's face is no face
            # doodle), nor is a drawn part when a whole is named ("the cat's legs attached
            # to the head": the cat's head, no skull); a part of the unnamed drawing says
            # what it is (a wing: a butterfly?).
            # The drawing a new part is added to has that part; it is not one ("the missing
            # front wheel": a bicycle, no wheel doodle laid over it).
            phrases = [p for p in parse_prompt(prompt).phrases if p.part_of in (None, DRAWING)]
            if any(p.part_of is None and not is_part(p.head) for p in phrases):
                phrases = [p for p in phrases if not (p.drawn and is_part(p.head))]
            added = {
                form for p in phrases if p.part_of == DRAWING and p.new for form in (p.head, *singular_forms(p.head))
            }
            scores = self._similarities([p.text for p in phrases] + [content_text(prompt)]).max(axis=0)
            for k in np.argsort(-scores):
                if self._names[k] not in exact and self._names[k] not in MARKS and self._names[k] not in added:
                    ranked.append((self._names[k], float(scores[k])))
                if len(ranked) >= CANDIDATE_CATEGORIES:
                    break
        return ranked[:CANDIDATE_CATEGORIES]

    def _similarities(self, queries: list[str]) -> np.ndarray:
        from autosketch.guide.embedding import MiniLMEmbedder, cached_embeddings, default_cache_dir

        if self._embedder is None:
            self._embedder = MiniLMEmbedder(self.settings.device)
            self._vectors = cached_embeddings(
                self._embedder, self._names, namespace="doodle-categories", cache_dir=default_cache_dir()
            )
        assert self._vectors is not None
        return self._embedder.encode(queries) @ self._vectors.T

    def _pack(self, name: str) -> DoodlePack:
        """The category's doodles packed for fitting (once per guide)."""
        if name not in self._packs:
            self._packs[name] = pack([d.strokes for d in self.library[name]])
        return self._packs[name]

    # ------------------------------------------------------------------ the guide

    def generate(self, request: GuideRequest) -> GuideResult:
        """The guide for ``request``: the plan's sibling parts mirrored from the user's own
        ink (``mirror.draw_siblings``), the parts with a shape drawn on the outline of the
        drawing and its siblings (``part_shapes.draw_shapes``), the rest from a fitted
        doodle (``_fitted``); the doodle is not fitted when those draw every planned part."""
        started = time.perf_counter()
        line_width = estimate_line_width(request.input_mask, request.input_render)
        if request.plan is None or not request.input_mask.any():
            return self._fitted(request, line_width, started)
        plan, layer, own = draw_own(request.plan, request.input_render, request.input_mask, line_width)
        if layer is None:
            return self._fitted(request, line_width, started)
        siblings, shaped = own["siblings"], own["shapes"]
        rest = tuple(i for i in plan.items if not drawn_here(i))
        if not any(i.box is not None and i.kind != OBJECT for i in rest):
            image = np.minimum(request.input_render, layer).astype(np.float32)
            mode = " and ".join(
                m for m, done in (("copies your own strokes", siblings), ("draws the parts' shapes", shaped)) if done
            )
            details = {"backend": "doodle", "mode": mode, **own,
                       "seconds": round(time.perf_counter() - started, 3)}  # fmt: skip
            return GuideResult(image, details, plan)
        taken = tuple(i.box for i in plan.items if i.box is not None and drawn_here(i))
        covered = dilate(layer.mean(axis=-1) < 1.0, near_radius(layer.shape, line_width))
        fitted = self._fitted(
            replace(request, plan=replace(plan, items=rest, covered=covered, taken=taken)), line_width, started
        )
        drawn_by_fit = {i.what: i for i in (fitted.plan.items if fitted.plan is not None else rest)}
        plan = replace(plan, items=tuple(drawn_by_fit.get(i.what, i) for i in plan.items))
        image = np.minimum(fitted.image, layer).astype(np.float32)
        return GuideResult(image, {**fitted.details, "siblings": siblings, "shapes": shaped}, plan)

    def _fitted(self, request: GuideRequest, line_width: float, started: float) -> GuideResult:
        """The guide of a fitted doodle (the module docstring), its strokes kept to the plan."""
        height, width = request.size
        categories = self.categories(request.prompt)
        if not categories:
            raise NothingToDrawError(
                f"no doodle category matches the prompt {request.prompt!r}; use the clipart or controlnet guide, "
                "or a guide image (path=...)"
            )
        blank = not request.input_mask.any()
        ink = None if blank else Ink.from_mask(request.input_mask, request.seed)
        fits = [] if ink is None else [(name, fit, similarity) for name, similarity in categories
                                       for fit in fit_doodles(self._pack(name), ink, REFINED_DOODLES)]  # fmt: skip
        # Only a fit that explains the drawing and has strokes the user has not drawn completes it.
        completing = [f for f in fits if f[1].explained >= EXPLAINED_MIN and not all(f[1].matched)]
        choice: dict[str, Any] = {}  # how the fits were chosen, for the report
        if completing and ink is not None:
            name, doodle, strokes, choice = self._complete(completing, ink, request.prompt, (height, width))
            mode = "completes the drawing"
        else:
            name, doodle = categories[0][0], self.library[categories[0][0]][0]
            if ink is None:
                strokes, mode = _centred(doodle.strokes, request, (height, width)), "drawn whole on the blank canvas"
            else:
                strokes = self._whole(doodle.strokes, ink.points, request, (height, width))
                mode = "drawn whole beside it"
        strokes, plan, planned = _planned(strokes, request.plan, mode == "completes the drawing", name)
        if ink is not None and mode == "completes the drawing":
            strokes = attach(strokes, request.input_mask, line_width, ink.hit)
        image = _draw(request.input_render, strokes, line_width)
        details = {
            "backend": "doodle",
            "category": name,
            "doodle": doodle.key_id,
            "mode": mode,
            "candidates": [{"category": c, "similarity": round(s, 4)} for c, s in categories],
            "explained": None,
            "stray": None,
            **choice,
            "new_strokes": len(strokes),
            **planned,
            "line_width_px": round(float(line_width), 3),
            "credit": "Quick, Draw! by Google, CC BY 4.0",
            "seconds": round(time.perf_counter() - started, 3),
        }
        return GuideResult(image, details, plan)

    def _complete(self, completing, ink: Ink, prompt: str, size: tuple[int, int]):
        """The completing fits' best (``consensus``) and the fit blended with it (``BLENDED``).

        Args:
            completing: (category, fit, similarity) of every fit that completes the drawing.

        Returns:
            the best fit's category and doodle, the new strokes to draw (canvas pixels)
            and the report's account of the choice.
        """
        # A fit counts as much as its category is what the prompt names (an exact name: 1)
        # and as its new ink lies where the prompt's new parts go (``place_share``).
        places = new_part_places(prompt)
        weights = [max(f.score, 0.0) * similarity * place_share(f, ink.points, places, size)
                   for _, f, similarity in completing]  # fmt: skip
        order = consensus([f for _, f, _ in completing], weights, ink.hit)
        best = completing[order[0]][1]
        new = new_points(best)
        blended = [
            k
            for k in order[1:BLENDED]
            if weights[k] > 0 and agreement(new, new_points(completing[k][1]), ink.hit) >= BLEND_AGREEMENT
        ]
        others = [k for k in order[1:] if k not in blended]

        def named(k: int) -> dict[str, Any]:
            category, fit, _ = completing[k]
            return {"category": category, "doodle": self.library[category][fit.index].key_id,
                    "weight": round(weights[k], 4)}  # fmt: skip

        choice = {
            "explained": round(best.explained, 4),
            "stray": round(best.stray, 4),
            "weight": round(weights[order[0]], 4),
            "parts_in_place": round(place_share(best, ink.points, places, size), 4) if places else None,
            "blended": [named(k) for k in blended],
            "runners_up": [named(k) for k in others[:RUNNERS_UP]],
        }
        drawn = [completing[k][1] for k in (order[0], *blended)]
        strokes = [s for fit in drawn for s, m in zip(fit.strokes, fit.matched) if not m]
        name = completing[order[0]][0]
        return name, self.library[name][best.index], strokes, choice

    def _whole(self, strokes, ink, request: GuideRequest, size: tuple[int, int]) -> list[np.ndarray]:
        """``strokes`` (grid units) as big as the drawing (at most the region), beside it on
        the named or roomiest side, within the canvas or the region."""
        height, width = size
        start, stop = np.zeros(2), np.array([width, height], dtype=np.float64)
        if request.region is not None:
            ys, xs = np.nonzero(request.region)
            start, stop = np.array([xs.min(), ys.min()], float), np.array([xs.max() + 1, ys.max() + 1], float)
        low, high = ink.min(axis=0), ink.max(axis=0)
        side_px = min(float(np.maximum(high - low, 1.0).max()), float((stop - start).min()))
        scale = side_px / GRID
        named = [r.kind for r in parse_prompt(request.prompt).relations if r.anchor == DRAWING and r.kind in SIDES]
        order = named + [side for side in SIDES if side not in named]

        def corner(side: str) -> np.ndarray:
            """The doodle box's top-left corner: next to the drawing's box on ``side``, standing
            on its bottom when beside it, centred on it when above or below."""
            dx, dy = SIDES[side]
            x = low[0] - side_px if dx < 0 else high[0] if dx > 0 else (low[0] + high[0] - side_px) / 2
            y = low[1] - side_px if dy < 0 else high[1] if dy > 0 else high[1] - side_px
            return np.array([x, y])

        def room(side: str) -> float:
            at = corner(side)
            inside = np.clip(at + side_px, start, stop) - np.clip(at, start, stop)
            return float(np.prod(np.maximum(inside, 0.0)))

        side = order[0] if named else max(order, key=room)
        at = np.clip(corner(side), start, np.maximum(stop - side_px, start))
        return [at + scale * s for s in strokes]


def draw_own(
    plan: Plan, render: np.ndarray, ink: np.ndarray, line_width: float
) -> tuple[Plan, np.ndarray | None, dict[str, Any]]:
    """The plan's parts drawn before any doodle is fitted: siblings from the user's own ink
    (``mirror.draw_siblings``), then the parts with a shape on the outline of the drawing
    and those siblings (``part_shapes.draw_shapes``).

    Returns:
        (plan, layer, details): the plan with those items' ``source`` saying so, their ink
        on white ((H, W, 3) float32, None when nothing was drawn), and the report's
        ``siblings``, ``shapes`` and ``line_width_px``.
    """
    plan, layer, siblings = draw_siblings(plan, render, ink, line_width)
    whole = ink if layer is None else ink | (layer.mean(axis=-1) < 1.0)
    plan, shaped = draw_shapes(plan, whole, line_width)
    if shaped:
        white = np.ones_like(render, dtype=np.float32)
        drawn = _draw(white, [s for part in shaped for s in part.strokes], line_width)
        layer = drawn if layer is None else np.minimum(layer, drawn)
    details = {
        "siblings": siblings,
        "shapes": [{"what": p.item.what, "shape": p.shape, "strokes": len(p.strokes)} for p in shaped],
        "line_width_px": round(float(line_width), 3),
    }
    return plan, layer, details


def drawn_here(item: PlanItem) -> bool:
    """Whether the item was drawn before the doodle fit: mirrored from the user's own
    strokes or drawn as its part's shape."""
    return item.source.startswith((OWN_STROKES, SHAPE_SOURCE))


def new_part_places(prompt: str) -> list[str]:
    """Where each new part the prompt names goes on its whole (``prompt.part_place``), for
    the parts with a known place: "draw the cat's body, four legs and tail" -> below,
    below, next_to."""
    phrases = parse_prompt(prompt).phrases
    places = [part_place(p.head, phrases[p.part_of].head if p.part_of >= 0 else None)
              for p in phrases if p.part_of is not None and not p.drawn]  # fmt: skip
    return [place for place in places if place is not None]


def _planned(strokes: list[np.ndarray], plan: Plan | None, completing: bool, category: str):
    """The strokes (canvas pixels) that enter the guide, the plan as drawn and the report's
    account: a completion's strokes outside every plan box are left out (``Plan.keep``),
    unless that leaves none and no other drawer drew a part of the plan (then all are
    drawn and the report says so); a doodle drawn
    whole is the plan's first new object, laid out where it went."""
    if plan is None or not strokes:
        return strokes, plan, {}
    if not completing:
        points = np.concatenate(strokes)
        low, high = points.min(axis=0), points.max(axis=0)
        return strokes, plan.placed(None, Box(low[0], low[1], high[0], high[1]), f"doodle ({category})"), {}
    keep = plan.keep(strokes)
    if not any(keep) and plan.taken:  # the plan's other parts are drawn: nothing strays in
        return [], plan, {"outside_plan": len(keep), "plan_note": "no stroke in a plan box: none drawn"}
    if not any(keep):
        return (
            strokes,
            plan,
            {"outside_plan": sum(not k for k in keep), "plan_note": "no stroke in a plan box: all drawn"},
        )
    return [s for s, k in zip(strokes, keep) if k], plan, {"outside_plan": sum(not k for k in keep)}


def _centred(strokes, request: GuideRequest, size: tuple[int, int]) -> list[np.ndarray]:
    """``strokes`` (grid units) on a blank canvas: a square as tall as the clip-art layout's
    reference height (``layout.reference_height``), centred in the canvas or the region."""
    height, width = size
    start, stop = np.zeros(2), np.array([width, height], dtype=np.float64)
    if request.region is not None:
        ys, xs = np.nonzero(request.region)
        start, stop = np.array([xs.min(), ys.min()], float), np.array([xs.max() + 1, ys.max() + 1], float)
    side_px = min(reference_height(None, height, width), float((stop - start).min()))
    at = (start + stop - side_px) / 2
    return [at + side_px / GRID * s for s in strokes]


def _draw(render: np.ndarray, strokes: list[np.ndarray], line_width: float) -> np.ndarray:
    """``render`` (H, W, 3) with ``strokes`` (canvas pixels) drawn on it in black."""
    from autosketch.raster.preview import render_sketch
    from autosketch.sketch import Sketch, Stroke, ViewBox

    height, width = render.shape[:2]
    lines = [Stroke.from_polyline(s, width=line_width) for s in strokes if len(s) >= 2]
    if not lines:
        return render.astype(np.float32)
    layer = render_sketch(Sketch(ViewBox(0.0, 0.0, float(width), float(height)), tuple(lines)), max(height, width))
    return np.minimum(render, layer[:height, :width]).astype(np.float32)
