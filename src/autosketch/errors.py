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


class VLMResponseError(AutosketchError):
    """A VLM answered, but not in the form asked for (no JSON, no code, no strokes...)."""


class VLMUnavailableError(AutosketchError):
    """A VLM server failed (HTTP error, timeout, unreachable) and retrying did not help."""


class CriticResponseError(VLMResponseError):
    """A critic (a VLM) answered, but not in the form asked for (no JSON, no code...)."""


class AdjustmentError(AutosketchError):
    """Stage-2 adjustment code used the stroke API wrongly, or its result is invalid."""


class AdjustmentRejected(AdjustmentError):
    """Stage-2 adjustment code was refused before it ran (it failed validation)."""


# Longest repr of a user's value quoted in an error message.
MAX_SHOWN_VALUE_CHARS = 60


def show(value: object) -> str:
    """A short repr of a user's value for an error message (``MAX_SHOWN_VALUE_CHARS`` at most).

    Never raises: an int past Python's digit limit (``10**5000``) refuses ``repr``, as may
    any object; such a value is shown by its type.
    """
    try:
        text = repr(value)
    except Exception:  # noqa: BLE001 - huge ints refuse repr; any object may raise
        text = f"<{type(value).__name__}>"
    return text if len(text) <= MAX_SHOWN_VALUE_CHARS else text[: MAX_SHOWN_VALUE_CHARS - 3] + "..."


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
