"""Data sets the offline guides draw on, fetched into the user cache (``autosketch data fetch``).

``quickdraw``: Google's Quick, Draw! doodles (CC BY 4.0), one file per category, cached
under the one cache root (``cache``), fetched by ``download``, each line read by ``ndjson``.
"""

from autosketch.data.cache import CACHE_ENV, cache_folder, cache_root
from autosketch.data.categories import CATEGORIES
from autosketch.data.download import fetch_categories
from autosketch.data.ndjson import Drawing, parse_drawing
from autosketch.data.quickdraw import (
    BASE_URL,
    Fetched,
    cached_categories,
    category_name,
    category_url,
    excluded_key_ids,
    load_category,
    quickdraw_folder,
)

__all__ = [
    "BASE_URL",
    "CACHE_ENV",
    "CATEGORIES",
    "Drawing",
    "Fetched",
    "cache_folder",
    "cache_root",
    "cached_categories",
    "category_name",
    "category_url",
    "excluded_key_ids",
    "fetch_categories",
    "load_category",
    "parse_drawing",
    "quickdraw_folder",
]
