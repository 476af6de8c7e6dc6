"""Reading JSON that a user wrote (a manifest line, a case's ``meta.json``, a results file).

``json.loads`` refuses valid but extreme documents with more than ``JSONDecodeError``: an
integer past Python's digit limit for ``int(str)`` (4300 digits) is a plain ``ValueError``
and nesting deeper than the interpreter's recursion limit (``[`` x 60000) a
``RecursionError``. ``read_json`` gives every refusal as one ``InputError`` naming what was
read, so a caller that records a bad row or case goes on with the next.
"""

from __future__ import annotations

import json
from typing import Any

from autosketch.errors import InputError


def read_json(data: str | bytes, what: str) -> Any:
    """The value of the JSON text ``data``, ``what`` naming it in the error.

    Raises:
        InputError: not UTF-8 JSON, an integer too long to read, or nesting too deep.
    """
    try:
        return json.loads(data)
    except RecursionError:
        raise InputError(f"{what} is JSON nested too deeply to read") from None
    except ValueError as exc:  # JSONDecodeError, UnicodeDecodeError, an over-long integer
        raise InputError(f"{what} is not readable JSON: {exc}") from None
