"""Guide ink that crosses the input's lines is new ink; ink along them is the guide's copy."""

import numpy as np
import pytest
import torch

from autosketch.optimize import losses as L
from autosketch.optimize.crossing import ink_across, polyline_tangents, tangent_field
from autosketch.optimize.maps import completion_maps
from line_scene import SIZE, line, render_lines

HORIZONTAL = line([[8, 48], [88, 48]], width=6.0)  # the user's thick line across the canvas


def _maps(guide_lines, tangents=True):
    centre = HORIZONTAL.resample(0.5)
    return completion_maps(
        render_lines([HORIZONTAL, *guide_lines]),
        render_lines([HORIZONTAL]),
        input_centerlines=centre,
        input_tangents=polyline_tangents(centre) if tangents else None,
        input_half_width_px=3.0,
        clearance_px=6.0,
    )


def test_tangents_and_their_field_follow_the_nearest_line():
    points = np.array([[10.0, 20.0], [20.0, 20.0], [30.0, 20.0]])
    assert np.allclose(polyline_tangents(points), [[1, 0]] * 3)
    assert np.allclose(polyline_tangents(np.array([[5.0, 5.0], [5.0, 5.0]])), 0.0)  # a dot has no direction
    down = np.array([[70.0, y] for y in np.arange(10, 60, 0.5)])
    field = tangent_field(np.vstack([points, down]), np.vstack([polyline_tangents(points), polyline_tangents(down)]),
                          (SIZE, SIZE))  # fmt: skip
    assert np.allclose(field[22, 20], [1, 0]) and np.allclose(field[30, 68], [0, 1])


def test_ink_crossing_the_input_is_across_and_ink_beside_it_is_not():
    tangent = np.zeros((SIZE, SIZE, 2), np.float32)
    tangent[..., 0] = 1.0  # every pixel's nearest input line runs left to right
    crossing = render_lines([line([[30, 20], [30, 76]])])
    beside = render_lines([line([[8, 56], [88, 56]])])
    ink = lambda image: 1.0 - image.mean(axis=-1)  # noqa: E731
    assert ink_across(ink(crossing), tangent, 1.5)[40, 30]
    assert not ink_across(ink(beside), tangent, 1.5)[56, 50]


def test_a_part_crossing_the_users_line_stays_in_the_new_ink():
    leg = line([[40, 20], [40, 76]])  # crosses the user's line at right angles
    copy = line([[8, 54], [88, 54]], width=2.0)  # the guide's copy, a little off the user's line
    maps = _maps([leg, copy])
    assert maps.new_ink[43, 40] > 0.5 and maps.new_ink[57, 40] > 0.5  # the leg, just off the user's ink
    assert maps.new_ink[54, 70] == 0.0  # the copy along it is not asked for
    assert _maps([leg, copy], tangents=False).new_ink[43, 40] == 0.0  # without directions, all is cut
    assert maps.new_ink[20, 40] > 0.5  # far off, the leg is new either way


def test_the_overlap_penalty_charges_a_stroke_along_the_input_not_one_across_it():
    maps = _maps([])
    distance, tangent = torch.from_numpy(maps.distance_to_input), torch.from_numpy(maps.input_tangent)
    along = torch.stack([torch.linspace(30, 60, 10), torch.full((10,), 50.0)], dim=-1)[None]
    across = torch.stack([torch.full((10,), 45.0), torch.linspace(44, 52, 10)], dim=-1)[None]
    assert L.overlap_penalty(along, distance, 6.0, tangent).item() > 0.2
    assert L.overlap_penalty(across, distance, 6.0, tangent).item() == pytest.approx(0.0, abs=1e-6)
    assert L.overlap_penalty(across, distance, 6.0).item() > 0.1  # the paper's penalty charges both
