"""Writing: ``Sketch`` -> SVG text, the original document kept byte for byte.

With a source document, the output is its text with ONE group of the new strokes
(``element_index is None``) inserted right before the root's closing tag; everything
else is untouched, so a completed sketch can be completed again (a second group
follows the first). Without one, a fresh document holds the fills and input strokes,
then the generated group. ``svg_bytes`` encodes the document in the source's encoding,
keeping the source's own bytes around the group; ``check_writable`` proves at read time
that this is possible. Files are written atomically (temp file + ``os.replace``).
"""

from __future__ import annotations

import os

import numpy as np

from autosketch.errors import InputError, SVGParseError
from autosketch.fileio import OutputWriter
from autosketch.sketch import FilledShape, Sketch, Stroke, SVGSource
from autosketch.svg.names import GENERATED_ATTRIBUTE, GENERATED_GROUP_ATTRIBUTES, GENERATED_VALUE, SVG_NS
from autosketch.svg.safe_xml import SOURCE_NAME, locate_root_end

GROUP_OPEN = f'<g xmlns="{SVG_NS}" ' + " ".join(f'{k}="{v}"' for k, v in GENERATED_GROUP_ATTRIBUTES.items()) + ">"
# What check_writable inserts to prove a document writable: a stroke whose path has every
# character the writer emits (digits, "-", ".", the commands, hex colour digits, opacity).
_SAMPLE_STROKE = Stroke(
    np.array([[[-0.125, 3.5], [6.75, 8.25], [9.0, -2.5], [4.0, 1.0]]]),
    width=0.5,
    opacity=0.5,
    color=(0.67, 0.8, 0.93),
    origin="generated",
)
_SAMPLE_PRECISION = 3


def svg_text(sketch: Sketch, *, precision: int = 3) -> str:
    """The SVG document of ``sketch``; coordinates get ``precision`` decimals.

    Raises:
        ValueError: a new stroke (``element_index is None``) has origin "input" while the
            sketch has a source document: only generated strokes can be added to it.
    """
    if sketch.source is None:
        return _fresh_document(sketch, _checked_precision(precision))
    return "".join(_pieces(sketch, precision))


def svg_bytes(sketch: Sketch, *, precision: int = 3) -> bytes:
    """``svg_text(sketch)`` as bytes in the source's encoding (UTF-8 without a source).

    Every byte of the source outside the inserted group is the source file's own byte:
    the pieces around the group are encoded on their own (``check_writable`` proved at
    read time that they encode back to the original bytes).

    Raises:
        InputError: the text cannot be encoded (only for a source not proved writable).
    """
    if sketch.source is None:
        return _fresh_document(sketch, _checked_precision(precision)).encode("utf-8")
    encoding = sketch.source.encoding
    try:
        return _encode(_pieces(sketch, precision), encoding)
    except (LookupError, ValueError) as exc:
        raise InputError(f"the sketch's text cannot be encoded as {encoding}: {exc}") from exc


def write_svg(
    sketch: Sketch, path: str | os.PathLike, *, precision: int = 3, protect: str | os.PathLike | None = None
) -> None:
    """Write ``svg_bytes(sketch)`` to ``path`` atomically, in the source's encoding.

    Args:
        protect: a path that must not be overwritten, normally the input file the
            sketch was read from (the CLI passes it); the same file under another name
            (a symlink or hard link) is refused too.

    Raises:
        InputError: ``path`` is the protected file, or it cannot be written (the
            destination is then untouched and no temporary file is left).
    """
    OutputWriter([] if protect is None else [protect]).write(path, svg_bytes(sketch, precision=precision))


def without_generated_groups(source: SVGSource) -> SVGSource:
    """``source`` with every generated group this writer inserted (``GROUP_OPEN`` up to its
    ``</g>``) cut out, the rest of the text untouched.

    Raises:
        InputError: a generated group is not as this writer wrote it (another program
            rewrote the file), so it cannot be cut out without touching the rest.
    """
    text, pieces, at = source.text, [], 0
    while (start := text.find(GROUP_OPEN, at)) >= 0:
        end = text.find("</g>", start)
        if end < 0 or "<g" in text[start + len(GROUP_OPEN) : end]:
            raise InputError("a generated group of the SVG is not as autosketch wrote it; it cannot be replaced")
        pieces.append(text[at:start])
        at = end + len("</g>")
    if not pieces and f'{GENERATED_ATTRIBUTE}="{GENERATED_VALUE}"' in text:
        raise InputError(
            "the SVG's generated group was rewritten by another program; restyle needs it as autosketch wrote it"
        )
    return SVGSource("".join(pieces) + text[at:], source.encoding)


def check_writable(source: SVGSource, name: str) -> None:
    """Prove that a group can be inserted into ``source`` keeping every original byte.

    Checks that the root's end can be found, that the text split there encodes to the
    same bytes as the whole text, and that the output with a sample group decodes back
    to the intended text (no codec state leaks across the pieces).

    Raises:
        SVGParseError: the document could not be written back that way.
    """
    text, encoding = source.text, source.encoding
    pieces = _insert(text, _group([_SAMPLE_STROKE], _SAMPLE_PRECISION), name)
    before, _, after = pieces
    original = (before, text[len(before) : len(text) - len(after)], after)
    try:
        kept = _encode(original, encoding) == text.encode(encoding)
        readable = kept and _encode(pieces, encoding).decode(encoding) == "".join(pieces)
    except (LookupError, ValueError):
        readable = False
    if not readable:
        raise SVGParseError(
            f"{name}: its encoding {encoding!r} cannot carry the new strokes while keeping the file's own "
            "bytes; save the file as UTF-8."
        )


def _checked_precision(precision: int) -> int:
    if precision < 0:
        raise InputError(f"precision must be >= 0, got {precision}")
    return precision


def _pieces(sketch: Sketch, precision: int) -> tuple[str, str, str]:
    """(source text before, inserted text, source text after) for the new strokes."""
    precision = _checked_precision(precision)
    new = [s for s in sketch.strokes if s.element_index is None]
    for stroke in new:
        if stroke.origin != "generated":
            raise ValueError(
                f"cannot add {stroke!r} to the source document: only strokes with origin 'generated' can be "
                "added (use Sketch.with_generated)"
            )
    assert sketch.source is not None  # callers write a sketch without a source afresh
    text = sketch.source.text
    if not new:
        return text, "", ""
    return _insert(text, _group(new, precision))


def _insert(text: str, group: str, name: str = SOURCE_NAME) -> tuple[str, str, str]:
    """``text`` split where ``group`` goes, just before the root closes: (before, inserted, after).

    A self-closing root ``<svg .../>`` loses its "/>" to ``>group</svg>``.
    """
    offset, self_closing, root_name = locate_root_end(text, name)
    if self_closing:
        return text[:offset], f">{group}</{root_name}>", text[offset + 2 :]
    return text[:offset], group, text[offset:]


# Stands for the added elements while ``insertion_split`` splits ``_insert``'s result: a NUL
# character, which no XML document can contain.
_ADDED = "\0"


def insertion_split(text: str, name: str = SOURCE_NAME) -> tuple[str, str]:
    """``text`` as (before, after) the place where added elements go, so that ``before + added
    + after`` is what the writer makes of ``added`` (a self-closing root is opened).

    Raises:
        SVGParseError: ``text`` is not well-formed XML or declares entities.
    """
    before, inserted, after = _insert(text, _ADDED, name)
    head, tail = inserted.split(_ADDED)
    return before + head, tail + after


def _encode(pieces: tuple[str, ...], encoding: str) -> bytes:
    return b"".join(piece.encode(encoding) for piece in pieces)


def _group(strokes: list[Stroke], precision: int) -> str:
    paths = "".join(f"\n  {_stroke_path(s, precision, in_group=True)}" for s in strokes)
    return f"{GROUP_OPEN}{paths}\n</g>\n"


def _stroke_path(stroke: Stroke, precision: int, *, in_group: bool) -> str:
    attributes = [f'd="{stroke.to_d(precision)}"']
    if not in_group:
        attributes.append('fill="none"')
    attributes.append(f'stroke="{_hex(stroke.color)}"')
    attributes.append(f'stroke-width="{_width(stroke.width, precision)}"')
    opacity = _number(stroke.opacity, precision)
    if opacity != "1":
        attributes.append(f'stroke-opacity="{opacity}"')
    if not in_group:
        attributes.append('stroke-linecap="round" stroke-linejoin="round"')
    return f"<path {' '.join(attributes)}/>"


def _fill_path(fill: FilledShape, precision: int) -> str:
    d = " ".join(f"{Stroke(chain).to_d(precision)} Z" for chain in fill.subpaths)
    attributes = [f'd="{d}"', f'fill="{_hex(fill.color)}"']
    opacity = _number(fill.opacity, precision)
    if opacity != "1":
        attributes.append(f'fill-opacity="{opacity}"')
    if fill.even_odd:
        attributes.append('fill-rule="evenodd"')
    return f"<path {' '.join(attributes)}/>"


def _fresh_document(sketch: Sketch, precision: int) -> str:
    vb = sketch.viewbox
    box = " ".join(_number(v, precision) for v in (vb.x, vb.y, vb.width, vb.height))
    width, height = _width(vb.width, precision), _width(vb.height, precision)
    # Fills and input strokes in document order (a shape's fill under its stroke).
    items: list[tuple[int, int, int, str]] = []
    for order, fill in enumerate(sketch.fills):
        items.append((_rank(fill.element_index), 0, order, _fill_path(fill, precision)))
    for order, stroke in enumerate(sketch.input_strokes):
        items.append((_rank(stroke.element_index), 1, order, _stroke_path(stroke, precision, in_group=False)))
    body = "".join(f"{item[3]}\n" for item in sorted(items, key=lambda i: i[:3]))
    generated = list(sketch.generated_strokes)
    group = _group(generated, precision) if generated else ""
    return f'<svg xmlns="{SVG_NS}" viewBox="{box}" width="{width}" height="{height}">\n{body}{group}</svg>\n'


def _rank(element_index: int | None) -> int:
    return element_index if element_index is not None else 1 << 62


def _hex(color: tuple[float, float, float]) -> str:
    return "#" + "".join(f"{round(c * 255):02x}" for c in color)


def _number(value: float, precision: int) -> str:
    """``value`` with ``precision`` decimals, trailing zeros dropped ('1.500' -> '1.5')."""
    text = f"{value:.{precision}f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _width(value: float, precision: int) -> str:
    """A positive size: like ``_number`` but never rounded down to 0."""
    text = _number(value, precision)
    return text if text != "0" else f"{value:.6g}"
