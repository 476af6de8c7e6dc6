"""OpenAICritic against a local OpenAI-compatible test double (``critic_doubles.ScriptedServer``).

The double speaks the chat-completions wire protocol on 127.0.0.1; the openai SDK is
the real one. Timeouts and backoffs are tiny, so every test takes well under a second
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
    hostile_code_answer,
    openai_answer,
    openai_error,
    sample_png,
    style_request,
)

pytest.importorskip("openai")

from autosketch.critic.openai_critic import OpenAICritic

PATH = "/v1/chat/completions"


@pytest.fixture(autouse=True)
def _no_openai_environment(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)


def make_critic(server, **options):
    return fast_critic(OpenAICritic, "gpt-4o", f"{server.url}/v1", **options)


def user_parts(received):
    messages = received.json["messages"]
    assert [m["role"] for m in messages] == ["system", "user"]
    return messages[0]["content"], messages[1]["content"]


# ---------------------------------------------------------------------- happy path


def test_describe_style_returns_the_line_and_sends_preamble_image_and_prompt(server):
    server.script(PATH, Reply(200, openai_answer('Style: "minimal line art, thin black lines"\n')))
    critic = make_critic(server)

    assert isinstance(critic, Critic)
    assert critic.describe_style(style_request("a cat on a mat")) == "minimal line art, thin black lines"

    (received,) = server.requests_to(PATH)
    assert received.headers["authorization"] == "Bearer not-needed"  # placeholder for a local server
    body = received.json
    assert body["model"] == "gpt-4o" and body["temperature"] == 0
    assert "response_format" not in body
    system, parts = user_parts(received)
    assert system == STYLE_PREAMBLE
    image, text = parts
    assert image["type"] == "image_url"
    prefix = "data:image/png;base64,"
    assert image["image_url"]["url"].startswith(prefix)
    assert base64.b64decode(image["image_url"]["url"][len(prefix) :]) == sample_png()
    assert text["type"] == "text" and "a cat on a mat" in text["text"]


def test_find_differences_parses_the_json_answer(server):
    server.script(PATH, Reply(200, openai_answer(DIFFERENCES_ANSWER)))
    critic = make_critic(server)

    differences = critic.find_differences(critique_request())

    assert differences == [
        Difference("thickness", "New strokes are about 2.7x thicker.", 1.5, 4.0, 0.9),
        Difference("opacity", "New strokes are faint.", 1.0, 0.4, 1.0),  # severity 3 clamped to 1
    ]
    system, (image, text) = user_parts(server.received[0])
    assert system == DIFFERENCES_PREAMBLE
    assert "blue" in system.lower() and "black" in system.lower() and "json" in system.lower()
    assert image["image_url"]["url"].startswith("data:image/png;base64,")
    assert 'class="input"' in text["text"] and 'class="new"' in text["text"]
    assert "a house and a tree, thin black lines" in text["text"]


def test_json_mode_asks_for_a_json_object_only_when_the_answer_is_json(server):
    server.script(PATH, Reply(200, openai_answer('{"differences": []}')), Reply(200, openai_answer(CODE_ANSWER)))
    critic = make_critic(server, json_mode=True)

    assert critic.find_differences(critique_request()) == []
    critic.write_adjustment(critique_request(), [])

    first, second = server.requests_to(PATH)
    assert first.json["response_format"] == {"type": "json_object"}
    assert "response_format" not in second.json


def test_write_adjustment_returns_the_code_and_sends_everything_the_paper_lists(server):
    server.script(PATH, Reply(200, openai_answer(CODE_ANSWER)))
    critic = make_critic(server)
    differences = [Difference("thickness", "New strokes are 2.7x thicker.", 1.5, 4.0, 0.9)]

    code = critic.write_adjustment(critique_request(notes=("round 1 code raised NameError",)), differences)

    assert code.startswith("def adjust_sketch(sketch):") and "set_width(1.5)" in code
    assert "This makes" not in code
    system, (image, text) = user_parts(server.received[0])
    assert system == CODE_PREAMBLE
    assert base64.b64decode(image["image_url"]["url"].split(",", 1)[1]) == sample_png()
    body = text["text"]
    assert SKELETON.strip() in body  # the skeleton
    assert '<path id="s0" class="input"' in body  # the SVG
    assert "a house and a tree, thin black lines" in body  # the augmented prompt
    assert "New strokes are 2.7x thicker." in body  # the differences
    assert "round 1 code raised NameError" in body  # what happened before


# ---------------------------------------------------------------------- bad answers


def test_malformed_json_is_a_critic_response_error_and_is_kept_in_the_transcript(server):
    server.script(PATH, Reply(200, openai_answer("The new strokes look thicker {thickness: big")))
    critic = make_critic(server)

    with pytest.raises(CriticResponseError, match="no JSON object"):
        critic.find_differences(critique_request())

    (entry,) = critic.transcript
    assert entry["response"].startswith("The new strokes look thicker")
    assert "no JSON object" in entry["error"]


def test_an_answer_without_code_is_a_critic_response_error(server):
    server.script(PATH, Reply(200, openai_answer("I cannot help with that.")))
    with pytest.raises(CriticResponseError, match="no python code block"):
        make_critic(server).write_adjustment(critique_request(), [])


def test_an_empty_message_is_a_critic_response_error(server):
    server.script(PATH, Reply(200, openai_answer(None)))
    with pytest.raises(CriticResponseError, match="empty"):
        make_critic(server).describe_style(style_request())


def test_hostile_code_comes_back_as_text_and_is_not_run(server, tmp_path):
    marker = tmp_path / "pwned"
    answer = hostile_code_answer(str(marker))
    server.script(PATH, Reply(200, openai_answer(answer)))

    code = make_critic(server).write_adjustment(critique_request(), [])

    assert isinstance(code, str)
    assert "os.system('echo pwned')" in code and "subprocess.run" in code
    assert code == answer.split("```python\n", 1)[1].split("```", 1)[0]
    assert not marker.exists()  # returned, never executed: the sandbox runs it elsewhere


# ---------------------------------------------------------------------- failures and retries


def test_a_timeout_is_retried_then_a_clear_error_names_the_server(server):
    server.script(PATH, *[Reply(200, openai_answer("late"), delay=1.5)] * 2)
    critic = make_critic(server, timeout_s=0.25, max_retries=1)

    started = time.monotonic()
    with pytest.raises(CriticUnavailableError) as caught:
        critic.describe_style(style_request())
    assert time.monotonic() - started < 1.5

    message = str(caught.value)
    assert server.url in message and "gpt-4o" in message
    assert "2 attempts" in message and "timeout" in message
    assert len(server.requests_to(PATH)) == 2
    assert [e["error"] for e in critic.transcript] == ["no answer within the 0.25 s timeout"] * 2


def test_a_timeout_then_an_answer_succeeds(server):
    server.script(PATH, Reply(200, openai_answer("late"), delay=1.5), Reply(200, openai_answer("thin lines")))
    critic = make_critic(server, timeout_s=0.25)

    assert critic.describe_style(style_request()) == "thin lines"
    assert [e["request"]["attempt"] for e in critic.transcript] == [1, 2]


def test_http_429_then_200_succeeds_after_one_backoff(server):
    server.script(
        PATH,
        Reply(429, openai_error(429, "Rate limit reached for gpt-4o", "requests")),
        Reply(200, openai_answer("thin lines")),
    )
    critic = make_critic(server, backoff_s=0.02)

    assert critic.describe_style(style_request()) == "thin lines"
    assert critic.sleeps == [0.02]
    first, second = critic.transcript
    assert first["error"] == "HTTP 429: Rate limit reached for gpt-4o" and first["response"] is None
    assert second["error"] is None and second["response"] == "thin lines"


def test_retry_after_is_honoured_up_to_the_cap(server):
    server.script(
        PATH,
        Reply(429, openai_error(429, "slow down"), headers={"Retry-After": "7"}),
        Reply(200, openai_answer("ok")),
        Reply(429, openai_error(429, "slow down"), headers={"Retry-After": "7"}),
        Reply(200, openai_answer("ok")),
    )
    critic = make_critic(server, max_backoff_s=10.0)
    critic.describe_style(style_request())
    capped = make_critic(server, max_backoff_s=0.03)
    capped.describe_style(style_request())

    assert critic.sleeps == [7.0]  # the recorded wait (the test's sleep is shortened)
    assert capped.sleeps == [0.03]


def test_http_500_every_time_gives_up_after_max_retries_naming_the_status(server):
    server.script(PATH, *[Reply(500, openai_error(500, "The server had an error"))] * 3)
    critic = make_critic(server, max_retries=2, backoff_s=0.01)

    with pytest.raises(CriticUnavailableError, match=r"3 attempts .*HTTP 500: The server had an error"):
        critic.find_differences(critique_request())

    assert len(server.requests_to(PATH)) == 3
    assert critic.sleeps == [0.01, 0.02]  # exponential backoff


def test_a_500_with_an_html_body_still_gives_a_one_line_error(server):
    server.script(PATH, Reply(502, "<html><body><h1>502 Bad Gateway</h1>\n</body></html>"))
    with pytest.raises(CriticUnavailableError, match="HTTP 502") as caught:
        make_critic(server, max_retries=0).describe_style(style_request())
    assert "\n" not in str(caught.value)


def test_http_401_is_not_retried_and_says_which_key(server):
    server.script(PATH, Reply(401, openai_error(401, "Incorrect API key provided", "invalid_request_error")))
    critic = make_critic(server)

    with pytest.raises(CriticUnavailableError, match="HTTP 401.*check OPENAI_API_KEY"):
        critic.describe_style(style_request())
    assert len(server.requests_to(PATH)) == 1 and critic.sleeps == []


def test_a_refused_connection_is_named_at_once_not_retried():
    """Nothing listens there (issue 31: 4 attempts took 16.7 s before the fallback)."""
    with ScriptedServer() as gone:
        url = gone.url
    critic = OpenAICritic(base_url=f"{url}/v1", timeout_s=1.0, max_retries=3, backoff_s=5.0)
    with pytest.raises(CriticUnavailableError, match="after 1 attempt .*connection refused") as caught:
        critic.describe_style(style_request())
    assert url in str(caught.value) and len(critic.transcript) == 1


# ---------------------------------------------------------------------- keys and setup


def test_a_missing_key_for_the_official_endpoint_is_a_clear_error():
    with pytest.raises(BackendUnavailableError, match="OPENAI_API_KEY"):
        OpenAICritic("gpt-4o")
    with pytest.raises(BackendUnavailableError, match="OPENAI_API_KEY"):
        OpenAICritic("gpt-4o", base_url="https://api.openai.com/v1")


def test_the_key_comes_from_openai_api_key(server, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-from-env")
    server.script(PATH, Reply(200, openai_answer("thin")))
    critic = make_critic(server)
    critic.describe_style(style_request())

    assert server.received[0].headers["authorization"] == "Bearer sk-test-from-env"
    assert critic.config["key_source"] == "OPENAI_API_KEY"
    assert "sk-test-from-env" not in json.dumps(critic.config) + json.dumps(critic.transcript)


def test_openai_base_url_from_the_environment_is_used(server, monkeypatch):
    monkeypatch.setenv("OPENAI_BASE_URL", f"{server.url}/v1")
    server.script(PATH, Reply(200, openai_answer("thin")))
    critic = OpenAICritic("qwen2.5vl:7b")
    assert critic.describe_style(style_request()) == "thin"
    assert server.received[0].json["model"] == "qwen2.5vl:7b"


def test_without_the_openai_package_the_error_says_what_to_install(monkeypatch):
    monkeypatch.setitem(__import__("sys").modules, "openai", None)
    with pytest.raises(BackendUnavailableError, match=r"pip install 'autosketch\[vlm\]'"):
        OpenAICritic(base_url="http://127.0.0.1:9/v1")


def test_the_transcript_keeps_text_but_only_a_digest_of_the_image(server):
    server.script(PATH, Reply(200, openai_answer(DIFFERENCES_ANSWER)), Reply(200, openai_answer(CODE_ANSWER)))
    critic = make_critic(server)
    request = critique_request()
    differences = critic.find_differences(request)
    critic.write_adjustment(request, differences)

    assert [e["step"] for e in critic.transcript] == ["find_differences", "write_adjustment"]
    for entry in critic.transcript:
        assert set(entry) == {"step", "request", "response", "seconds", "error"}
        assert entry["request"]["image"]["bytes"] == len(sample_png())
        assert len(entry["request"]["image"]["sha256"]) == 64
        assert entry["request"]["endpoint"] == f"{server.url}/v1"
        assert entry["seconds"] >= 0 and entry["error"] is None
    assert critic.transcript[0]["response"] == DIFFERENCES_ANSWER
    assert critic.transcript[1]["request"]["system"] == CODE_PREAMBLE
    dumped = json.dumps(critic.transcript)  # JSON-serialisable for the run report
    assert base64.b64encode(sample_png()).decode()[:40] not in dumped
