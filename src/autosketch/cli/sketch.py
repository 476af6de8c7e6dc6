"""``autosketch render``, ``style`` and ``complete``: the commands on one sketch."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import typer
from rich.table import Table

from autosketch.cli.app import BACKEND_FLAGS, app, reports_errors, stdout, stop_bar, with_flags
from autosketch.cli.options import with_options
from autosketch.errors import AutosketchError, InputError
from autosketch.pipeline.options import BACKEND, BACKEND_OPTION, KNOB, PRESET, RUN


@app.command()
@reports_errors
def render(
    svg: Path = typer.Argument(..., help="SVG file to render."),
    output: Path = typer.Option(..., "--output", "-o", help="PNG file to write."),
    size: int = typer.Option(512, "--size", help="Pixels along the longer side."),
    highlight_generated: bool = typer.Option(
        False, "--highlight-generated", help="Draw generated strokes in red, to tell them apart."
    ),
) -> None:
    """Render an SVG sketch to PNG (strokes and fills; text and images are not drawn)."""
    from autosketch.fileio import OutputWriter
    from autosketch.raster.canvas import CanvasTransform
    from autosketch.raster.preview import HIGHLIGHT, encode_png, render_sketch
    from autosketch.svg import read_svg

    writer = OutputWriter([svg])
    writer.check(output, suffix=".png")
    sketch = read_svg(svg)
    CanvasTransform.fit(sketch.viewbox, size)  # the size is checked before any drawing
    image = render_sketch(sketch, size, generated_color=HIGHLIGHT if highlight_generated else None)
    writer.write(output, encode_png(image))
    stdout.print(f"wrote {output} ({image.shape[1]}x{image.shape[0]}, {len(sketch.strokes)} strokes)")


STYLE_SETS = ("input", "generated", "all")


@app.command()
@reports_errors
def style(
    svg: Path = typer.Argument(..., help="SVG file to measure."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
    which: str | None = typer.Option(
        None, "--which", help="Strokes to measure: input, generated or all (default: input, and generated if any)."
    ),
) -> None:
    """Measure the style of a sketch's strokes; compare the new strokes with the input's."""
    from autosketch.style import StyleProfile, compare_profiles, describe_profile
    from autosketch.svg import read_svg

    if which is not None and which not in STYLE_SETS:
        raise InputError(f"unknown --which {which!r}; choose {', '.join(STYLE_SETS)}")
    sketch = read_svg(svg).on_canvas()  # what complete measures: the strokes' parts on the canvas
    sets = {"input": sketch.input_strokes, "generated": sketch.generated_strokes, "all": sketch.strokes}
    names = [which] if which is not None else ["input", "generated"] if sketch.generated_strokes else ["input"]
    profiles = {}
    for name in names:
        if not sets[name]:
            raise InputError(f"{svg} has no {name} strokes on its canvas to measure")
        profiles[name] = StyleProfile.measure(sets[name], sketch.viewbox)
    summaries = {name: profile.summary() for name, profile in profiles.items()}
    differences = compare_profiles(profiles["input"], profiles["generated"]) if len(profiles) == 2 else []
    first = names[0]
    result: dict = {**summaries, "differences": [d.as_dict() for d in differences]}
    result["description"] = describe_profile(profiles[first])
    if len(profiles) == 2:
        result["generated_description"] = describe_profile(profiles["generated"])
    if as_json:
        typer.echo(json.dumps(result))
        return

    table = Table(title=f"style of {svg.name}")
    table.add_column("property")
    for name in names:
        table.add_column(f"{name} ({summaries[name]['stroke_count']} strokes)", justify="right")
    for key, value in summaries[first].items():
        cells = [value] + [summaries[name][key] for name in names[1:]]
        table.add_row(key, *(_style_cell(v) for v in cells))
    stdout.print(table)
    stdout.print(f"{first}: {result['description']}", markup=False, highlight=False)
    if len(profiles) == 2:
        stdout.print(f"generated: {result['generated_description']}", markup=False, highlight=False)
        significant = [d for d in differences if d.significant]
        stdout.print("differences:" if significant else "no significant differences", highlight=False)
        for difference in significant:
            line = f"  - {difference.description} (severity {difference.severity:.2f})"
            stdout.print(line, markup=False, highlight=False)


def _style_cell(value: object) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(f"{v:.3g}" for v in value) + "]"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


@app.command()
@reports_errors
@with_options(BACKEND, BACKEND_OPTION, PRESET, KNOB, RUN)
def complete(
    svg: Path | None = typer.Argument(
        None, help="The partial sketch (SVG); one that draws nothing is a blank canvas. Leave out with --blank."
    ),
    prompt: str = typer.Option(..., "--prompt", "-p", help="What the completed sketch should show."),
    output: Path = typer.Option(..., "--output", "-o", help="SVG file to write (never the input)."),
    region_mask: Path | None = typer.Option(
        None, "--region-mask", help="Where the new strokes go: a mask image over the viewBox (white: inside)."
    ),
    blank: str | None = typer.Option(
        None, "--blank", help="Draw on a blank canvas of WxH px (e.g. 512x512) instead of an SVG: text to sketch."
    ),
    save_progress: Path | None = typer.Option(None, "--save-progress", help="Folder for SVG frames and progress.gif."),
    report: Path | None = typer.Option(None, "--report", help="Write the run report (JSON) here."),
    preview: Path | None = typer.Option(None, "--preview", help="Also write a PNG of the result (new strokes in red)."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
    options: dict[str, Any] | None = None,
) -> None:
    """Complete a partial sketch: add strokes that draw what the prompt asks for."""
    from rich.progress import BarColumn, Progress, TaskID, TextColumn, TimeElapsedColumn

    from autosketch.completion import PREVIEW_SIZE
    from autosketch.fileio import OutputWriter
    from autosketch.pipeline import SketchPipeline, check_inputs, check_prompt
    from autosketch.pipeline.options import read_options
    from autosketch.progress import ProgressRecorder
    from autosketch.raster.preview import HIGHLIGHT, encode_png, render_sketch
    from autosketch.region import Region
    from autosketch.svg import blank_svg, read_svg, svg_bytes

    given = dict(options or {})
    check_prompt(prompt)
    if svg is None and blank is None:
        raise InputError("give the sketch to complete (IN.svg), or --blank WxH for a blank canvas")
    if svg is not None and blank is not None:
        raise InputError("give the sketch to complete (IN.svg) or --blank WxH, not both")
    if blank is not None:
        canvas_size(blank)  # a bad size fails before any work
    if given.get("region") is not None and region_mask is not None:
        raise InputError("give --region or --region-mask, not both")
    if region_mask is not None:
        given["region"] = region_mask
    try:
        chosen = read_options(given)
    except AutosketchError as exc:
        raise type(exc)(with_flags(str(exc), BACKEND_FLAGS)) from exc
    candidates, style_words = chosen.run.get("candidates", 1), chosen.run.get("style")
    region = Region.parse(chosen.run.get("region"))
    backends, config = chosen.backends, chosen.config
    inputs = [*([svg] if svg is not None else []), *backends.input_paths(), *([region_mask] if region_mask else [])]
    writer = OutputWriter(inputs)
    writer.check(output, suffix=".svg", what="--output")
    alternative_paths = [candidate_path(output, rank) for rank in range(2, candidates + 1)]
    for path in alternative_paths:
        writer.check(path, suffix=".svg", what=f"candidate output {path}")
    for extra, suffix, what in ((report, ".json", "--report"), (preview, ".png", "--preview")):
        if extra is not None:
            writer.check(extra, suffix=suffix, what=what)
    sketch = read_svg(svg, blank_ok=True) if svg is not None else blank_svg(*canvas_size(blank))
    check_inputs(sketch, prompt, config.canvas_size, style_words)  # before any model is built
    pipeline = SketchPipeline.from_configs(backends, config)
    recorder = ProgressRecorder(save_progress, writer) if save_progress is not None else None

    bar = Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        TextColumn("{task.completed}/{task.total}"),
        TextColumn("{task.fields[loss]}"),
        TimeElapsedColumn(),
        disable=quiet,
        transient=False,
    )
    tasks: dict[str, TaskID] = {}

    def on_event(event) -> None:
        if not bar.live.is_started:  # shown from the first event: an error before it prints its line alone
            bar.start()
        if event.stage not in tasks:
            label = {"guide": "guidance image", "stage1": "stage 1: strokes", "stage2": "stage 2: style"}.get(
                event.stage, event.stage
            )
            tasks[event.stage] = bar.add_task(label, total=event.total, loss="")
        loss = f"loss {event.loss:.4f}" if event.loss is not None else ""
        bar.update(tasks[event.stage], completed=event.step, loss=loss)
        if recorder is not None and event.preview is not None:
            recorder.add(event.step, event.preview, event.stage)

    try:
        result = pipeline(sketch, prompt, on_event=on_event, region=region, candidates=candidates, style=style_words)
    finally:
        stop_bar(bar)

    writer.write(output, svg_bytes(result.sketch))
    written = [str(output)]
    for path, alternative in zip(alternative_paths, result.alternatives):
        writer.write(path, svg_bytes(alternative.sketch), what=f"candidate output {path}")
        written.append(str(path))
    if recorder is not None:
        gif = recorder.finish()
        written.append(str(gif or save_progress))
    if preview is not None:
        image = render_sketch(result.sketch, PREVIEW_SIZE, generated_color=HIGHLIGHT)
        writer.write(preview, encode_png(image), what="--preview")
        written.append(str(preview))
    if report is not None:
        run_report = result.report.replace(outputs=written)
        writer.write(report, json.dumps(run_report.as_dict(), indent=1).encode("utf-8"), what="--report")
        written.append(str(report))
    kept = len(result.sketch.generated_strokes) - len(sketch.generated_strokes)
    guide_facts = result.report.guide
    used = f"the {guide_facts.get('backend', guide_facts['name'])} guide"
    if guide_facts.get("why"):
        used += f" ({guide_facts['why']})"
    seconds = result.report.timings_s["total"]
    if result.report.candidates:
        best = result.report.candidates[0]
        used += f", the best of {candidates} candidates (seed {best['seed']}, score {best['score']:.3f})"
    if result.report.plan is not None:
        from autosketch.guide.plan import plan_lines

        for line in plan_lines(result.report.plan):
            stdout.print(f"plan: {line}", markup=False, highlight=False)
    if guide_facts.get("fallback"):
        stdout.print(f"note: {guide_facts['fallback']}", markup=False, highlight=False)
    stdout.print(f"added {kept} strokes in {seconds:.1f} s with {used}; wrote {', '.join(written)}")


def canvas_size(text: str | None) -> tuple[float, float]:
    """``--blank``'s "WxH" (px) as (width, height).

    Raises:
        InputError: it is not two numbers joined by x, or a side is out of range.
    """
    import re

    from autosketch.limits import MAX_RENDER_SIZE

    found = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*[xX×]\s*(\d+(?:\.\d+)?)\s*", text or "")
    if found is None:
        raise InputError(f"--blank takes WIDTHxHEIGHT in px, e.g. 512x512; got {text!r}")
    width, height = float(found.group(1)), float(found.group(2))
    for side, value in (("width", width), ("height", height)):
        if not 1 <= value <= MAX_RENDER_SIZE:
            raise InputError(f"--blank's {side} must be between 1 and {MAX_RENDER_SIZE} px, got {value:g}")
    return width, height


def candidate_path(output: Path, rank: int) -> Path:
    """Where candidate ``rank`` (2 = the second best) of ``--candidates`` goes: OUT.svg -> OUT.2.svg."""
    return output.with_suffix(f".{rank}{output.suffix}")


@app.command()
@reports_errors
def restyle(
    svg: Path = typer.Argument(..., help="An earlier output of complete, after you edited your own strokes."),
    output: Path = typer.Option(..., "--output", "-o", help="SVG file to write (never the input)."),
    prompt: str = typer.Option("", "--prompt", "-p", help="What the sketch shows (context for a VLM critic)."),
    critic: str = typer.Option("analytic", "--critic", help="analytic (offline), openai:MODEL, gemini:MODEL or auto."),
    critic_base_url: str | None = typer.Option(None, "--critic-base-url", help="OpenAI-compatible server URL."),
    style_rounds: int | None = typer.Option(None, "--style-rounds", help="Most stage-2 rounds (default 3)."),
    report: Path | None = typer.Option(None, "--report", help="Write what changed (JSON) here."),
) -> None:
    """Restyle the generated strokes to your edited ones (stage 2 alone; their shapes stay)."""
    from autosketch.fileio import OutputWriter
    from autosketch.restyle import restyle as run_restyle

    writer = OutputWriter([svg])
    writer.check(output, suffix=".svg", what="--output")
    if report is not None:
        writer.check(report, suffix=".json", what="--report")
    options = {"base_url": critic_base_url} if critic_base_url is not None else {}
    done = run_restyle(svg, prompt, critic=critic, style_rounds=style_rounds, **options)
    writer.write(output, done.svg_bytes())
    written = [str(output)]
    if report is not None:
        writer.write(report, json.dumps(done.report, indent=1).encode("utf-8"), what="--report")
        written.append(str(report))
    facts = done.report
    stdout.print(
        f"restyled {facts['strokes']} strokes (width {facts['width_before']:g} -> {facts['width_after']:g}, "
        f"yours {facts['input_width']:g}) in {facts['seconds']:.1f} s; wrote {', '.join(written)}"
    )
