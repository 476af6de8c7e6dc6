"""``autosketch bench``, ``eval`` and ``eval-seeds``: the commands that measure."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer
from rich.table import Table

from autosketch.cli import executors
from autosketch.cli.app import app, bench_app, print_result, reports_errors, stdout
from autosketch.cli.options import option_args, with_options
from autosketch.errors import InputError, one_line
from autosketch.pipeline.options import BACKEND, BACKEND_OPTION


@bench_app.command("raster")
@reports_errors
def bench_raster_command(
    strokes: int = typer.Option(512, "--strokes", help="Number of one-segment cubic strokes."),
    size: int = typer.Option(224, "--size", help="Canvas side in pixels."),
    repeats: int = typer.Option(20, "--repeats", help="Timed repeats (the median is reported)."),
    warmup: int = typer.Option(3, "--warmup", help="Untimed runs first."),
    device: str = typer.Option("cpu", "--device", help="torch device: cpu or cuda."),
    threads: int | None = typer.Option(None, "--threads", help="torch CPU threads (default: torch's)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
    sweep: bool = typer.Option(
        False, "--sweep", help="Time 64/256/512/1024 strokes at 224 and 512 px; print a Markdown table."
    ),
) -> None:
    """Time the soft rasterizer's forward and forward+backward passes."""
    import torch

    from autosketch.bench.raster import bench_raster, sweep_table

    if threads is not None:
        if threads < 1:
            raise InputError(f"--threads must be >= 1, got {threads}")
        torch.set_num_threads(threads)
    if sweep:
        typer.echo(sweep_table(repeats=repeats, warmup=warmup, device=device))
        return
    print_result(bench_raster(strokes, size, repeats=repeats, warmup=warmup, device=device), "soft rasterizer", as_json)


@bench_app.command("complete")
@reports_errors
def bench_complete_command(
    preset_name: str = typer.Option("default", "--preset", help="paper, default or fast."),
    guide: str = typer.Option(
        "auto", "--guide", help="Guide to time: auto, doodle, clipart (no weights) or controlnet."
    ),
    candidates: int = typer.Option(
        1, "--candidates", help="K > 1: time K candidates against one (both warm); print both and the ratio."
    ),
    repeats: int = typer.Option(2, "--repeats", help="With --candidates: timed runs of each (medians)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
) -> None:
    """Complete the bundled example end to end; print total_s, stage1_s, iterations, peak_rss_mb."""
    from autosketch.bench.complete import bench_candidates, bench_complete
    from autosketch.limits import MAX_CANDIDATES, check_range

    check_range("candidates", candidates, 1, MAX_CANDIDATES)
    if candidates == 1:
        print_result(bench_complete(preset_name, guide=guide), "complete (bundled example)", as_json)
        return
    check_range("repeats", repeats, 1, 100)
    result = bench_candidates(preset_name, candidates, guide=guide, repeats=repeats)
    print_result(result, f"complete, 1 against {candidates} candidates (bundled example)", as_json)


@bench_app.command("serve")
@reports_errors
@with_options(BACKEND, BACKEND_OPTION)
def bench_serve_command(
    preset_name: str = typer.Option("fast", "--preset", help="paper, default or fast."),
    repeats: int = typer.Option(3, "--repeats", help="Jobs through the app after the first, and CLI runs (medians)."),
    threads: int = typer.Option(1, "--threads", help="torch threads of the server's worker and of the CLI."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
    options: dict[str, Any] | None = None,
) -> None:
    """The bundled example through autosketch serve (the first job builds the engine) and the CLI."""
    from autosketch.bench.serve import bench_serve

    result = bench_serve(preset_name, repeats=repeats, threads=threads, backend_args=option_args(options or {}))
    print_result(result, "serve vs complete (bundled example)", as_json)


@bench_app.command("serve-load")
@reports_errors
def bench_serve_load_command(
    jobs: int = typer.Option(20, "--jobs", help="Jobs submitted at once."),
    workers: int = typer.Option(2, "--workers", help="The server's worker processes."),
    queue: int = typer.Option(8, "--queue", help="The server's queue."),
    iterations: int | None = typer.Option(None, "--iterations", help="Stage-1 steps per job (default: fast's)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
) -> None:
    """Submit JOBS at once to autosketch serve: completed vs 429, /api/health throughout, peak memory."""
    from autosketch.bench.serve import bench_serve_load

    print_result(
        bench_serve_load(jobs, workers=workers, queue=queue, iterations=iterations), "serve under load", as_json
    )


@bench_app.command("doodle")
@reports_errors
def bench_doodle_command(
    category: str = typer.Option("cat", "--category", "-c", help="A Quick, Draw! category of the bundled set."),
    count: int = typer.Option(2000, "--count", "-n", help="Doodles to load and match."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
) -> None:
    """Load COUNT doodles of a category and fit them to a partial sketch; print load_s, pack_s, match_s."""
    from autosketch.bench.doodle import bench_doodle

    print_result(bench_doodle(category, count), "doodle guide (one category)", as_json)


@bench_app.command("sketchrnn")
@reports_errors
def bench_sketchrnn_command(
    category: str = typer.Option("bird", "--category", "-c", help="A category of the bundled doodles."),
    samples: int = typer.Option(16, "--samples", "-k", help="Continuations sampled (K)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
) -> None:
    """K SketchRNN continuations of a partial sketch (the cached decoder, else a stand-in); print load_s, guide_s."""
    from autosketch.bench.sketchrnn import bench_sketchrnn

    print_result(bench_sketchrnn(category, samples), f"sketchrnn guide ({samples} continuations)", as_json)


@app.command("eval")
@reports_errors
def eval_command(
    cases_dir: Path = typer.Argument(..., help="A bench case folder, or a folder of them (see ../shared/bench)."),
    more_ablations: list[str] | None = typer.Argument(
        None, metavar="[NAME ...]", help="More set-up names after --ablation (--ablation full stage1-only ...)."
    ),
    out: Path = typer.Option(Path("eval-out"), "--out", "-o", help="Folder for results.json, results.md, sheet.png."),
    ablation: list[str] | None = typer.Option(
        None,
        "--ablation",
        help="Set-ups to run (default: full): full, stage1-only, no-consolidate, no-overlap, "
        "fixed-aug, random-init, diffsketcher-like. Several may follow one --ablation.",
    ),
    variants: bool = typer.Option(False, "--variants", help="Also run full on each style variant and check the style."),
    jobs: int = typer.Option(1, "--jobs", "-j", help="Runs in parallel (worker processes or Ray tasks)."),
    executor: str = executors.EXECUTOR,
    ray_address: str | None = executors.RAY_ADDRESS,
    gpus_per_task: float = executors.GPUS_PER_TASK,
    preset_name: str = typer.Option("default", "--preset", help="paper, default or fast."),
    seed: int = typer.Option(0, "--seed", help="The same seed for every run."),
    iterations: int | None = typer.Option(None, "--iterations", help="Stage-1 steps (overrides the preset)."),
    strokes: int | None = typer.Option(None, "--strokes", help="Strokes to optimise (overrides the preset)."),
    guide: str = typer.Option(
        "auto", "--guide", help="Guide of cases without guide.png: auto, doodle, clipart or controlnet."
    ),
    case_guides: bool = typer.Option(True, "--case-guides/--no-case-guides", help="Use each case's guide.png."),
    heldout_region: float | None = typer.Option(
        None,
        "--heldout-region",
        help="Each run's --region: the held-out strokes' box widened by this share of the canvas (e.g. 0.05).",
    ),
    candidates: int = typer.Option(
        1, "--candidates", help="Candidates per run: the best is scored, and each one's F1 recorded."
    ),
    critic: str = typer.Option(
        "analytic",
        "--critic",
        help="Critic of the set-ups with a style stage: analytic, openai:MODEL, gemini:MODEL or none.",
    ),
    clip_model: str | None = typer.Option(None, "--clip-model", help="CLIP folder/id for the CLIP score (optional)."),
    dino_model: str | None = typer.Option(
        None, "--dino-model", help="Dinov2 folder/id for DINO similarity (optional)."
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
) -> None:
    """Score completions of bench cases for each set-up; write results.json, results.md and sheet.png."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from autosketch.eval.ablations import check_ablations
    from autosketch.eval.harness import run_eval

    if more_ablations and not ablation:
        raise InputError(f"unexpected argument(s) {' '.join(more_ablations)}; set-up names follow --ablation")
    names = [n.strip() for v in (ablation or ["full"]) + (more_ablations or []) for n in v.split(",") if n.strip()]
    names = check_ablations(names)
    with Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[last]}"),
        TimeElapsedColumn(),
        disable=quiet,
        transient=False,
    ) as bar:
        task = bar.add_task("eval runs", total=None, last="")

        def on_progress(done: int, total: int, label: str, ok: bool) -> None:
            bar.update(task, completed=done, total=total, last=f"{label} {'ok' if ok else 'FAILED'}")

        results = run_eval(
            cases_dir,
            out,
            names,
            variants,
            jobs,
            preset_name,
            seed,
            critic=critic,
            guide=guide,
            case_guides=case_guides,
            iterations=iterations,
            strokes=strokes,
            heldout_region=heldout_region,
            candidates=candidates,
            clip_model=clip_model,
            dino_model=dino_model,
            executor=executor,
            ray_address=ray_address,
            gpus_per_task=gpus_per_task,
            on_progress=on_progress,
        )
    table = Table(title=f"autosketch eval: {len(results['cases'])} cases (mean over cases)")
    for heading in ("set-up", "ok", "F1", "chamfer", "redraw", "style dist", "new", "seconds"):
        table.add_column(heading)
    for name, entry in results["summary"]["setups"].items():
        means = [entry[m]["mean"] for m in ("f1", "chamfer", "redraw", "style_dist", "n_new", "seconds")]
        formats = ("{:.3f}", "{:.4f}", "{:.3f}", "{:.3f}", "{:.0f}", "{:.1f}")
        cells = ["–" if v is None else f.format(v) for f, v in zip(formats, means)]
        table.add_row(name, f"{entry['ok']}/{entry['runs']}", *cells)
    stdout.print(table)
    if results.get("variants"):
        overall = results["variants"]["pass_rates"]["overall"]
        stdout.print(f"style variants: {overall['passed']}/{overall['checked']} checks passed")
    for record in results["runs"]:
        if not record.get("ok"):
            typer.echo(f"failed: {record['case']}/{record['run']}: {one_line(record['error'])}", err=True)
    written = ["results.json", "results.md", "sheet.png"] + (["variants.png"] if results.get("variants") else [])
    stdout.print(
        f"{len(results['runs'])} runs in {results['wall_s']:.0f} s; wrote {', '.join(str(out / w) for w in written)}"
    )


@app.command("eval-seeds")
@reports_errors
def eval_seeds_command(
    results_files: list[Path] = typer.Argument(
        ..., metavar="RESULTS.json ...", help="results.json of autosketch eval --variants runs, one per --seed."
    ),
    out: Path | None = typer.Option(None, "--out", "-o", help="Also write the checks as JSON to this file."),
) -> None:
    """Style-variant checks on the means over several seeds' eval results (steadier than one seed)."""
    from autosketch.eval.harness import json_bytes
    from autosketch.eval.markdown import variant_table
    from autosketch.eval.seeds import load_results, variant_checks_over_seeds
    from autosketch.fileio import OutputWriter

    writer = OutputWriter(results_files)
    if out is not None:
        writer.check(out, what="--out")
    checks = variant_checks_over_seeds([load_results(path) for path in results_files])
    typer.echo(f"Style-variant checks on the means over seeds {', '.join(str(s) for s in checks['seeds'])}:")
    typer.echo("\n".join(variant_table(checks)))
    if out is not None:
        writer.write(out, json_bytes(checks), what="--out")
        typer.echo(f"wrote {out}")
