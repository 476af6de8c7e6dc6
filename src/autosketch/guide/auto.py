"""The auto guide: the best guide this machine and this prompt allow, chosen per request.

1. ControlNet, when a CUDA device and the ControlNet weights are on this machine (a local
   folder or the Hugging Face cache; nothing is downloaded).
2. Else the vlm guide, when a VLM is named (``vlm=``, ``--guide-vlm``, or a VLM critic:
   ``backends.BackendConfigs.build``); no tokens are spent unless one is. When it gives
   no usable strokes, 3 and 4 choose the offline guide that draws instead.
3. Else the sketchrnn guide, when the plan is the rest of a drawn X ("finish the bird",
   "complete the dog") and a SketchRNN decoder of X is in the cache folder
   (``autosketch data fetch sketchrnn``): it continues the user's own strokes.
   Else the doodle guide, when the prompt names one of its categories (word for word or
   by MiniLM similarity) and adds no new whole object: it completes what is drawn ("give
   the cat four legs", "add the right wing"), which only a fit to the strokes can do.
4. Else the clip-art guide, whose layout places new whole objects by the prompt's spatial
   words and sizes ("a tree left of the house"); when it finds no icon, the doodle guide
   draws the named category whole beside the drawing.

The report's ``guide`` says which (``backend``) and why (``why``).
"""

from __future__ import annotations

import importlib.util
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from autosketch.errors import NothingToDrawError, one_line
from autosketch.guide.base import Guide, GuideRequest, GuideResult
from autosketch.guide.matching import DEFAULT_THRESHOLD
from autosketch.guide.plan import MARKS, PART, REST, Plan
from autosketch.guide.prompt import parse_prompt

# What to try when no offline guide can draw the prompt.
NO_OFFLINE_GUIDE = (
    "fetch its category with `autosketch data fetch quickdraw --categories NAME`, give a guide image "
    "(the image guide, path=FILE), or use the controlnet guide with its weights"
)


def new_objects(prompt: str) -> list[str]:
    """The new whole objects the prompt adds ("a leafy tree" beside a drawn house, "a flag"
    on top of it), marks (``MARKS``: "the ground line") left out. The doodle guide
    completes what is drawn; a new object is the clip-art layout's to place, whether or
    not a doodle category names it (with no icon, the doodle draws its category whole)."""
    parsed = parse_prompt(prompt)
    objects = [(k, p.text) for k, p in enumerate(parsed.phrases)
               if p.new and p.part_of is None and p.head not in MARKS]  # fmt: skip
    # As the clip-art guide assumes: a prompt without a verb names what is drawn, its
    # scene subject (a definite anchor, else the first object).
    if parsed.verb is None and not parsed.drawn and len(objects) > 1:
        subject = parsed.scene_subject if parsed.scene_subject in dict(objects) else objects[0][0]
        objects = [(k, text) for k, text in objects if k != subject]
    return [text for _, text in objects]


def controlnet_unavailable(settings: Any) -> str | None:
    """Why the ControlNet guide of ``settings`` (a resolved ``ControlNetGuideConfig``)
    cannot run here without downloading anything, or None when it can."""
    if importlib.util.find_spec("diffusers") is None or importlib.util.find_spec("huggingface_hub") is None:
        return "diffusers is not installed"
    import torch

    device = settings.device or "cuda"
    if not device.startswith("cuda") or not torch.cuda.is_available():
        return "no CUDA device"
    missing = [s for s, index in ((settings.model, "model_index.json"), (settings.controlnet, "config.json"))
               if not _weights_here(s, index)]  # fmt: skip
    return f"the weights {', '.join(missing)} are not on this machine" if missing else None


def _weights_here(source: str, index_file: str) -> bool:
    """Whether ``source`` (a folder or a hub id) is a local folder or in the hub cache."""
    if Path(source).expanduser().is_dir():
        return (Path(source).expanduser() / index_file).is_file()
    from huggingface_hub import try_to_load_from_cache

    return isinstance(try_to_load_from_cache(source, index_file), str)


class AutoGuide:
    """Chooses ControlNet, a VLM, doodle or clip-art for each request (module docstring)."""

    name = "auto"

    def __init__(self, settings: Any) -> None:
        self.settings = settings
        self._guides: dict[str, Guide] = {}
        if settings.vlm is not None:  # a missing SDK or key is an error now, before any work
            self._guide("vlm")

    @property
    def config(self) -> dict[str, Any]:
        """The options, for the run report."""
        return self.settings.as_dict()

    def choose(self, prompt: str, plan: Plan | None = None) -> tuple[str, str]:
        """(guide name, why) for ``prompt`` and its ``plan``."""
        controlnet = self.settings.parts()[0]
        why_not = controlnet_unavailable(controlnet.resolved())
        if why_not is None:
            return "controlnet", "a CUDA device and the ControlNet weights are on this machine"
        if self.settings.vlm is not None:
            return "vlm", f"a VLM is named ({self.settings.vlm}); ControlNet: {why_not}"
        return self.choose_offline(prompt, f"; ControlNet: {why_not}", plan)

    def choose_offline(self, prompt: str, tail: str = "", plan: Plan | None = None) -> tuple[str, str]:
        """(sketchrnn, doodle or clipart, why) for ``prompt`` and its ``plan``; ``tail`` ends each why."""
        decoder = self._decoder_for(prompt, plan)
        if decoder is not None:
            return "sketchrnn", f"the prompt finishes a drawn {decoder} and a SketchRNN decoder of it is cached{tail}"
        objects = new_objects(prompt)
        adds_parts = any(p.part_of is not None for p in parse_prompt(prompt).phrases)
        drawable = self._drawable(prompt, objects) if objects and adds_parts else objects
        if drawable:  # decided without the text model
            where = "the clip-art layout places them"
            return "clipart", f"the prompt adds {', '.join(objects)}: {where}{tail}"
        if objects:  # none has an icon or a doodle: the parts are what it can draw
            tail = f"; no icon or doodle for {', '.join(objects)}{tail}"
        doodle: Any = self._guide("doodle")
        named = doodle.named_categories(prompt) or ([] if adds_parts else self._named(prompt))
        if named or adds_parts:
            what = f"a drawn {' or '.join(named[:3])}" if named else "the drawing"
            return "doodle", f"the prompt completes {what}{tail}"
        return "clipart", f"the prompt names no doodle category{tail}"

    def generate(self, request: GuideRequest) -> GuideResult:
        name, why = self.choose(request.prompt, request.plan)
        if name == "vlm":
            result = self._guide("vlm").generate(request)
            return GuideResult(result.image, {"why": why, **result.details}, result.plan)
        return self._offline(request, name, why)

    def generate_offline(self, request: GuideRequest) -> GuideResult:
        """The offline guide's result for ``request`` (doodle or clip-art, never ControlNet or a VLM)."""
        return self._offline(request, *self.choose_offline(request.prompt, plan=request.plan))

    def _offline(self, request: GuideRequest, name: str, why: str) -> GuideResult:
        """``name``'s result, the doodle guide's when clip-art finds no icon for a doodle category.
        Before the clip-art layout places the new objects, the parts the plan adds are drawn
        from the user's own strokes or as their shape (``doodle.draw_own``) where they can be."""
        own: dict[str, Any] = {}
        if name == "clipart" and request.plan is not None and request.input_mask.any():
            request, own = _parts_drawn(request)
        try:
            result = self._guide(name).generate(request)
        except NothingToDrawError as exc:
            if name == "sketchrnn":  # it cannot continue this drawing (a blank canvas): what would draw instead
                name, why = self.choose_offline(request.prompt)
                return self._offline(request, name, f"{why}; the sketchrnn guide could not: {one_line(exc)}")
            if name == "clipart" and self._named(request.prompt):
                why = f"{why}; no icon matched, so the doodle guide draws it"
                result = self._guide("doodle").generate(request)
                return GuideResult(result.image, {**result.details, "why": why}, result.plan)
            raise NothingToDrawError(
                f"no offline guide can draw {request.prompt!r}: it names no doodle category and no clip-art "
                f"icon; {NO_OFFLINE_GUIDE}"
            ) from exc
        return GuideResult(result.image, {**result.details, **own, "why": why}, result.plan)

    def _decoder_for(self, prompt: str, plan: Plan | None) -> str | None:
        """The category of a cached SketchRNN decoder the prompt finishes, when the plan is
        only the rest of a drawn thing ("finish the bird"), else None."""
        if plan is None or not plan.items or any(item.kind != REST for item in plan.items):
            return None
        from autosketch.data.sketchrnn import cached_decoders
        from autosketch.guide.sketchrnn import decoder_for

        return decoder_for(prompt, cached_decoders())

    def _drawable(self, prompt: str, objects: list[str]) -> list[str]:
        """The new objects of ``objects`` the clip-art guide finds an icon or a doodle for."""
        try:
            found, _, _ = self._guide("clipart").find_objects(prompt)  # type: ignore[attr-defined]
        except NothingToDrawError:
            return []
        return [o for o in objects if any(f["phrase"] == o for f in found)]

    def _named(self, prompt: str) -> list[str]:
        """The doodle categories the prompt names, word for word or by similarity."""
        ranked = self._guide("doodle").categories(prompt)  # type: ignore[attr-defined]
        return [name for name, similarity in ranked if similarity >= DEFAULT_THRESHOLD]

    def _guide(self, name: str) -> Guide:
        if name not in self._guides:
            if name == "vlm":
                from autosketch.guide.vlm import VLMGuide

                self._guides[name] = VLMGuide(self.settings.vlm_part(), self.generate_offline)
            elif name == "sketchrnn":
                from autosketch.guide.config import SketchRNNGuideConfig

                self._guides[name] = SketchRNNGuideConfig().build()
            else:
                parts = dict(zip(("controlnet", "doodle", "clipart"), self.settings.parts(), strict=True))
                self._guides[name] = parts[name].build()
        return self._guides[name]


def _parts_drawn(request: GuideRequest) -> tuple[GuideRequest, dict[str, Any]]:
    """``request`` with the plan's parts that ``doodle.draw_own`` draws drawn into its input
    (render and mask) and its plan, and the report's ``siblings`` and ``shapes`` (empty when
    it draws none)."""
    from autosketch.guide.clipart import estimate_line_width
    from autosketch.guide.doodle import draw_own

    assert request.plan is not None
    parts = replace(request.plan, items=tuple(i for i in request.plan.items if i.kind == PART))
    if not parts.items:
        return request, {}
    line_width = estimate_line_width(request.input_mask, request.input_render)
    drawn, layer, details = draw_own(parts, request.input_render, request.input_mask, line_width)
    if layer is None:
        return request, {}
    by_what = {i.what: i for i in drawn.items}
    plan = replace(
        request.plan, items=tuple(by_what.get(i.what, i) if i.kind == PART else i for i in request.plan.items)
    )
    render = np.minimum(request.input_render, layer).astype(np.float32)
    mask = request.input_mask | (layer.mean(axis=-1) < 1.0)
    return replace(request, input_render=render, input_mask=mask, plan=plan), {
        "siblings": details["siblings"],
        "shapes": details["shapes"],
    }
