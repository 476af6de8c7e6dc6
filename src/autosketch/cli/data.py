"""``autosketch data fetch`` and ``data list``: the data sets the offline guides use, in the user cache."""

from __future__ import annotations

import typer

from autosketch.cli.app import app, reports_errors
from autosketch.data.cache import CACHE_ENV
from autosketch.data.quickdraw import BASE_URL, CREDIT
from autosketch.errors import InputError, one_line

data_app = typer.Typer(
    help=f"Data sets for the offline guides, kept in the user cache (or ${CACHE_ENV}).", no_args_is_help=True
)
app.add_typer(data_app, name="data")

DATASETS = ("quickdraw",)


def _dataset(name: str) -> str:
    if name.strip().lower() not in DATASETS:
        raise InputError(f"unknown data set {one_line(repr(name))}; the one there is: {', '.join(DATASETS)}")
    return name.strip().lower()


@data_app.command("fetch")
@reports_errors
def fetch_command(
    dataset: str = typer.Argument(..., help="The data set: quickdraw (Google's Quick, Draw! doodles, CC BY 4.0)."),
    categories: str = typer.Option(
        ..., "--categories", "-c", help="Comma-separated categories: cat,tree,'The Eiffel Tower' (345 in all)."
    ),
    per_category: int | None = typer.Option(
        None, "--per-category", "-n", help="Only the first N drawings of each category (default: the whole file)."
    ),
    base_url: str = typer.Option(BASE_URL, "--base-url", help="Where the <category>.ndjson files are (a mirror)."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar and no summary."),
) -> None:
    """Download categories into the cache; an interrupted download resumes when run again."""
    from autosketch.data.download import fetch_categories
    from autosketch.data.quickdraw import quickdraw_folder

    _dataset(dataset)
    if per_category is not None and per_category < 1:
        raise InputError(f"--per-category must be >= 1, got {per_category}")
    names = [name for name in categories.split(",") if name.strip()]
    if not names:
        raise InputError("--categories names no category (give them comma-separated: cat,tree)")
    fetched = fetch_categories(names, per_category, base_url=base_url, progress=not quiet)
    if quiet:
        return
    for item in fetched:
        extent = "the whole file" if item.whole else f"the first {item.drawings:,}"
        typer.echo(f"{item.category}: {item.drawings:,} drawings ({extent}), {item.size / 1e6:,.1f} MB, {item.status}")
    typer.echo(f"cached in {quickdraw_folder()} ({CREDIT})")


@data_app.command("list")
@reports_errors
def list_command(
    dataset: str = typer.Argument(..., help="The data set: quickdraw."),
    every: bool = typer.Option(False, "--all", help="Every category, not only the cached ones."),
) -> None:
    """The cached categories and their drawings (with --all, every category)."""
    from autosketch.data.categories import CATEGORIES
    from autosketch.data.quickdraw import cached_categories, quickdraw_folder

    _dataset(dataset)
    cached = cached_categories()
    for name in CATEGORIES if every else list(cached):
        item = cached.get(name)
        if item is None:
            typer.echo(name)
        else:
            extent = "whole file" if item.whole else "first lines"
            typer.echo(f"{name}: {item.drawings:,} drawings ({extent}, {item.size / 1e6:,.1f} MB)")
    typer.echo(f"{len(cached)} of {len(CATEGORIES)} categories cached in {quickdraw_folder()}", err=True)
