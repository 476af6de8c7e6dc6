"""The clock time a prompt names, for a clock's hands ("set it to ten past ten" → 10:10).

Read from the prompt's tokens (``prompt.tokenize``) with the clock words of
``data/words.toml`` (``clock_past``, ``clock_to``, ``clock_oclock``, ``clock_cues``,
``[clock_minutes]``, ``[clock_hours]``) and its ``[numbers]``: "3:45", "quarter to five",
"twenty-five past six", "half past three", "six o'clock", "at noon", "set it to ten thirty".
"""

from __future__ import annotations

import math
import re

from autosketch.guide.prompt import tokenize
from autosketch.guide.words import word_counts, word_set

_PAST = word_set("clock_past")
_TO = word_set("clock_to")
_OCLOCK = word_set("clock_oclock")
_CUES = word_set("clock_cues")
_MINUTE_WORDS = word_counts("clock_minutes")
_HOUR_WORDS = word_counts("clock_hours")
_NUMBERS = word_counts("numbers")
_MINUTE_NOUNS = frozenset({"minute", "minutes", "min", "mins"})
_DAY_HALVES = frozenset({"am", "pm"})
_DAY_HALF = re.compile(r"(am|pm)$")
# A clock's dial: twelve hours of sixty minutes; a 24-hour "15:30" is 3:30 on it.
HOURS_ON_DIAL, MINUTES_IN_HOUR, HOURS_IN_DAY = 12, 60, 24
# The time a clock is drawn at when the prompt names none: three o'clock, its hands along
# the dial's two axes (up to the 12, across to the 3), the simplest a quick sketch draws.
DISPLAY_TIME = (3, 0)


def clock_time(prompt: str) -> tuple[int, int] | None:
    """(hour 1-12, minute 0-59) of the first clock time ``prompt`` names, or None."""
    tokens = tokenize(prompt)
    for i in range(len(tokens)):
        found = _time_at(tokens, i)
        if found is not None:
            return found
    return None


def hand_angles(time: tuple[int, int]) -> tuple[float, float]:
    """The (hour hand, minute hand) directions of ``time`` in radians clockwise from 12 o'clock;
    the hour hand moves on between the hours as the minutes pass."""
    hour, minute = time
    minute_turn = minute / MINUTES_IN_HOUR
    hour_turn = (hour % HOURS_ON_DIAL + minute_turn) / HOURS_ON_DIAL
    return 2 * math.pi * hour_turn, 2 * math.pi * minute_turn


def _time_at(tokens: list[str], i: int) -> tuple[int, int] | None:
    """The clock time starting at token ``i``, or None."""
    token = tokens[i]
    if token in _HOUR_WORDS:
        return _HOUR_WORDS[token], 0
    if token.isdigit() and i + 2 < len(tokens) and tokens[i + 1] == ":":
        hour, digits = _hour(token), _DAY_HALF.sub("", tokens[i + 2])  # "3:45pm"
        return (hour, int(digits)) if hour is not None and _two_digit_minutes(digits) else None
    minutes = _minutes(tokens, i)
    if minutes is not None:
        value, j = minutes
        j += int(j < len(tokens) and tokens[j] in _MINUTE_NOUNS)
        hour = _hour(tokens[j + 1]) if j + 1 < len(tokens) else None
        if hour is not None and value < MINUTES_IN_HOUR and tokens[j] in _PAST:
            return hour, value
        if hour is not None and value < MINUTES_IN_HOUR and tokens[j] in _TO:
            return (hour - 2) % HOURS_ON_DIAL + 1, MINUTES_IN_HOUR - value
    hour = _hour(token)
    if hour is not None and i + 1 < len(tokens) and tokens[i + 1] in _OCLOCK:
        return hour, 0
    if token in _CUES and i + 1 < len(tokens):
        return _bare_time(tokens, i + 1)
    return None


def _bare_time(tokens: list[str], i: int) -> tuple[int, int] | None:
    """A time after a cue ("to ten thirty", "at 4", "at 4 pm"): an hour, then minutes of ten
    or more ("ten thirty", not "ten two"), a day half or the clause's end."""
    hour = _hour(tokens[i])
    if hour is None or tokens[i + 1 : i + 2] == [":"]:  # "to 3:45" is read at the 3
        return None
    after = tokens[i + 1] if i + 1 < len(tokens) else None
    minutes = _minutes(tokens, i + 1) if after is not None else None
    if minutes is not None and 10 <= minutes[0] < MINUTES_IN_HOUR:
        return hour, minutes[0]
    if after is None or after in _DAY_HALVES or not after[0].isalnum():
        return hour, 0
    return None


def _two_digit_minutes(token: str) -> bool:
    return len(token) == 2 and token.isdigit() and int(token) < MINUTES_IN_HOUR


def _hour(token: str) -> int | None:
    """The dial hour (1-12) a token names ("ten", "10", "22"), or None."""
    value = int(token) if token.isdigit() else _NUMBERS.get(token)
    if value is None or not 1 <= value <= HOURS_IN_DAY:
        return None
    return (value - 1) % HOURS_ON_DIAL + 1


def _minutes(tokens: list[str], i: int) -> tuple[int, int] | None:
    """(minutes, index after them) of the minute words at ``i`` ("a quarter", "twenty five",
    "twenty-five", "10"), or None."""
    i += int(tokens[i] == "a" and i + 1 < len(tokens) and tokens[i + 1] in _MINUTE_WORDS)
    token = tokens[i]
    if token.isdigit():
        return int(token), i + 1
    if "-" in token:
        tens, _, unit = token.partition("-")
        if tens in _MINUTE_WORDS and _NUMBERS.get(unit, 10) < 10:
            return _MINUTE_WORDS[tens] + _NUMBERS[unit], i + 1
        return None
    if token in _MINUTE_WORDS:
        value = _MINUTE_WORDS[token]
        ones = _NUMBERS.get(tokens[i + 1], 10) if i + 1 < len(tokens) and value % 10 == 0 and value >= 20 else 10
        return (value + ones, i + 2) if ones < 10 else (value, i + 1)
    if token in _NUMBERS:
        return _NUMBERS[token], i + 1
    return None
