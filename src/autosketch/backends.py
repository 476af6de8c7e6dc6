"""Build a run's backends by name: the guide, the stage-1 fit loss and the critic.

``backend_configs("controlnet", "analytic", "pixel", variant="sd15", device="cuda")``
routes each option to every chosen backend that takes it (``device`` may serve the
guide and the loss alike); an option none of them takes is an error that lists what
each one takes. Every backend's options are validated by its own frozen config
(``guide.guide_config``, ``optimize.fit_losses.loss_config``, ``vlm.client.VLMClientConfig``).
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from autosketch.critic.registry import CriticChoice, choose_critic, critic_options
from autosketch.errors import InputError
from autosketch.guide import AutoGuideConfig, guide_config
from autosketch.guide.base import Guide
from autosketch.guide.plugins import guide_configs
from autosketch.optimize.fit_losses import LOSS_CONFIGS, loss_config
from autosketch.vlm.client import VLMClient

# The defaults: the guide chosen per machine and prompt (offline: doodle or clip-art), the
# pixel fit, the analytic critic.
DEFAULT_GUIDE, DEFAULT_LOSS, DEFAULT_CRITIC = "auto", "pixel", "analytic"


@dataclass(frozen=True, eq=False)
class Backends:
    """What ``BackendConfigs.build`` made.

    Attributes:
        guide: makes the guidance image.
        fit_loss: None for the embedded pixel fit, else a factory
            ``(maps, guide_image) -> loss_fn`` for stage 1.
        critic: the critic, its fallback and how it was chosen.
    """

    guide: Guide
    fit_loss: Callable[..., Any] | None
    critic: CriticChoice


@dataclass(frozen=True, eq=False)
class BackendConfigs:
    """A run's backends as validated settings, not built yet (``backend_configs``)."""

    guide: Any  # a guide config (guide.GUIDE_CONFIGS)
    loss: Any  # a fit-loss config (optimize.fit_losses.LOSS_CONFIGS)
    critic: str
    critic_options: dict[str, Any]

    def input_paths(self) -> tuple[Path, ...]:
        """Every file the backends will read (an output must never replace one)."""
        return tuple(Path(os.fspath(p)) for p in (*self.guide.input_paths(), *self.loss.input_paths()))

    def build(self) -> Backends:
        """Build the guide, the fit loss and the critic (model backends load here).

        Raises:
            BackendUnavailableError: a chosen backend's package cannot be imported.
        """
        critic = choose_critic(self.critic, **self.critic_options)
        return Backends(_with_critic_vlm(self.guide, critic).build(), self.loss.build(), critic)


def _with_critic_vlm(guide: Any, critic: CriticChoice) -> Any:
    """The auto guide's config with the chosen critic's VLM as its ``vlm`` when it names none
    (the user asked for that VLM already: its tokens are spent either way); else ``guide``."""
    model = critic.critic
    if not isinstance(guide, AutoGuideConfig) or guide.vlm is not None or not isinstance(model, VLMClient):
        return guide
    return dataclasses.replace(guide, vlm=model.name, vlm_base_url=model.base_url)


def _fields(config_class: type) -> tuple[str, ...]:
    return tuple(f.name for f in dataclasses.fields(config_class))


def _known(table: dict[str, type], name: str, what: str) -> type:
    if name not in table:
        raise InputError(f"unknown {what} {name!r}; choose one of: {', '.join(table)}")
    return table[name]


def backend_configs(
    guide: str = DEFAULT_GUIDE, critic: str = DEFAULT_CRITIC, loss: str = DEFAULT_LOSS, **options: Any
) -> BackendConfigs:
    """The named guide, fit loss and critic, each given the options it takes.

    Raises:
        InputError: an unknown name, an option no chosen backend takes, or a bad value
            (each backend's config says which).
    """
    guide_class = _known(guide_configs(), guide, "guide")
    loss_class = _known(LOSS_CONFIGS, loss, "loss")
    takes = {
        f"guide {guide!r}": set(_fields(guide_class)),
        f"loss {loss!r}": set(_fields(loss_class)),
        f"critic {critic!r}": set(critic_options(critic)),
    }
    unknown = sorted(set(options) - set().union(*takes.values()))
    if unknown:
        accepted = "; ".join(f"{who} takes {', '.join(sorted(names)) or 'none'}" for who, names in takes.items())
        raise InputError(f"no chosen backend takes the option {', '.join(unknown)} ({accepted})")

    def given(who: str) -> dict[str, Any]:
        return {k: v for k, v in options.items() if k in takes[who]}

    return BackendConfigs(
        guide_config(guide, **given(f"guide {guide!r}")),
        loss_config(loss, **given(f"loss {loss!r}")),
        critic,
        given(f"critic {critic!r}"),
    )
