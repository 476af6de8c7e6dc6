"""VLM names as users write them: ``openai:MODEL`` or ``gemini:MODEL``, checked without any SDK."""

from __future__ import annotations

from autosketch.errors import InputError, show

# The wire protocols a VLM name may start with (an OpenAI-compatible server is "openai").
KINDS = ("openai", "gemini")
SPEC_WORDS = "openai:MODEL or gemini:MODEL"


def parse_spec(spec: object, what: str) -> tuple[str, str]:
    """(kind, model) of ``spec`` ("openai:gpt-4o" -> ("openai", "gpt-4o")).

    Raises:
        InputError: not text, an unknown kind, or no model (``what`` names the option).
    """
    if not isinstance(spec, str):
        raise InputError(f"{what} must be {SPEC_WORDS}, got {show(spec)}")
    kind, sep, model = spec.strip().partition(":")
    kind = kind.strip().lower()
    if kind not in KINDS or not sep or not model.strip():
        raise InputError(f"{what} must be {SPEC_WORDS} (e.g. openai:gpt-4o), got {show(spec)}")
    return kind, model.strip()
