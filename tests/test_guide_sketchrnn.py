"""The SketchRNN decoder and the sketchrnn guide.

Every test runs on a fresh clone: a tiny decoder (8 units) is written in the published
format to a temporary folder. The six decoders in ``../shared/data/sketchrnn`` (when the
checkout has that folder beside it) check the reading against the model's own drawings.
"""

from __future__ import annotations

import base64
import gzip
import json
from pathlib import Path

import numpy as np
import pytest
import torch

from autosketch.data.sketchrnn import encode_weights, parse_weights, read_weights, tiny_decoder_json
from autosketch.errors import InputError, NothingToDrawError
from autosketch.guide import guide_config
from autosketch.guide.base import GuideRequest
from autosketch.guide.plan import make_plan
from autosketch.guide.sketchrnn import decoder_for, to_lines, to_steps
from autosketch.guide.sketchrnn_model import FORGET_BIAS, PEN_END, START, Decoder, read_decoder
from autosketch.raster.preview import render_sketch
from autosketch.sketch import Sketch, Stroke, ViewBox

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "sketchrnn"
SHARED_DECODERS = sorted(SHARED.glob("*.gen.json.gz"))
needs_shared = pytest.mark.skipif(
    not SHARED_DECODERS, reason="needs the six SketchRNN decoders in ../shared/data/sketchrnn beside the checkout"
)


@pytest.fixture
def folder(tmp_path) -> Path:
    """A decoder folder with a tiny cat decoder (plain JSON) and a tiny bird one (gzipped)."""
    where = tmp_path / "sketchrnn"
    where.mkdir()
    (where / "cat.gen.json").write_text(json.dumps(tiny_decoder_json("cat", seed=1)))
    (where / "bird.gen.json.gz").write_bytes(gzip.compress(json.dumps(tiny_decoder_json("bird", seed=2)).encode()))
    return where


def cat_request(prompt: str = "finish the cat", size: int = 128) -> GuideRequest:
    """A partial sketch (two strokes) on a 100-unit canvas, rendered at ``size`` px."""
    head = np.array([[30.0, 30.0], [50.0, 20.0], [70.0, 30.0], [60.0, 50.0], [40.0, 50.0], [30.0, 30.0]])
    ear = np.array([[35.0, 25.0], [38.0, 10.0], [45.0, 22.0]])
    sketch = Sketch(ViewBox(0.0, 0.0, 100.0, 100.0), (Stroke.from_polyline(head), Stroke.from_polyline(ear)))
    render = render_sketch(sketch, size)
    mask = (1.0 - render.mean(axis=-1)) > 0.25
    return GuideRequest(prompt, render, mask, seed=3, plan=make_plan(prompt, mask), sketch=sketch)


# ---------------------------------------------------------------------- the file format


def test_weights_read_back_as_the_published_int16_codes(folder):
    plain, packed = read_weights(folder / "cat.gen.json"), read_weights(folder / "bird.gen.json.gz")
    assert plain.name == "cat" and packed.name == "bird" and plain.scale_factor == 70.0
    assert plain.output_w.shape == (8, 123) and plain.w_x.shape == (5, 32) and plain.w_h.shape == (8, 32)
    document = tiny_decoder_json("cat", seed=1)
    codes = np.frombuffer(base64.b64decode(document[2][0]), "<i2")
    assert np.array_equal(plain.output_w.ravel(), codes.astype(np.float32) * np.float32(10 / 32767))
    values = np.array([-10.0, -1.5, 0.0, 0.25, 10.0])
    codes = np.frombuffer(base64.b64decode(encode_weights(values)), "<i2")
    assert codes[-1] == 32767 and np.allclose(codes.astype(float) * 10 / 32767, values, atol=10 / 32767)
    assert parse_weights(document).w_h.shape == (8, 32)


@pytest.mark.parametrize(
    "mutate, why",
    [
        (lambda d: d[:2], "expected a JSON list [info, shapes, weights]"),
        (lambda d: [{**d[0], "scale_factor": 0}, d[1], d[2]], "scale_factor must be a positive number"),
        (lambda d: [d[0], d[1], [*d[2][:4], "@@@"]], "weights 5 is not base64"),
        (lambda d: [d[0], [*d[1][:4], [33]], d[2]], "weights 5 hold 32 values, not the 33"),
        (lambda d: [d[0], [d[1][0], d[1][1], d[1][2], d[1][4], d[1][3]], [*d[2][:3], d[2][4], d[2][3]]], "shapes"),
    ],
)
def test_what_is_not_a_decoder_is_refused_naming_the_file(tmp_path, mutate, why):
    path = tmp_path / "cat.gen.json"
    path.write_text(json.dumps(mutate(tiny_decoder_json("cat"))))
    with pytest.raises(InputError, match=str(path)) as info:
        read_decoder(path)
    assert why in str(info.value)
    path.write_text("not json")
    with pytest.raises(InputError, match="not a SketchRNN decoder"):
        read_decoder(path)


# ---------------------------------------------------------------------- the model


def test_the_cell_is_tensorflows_basic_lstm(folder):
    """Gates i, j, f, o from [x, h] @ kernel + bias, forget bias 1: torch's LSTMCell (gates
    i, f, g, o) with the same weights reordered gives the same state."""
    decoder = read_decoder(folder / "cat.gen.json")
    hidden = decoder.hidden
    i, j, f, o = np.split(decoder.kernel, 4, axis=1)
    bi, bj, bf, bo = np.split(decoder.bias, 4)
    cell = torch.nn.LSTMCell(5, hidden)
    kernel = np.concatenate([i, f, j, o], axis=1)  # torch's order
    with torch.no_grad():
        cell.weight_ih.copy_(torch.from_numpy(kernel[:5].T.copy()))
        cell.weight_hh.copy_(torch.from_numpy(kernel[5:].T.copy()))
        cell.bias_ih.copy_(torch.from_numpy(np.concatenate([bi, bf + FORGET_BIAS, bj, bo])))
        cell.bias_hh.zero_()
    rng = np.random.default_rng(0)
    x = rng.normal(size=(3, 5)).astype(np.float32)
    c0, h0 = (rng.normal(size=(3, hidden)).astype(np.float32) for _ in range(2))
    c, h = decoder.step(x, c0, h0)
    h_ref, c_ref = cell(torch.from_numpy(x), (torch.from_numpy(h0), torch.from_numpy(c0)))
    assert np.allclose(c, c_ref.detach().numpy(), atol=1e-5) and np.allclose(h, h_ref.detach().numpy(), atol=1e-5)


def test_the_output_is_pen_logits_then_mixture_blocks(folder):
    decoder = read_decoder(folder / "cat.gen.json")
    h = np.random.default_rng(1).normal(size=(2, decoder.hidden)).astype(np.float32)
    z = h @ decoder.output_w + decoder.output_b
    mix = decoder.mixture(h, temperature=1.0)
    m = decoder.components
    assert mix.pi.shape == (2, m) and np.allclose(mix.pi.sum(axis=1), 1.0) and np.allclose(mix.pen.sum(axis=1), 1)
    assert np.allclose(mix.pen, np.exp(z[:, :3]) / np.exp(z[:, :3]).sum(axis=1, keepdims=True), atol=1e-6)
    assert np.allclose(mix.mu_x, z[:, 3 + m : 3 + 2 * m]) and np.allclose(mix.mu_y, z[:, 3 + 2 * m : 3 + 3 * m])
    assert np.allclose(mix.sigma_x, np.exp(z[:, 3 + 3 * m : 3 + 4 * m]), rtol=1e-5)
    assert np.allclose(mix.rho, np.tanh(z[:, 3 + 5 * m :]), atol=1e-6)
    cold = decoder.mixture(h, temperature=0.25)  # sigmas by sqrt(T), logits by 0.5 + T/2
    assert np.allclose(cold.sigma_x, mix.sigma_x * 0.5, rtol=1e-5)
    assert cold.pen.max(axis=1).min() >= mix.pen.max(axis=1).min()


def test_sampling_is_seeded_batched_and_stops_at_the_end_state(folder):
    decoder = read_decoder(folder / "cat.gen.json")

    def run(seed: int):
        c, h = decoder.zero_state(5)
        c, h = decoder.step(np.repeat(START[None], 5, axis=0), c, h)
        return decoder.sample(c, h, 40, 0.5, np.random.default_rng(seed))

    (a, la), (b, lb), (other, _) = run(7), run(7), run(8)
    assert np.array_equal(a, b) and np.array_equal(la, lb) and not np.array_equal(a, other)
    assert a.shape[0] == 5 and a.shape[2] == 5 and np.all(la <= a.shape[1])
    for k, length in enumerate(la):
        if length < a.shape[1]:
            assert a[k, length, PEN_END] == 1 and not a[k, length + 1 :].any()
        assert np.all(a[k, :length, 2:].sum(axis=1) == 1) and not a[k, :length, PEN_END].any()


def test_strokes_become_stroke5_steps_and_back():
    lines = [np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 5.0]]), np.array([[20.0, 5.0], [25.0, 5.0]])]
    steps = to_steps(lines)
    assert steps[:, :2].tolist() == [[0, 0], [10, 0], [0, 5], [10, 0], [5, 0]]
    assert steps[:, 3].tolist() == [0, 0, 1, 0, 1] and steps[:, 2].tolist() == [1, 1, 0, 1, 0]
    # a continuation after the user's last point (pen up): a move, then a drawn stroke
    drawn = to_lines(np.array([[1, 1, 1, 0, 0], [2, 0, 1, 0, 0], [0, 2, 0, 1, 0], [0, 0, 0, 0, 1.0]]), np.zeros(2), 10)
    assert len(drawn) == 1 and drawn[0].tolist() == [[10, 10], [30, 10], [30, 30]]


# ---------------------------------------------------------------------- the guide


def test_the_guide_continues_the_drawing_with_new_strokes_only(folder):
    guide = guide_config("sketchrnn", folder=folder, samples=6).build()
    request = cat_request()
    result = guide.generate(request)
    again = guide.generate(request)
    assert np.array_equal(result.image, again.image)  # seeded
    assert result.image.shape == request.input_render.shape and result.image.dtype == np.float32
    assert np.all(result.image <= request.input_render + 1e-6)  # the input's render, strokes added on it
    details = result.details
    assert details["backend"] == "sketchrnn" and details["category"] == "cat" and details["samples"] == 6
    assert details["decoder"].endswith("cat.gen.json") and details["temperature"] == 0.25
    assert 1 <= len(details["scores"]) <= 4 and "Magenta" in details["credit"]
    assert all(0.0 <= s["score"] <= 1.0 for s in details["scores"])
    assert details["partial_span"] in (1.0, 0.84, 0.71, 0.59, 0.5)
    assert result.plan is not None and result.plan.items[0].kind == "rest"


def test_a_gzipped_decoder_is_read_and_a_prompt_without_one_says_how_to_fetch(folder):
    guide = guide_config("sketchrnn", folder=folder, samples=2).build()
    assert sorted(guide.decoders) == ["bird", "cat"]
    assert guide.generate(cat_request("finish the bird")).details["category"] == "bird"
    with pytest.raises(NothingToDrawError, match="autosketch data fetch sketchrnn -c NAME"):
        guide.generate(cat_request("finish the dog"))
    assert decoder_for("complete the two cats", {"cat"}) == "cat" and decoder_for("a tree", {"cat"}) is None


def test_the_config_checks_its_options():
    with pytest.raises(InputError, match="temperature"):
        guide_config("sketchrnn", temperature=0)
    with pytest.raises(InputError, match="samples must be at most 256"):
        guide_config("sketchrnn", samples=1000)
    assert guide_config("sketchrnn").samples == 16


def test_auto_takes_the_sketchrnn_guide_to_finish_a_drawing_with_a_cached_decoder(folder, monkeypatch):
    monkeypatch.setenv("AUTOSKETCH_CACHE", str(folder.parent))
    auto = guide_config("auto", semantic=False).build()
    request = cat_request()
    name, why = auto.choose(request.prompt, request.plan)
    assert name == "sketchrnn" and "decoder" in why
    result = auto.generate(request)
    assert result.details["backend"] == "sketchrnn" and "SketchRNN decoder" in result.details["why"]
    assert auto.choose("give the cat a hat", make_plan("give the cat a hat", request.input_mask))[0] != "sketchrnn"
    monkeypatch.setenv("AUTOSKETCH_CACHE", str(folder.parent / "empty"))
    assert auto.choose(request.prompt, request.plan)[0] == "doodle"


# ---------------------------------------------------------------------- the published decoders


@needs_shared
def test_the_shared_decoders_draw_their_category_at_a_low_temperature():
    """16 unconditional drawings at T = 0.25 each end, and have their category's build:
    a palm tree and a rabbit taller than wide, a bicycle and an ambulance wider than tall
    (a misread decoder scribbles)."""
    build = {"palm_tree": "tall", "rabbit": "tall", "bicycle": "wide", "ambulance": "wide"}
    for path in SHARED_DECODERS:
        decoder = read_decoder(path)
        assert decoder.hidden == 512 and decoder.components == 20
        c, h = decoder.zero_state(16)
        c, h = decoder.step(np.repeat(START[None], 16, axis=0), c, h)
        steps, lengths = decoder.sample(c, h, decoder.max_seq_len, 0.25, np.random.default_rng(0))
        assert (lengths < decoder.max_seq_len).sum() >= 12, path.name
        name = path.name.split(".")[0]
        if name in build:
            aspects = [np.ptp(p, axis=0) for p in (np.cumsum(steps[k, : lengths[k], :2], axis=0) for k in range(16))]
            tall = np.median([a[1] / max(a[0], 1e-6) for a in aspects]) > 1.0
            assert tall == (build[name] == "tall"), name


@needs_shared
def test_a_shared_decoder_finishes_a_bird_on_the_canvas(tmp_path):
    guide = guide_config("sketchrnn", folder=SHARED).build()
    result = guide.generate(cat_request("finish the bird", size=256))
    best = result.details["scores"][0]
    assert result.details["category"] == "bird" and best["on_canvas"] > 0.9 and result.details["new_strokes"] >= 1


def test_decoders_are_frozen_value_objects(folder):
    decoder = read_decoder(folder / "cat.gen.json")
    assert isinstance(decoder, Decoder) and decoder.kernel.shape == (5 + 8, 32) and decoder.max_seq_len == 80


@pytest.mark.slow
def test_the_cli_completes_with_the_sketchrnn_guide_keeping_the_input_byte_for_byte(folder, tmp_path, monkeypatch):
    from typer.testing import CliRunner

    from autosketch.cli import app

    monkeypatch.setenv("AUTOSKETCH_CACHE", str(folder.parent))
    source = tmp_path / "cat.svg"
    elements = ['<polyline points="30,30 50,20 70,30 60,50 40,50 30,30" fill="none" stroke="#222" stroke-width="2"/>',
                '<path d="M35 25 L38 10 L45 22" fill="none" stroke="#222" stroke-width="2"/>']  # fmt: skip
    source.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">' + "".join(elements) + "</svg>")
    out, report = tmp_path / "done.svg", tmp_path / "run.json"
    args = ["complete", source, "-p", "finish the cat", "-o", out, "--guide", "sketchrnn", "--preset", "fast",
            "--iterations", "10", "--report", report, "--quiet"]  # fmt: skip
    result = CliRunner().invoke(app, [str(a) for a in args])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    assert all(e in text for e in elements) and 'data-autosketch="generated"' in text
    guide = json.loads(report.read_text())["guide"]
    assert guide["backend"] == "sketchrnn" and guide["samples"] == 16 and guide["temperature"] == 0.25
    assert guide["decoder"].endswith("cat.gen.json") and guide["scores"]
