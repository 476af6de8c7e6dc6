"""Guides of other packages: each entry point of the ``autosketch.guides`` group names a guide
config class (a frozen ``options.BackendConfig`` dataclass with ``name`` and ``build()``, as
the guides of ``guide.config``), and ``guide_configs()`` (the built-in ``GUIDE_CONFIGS`` and
these) has it under that name, so ``--guide NAME`` and ``guide_config(NAME)`` choose it
like any other. Plugins are loaded the first time a guide is chosen by name, not when
``autosketch.guide`` is imported (a plugin imports it).

A package declares one in its metadata::

    [project.entry-points."autosketch.guides"]
    crayon = "crayon_guide:CrayonGuideConfig"
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from importlib.metadata import entry_points

from autosketch.errors import InputError

PLUGIN_GROUP = "autosketch.guides"


def plugin_guides(built_in: Mapping[str, type]) -> dict[str, type]:
    """The guide config classes installed packages declare, by name.

    Raises:
        InputError: a plugin takes the name of a built-in guide.
        ImportError: a plugin's module cannot be imported (its own error, as it is).
    """
    found: dict[str, type] = {}
    for point in entry_points(group=PLUGIN_GROUP):
        if point.name in built_in:
            raise InputError(
                f"the package of entry point {point.value!r} ({PLUGIN_GROUP}) names its guide {point.name!r}, "
                "a built-in guide's name; rename it"
            )
        found[point.name] = point.load()
    return found


@functools.cache
def guide_configs() -> dict[str, type]:
    """Every guide config class by name: ``guide.config.GUIDE_CONFIGS`` and the plugins'."""
    from autosketch.guide.config import GUIDE_CONFIGS

    return {**GUIDE_CONFIGS, **plugin_guides(GUIDE_CONFIGS)}
