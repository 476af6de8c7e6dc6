"""The options that choose where ``batch`` and ``eval`` run (``autosketch.executor``)."""

from __future__ import annotations

import typer

EXECUTOR = typer.Option("local", "--executor", help="Where tasks run: local (worker processes) or ray.")
RAY_ADDRESS = typer.Option(
    None, "--ray-address", help="Ray cluster to join: auto, or ray://HOST:10001 (default: start a local Ray)."
)
GPUS_PER_TASK = typer.Option(0.0, "--gpus-per-task", help="GPUs each Ray task declares (num_gpus), e.g. 1.")
