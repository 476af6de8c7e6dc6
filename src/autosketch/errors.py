"""AutoSketch's exception types.

Every error a user can cause (a bad file, an absurd option, a missing backend) is an
``AutosketchError``; the CLI turns it into one line on stderr and exit code 2.
"""

from __future__ import annotations

import unicodedata


class AutosketchError(Exception):
    """Base class of every error AutoSketch raises on purpose."""


class InputError(AutosketchError, ValueError):
    """An argument or option has a value we cannot work with (named in the message)."""


class NothingToDrawError(InputError):
    """An offline guide finds nothing in the prompt that it can draw."""


class SVGParseError(AutosketchError):
    """The SVG file cannot be read: malformed, hostile, not SVG, or outside the limits."""


class SVGLimitError(SVGParseError):
    """The SVG file is larger, or has more elements, than the configured limits allow."""


class EmptySketchError(SVGParseError):
    """The SVG file parsed, but it has no stroked path to complete."""


class ShapeError(AutosketchError, ValueError):
    """A tensor or array argument has the wrong shape."""


class BackendUnavailableError(AutosketchError, ImportError):
    """A backend was chosen whose package, weights or key is not available here."""


class CriticResponseError(AutosketchError):
    """A critic (a VLM) answered, but not in the form asked for (no JSON, no code...)."""


class AdjustmentError(AutosketchError):
    """Stage-2 adjustment code used the stroke API wrongly, or its result is invalid."""


class AdjustmentRejected(AdjustmentError):
    """Stage-2 adjustment code was refused before it ran (it failed validation)."""


def one_line(message: object) -> str:
    """``message`` as one line that is safe to print.

    Whitespace runs become one space; every other control, format, surrogate, private
    or unassigned character (a terminal escape such as U+009B, a bidirectional override
    such as U+202E) is shown as its escape (``\\u009b``), so text echoed from an input
    file can neither move the cursor nor reorder the line.
    """
    words = " ".join(str(message).split())
    return "".join(_escaped(c) if unicodedata.category(c)[0] == "C" else c for c in words)


def _escaped(character: str) -> str:
    code = ord(character)
    return f"\\u{code:04x}" if code <= 0xFFFF else f"\\U{code:08x}"
