"""The vlm guide against local servers on 127.0.0.1 that speak the OpenAI and Gemini wire
protocols (``critic_doubles.ScriptedServer``), with scripted answers; the SDKs are the real ones.

Unit tests here give the guide a stand-in offline fallback; ``test_guide_vlm_e2e`` runs
the pipeline and the CLI with the real one.
"""

import base64
import json
import math

import numpy as np
import pytest

from autosketch.errors import InputError
from autosketch.guide import GuideResult, guide_config
from autosketch.guide.base import GuideRequest
from autosketch.guide.config import VLMGuideConfig
from autosketch.guide.plan import make_plan
from autosketch.guide.vlm_answer import MAX_ANSWER_CHARS, MAX_POINTS, MAX_POINTS_PER_STROKE, MAX_STROKES, parse_strokes
from autosketch.guide.vlm_prompt import CHECK_PREAMBLE, DRAW_PREAMBLE
from autosketch.raster.canvas import CanvasTransform
from autosketch.raster.preview import render_sketch
from autosketch.svg import read_svg
from critic_doubles import Reply, gemini_answer, gemini_error, openai_answer, openai_error, record_sleeps

pytest.importorskip("openai")
pytest.importorskip("google.genai")

from autosketch.guide.vlm import VLMGuide

CASE = __import__("pathlib").Path(__file__).parent / "fixtures" / "cases" / "om_car"
PROMPT = "add the two wheels of the car"
SIZE = 192  # the optimisation canvas of the fast preset
MODEL = "any-model"
PATHS = {"openai": "/v1/chat/completions", "gemini": f"/v1/models/{MODEL}:generateContent"}
ANSWERS = {"openai": openai_answer, "gemini": gemini_answer}
OFFLINE = "offline test double"


def wheel(cx, cy, r=5.0, n=24):
    """A wheel as a closed polyline of ``n`` pieces (user units)."""
    return [
        [round(cx + r * math.cos(t), 2), round(cy + r * math.sin(t), 2)] for t in np.linspace(0, 2 * math.pi, n + 1)
    ]


WHEELS = [wheel(17.3, 50.4), wheel(57.1, 50.4)]
GOOD = json.dumps({"strokes": WHEELS})


@pytest.fixture(autouse=True)
def _no_vlm_environment(monkeypatch):
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL", "GOOGLE_API_KEY", "GEMINI_API_KEY"):
        monkeypatch.delenv(name, raising=False)


def request_for(prompt=PROMPT):
    """A guide request as the pipeline makes it for the car case."""
    sketch = read_svg(CASE / "partial.svg").on_canvas()
    render = render_sketch(sketch, SIZE)
    mask = (1.0 - render.mean(axis=-1)) > 0.25
    canvas = CanvasTransform.fit(sketch.viewbox, SIZE)
    width = float(np.median([s.width for s in sketch.input_strokes])) * canvas.scale
    return GuideRequest(prompt, render, mask, plan=make_plan(prompt, mask), sketch=sketch, line_width_px=width)


def offline(request):
    """The stand-in offline guide: a blank image whose report says it drew."""
    return GuideResult(np.ones_like(request.input_render), {"backend": "stand-in", "why": OFFLINE}, request.plan)


def make_guide(server, kind="openai", **options):
    base = f"{server.url}/v1" if kind == "openai" else server.url
    options = {"vlm_timeout_s": 2.0, "vlm_max_retries": 2, **options}
    settings = VLMGuideConfig(vlm=f"{kind}:{MODEL}", vlm_base_url=base, **options)
    guide = VLMGuide(settings, offline)
    record_sleeps(guide.client)
    return guide


def answer(kind, text):
    return Reply(200, ANSWERS[kind](text, MODEL))


def sent(kind, received):
    """(system text, user text, PNG bytes) of a request on the wire."""
    body = received.json
    if kind == "openai":
        system, user = body["messages"]
        image, text = user["content"]
        url = image["image_url"]["url"]
        assert url.startswith("data:image/png;base64,")
        return system["content"], text["text"], base64.b64decode(url.split(",", 1)[1])
    image, text = body["contents"][0]["parts"]
    return (
        body["systemInstruction"]["parts"][0]["text"],
        text["text"],
        base64.urlsafe_b64decode(image["inlineData"]["data"]),
    )


def ink_near(image, points_user, request, radius_px=2):
    """The share of ``points_user`` with guide ink within ``radius_px``."""
    canvas = CanvasTransform.fit(request.sketch.viewbox, SIZE)
    ink = image.mean(axis=-1) < 0.75
    hits = 0
    for x, y in canvas.to_pixels(np.asarray(points_user)):
        r, c = int(y), int(x)
        hits += bool(ink[max(0, r - radius_px) : r + radius_px + 1, max(0, c - radius_px) : c + radius_px + 1].any())
    return hits / len(points_user)


# ---------------------------------------------------------------------- good answers


@pytest.mark.parametrize("kind", ["openai", "gemini"])
def test_a_good_answer_is_drawn_alone_and_the_request_carries_the_png_prompt_canvas_and_plan(server, kind):
    server.script(PATHS[kind], answer(kind, GOOD))
    request = request_for()
    result = make_guide(server, kind, vlm_rounds=0).generate(request)

    assert result.details["backend"] == "vlm" and result.details["strokes"] == WHEELS
    assert ink_near(result.image, WHEELS[0], request) == 1.0 and ink_near(result.image, WHEELS[1], request) == 1.0
    # The new strokes alone: none of the input's ink (the car's roof) is in the guide.
    assert not (result.image.mean(axis=-1) < 0.75)[request.input_mask & (np.arange(SIZE)[:, None] < SIZE * 0.6)].any()
    (received,) = server.requests_to(PATHS[kind])
    system, text, png = sent(kind, received)
    assert system == DRAW_PREAMBLE and PROMPT in text
    assert "x from 0 to 72, y from 0 to 72" in text and "## Plan" in text
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    exchanges = result.details["exchanges"]
    assert [e["step"] for e in exchanges] == ["draw_guide"] and exchanges[0]["response"] == GOOD


@pytest.mark.parametrize("kind", ["openai", "gemini"])
def test_json_in_a_code_fence_after_a_sentence_is_read(server, kind):
    server.script(PATHS[kind], answer(kind, f"Here are the wheels:\n```json\n{GOOD}\n```\nEnjoy."))
    result = make_guide(server, kind, vlm_rounds=0).generate(request_for())
    assert result.details["strokes"] == WHEELS


def test_the_self_check_round_shows_the_strokes_in_red_and_takes_the_correction(server):
    wrong = json.dumps({"strokes": [wheel(17.3, 30.0)]})
    server.script(PATHS["openai"], answer("openai", wrong), answer("openai", GOOD))
    result = make_guide(server).generate(request_for())

    assert result.details["strokes"] == WHEELS
    assert result.details["rounds"][-1] == {"step": "check", "round": 1, "strokes": 2, "changed": True}
    first, check = server.requests_to(PATHS["openai"])
    system, text, png = sent("openai", check)
    assert system == CHECK_PREAMBLE and json.dumps(wheel(17.3, 30.0), separators=(",", ":")) in text
    assert png != sent("openai", first)[2]  # the strokes are drawn on it


def test_a_self_check_answer_that_cannot_be_used_keeps_the_strokes_before_it(server):
    server.script(PATHS["openai"], answer("openai", GOOD), answer("openai", "They look fine to me!"))
    result = make_guide(server).generate(request_for())
    assert result.details["backend"] == "vlm" and result.details["strokes"] == WHEELS
    assert "no JSON object" in result.details["rounds"][-1]["kept_previous"]


def test_points_off_the_canvas_are_clamped_to_it(server):
    server.script(PATHS["openai"], answer("openai", json.dumps({"strokes": [[[-10, 60], [30, 60], [90, 60]]]})))
    result = make_guide(server, vlm_rounds=0).generate(request_for())
    assert result.details["strokes"] == [[[0.0, 60.0], [30.0, 60.0], [72.0, 60.0]]]
    assert result.details["clamped_points"] == 2


# ---------------------------------------------------------------------- answers that cannot be used


@pytest.mark.parametrize(
    "bad, reason",
    [
        ("I would draw two round wheels under the car.", "no JSON object"),
        ('{"strokes": [[[1, 2], [3, 4]], [[5, 6]', "no JSON object"),
        (json.dumps({"strokes": []}), "no strokes"),
        ("", "empty"),
        (json.dumps({"strokes": [[[1, 2], [3, 4]]] * (MAX_STROKES + 1)}), f"over the limit of {MAX_STROKES}"),
        ('{"strokes": [[[1, 2], [NaN, 4]]]}', "finite"),
    ],
    ids=["prose", "malformed", "empty-list", "empty-text", "huge", "not-finite"],
)
def test_an_answer_that_cannot_be_used_is_asked_again_then_the_offline_guide_draws(server, bad, reason):
    server.script(PATHS["openai"], answer("openai", bad), answer("openai", bad))
    result = make_guide(server).generate(request_for())

    assert result.details["backend"] == "stand-in"
    assert reason in result.details["fallback"] and "offline guide drew" in result.details["fallback"]
    assert result.details["why"] == f"openai:{MODEL} gave no usable strokes; {OFFLINE}"
    retry = server.requests_to(PATHS["openai"])[1]
    assert "Your last answer could not be used" in sent("openai", retry)[1]
    assert len(result.details["exchanges"]) == 2


def test_when_the_offline_guide_cannot_draw_either_the_error_gives_both_reasons(server):
    from autosketch.errors import NothingToDrawError

    def nothing(request):
        raise NothingToDrawError("no offline guide can draw it")

    server.script(PATHS["openai"], *[answer("openai", "No.")] * 2)
    guide = make_guide(server)
    guide.offline = nothing
    with pytest.raises(NothingToDrawError, match="gave no usable strokes .*no JSON object.*no offline guide can draw"):
        guide.generate(request_for())


def test_a_bad_answer_then_a_good_one_is_used(server):
    server.script(PATHS["openai"], answer("openai", "Sure! Two wheels."), answer("openai", GOOD))
    result = make_guide(server, vlm_rounds=0).generate(request_for())
    assert result.details["strokes"] == WHEELS and result.details["rounds"][0]["asks"] == 2


@pytest.mark.parametrize(
    "strokes, reason",
    [
        ([[[1, 2]]], "has 1 point;"),
        ([[[0, 0]] * (MAX_POINTS_PER_STROKE + 1)], f"a stroke takes 2 to {MAX_POINTS_PER_STROKE}"),
        ([[[0, 0], [1, 1]] * 200] * 20, f"over the limit of {MAX_POINTS}"),
        ([[[True, 2], [3, 4]]], "finite numbers"),
        ([[[1, 2, 3], [3, 4]]], "finite numbers"),
        ([[[-5, -5], [-1, -9]]], "outside the canvas"),
    ],
)
def test_the_answer_rules_name_what_is_wrong(strokes, reason):
    from autosketch.errors import VLMResponseError
    from autosketch.sketch import ViewBox

    with pytest.raises(VLMResponseError, match=reason):
        parse_strokes(json.dumps({"strokes": strokes}), ViewBox(0, 0, 72, 72))


def test_an_answer_over_the_size_limit_is_refused_unread():
    from autosketch.errors import VLMResponseError
    from autosketch.sketch import ViewBox

    with pytest.raises(VLMResponseError, match="characters, over the limit"):
        parse_strokes(" " * (MAX_ANSWER_CHARS + 1) + GOOD, ViewBox(0, 0, 72, 72))


# ---------------------------------------------------------------------- servers that fail


def test_a_slow_server_times_out_and_the_offline_guide_draws(server):
    server.script(PATHS["openai"], Reply(200, openai_answer(GOOD), delay=5.0))
    result = make_guide(server, vlm_timeout_s=0.3, vlm_max_retries=0).generate(request_for())
    assert result.details["backend"] == "stand-in" and "timeout" in result.details["fallback"]


@pytest.mark.parametrize("kind", ["openai", "gemini"])
def test_http_429_then_a_good_answer_succeeds_after_one_backoff(server, kind):
    busy = (
        openai_error(429, "Rate limit reached")
        if kind == "openai"
        else gemini_error(429, "Quota", "RESOURCE_EXHAUSTED")
    )
    server.script(PATHS[kind], Reply(429, busy, headers={"Retry-After": "0"}), answer(kind, GOOD))
    guide = make_guide(server, kind, vlm_rounds=0)
    result = guide.generate(request_for())
    assert result.details["strokes"] == WHEELS and len(guide.client.sleeps) == 1


@pytest.mark.parametrize("kind", ["openai", "gemini"])
def test_http_500_every_time_gives_up_after_the_retries_and_the_offline_guide_draws(server, kind):
    failing = (
        openai_error(500, "The server had an error") if kind == "openai" else gemini_error(500, "Oops", "INTERNAL")
    )
    server.script(PATHS[kind], *[Reply(500, failing)] * 3)
    result = make_guide(server, kind).generate(request_for())
    assert result.details["backend"] == "stand-in"
    assert "after 3 attempts" in result.details["fallback"] and "HTTP 500" in result.details["fallback"]
    assert "guide" in result.details["fallback"] and len(server.requests_to(PATHS[kind])) == 3


# ---------------------------------------------------------------------- options


@pytest.mark.parametrize(
    "options, message",
    [
        ({}, "needs vlm="),
        ({"vlm": "claude:opus"}, "openai:MODEL or gemini:MODEL"),
        ({"vlm": "openai:"}, "openai:MODEL or gemini:MODEL"),
        ({"vlm": "openai:m", "vlm_rounds": 9}, "vlm_rounds"),
        ({"vlm": "openai:m", "vlm_base_url": "ftp://x"}, "base_url"),
    ],
)
def test_bad_vlm_options_are_one_clear_error(options, message):
    with pytest.raises(InputError, match=message):
        guide_config("vlm", **options)


def test_the_auto_guide_takes_the_vlm_only_when_one_is_named():
    named = guide_config("auto", vlm="openai:gpt-4o", vlm_base_url="http://127.0.0.1:9/v1").build()
    assert named.choose(PROMPT)[0] in ("vlm", "controlnet")
    assert guide_config("auto").build().choose(PROMPT)[0] not in ("vlm",)


def test_a_vlm_critic_names_the_auto_guides_vlm():
    from autosketch.backends import backend_configs

    built = backend_configs("auto", "openai:local-model", base_url="http://127.0.0.1:9/v1").build()
    assert built.guide.settings.vlm == "openai:local-model"
    assert built.guide.settings.vlm_base_url == "http://127.0.0.1:9/v1"
    assert backend_configs("auto", "analytic").build().guide.settings.vlm is None


def test_the_official_api_without_a_key_is_a_clear_error():
    from autosketch.errors import BackendUnavailableError

    with pytest.raises(BackendUnavailableError, match="openai:gpt-4o guide needs an OpenAI API key"):
        guide_config("vlm", vlm="openai:gpt-4o").build()
