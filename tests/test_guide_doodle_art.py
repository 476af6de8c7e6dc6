"""A doodle stands in for an icon when the doodle library names the thing and no icon's own
name does (``guide.doodle_art``): a tag ("bench" of the flexed biceps) is weak evidence."""

from __future__ import annotations

import numpy as np
import pytest

from autosketch.guide.base import GuideRequest
from autosketch.guide.clipart import GROUND, ClipartGuide, object_size
from autosketch.guide.doodle_art import DOODLE_MATCH, doodle_line_art, doodle_match, doodle_named
from autosketch.guide.doodles import Doodle, load_library
from autosketch.guide.matching import IconMatcher
from autosketch.guide.openmoji import IconLibrary
from autosketch.guide.prompt import Phrase
from test_guide_clipart import house_input


def phrase(text: str) -> Phrase:
    return Phrase(text, tuple(text.split()))


@pytest.fixture(scope="module")
def exact_matcher() -> IconMatcher:
    return IconMatcher(IconLibrary.load(), None)


def test_a_category_is_named_by_the_phrase_or_its_head_singular_or_plural():
    library = {"bench": (Doodle("bench", "1", (np.zeros((2, 2)),)),)}
    assert doodle_named(phrase("bench"), library).key_id == "1"
    assert doodle_named(phrase("park bench"), library).key_id == "1"  # by its head word
    assert doodle_named(phrase("benches"), library).key_id == "1"  # singular
    assert doodle_named(phrase("shade"), library) is None
    couch = {"couch": (Doodle("couch", "2", (np.zeros((2, 2)),)),)}
    assert doodle_named(phrase("sofas"), couch).key_id == "2"  # under its category's name (doodle_names)


def test_a_tag_match_gives_way_to_a_named_doodle_and_a_named_icon_does_not(exact_matcher):
    library = load_library()
    tagged = exact_matcher.match(phrase("bench"))
    assert tagged is not None and tagged.score < 1.0 and "bench" not in tagged.icon.name  # the flexed biceps
    found = doodle_match(phrase("bench"), tagged, library)
    assert found.match == DOODLE_MATCH and found.icon.name == "bench" and not found.plural
    assert doodle_match(phrase("benches"), None, library).plural  # no icon at all: the doodle still draws
    named = exact_matcher.match(phrase("kite"))
    assert named.score == 1.0 and doodle_match(phrase("kite"), named, library) is named
    assert exact_matcher.match(phrase("shade")) is None  # no face by a slang tag, and no doodle: nothing
    assert exact_matcher.match(phrase("smiling face")).icon.group == "smileys-emotion"  # faces by name


def test_a_doodles_line_art_is_its_strokes_as_straight_cubics():
    doodle = Doodle("line", "2", (np.array([[10.0, 20.0], [40.0, 20.0], [40.0, 60.0]]), np.array([[5.0, 5.0]])))
    art = doodle_line_art(doodle)
    ((chain, width),) = art.strokes  # the one-point stroke draws nothing
    assert chain.shape == (2, 4, 2) and np.allclose(chain[0, 1], [20.0, 20.0]) and width > 0
    assert art.bbox == (5.0, 5.0, 40.0, 60.0)


def test_the_clipart_guide_draws_a_named_doodle_standing_on_the_ground():
    render, mask = house_input()
    result = ClipartGuide(semantic=False).generate(GuideRequest("add a bench next to the house", render, mask))
    (bench,) = result.details["objects"]
    assert bench["match"] == DOODLE_MATCH and bench["name"] == "bench"
    icon = doodle_match(phrase("bench"), None, load_library()).icon
    assert object_size(icon, "bench")[1] == GROUND  # a bench has a usual height: it stands
    assert (result.image.mean(axis=-1) < 0.5).sum() > (render.mean(axis=-1) < 0.5).sum()  # it drew ink
