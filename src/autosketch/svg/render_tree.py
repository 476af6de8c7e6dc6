"""Turn a checked element tree into what svgelements reads, plus facts it cannot give.

svgelements draws shapes inside ``<symbol>``, ``<marker>`` and ``<mask>``, inlines
``<use>`` recursively (a "use bomb" amplifier), applies ``<style>`` rules only after
the sheet and in quadratic time, and keeps inherited ``opacity`` only from the nearest
ancestor. So before handing it the document we:

- keep only rendered structure: ``svg``, ``g``, ``a``, ``switch`` and the seven shapes
  in the root's namespace (everything else, ``use`` included, is dropped from this copy;
  the original text is untouched and written back verbatim);
- inline the ``<style>`` sheets into each element's ``style`` attribute (``css.py``), at
  most ``ReadLimits.max_bytes`` characters in all, and keep only presentation properties
  in ``style`` (no geometry from CSS);
- drop values svgelements crashes on where browsers ignore them: invalid opacities,
  stroke widths (so the parent's value is inherited) and transforms (identity), and
  path data that does not start with a moveto (such a path draws nothing); shorten the
  numbers of paints and points, which svgelements matches in quadratic time;
- tag each shape with its ``element_index`` (attribute ``data-autosketch-uid``);
- make the root's user space the viewport (``viewBox="0 0 W H"``, ``width=W``,
  ``height=H``), so svgelements' matrices are already in root user units.

``element_index`` is the 0-based position of a shape element (path, rect, circle,
ellipse, line, polyline, polygon) among all shape elements of the document in document
order, whether drawn or not (hidden, in ``<defs>``...): a function of the text alone.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

from autosketch.errors import SVGLimitError
from autosketch.sketch import ViewBox
from autosketch.svg import units
from autosketch.svg.css import StyleSheet, declarations, presentation
from autosketch.svg.limits import ReadLimits
from autosketch.svg.names import GENERATED_GROUP_ATTRIBUTES, SVG_NS, shown

SHAPE_TAGS = frozenset({"path", "rect", "circle", "ellipse", "line", "polyline", "polygon"})
CONTAINER_TAGS = frozenset({"svg", "g", "a", "switch"})  # a switch draws all its children here
_KEPT_TAGS = SHAPE_TAGS | CONTAINER_TAGS
UID_ATTRIBUTE = "data-autosketch-uid"
# The writer's group is a <g> in the SVG namespace (it declares it itself).
GENERATED_GROUP_TAG = f"{{{SVG_NS}}}g"
_ROOT_VIEWPORT_ATTRIBUTES = ("viewBox", "preserveAspectRatio", "transform", "x", "y", "width", "height")


@dataclass(frozen=True)
class ShapeFacts:
    """What we know about one drawn shape element from the document structure.

    Attributes:
        element_index: its document-order index among shape elements.
        label: how messages name it, e.g. ``<path id="roof"> (shape #3)``.
        generated: it lies in a group AutoSketch wrote (``names.GENERATED_GROUP_ATTRIBUTES``).
        opacity: product of ``opacity`` over the element and all its ancestors.
    """

    element_index: int
    label: str
    generated: bool
    opacity: float


def prepare(root: ET.Element, viewbox: ViewBox, limits: ReadLimits, name: str) -> tuple[str, dict[int, ShapeFacts]]:
    """(text for svgelements, facts by element_index). Changes ``root`` in place.

    Raises:
        SVGLimitError: the sheets would add more than ``limits.max_bytes`` characters,
            or the elements' transforms (each counted again for every element below it)
            come to more than ``limits.max_transforms`` functions.
    """
    ns = root.tag[: -len("svg")]
    element_index: dict[ET.Element, int] = {}
    sheets: list[str] = []
    for elem in root.iter():
        local = _local(elem.tag, ns)
        if local in SHAPE_TAGS:
            element_index[elem] = len(element_index)
        elif local == "style" and elem.get("type", "text/css").strip().lower() in ("text/css", ""):
            sheets.append("".join(elem.itertext()))
    sheet = StyleSheet(sheets)
    budget = _Budget(limits, name)
    facts: dict[int, ShapeFacts] = {}
    # Read before style sheets and sanitising change any attribute.
    ours = {child for child in root if child.tag == GENERATED_GROUP_TAG and child.attrib == GENERATED_GROUP_ATTRIBUTES}

    def visit(elem: ET.Element, generated: bool, opacity: float, transforms_above: int) -> None:
        local = _local(elem.tag, ns)
        assert local is not None  # the root <svg> or a child in _KEPT_TAGS
        if sheet:
            matched = sheet.declarations_for(local, elem.get("id"), elem.get("class", "").split())
            budget.inline(len(matched))
            if matched:
                elem.set("style", f"{matched};{elem.get('style', '')}")
        transforms = transforms_above + _transform_functions(elem)
        budget.transform(transforms)  # before _sanitize checks them: that costs per function too
        _sanitize(elem, local)
        generated = generated or elem in ours
        opacity *= _own_opacity(elem)
        if local in SHAPE_TAGS:
            index = element_index[elem]
            elem.set(UID_ATTRIBUTE, str(index))
            facts[index] = ShapeFacts(index, _label(elem, local, index), generated, opacity)
            return
        for child in list(elem):
            if _local(child.tag, ns) in _KEPT_TAGS:
                visit(child, generated, opacity, transforms)
            else:
                elem.remove(child)

    visit(root, False, 1.0, 0)
    for attribute in _ROOT_VIEWPORT_ATTRIBUTES:
        root.attrib.pop(attribute, None)
    width, height = repr(viewbox.width), repr(viewbox.height)
    root.set("viewBox", f"0 0 {width} {height}")
    root.set("width", width)
    root.set("height", height)
    return ET.tostring(root, encoding="unicode"), facts


class _Budget:
    """Running totals of the work ``prepare`` hands svgelements, refused past the limits."""

    def __init__(self, limits: ReadLimits, name: str) -> None:
        self._limits = limits
        self._name = name
        self._inlined = 0
        self._transforms = 0

    def inline(self, characters: int) -> None:
        """Count characters a sheet adds to one element (the copy may be no larger than a document)."""
        self._inlined += characters
        if self._inlined > self._limits.max_bytes:
            raise SVGLimitError(
                f"{self._name}: its <style> rules add more than {self._limits.max_bytes} characters to the "
                "elements they match (ReadLimits.max_bytes); give fewer elements the long values."
            )

    def transform(self, functions: int) -> None:
        """Count the transform functions svgelements applies to one element (its and its ancestors')."""
        self._transforms += functions
        if self._transforms > self._limits.max_transforms:
            raise SVGLimitError(
                f"{self._name} has more than {self._limits.max_transforms} transform functions, counting a "
                "group's for every element in it (ReadLimits.max_transforms); simplify the transforms."
            )


def _transform_functions(elem: ET.Element) -> int:
    """Functions in the element's transform, attribute and style (each has one "(")."""
    style = declarations(elem.get("style", "")).get("transform", "")
    return elem.get("transform", "").count("(") + style.count("(")


def _local(tag, ns: str) -> str | None:
    """The tag's local name if it is in the root's namespace, else None."""
    if not isinstance(tag, str) or not tag.startswith(ns):
        return None
    local = tag[len(ns) :]
    return None if local.startswith("{") else local


def _own_opacity(elem: ET.Element) -> float:
    """The element's own ``opacity`` (style beats attribute); 1 if unset."""
    value = declarations(elem.get("style", "")).get("opacity", elem.get("opacity"))
    number = units.unit_interval(value)
    return 1.0 if number is None else number


_CHECKS = {
    "opacity": lambda v: units.unit_interval(v) is not None,
    "stroke-opacity": lambda v: units.unit_interval(v) is not None,
    "fill-opacity": lambda v: units.unit_interval(v) is not None,
    "stroke-width": units.is_stroke_width,
    "transform": units.is_transform,
}


# Values svgelements parses with patterns that are slow on long numbers (units.short_numbers).
_SHORTENED = {"fill": units.short_paint, "stroke": units.short_paint, "color": units.short_paint}


def _sanitize(elem: ET.Element, local: str) -> None:
    """Remove invalid values of ``_CHECKS`` properties, clamp opacities, empty bad path data,
    and shorten the numbers of ``_SHORTENED`` values and of ``points``."""
    for key, valid in _CHECKS.items():
        value = elem.get(key)
        if value is not None and not valid(value):
            del elem.attrib[key]
    for key, shorten in _SHORTENED.items():
        if key in elem.attrib:
            elem.set(key, shorten(elem.attrib[key]))
    if "points" in elem.attrib:
        elem.set("points", units.short_numbers(elem.attrib["points"]))
    style = elem.get("style")
    if style is not None:
        decls = presentation(declarations(style))
        kept = {k: v for k, v in decls.items() if k not in _CHECKS or _CHECKS[k](v)}
        elem.set("style", ";".join(f"{k}:{_styled(k, v)}" for k, v in kept.items()))
    for key in ("opacity", "stroke-opacity", "fill-opacity"):
        if key in elem.attrib:
            elem.set(key, _clamped(key, elem.attrib[key]))
    if local == "path" and elem.get("d", "").strip()[:1] not in ("", "M", "m"):
        elem.set("d", "")


def _styled(key: str, value: str) -> str:
    """A kept style value as svgelements gets it: clamped, shortened."""
    return _SHORTENED[key](value) if key in _SHORTENED else _clamped(key, value)


def _clamped(key: str, value: str) -> str:
    return repr(units.unit_interval(value)) if key.endswith("opacity") else value


def _label(elem: ET.Element, local: str, index: int) -> str:
    element_id = elem.get("id")
    tag = f'<{local} id="{shown(element_id)}">' if element_id else f"<{local}>"
    return f"{tag} (shape #{index})"
