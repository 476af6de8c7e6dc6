"""Data sets the offline guides draw on, fetched into the user cache (``autosketch data fetch``).

``quickdraw``: Google's Quick, Draw! doodles (CC BY 4.0), one file per category.
"""

from autosketch.data.categories import CATEGORIES
from autosketch.data.quickdraw import (
    BASE_URL,
    CACHE_ENV,
    Drawing,
    Fetched,
    cache_root,
    cached_categories,
    category_name,
    category_url,
    excluded_key_ids,
    fetch_categories,
    load_category,
    quickdraw_folder,
)

__all__ = [
    "BASE_URL",
    "CACHE_ENV",
    "CATEGORIES",
    "Drawing",
    "Fetched",
    "cache_root",
    "cached_categories",
    "category_name",
    "category_url",
    "excluded_key_ids",
    "fetch_categories",
    "load_category",
    "quickdraw_folder",
]
