"""The drawing page in a real browser: Playwright driving the system's chromium (never
``playwright install``; ``.ci/run`` installs Debian's chromium when it is missing).

Draw three strokes with the mouse, complete, watch preview frames arrive, accept, draw a
region box, complete again, accept, download the SVG and read it back.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from pathlib import Path

import pytest

from autosketch.examples import example_path
from autosketch.svg import read_svg
from autosketch.web.settings import ServerSettings
from web_server import running_server

CHROMIUM = "/usr/bin/chromium"
# Headless chromium in a container: no sandbox (we are root), no GPU, nothing that calls home.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]  # fmt: skip
# A fast-preset completion takes seconds; a busy 2-core machine may need minutes.
JOB_MS = 180_000
# Set to a path to keep the page's screenshot there (how docs/web-app.png was made).
SCREENSHOT_ENV = "AUTOSKETCH_WEB_SCREENSHOT"
GROUP = re.compile(r'<g\b[^>]*data-autosketch="generated"[^>]*>.*?</g>', flags=re.S)

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(
        not Path(CHROMIUM).exists(), reason=f"needs Debian's chromium at {CHROMIUM} (.ci/run installs it)"
    ),
]


@pytest.fixture(scope="module")
def page():
    from playwright.sync_api import sync_playwright

    with running_server(ServerSettings(workers=1, queue=2)) as url, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        tab = browser.new_context(accept_downloads=True, viewport={"width": 1100, "height": 780}).new_page()
        errors: list[str] = []
        tab.on("pageerror", lambda exc: errors.append(str(exc)))
        tab.goto(url)
        yield tab
        browser.close()
        assert not errors, f"the page raised: {errors}"


def drag(page, points):
    """Press, move through ``points`` (fractions of the surface), release."""
    box = page.locator("#surface").bounding_box()
    at = [(box["x"] + x * box["width"], box["y"] + y * box["height"]) for x, y in points]
    page.mouse.move(*at[0])
    page.mouse.down()
    for x, y in at[1:]:
        page.mouse.move(x, y, steps=8)
    page.mouse.up()


def count(page, selector):
    return page.locator(selector).count()


# Records what the pending layer shows: the most plan boxes at once, and whether they came
# before any stroke (a MutationObserver runs after each SSE event's handler, before the next).
WATCH_PLAN = """() => {
  const pending = document.getElementById("pending");
  window.planSeen = { boxes: 0, first: null };
  new MutationObserver(() => {
    const boxes = pending.querySelectorAll(".plan-box").length;
    if (boxes && window.planSeen.first === null) window.planSeen.first = pending.querySelectorAll("path").length === 0;
    window.planSeen.boxes = Math.max(window.planSeen.boxes, boxes);
  }).observe(pending, { childList: true });
}"""


def complete_and_wait(page):
    page.evaluate(WATCH_PLAN)
    page.click("#complete")
    page.wait_for_function("Number(document.getElementById('pending').dataset.frames) > 0", timeout=JOB_MS)
    page.wait_for_selector("#result:not([hidden])", timeout=JOB_MS)
    assert count(page, "#pending path") > 0
    # The plan's boxes were the first preview: shown before any new stroke, then replaced.
    seen = page.evaluate("window.planSeen")
    assert seen["first"] is True and seen["boxes"] >= 1 and count(page, "#pending .plan-box") == 0
    return count(page, "#pending path")


def test_draw_complete_accept_region_complete_again_and_download(page, tmp_path):
    drag(page, [(0.2, 0.85), (0.2, 0.6)])
    drag(page, [(0.2, 0.6), (0.45, 0.6)])
    drag(page, [(0.45, 0.6), (0.45, 0.85), (0.2, 0.85)])
    drag(page, [(0.6, 0.9), (0.7, 0.9)])  # a fourth stroke, then erased whole
    page.keyboard.press("e")
    drag(page, [(0.65, 0.9), (0.65, 0.9)])
    page.keyboard.press("p")
    assert count(page, "#drawing > path") == 3
    drawn = [
        item["markup"]
        for item in json.loads(page.evaluate("localStorage.getItem('autosketch.drawing.v1')"))["doc"]["items"]
    ]

    page.fill("#prompt", "a house with a tree and the sun")
    first = complete_and_wait(page)
    assert page.inner_text("#style").strip()  # stage 1a's description of the drawn strokes
    page.click("#accept")
    assert count(page, "#drawing > g[data-autosketch='generated']") == 1 and count(page, "#pending path") == 0

    page.click("#tool-region")
    drag(page, [(0.55, 0.1), (0.95, 0.5)])
    assert "Region: " in page.inner_text("#hint") and "none" not in page.inner_text("#hint")
    second = complete_and_wait(page)
    if os.environ.get(SCREENSHOT_ENV):
        page.screenshot(path=os.environ[SCREENSHOT_ENV])
    page.keyboard.press("a")
    assert count(page, "#drawing > g[data-autosketch='generated']") == 2
    with page.expect_download() as animation:
        page.click("#download-gif")
    assert Path(animation.value.path()).read_bytes()[:6] == b"GIF89a"

    page.keyboard.press("Control+z")
    assert count(page, "#drawing > g[data-autosketch='generated']") == 1
    page.keyboard.press("Control+Shift+z")
    page.reload()  # the drawing survives a reload, and so does its undo history
    assert count(page, "#drawing > path") == 3 and count(page, "#drawing > g[data-autosketch='generated']") == 2
    assert not page.is_visible("#result")
    page.keyboard.press("Control+z")
    assert count(page, "#drawing > g[data-autosketch='generated']") == 1
    page.keyboard.press("Control+Shift+z")
    assert count(page, "#drawing > g[data-autosketch='generated']") == 2

    with page.expect_download() as download:
        page.click("#download-svg")
    saved = tmp_path / "sketch.svg"
    shutil.copy(download.value.path(), saved)
    text = saved.read_text()
    assert all(markup in text for markup in drawn)  # the drawn strokes verbatim
    assert len(GROUP.findall(text)) == 2  # one generated group per accepted completion
    sketch = read_svg(saved)
    assert len(sketch.input_strokes) == 3 and len(sketch.generated_strokes) == first + second


def test_an_svg_loads_by_the_file_picker_through_the_servers_gate(page, tmp_path):
    page.set_input_files("#load", str(example_path("house")))
    page.wait_for_function("document.querySelectorAll('#drawing > path').length === 7", timeout=30_000)
    drag(page, [(0.8, 0.2), (0.9, 0.3)])
    with page.expect_download() as download:
        page.click("#download-svg")
    saved = Path(download.value.path()).read_text()
    house = example_path("house").read_text()
    end = house.rindex("</svg>")
    # The file's own text verbatim, the drawn stroke added where the CLI's writer adds its group.
    assert saved.startswith(house[:end]) and saved.endswith(house[end:]) and "<title>" in saved
    assert len(read_svg(saved.encode()).input_strokes) == 8
    broken = tmp_path / "broken.svg"
    broken.write_text("<svg")
    page.set_input_files("#load", str(broken))
    page.wait_for_selector("#error:not([hidden])")
    assert "malformed XML" in page.inner_text("#error") and count(page, "#drawing > path") == 8  # unchanged


def test_the_page_fits_a_phone_and_draws_with_touch(page):
    # A phone-sized, touch-only view of the same page (the module's server and browser).
    phone = page.context.browser.new_context(viewport={"width": 390, "height": 844}, has_touch=True, is_mobile=True)
    tab = phone.new_page()
    tab.goto(page.url)
    tab.evaluate("localStorage.clear()")
    tab.reload()
    assert tab.evaluate("document.documentElement.scrollWidth <= window.innerWidth + 1")  # no sideways scroll
    box = tab.locator("#surface").bounding_box()
    assert box["x"] >= 0 and box["x"] + box["width"] <= 391
    # A finger stroke, as the browser's own touch input (DevTools' Input.dispatchTouchEvent).
    touch = phone.new_cdp_session(tab)
    y = box["y"] + 0.5 * box["height"]
    for kind, dx in (("touchStart", 0.2), ("touchMove", 0.5), ("touchMove", 0.8), ("touchEnd", 0.8)):
        points = [] if kind == "touchEnd" else [{"x": box["x"] + dx * box["width"], "y": y}]
        touch.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": points})
    assert count(tab, "#drawing > path") == 1
    phone.close()


# Ten undo steps of a quarter of the saved history's budget each: the newest four are saved.
LONG_HISTORY = """() => {
  undoStack = Array(10).fill("x".repeat(HISTORY_CHARS / 4)); redoStack = [];
  saveHistory();
  return JSON.parse(localStorage.getItem(HISTORY_KEY)).undo.length;
}"""


def test_the_saved_undo_history_is_bounded(page):
    assert page.evaluate(LONG_HISTORY) == 4
    page.evaluate("localStorage.clear()")
    page.reload()


def test_a_blank_page_completes_from_a_prompt_and_reject_clears_the_region(page):
    page.evaluate("localStorage.clear()")
    page.reload()
    prompt = page.locator("#prompt")
    # The grey example is a hint, not a prompt: it says so, and is lighter than typed text.
    assert prompt.get_attribute("placeholder").startswith("e.g. ")
    hint, typed = (page.evaluate(f"getComputedStyle(document.getElementById('prompt'){part}).color")
                   for part in (", '::placeholder'", ""))  # fmt: skip
    assert hint != typed
    page.click("#tool-region")
    drag(page, [(0.1, 0.1), (0.6, 0.6)])
    assert page.get_attribute("#region", "display") == "inline"
    page.fill("#prompt", "the sun")
    page.click("#complete")
    page.wait_for_selector("#result:not([hidden])", timeout=JOB_MS)
    page.click("#reject")
    # The completion is over: its region box is gone and the pen is back.
    assert page.get_attribute("#region", "display") == "none" and "none" in page.inner_text("#hint")
    assert page.get_attribute("#tool-pen", "aria-checked") == "true"
    drag(page, [(0.3, 0.3), (0.31, 0.31)])  # a pen stroke, not a new box
    page.keyboard.press("Control+z")
    assert count(page, "#drawing > *") == 0
    page.click("#complete")  # nothing drawn: the prompt alone, on the blank page
    page.wait_for_selector("#result:not([hidden])", timeout=JOB_MS)
    assert count(page, "#pending path") > 0 and not page.is_visible("#error")
    page.click("#accept")
    assert count(page, "#drawing > g[data-autosketch='generated']") == 1 and count(page, "#drawing > path") == 0
