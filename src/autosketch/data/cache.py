"""AutoSketch's one cache root: fetched doodles, decoders and text embeddings live under it.

``$AUTOSKETCH_CACHE`` when set, else the user cache folder (``platformdirs``:
``~/.cache/autosketch`` on Linux, honouring ``$XDG_CACHE_HOME``); each kind of data has a
folder of its own there (``quickdraw``, ``embeddings``...).
"""

from __future__ import annotations

import os
from pathlib import Path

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
