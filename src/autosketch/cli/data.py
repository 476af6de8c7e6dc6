"""``autosketch data fetch`` and ``data list``: the data sets the offline guides use, in the user cache."""

from __future__ import annotations

import typer

from autosketch.cli.app import app, reports_errors
from autosketch.data.cache import CACHE_ENV
from autosketch.data.quickdraw import BASE_URL, CREDIT
from autosketch.data.sketchrnn import CREDIT as DECODER_CREDIT
from autosketch.data.sketchrnn import DECODER_URL
from autosketch.errors import InputError, one_line

data_app = typer.Typer(
    help=f"Data sets for the offline guides (doodles, SketchRNN decoders), kept in the user cache (or ${CACHE_ENV}).",
    no_args_is_help=True,
)
app.add_typer(data_app, name="data")

# quickdraw: Google's Quick, Draw! doodles (the doodle guide); sketchrnn: Magenta's
# SketchRNN decoders (the sketchrnn guide).
DATASETS = ("quickdraw", "sketchrnn")


def _dataset(name: str) -> str:
    if name.strip().lower() not in DATASETS:
        raise InputError(f"unknown data set {one_line(repr(name))}; the ones there are: {', '.join(DATASETS)}")
    return name.strip().lower()


@data_app.command("fetch")
@reports_errors
def fetch_command(
    dataset: str = typer.Argument(
        ...,
        help="The data set: quickdraw (Google's Quick, Draw! doodles, CC BY 4.0) or sketchrnn (Magenta's "
        "SketchRNN decoders, Apache-2.0, about 9 MB each).",
    ),
    categories: str = typer.Option(
        ..., "--categories", "-c", help="Comma-separated categories: cat,tree,'The Eiffel Tower' (345 in all)."
    ),
    per_category: int | None = typer.Option(
        None, "--per-category", "-n", help="Only the first N drawings of each category (default: the whole file)."
    ),
    base_url: str | None = typer.Option(
        None,
        "--base-url",
        help=f"Where the <category>.ndjson (or .gen.json) files are, a mirror (default: {BASE_URL}, or {DECODER_URL}).",
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar and no summary."),
) -> None:
    """Download categories into the cache; an interrupted download resumes when run again."""
    from autosketch.data.download import fetch_categories
    from autosketch.data.quickdraw import quickdraw_folder

    which = _dataset(dataset)
    if per_category is not None and per_category < 1:
        raise InputError(f"--per-category must be >= 1, got {per_category}")
    names = [name for name in categories.split(",") if name.strip()]
    if not names:
        raise InputError("--categories names no category (give them comma-separated: cat,tree)")
    if which == "sketchrnn":
        _fetch_decoders(names, per_category, base_url or DECODER_URL, quiet)
        return
    fetched = fetch_categories(names, per_category, base_url=base_url or BASE_URL, progress=not quiet)
    if quiet:
        return
    for item in fetched:
        extent = "the whole file" if item.whole else f"the first {item.drawings:,}"
        typer.echo(f"{item.category}: {item.drawings:,} drawings ({extent}), {item.size / 1e6:,.1f} MB, {item.status}")
    typer.echo(f"cached in {quickdraw_folder()} ({CREDIT})")


def _fetch_decoders(names: list[str], per_category: int | None, base_url: str, quiet: bool) -> None:
    from autosketch.data.sketchrnn import fetch_decoders, sketchrnn_folder

    if per_category is not None:
        raise InputError("--per-category is for quickdraw; a SketchRNN decoder is one file per category")
    fetched = fetch_decoders(names, base_url=base_url)
    if quiet:
        return
    for item in fetched:
        typer.echo(f"{item.category}: {item.size / 1e6:,.1f} MB, {item.status}")
    typer.echo(f"cached in {sketchrnn_folder()} ({DECODER_CREDIT})")


@data_app.command("list")
@reports_errors
def list_command(
    dataset: str = typer.Argument(..., help="The data set: quickdraw or sketchrnn."),
    every: bool = typer.Option(False, "--all", help="Every category, not only the cached ones."),
) -> None:
    """The cached categories and their drawings (with --all, every category)."""
    from autosketch.data.categories import CATEGORIES
    from autosketch.data.quickdraw import cached_categories, quickdraw_folder

    if _dataset(dataset) == "sketchrnn":
        from autosketch.data.sketchrnn import cached_decoders, sketchrnn_folder

        decoders = cached_decoders()
        for name, path in decoders.items():
            typer.echo(f"{name}: {path.name}, {path.stat().st_size / 1e6:,.1f} MB")
        typer.echo(f"{len(decoders)} decoders in {sketchrnn_folder()}", err=True)
        return
    cached = cached_categories()
    for name in CATEGORIES if every else list(cached):
        item = cached.get(name)
        if item is None:
            typer.echo(name)
        else:
            extent = "whole file" if item.whole else "first lines"
            typer.echo(f"{name}: {item.drawings:,} drawings ({extent}, {item.size / 1e6:,.1f} MB)")
    typer.echo(f"{len(cached)} of {len(CATEGORIES)} categories cached in {quickdraw_folder()}", err=True)
