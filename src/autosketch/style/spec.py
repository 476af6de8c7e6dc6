"""A style given in words, for a blank canvas: ``StyleSpec.parse("thin grey pencil, 1.5 px", diag)``.

With no strokes of the user's to imitate, the new strokes take the width, opacity and
colour the words name, read with the vocabulary ``describe_profile`` writes (so a
description it gave of one sketch, passed back here, draws in that sketch's style):

- width: a number with ``px`` (the SVG's user units) or a width word: ``hairline``,
  ``thin``, ``medium``, ``thick``, ``very thick``, each the middle of its band in
  ``describe.WIDTH_WORDS``;
- opacity: a percentage or ``faint``, ``semi-transparent``, ``opaque`` (``OPACITY_WORDS``);
- colour: a CSS colour name or ``#rrggbb`` ("dark grey" is ``darkgrey``).

Other words ("pencil", "sketchy") are kept in the description the prompt gets but set
nothing. What the words leave unset is the default's: thin, opaque, black.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from svgelements import Color

from autosketch.errors import InputError
from autosketch.sketch import RGB
from autosketch.style.describe import WIDTH_WORDS, color_hex, color_name, width_word

# What the words leave unset: "thin" (the middle of its band, 0.27 % of the diagonal: 2 px
# on a 512 px square), opaque black: a fine pen.
DEFAULT_WIDTH_WORD = "thin"
DEFAULT_OPACITY = 1.0
DEFAULT_COLOR: RGB = (0.0, 0.0, 0.0)
DEFAULT_STYLE = "thin black"
# Opacity of each opacity word: the bench's faint variants draw at 0.35; the middle of
# the semi-transparent band (0.5 to 0.9); fully opaque.
OPACITY_WORDS = {"faint": 0.35, "semi-transparent": 0.7, "translucent": 0.7, "opaque": 1.0}
# Greys named as ``describe.GREY_WORDS`` names them, by HSV value (the middle of the
# band), before CSS names: CSS "darkgrey" (#a9a9a9) is lighter than CSS "grey".
GREY_VALUES = {"dark grey": 0.33, "dark gray": 0.33, "light grey": 0.81, "light gray": 0.81}
# Longest style text accepted, in characters (a phrase, not a prompt).
MAX_STYLE_CHARS = 200
_WIDTH_RE = re.compile(r"(\d+(?:\.\d+)?)\s*px\b")
_PERCENT_RE = re.compile(r"(\d+(?:\.\d+)?)\s*%")
_HEX_RE = re.compile(r"#[0-9a-f]{6}\b|#[0-9a-f]{3}\b")


def _width_fractions() -> dict[str, float]:
    """Width word -> share of the diagonal: the geometric middle of its band (the last,
    open band: twice its lower bound)."""
    out, lower = {}, None
    for upper, word in WIDTH_WORDS:
        if lower is None:
            out[word] = upper / 2
        elif math.isinf(upper):
            out[word] = 2 * lower
        else:
            out[word] = math.sqrt(lower * upper)
        lower = upper
    return out


WIDTH_FRACTIONS = _width_fractions()


@dataclass(frozen=True)
class StyleSpec:
    """A stroke style: ``width`` in user units, ``opacity`` in (0, 1], ``color`` RGB in [0, 1]."""

    width: float
    opacity: float
    color: RGB
    text: str  # the words it was read from

    @classmethod
    def parse(cls, text: str | None, diagonal: float) -> StyleSpec:
        """Read a style from words (module docstring) on a canvas of ``diagonal`` user units.

        Raises:
            InputError: the text is too long, names a width or opacity out of range, or
                names nothing this module reads (and is not empty).
        """
        if text is not None and not isinstance(text, str):
            raise InputError(f"a style is words such as 'thin grey pencil, 1.5 px', got a {type(text).__name__}")
        given = (text or "").strip()
        if len(given) > MAX_STYLE_CHARS:
            raise InputError(f"the style has {len(given)} characters; keep it under {MAX_STYLE_CHARS}")
        words = given.lower()
        width = _width(words, diagonal)
        opacity = _opacity(words)
        color = _color(words)
        if given and width is None and opacity is None and color is None:
            raise InputError(
                f"cannot read a style from {given!r}: name a width (e.g. '1.5 px' or thin, thick), an opacity "
                "(e.g. '60%' or faint) or a colour (e.g. grey, #336699)"
            )
        return cls(
            width=WIDTH_FRACTIONS[DEFAULT_WIDTH_WORD] * diagonal if width is None else width,
            opacity=DEFAULT_OPACITY if opacity is None else opacity,
            color=DEFAULT_COLOR if color is None else color,
            text=given or DEFAULT_STYLE,
        )

    def describe(self, diagonal: float) -> str:
        """The style in the words of ``describe_profile`` plus the given text, for the prompt."""
        px = f"{self.width:.3g} px"
        opacity = "fully opaque" if self.opacity >= 0.9 else "faint" if self.opacity < 0.5 else "semi-transparent"
        own = f"{width_word(self.width / diagonal)} {px} {color_name(self.color)} lines, {opacity}"
        return own if self.text == DEFAULT_STYLE else f"{self.text} ({own})"

    def as_dict(self) -> dict[str, object]:
        return {"width": self.width, "opacity": self.opacity, "color": color_hex(self.color), "text": self.text}


def _width(words: str, diagonal: float) -> float | None:
    if found := _WIDTH_RE.search(words):
        width = float(found.group(1))
        if not 0 < width <= diagonal / 4:
            raise InputError(
                f"a line width of {width:g} px does not fit this canvas; give one in (0, {diagonal / 4:g}]"
            )
        return width
    for word in sorted(WIDTH_FRACTIONS, key=len, reverse=True):  # "very thick" before "thick"
        if re.search(rf"\b{word}\b", words):
            return WIDTH_FRACTIONS[word] * diagonal
    return None


def _opacity(words: str) -> float | None:
    if found := _PERCENT_RE.search(words):
        share = float(found.group(1)) / 100
        if not 0 < share <= 1:
            raise InputError(f"an opacity of {found.group(0)} is not in (0 %, 100 %]")
        return share
    for word in sorted(OPACITY_WORDS, key=len, reverse=True):  # "semi-transparent" before "transparent"
        if re.search(rf"(?<![\w-]){re.escape(word)}\b", words):
            return OPACITY_WORDS[word]
    return None


def _color(words: str) -> RGB | None:
    if found := _HEX_RE.search(words):
        return _rgb(Color(found.group(0)))
    for phrase, value in GREY_VALUES.items():
        if re.search(rf"\b{phrase}\b", words):
            return (value, value, value)
    tokens = re.findall(r"[a-z]+", words)
    for size in (2, 1):  # "dark grey" is CSS darkgrey
        for start in range(len(tokens) - size + 1):
            name = "".join(tokens[start : start + size])
            if name == "black" or Color.parse_color_lookup(name) != Color.parse_color_lookup("black"):
                return _rgb(Color(name))
    return None


def _rgb(color: Color) -> RGB:
    return (color.red / 255, color.green / 255, color.blue / 255)
