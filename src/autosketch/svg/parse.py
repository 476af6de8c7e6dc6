"""Reading: an SVG document -> ``Sketch`` (strokes and fills in root viewBox user units).

The gate (``safe_xml``) checks and parses the text; ``render_tree`` prepares the copy
svgelements reads (path data, transforms, the style cascade, colours); ``shapes`` turns
each shape into cubic chains. A shape is a ``Stroke`` per subpath when its stroke paint
is set, visible and wider than 0, and a ``FilledShape`` when its fill is (both when both).
"""

from __future__ import annotations

import io
import math
import os
import re
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np
from svgelements import SVG, Shape, SimpleLine

from autosketch.errors import EmptySketchError, SVGParseError
from autosketch.geometry.bezier import cubic_points, line_to_cubic
from autosketch.sketch import FilledShape, Origin, Sketch, Stroke, SVGSource, ViewBox
from autosketch.svg import shapes, units
from autosketch.svg.limits import ReadLimits
from autosketch.svg.names import shown
from autosketch.svg.render_tree import UID_ATTRIBUTE, ShapeFacts, prepare
from autosketch.svg.safe_xml import read_document
from autosketch.svg.write import check_writable

# Size of an SVG without viewBox or usable width/height (the CSS default object size).
DEFAULT_WIDTH, DEFAULT_HEIGHT = 300.0, 150.0
# Smallest viewBox or viewport side we accept, in user units (smaller ones are garbage).
MIN_SIZE = 1e-6
_HIDDEN = ("hidden", "collapse")
# What svgelements raises on garbage it does not expect (seen in fuzzing).
_SVGELEMENTS_ERRORS = (ValueError, TypeError, IndexError, KeyError, AttributeError, ArithmeticError, RecursionError)
# A closed subpath whose area is below this fraction of its squared extent fills nothing.
_DEGENERATE_AREA = 1e-9


def read_svg(source: str | os.PathLike | bytes, limits: ReadLimits = ReadLimits(), *, blank_ok: bool = False) -> Sketch:
    """Read an SVG document into a ``Sketch``.

    Args:
        source: a file path (``str`` or ``os.PathLike``); ``bytes`` are document
            content, and so is a ``str`` whose first non-blank character is "<".
        limits: size, element, depth and coordinate bounds for untrusted input.
        blank_ok: a document that draws nothing at all (no stroke, no fill) is a blank
            canvas, returned as a sketch without strokes (to draw on from a prompt alone).

    Returns:
        The sketch: strokes and fills in document order, in the root's viewBox user
        units, with the original text kept in ``sketch.source`` for writing back.

    Raises:
        InputError: the file cannot be read.
        SVGLimitError: the document is outside ``limits``.
        SVGParseError: it is not a well-formed, safe SVG document, or a coordinate or
            width is non-finite or beyond ``limits.max_abs_coordinate``.
        EmptySketchError: it has no visible stroked shape (and, with ``blank_ok``, a fill).
    """
    document = read_document(source, limits)
    name = document.name
    svg_source = SVGSource(document.text, document.encoding)
    check_writable(svg_source, name)  # before the expensive work: refuse now what cannot be written
    viewbox = root_viewbox(document.root, limits, name)
    text, facts = prepare(document.root, viewbox, limits, name)
    with svgelements_boundary(name, "the document"):
        drawn = [e for e in SVG.parse(io.StringIO(text), reify=False).elements() if isinstance(e, Shape)]
    strokes: list[Stroke] = []
    fills: list[FilledShape] = []
    for shape in drawn:
        shape_facts = facts[int(shape.values[UID_ATTRIBUTE])]
        stroke_list, fill = _read_shape(shape, shape_facts, viewbox, limits, name)
        if fill is not None:
            fills.append(fill)
        strokes.extend(stroke_list)
    if not strokes and not (blank_ok and not fills):
        raise EmptySketchError(
            f"{name} has no stroked paths to complete; draw at least one stroke "
            "(a path, line or polyline with a stroke colour and a width above 0)."
        )
    return Sketch(viewbox, tuple(strokes), tuple(fills), svg_source)


def blank_svg(width: float, height: float) -> Sketch:
    """A blank canvas of ``width`` x ``height`` user units (px), as the document
    ``<svg viewBox="0 0 W H" width="W" height="H"/>`` read back (so it writes like any input)."""
    text = (
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {width:g} {height:g}" '
        f'width="{width:g}" height="{height:g}">\n</svg>\n'
    )
    return read_svg(text, blank_ok=True)


@contextmanager
def svgelements_boundary(name: str, what: str) -> Iterator[None]:
    """Turn the assorted exceptions svgelements raises on garbage into ``SVGParseError``."""
    try:
        yield
    except _SVGELEMENTS_ERRORS as exc:
        raise SVGParseError(
            f"{name}: svgelements cannot read {what} ({type(exc).__name__}: {exc}); fix or remove it."
        ) from exc


def root_viewbox(root, limits: ReadLimits, name: str) -> ViewBox:
    """The root's viewBox, else ``0 0 width height`` (px; 300 x 150 when missing or relative)."""
    raw = root.get("viewBox")
    if raw is not None and raw.strip():
        try:
            values = [float(v) for v in re.split(r"[\s,]+", raw.strip())]
        except ValueError:
            values = []
        if (
            len(values) == 4
            and all(math.isfinite(v) and abs(v) <= limits.max_abs_coordinate for v in values)
            and values[2] >= MIN_SIZE
            and values[3] >= MIN_SIZE
        ):
            return ViewBox(*values)
        raise SVGParseError(
            f"{name} has an invalid viewBox {shown(raw)!r}; it must be four numbers 'x y width height' "
            f"with a width and height of at least {units.exact(MIN_SIZE)}, each within ±{units.exact(limits.max_abs_coordinate)}."
        )
    width = _length_px(root.get("width"), limits) or DEFAULT_WIDTH
    height = _length_px(root.get("height"), limits) or DEFAULT_HEIGHT
    return ViewBox(0.0, 0.0, width, height)


def _length_px(value: str | None, limits: ReadLimits) -> float | None:
    """An absolute length in px within [MIN_SIZE, max_abs_coordinate], else None."""
    px = units.absolute_px(value)
    return px if px is not None and MIN_SIZE <= px <= limits.max_abs_coordinate else None


def _read_shape(
    shape: Shape, facts: ShapeFacts, viewbox: ViewBox, limits: ReadLimits, name: str
) -> tuple[list[Stroke], FilledShape | None]:
    """The strokes (one per subpath) and the fill of one drawn shape."""
    with svgelements_boundary(name, facts.label):
        chains = shapes.local_chains(shape)
        matrix = shapes.matrix_of(shape)
        values = shape.values
        stroke_paint = shapes.paint(values.get("stroke"))
        fill_paint = None if isinstance(shape, SimpleLine) else shapes.paint(values.get("fill"))
    if not chains or values.get("visibility", "visible").strip().lower() in _HIDDEN:
        return [], None
    chains = [shapes.to_user(chain, matrix) for chain in chains]
    _check_coordinates(chains, limits, name, facts.label)
    strokes: list[Stroke] = []
    if stroke_paint is not None:
        color, alpha = stroke_paint
        opacity = alpha * _opacity(values.get("stroke-opacity")) * facts.opacity
        non_scaling = "non-scaling-stroke" in values.get("vector-effect", "")
        local_width = units.stroke_width(values.get("stroke-width"), (viewbox.width, viewbox.height))
        width = local_width * (1.0 if non_scaling else shapes.width_scale(matrix))
        if not (math.isfinite(width) and width <= limits.max_abs_coordinate):
            raise SVGParseError(
                f"{name}: {facts.label} has an absurd stroke width "
                f"{units.exact(width)} user units; fix or remove that element."
            )
        if width > 0 and opacity > 0:
            origin: Origin = "generated" if facts.generated else "input"
            strokes = [
                Stroke(
                    chain, width=width, opacity=opacity, color=color, origin=origin, element_index=facts.element_index
                )
                for chain in chains
            ]
    fill = None
    if fill_paint is not None:
        color, alpha = fill_paint
        opacity = alpha * _opacity(values.get("fill-opacity")) * facts.opacity
        closed = [c for c in (_closed(chain) for chain in chains) if not _is_degenerate(c)]
        if opacity > 0 and closed:
            even_odd = values.get("fill-rule", "nonzero").strip().lower() == "evenodd"
            fill = FilledShape(
                tuple(closed), color=color, opacity=opacity, even_odd=even_odd, element_index=facts.element_index
            )
    return strokes, fill


def _opacity(value: str | None) -> float:
    number = units.unit_interval(value)
    return 1.0 if number is None else number


def _check_coordinates(chains: list[np.ndarray], limits: ReadLimits, name: str, label: str) -> None:
    for chain in chains:
        if not np.all(np.isfinite(chain)):
            raise SVGParseError(
                f"{name}: {label} has a non-finite coordinate (inf or NaN) after its transforms; "
                "fix or remove that element."
            )
        largest = float(np.abs(chain).max())
        if largest > limits.max_abs_coordinate:
            raise SVGParseError(
                f"{name}: {label} has a coordinate of {units.exact(largest)}, beyond ±{units.exact(limits.max_abs_coordinate)} "
                "user units (ReadLimits.max_abs_coordinate); fix or remove that element."
            )


def _closed(chain: np.ndarray) -> np.ndarray:
    """The chain with a closing line appended if it does not end where it starts."""
    if shapes.same_point(chain[-1, 3], chain[0, 0]):
        return chain
    return np.concatenate([chain, line_to_cubic(chain[-1, 3], chain[0, 0])[None]], axis=0)


def _is_degenerate(closed: np.ndarray) -> bool:
    """True if a closed chain encloses (numerically) no area."""
    pts = cubic_points(closed, 4)
    x, y = pts[:, 0], pts[:, 1]
    area = 0.5 * abs(float(np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1])))  # shoelace; pts is closed
    extent = float(np.ptp(pts, axis=0).max())
    return extent == 0.0 or area <= _DEGENERATE_AREA * extent * extent
