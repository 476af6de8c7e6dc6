"""The ``autosketch`` command line: ``app`` (typer) and ``run``, the console-script entry point."""

from autosketch.cli import batch, benchmarks, data, sketch, web  # noqa: F401 - importing them registers their commands on app
from autosketch.cli.app import EXIT_USER_ERROR, app, run

__all__ = ["EXIT_USER_ERROR", "app", "run"]
