"""Reading SVG: every element and path command against hand-computed geometry."""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from autosketch.errors import SVGParseError
from autosketch.sketch import FilledShape, Stroke, ViewBox
from autosketch.svg import GENERATED_ATTRIBUTE, read_svg
from autosketch.svg.names import GENERATED_GROUP_ATTRIBUTES
from bench_cases import case_params

TOL = 1e-6
# Arcs become cubics of at most 30°; their radial error is below 4e-7 of the radius.
ARC_TOL = 1e-5
SVG_NS = "http://www.w3.org/2000/svg"
SVG_OPEN = f'<svg xmlns="{SVG_NS}" viewBox="0 0 100 100">'


def doc(body: str, open_tag: str = SVG_OPEN) -> str:
    return f"{open_tag}{body}</svg>"


def strokes_of(body: str, open_tag: str = SVG_OPEN) -> tuple[Stroke, ...]:
    return read_svg(doc(body, open_tag)).strokes


def line(p, q) -> list:
    p, q = np.array(p, float), np.array(q, float)
    return [p, p + (q - p) / 3, p + 2 * (q - p) / 3, q]


def quad(p, c, q) -> list:
    p, c, q = np.array(p, float), np.array(c, float), np.array(q, float)
    return [p, p + 2 / 3 * (c - p), q + 2 / 3 * (c - q), q]


def assert_segments(stroke: Stroke, expected: list, tol: float = TOL) -> None:
    np.testing.assert_allclose(stroke.segments, np.array(expected, float), atol=tol, rtol=0)


# The same nine segments written with absolute and with relative commands.
EXPECTED_COMMANDS = [
    line((10, 20), (30, 40)),  # L
    line((30, 40), (50, 40)),  # H
    line((50, 40), (50, 60)),  # V
    [(50, 60), (1, 2), (3, 4), (5, 6)],  # C
    [(5, 6), (7, 8), (7, 8), (9, 10)],  # S: first control is (3, 4) reflected about (5, 6)
    quad((9, 10), (11, 12), (13, 14)),  # Q
    quad((13, 14), (15, 16), (17, 14)),  # T: control (11, 12) reflected about (13, 14)
    line((17, 14), (10, 20)),  # Z closes the subpath
]


def test_absolute_path_commands():
    d = "M 10 20 L 30 40 H 50 V 60 C 1 2 3 4 5 6 S 7 8 9 10 Q 11 12 13 14 T 17 14 Z"
    (stroke,) = strokes_of(f'<path stroke="#000" d="{d}"/>')
    assert_segments(stroke, EXPECTED_COMMANDS)


def test_relative_path_commands_and_move_after_close():
    d = "m 10 20 l 20 20 h 20 v 20 c -49 -58 -47 -56 -45 -54 s 2 2 4 4 q 2 2 4 4 t 4 0 z m 5 5 l 1 0"
    first, second = strokes_of(f'<path stroke="#000" d="{d}"/>')
    assert_segments(first, EXPECTED_COMMANDS)
    assert_segments(second, [line((15, 25), (16, 25))])  # m after z is relative to the subpath start


def test_compact_path_syntax():
    (stroke,) = strokes_of('<path stroke="#000" d="M10,20L30,40,50,40-10-5.5e1"/>')
    assert_segments(stroke, [line((10, 20), (30, 40)), line((30, 40), (50, 40)), line((50, 40), (-10, -55))])


def test_each_moveto_starts_a_new_stroke_with_the_same_element_index():
    strokes = strokes_of('<path stroke="#000" d="M0 0 L1 1 M5 5 L6 6 M9 9"/>')
    assert len(strokes) == 2  # the lone final M draws nothing
    assert [s.element_index for s in strokes] == [0, 0]
    assert_segments(strokes[1], [line((5, 5), (6, 6))])


def test_close_when_already_at_start_adds_no_segment():
    (stroke,) = strokes_of('<path stroke="#000" d="M0 0 L10 0 L0 0 Z"/>')
    assert stroke.num_segments == 2


def arc_center(x1, y1, rx, ry, phi_deg, large, sweep, x2, y2):
    """SVG 1.1 implementation notes F.6.5/F.6.6: endpoint to centre parameterisation."""
    phi = math.radians(phi_deg)
    c, s = math.cos(phi), math.sin(phi)
    dx, dy = (x1 - x2) / 2, (y1 - y2) / 2
    x1p, y1p = c * dx + s * dy, -s * dx + c * dy
    rx, ry = abs(rx), abs(ry)
    lam = x1p**2 / rx**2 + y1p**2 / ry**2
    if lam > 1:
        rx, ry = rx * math.sqrt(lam), ry * math.sqrt(lam)
    num = rx**2 * ry**2 - rx**2 * y1p**2 - ry**2 * x1p**2
    den = rx**2 * y1p**2 + ry**2 * x1p**2
    coef = math.sqrt(max(0.0, num / den)) * (-1 if large == sweep else 1)
    cxp, cyp = coef * rx * y1p / ry, -coef * ry * x1p / rx
    return c * cxp - s * cyp + (x1 + x2) / 2, s * cxp + c * cyp + (y1 + y2) / 2, rx, ry


def check_arc(points, start, arc, inverse=None):
    """Points lie on the arc's ellipse, and sweep the right way by the right amount."""
    x1, y1 = start
    rx, ry, phi, large, sweep, x2, y2 = arc
    cx, cy, rx, ry = arc_center(x1, y1, rx, ry, phi, large, sweep, x2, y2)
    pts = np.asarray(points, float)
    if inverse is not None:
        pts = (pts - inverse[1]) @ inverse[0].T
    c, s = math.cos(math.radians(phi)), math.sin(math.radians(phi))
    u = (c * (pts[:, 0] - cx) + s * (pts[:, 1] - cy)) / rx
    v = (-s * (pts[:, 0] - cx) + c * (pts[:, 1] - cy)) / ry
    np.testing.assert_allclose(u**2 + v**2, 1.0, atol=ARC_TOL)
    np.testing.assert_allclose(pts[0], (x1, y1), atol=TOL)
    np.testing.assert_allclose(pts[-1], (x2, y2), atol=TOL)
    swept = np.unwrap(np.arctan2(v, u))
    total = swept[-1] - swept[0]
    assert (total > 0) == bool(sweep)  # sweep-flag 1: increasing angle
    assert (abs(total) > math.pi) == bool(large)
    assert np.all(np.diff(swept) * np.sign(total) >= -1e-12)  # monotonic


@pytest.mark.parametrize(
    "arc",
    [
        (10, 10, 0, 0, 1, 20, 0),  # half circle through (10, -10)
        (10, 10, 0, 1, 0, 10, 10),  # 270°, the long way round
        (8, 3, 30, 0, 0, 12, 5),  # rotated ellipse
        (8, 3, -40, 1, 1, 12, 5),
        (1, 1, 0, 0, 1, 20, 0),  # radii too small: scaled up to 10
    ],
)
def test_arc_points_lie_on_the_ellipse(arc):
    rx, ry, phi, large, sweep, x2, y2 = arc
    (stroke,) = strokes_of(f'<path stroke="#000" d="M 0 0 A {rx} {ry} {phi} {large} {sweep} {x2} {y2}"/>')
    check_arc(stroke.points(8), (0, 0), arc)


def test_half_circle_passes_through_its_top():
    (stroke,) = strokes_of('<path stroke="#000" d="M 0 0 a 10 10 0 0 1 20 0"/>')
    assert stroke.num_segments == 6  # 180° in 30° pieces
    np.testing.assert_allclose(stroke.segments[2, 3], (10, -10), atol=TOL)


def test_arc_with_zero_radius_is_a_line_and_empty_arc_is_dropped():
    (stroke,) = strokes_of('<path stroke="#000" d="M 0 0 A 0 5 0 0 1 6 3 A 5 5 0 0 1 6 3"/>')
    assert_segments(stroke, [line((0, 0), (6, 3))])


def _rotation(degrees: float) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return np.array([[c, -s], [s, c]])


SKEWS = [
    ("skewX(30)", np.array([[1, math.tan(math.radians(30))], [0, 1]]), np.zeros(2)),
    ("matrix(1 0.3 0.7 1.2 5 -3)", np.array([[1, 0.7], [0.3, 1.2]]), np.array([5.0, -3.0])),
    (
        "translate(4 2) skewY(-25) rotate(15)",
        np.array([[1, 0], [math.tan(math.radians(-25)), 1]]) @ _rotation(15),
        np.array([4.0, 2.0]),
    ),
]


@pytest.mark.parametrize("transform, linear, offset", SKEWS)
def test_arcs_under_skew_stay_on_the_mapped_ellipse(transform, linear, offset):
    arc = (8, 3, 30, 1, 1, 12, 5)
    body = f'<g transform="{transform}"><path stroke="#000" d="M 0 0 A 8 3 30 1 1 12 5"/></g>'
    (stroke,) = strokes_of(body)
    check_arc(stroke.points(8), (0, 0), arc, inverse=(np.linalg.inv(linear), offset))


def test_line_polyline_polygon():
    body = (
        '<line x1="1" y1="2" x2="7" y2="5" stroke="#000"/>'
        '<polyline points="0,0 10,0 10,10" stroke="#000" fill="none"/>'
        '<polygon points="0 0 4 0 4 3" stroke="#000" fill="none"/>'
    )
    ln, pl, pg = strokes_of(body)
    assert_segments(ln, [line((1, 2), (7, 5))])
    assert_segments(pl, [line((0, 0), (10, 0)), line((10, 0), (10, 10))])
    assert_segments(pg, [line((0, 0), (4, 0)), line((4, 0), (4, 3)), line((4, 3), (0, 0))])
    assert [s.element_index for s in (ln, pl, pg)] == [0, 1, 2]


def test_rect():
    (stroke,) = strokes_of('<rect x="1" y="2" width="10" height="5" stroke="#000" fill="none"/>')
    corners = [(1, 2), (11, 2), (11, 7), (1, 7), (1, 2)]
    assert_segments(stroke, [line(p, q) for p, q in zip(corners, corners[1:])])


def test_rounded_rect():
    (stroke,) = strokes_of('<rect x="0" y="0" width="10" height="6" rx="2" ry="1" stroke="#000" fill="none"/>')
    assert stroke.bbox() == pytest.approx((0, 0, 10, 6), abs=TOL)
    np.testing.assert_allclose(stroke.segments[0, 0], (2, 0), atol=TOL)
    np.testing.assert_allclose(stroke.segments[-1, 3], (2, 0), atol=TOL)
    pts = stroke.points(8)
    # Corner points satisfy the corner ellipse equation; edge points lie on the edges.
    top_right = pts[(pts[:, 0] > 8) & (pts[:, 1] < 1)]
    corner = ((top_right[:, 0] - 8) / 2) ** 2 + ((top_right[:, 1] - 1) / 1) ** 2
    np.testing.assert_allclose(corner, 1, atol=ARC_TOL)
    on_edges = pts[(pts[:, 0] > 2) & (pts[:, 0] < 8)]
    assert np.all(np.isclose(on_edges[:, 1], 0, atol=TOL) | np.isclose(on_edges[:, 1], 6, atol=TOL))


def test_circle_and_ellipse():
    circle, ellipse = strokes_of(
        '<circle cx="5" cy="6" r="3" stroke="#000" fill="none"/>'
        '<ellipse cx="20" cy="10" rx="8" ry="2" stroke="#000" fill="none"/>'
    )
    pts = circle.points(8)
    np.testing.assert_allclose(np.hypot(pts[:, 0] - 5, pts[:, 1] - 6), 3, atol=ARC_TOL * 3)
    np.testing.assert_allclose(circle.segments[0, 0], (8, 6), atol=TOL)
    assert circle.bbox() == pytest.approx((2, 3, 8, 9), abs=ARC_TOL)
    pts = ellipse.points(8)
    np.testing.assert_allclose(((pts[:, 0] - 20) / 8) ** 2 + ((pts[:, 1] - 10) / 2) ** 2, 1, atol=ARC_TOL)


def test_nested_group_transforms():
    body = (
        '<g transform="translate(10 20)"><g transform="scale(2 3)"><g transform="rotate(90)">'
        '<path stroke="#000" d="M 1 0 L 2 0" transform="matrix(1 0 0 1 0 5)"/></g></g></g>'
    )
    (stroke,) = strokes_of(body)
    # (1,0) -matrix-> (1,5) -rotate-> (-5,1) -scale-> (-10,3) -translate-> (0,23); (2,0) -> (0,26)
    assert_segments(stroke, [line((0, 23), (0, 26))])
    assert stroke.width == pytest.approx(math.sqrt(6), abs=TOL)


def test_rotate_about_a_point():
    (stroke,) = strokes_of('<path stroke="#000" d="M 11 10 L 12 10" transform="rotate(180 10 10)"/>')
    assert_segments(stroke, [line((9, 10), (8, 10))])


def test_viewbox_with_different_width_and_height():
    open_tag = '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="300" viewBox="10 20 50 25">'
    sketch = read_svg(doc('<path stroke="#000" stroke-width="2" d="M 12 22 L 30 40"/>', open_tag))
    assert sketch.viewbox == ViewBox(10, 20, 50, 25)
    (stroke,) = sketch.strokes
    assert_segments(stroke, [line((12, 22), (30, 40))])  # viewBox user units, not viewport pixels
    assert stroke.width == pytest.approx(2, abs=TOL)


def test_viewbox_with_preserve_aspect_ratio_none_and_units():
    open_tag = (
        '<svg xmlns="http://www.w3.org/2000/svg" width="10cm" height="2in" viewBox="0 0 10 10" '
        'preserveAspectRatio="none">'
    )
    (stroke,) = read_svg(doc('<path stroke="#000" d="M 1 1 L 9 9"/>', open_tag)).strokes
    assert_segments(stroke, [line((1, 1), (9, 9))])
    assert stroke.width == pytest.approx(1, abs=TOL)


@pytest.mark.parametrize(
    "attributes, viewbox",
    [
        ('width="120" height="80"', ViewBox(0, 0, 120, 80)),
        ('width="2in" height="72pt"', ViewBox(0, 0, 192, 96)),
        ("", ViewBox(0, 0, 300, 150)),  # the CSS default object size
        ('width="100%" height="50%"', ViewBox(0, 0, 300, 150)),  # relative: no size known
    ],
)
def test_viewbox_defaults_without_a_viewbox(attributes, viewbox):
    open_tag = f'<svg xmlns="http://www.w3.org/2000/svg" {attributes}>'
    sketch = read_svg(doc('<path stroke="#000" d="M 1 1 L 9 9"/>', open_tag))
    assert sketch.viewbox == viewbox
    assert_segments(sketch.strokes[0], [line((1, 1), (9, 9))])


def test_root_without_namespace_is_accepted():
    (stroke,) = read_svg('<svg viewBox="0 0 10 10"><path stroke="red" d="M0 0 L1 1"/></svg>').strokes
    assert stroke.color == (1.0, 0.0, 0.0)


def test_percentages_resolve_against_the_viewbox():
    body = '<rect x="10%" y="10%" width="50%" height="50%" stroke="#000" fill="none" stroke-width="10%"/>'
    open_tag = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 100" width="50" height="500">'
    (stroke,) = strokes_of(body, open_tag)
    assert stroke.bbox() == pytest.approx((20, 10, 120, 60), abs=TOL)
    assert stroke.width == pytest.approx(0.1 * math.sqrt((200**2 + 100**2) / 2), abs=TOL)


@pytest.mark.parametrize(
    "paint, rgb",
    [
        ("#f80", (1.0, 0x88 / 255, 0.0)),
        ("#12ab9f", (0x12 / 255, 0xAB / 255, 0x9F / 255)),
        ("orange", (1.0, 165 / 255, 0.0)),
        ("rgb(10, 20, 30)", (10 / 255, 20 / 255, 30 / 255)),
        ("rgb(100%, 0%, 20%)", (1.0, 0.0, 51 / 255)),
        ("url(#gradient) green", (0.0, 128 / 255, 0.0)),  # a paint server's fallback colour
    ],
)
def test_colours(paint, rgb):
    (stroke,) = strokes_of(f'<path stroke="{paint}" d="M0 0 L1 1"/>')
    assert stroke.color == pytest.approx(rgb, abs=1e-9)


def test_current_color():
    (stroke,) = strokes_of('<g color="#0000ff"><path stroke="currentColor" d="M0 0 L1 1"/></g>')
    assert stroke.color == (0.0, 0.0, 1.0)


def test_style_cascade():
    body = (
        '<path id="p0" d="M0 0 L1 1" stroke="red"/>'  # presentation attribute
        '<path id="p1" d="M0 0 L1 1" stroke="red" style="stroke: #00f; stroke-width: 4"/>'  # style= beats it
        '<path id="p2" d="M0 0 L1 1" stroke="red" class="green"/>'  # a class rule beats the attribute
        '<path id="p3" d="M0 0 L1 1" class="green" style="stroke:#00f"/>'  # style= beats the class
        '<path id="p4" d="M0 0 L1 1" class="green wide"/>'  # two classes apply
        '<path id="p5" d="M0 0 L1 1" class="green"/>'  # an #id rule beats a class rule
        '<g class="wide" stroke="#00f"><path id="p6" d="M0 0 L1 1"/></g>'  # inherited from the group
        # The sheet comes after the elements it styles: it still applies, as in browsers.
        "<style>/* comment */ .green { stroke: rgb(0,255,0) } .wide{stroke-width:7} #p5 {stroke: #000}"
        " path.none, @media print { .green { stroke: red } } g > path { stroke: red }</style>"
    )
    strokes = strokes_of(body)
    colors = [s.color for s in strokes]
    assert colors == [(1, 0, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 0), (0, 0, 1)]
    assert [s.width for s in strokes] == [1, 4, 1, 1, 7, 1, 7]


def test_opacity_is_stroke_opacity_times_every_ancestor_opacity():
    body = (
        '<g opacity="0.5"><g style="opacity: 0.5">'
        '<path d="M0 0 L1 1" stroke="#000" stroke-opacity="0.5" opacity="0.8"/></g></g>'
        '<path d="M0 0 L1 1" stroke="rgba(0, 0, 0, 0.5)"/>'
    )
    nested, rgba = strokes_of(body)
    assert nested.opacity == pytest.approx(0.1, abs=TOL)  # stroke-opacity is exact, not 1/255 steps
    assert rgba.opacity == pytest.approx(0.5, abs=1 / 255)


def test_stroke_width_scaled_by_transforms():
    body = (
        '<path d="M0 0 L1 1" stroke="#000" stroke-width="3" transform="scale(2)"/>'
        '<g transform="scale(2 8)"><path d="M0 0 L1 1" stroke="#000" stroke-width="3"/></g>'
        '<path d="M0 0 L1 1" stroke="#000" stroke-width="3" transform="skewX(40) rotate(33)"/>'
        '<path d="M0 0 L1 1" stroke="#000" stroke-width="3" transform="scale(5)" '
        'vector-effect="non-scaling-stroke"/>'
    )
    assert [s.width for s in strokes_of(body)] == pytest.approx([6, 12, 3, 3], abs=TOL)


def test_fill_only_shapes_are_fills_not_strokes():
    sketch = read_svg(
        doc(
            '<rect width="4" height="4" fill="#f00"/>'  # fill only
            '<circle cx="50" cy="50" r="5" fill="blue" fill-opacity="0.5" stroke="#000"/>'  # both
            '<path d="M0 0 L9 0 L9 9 Z M2 2 L7 2 L7 7 Z" fill-rule="evenodd"/>'  # default fill: black
            '<path d="M0 0 L9 9" stroke="#000"/>'  # collinear: its default fill has no area
            '<line x1="0" y1="0" x2="5" y2="5" stroke="#000" fill="red"/>'  # lines never fill
        )
    )
    assert [s.element_index for s in sketch.strokes] == [1, 3, 4]
    rect, circle, holes = sketch.fills
    assert isinstance(rect, FilledShape) and rect.element_index == 0 and rect.color == (1, 0, 0)
    assert circle.element_index == 1 and circle.opacity == pytest.approx(0.5) and circle.color == (0, 0, 1)
    assert holes.even_odd and len(holes.subpaths) == 2 and holes.color == (0, 0, 0)
    for subpath in rect.subpaths + holes.subpaths:
        np.testing.assert_allclose(subpath[-1, 3], subpath[0, 0], atol=TOL)  # closed


def test_invisible_shapes_are_not_strokes():
    body = (
        '<path d="M0 0 L1 1" stroke="none"/>'
        '<path d="M0 0 L1 1" stroke="#000" stroke-width="0"/>'
        '<path d="M0 0 L1 1" stroke="#000" style="display:none"/>'
        '<g display="none"><path d="M0 0 L1 1" stroke="#000"/></g>'
        '<path d="M0 0 L1 1" stroke="#000" visibility="hidden"/>'
        '<path d="M0 0 L1 1" stroke="#000" opacity="0"/>'
        '<path d="M0 0 L1 1" stroke="transparent"/>'
        '<g visibility="hidden"><path d="M0 0 L2 2" stroke="#000" visibility="visible"/></g>'
    )
    (stroke,) = strokes_of(body)
    assert stroke.element_index == 7
    assert_segments(stroke, [line((0, 0), (2, 2))])


def test_undrawn_elements_are_ignored_and_do_not_shift_element_index():
    body = (
        '<defs><path id="d" d="M0 0 L5 5" stroke="#000"/></defs>'  # shape #0, not drawn
        '<symbol id="s"><circle r="3" stroke="#000"/></symbol>'  # shape #1, not drawn
        '<marker id="m"><path d="M0 0 L1 1" stroke="#000"/></marker>'  # shape #2
        '<use href="#d" x="10"/><use href="#s"/>'
        '<text x="1" y="1">hello</text><image href="x.png" width="1" height="1"/>'
        '<metadata><rdf xmlns="urn:x"><path d="M0 0 L1 1" stroke="#000"/></rdf></metadata>'
        '<foreignObject><div xmlns="http://www.w3.org/1999/xhtml">hi</div></foreignObject>'
        '<other:thing xmlns:other="urn:other"><path d="M0 0 L1 1" stroke="#000"/></other:thing>'
        '<a href="#"><path d="M3 3 L4 4" stroke="#000"/></a>'  # shape #4: links are drawn
    )
    (stroke,) = strokes_of(body)
    assert stroke.element_index == 4
    assert_segments(stroke, [line((3, 3), (4, 4))])


def test_generated_origin_only_inside_the_group_autosketch_writes():
    ours = " ".join(f'{k}="{v}"' for k, v in GENERATED_GROUP_ATTRIBUTES.items())
    body = (
        '<path d="M0 0 L1 1" stroke="#000"/>'
        f'<g {ours}><g><path d="M0 0 L2 2" stroke="#000"/></g></g>'
        # A user's elements, whatever they carry (issue 31): the mark alone, on a path or a
        # group, and the writer's group nested in one of the user's.
        f'<path {GENERATED_ATTRIBUTE}="generated" d="M0 0 L3 3" stroke="#000"/>'
        f'<g {GENERATED_ATTRIBUTE}="generated"><path d="M0 0 L4 4" stroke="#000"/></g>'
        f'<g><g {ours}><path d="M0 0 L5 5" stroke="#000"/></g></g>'
    )
    assert [s.origin for s in strokes_of(body)] == ["input", "generated", "input", "input", "input"]


def test_sources(tmp_path):
    text = doc('<path d="M0 0 L1 1" stroke="#000"/>')
    path = tmp_path / "a.svg"
    path.write_text(text, encoding="utf-8")
    for source in (path, str(path), text, text.encode("utf-8"), "  \n" + text):
        sketch = read_svg(source)
        assert len(sketch.strokes) == 1
    assert read_svg(path).source.text == text
    assert read_svg(path).source.encoding == "utf-8"


def test_declared_encoding_and_bom_are_kept():
    text = '<?xml version="1.0" encoding="ISO-8859-1"?>\n'
    text += doc('<!-- é --><path d="M0 0 L1 1" stroke="#000"/>')
    sketch = read_svg(text.encode("latin-1"))
    assert sketch.source.text == text and sketch.source.encoding == "iso8859-1"
    bom = "\ufeff" + doc('<path d="M0 0 L1 1" stroke="#000"/>')
    for encoding in ("utf-8", "utf-16-le", "utf-16-be"):
        data = bom.encode(encoding)
        sketch = read_svg(data)
        assert sketch.source.text.encode(sketch.source.encoding) == data


# --- the shared benchmark ------------------------------------------------------------

# The elements the bench draws with: Quick, Draw! and TU-Berlin files and every variant
# are polylines; the OpenMoji cases' files also use circles, lines and paths.
BENCH_SHAPES = ("polyline", "line", "circle", "path")


def bench_elements(text: str) -> list[dict[str, str]]:
    """The attributes of each shape element of a bench file (flat: no groups, no styles), in order."""
    root = ET.fromstring(text)
    shapes = [e for e in root.iter() if e.tag.removeprefix(f"{{{SVG_NS}}}") in BENCH_SHAPES]
    assert len(shapes) == sum(1 for e in root.iter()) - 1, "a bench file holds nothing but shapes"
    return [dict(e.attrib) for e in shapes]


def subpaths(element: dict[str, str]) -> int:
    """Subpaths an element draws: one per move in a path's data, one for any other shape."""
    return len(re.findall(r"[Mm]", element["d"])) if "d" in element else 1


@pytest.mark.parametrize("case", case_params())
def test_benchmark_files_read_as_their_elements(case):
    files = [case / "partial.svg", case / "heldout.svg", *sorted(case.glob("variants/*.svg"))]
    for path in [f for f in files if f.is_file()]:
        elements = bench_elements(path.read_text(encoding="utf-8"))
        stroked = [e for e in elements if e.get("stroke", "none") != "none"]
        filled = [e for e in elements if e.get("fill", "black") != "none"]  # the initial fill is black
        widths = [float(e["stroke-width"]) for e in stroked for _ in range(subpaths(e))]
        sketch = read_svg(path)
        assert len(sketch.strokes) == len(widths), path  # a stroke per subpath
        assert [s.width for s in sketch.strokes] == pytest.approx(widths), path
        assert len(sketch.fills) == len(filled), path  # OpenMoji's filled outlines stay fills
        assert all(s.origin == "input" for s in sketch.strokes)
        expected_opacity = 0.35 if path.name == "partial_faint.svg" else 1.0
        assert all(s.opacity == pytest.approx(expected_opacity, abs=1e-12) for s in sketch.strokes), path


def test_invalid_viewbox_is_refused():
    with pytest.raises(SVGParseError, match="invalid viewBox"):
        read_svg(doc('<path d="M0 0 L1 1" stroke="#000"/>', f'<svg xmlns="{SVG_NS}" viewBox="0 0 0 10">'))
