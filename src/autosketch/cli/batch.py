"""``autosketch batch``: complete every row of a manifest on a local pool or a Ray cluster."""

from __future__ import annotations

from pathlib import Path

import typer

from autosketch.cli import executors
from autosketch.cli.app import EXIT_INTERRUPTED, app, reports_errors, stdout, stop_bar
from autosketch.errors import one_line

# Exit code when the batch ran but some rows failed (each has its line in results.jsonl).
EXIT_ROWS_FAILED = 1


@app.command("batch")
@reports_errors
def batch_command(
    manifest: Path = typer.Argument(..., help="JSONL: one {id, svg, prompt, heldout, options} object a line."),
    out: Path = typer.Option(..., "--out", "-o", help="Folder for <id>.svg, <id>.json and results.jsonl."),
    jobs: int | None = typer.Option(
        None, "--jobs", "-j", help="Rows at once (local default 1; ray default: what the cluster holds)."
    ),
    executor: str = executors.EXECUTOR,
    ray_address: str | None = executors.RAY_ADDRESS,
    gpus_per_task: float = executors.GPUS_PER_TASK,
    cpus_per_task: int | None = typer.Option(
        None, "--cpus-per-task", help="CPU threads per row (local default: cores / jobs; ray default 1)."
    ),
    preset_name: str | None = typer.Option(
        None, "--preset", help="Preset of rows that set none: paper, default, fast."
    ),
    seed: int | None = typer.Option(None, "--seed", help="Seed of rows that set none."),
    iterations: int | None = typer.Option(None, "--iterations", help="Stage-1 steps of rows that set none."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
) -> None:
    """Complete every manifest row into --out; a rerun skips the rows done with the same input and options."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from autosketch.batch import run_batch

    given = {"preset": preset_name, "seed": seed, "iterations": iterations}
    defaults = {k: v for k, v in given.items() if v is not None}
    bar = Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[last]}"),
        TimeElapsedColumn(),
        TextColumn("eta"),
        TimeRemainingColumn(),
        disable=quiet,
    )
    task = bar.add_task("batch rows", total=None, last="")

    def on_progress(done: int, total: int, row_id: str, ok: bool) -> None:
        if done == 1:  # shown from the first finished row: a bad command prints its error line alone
            bar.start()
        bar.update(task, completed=done, total=total, last=f"{row_id} {'ok' if ok else 'FAILED'}")

    try:
        summary = run_batch(
            manifest,
            out,
            executor=executor,
            jobs=jobs,
            cpus_per_task=cpus_per_task,
            gpus_per_task=gpus_per_task,
            ray_address=ray_address,
            defaults=defaults,
            on_progress=on_progress,
        )
    except KeyboardInterrupt:
        stop_bar(bar)
        typer.echo(f"interrupted: finished rows are in {out / 'results.jsonl'}; run it again to resume", err=True)
        raise typer.Exit(EXIT_INTERRUPTED) from None
    finally:
        stop_bar(bar)
    for row_id, error in summary.failed:
        typer.echo(f"failed: {row_id}: {one_line(error)}", err=True)
    stdout.print(
        f"{summary.ok} rows done, {len(summary.failed)} failed, {summary.skipped} done before (skipped) "
        f"in {summary.wall_s:.0f} s; results in {out / 'results.jsonl'}"
    )
    if summary.failed:
        raise typer.Exit(EXIT_ROWS_FAILED)
