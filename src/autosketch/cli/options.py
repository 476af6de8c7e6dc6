"""The completion options (``pipeline.options.OPTIONS``) as typer flags.

``@with_options(roles...)`` adds one flag per option of those roles to a command and hands
the command their values as one ``options`` dict (None where a flag was not given), so
``complete`` and ``serve`` take the same flags, with the same help, from one list.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from typing import Any, TypeVar

import typer

from autosketch.pipeline.options import BY_NAME, Option, options_of

Command = TypeVar("Command", bound=Callable[..., Any])


def _parameter(option: Option) -> inspect.Parameter:
    declared = f"{option.cli_flag}/{option.negative}" if option.negative else option.cli_flag
    info = typer.Option(option.default, declared, help=option.help)
    annotation = option.type if option.default is not None else option.type | None
    return inspect.Parameter(option.name, inspect.Parameter.KEYWORD_ONLY, default=info, annotation=annotation)


def with_options(*roles: str) -> Callable[[Command], Command]:
    """Give the command a flag for each option of ``roles``; it receives their values as ``options``."""
    chosen = options_of(*roles)

    def decorate(command: Command) -> Command:
        own = inspect.signature(command)
        kept = [p for name, p in own.parameters.items() if name != "options"]
        added = [_parameter(option) for option in chosen]

        @functools.wraps(command)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            options = {option.name: kwargs.pop(option.name, None) for option in chosen}
            return command(*args, options=options, **kwargs)

        wrapper.__signature__ = own.replace(parameters=[*kept, *added])  # type: ignore[attr-defined]
        wrapper.__annotations__ = {
            **{k: v for k, v in command.__annotations__.items() if k != "options"},
            **{p.name: p.annotation for p in added},
        }
        return wrapper  # type: ignore[return-value]

    return decorate


def option_args(values: dict[str, Any]) -> tuple[str, ...]:
    """The command-line flags that give ``values`` (options by name; None: not given) to
    another ``autosketch`` command (``bench serve`` starts ``serve`` and ``complete``)."""
    args: list[str] = []
    for name, value in values.items():
        option = BY_NAME[name]
        if value is None or (option.type is bool and not value and not option.negative):
            continue
        if option.type is bool:
            args.append(option.cli_flag if value else option.negative)
        else:
            args += [option.cli_flag, str(value)]
    return tuple(args)
