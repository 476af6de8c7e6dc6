"""Every text the vlm guide sends, and the builders of its two requests.

``draw_prompt`` asks for the new parts' strokes: the sketch over its labelled grid
(``vlm_picture``), the canvas box, the prompt and the plan's lines. ``check_prompt`` is
the self-check round: the same picture with the model's strokes in red over it, and
those strokes as JSON, to correct or confirm. Both answers are
``{"strokes": [[[x, y], ...], ...]}`` in the SVG's user units (``vlm_answer``).
"""

from __future__ import annotations

import json
from collections.abc import Sequence

from autosketch.guide.vlm_answer import MAX_POINTS_PER_STROKE, MAX_STROKES
from autosketch.sketch import ViewBox
from autosketch.vlm.prompt import VLMPrompt

DRAW_STEP = "draw_guide"
CHECK_STEP = "check_guide"

DRAW_PREAMBLE = f"""\
You add the missing parts to a user's partial line sketch. The image shows the sketch \
in black over a light grey coordinate grid. The grid's labels are the sketch's own \
coordinates (SVG user units): x grows to the right, y grows downward; the outlined box \
is the canvas.

Draw what the prompt asks for that the sketch does not show yet, as clean line strokes, \
each a polyline of points in those coordinates. Place and size every new part where it \
belongs on the drawing, joined to the part it grows from, inside the canvas. Draw only \
the new parts: never redraw or trace a line the sketch already has. Use as few strokes \
and points as a clean line drawing needs (at most {MAX_STROKES} strokes of at most \
{MAX_POINTS_PER_STROKE} points each); a curve takes enough points to look smooth.

Answer with JSON only, nothing before or after it:
{{"strokes": [[[x, y], [x, y], ...], ...]}}"""

CHECK_PREAMBLE = """\
You check new strokes drawn to complete a user's partial line sketch. The image shows \
the sketch in black and the new strokes in RED, over a light grey coordinate grid \
labelled in the sketch's own coordinates (x grows to the right, y grows downward).

Check that the red strokes draw what the prompt asks for, in the right place and at the \
right size, joined where they should be, without retracing the black lines. Answer with \
the corrected strokes, or the same strokes when they are right, in the same coordinates.

Answer with JSON only, nothing before or after it:
{"strokes": [[[x, y], [x, y], ...], ...]}"""

ANSWER_LINE = 'Answer with {"strokes": [...]} only.'


def draw_prompt(png: bytes, prompt: str, box: ViewBox, step: float, plan: Sequence[str] = ()) -> VLMPrompt:
    """The first request: the gridded sketch ``png``, the prompt, the canvas and the plan's lines."""
    sections = [
        "The image is the partial sketch over its coordinate grid.",
        _section("Prompt", prompt.strip()),
        _section("Canvas", _canvas_line(box, step)),
        _plan_section(plan),
        ANSWER_LINE,
    ]
    return VLMPrompt(DRAW_STEP, DRAW_PREAMBLE, _join(sections), png, expects_json=True)


def with_notes(text: str, notes: Sequence[str]) -> str:
    """A request's ``text`` asked again, with what was wrong with the answers before (``notes``)."""
    listed = "\n".join(f"- {' '.join(n.split())}" for n in notes)
    return _join([_section("Your last answer could not be used", listed), text])


def check_prompt(
    png: bytes, prompt: str, box: ViewBox, step: float, strokes: list, plan: Sequence[str] = (), round: int = 1
) -> VLMPrompt:
    """Self-check round ``round``: ``png`` shows ``strokes`` (JSON lists) in red over the sketch."""
    listed = json.dumps({"strokes": strokes}, separators=(",", ":"))
    sections = [
        f"Self-check round {round}: the image is the sketch with your strokes in red.",
        _section("Prompt", prompt.strip()),
        _section("Canvas", _canvas_line(box, step)),
        _plan_section(plan),
        _section("Your strokes", f"```json\n{listed}\n```"),
        ANSWER_LINE,
    ]
    return VLMPrompt(CHECK_STEP, CHECK_PREAMBLE, _join(sections), png, expects_json=True)


def _canvas_line(box: ViewBox, step: float) -> str:
    return (
        f"x from {box.x:g} to {box.x + box.width:g}, y from {box.y:g} to {box.y + box.height:g} "
        f"(grid lines every {step:g} units)"
    )


def _plan_section(lines: Sequence[str]) -> str:
    if not lines:
        return ""
    return _section(
        "Plan (what goes where; boxes are x0,y0-x1,y1 in the same units)", "\n".join(f"- {line}" for line in lines)
    )


def _section(title: str, body: str) -> str:
    return f"## {title}\n{body}"


def _join(sections: list[str]) -> str:
    return "\n\n".join(s for s in sections if s)
