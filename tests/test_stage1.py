"""Stage 1: losses and their gradients, the overlap penalty, initialisation, dead strokes."""

import numpy as np
import pytest
import torch

from autosketch import ViewBox
from autosketch.errors import InputError
from autosketch.optimize import losses as L
from autosketch.optimize.maps import completion_maps
from autosketch.optimize.stage1 import Stage1Config, drop_dead_strokes, initial_points, optimize_strokes
from autosketch.raster import StrokeBatch
from line_scene import SIZE, line, line_scene, render_lines


@pytest.fixture(scope="module")
def scene():
    _, maps, background = line_scene()
    return maps, background


def test_maps_separate_new_ink_from_the_inputs_own():
    maps, _ = (
        completion_maps(
            render_lines([line([[30, 10], [30, 86]]), line([[34, 50], [86, 50]])]),
            render_lines([line([[30, 10], [30, 86]])]),
        ),
        None,
    )
    assert maps.new_ink[50, 60] > 0.5  # the horizontal line is new
    assert maps.new_ink[30, 30] == 0.0  # the input's own line is not asked for again
    assert maps.distance_to_input[50, 60] == pytest.approx(30, abs=2)


def test_pixel_losses_match_finite_differences():
    torch.manual_seed(0)
    raster = torch.rand(1, 1, 12, 12, dtype=torch.float64, requires_grad=True)
    target = torch.rand(1, 1, 12, 12, dtype=torch.float64)
    assert torch.autograd.gradcheck(lambda r: L.multiscale_l2(r, target), (raster,))
    assert torch.autograd.gradcheck(lambda r: L.ssim_loss(r, target, window=5), (raster,))


def test_a_batch_loss_is_the_mean_of_its_images_and_cached_target_moments_change_nothing():
    torch.manual_seed(0)
    batch, target = torch.rand(3, 1, 24, 24), torch.rand(1, 1, 24, 24)
    for loss in (L.multiscale_l2, L.ssim_loss):
        each = [loss(batch[i : i + 1], target) for i in range(3)]
        assert loss(batch, target).item() == pytest.approx(float(torch.stack(each).mean()), rel=1e-5)
    cached = L.ssim_loss(batch, target, moments=L.target_moments(target))
    assert cached.item() == pytest.approx(L.ssim_loss(batch, target).item(), rel=1e-6)


def test_ssim_is_zero_for_identical_images_and_grows_with_difference():
    image = torch.rand(1, 1, 32, 32)
    assert L.ssim_loss(image, image).item() == pytest.approx(0.0, abs=1e-5)
    assert L.ssim_loss(image, 1 - image).item() > 0.5


def test_overlap_penalty_pushes_samples_off_the_input(scene):
    maps, _ = scene
    distance = torch.from_numpy(maps.distance_to_input)
    near = torch.tensor([[[32.5, 40.0]]], requires_grad=True)  # just right of the input line
    penalty = L.overlap_penalty(near, distance, clearance_px=4.0)
    penalty.backward()
    assert penalty.item() > 0
    assert near.grad[0, 0, 0] < 0  # descending the gradient moves x to the right, away from x = 30
    far = torch.tensor([[[60.0, 40.0]]], requires_grad=True)
    assert L.overlap_penalty(far, distance, clearance_px=4.0).item() == 0.0


def test_guide_pull_moves_samples_towards_guide_lines(scene):
    maps, _ = scene
    point = torch.tensor([[[60.0, 44.0]]], requires_grad=True)  # 6 px above the new line
    L.guide_pull(point, torch.from_numpy(maps.distance_to_guide), scale_px=4.0).backward()
    assert point.grad[0, 0, 1] < 0  # descent increases y, towards y = 50


def test_importance_init_starts_on_the_new_ink_and_uniform_does_not(scene):
    maps, _ = scene
    ours = initial_points(maps, Stage1Config(num_strokes=64, seed=1))
    paper = initial_points(maps, Stage1Config(num_strokes=64, seed=1, init="uniform"))

    def mean_distance(points):
        centres = points.mean(axis=1).round().astype(int).clip(0, SIZE - 1)
        return maps.distance_to_guide[centres[:, 1], centres[:, 0]].mean()

    assert mean_distance(ours) < 2.0 < mean_distance(paper)
    assert np.array_equal(ours, initial_points(maps, Stage1Config(num_strokes=64, seed=1)))


def test_a_guide_without_new_ink_is_a_clear_error():
    same = render_lines([line([[30, 10], [30, 86]])])
    with pytest.raises(InputError, match="nothing to add"):
        initial_points(completion_maps(same, same), Stage1Config())


def _redraw_share(batch, maps, tolerance_px):
    """Share of samples of the new strokes within ``tolerance_px`` of the input's ink."""
    samples = L.bezier_samples(batch.points, 16)
    distance = L.sample_map(torch.from_numpy(maps.distance_to_input), samples)
    return float((distance < tolerance_px).float().mean())


def test_optimisation_draws_new_lines_and_the_penalty_keeps_them_off_the_input():
    # The guide redraws the input's line 3 px to the right (as generated guides do), and
    # adds a new line that runs up to it: without the penalty, strokes re-trace the input.
    vertical = line([[30, 10], [30, 86]])
    input_render = render_lines([vertical])
    guide = render_lines([line([[33, 10], [33, 86]]), line([[36, 50], [86, 50]])])
    maps = completion_maps(
        guide, input_render, input_centerlines=vertical.resample(0.5), input_half_width_px=1.25, clearance_px=1.0
    )
    background = torch.from_numpy(input_render.transpose(2, 0, 1).copy())
    results = {}
    for penalty in (True, False):
        config = Stage1Config(num_strokes=16, iterations=150, seed=3, overlap_penalty=penalty, weight_overlap=4.0)
        results[penalty] = optimize_strokes(maps, background, config, input_width_px=2.5)
    with_penalty, without = results[True], results[False]
    assert with_penalty.loss_curve[-1] < 0.5 * with_penalty.loss_curve[0]
    redraw_with, redraw_without = (_redraw_share(r.batch, maps, tolerance_px=2.5) for r in (with_penalty, without))
    assert redraw_without > 0.3
    assert redraw_with < 0.5 * redraw_without


def test_penalty_has_a_gradient_deep_inside_the_input_ink(scene):
    maps, _ = scene
    on_line = torch.tensor([[[30.3, 40.0]]], requires_grad=True)  # on the input's centre line
    L.overlap_penalty(on_line, torch.from_numpy(maps.distance_to_input), clearance_px=4.0).backward()
    assert on_line.grad.abs().sum() > 0


def test_progress_events_carry_previews_every_k_steps(scene):
    maps, background = scene
    events = []
    optimize_strokes(
        maps,
        background,
        Stage1Config(num_strokes=4, iterations=10, preview_every=5),
        input_width_px=2.5,
        on_event=events.append,
    )
    assert [e.step for e in events] == list(range(1, 11))
    assert [e.step for e in events if e.batch is not None] == [5, 10]
    assert all(np.isfinite(e.loss) for e in events)


def test_dead_strokes_are_dropped_with_their_reasons():
    points = torch.tensor(
        [
            [[10.0, 10.0], [20.0, 10.0], [30.0, 10.0], [40.0, 10.0]],  # fine
            [[10.0, 20.0], [20.0, 20.0], [30.0, 20.0], [40.0, 20.0]],  # transparent
            [[50.0, 50.0], [50.2, 50.0], [50.4, 50.0], [50.6, 50.0]],  # tiny
            [[-90.0, -90.0], [-80.0, -90.0], [-70.0, -90.0], [-60.0, -90.0]],  # off the canvas
        ]
    )
    batch = StrokeBatch(
        points, torch.arange(4), torch.full((4,), 2.0), torch.tensor([1.0, 0.02, 1.0, 1.0]), torch.zeros(4, 3)
    )
    kept, dropped = drop_dead_strokes(batch, (SIZE, SIZE), Stage1Config())
    assert dropped == {"transparent": 1, "tiny": 1, "off_canvas": 1}
    assert kept.num_strokes == 1 and torch.equal(kept.points[0], points[0])


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"num_strokes": 0}, "num_strokes"),
        ({"init": "grid"}, "init"),
        ({"width_range": (2.0, 1.0)}, "width_range"),
        ({"guide_clearance_frac": -0.01}, "guide_clearance_frac"),
    ],
)
def test_bad_config_values_are_named(changes, message):
    with pytest.raises(InputError, match=message):
        Stage1Config(**changes)


def test_input_unaware_maps_fit_the_whole_guide_for_the_diffsketcher_baseline():
    vertical = line([[30, 10], [30, 86]])
    input_render = render_lines([vertical])
    guide = render_lines([line([[33, 10], [33, 86]]), line([[36, 50], [86, 50]])])
    aware = completion_maps(guide, input_render)
    unaware = completion_maps(guide, input_render, input_aware=False)
    assert aware.new_ink[40, 33] == 0.0 and unaware.new_ink[40, 33] > 0.5  # the guide's copy of the input
    assert np.array_equal(unaware.target, unaware.guide_ink)


def test_line_half_width_reads_the_width_of_the_guides_lines():
    from autosketch.optimize.maps import darkness, line_half_width

    for width in (3.0, 8.0, 12.0):
        ink = darkness(render_lines([line([[10, 20], [86, 20]], width), line([[10, 40], [60, 90]], width)]))
        assert line_half_width(ink, 0.25) == pytest.approx(width / 2, abs=0.75), width
    assert line_half_width(np.zeros((8, 8), np.float32), 0.25) == 0.0


def test_thinned_ink_pares_thick_lines_to_the_stroke_width_and_leaves_thin_ones():
    from autosketch.optimize.maps import darkness, line_half_width, thinned_ink

    thick = darkness(render_lines([line([[10, 30], [86, 30]], 9.0), line([[20, 40], [70, 90]], 9.0)]))
    thin = thinned_ink(thick, 2.5, 0.25)
    assert line_half_width(thin, 0.25) == pytest.approx(1.25, abs=0.75)
    assert thin[30, 50] == pytest.approx(thick[30, 50])  # the centre line keeps its ink
    assert thin[27, 50] == 0.0 and thick[27, 50] > 0.5  # the flanks are gone
    assert (thin > 0.25).any(axis=1)[[30, 60]].all()  # both lines are still there
    narrow = darkness(render_lines([line([[10, 30], [86, 30]], 3.0)]))
    assert thinned_ink(narrow, 2.5, 0.25) is narrow


def test_maps_with_a_thick_guide_ask_for_one_thin_line_and_no_fringe_along_the_input():
    vertical, horizontal = [[30, 10], [30, 86]], [[40, 50], [86, 50]]
    guide = render_lines([line(vertical, 9.0), line(horizontal, 9.0)])
    input_line = line(vertical, 2.0)
    args = dict(input_centerlines=input_line.resample(0.5), input_half_width_px=1.0)
    plain = completion_maps(guide, render_lines([input_line]), **args)
    thinned = completion_maps(guide, render_lines([input_line]), line_width_px=2.0, **args)
    # Without thinning, the guide's 9 px copy of the input line leaves 1.5 px fringes on
    # both sides of it (the clearance is 2 px past the input's own width).
    assert plain.new_ink[30, 25] > 0.25 and plain.new_ink[30, 34] > 0.25
    assert thinned.new_ink[20:40, 20:40].max() == 0.0
    # One line about 2 px wide (in full-ink pixels) on the guide line's centre, not 9 px.
    across, full = thinned.new_ink[:, 70], plain.new_ink[:, 70]
    assert full.sum() / full.max() == pytest.approx(9.0, abs=1.0)
    assert 1.5 <= across.sum() / across.max() <= 3.5
    assert np.average(np.arange(SIZE) + 0.5, weights=across) == pytest.approx(50.0, abs=0.3)  # pixel centres


def _distance_to_segment(points, a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    t = np.clip((points - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * (b - a)), axis=1)


@pytest.mark.parametrize("thin_guide", [True, False])
def test_a_thin_input_under_a_thick_guide_gets_one_stroke_per_line_not_bundles(tmp_path, thin_guide):
    import dataclasses

    from autosketch import Sketch
    from autosketch.guide.image import ImageGuide
    from autosketch.pipeline import SketchPipeline, preset
    from autosketch.raster.preview import encode_png, render_sketch

    box = ViewBox(0, 0, 200, 200)
    top, cross, down = [[40, 40], [160, 40]], [[30, 120], [170, 130]], [[100, 60], [110, 180]]
    partial = Sketch(box, (line(top, 1.2),))
    guide = Sketch(box, tuple(line(p, 12.0) for p in (top, cross, down)))  # the guide's lines 10x as wide
    (tmp_path / "guide.png").write_bytes(encode_png(render_sketch(guide, 256)))
    config = dataclasses.replace(preset("fast").with_overrides(thin_guide=thin_guide), seed=0, style_stage=False)
    done = SketchPipeline(ImageGuide(tmp_path / "guide.png"), config)(partial, "lines").sketch
    ink = np.concatenate([s.resample(1.0) for s in done.generated_strokes])
    off_centre = np.minimum(_distance_to_segment(ink, *cross), _distance_to_segment(ink, *down))
    along_input = np.mean(_distance_to_segment(ink, *top) < 6.0)
    if thin_guide:
        assert np.sqrt(np.mean(off_centre**2)) < 1.5  # on the guide lines' centres
        assert along_input < 0.02
    else:
        # The guide's 12-wide copy of the input line leaves fringes the strokes bundle on.
        assert along_input > 0.1


@pytest.mark.parametrize(("clearance_frac", "retraces"), [(None, False), (0.004, True)])
def test_a_guide_drawn_slightly_off_the_input_does_not_ask_for_a_second_copy(tmp_path, clearance_frac, retraces):
    # The guide draws the input's line 1.2 % of the canvas lower (as a straightened or
    # rounded input lies off a guide drawn from the original lines) and one new line.
    import dataclasses

    from autosketch import Sketch
    from autosketch.guide.image import ImageGuide
    from autosketch.pipeline import SketchPipeline, preset
    from autosketch.raster.preview import encode_png, render_sketch

    box = ViewBox(0, 0, 200, 200)
    top, down = [[40, 40], [160, 40]], [[100, 75], [100, 180]]
    partial = Sketch(box, (line(top, 1.5),))
    guide = Sketch(box, (line([[40, 42.4], [160, 42.4]], 1.5), line(down, 1.5)))
    (tmp_path / "guide.png").write_bytes(encode_png(render_sketch(guide, 256)))
    config = preset("fast").with_overrides(guide_clearance_frac=clearance_frac)
    config = dataclasses.replace(config, seed=0, style_stage=False)
    done = SketchPipeline(ImageGuide(tmp_path / "guide.png"), config)(partial, "a line").sketch
    ink = np.concatenate([s.resample(1.0) for s in done.generated_strokes])
    along_input = np.mean(_distance_to_segment(ink, *top) < 4.0)
    assert np.mean(_distance_to_segment(ink, *down) < 3.0) > (0.5 if retraces else 0.9)  # the new line is drawn
    assert (along_input > 0.1) if retraces else (along_input < 0.02)
