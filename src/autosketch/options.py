"""Building and checking the frozen config dataclasses of the backends (guides, fit losses).

Each backend has one frozen dataclass whose fields are its options; ``__post_init__``
checks (and normalises) every value once with the helpers here, and messages name the
option (the parameter), never a command-line flag. ``choose_config`` picks a config
class from a registry by name and builds it from keyword options, so an unknown name
or option is an ``InputError`` that lists the choices.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
import os
from collections.abc import Collection, Mapping, Sequence
from pathlib import Path
from typing import Any, ClassVar, TypeVar

from autosketch.errors import InputError, show

C = TypeVar("C")


class BackendConfig:
    """What every backend's frozen config dataclass has besides its fields.

    ``name`` is what chooses it; ``as_dict`` is for the run report; ``input_paths`` lists
    the local files and folders the backend reads (an output must never replace one).
    """

    name: ClassVar[str]

    def as_dict(self) -> dict[str, Any]:
        """The options, JSON-serialisable (for the run report)."""
        return config_dict(self)

    def input_paths(self) -> tuple[Path, ...]:
        """The local files and folders this backend reads; none unless a config says so."""
        return ()

    def _set(self, **values: Any) -> None:
        """Store checked, normalised values on the frozen instance (``__post_init__`` only)."""
        for field_name, value in values.items():
            object.__setattr__(self, field_name, value)


def choose_config(registry: Mapping[str, type[C]], kind: str, name: str, options: Mapping[str, Any]) -> C:
    """``registry[name](**options)``; ``kind`` ("guide", "loss") is for messages.

    Raises:
        InputError: ``name`` is not in ``registry`` (the message lists the choices), an
            option is unknown or a required one is missing (it lists the options), or a
            value is bad (the config's own check).
    """
    if name not in registry:
        raise InputError(f"unknown {kind} {name!r}; choose one of: {', '.join(registry)}")
    return config_from_options(registry[name], f"the {name} {kind}", (), options)


def config_from_options(config_class: type[C], what: str, args: Sequence[Any], options: Mapping[str, Any]) -> C:
    """``config_class(*args, **options)``, or ``args[0]`` when it already is one.

    what: names the backend in messages ("the controlnet guide").

    Raises:
        InputError: an unknown option, a missing required one, or too many positional
            values; the message lists the options ``config_class`` takes.
    """
    if args and isinstance(args[0], config_class):
        if len(args) > 1 or options:
            raise InputError(f"{what} takes a config ({config_class.__name__}) or its options, not both")
        return args[0]
    fields = [f for f in dataclasses.fields(config_class) if f.init]  # type: ignore[arg-type]
    names = [f.name for f in fields]
    takes = f"it takes {', '.join(names) or 'no options'}"
    unknown = [name for name in options if name not in names]
    if unknown:
        raise InputError(f"{what} takes no option {', '.join(unknown)}; {takes}")
    positional = [f.name for f in fields if not f.kw_only]
    if len(args) > len(positional):
        raise InputError(f"{what} takes at most {len(positional)} positional values, got {len(args)}; {takes}")
    given = set(positional[: len(args)]) | set(options)
    required = [f.name for f in fields if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    missing = [name for name in required if name not in given]
    if missing:
        raise InputError(f"{what} needs {', '.join(missing)}; {takes}")
    return config_class(*args, **options)


def config_dict(config: Any) -> dict[str, Any]:
    """A config's fields as a JSON-serialisable dict (paths as text, tuples as lists)."""
    return {f.name: _plain(getattr(config, f.name)) for f in dataclasses.fields(config)}


def _plain(value: Any) -> Any:
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    return value


def local_folders(*sources: str | os.PathLike | None) -> tuple[Path, ...]:
    """The sources that name an existing local folder (the others are hub ids or None)."""
    return tuple(Path(s).expanduser() for s in sources if s is not None and Path(s).expanduser().is_dir())


# ---------------------------------------------------------------------- value checks


def integer(value: Any, what: str, *, minimum: int = 1) -> int:
    """``value`` as an int >= ``minimum`` (bools are refused)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < minimum:
        words = "a positive integer" if minimum == 1 else f"an integer >= {minimum}"
        raise InputError(f"{what} must be {words}, got {show(value)}")
    return int(value)


def number(
    value: Any,
    what: str,
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
    high_open: bool = False,
) -> float:
    """``value`` as a finite float in the range given (bools and text are refused).

    low, high: the bounds (None: unbounded); low_open, high_open: the bound itself is
    outside the range.
    """
    ok = isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)
    if ok and low is not None:
        ok = value > low if low_open else value >= low
    if ok and high is not None:
        ok = value < high if high_open else value <= high
    if not ok:
        raise InputError(
            f"{what} must be a finite number{_range_words(low, high, low_open, high_open)}, got {show(value)}"
        )
    return float(value)


def _range_words(low: float | None, high: float | None, low_open: bool, high_open: bool) -> str:
    if low is not None and high is not None:
        return f" in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
    if low is not None:
        return f" {'>' if low_open else '>='} {low:g}"
    if high is not None:
        return f" {'<' if high_open else '<='} {high:g}"
    return ""


def flag(value: Any, what: str, *, optional: bool = False) -> bool | None:
    """``value`` as a bool (None too when ``optional``); text such as "no" is refused."""
    if value is None and optional:
        return None
    if not isinstance(value, bool) and type(value).__name__ != "bool_":  # numpy's bool
        words = "True, False or None" if optional else "True or False"
        raise InputError(f"{what} must be {words}, got {show(value)}")
    return bool(value)


def text(value: Any, what: str, *, optional: bool = False) -> str | None:
    """``value`` as a non-empty string (None too when ``optional``)."""
    if value is None and optional:
        return None
    if not isinstance(value, str) or not value.strip():
        raise InputError(f"{what} must be a non-empty string{' or None' if optional else ''}, got {show(value)}")
    return value


def choice(value: Any, what: str, choices: Collection[str]) -> str:
    """``value`` if it is one of ``choices``."""
    if not isinstance(value, str) or value not in choices:
        raise InputError(f"{what} must be one of {', '.join(choices)}; got {show(value)}")
    return value


def source(value: Any, what: str, *, optional: bool = False) -> str | None:
    """A model source (a hub id or a local folder, str or path) as text."""
    if value is None and optional:
        return None
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    return text(value, what, optional=optional)


def file_path(value: Any, what: str) -> Path:
    """``value`` (str or path) as a ``Path``; whether the file exists is for the reader to say."""
    if isinstance(value, str) and value.strip() or isinstance(value, os.PathLike):
        return Path(value)
    raise InputError(f"{what} must be a file path, got {show(value)}")
