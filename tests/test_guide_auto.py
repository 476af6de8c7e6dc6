"""The auto guide: ControlNet when it can run here, else doodle to complete, else clip-art."""

from __future__ import annotations

import numpy as np
import pytest

from autosketch.errors import InputError, NothingToDrawError
from autosketch.guide import guide_config
from autosketch.guide.auto import controlnet_unavailable, new_objects
from autosketch.guide.base import GuideRequest
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox

SIZE = 128


@pytest.fixture(scope="module")
def auto():
    return guide_config("auto").build()


def _request(prompt):
    strokes = [np.array([(30.0, 40.0), (90.0, 40.0), (90.0, 90.0), (30.0, 90.0), (30.0, 40.0)])]
    render = render_sketch(
        Sketch(ViewBox(0, 0, SIZE, SIZE), tuple(Stroke.from_polyline(s, width=2.0) for s in strokes)), SIZE
    )
    return GuideRequest(prompt, render, (1.0 - render.mean(axis=-1)) > 0.25)


@pytest.mark.parametrize(
    ("prompt", "chosen"),
    [
        ("give the cat four legs", "doodle"),  # parts of a drawn category
        ("finish drawing the bicycle", "doodle"),
        ("add the right wing and the antennae", "doodle"),  # parts of the drawing, no category named
        ("add a door and the ground line", "doodle"),  # a line is a mark, not an object
        ("add a leafy tree to the left of the house", "clipart"),  # a new whole object
        ("a house with a tree and the sun", "clipart"),
        ("a man walking a dog under a tree", "clipart"),
        ("add a flag on top of the house", "clipart"),  # new, though no doodle category names it
    ],
)
def test_without_cuda_it_completes_with_doodles_and_places_new_objects_with_clipart(auto, prompt, chosen):
    name, why = auto.choose(prompt)
    assert name == chosen and "; ControlNet: no CUDA device" in why


def test_parts_beside_a_new_thing_nothing_can_draw_go_to_the_doodle_guide():
    exact = guide_config("auto", semantic=False).build()  # no likeness: "zzzqs" names no icon
    name, why = exact.choose("the tree needs its leaves - draw the zzzqs too")
    assert name == "doodle" and "no icon or doodle for zzzqs" in why
    assert exact.choose("the tree needs its leaves - draw a sun too")[0] == "clipart"


def test_new_objects_are_whole_new_things_not_parts_marks_or_the_drawn_subject():
    assert new_objects("add a leafy tree to the left of the house") == ["leafy tree"]
    assert new_objects("add a flag on top of the house") == ["flag"]  # no doodle category: still new
    assert new_objects("give the cat four legs") == []
    assert new_objects("add a door and the ground line") == []
    assert new_objects("a house with a tree and the sun") == ["tree", "sun"]


def test_the_report_says_which_guide_and_why(auto):
    result = auto.generate(_request("a house with a tree and the sun"))
    assert result.details["backend"] == "clipart" and "the clip-art layout places them" in result.details["why"]
    result = auto.generate(_request("finish drawing the house"))
    assert result.details["backend"] == "doodle" and "completes a drawn house" in result.details["why"]


def test_a_prompt_no_offline_guide_can_draw_is_one_line_pointing_to_the_other_guides(auto):
    with pytest.raises(NothingToDrawError) as caught:
        auto.generate(_request("zxqv blorp"))
    message = str(caught.value)
    assert "no offline guide can draw" in message and "autosketch data fetch quickdraw" in message
    assert "controlnet" in message and "\n" not in message


def test_controlnet_is_chosen_only_with_cuda_and_its_weights_on_this_machine(tmp_path, monkeypatch):
    import torch

    model, controlnet = tmp_path / "sd", tmp_path / "cn"
    model.mkdir(), controlnet.mkdir()
    settings = guide_config("auto", variant="sd15", model=str(model), controlnet=str(controlnet))
    cn = settings.parts()[0].resolved()
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    assert controlnet_unavailable(cn) == "no CUDA device"
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)  # the decision only: no GPU here
    assert "are not on this machine" in controlnet_unavailable(cn)  # folders without weights
    (model / "model_index.json").write_text("{}")
    (controlnet / "config.json").write_text("{}")
    assert controlnet_unavailable(cn) is None
    assert settings.build().choose("a cat")[0] == "controlnet"
    hub = guide_config("auto", variant="sd15", model="nobody/not-cached-model").parts()[0].resolved()
    assert "nobody/not-cached-model" in controlnet_unavailable(hub)
    assert settings.parts()[0].local_files_only is True  # auto never downloads


def test_bad_auto_options_are_named():
    with pytest.raises(InputError, match="variant"):
        guide_config("auto", variant="sd3")
    with pytest.raises(InputError, match="steps"):
        guide_config("auto", steps=3)
