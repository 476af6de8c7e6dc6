"""Bench case folders: find them under a directory and check what each one holds.

A case folder (the format of ``../shared/bench/cases``) has

- ``partial.svg``: the input sketch (required);
- ``meta.json``: a JSON object with a non-empty ``prompt`` string (required);
- ``heldout.svg``: the strokes removed from the original (optional; without it there
  are no F1, chamfer or redraw numbers, only input preservation and style);
- ``full.svg``: the original sketch (optional; the DINO similarity compares to it);
- ``guide.png``: an oracle guidance image (optional; used through ``--guide image``);
- ``variants/partial_{thick,thin,faint,jittery,straight,curvy}.svg`` (optional).

Only the presence of files is checked here; the SVG files are read (and may fail) in
the run of each case, so that one broken case is reported while the others go on.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from autosketch.errors import InputError
from autosketch.jsontext import read_json

# The style variants of a case, in report order.
VARIANT_NAMES = ("thick", "thin", "faint", "jittery", "straight", "curvy")
# meta.json larger than this is not a case's metadata; refuse before reading it.
MAX_META_BYTES = 1024 * 1024


@dataclass(frozen=True)
class Case:
    """One completion task on disk (paths are absolute; missing optional files are None).

    Attributes:
        id: the folder's name.
        folder: the case folder.
        prompt: the prompt from ``meta.json`` (empty when ``problem`` is set).
        partial: ``partial.svg``.
        heldout, full, guide: ``heldout.svg``, ``full.svg``, ``guide.png`` or None.
        variants: variant name -> SVG path, for the variants present, in VARIANT_NAMES order.
        problem: why the case cannot run (missing file, bad meta.json), or None.
    """

    id: str
    folder: Path
    prompt: str
    partial: Path
    heldout: Path | None = None
    full: Path | None = None
    guide: Path | None = None
    variants: dict[str, Path] = field(default_factory=dict)
    problem: str | None = None

    def files(self) -> list[Path]:
        """Every file of the case that a run reads (never to be written)."""
        named = [self.folder / "meta.json", self.partial, self.heldout, self.full, self.guide, *self.variants.values()]
        return [path for path in named if path is not None]

    def as_dict(self) -> dict:
        """JSON-ready description (paths as strings)."""
        return {
            "id": self.id,
            "folder": str(self.folder),
            "prompt": self.prompt,
            "heldout": self.heldout is not None,
            "full": self.full is not None,
            "guide": str(self.guide) if self.guide else None,
            "variants": list(self.variants),
            "problem": self.problem,
        }


def _optional(folder: Path, name: str) -> Path | None:
    path = folder / name
    return path if path.is_file() else None


def read_prompt(meta_path: Path) -> str:
    """The ``prompt`` of a case's ``meta.json``.

    Raises:
        InputError: the file is missing, too large, not JSON, or has no non-empty prompt.
    """
    if not meta_path.is_file():
        raise InputError(f"{meta_path} is missing (a case needs meta.json with a 'prompt')")
    size = meta_path.stat().st_size
    if size > MAX_META_BYTES:
        raise InputError(f"{meta_path} has {size} bytes; a case's meta.json must be under {MAX_META_BYTES}")
    try:
        text = meta_path.read_bytes()
    except OSError as exc:
        raise InputError(f"{meta_path} cannot be read: {exc.strerror or exc}") from exc
    meta = read_json(text, str(meta_path))
    prompt = meta.get("prompt") if isinstance(meta, dict) else None
    if not isinstance(prompt, str) or not prompt.strip():
        raise InputError(f"{meta_path} has no non-empty 'prompt' string")
    return prompt.strip()


def load_case(folder: str | os.PathLike) -> Case:
    """The case in ``folder``; a case that cannot run has ``problem`` set (never raises)."""
    folder = Path(folder).resolve()
    partial = folder / "partial.svg"
    variants = {name: path for name in VARIANT_NAMES if (path := folder / "variants" / f"partial_{name}.svg").is_file()}
    problem = None
    prompt = ""
    if not partial.is_file():
        problem = f"{partial} is missing"
    else:
        try:
            prompt = read_prompt(folder / "meta.json")
        except InputError as exc:
            problem = str(exc)
    return Case(
        id=folder.name,
        folder=folder,
        prompt=prompt,
        partial=partial,
        heldout=_optional(folder, "heldout.svg"),
        full=_optional(folder, "full.svg"),
        guide=_optional(folder, "guide.png"),
        variants=variants,
        problem=problem,
    )


def _looks_like_case(folder: Path) -> bool:
    return (folder / "partial.svg").is_file() or (folder / "meta.json").is_file()


def discover_cases(cases_dir: str | os.PathLike) -> list[Case]:
    """Every case under ``cases_dir``, sorted by id.

    ``cases_dir`` is either one case folder or a folder of case folders (its direct
    sub-folders holding ``partial.svg`` or ``meta.json``; others are ignored).

    Raises:
        InputError: ``cases_dir`` is not a folder or holds no case.
    """
    root = Path(cases_dir)
    if not root.is_dir():
        raise InputError(f"cases folder {root} does not exist or is not a folder")
    if _looks_like_case(root):
        return [load_case(root)]
    folders = sorted(p for p in root.iterdir() if p.is_dir() and _looks_like_case(p))
    if not folders:
        raise InputError(
            f"{root} holds no case: expected sub-folders with partial.svg and meta.json (see ../shared/bench/README.md)"
        )
    return [load_case(p) for p in folders]
