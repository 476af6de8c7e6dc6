"""The plan between the prompt and the guide: items, boxes from the drawing's geometry,
counts, what is dropped and why, the region override, and the guide keeping to it."""

from __future__ import annotations

import json

import numpy as np
import pytest

from autosketch.guide import guide_config
from autosketch.guide.base import GuideRequest
from autosketch.guide.plan import MARK, OBJECT, PART, REST, Plan, PlanItem, make_plan, plan_lines
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox

SIZE = 256
# The drawing of most tests: ink filling the box x 80..150, y 100..160 (70 × 60 px).
X0, Y0, X1, Y1 = 80, 100, 150, 160


def _ink() -> np.ndarray:
    ink = np.zeros((SIZE, SIZE), bool)
    ink[Y0:Y1, X0:X1] = True
    return ink


def _items(prompt: str) -> dict[str, PlanItem]:
    return {item.what: item for item in make_plan(prompt, _ink()).items}


def test_parts_go_where_they_sit_on_what_is_drawn():
    legs = _items("give the cat four legs")["legs"]
    assert legs.kind == PART and legs.belongs_to == "the cat" and legs.place == "below" and legs.count == 4
    assert Y0 < legs.box[1] < Y1 < legs.box[3]  # from its middle to below it
    hat = _items("put a hat on the snowman")["hat"]
    assert hat.place == "on" and hat.box[1] < Y0 < hat.box[3] < Y1  # from above it to its middle
    door = _items("add a door")["door"]
    assert door.belongs_to == "the drawing" and door.box == (X0, Y0, X1, Y1)  # inside it
    tail = _items("add a tail")["tail"]
    assert tail.box[0] < X0 and tail.box[2] > X1  # on either side


def test_a_part_of_no_known_place_takes_the_prompts_relation_else_lies_against_its_whole():
    sail = _items("add a sail on top of the boat")["sail"]  # a known place: on
    assert sail.place == "on" and sail.box[1] < Y0 < sail.box[3] < Y1
    shade = _items("give the lamp a shade on top")["shade"]  # no known place: the prompt's "on top"
    assert shade.kind == PART and shade.place == "on" and shade.box[1] < Y0 < shade.box[3] < Y1
    light = _items("the lighthouse needs a light at the top")["light"]  # "at the top" of its whole: on it
    assert light.kind == PART and light.place == "on" and light.box[1] < Y0 < light.box[3] < Y1
    gills = _items("add gills to the dinosaur")["gills"]  # none at all: a quarter of its size round it
    quarter = max(X1 - X0, Y1 - Y0) / 4
    assert gills.place is None and gills.box == (X0 - quarter, Y0 - quarter, X1 + quarter, Y1 + quarter)
    assert (
        "gills (part of the dinosaur): box" in plan_lines(make_plan("add gills to the dinosaur", _ink()).as_dict())[0]
    )


def test_a_side_word_keeps_that_side_and_names_it():
    wing = _items("add the right wing and the antennae")["right wing"]
    assert wing.box[0] >= (X0 + X1) / 2 and wing.box[2] > X1
    leg = _items("give the dog its left front leg")["left front leg"]
    assert leg.box[2] <= (X0 + X1) / 2


def test_a_road_under_the_car_is_a_mark_on_the_ground():
    (road,) = make_plan("add a road under the car", _ink()).items
    assert road.kind == MARK and road.place == "ground"


def test_a_ground_line_is_a_band_across_the_canvas_at_the_drawings_feet():
    ground = _items("add a door and the ground line")["ground line"]
    assert ground.kind == MARK and ground.place == "ground"
    assert ground.box[0] == 0 and ground.box[2] == SIZE and ground.box[1] < Y1 < ground.box[3]


def test_finishing_a_drawing_plans_its_rest_around_it():
    for prompt in ("draw what's missing", "help me finish the bicycle"):
        (item,) = make_plan(prompt, _ink()).items
        assert item.kind == REST, prompt
    (rest,) = make_plan("finish the snowman", _ink()).items
    assert rest.kind == REST and rest.what == "the rest of the snowman"
    assert rest.box[0] < X0 and rest.box[2] > X1 and rest.box[1] < Y0 and rest.box[3] > Y1


def test_new_objects_wait_for_their_drawer_and_a_region_overrides_every_box():
    plan = make_plan("a house with a tree and the sun", _ink())
    assert [(i.what, i.kind, i.box) for i in plan.items] == [("tree", OBJECT, None), ("sun", OBJECT, None)]
    from autosketch.guide.freespace import Box

    laid = plan.placed("sun", Box(10, 10, 50, 50), "clip-art icon (sun)")
    assert laid.items[1].box == (10, 10, 50, 50) and laid.items[1].source == "clip-art icon (sun)"
    assert laid.items[1].scale == round(40 / (Y1 - Y0), 3) and laid.items[0].box is None
    region = np.zeros((SIZE, SIZE), bool)
    region[20:60, 180:240] = True
    boxed = make_plan("give the cat four legs and a tail", _ink(), region)
    assert {i.box for i in boxed.items} == {(180, 20, 240, 60)} and {i.source for i in boxed.items} == {"region"}


def test_a_part_of_nothing_drawn_is_dropped_with_the_reason():
    plan = make_plan("add a door", np.zeros((SIZE, SIZE), bool))
    assert plan.items == () and plan.dropped[0].what == "door" and "nothing is drawn" in plan.dropped[0].why


def test_keep_takes_strokes_mostly_in_a_box_or_fixed_to_one():
    plan = Plan((PlanItem("legs", PART, "the cat", "below", 4, (0.0, 0.0, 100.0, 100.0)),), size=(SIZE, SIZE))
    inside = np.array([[10.0, 10.0], [50.0, 50.0]])
    reaching_out = np.array([[90.0, 90.0], [200.0, 200.0], [250.0, 250.0]])  # starts in the box
    elsewhere = np.array([[150.0, 150.0], [200.0, 150.0], [240.0, 150.0]])
    assert plan.keep([inside, reaching_out, elsewhere]) == [True, True, False]
    assert Plan((PlanItem("tree", OBJECT, None, None),)).keep([elsewhere]) == [True]  # no box: nothing ruled out


def test_the_summary_has_a_line_per_item_and_per_dropped_thing_in_user_units():
    plan = make_plan("give the cat four legs", _ink())
    report = plan.with_dropped([]).as_dict(to_user=lambda p: np.asarray(p) / 2.0)
    assert report["units"] == "user" and report["items"][0]["box"] == [x / 2 for x in plan.items[0].box]
    (line,) = plan_lines(report)
    assert line.startswith("4 × legs (part of the cat, below): box ")
    report["dropped"] = [{"what": "mat", "why": "no clip-art icon matches it"}]
    assert plan_lines(report)[-1] == "mat: not drawn (no clip-art icon matches it)"


def _request(strokes, prompt: str) -> GuideRequest:
    sketch = Sketch(ViewBox(0, 0, SIZE, SIZE), tuple(Stroke.from_polyline(s, width=2.0) for s in strokes))
    render = render_sketch(sketch, SIZE)
    mask = (1.0 - render.mean(axis=-1)) > 0.25
    return GuideRequest(prompt, render, mask, plan=make_plan(prompt, mask))


def _ring(cx: float, cy: float, r: float) -> list[list[int]]:
    t = np.linspace(0, 2 * np.pi, 40)
    return [[round(cx + r * np.cos(a)) for a in t], [round(cy + r * np.sin(a)) for a in t]]


@pytest.mark.parametrize("planned", [True, False])
def test_the_doodle_guide_leaves_out_the_fits_strokes_outside_the_plan(tmp_path, planned):
    # A cat that draws a head (the user's), a body below it and a star far above: for
    # "the cat's neck" (no shape draws a neck: the fitted doodle does), the star is no
    # part of the plan.
    head = _ring(128, 110, 40)
    body = [[90, 80, 80, 180, 180, 166], [140, 160, 250, 250, 160, 140]]
    star = [[20, 30, 40, 20, 40, 20], [10, 30, 10, 22, 22, 10]]
    library = tmp_path / "cat.ndjson"
    library.write_text(json.dumps({"word": "cat", "key_id": "1", "drawing": [head, body, star]}) + "\n")
    guide = guide_config("doodle", library=library, semantic=False).build()
    t = np.linspace(0, 2 * np.pi, 60)
    request = _request([np.column_stack([128 + 40 * np.cos(t), 110 + 40 * np.sin(t)])], "draw the cat's neck")
    if not planned:
        request = GuideRequest(request.prompt, request.input_render, request.input_mask)
    result = guide.generate(request)
    new_ink = (result.image.mean(axis=-1) < 0.5) & ~request.input_mask
    assert new_ink[200:250, 80:180].any()  # the body
    assert new_ink[8:32, 18:42].any() is not planned  # the star only without a plan
    assert result.details.get("outside_plan") == (1 if planned else None)
    assert (result.plan is not None) is planned


def test_the_clipart_guide_lays_out_each_copy_and_drops_what_has_no_icon():
    from autosketch.guide.clipart import ClipartGuide

    render = np.ones((SIZE, SIZE, 3), np.float32)
    render[_ink()] = 0.0
    guide = ClipartGuide(semantic=False)
    birds = guide.generate(
        GuideRequest("add two birds in the sky", render, _ink(), plan=make_plan("add two birds in the sky", _ink()))
    )
    assert [(i.what, i.copy, i.count) for i in birds.plan.items] == [("birds", 1, 2), ("birds", 2, 2)]
    assert all(i.box is not None and i.box[3] < Y0 for i in birds.plan.items)  # both in the sky
    assert np.allclose([o["box"] for o in birds.details["objects"]], [i.box for i in birds.plan.items], atol=0.1)
    futon = guide.generate(
        GuideRequest("a cat sitting on a futon", render, _ink(), plan=make_plan("a cat sitting on a futon", _ink()))
    )
    assert [(d.what, d.why) for d in futon.plan.dropped] == [("futon", "no clip-art icon matches it")]
    assert "futon" not in [i.what for i in futon.plan.items]


def _scene(*boxes: tuple[int, int, int, int], line: int | None = None) -> np.ndarray:
    """Outlined boxes (x0, y0, x1, y1) and, when ``line`` is given, a level line across the
    canvas at that row (a floor the things stand on)."""
    ink = np.zeros((SIZE, SIZE), bool)
    for x0, y0, x1, y1 in boxes:
        ink[y0:y1, x0 : x0 + 2] = ink[y0:y1, x1 - 2 : x1] = True
        ink[y0 : y0 + 2, x0:x1] = ink[y1 - 2 : y1, x0:x1] = True
    if line is not None:
        ink[line : line + 2, 4:252] = True
    return ink


def test_a_part_goes_on_the_one_drawn_thing_not_on_the_scene_round_it():
    # a TV on its legs on a floor, pictures on the wall over the rest of the floor
    tv = (90, 90, 170, 150)
    ink = _scene(tv, (6, 20, 84, 60), (176, 20, 250, 60), line=200)
    ink[150:200, 100:102] = ink[150:200, 158:160] = True  # its legs stand on the floor
    antenna = make_plan("add an antenna on top of the tv", ink).items[0]
    assert antenna.whole is not None and antenna.whole[0] >= 88 and antenna.whole[2] <= 172  # the TV's box
    assert antenna.whole[3] <= 204  # down to its feet, not round the floor and the pictures
    # "the sink under the mirror": of two things drawn as much, the one below the other
    ink = _scene((100, 20, 160, 70), (90, 110, 170, 170))
    tap = make_plan("the sink under the mirror has no tap", ink).items[0]
    assert tap.whole is not None and tap.whole[1] >= 108
    # two wheels and no frame: both wheels are the bicycle
    ink = _scene((30, 120, 90, 180), (166, 120, 226, 180))
    frame = make_plan("add the frame of the bicycle", ink).items[0]
    assert frame.whole is not None and frame.whole[0] <= 30 and frame.whole[2] >= 226


def test_a_part_below_reaches_down_to_the_ground_it_stands_on():
    ink = _scene((100, 40, 150, 80), line=230)  # a flower's head over its ground line
    stem = make_plan("the flower needs a stem", ink).items[0]
    assert stem.place == "below" and stem.box[3] >= 230
