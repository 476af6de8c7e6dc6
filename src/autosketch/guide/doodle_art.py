"""A doodle drawn by the clip-art layout where the doodle library names a thing better than
any icon does.

OpenMoji finds an icon by its name, the end of its name or one of its tags. A tag is weak
evidence: "bench" is a tag of the flexed biceps, "shade" of a dozen faces. When no icon
is named by the phrase itself (an icon match scores below 1.0: ``matching._EXACT_SCORES``)
and a Quick, Draw! category is (the phrase, or its head word, singular or plural), that
category's first doodle stands in for the icon: a person's drawing of the very thing,
laid out, sized and placed like any icon (``clipart.ClipartGuide``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from autosketch.guide.doodles import GRID, Doodle
from autosketch.guide.matching import IconMatch, singular_forms
from autosketch.guide.openmoji import Icon, LineArt
from autosketch.guide.prompt import Phrase
from autosketch.guide.words import word_map

# An icon match at this score is by the icon's own name (``matching._EXACT_SCORES``).
NAMED_SCORE = 1.0
# A doodle's strokes are drawn as wide as an icon's usual line: 2 of its 72 units.
DOODLE_WIDTH = 2.0 * GRID / 72.0
# The match kind a doodle stands in under (``IconMatch.match``).
DOODLE_MATCH = "doodle"
# Categories that draw a thing under another name ("sofa": couch; data/words.toml).
DOODLE_NAMES = word_map("doodle_names")


def category_names(phrase: Phrase) -> tuple[str, ...]:
    """The names a category may have for ``phrase``: its words, its head word as given or
    singular, then each of those under its ``DOODLE_NAMES`` name (a sofa: a couch)."""
    names = (phrase.text, phrase.head, *singular_forms(phrase.head))
    return (*names, *(DOODLE_NAMES[n] for n in names if n in DOODLE_NAMES))


def doodle_named(phrase: Phrase, library: Mapping[str, tuple[Doodle, ...]]) -> Doodle | None:
    """The first doodle of the category the phrase names (its words, else its head word, as
    given or singular; each also under its ``DOODLE_NAMES`` name), None when none is named so."""
    for name in category_names(phrase):
        doodles = library.get(name)
        if doodles:
            return doodles[0]
    return None


def _named_whole(phrase: Phrase, library: Mapping[str, tuple[Doodle, ...]]) -> Doodle | None:
    """The first doodle of the category a phrase of several words names whole (its text, or
    under its ``DOODLE_NAMES`` name: "street lamp", a streetlight), else None."""
    if len(phrase.words) < 2:
        return None
    for name in (phrase.text, DOODLE_NAMES.get(phrase.text)):
        if name is not None and library.get(name):
            return library[name][0]
    return None


def doodle_match(
    phrase: Phrase, found: IconMatch | None, library: Mapping[str, tuple[Doodle, ...]]
) -> IconMatch | None:
    """``found``, or a doodle's stand-in when no icon is named by the phrase and a category
    is, or when a category is named by all of a phrase of several words and the icon by its
    head alone ("baseball bat": the doodle of one, not the bat that flies)."""
    whole = _named_whole(phrase, library)
    if found is not None and found.score >= NAMED_SCORE and (whole is None or found.icon.name == phrase.text):
        return found
    doodle = whole or doodle_named(phrase, library)
    if doodle is None:
        return found
    icon = Icon(f"doodle-{doodle.key_id}", doodle.category, DOODLE_MATCH, DOODLE_MATCH, (), 1 << 30, True)
    names = {doodle.category.split()[-1], *(w for w, c in DOODLE_NAMES.items() if c == doodle.category)}
    plural = phrase.head not in names and phrase.text not in names  # "benches"; not "bag" (a purse), "street lamp"
    return IconMatch(icon, DOODLE_MATCH, NAMED_SCORE, doodle.category, plural)


def doodle_line_art(doodle: Doodle) -> LineArt:
    """A doodle as line art (``polyline_line_art``), on its grid."""
    return polyline_line_art(doodle.strokes, DOODLE_WIDTH)


def polyline_line_art(polylines: Sequence[np.ndarray], width: float) -> LineArt:
    """Polylines ((P, 2) each) as line art ``width`` wide: each one's segments as straight
    cubics (S, 4, 2); its box that of all their points."""
    strokes = []
    for points in polylines:
        if len(points) < 2:
            continue
        a, b = points[:-1], points[1:]
        chain = np.stack([a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b], axis=1)
        strokes.append((chain, width))
    points = np.concatenate(list(polylines))
    low, high = points.min(axis=0), points.max(axis=0)
    return LineArt(tuple(strokes), (), (float(low[0]), float(low[1]), float(high[0]), float(high[1])))
