"""``autosketch data fetch quickdraw``: downloads from a local stand-in of the Quick, Draw! bucket.

``Bucket`` is a test double of the bucket's wire protocol and URL layout: a
``ThreadingHTTPServer`` on an ephemeral port of 127.0.0.1 that answers
``GET /quickdraw_dataset/full/simplified/<category, URL-quoted>.ndjson`` with the file,
``Content-Length``, ``Range: bytes=N-`` (206 with ``Content-Range``, or 416 past the end)
and an XML 404 for a missing object, like the real bucket. Knobs break it on purpose:
drop the connection mid-file once, announce a wrong size, serve a scripted reply (an HTML
page, a 503), send the file over and over without a Content-Length (``endless``, up to
``ENDLESS_BYTES``) or a byte at a time (``trickle_s`` between bytes). It records each request's path and Range, and stops by itself after
``lifetime_s`` seconds. The category files are generated here (a few dozen drawings each).
"""

from __future__ import annotations

import gzip
import json
import random
import socket
import threading
import time
import urllib.parse
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler
from pathlib import Path
from typing import Any, Self

import pytest
from typer.testing import CliRunner

from autosketch.cli import EXIT_USER_ERROR, app
from autosketch.data import download
from autosketch.data.cache import cache_root
from autosketch.data.categories import CATEGORIES
from autosketch.data.download import fetch_categories
from autosketch.data.ndjson import parse_drawing
from autosketch.data.quickdraw import BASE_URL, cached_categories, category_name, category_url, load_category
from autosketch.errors import BackendUnavailableError, InputError
from local_server import LocalServer

PREFIX = "/quickdraw_dataset/full/simplified/"
# What an endless body sends at most (the client under test stops far earlier).
ENDLESS_BYTES = 64 << 20
SUBSET = Path(__file__).resolve().parents[2] / "shared" / "data" / "quickdraw" / "quickdraw-simplified-344x25.ndjson.gz"
runner = CliRunner()


def drawings_file(category: str, count: int, seed: int = 0) -> bytes:
    """``count`` made-up drawings of ``category`` in the simplified format, one JSON object a line."""
    rng = random.Random(f"{category}-{seed}")
    lines = []
    for index in range(count):
        strokes = []
        for _ in range(rng.randint(1, 4)):
            points = rng.randint(2, 12)
            strokes.append([[rng.randint(0, 255) for _ in range(points)], [rng.randint(0, 255) for _ in range(points)]])
        record = {
            "word": category,
            "countrycode": rng.choice(["GB", "US", "DE", "BR"]),
            "timestamp": f"2017-03-{1 + index % 28:02d} 21:12:07.26604 UTC",
            "recognized": rng.random() < 0.9,
            "key_id": str(5_000_000_000_000_000 + rng.randrange(10**15)),
            "drawing": strokes,
        }
        lines.append(json.dumps(record, separators=(",", ":")))
    return ("\n".join(lines) + "\n").encode("utf-8")


@dataclass
class Reply:
    """A scripted answer that replaces the file's."""

    status: int
    body: bytes
    content_type: str = "application/octet-stream"


@dataclass
class Bucket:
    """The bucket's stand-in (a context manager); ``files``: category -> bytes."""

    files: dict[str, bytes]
    lifetime_s: float = 30.0
    drop_after: dict[str, int] = field(default_factory=dict)  # send this many bytes once, then close
    announce_extra: dict[str, int] = field(default_factory=dict)  # Content-Length this much too large
    replies: dict[str, Reply] = field(default_factory=dict)  # every GET of the category gets this
    ignore_range: bool = False
    endless: set[str] = field(default_factory=set)  # the file again and again, no Content-Length
    trickle_s: dict[str, float] = field(default_factory=dict)  # one byte, then this many seconds' wait
    requests: list[tuple[str, str | None]] = field(default_factory=list)  # (path, Range header)

    def __enter__(self) -> Self:
        self._lock = threading.Lock()
        self._server = LocalServer(self._handler(), self.lifetime_s)
        self._server.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self._server.stop()

    @property
    def base_url(self) -> str:
        return self._server.url + PREFIX.rstrip("/")

    def ranges(self, category: str) -> list[str | None]:
        path = PREFIX + urllib.parse.quote(category) + ".ndjson"
        return [wanted for got, wanted in self.requests if got == path]

    def _handler(self) -> type[BaseHTTPRequestHandler]:
        bucket = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, format: str, *args: Any) -> None:
                pass

            def do_GET(self) -> None:
                wanted = self.headers.get("Range")
                with bucket._lock:
                    bucket.requests.append((self.path, wanted))
                name = urllib.parse.unquote(self.path[len(PREFIX) :]).removesuffix(".ndjson")
                if not self.path.startswith(PREFIX) or not self.path.endswith(".ndjson") or name not in bucket.files:
                    missing = b"<?xml version='1.0' encoding='UTF-8'?><Error><Code>NoSuchKey</Code>"
                    self._send(404, missing + b"<Message>The specified key does not exist.</Message></Error>", {})
                    return
                if name in bucket.endless or name in bucket.trickle_s:
                    self._stream(bucket.files[name], name in bucket.endless, bucket.trickle_s.get(name, 0.0))
                    return
                if name in bucket.replies:
                    reply = bucket.replies[name]
                    self._send(reply.status, reply.body, {"Content-Type": reply.content_type})
                    return
                body = bucket.files[name]
                status, headers = 200, {"Content-Type": "application/x-ndjson"}
                if wanted and not bucket.ignore_range:
                    start = int(wanted.removeprefix("bytes=").split("-")[0])
                    if start >= len(body):
                        self._send(416, b"", {"Content-Range": f"bytes */{len(body)}"})
                        return
                    status, headers["Content-Range"] = 206, f"bytes {start}-{len(body) - 1}/{len(body)}"
                    body = body[start:]
                length = len(body) + bucket.announce_extra.get(name, 0)
                with bucket._lock:
                    cut = bucket.drop_after.pop(name, None)
                self._send(status, body if cut is None else body[:cut], headers, length)

            def _stream(self, body: bytes, endless: bool, pause_s: float) -> None:
                """Send ``body`` (again and again when ``endless``) until the client stops reading,
                ``ENDLESS_BYTES`` are out or the bucket's lifetime ends; ``pause_s`` after each byte."""
                self.close_connection = True
                self.send_response(200)
                self.send_header("Content-Type", "application/x-ndjson")
                self.end_headers()  # no Content-Length: the body ends when the connection closes
                sent, ends = 0, time.monotonic() + bucket.lifetime_s
                step = 1 if pause_s else len(body)
                try:
                    while sent < ENDLESS_BYTES and time.monotonic() < ends:
                        piece = (
                            (body * 2)[sent % len(body) : sent % len(body) + step]
                            if endless
                            else body[sent : sent + step]
                        )
                        if not piece:
                            return
                        self.wfile.write(piece)
                        self.wfile.flush()
                        sent += len(piece)
                        time.sleep(pause_s)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up: what is tested

            def _send(self, status: int, body: bytes, headers: dict[str, str], length: int | None = None) -> None:
                try:
                    self.send_response(status)
                    headers.setdefault("Content-Type", "application/xml; charset=UTF-8")
                    for name, value in headers.items():
                        self.send_header(name, value)
                    self.send_header("Content-Length", str(len(body) if length is None else length))
                    self.end_headers()
                    self.wfile.write(body)
                    self.wfile.flush()
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client stopped reading (--per-category)
                if length is not None and length != len(body):
                    self.close_connection = True  # the rest never comes: the client sees the connection close

        return Handler


FILES = {
    "cat": drawings_file("cat", 40),
    "tree": drawings_file("tree", 30),
    "The Eiffel Tower": drawings_file("The Eiffel Tower", 12),
}


def first_lines(data: bytes, count: int) -> bytes:
    return b"".join(data.splitlines(keepends=True)[:count])


@pytest.fixture(autouse=True)
def quick(monkeypatch, tmp_path):
    """No waits between resumes; the cache in a temporary folder; no proxy for 127.0.0.1."""
    monkeypatch.setattr(download, "RETRY_WAIT_S", 0.0)
    monkeypatch.setenv("AUTOSKETCH_CACHE", str(tmp_path / "cache"))
    for name in ("http_proxy", "HTTP_PROXY", "https_proxy", "HTTPS_PROXY", "all_proxy", "ALL_PROXY"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("no_proxy", "127.0.0.1,localhost")


@pytest.fixture
def bucket():
    with Bucket({name: data for name, data in FILES.items()}) as double:
        yield double


def folder(tmp_path: Path) -> Path:
    return tmp_path / "cache" / "quickdraw"


def leftovers(tmp_path: Path, category: str) -> list[str]:
    return sorted(p.name for p in folder(tmp_path).glob(f"{category}.*"))


def closed_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def invoke(*args: object):
    return runner.invoke(app, [str(a) for a in args])


def error_line(result) -> str:
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.exit_code == EXIT_USER_ERROR, (result.exit_code, result.output)
    assert len(lines) == 1 and lines[-1].startswith("error: "), result.stderr
    return lines[-1]


# ---------------------------------------------------------------------- the category list and the URL layout


def test_the_package_ships_the_345_categories_with_the_bucket_urls():
    assert len(CATEGORIES) == len(set(CATEGORIES)) == 345
    assert {"cat", "tree", "The Eiffel Tower", "t-shirt", "teddy-bear", "zigzag"} <= set(CATEGORIES)
    assert category_url("The Eiffel Tower") == (
        "https://storage.googleapis.com/quickdraw_dataset/full/simplified/The%20Eiffel%20Tower.ndjson"
    )
    assert category_url("the eiffel  tower", "http://mirror/x/") == "http://mirror/x/The%20Eiffel%20Tower.ndjson"
    assert BASE_URL.endswith("/quickdraw_dataset/full/simplified")


@pytest.mark.skipif(not SUBSET.is_file(), reason="needs ../shared/data/quickdraw")
def test_every_category_of_the_shared_subset_is_in_the_list():
    with gzip.open(SUBSET, "rt", encoding="utf-8") as lines:
        words = {json.loads(line)["word"] for line in lines}
    assert len(words) == 344 and words <= set(CATEGORIES)


def test_the_cache_folder_is_autosketch_cache_else_platformdirs(monkeypatch, tmp_path):
    assert cache_root() == tmp_path / "cache"
    monkeypatch.delenv("AUTOSKETCH_CACHE")
    import platformdirs

    assert cache_root() == Path(platformdirs.user_cache_dir("autosketch"))


def test_category_names_forgive_case_dashes_and_spaces_and_suggest_close_ones():
    assert category_name("Teddy Bear") == "teddy-bear" and category_name(" the_eiffel   TOWER ") == "The Eiffel Tower"
    with pytest.raises(InputError, match=r"'eiffel'; did you mean 'The Eiffel Tower'"):
        category_name("eiffel")
    with pytest.raises(InputError, match=r"'xyzzy'; `autosketch data list quickdraw --all` lists the 345"):
        category_name("xyzzy")


def test_an_unknown_category_is_refused_before_any_download_naming_close_matches(bucket, tmp_path):
    with pytest.raises(InputError, match=r"unknown Quick, Draw! category 'trea'; did you mean 'tree'") as caught:
        fetch_categories(["cat", "trea"], base_url=bucket.base_url)
    assert "\n" not in str(caught.value)
    assert bucket.requests == [] and not folder(tmp_path).exists()
    line = error_line(
        invoke("data", "fetch", "quickdraw", "--categories", "cat,eifel tower", "--base-url", bucket.base_url)
    )
    assert "'eifel tower'" in line and "'The Eiffel Tower'" in line
    assert bucket.requests == []


# ---------------------------------------------------------------------- fetching


def test_fetch_downloads_the_whole_files_into_the_cache_once(bucket, tmp_path):
    got = fetch_categories(["cat", "the eiffel tower"], base_url=bucket.base_url)
    assert [(f.category, f.drawings, f.whole, f.status) for f in got] == [
        ("cat", 40, True, "downloaded"),
        ("The Eiffel Tower", 12, True, "downloaded"),
    ]
    for item in got:
        assert item.path == folder(tmp_path) / f"{item.category}.ndjson"
        assert item.path.read_bytes() == FILES[item.category] and item.size == len(FILES[item.category])
    meta = json.loads((folder(tmp_path) / "cat.meta.json").read_text())
    assert meta["bytes"] == len(FILES["cat"]) and meta["whole"] is True and meta["drawings"] == 40
    assert "CC BY 4.0" in meta["credit"]
    assert [path for path, _ in bucket.requests] == [f"{PREFIX}cat.ndjson", f"{PREFIX}The%20Eiffel%20Tower.ndjson"]
    assert leftovers(tmp_path, "cat") == ["cat.meta.json", "cat.ndjson"]
    again = fetch_categories(["cat"], per_category=5, base_url=bucket.base_url)
    assert again[0].status == "cached" and again[0].drawings == 40 and len(bucket.requests) == 2


def test_per_category_keeps_the_first_n_whole_lines_and_more_resumes_from_their_end(bucket, tmp_path):
    path = folder(tmp_path) / "tree.ndjson"
    first = fetch_categories(["tree"], per_category=5, base_url=bucket.base_url)[0]
    assert (first.drawings, first.whole, first.status) == (5, False, "downloaded")
    assert path.read_bytes() == first_lines(FILES["tree"], 5)
    assert fetch_categories(["tree"], per_category=3, base_url=bucket.base_url)[0].status == "cached"
    more = fetch_categories(["tree"], per_category=12, base_url=bucket.base_url)[0]
    assert (more.drawings, more.whole, more.status) == (12, False, "resumed")
    assert path.read_bytes() == first_lines(FILES["tree"], 12)
    assert bucket.ranges("tree")[-1] == f"bytes={len(first_lines(FILES['tree'], 5))}-"
    whole = fetch_categories(["tree"], per_category=100, base_url=bucket.base_url)[0]
    assert (whole.drawings, whole.whole) == (30, True) and path.read_bytes() == FILES["tree"]
    five, twelve = len(first_lines(FILES["tree"], 5)), len(first_lines(FILES["tree"], 12))
    assert bucket.ranges("tree") == [None, f"bytes={five}-", f"bytes={twelve}-"]
    assert fetch_categories(["tree"], base_url=bucket.base_url)[0].status == "cached"


def test_an_interrupted_download_resumes_with_a_range_request(bucket, tmp_path):
    bucket.drop_after["cat"] = len(FILES["cat"]) // 2 + 7  # mid-line
    got = fetch_categories(["cat"], base_url=bucket.base_url)[0]
    assert (got.drawings, got.whole, got.status) == (40, True, "resumed")
    assert got.path.read_bytes() == FILES["cat"]
    boundary = FILES["cat"].rfind(b"\n", 0, len(FILES["cat"]) // 2 + 7) + 1
    assert bucket.ranges("cat") == [None, f"bytes={boundary}-"]
    assert leftovers(tmp_path, "cat") == ["cat.meta.json", "cat.ndjson"]


def test_an_interruption_with_no_retries_left_keeps_the_part_for_the_next_run(bucket, tmp_path):
    bucket.drop_after["cat"] = 1000
    with pytest.raises(BackendUnavailableError, match="connection closed after 1,000 of .* run the same command again"):
        fetch_categories(["cat"], base_url=bucket.base_url, retries=0)
    part = folder(tmp_path) / "cat.ndjson.part"
    assert leftovers(tmp_path, "cat") == ["cat.ndjson.part"]
    assert FILES["cat"].startswith(part.read_bytes()) and part.read_bytes().endswith(b"\n")
    with pytest.raises(InputError, match="not in the cache.*autosketch data fetch quickdraw --categories 'cat'"):
        load_category("cat")
    kept = part.stat().st_size
    result = invoke("data", "fetch", "quickdraw", "--categories", "cat", "--base-url", bucket.base_url)
    assert result.exit_code == 0, result.output
    assert "cat: 40 drawings (the whole file)" in result.stdout and "resumed" in result.stdout
    assert (folder(tmp_path) / "cat.ndjson").read_bytes() == FILES["cat"]
    assert bucket.ranges("cat") == [None, f"bytes={kept}-"]


def test_a_server_that_ignores_the_range_is_read_from_the_start(bucket, tmp_path):
    bucket.drop_after["cat"] = 1500
    bucket.ignore_range = True
    got = fetch_categories(["cat"], base_url=bucket.base_url)[0]
    assert got.path.read_bytes() == FILES["cat"] and got.whole


# ---------------------------------------------------------------------- refused


def corrupt_line(data: bytes, number: int, text: bytes) -> bytes:
    lines = data.splitlines(keepends=True)
    lines[number - 1] = text + b"\n"
    return b"".join(lines)


REFUSED = {
    "bad JSON line": (
        {"files": {"cat": corrupt_line(FILES["cat"], 7, b'{"word":"cat","drawing":[[[1,2],[3')}},
        "line 7 is not JSON",
    ),
    "bad stroke": (
        {"files": {"cat": corrupt_line(FILES["cat"], 3, b'{"word":"cat","drawing":[[[1,2],[3]]]}')}},
        "line 3 has a stroke 1 that is not",
    ),
    "HTML page": (
        {"replies": {"cat": Reply(200, b"<!DOCTYPE html><html><body>Sign in</body></html>\n", "text/html")}},
        "answered with an HTML page",
    ),
    "HTML page sent as a file": (
        {"replies": {"cat": Reply(200, b"<!DOCTYPE html>\n<html><body>Sign in</body></html>\n")}},
        r"line 1 is not JSON \(starts '<!DOCTYPE html>'\)",
    ),
    "another category's file": ({"files": {"cat": FILES["tree"]}}, "line 1 is a drawing of 'tree', not of 'cat'"),
    "ends mid-line": ({"files": {"cat": FILES["cat"][:-25]}}, "line 40 is not JSON .* ends mid-line"),
    "size changes": ({"announce_extra": {"cat": 500}}, "size changed from .* between requests"),
}


@pytest.mark.parametrize("case", list(REFUSED))
def test_a_corrupt_file_is_refused_in_one_line_and_not_kept(tmp_path, case):
    knobs, reason = dict(REFUSED[case][0]), REFUSED[case][1]
    with (
        Bucket({**FILES, **knobs.pop("files", {})}, **knobs) as double,
        pytest.raises(BackendUnavailableError, match=f"refused the download of 'cat' .*{reason}") as caught,
    ):
        fetch_categories(["cat"], base_url=double.base_url)
    assert "\n" not in str(caught.value) and "not kept in the cache" in str(caught.value)
    assert leftovers(tmp_path, "cat") == []


def test_a_stale_part_longer_than_the_servers_file_is_refused(bucket, tmp_path):
    folder(tmp_path).mkdir(parents=True)
    (folder(tmp_path) / "cat.ndjson.part").write_bytes(FILES["cat"] + first_lines(FILES["cat"], 2))
    with pytest.raises(BackendUnavailableError, match=r"partial download \(.* bytes\) is longer than the server's"):
        fetch_categories(["cat"], base_url=bucket.base_url)
    assert leftovers(tmp_path, "cat") == []
    assert fetch_categories(["cat"], base_url=bucket.base_url)[0].path.read_bytes() == FILES["cat"]


def test_a_refused_top_up_keeps_the_drawings_already_cached(bucket, tmp_path):
    fetch_categories(["cat"], per_category=4, base_url=bucket.base_url)
    bucket.replies["cat"] = Reply(200, b"<html>quota exceeded</html>", "text/html")
    with pytest.raises(BackendUnavailableError, match="HTML page"):
        fetch_categories(["cat"], per_category=10, base_url=bucket.base_url)
    assert len(list(load_category("cat"))) == 4 and leftovers(tmp_path, "cat") == ["cat.meta.json", "cat.ndjson"]


def test_the_cli_refuses_a_corrupt_file_in_one_error_line(tmp_path):
    with Bucket({"cat": corrupt_line(FILES["cat"], 2, b"not json")}) as double:
        line = error_line(invoke("data", "fetch", "quickdraw", "-c", "cat", "--base-url", double.base_url))
    assert "refused the download of 'cat'" in line and "line 2 is not JSON" in line
    assert leftovers(tmp_path, "cat") == []


# ---------------------------------------------------------------------- unreachable and HTTP errors


def test_offline_is_one_error_line_and_exit_2_from_the_cli():
    port = closed_port()
    base = f"http://127.0.0.1:{port}{PREFIX}"
    line = error_line(invoke("data", "fetch", "quickdraw", "--categories", "cat", "--base-url", base))
    assert line.startswith(f"error: cannot reach 127.0.0.1:{port} to fetch 'cat' (Connection refused)")
    assert "check the internet connection" in line and "--base-url" in line


def test_a_name_that_does_not_resolve_says_so(monkeypatch):
    def no_dns(*args: object, **kwargs: object) -> None:
        raise socket.gaierror(socket.EAI_NONAME, "Name or service not known")

    monkeypatch.setattr(socket, "getaddrinfo", no_dns)
    with pytest.raises(BackendUnavailableError, match=r"cannot reach storage.googleapis.com .*Name or service not"):
        fetch_categories(["cat"])


def test_a_server_that_never_answers_times_out():
    with socket.socket() as silent:  # listens, never accepts: the connection opens, no answer comes
        silent.bind(("127.0.0.1", 0))
        silent.listen(4)
        base = f"http://127.0.0.1:{silent.getsockname()[1]}{PREFIX}"
        with pytest.raises(BackendUnavailableError, match="could not finish downloading 'cat'.*timed out"):
            fetch_categories(["cat"], base_url=base, timeout_s=0.2, retries=1)


def test_http_errors_say_what_to_do(bucket, tmp_path):
    with pytest.raises(InputError, match=r"answered HTTP 404 .*there is no 'cat' file there; check .*--base-url"):
        fetch_categories(["cat"], base_url=bucket.base_url.replace("simplified", "raw"))
    bucket.replies["cat"] = Reply(503, b"<Error><Code>ServiceUnavailable</Code></Error>", "application/xml")
    with pytest.raises(BackendUnavailableError, match=r"could not finish .*HTTP 503 .*\(2 tries\)"):
        fetch_categories(["cat"], base_url=bucket.base_url, retries=1)
    with pytest.raises(InputError, match="http:// or https://"):
        fetch_categories(["cat"], base_url="file:///etc")
    assert leftovers(tmp_path, "cat") == []  # nothing came: no empty part either


# ---------------------------------------------------------------------- the CLI and reading back


def test_the_cli_fetches_lists_and_is_quiet_when_asked(bucket, tmp_path):
    result = invoke(
        "data", "fetch", "quickdraw", "-c", "cat, The Eiffel Tower", "--per-category", 5, "--base-url", bucket.base_url
    )
    assert result.exit_code == 0, result.output
    assert "cat: 5 drawings (the first 5)" in result.stdout
    assert "The Eiffel Tower: 5 drawings (the first 5)" in result.stdout
    assert f"cached in {folder(tmp_path)}" in result.stdout
    quiet = invoke("data", "fetch", "quickdraw", "-c", "tree", "--quiet", "--base-url", bucket.base_url)
    assert quiet.exit_code == 0 and quiet.stdout == "" and quiet.stderr == ""
    listed = invoke("data", "list", "quickdraw")
    assert listed.exit_code == 0
    assert listed.stdout.splitlines() == [
        "cat: 5 drawings (first lines, 0.0 MB)",
        "The Eiffel Tower: 5 drawings (first lines, 0.0 MB)",
        "tree: 30 drawings (whole file, 0.0 MB)",
    ]
    assert set(cached_categories()) == {"cat", "The Eiffel Tower", "tree"}
    assert "unknown data set 'tu-berlin'" in error_line(invoke("data", "fetch", "tu-berlin", "-c", "cat"))
    assert "--per-category must be >= 1" in error_line(invoke("data", "fetch", "quickdraw", "-c", "cat", "-n", 0))


def test_load_category_reads_the_cached_drawings(bucket, tmp_path):
    fetch_categories(["cat"], base_url=bucket.base_url)
    drawings = list(load_category("Cat"))
    expected = [json.loads(line) for line in FILES["cat"].splitlines()]
    assert len(drawings) == 40 and [d.key_id for d in drawings] == [e["key_id"] for e in expected]
    first = drawings[0]
    assert first.word == "cat" and first.timestamp == expected[0]["timestamp"]
    assert first.recognized == expected[0]["recognized"] and first.countrycode == expected[0]["countrycode"]
    assert [[list(xs), list(ys)] for xs, ys in first.strokes] == expected[0]["drawing"]
    assert len(list(load_category("cat", limit=3))) == 3
    assert len(list(load_category("cat", cache=tmp_path / "cache"))) == 40
    with pytest.raises(InputError, match="'tree' is not in the cache"):
        load_category("tree")
    path = folder(tmp_path) / "cat.ndjson"
    path.write_bytes(corrupt_line(FILES["cat"], 2, b"[1, 2"))
    with pytest.raises(InputError, match=r"cat.ndjson: line 2 is not JSON"):
        list(load_category("cat"))


def test_parse_drawing_takes_the_formats_fields_and_refuses_the_rest():
    line = b'{"word":"cat","key_id":"1","countrycode":"GB","recognized":true,"drawing":[[[0,255],[3,4]]]}\r\n'
    assert parse_drawing(line, "cat").strokes == (((0, 255), (3, 4)),)
    for bad, reason in [
        (b"[1]", "not a JSON object"),
        (b'{"drawing":[]}', "no 'word'"),
        (b'{"word":"cat"}', "no 'drawing'"),
        (b'{"word":"cat","drawing":[[[0,NaN],[1,2]]]}', "stroke 1"),
        (b'{"word":"cat","drawing":[[[0,1],[1,"2"]]]}', "stroke 1"),
        (b"[" * 100_000, "not JSON"),
    ]:
        with pytest.raises(ValueError, match=reason):
            parse_drawing(bad, "cat")


def test_the_progress_bar_draws_on_a_terminal_and_goes_when_done(bucket, monkeypatch, capsys):
    monkeypatch.setenv("FORCE_COLOR", "1")  # rich: stderr counts as a terminal
    monkeypatch.setenv("COLUMNS", "100")
    got = fetch_categories(["cat"], per_category=10, base_url=bucket.base_url, progress=True)
    assert got[0].drawings == 10
    drawn = capsys.readouterr().err
    assert "cat" in drawn and "10/10 drawings" in drawn


# ---------------------------------------------------------------------- bounds (issue 31)


def test_an_endless_body_is_refused_at_the_size_cap_and_not_kept(tmp_path):
    refused = pytest.raises(BackendUnavailableError, match="more than a category file's 65,536 bytes")
    with Bucket(dict(FILES), endless={"cat"}) as double, refused:
        fetch_categories(["cat"], base_url=double.base_url, max_bytes=1 << 16, retries=0)
    assert leftovers(tmp_path, "cat") == []


def test_an_announced_size_over_the_cap_is_refused_before_the_body(tmp_path, bucket):
    with pytest.raises(BackendUnavailableError, match="announces"):
        fetch_categories(["cat"], base_url=bucket.base_url, max_bytes=len(FILES["cat"]) - 1)
    assert leftovers(tmp_path, "cat") == []


def test_a_server_that_trickles_is_a_stalled_transfer_and_the_fetch_ends(tmp_path, monkeypatch):
    monkeypatch.setattr(download, "RATE_WINDOW_S", 0.5)  # a byte every 0.1 s: 10 B/s, under the floor
    with Bucket(dict(FILES), trickle_s={"cat": 0.1}) as double, pytest.raises(BackendUnavailableError) as raised:
        fetch_categories(["cat"], base_url=double.base_url, retries=1)
    assert (
        "stalled" in str(raised.value)
        and "2 tries" in str(raised.value)
        and "run the same command again to resume" in str(raised.value)
    )
