"""Plain shapes for things no icon or doodle names (``guide/plain_shapes.py``) and how the
clip-art guide lays them out."""

from __future__ import annotations

import numpy as np
import pytest

from autosketch.guide.base import GuideRequest
from autosketch.guide.clipart import ClipartGuide
from autosketch.guide.plain_shapes import PLAIN_MATCH, PLAIN_SHAPES, SHAPES, plain_line_art, plain_match
from autosketch.guide.prompt import Phrase, parse_prompt
from test_guide_clipart import house_input


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_every_plain_shape_is_named_and_fits_its_unit_box(shape):
    assert shape in PLAIN_SHAPES.values()
    for points in SHAPES[shape]():
        assert points.ndim == 2 and points.shape[1] == 2 and len(points) >= 2
        assert points[:, 1].min() >= 0.0 and points[:, 1].max() <= 1.0  # one unit tall, y down
        assert points[:, 0].min() >= 0.0


@pytest.mark.parametrize("text, shape", [("traffic cones", "cone"), ("haystack", "mound"), ("surfboard", "board"),
                                         ("milk carton", "carton"), ("dog kennel", "hut"), ("hammock", "hammock"),
                                         ("walking stick", "crook"), ("bowling pins", "skittle")])  # fmt: skip
def test_a_thing_no_icon_names_is_drawn_as_its_plain_shape(text, shape):
    match = plain_match(Phrase(text, tuple(text.split())), None)
    assert match is not None and match.match == PLAIN_MATCH and match.icon.hexcode == f"shape-{shape}"
    assert match.plural == text.endswith("s")
    art = plain_line_art(match)
    x0, y0, x1, y1 = art.bbox
    assert art.strokes and 0.8 * 256 < y1 - y0 <= 256  # about one grid (the doodles') tall


def test_a_phrase_that_names_an_icon_keeps_it():
    guide = ClipartGuide(semantic=False)
    found = guide.matcher.match(Phrase("tree", ("tree",)))
    assert plain_match(Phrase("tree", ("tree",)), found) is found  # no plain shape for it
    assert plain_match(Phrase("ice cream cone", ("ice", "cream", "cone")), None) is None  # no traffic cone


def test_a_haystack_stands_on_the_ground_beside_the_drawing():
    render, mask = house_input()
    result = ClipartGuide(semantic=False).generate(GuideRequest("put a haystack next to the house", render, mask))
    (obj,) = result.details["objects"]
    assert obj["match"] == PLAIN_MATCH and obj["name"] == "haystack"
    x0, y0, x1, y1 = obj["box"]
    rows = np.flatnonzero(mask.any(axis=1))
    assert abs(y1 - (rows[-1] + 1)) < 12  # standing on the drawing's ground
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~mask
    assert new_ink[int(y0) : int(np.ceil(y1)), int(x0) : int(np.ceil(x1))].sum() > 50


def test_the_known_things_a_scene_subject_is_related_to_are_drawn():
    parsed = parse_prompt("two traffic cones by the hole in the road").with_subject_drawn()
    assert [(p.text, p.drawn) for p in parsed.phrases] == [("traffic cones", False), ("hole", True), ("road", True)]
    guide = ClipartGuide(semantic=False)
    objects, _, notes = guide.find_objects("two traffic cones by the hole in the road")
    assert [o["phrase"] for o in objects] == ["traffic cones", "traffic cones"]  # no second road, no "one thirty"


def test_wellies_are_boots_standing_under_the_coat_rack():
    guide = ClipartGuide(semantic=False)
    objects, relations, _ = guide.find_objects("put a pair of wellies under the coat rack")
    assert [o["match"].icon.name for o in objects] == ["woman s boot", "woman s boot"]  # a pair: two


def test_a_hammock_hung_between_two_drawn_trees_is_slung_between_them_off_the_ground():
    ink = np.zeros((256, 256), bool)
    for x in (40, 200):
        yy, xx = np.mgrid[:256, :256]
        ink |= np.abs(np.hypot(xx - x, yy - 70) - 30) < 1.5  # a round crown
        ink[100:230, x - 6 : x - 4] = ink[100:230, x + 4 : x + 6] = True  # its trunk
    ink[230:232, 5:251] = True  # the ground
    render = np.repeat(np.where(ink, 0.0, 1.0)[..., None], 3, axis=-1).astype(np.float32)
    result = ClipartGuide(semantic=False).generate(GuideRequest("hang a hammock between the two trees", render, ink))
    (obj,) = result.details["objects"]
    assert obj["match"] == PLAIN_MATCH and obj["name"] == "hammock"
    x0, y0, x1, y1 = obj["box"]
    assert x0 > 46 and x1 < 194  # between the trunks
    assert y1 < 228  # up off the ground, not standing on it


def test_a_post_stuck_in_the_ground_stands_on_it():
    render, mask = house_input()
    result = ClipartGuide(semantic=False).generate(
        GuideRequest("stick a wooden signpost in the ground next to the house", render, mask)
    )
    (obj,) = result.details["objects"]
    rows = np.flatnonzero(mask.any(axis=1))
    assert abs(obj["box"][3] - (rows[-1] + 1)) < 12  # on the ground, not up in the sky
