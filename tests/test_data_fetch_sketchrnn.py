"""``autosketch data fetch sketchrnn``: decoders from a local stand-in of Magenta's bucket.

``Bucket`` is a test double of the bucket's URL layout: a ``ThreadingHTTPServer`` on an
ephemeral port of 127.0.0.1 that answers ``GET /quickdraw-models/sketchRNN/large_models/
<name>.gen.json`` with the file (``Content-Length``), or an XML 404 for a missing object,
and stops by itself after ``lifetime_s`` seconds. The decoders are tiny ones in the
published format (``data.sketchrnn.tiny_decoder_json``).
"""

from __future__ import annotations

import json
import socket
import time
from http.server import BaseHTTPRequestHandler
from pathlib import Path
from typing import Any, Self

import pytest
from typer.testing import CliRunner

from autosketch.cli import EXIT_USER_ERROR, app
from autosketch.data.sketchrnn import (
    DECODER_URL,
    cached_decoders,
    decoder_url,
    fetch_decoders,
    read_weights,
    sketchrnn_folder,
    tiny_decoder_json,
)
from autosketch.errors import BackendUnavailableError, InputError
from local_server import LocalServer

PREFIX = "/quickdraw-models/sketchRNN/large_models/"
runner = CliRunner()


class Bucket:
    """The bucket's stand-in (a context manager); ``files``: file name -> bytes."""

    def __init__(self, files: dict[str, bytes], lifetime_s: float = 30.0) -> None:
        self.files, self.lifetime_s = files, lifetime_s
        self.requests: list[str] = []

    def __enter__(self) -> Self:
        bucket = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, format: str, *args: Any) -> None:
                pass

            def do_GET(self) -> None:
                bucket.requests.append(self.path)
                body = bucket.files.get(self.path.removeprefix(PREFIX)) if self.path.startswith(PREFIX) else None
                status = 200 if body is not None else 404
                if body is None:
                    body = b"<?xml version='1.0' encoding='UTF-8'?><Error><Code>NoSuchKey</Code></Error>"
                self.send_response(status)
                self.send_header("Content-Length", str(len(body)))
                self.send_header("Content-Type", "application/json" if status == 200 else "application/xml")
                self.end_headers()
                self.wfile.write(body)

        self._server = LocalServer(Handler, self.lifetime_s)
        self._server.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self._server.stop()

    @property
    def base_url(self) -> str:
        return self._server.url + PREFIX.rstrip("/")


def decoder_bytes(name: str) -> bytes:
    return json.dumps(tiny_decoder_json(name)).encode()


@pytest.fixture(autouse=True)
def cache(monkeypatch, tmp_path) -> Path:
    """The cache in a temporary folder; no proxy for 127.0.0.1."""
    monkeypatch.setenv("AUTOSKETCH_CACHE", str(tmp_path / "cache"))
    for name in ("http_proxy", "HTTP_PROXY", "https_proxy", "HTTPS_PROXY", "all_proxy", "ALL_PROXY"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("no_proxy", "127.0.0.1,localhost")
    return tmp_path / "cache" / "sketchrnn"


def invoke(*args: object):
    return runner.invoke(app, [str(a) for a in args])


def error_line(result) -> str:
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.exit_code == EXIT_USER_ERROR, (result.exit_code, result.output)
    assert len(lines) == 1 and lines[-1].startswith("error: "), result.stderr
    return lines[-1]


def closed_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def test_the_decoders_live_in_the_one_cache_root_under_the_buckets_names(cache):
    assert sketchrnn_folder() == cache
    assert decoder_url("palm tree") == f"{DECODER_URL}/palm_tree.gen.json"
    assert decoder_url("Bear") == "https://storage.googleapis.com/quickdraw-models/sketchRNN/large_models/bear.gen.json"


def test_the_cli_fetches_decoders_into_the_cache_once_and_lists_them(cache):
    files = {"bear.gen.json": decoder_bytes("bear"), "palm_tree.gen.json": decoder_bytes("palm_tree")}
    with Bucket(files) as bucket:
        first = invoke("data", "fetch", "sketchrnn", "-c", "bear,palm tree", "--base-url", bucket.base_url)
        again = invoke("data", "fetch", "sketchrnn", "-c", "bear", "--base-url", bucket.base_url)
    assert first.exit_code == 0, first.output
    assert "bear: 0.0 MB, downloaded" in first.stdout and "Apache-2.0" in first.stdout
    assert (cache / "bear.gen.json").read_bytes() == files["bear.gen.json"]
    assert read_weights(cache / "palm_tree.gen.json").name == "palm_tree"
    assert "bear: 0.0 MB, cached" in again.stdout and len(bucket.requests) == 2
    assert sorted(p.name for p in cache.iterdir()) == ["bear.gen.json", "palm_tree.gen.json"]  # no temporary left
    listed = invoke("data", "list", "sketchrnn")
    assert listed.exit_code == 0 and "palm tree: palm_tree.gen.json" in listed.stdout
    assert cached_decoders() == {"bear": cache / "bear.gen.json", "palm tree": cache / "palm_tree.gen.json"}


def test_a_gzipped_decoder_in_the_cache_is_found_too(cache):
    import gzip

    cache.mkdir(parents=True)
    (cache / "cat.gen.json.gz").write_bytes(gzip.compress(decoder_bytes("cat")))
    assert cached_decoders() == {"cat": cache / "cat.gen.json.gz"}
    assert read_weights(cache / "cat.gen.json.gz").w_h.shape == (8, 32)


def test_offline_is_one_quick_error_line_exit_2_and_no_file(cache):
    port = closed_port()
    started = time.monotonic()
    line = error_line(invoke("data", "fetch", "sketchrnn", "-c", "cat", "--base-url", f"http://127.0.0.1:{port}/x"))
    assert time.monotonic() - started < 5.0
    assert line.startswith(f"error: cannot reach 127.0.0.1:{port} to fetch the decoder of 'cat' (Connection refused)")
    assert "check the internet connection" in line and "--base-url" in line
    assert not cache.exists() or not any(cache.iterdir())


def test_a_missing_decoder_or_category_says_what_to_do(cache):
    with Bucket({}) as bucket:
        line = error_line(invoke("data", "fetch", "sketchrnn", "-c", "cat", "--base-url", bucket.base_url))
    assert "HTTP 404: there is no SketchRNN decoder of 'cat' there" in line
    line = error_line(invoke("data", "fetch", "sketchrnn", "-c", "unicornz"))
    assert "unknown Quick, Draw! category 'unicornz'" in line
    line = error_line(invoke("data", "fetch", "sketchrnn", "-c", "cat", "-n", "5"))
    assert "--per-category is for quickdraw" in line


@pytest.mark.parametrize(
    "body, why",
    [
        (b"<html>login</html>", "not JSON"),
        (json.dumps([{"scale_factor": 1.0, "max_seq_len": 9}, [], []]).encode(), "expected 5 shapes"),
        (b'[{"scale_factor": 70, "max_seq_len": 9}, [[1],[1],[1],[1],[1]], ["AAA=","","","",""]]', "weights 2"),
    ],
)
def test_what_is_no_decoder_is_refused_and_nothing_is_kept(cache, body, why):
    with Bucket({"cat.gen.json": body}) as bucket, pytest.raises(BackendUnavailableError) as info:
        fetch_decoders(["cat"], base_url=bucket.base_url)
    assert "refused the decoder of 'cat'" in str(info.value) and why in str(info.value)
    assert list(cache.iterdir()) == []


def test_a_body_past_the_size_cap_is_refused_and_not_kept(cache):
    with Bucket({"cat.gen.json": decoder_bytes("cat")}) as bucket, pytest.raises(BackendUnavailableError) as info:
        fetch_decoders(["cat"], base_url=bucket.base_url, max_bytes=100)
    assert "more than 100 bytes" in str(info.value)
    assert list(cache.iterdir()) == []


def test_a_bad_base_url_is_refused_before_any_download():
    with pytest.raises(InputError, match="http:// or https://"):
        fetch_decoders(["cat"], base_url="ftp://example.org/models")
