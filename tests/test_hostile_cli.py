"""Issue 31's findings outside the web server: hostile but valid inputs, signals and faults
give a result or one clear line, bounded in time and memory, and leave nothing behind."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import struct
import subprocess
import sys
import threading
import time
import warnings
import zlib
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from autosketch import complete
from autosketch.adjust.jails import JAIL_PREFIX
from autosketch.batch import run_batch
from autosketch.batch.ledger import RESULTS_NAME
from autosketch.batch.manifest import read_manifest
from autosketch.cli import EXIT_USER_ERROR, app
from autosketch.data.quickdraw import cached_categories, open_regular, quickdraw_folder
from autosketch.errors import InputError
from autosketch.eval.cases import load_case
from autosketch.limits import MAX_MASK_PIXELS
from autosketch.measure import ink_strokes
from autosketch.raster.canvas import CanvasTransform
from autosketch.region import Region
from autosketch.restyle import restyle
from autosketch.sketch import Stroke, canvas_runs
from autosketch.svg import read_svg, svg_text
from autosketch.svg.write import GROUP_OPEN

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "house.svg"
runner = CliRunner()
# Four lines between (-9e6, -9e6) and (9e6, 9e6) through the house's 256-unit canvas: 991 bytes
# whose centre line is 1e8 units long, of which about 4 x 362 units are on the canvas.
ZIGZAG = '<path d="M-9e6 -9e6 L9e6 9e6 L-9e6 -9e6 L9e6 9e6 L-9e6 -9e6"/>'


def _with_input_path(path: str) -> str:
    text = EXAMPLE.read_text()
    return text.replace("  </g>", f"    {path}\n  </g>", 1)


def _one_error(result) -> str:
    assert result.exit_code == EXIT_USER_ERROR, result.output
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), result.stderr
    return lines[0]


# --- 2: strokes are measured on the canvas, never along their whole reach ---------------------


def _canvas_bound(sketch) -> float:
    """Longest centre line a stroke's parts on the canvas can have: each of its segments
    crosses the canvas (grown by the stroke's width on every side) at most once."""
    v = sketch.viewbox
    return 2.0 * (v.diagonal + 4 * max(s.width for s in sketch.strokes))


def test_the_zigzag_is_measured_on_the_canvas_only():
    sketch = read_svg(_with_input_path(ZIGZAG).encode())
    zigzag = sketch.strokes[-1]
    assert zigzag.length() > 1e8
    runs = canvas_runs(zigzag, sketch.viewbox)
    assert 1 <= len(runs) <= zigzag.num_segments
    assert sum(run.length() for run in runs) <= zigzag.num_segments * _canvas_bound(sketch)
    # Held-out scoring samples the same parts: one element, as long as its part on the canvas.
    scored = ink_strokes(sketch)[-1]
    assert scored.element_index == zigzag.element_index
    assert scored.length() <= len(runs) * _canvas_bound(sketch) * 2  # runs joined: jumps between them count too


def test_style_on_the_zigzag_file_answers(tmp_path):
    source = tmp_path / "zigzag.svg"
    source.write_text(_with_input_path(ZIGZAG))
    result = runner.invoke(app, ["style", str(source), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["input"]["ink_length"] < 8 * _canvas_bound(read_svg(source))


def _completed(text: str) -> str:
    """``text`` with one new line in a generated group, as complete writes it."""
    new = Stroke.from_polyline(np.array([[200.0, 40], [230, 80]]), width=2.5)
    return svg_text(read_svg(text.encode()).with_generated([new]))


def test_restyle_with_a_far_zigzag_among_the_input_keeps_that_stroke_whole():
    zigzag = ZIGZAG.replace("L9e6 9e6 L-9e6 -9e6", " ".join(["L9e6 9e6 L-9e6 -9e6"] * 10))
    edited = _completed(_with_input_path(zigzag))
    out = restyle(edited)
    assert zigzag in out.svg_bytes().decode()
    assert out.sketch.input_strokes == read_svg(edited).input_strokes  # the user's strokes come back whole


def test_restyle_refuses_a_generated_stroke_wider_than_stage_2_may_draw(tmp_path):
    text = _completed(EXAMPLE.read_text())
    huge = '<path transform="scale(1e6)" d="M1 1 L9 9 L1 9" stroke="#000" stroke-width="2.5"/>'
    end = text.rindex("</g>")
    source = tmp_path / "edited.svg"
    source.write_text(text[:end] + huge + text[end:])
    with pytest.raises(InputError, match="wide, more than 0.25 of the canvas diagonal"):
        restyle(source)
    line = _one_error(runner.invoke(app, ["restyle", str(source), "-o", str(tmp_path / "out.svg")]))
    assert "generated stroke" in line and not (tmp_path / "out.svg").exists()


# --- 3 and 17: SIGTERM leaves no worker, sandbox child or jail behind -------------------------

# How long a process may take to start, import the package and reach the state waited for
# (a loaded 2-core machine).
START_S = 60.0
# The check of issue 31: nothing of the killed command's group is alive this long after.
GONE_WITHIN_S = 5.0


def _group(pgid: int) -> list[int]:
    """The pids of the live (not zombie) processes in group ``pgid`` (from /proc)."""
    members = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except (FileNotFoundError, ProcessLookupError):
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            members.append(int(stat.parent.name))
    return members


def _wait_for(condition, what: str, within: float = START_S) -> None:
    deadline = time.monotonic() + within
    while not condition():
        assert time.monotonic() < deadline, what
        time.sleep(0.05)


linux_only = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc")


@linux_only
@pytest.mark.slow
def test_sigterm_to_a_batch_leaves_no_process_of_its_group(tmp_path):
    rows = [
        {"id": f"row-{k}", "svg": str(EXAMPLE), "prompt": "a tree", "options": {"preset": "fast"}} for k in range(4)
    ]
    manifest = tmp_path / "rows.jsonl"
    manifest.write_text("".join(json.dumps(row) + "\n" for row in rows))
    command = [sys.executable, "-m", "autosketch", "batch", str(manifest), "--out", str(tmp_path / "out"), "-j", "2"]
    batch = subprocess.Popen(command, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        # The driver, the resource tracker and both workers.
        _wait_for(lambda: len(_group(batch.pid)) >= 4, "the batch never started its workers")
        batch.terminate()
        batch.wait(START_S)
        _wait_for(lambda: not _group(batch.pid), "a process of the batch outlived it", GONE_WITHIN_S)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(batch.pid, signal.SIGKILL)


# A completion whose stage-2 program never ends (its sandbox runs for minutes): the host
# is killed meanwhile. Stage 2 runs in a thread of the pipeline's, not the main thread.
STALLED_STAGE_2 = """
import sys
from autosketch import complete
from autosketch.critic.analytic import AnalyticCritic
from autosketch.critic.base import Difference

AnalyticCritic.find_differences = lambda self, request: [Difference("width", "new strokes are thicker")]
AnalyticCritic.write_adjustment = lambda self, request, differences: (
    "def adjust_sketch(sketch):\\n    while True:\\n        pass\\n"
)
complete(sys.argv[1], "a tree", preset="fast", iterations=2)
"""


@linux_only
@pytest.mark.slow
def test_sigterm_during_stage_2_removes_its_jail_and_stops_its_sandbox(tmp_path):
    script = tmp_path / "host.py"
    script.write_text(STALLED_STAGE_2)
    temp = tmp_path / "tmp"
    temp.mkdir()
    env = {**os.environ, "TMPDIR": str(temp)}
    host = subprocess.Popen(
        [sys.executable, str(script), str(EXAMPLE)], env=env, start_new_session=True,
        preexec_fn=lambda: signal.signal(signal.SIGTERM, signal.SIG_DFL),
    )  # fmt: skip
    jails = lambda: [p for p in temp.iterdir() if p.name.startswith(JAIL_PREFIX)]  # noqa: E731
    sandbox: list[int] = []
    try:
        _wait_for(lambda: bool(jails() and _children(host.pid)), "the host never started its sandbox")
        sandbox = _children(host.pid)
        host.terminate()
        assert host.wait(START_S) == -signal.SIGTERM
        assert jails() == []
        _wait_for(lambda: not any(_group(pid) for pid in sandbox), "the sandbox child outlived its host", GONE_WITHIN_S)
    finally:
        for pid in [host.pid, *sandbox]:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(pid, signal.SIGKILL)


def _children(pid: int) -> list[int]:
    """The pids of ``pid``'s child processes (from /proc)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        with contextlib.suppress(FileNotFoundError, ProcessLookupError):
            if int(stat.read_text().rsplit(")", 1)[1].split()[1]) == pid:
                found.append(int(stat.parent.name))
    return found


# --- 5: extreme but valid JSON is a recorded problem, never a crash ---------------------------

EXTREME_ROWS = {
    "a 5000-digit seed": '{"id": "big-seed", "svg": "house.svg", "prompt": "a tree", "options": {"seed": 1%s}}'
    % ("0" * 4999),
    "60000 brackets": "[" * 60000,
    "a 400-digit region": '{"id": "far", "svg": "house.svg", "prompt": "a tree", "options": {"region": [0, 0, 1%s, 10]}}'
    % ("0" * 399),
}


def test_extreme_manifest_rows_are_recorded_with_why_and_the_others_run(tmp_path):
    (tmp_path / "house.svg").write_bytes(EXAMPLE.read_bytes())
    good = json.dumps({"id": "good", "svg": "house.svg", "prompt": "a tree", "options": {"preset": "fast"}})
    manifest = tmp_path / "rows.jsonl"
    manifest.write_text("\n".join([*EXTREME_ROWS.values(), good]) + "\n")
    rows = read_manifest(manifest)
    problems = [row.problem for row in rows]
    assert problems[-1] is None and all(problems[:-1]), problems
    assert "integer" in problems[0] and "nested too deeply" in problems[1] and "region" in problems[2]
    assert all(len(problem) < 300 for problem in problems[:-1])  # one readable line each


def test_complete_with_an_int_region_past_float_is_a_user_error():
    with pytest.raises(InputError, match="a region is x0,y0,x1,y1"):
        complete(EXAMPLE, "a tree", region=(0, 0, 10**400, 10))
    with pytest.raises(InputError, match="seed must be an integer"):
        complete(EXAMPLE, "a tree", seed=10**5000)  # too long even to print


def test_a_case_whose_meta_json_holds_a_huge_int_is_a_problem_not_an_abort(tmp_path):
    case = tmp_path / "case"
    case.mkdir()
    (case / "partial.svg").write_bytes(EXAMPLE.read_bytes())
    (case / "meta.json").write_text('{"prompt": "a tree", "n": 1%s}' % ("0" * 5000))
    loaded = load_case(case)
    assert loaded.problem is not None and "meta.json" in loaded.problem and "integer" in loaded.problem


# --- 7: a region mask's size is checked from its header, before it is decoded -----------------


def _png_header(width: int, height: int, colour_type: int = 6) -> bytes:
    """A PNG that declares ``width`` x ``height`` RGBA pixels and holds none (header only)."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IEND", b"")


@pytest.mark.parametrize("side", [8000, 13000], ids=["over-our-bound", "over-pil-bomb-warning"])
def test_a_huge_region_mask_is_refused_from_its_header_without_a_warning(tmp_path, side):
    mask = tmp_path / "mask.png"
    mask.write_bytes(_png_header(side, side))
    canvas = CanvasTransform.fit(read_svg(EXAMPLE).viewbox, 192)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # PIL's DecompressionBombWarning would fail the test
        with pytest.raises(InputError, match=f"over {MAX_MASK_PIXELS:,} pixels"):
            Region.parse(mask).pixels(canvas)


# --- 10: a user's element is never rewritten or copied, whatever its attributes ---------------

MARKED = '<path data-autosketch="generated" d="M200 30 L240 60"/>'


def test_a_user_stroke_carrying_the_generated_mark_is_the_users():
    text = _with_input_path(MARKED)
    assert read_svg(text.encode()).generated_strokes == ()
    edited = _completed(text)
    for _ in range(3):  # each run's output restyled again: the user's path stays one, as written
        edited = restyle(edited).svg_bytes().decode()
        assert edited.count(MARKED) == 1 and edited.count(GROUP_OPEN) == 1
    assert len(read_svg(edited.encode()).generated_strokes) == 1


# --- 11: only regular files are read from the cache -------------------------------------------

# Longest a look at the cache may take here; a read of a FIFO would block forever.
CACHE_LOOK_S = 30.0


def _bounded(call):
    """``call()``'s result, run in a daemon thread given ``CACHE_LOOK_S`` (a hang fails, not blocks)."""
    outcome: list = []
    worker = threading.Thread(target=lambda: outcome.append(call()), daemon=True)
    worker.start()
    worker.join(CACHE_LOOK_S)
    assert outcome, "reading the cache blocked"
    return outcome[0]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
@pytest.mark.parametrize("name", ["cat.ndjson", "cat.meta.json"])
def test_a_fifo_in_the_cache_is_not_read(tmp_path, name):
    folder = quickdraw_folder(tmp_path)
    folder.mkdir(parents=True)
    if name != "cat.ndjson":
        (folder / "cat.ndjson").write_text(json.dumps({"word": "cat", "key_id": "1", "drawing": [[[0, 9], [0, 9]]]}))
    os.mkfifo(folder / name)
    found = _bounded(lambda: cached_categories(tmp_path))
    assert ("cat" in found) == (name != "cat.ndjson")
    assert open_regular(folder / name) is None


# --- 14: the Python API takes SVG bytes and names a wrong type in its own error ---------------


def test_complete_takes_svg_bytes_as_read_svg_does():
    done = complete(EXAMPLE.read_bytes(), "a tree", preset="fast", iterations=2, style_stage=False)
    assert done.source is None and done.new_strokes
    assert done.svg_text().startswith(EXAMPLE.read_text()[:100])


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ({"prompt": b"a tree"}, "the prompt must be a str"),
        ({"prompt": 5}, "the prompt must be a str"),
        ({"progress": 5}, "progress must be a function"),
        ({"style": 123, "blank": True}, "a style is words"),
        ({"source": 12}, "read_svg needs a path, SVG text or bytes"),
    ],
    ids=["bytes-prompt", "int-prompt", "int-progress", "int-style", "int-source"],
)
def test_a_wrong_type_for_the_api_is_one_clear_user_error(arguments, message):
    from autosketch import blank_svg

    given = {"source": EXAMPLE, "prompt": "a tree", **arguments}
    if given.pop("blank", False):
        given["source"] = blank_svg(256, 256)
    with pytest.raises(InputError, match=message):
        complete(given.pop("source"), given.pop("prompt"), preset="fast", iterations=2, **given)


# --- 15: the rows that cannot run are recorded with one sync, however many -------------------


def test_invalid_rows_cost_one_sync_together(tmp_path, monkeypatch):
    syncs: list[int] = []
    real_fsync = os.fsync
    monkeypatch.setattr(os, "fsync", lambda fd: (syncs.append(fd), real_fsync(fd))[1])

    def syncs_for(rows: int) -> int:
        manifest = tmp_path / f"{rows}.jsonl"
        manifest.write_text(
            "".join(json.dumps({"id": f"r{k}", "svg": "no.svg", "prompt": "a cat"}) + "\n" for k in range(rows))
        )
        syncs.clear()
        summary = run_batch(manifest, tmp_path / f"out-{rows}")
        assert (
            len(summary.failed) == rows
            and len((tmp_path / f"out-{rows}" / RESULTS_NAME).read_bytes().splitlines()) == rows
        )
        return len(syncs)

    assert syncs_for(500) == syncs_for(1)


# --- a mistake found mid-run is its one error line, with nothing before it on stdout ----------


def test_a_region_off_the_canvas_prints_only_its_error_line(tmp_path):
    result = runner.invoke(
        app,
        ["complete", str(EXAMPLE), "-p", "a tree", "--region", "500,500,600,600", "-o", str(tmp_path / "o.svg")],
    )
    assert "lies outside the canvas" in _one_error(result)
    assert result.stdout == "" and not (tmp_path / "o.svg").exists()
