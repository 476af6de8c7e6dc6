"""AutoSketch's one cache root: fetched doodles, decoders and text embeddings live under it.

``$AUTOSKETCH_CACHE`` when set, else the user cache folder (``platformdirs``:
``~/.cache/autosketch`` on Linux, honouring ``$XDG_CACHE_HOME``); each kind of data has a
folder of its own there (``quickdraw``, ``embeddings``...).
"""

from __future__ import annotations

import os
from pathlib import Path

from autosketch.errors import InputError

CACHE_ENV = "AUTOSKETCH_CACHE"


def cache_root() -> Path:
    """AutoSketch's cache folder: ``$AUTOSKETCH_CACHE``, else platformdirs' user cache folder."""
    override = os.environ.get(CACHE_ENV, "").strip()
    if override:
        return Path(override).expanduser()
    import platformdirs

    return Path(platformdirs.user_cache_dir("autosketch"))


def cache_folder(kind: str) -> Path:
    """The folder of one kind of cached data (``"quickdraw"``, ``"embeddings"``...) under ``cache_root()``."""
    return cache_root() / kind


def made_folder(folder: Path) -> Path:
    """``folder``, created with its parents if need be.

    Raises:
        InputError: it cannot be created (a read-only disk, a file in its place).
    """
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(
            f"cannot create the cache folder {folder}: {exc.strerror or exc} (set {CACHE_ENV} to use another)"
        ) from None
    return folder
