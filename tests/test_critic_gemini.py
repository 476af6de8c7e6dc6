"""GeminiCritic against a local test double of the Gemini API (``critic_doubles.ScriptedServer``).

The double speaks the ``generateContent`` wire protocol on 127.0.0.1; google-genai is
the real SDK. Timeouts and backoffs are tiny, so every test takes well under a second
or two.
"""

import base64
import json
import time

import pytest

from autosketch.critic.base import Critic, Difference
from autosketch.critic.prompts import CODE_PREAMBLE, DIFFERENCES_PREAMBLE, STYLE_PREAMBLE
from autosketch.critic.remote import CriticUnavailableError
from autosketch.errors import BackendUnavailableError, CriticResponseError
from critic_doubles import (
    CODE_ANSWER,
    DIFFERENCES_ANSWER,
    SKELETON,
    Reply,
    ScriptedServer,
    critique_request,
    fast_critic,
    gemini_answer,
    gemini_blocked,
    gemini_error,
    hostile_code_answer,
    sample_png,
    style_request,
)

pytest.importorskip("google.genai")

from autosketch.critic.gemini_critic import GeminiCritic

PATH = "/v1/models/gemini-2.0-flash:generateContent"


@pytest.fixture(autouse=True)
def _no_gemini_environment(monkeypatch):
    for name in ("GEMINI_API_KEY", "GOOGLE_API_KEY", "GOOGLE_GENAI_API_VERSION", "GOOGLE_GENAI_USE_VERTEXAI"):
        monkeypatch.delenv(name, raising=False)


def make_critic(server, **options):
    return fast_critic(GeminiCritic, "gemini-2.0-flash", server.url, **options)


def parts_of(received):
    body = received.json
    (content,) = body["contents"]
    assert content["role"] == "user"
    system = "".join(p["text"] for p in body["systemInstruction"]["parts"])
    return system, content["parts"]


def inline_png(part):
    """The PNG bytes of an inline-data part (the SDK sends URL-safe base64)."""
    blob = part["inlineData"]
    assert blob.get("mimeType", blob.get("mime_type")) == "image/png"
    return base64.urlsafe_b64decode(blob["data"])


# ---------------------------------------------------------------------- happy path


def test_describe_style_returns_the_line_and_sends_preamble_image_and_prompt(server):
    server.script(PATH, Reply(200, gemini_answer("minimal line art, thin black lines\n")))
    critic = make_critic(server)

    assert isinstance(critic, Critic)
    assert critic.describe_style(style_request("a cat on a mat")) == "minimal line art, thin black lines"

    (received,) = server.requests_to(PATH)
    assert received.headers["x-goog-api-key"] == "not-needed"  # placeholder for a base_url server
    system, (image, text) = parts_of(received)
    assert system == STYLE_PREAMBLE
    assert inline_png(image) == sample_png()
    assert "a cat on a mat" in text["text"]
    config = received.json["generationConfig"]
    assert config["temperature"] == 0 and config["maxOutputTokens"] == 4096
    assert "responseMimeType" not in config


def test_find_differences_parses_the_json_answer(server):
    server.script(PATH, Reply(200, gemini_answer(DIFFERENCES_ANSWER)))
    critic = make_critic(server)

    differences = critic.find_differences(critique_request())

    assert differences == [
        Difference("thickness", "New strokes are about 2.7x thicker.", 1.5, 4.0, 0.9),
        Difference("opacity", "New strokes are faint.", 1.0, 0.4, 1.0),
    ]
    system, (image, text) = parts_of(server.received[0])
    assert system == DIFFERENCES_PREAMBLE
    assert inline_png(image) == sample_png()
    assert 'class="input"' in text["text"] and 'class="new"' in text["text"]


def test_json_mode_sets_the_json_mime_type_for_differences_only(server):
    server.script(PATH, Reply(200, gemini_answer('{"differences": []}')), Reply(200, gemini_answer(CODE_ANSWER)))
    critic = make_critic(server, json_mode=True)

    assert critic.find_differences(critique_request()) == []
    critic.write_adjustment(critique_request(), [])

    first, second = server.requests_to(PATH)
    assert first.json["generationConfig"]["responseMimeType"] == "application/json"
    assert "responseMimeType" not in second.json["generationConfig"]


def test_write_adjustment_returns_the_code_and_sends_everything_the_paper_lists(server):
    server.script(PATH, Reply(200, gemini_answer(CODE_ANSWER)))
    critic = make_critic(server)
    differences = [Difference("thickness", "New strokes are 2.7x thicker.", 1.5, 4.0, 0.9)]

    code = critic.write_adjustment(critique_request(), differences)

    assert code.startswith("def adjust_sketch(sketch):") and "set_opacity(1.0)" in code
    system, (image, text) = parts_of(server.received[0])
    assert system == CODE_PREAMBLE
    assert inline_png(image) == sample_png()
    body = text["text"]
    assert SKELETON.strip() in body
    assert '<path id="s2" class="new"' in body
    assert "a house and a tree, thin black lines" in body
    assert "New strokes are 2.7x thicker." in body


def test_api_version_picks_the_path(server):
    server.script("/v1beta/models/gemini-2.5-pro:generateContent", Reply(200, gemini_answer("thin")))
    critic = GeminiCritic("gemini-2.5-pro", base_url=server.url, api_version="v1beta")
    assert critic.describe_style(style_request()) == "thin"


# ---------------------------------------------------------------------- bad answers


def test_malformed_json_is_a_critic_response_error(server):
    server.script(PATH, Reply(200, gemini_answer('{"differences": [{"property": "thickness", ')))
    critic = make_critic(server)

    with pytest.raises(CriticResponseError, match="no JSON object"):
        critic.find_differences(critique_request())
    assert "no JSON object" in critic.transcript[-1]["error"]


def test_a_blocked_prompt_is_a_critic_response_error_naming_the_reason(server):
    server.script(PATH, Reply(200, gemini_blocked()))
    critic = make_critic(server)
    with pytest.raises(CriticResponseError, match="SAFETY"):
        critic.describe_style(style_request())
    assert "SAFETY" in critic.transcript[-1]["error"]


def test_hostile_code_comes_back_as_text_and_is_not_run(server, tmp_path):
    marker = tmp_path / "pwned"
    answer = hostile_code_answer(str(marker))
    server.script(PATH, Reply(200, gemini_answer(answer)))

    code = make_critic(server).write_adjustment(critique_request(), [])

    assert isinstance(code, str) and "subprocess.run" in code and "os.system" in code
    assert not marker.exists()


# ---------------------------------------------------------------------- failures and retries


def test_a_timeout_is_retried_then_a_clear_error_names_the_server(server):
    # google-genai sends its timeout in whole milliseconds, and the server sleeps past it.
    server.script(PATH, *[Reply(200, gemini_answer("late"), delay=1.5)] * 2)
    critic = make_critic(server, timeout_s=0.25, max_retries=1)

    started = time.monotonic()
    with pytest.raises(CriticUnavailableError) as caught:
        critic.describe_style(style_request())
    assert time.monotonic() - started < 1.5

    message = str(caught.value)
    assert server.url in message and "gemini-2.0-flash" in message
    assert "2 attempts" in message and "timeout" in message
    assert len(server.requests_to(PATH)) == 2


def test_http_429_then_200_succeeds_after_one_backoff(server):
    server.script(
        PATH,
        Reply(429, gemini_error(429, "Resource has been exhausted (e.g. check quota).", "RESOURCE_EXHAUSTED")),
        Reply(200, gemini_answer("thin lines")),
    )
    critic = make_critic(server, backoff_s=0.02)

    assert critic.describe_style(style_request()) == "thin lines"
    assert critic.sleeps == [0.02]
    first, second = critic.transcript
    assert first["error"].startswith("HTTP 429: RESOURCE_EXHAUSTED Resource has been exhausted")
    assert second["error"] is None and second["response"] == "thin lines"


def test_http_500_every_time_gives_up_after_max_retries_naming_the_status(server):
    server.script(PATH, *[Reply(500, gemini_error(500, "An internal error has occurred.", "INTERNAL"))] * 3)
    critic = make_critic(server, max_retries=2)

    with pytest.raises(CriticUnavailableError, match=r"3 attempts .*HTTP 500: INTERNAL An internal error"):
        critic.write_adjustment(critique_request(), [])
    assert len(server.requests_to(PATH)) == 3
    assert critic.sleeps == [0.01, 0.02]


def test_http_403_is_not_retried_and_says_which_key(server):
    server.script(PATH, Reply(403, gemini_error(403, "Permission denied.", "PERMISSION_DENIED")))
    critic = make_critic(server)
    with pytest.raises(CriticUnavailableError, match="HTTP 403.*GEMINI_API_KEY"):
        critic.describe_style(style_request())
    assert len(server.requests_to(PATH)) == 1


# ---------------------------------------------------------------------- keys and setup


def test_a_missing_key_for_the_official_endpoint_is_a_clear_error():
    with pytest.raises(BackendUnavailableError, match="GEMINI_API_KEY or GOOGLE_API_KEY"):
        GeminiCritic()


@pytest.mark.parametrize(
    ("environment", "expected"),
    [
        ({"GEMINI_API_KEY": "gemini-key"}, "gemini-key"),
        ({"GOOGLE_API_KEY": "google-key"}, "google-key"),
        ({"GEMINI_API_KEY": "gemini-key", "GOOGLE_API_KEY": "google-key"}, "google-key"),  # the SDK's order
    ],
)
def test_the_key_comes_from_the_environment(server, monkeypatch, environment, expected):
    for name, value in environment.items():
        monkeypatch.setenv(name, value)
    server.script(PATH, Reply(200, gemini_answer("thin")))
    critic = make_critic(server)
    critic.describe_style(style_request())
    assert server.received[0].headers["x-goog-api-key"] == expected
    assert expected not in json.dumps(critic.config) + json.dumps(critic.transcript)


def test_vertex_ai_environment_is_ignored(server, monkeypatch):
    monkeypatch.setenv("GOOGLE_GENAI_USE_VERTEXAI", "true")
    server.script(PATH, Reply(200, gemini_answer("thin")))
    assert make_critic(server).describe_style(style_request()) == "thin"


def test_without_google_genai_the_error_says_what_to_install(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "google.genai", None)
    with pytest.raises(BackendUnavailableError, match=r"pip install 'autosketch\[vlm\]'"):
        GeminiCritic(base_url="http://127.0.0.1:9")


def test_the_transcript_keeps_text_but_only_a_digest_of_the_image(server):
    server.script(PATH, Reply(200, gemini_answer(DIFFERENCES_ANSWER)))
    critic = make_critic(server)
    critic.find_differences(critique_request())

    (entry,) = critic.transcript
    assert entry["step"] == "find_differences" and entry["error"] is None
    assert entry["request"]["backend"] == "gemini" and entry["request"]["endpoint"] == server.url
    assert entry["request"]["image"]["bytes"] == len(sample_png())
    assert entry["request"]["system"] == DIFFERENCES_PREAMBLE
    assert entry["response"] == DIFFERENCES_ANSWER
    dumped = json.dumps(critic.transcript)
    assert base64.urlsafe_b64encode(sample_png()).decode()[:40] not in dumped


def test_a_refused_connection_is_named_at_once_not_retried():
    """Nothing listens there: one attempt, then the fallback's turn (issue 31)."""
    with ScriptedServer() as gone:
        url = gone.url
    critic = GeminiCritic(base_url=url, api_key="test-key", timeout_s=1.0, max_retries=3, backoff_s=5.0)
    with pytest.raises(CriticUnavailableError, match="after 1 attempt .*connection refused"):
        critic.describe_style(style_request())
    assert len(critic.transcript) == 1
