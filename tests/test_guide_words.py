"""The word tables' data file (``autosketch.guide.words``, ``guide/data/words.toml``)."""

from __future__ import annotations

import re
import tomllib
from importlib import resources
from pathlib import Path

import pytest

from autosketch.guide import prompt
from autosketch.guide.axis_shapes import NOSE_UP
from autosketch.guide.clipart import NAME_SIZES
from autosketch.guide.layout import FREE, GROUND, SKY
from autosketch.guide.part_shapes import PART_SHAPES, SHAPES
from autosketch.guide.plan import MARKS
from autosketch.guide.words import (
    BUNDLED,
    WordTableError,
    phrase_kinds,
    word_counts,
    word_heights,
    word_list,
    word_map,
    word_set,
    word_sizes,
)

BUNDLED_TEXT = resources.files("autosketch.guide").joinpath(BUNDLED).read_text(encoding="utf-8")


def _copy(tmp_path: Path, old: str, new: str) -> Path:
    """A copy of the bundled file with ``old`` replaced by ``new`` (in the comments too)."""
    assert old in BUNDLED_TEXT
    path = tmp_path / "words.toml"
    path.write_text(BUNDLED_TEXT.replace(old, new), encoding="utf-8")
    return path


def test_the_modules_use_the_bundled_tables() -> None:
    assert word_map("part_places", prompt.RELATION_KINDS) == prompt.PART_PLACES
    assert prompt.PART_PLACES["leg"] == prompt.BELOW and prompt.part_place("hats") == prompt.ON
    assert word_heights("typical_heights") == prompt.TYPICAL_HEIGHTS and prompt.typical_height("trees") == 8.0
    assert word_set("marks") == MARKS and "line" in MARKS
    assert word_sizes("icon_sizes", (GROUND, SKY, FREE)) == NAME_SIZES and NAME_SIZES["sun"] == (0.35, SKY)
    assert prompt.singular("feet") == word_map("irregular_plurals")["feet"] == "foot"
    assert prompt.noun_phrases("add two birds above the house") == ["birds", "house"]
    assert word_map("part_shapes", tuple(SHAPES)) == PART_SHAPES and PART_SHAPES["wheel"] == "wheel"
    assert word_set("nose_up") == NOSE_UP and "rocket" in NOSE_UP


def test_the_file_holds_the_tables_the_modules_read() -> None:
    read = {
        *("relational", "absolute", "verbs", "numbers", "quantities", "part_places", "irregular_plurals"),
        *(
            "typical_heights",
            "whole_always",
            "whole_after_verb",
            "connect_verbs",
            "fill_verbs",
            "wall_words",
            "clock_past",
            "clock_to",
            "clock_oclock",
            "clock_cues",
            "clock_minutes",
            "clock_hours",
            "sprawlers",
            "leg_counts",
            "casual_spellings",
            "container_words",
            "plain_shapes",
            "repeat_cues",
            "generic_part_words",
            "owner_words",
            "definite",
        ),
        *("give_pronouns", "drawing_words", "style_start", "clause_breaks", "sentence_ends", "conjunctions"),
        *(
            "stop_words",
            "colour_words",
            "round_eared",
            "marks",
            "icon_sizes",
            "preferred_icons",
            "icon_plurals",
            "paired_parts",
            "sibling_cues",
            "given_articles",
            "whole_part_places",
            "part_shapes",
            "mark_shapes",
            "nose_up",
            "upright_bodies",
            "aircraft",
            "need_words",
            "possessive_pronouns",
            "backdrops",
            "length_words",
            "hold_verbs",
            "held_things",
            "whole_part_shapes",
            "existential_starts",
            "growers",
            "completing_phrases",
            "object_starts",
            "location_nouns",
            "doodle_names",
            "ground_words",
            "hanging_things",
            "scene_words",
            "drawn_determiners",
            "distributive_words",
            "describing_starts",
            "person_pronouns",
            "hang_verbs",
            "curl_words",
            "size_words",
            "have_words",
            "subject_pronouns",
            "string_things",
            "missing_starts",
            "partitive_words",
            "pair_nouns",
            "vessels",
        ),
    }
    assert set(tomllib.loads(BUNDLED_TEXT)) == read


def test_phrases_come_longest_first_within_each_kind() -> None:
    pairs = phrase_kinds("relational", prompt.RELATION_KINDS)
    kinds = list(dict.fromkeys(kind for _, kind in pairs))
    assert kinds == list(dict.fromkeys(word_map("relational").values()))  # the file's order
    assert set(pairs) == set(word_map("relational").items())
    for kind in kinds:
        lengths = [len(text.split()) for text, k in pairs if k == kind]
        assert lengths == sorted(lengths, reverse=True)


def test_a_word_added_to_a_copy_is_read_from_it(tmp_path: Path) -> None:
    path = _copy(tmp_path, 'leg = "below"\n', 'leg = "below"\nflange = "next_to"\n')
    places = word_map("part_places", prompt.RELATION_KINDS, path)
    assert places["flange"] == prompt.NEXT_TO
    assert {k: v for k, v in places.items() if k != "flange"} == prompt.PART_PLACES
    assert "flange" not in prompt.PART_PLACES  # the bundled tables are unchanged
    path = _copy(tmp_path, "[numbers]\n", "[numbers]\nscore = 20\n")
    assert word_counts("numbers", path)["score"] == 20


@pytest.mark.parametrize(
    ("replace", "read", "message"),
    [
        (('leg = "below"', 'leg = "under"'), lambda p: word_map("part_places", prompt.RELATION_KINDS, p), "'leg'"),
        (("tree = 8.0", "tree = -8.0"), lambda p: word_heights("typical_heights", p), "'tree'"),
        (("tree = 8.0", 'tree = "tall"'), lambda p: word_heights("typical_heights", p), "'tree'"),
        (("tree = 8.0", "tree = inf"), lambda p: word_heights("typical_heights", p), "'tree'"),
        (("two = 2", "two = 2.5"), lambda p: word_counts("numbers", p), "'two'"),
        (("two = 2", "two = 0"), lambda p: word_counts("numbers", p), "'two'"),
        (('"drawn", ', '"Drawn", '), lambda p: word_set("style_start", p), "'Drawn'"),
        (('"to", "along"', '"to", 3'), lambda p: word_list("whole_after_verb", p), "3"),
        (('zone = "sky"', 'zone = "space"'), lambda p: word_sizes("icon_sizes", (GROUND, SKY, FREE), p), "'sun'"),
        (('add = "place"', 'add = "put"'), lambda p: word_map("verbs", ("place", "create", "complete"), p), "'add'"),
        (('marks = ["line", ', 'marks = "line"\nunused = ['), lambda p: word_set("marks", p), "not a list"),
    ],
)
def test_a_malformed_table_names_the_table_and_the_key(tmp_path: Path, replace, read, message) -> None:
    path = _copy(tmp_path, *replace)
    with pytest.raises(WordTableError, match=re.escape(str(path))) as error:
        read(path)
    assert message in str(error.value)


def test_a_missing_table_or_a_repeated_key_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(WordTableError, match="'nouns' is missing"):
        word_set("nouns")
    path = _copy(tmp_path, "[relational]\n", '[relational]\nunder = "above"\n')
    with pytest.raises(WordTableError, match=re.escape(str(path))):  # "under" twice: TOML refuses it
        phrase_kinds("relational", prompt.RELATION_KINDS, path)


def test_no_word_is_in_two_tables_that_contradict() -> None:
    relational, absolute = word_map("relational"), word_map("absolute")
    assert all(relational[text] == kind for text, kind in absolute.items() if text in relational)
    numbers, quantities = word_counts("numbers"), word_counts("quantities")
    assert not set(numbers) & set(quantities)
    assert word_set("sentence_ends") <= word_set("clause_breaks")
    assert not word_set("clause_breaks") & word_set("conjunctions")
    verbs = word_map("verbs")
    assert all(verbs.get(verb) == "complete" for verb in word_set("connect_verbs"))
    plurals = word_map("irregular_plurals")
    assert all(plurals.get(singular, singular) == singular for singular in plurals.values())
    # nouns the prompt names must be neither stop words (never part of a phrase) nor style words
    nouns = set(prompt.PART_PLACES) | set(prompt.TYPICAL_HEIGHTS) | set(word_map("preferred_icons"))
    assert not nouns & word_set("stop_words")
    assert not nouns & word_set("style_start")
