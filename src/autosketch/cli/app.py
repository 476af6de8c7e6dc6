"""The ``autosketch`` command line's app (typer + rich): its groups, errors and entry point.

User mistakes (``AutosketchError``) print one ``error: …`` line and exit with code 2,
with no traceback. The commands are in ``cli.sketch`` and ``cli.benchmarks``.
"""

from __future__ import annotations

import functools
import json
import sys
from collections.abc import Callable
from typing import Any, TypeVar

import typer
from rich.console import Console
from rich.table import Table

from autosketch import __version__
from autosketch.errors import AutosketchError, one_line
from autosketch.pipeline.options import BACKEND_OPTION, flags

EXIT_USER_ERROR = 2
# Exit code after Ctrl-C (a shell's code for SIGINT).
EXIT_INTERRUPTED = 130

app = typer.Typer(
    name="autosketch",
    help="Complete a partial vector sketch from a text prompt, in the sketch's own style.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
bench_app = typer.Typer(help="Benchmarks that print numbers (speed, memory).", no_args_is_help=True)
app.add_typer(bench_app, name="bench")
stdout = Console()
Command = TypeVar("Command", bound=Callable)


def print_result(result: dict, title: str, as_json: bool) -> None:
    if as_json:
        typer.echo(json.dumps(result))
        return
    table = Table(title=title)
    for key in result:
        table.add_column(key)
    table.add_row(*(str(v) for v in result.values()))
    stdout.print(table)


# Library errors name parameters; the CLI's message also names the flag that sets each:
# these everywhere, and BACKEND_FLAGS (plainer words, from the options model) for the
# backends ``complete`` and ``serve`` choose.
FLAGS = {
    "clip_model": "--clip-model", "dino_model": "--dino-model", "lpips_weights": "--lpips-weights",
    "base_url": "--critic-base-url", "num_strokes": "--strokes", "iterations": "--iterations",
    "max_rounds": "--style-rounds", "seed": "--seed", "out_dir": "--out", "render size": "--size",
    "progress folder": "--save-progress", "variants=True": "--variants",
    "gpus_per_task": "--gpus-per-task", "cpus_per_task": "--cpus-per-task",
}  # fmt: skip
BACKEND_FLAGS = flags(BACKEND_OPTION)


def stop_bar(bar: Any) -> None:
    """Stop a rich ``Progress`` if it was shown: stopping one never started prints an empty
    line, which would precede a command's one ``error:`` line."""
    if bar.live.is_started:
        bar.stop()


def with_flags(message: str, flags: dict[str, str] = FLAGS) -> str:
    """``message`` with the flag of each parameter it names added."""
    import re

    named = [f"{name} is {flag}" for name, flag in flags.items()
             if re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", message)]  # fmt: skip
    return f"{message} ({'; '.join(named)})" if named else message


def reports_errors(command: Command) -> Command:
    """Turn our errors into one ``error: …`` line on stderr and an exit code."""

    @functools.wraps(command)
    def wrapper(*args, **kwargs):
        try:
            return command(*args, **kwargs)
        except AutosketchError as exc:
            typer.echo(f"error: {with_flags(one_line(exc))}", err=True)
            raise typer.Exit(EXIT_USER_ERROR) from None

    return wrapper  # type: ignore[return-value]


def _version(value: bool) -> None:
    if value:
        typer.echo(f"autosketch {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version."),
) -> None:
    """AutoSketch command line."""


def run() -> None:
    """Console-script entry point.

    Usage mistakes (an unknown option, a value that is not a number, a missing argument)
    are one ``error:`` line and exit 2 like every other user mistake, not click's usage
    box. Ctrl-C ends quietly with 130 (typer's answer to KeyboardInterrupt, a shell's code
    for SIGINT); outputs are only ever written whole, so it leaves none half-written.
    """
    try:
        code = app(prog_name="autosketch", standalone_mode=False)
    except typer.TyperException as exc:  # click's usage errors (typer's base class for them)
        if type(exc).__name__ == "NoArgsIsHelpError" and hasattr(exc, "show"):  # a bare group: its help, typer's way
            exc.show()
            sys.exit(EXIT_USER_ERROR)
        context = getattr(exc, "ctx", None)
        where = f" (see {context.command_path} --help)" if context is not None else ""
        message = exc.format_message() if hasattr(exc, "format_message") else str(exc)
        typer.echo(f"error: {one_line(message)}{where}", err=True)
        sys.exit(EXIT_USER_ERROR)
    except typer.Abort:  # click's answer to end-of-input at a prompt
        typer.echo("error: aborted", err=True)
        sys.exit(EXIT_USER_ERROR)
    sys.exit(code if isinstance(code, int) else 0)
