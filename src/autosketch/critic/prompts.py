"""Every text we send to a VLM, and the builders that assemble one request from them.

The paper gives the VLM a preamble (the task's instructions), the render, the SVG of
the intermediate sketch, the augmented prompt and the adjustment-code skeleton. One
request is a :class:`VLMPrompt`: a system text (the preamble), one user text and one PNG;
each backend (``openai_critic``, ``gemini_critic``) only translates it into its wire
format, so all backends ask exactly the same thing.

Three steps, three preambles:

* ``STYLE_PREAMBLE`` (stage 1a, "Prompt Augmentation"): describe the global level of
  abstraction and the local stroke style (thickness, smoothness, curvature, opacity) of
  the rendered partial sketch in one line of prompt-ready words.
* ``DIFFERENCES_PREAMBLE`` (stage 2, "Style difference detection"): input strokes are
  blue, new strokes black; list the style differences, strictly as JSON.
* ``CODE_PREAMBLE`` (stage 2, "Adjustment code generation"): complete the skeleton, using
  only its stroke API, and answer with one python block defining ``adjust_sketch``.
"""

from __future__ import annotations

import json

from autosketch.critic.base import CritiqueRequest, Difference, StyleRequest
from autosketch.critic.svgcompact import compact_svg, is_summary
from autosketch.vlm.prompt import VLMPrompt

STYLE_STEP = "describe_style"
DIFFERENCES_STEP = "find_differences"
ADJUSTMENT_STEP = "write_adjustment"

STYLE_PREAMBLE = """\
You are an illustrator who analyses drawing styles. The image is a partial line sketch \
drawn by a user. Another program will complete the sketch from a text prompt, and it \
needs words that make its drawing look like the user's.

Describe the sketch's style, not what it depicts:
1. the global level of abstraction: how detailed or simplified the drawing is, how few \
or many strokes form a shape, iconic versus realistic, loose versus precise;
2. the local stroke style: stroke thickness, smoothness (clean or jittery, sketchy \
lines), curvature (straight, angular or curved lines), opacity (faint or solid), and the \
colour when it is not black.

Answer with ONE line of comma-separated, prompt-ready words and short phrases, at most \
30 words, for example: minimal line drawing, few long strokes, thin uniform black lines, \
smooth gentle curves, fully opaque
No sentences, no preface, no quotes, no subject matter."""

DIFFERENCES_PREAMBLE = """\
You compare drawing styles in a sketch completion task. A user drew a partial sketch \
(the input strokes); a program added new strokes to complete it.

In the image, input strokes are drawn in BLUE and new strokes in BLACK. These colours \
only mark who drew what; the strokes' real colours, widths and opacities are in the \
SVG, where every stroke is a <path> with id="s<index>" and class="input" (the user's) \
or class="new" (the program's). When the SVG is too long for you, a per-stroke summary \
(one line per stroke) is given instead.

List the style differences between the new strokes and the input strokes, so that the \
new strokes can be adjusted to look as if the user drew them. Focus on:
- the global level of abstraction: amount of detail, number, length and density of \
strokes, simplification;
- local stroke styles: thickness (stroke-width), smoothness (jitter, wobble, clean \
lines), curvature (straight, angular or curved), opacity, and colour.
Compare style only, not content or position. Report a difference only when a person \
would notice it; when the styles already match, answer with an empty list.

Answer strictly as JSON, with nothing before or after it:
{"differences": [{"property": "thickness", "description": "one sentence saying how the \
new strokes differ", "input_value": 1.5, "new_value": 4.0, "severity": 0.8}]}
- property: a short name (thickness, opacity, smoothness, curvature, abstraction, \
length, density, colour...);
- input_value and new_value: a number (from the SVG where possible) or a short text;
- severity: a number from 0 (negligible) to 1 (glaring)."""

CODE_PREAMBLE = """\
You write Python code that adjusts the style of the new strokes of a sketch so that they \
match the user's input strokes. You are given the detected style differences, the \
sketch (image and SVG: input strokes are blue in the image and class="input" in the \
SVG, new strokes black and class="new"), the prompt and a code skeleton.

Complete the skeleton: fill in the body of adjust_sketch(sketch) so that it fixes the \
listed differences. Rules:
- Follow the rules in the skeleton's docstring: use only the stroke API it documents \
and plain Python, no imports unless it allows them, no files, no network, no system \
calls. The code runs in a sandbox where anything else fails.
- Change only the new strokes; never modify, move or delete an input stroke.
- Keep the content: adjust the style (width, opacity, colour, smoothness, curvature, \
length, splitting, simplifying or removing new strokes) without drawing new content.
- Keep the skeleton's function name and signature, def adjust_sketch(sketch):, and \
put any helper function inside it. You may leave out the skeleton's docstring.

Answer with exactly one ```python code block holding the complete code, and nothing \
else."""


def fit_svg(request: CritiqueRequest, max_chars: int) -> str:
    """The request's SVG when it fits in ``max_chars``, else ``compact_svg(sketch, max_chars)``."""
    if request.svg and len(request.svg) <= max_chars:
        return request.svg
    return compact_svg(request.sketch, max_chars)


def style_prompt(request: StyleRequest) -> VLMPrompt:
    """Stage 1a: describe the partial sketch's style (render + the user's prompt)."""
    text = (
        "The image is the partial sketch.\n"
        f"The completed sketch will show: {request.prompt.strip()}\n"
        "(This is for context only: describe the style of the strokes, not the subject.)"
    )
    return VLMPrompt(STYLE_STEP, STYLE_PREAMBLE, text, request.render_png)


def differences_prompt(request: CritiqueRequest, *, max_svg_chars: int) -> VLMPrompt:
    """Stage 2, step 1: the render, the SVG (or summary), the augmented prompt, earlier notes."""
    sections = [
        "The image is the intermediate sketch: input strokes in blue, new strokes in black.",
        _round_line(request),
        _section("Prompt", request.prompt.strip()),
        _sketch_section(fit_svg(request, max_svg_chars)),
        _notes_section(request.notes),
        'Answer with the JSON {"differences": [...]} only.',
    ]
    return VLMPrompt(DIFFERENCES_STEP, DIFFERENCES_PREAMBLE, _join(sections), request.render_png, expects_json=True)


def adjustment_prompt(request: CritiqueRequest, differences: list[Difference], *, max_svg_chars: int) -> VLMPrompt:
    """Stage 2, step 2: the differences, the SVG, the augmented prompt and the skeleton."""
    listed = json.dumps({"differences": [d.as_dict() for d in differences]}, indent=1, ensure_ascii=False)
    sections = [
        "The image is the intermediate sketch: input strokes in blue, new strokes in black.",
        _round_line(request),
        _section("Style differences to fix", f"```json\n{listed}\n```"),
        _section("Prompt", request.prompt.strip()),
        _sketch_section(fit_svg(request, max_svg_chars)),
        _section("Skeleton to complete", f"```python\n{request.skeleton.strip()}\n```"),
        _notes_section(request.notes),
        "Answer with one ```python block that defines adjust_sketch(sketch).",
    ]
    return VLMPrompt(ADJUSTMENT_STEP, CODE_PREAMBLE, _join(sections), request.render_png)


# ---------------------------------------------------------------------- pieces


def _section(title: str, body: str) -> str:
    return f"## {title}\n{body}"


def _sketch_section(text: str) -> str:
    if is_summary(text):
        return _section("Intermediate sketch (per-stroke summary: its SVG is too long)", f"```\n{text.strip()}\n```")
    return _section(
        'Intermediate sketch (SVG; class="input" = the user\'s strokes, class="new" = new strokes)',
        f"```svg\n{text.strip()}\n```",
    )


def _notes_section(notes: tuple[str, ...]) -> str:
    if not notes:
        return ""
    return _section("Notes from earlier rounds", "\n".join(f"- {' '.join(n.split())}" for n in notes))


def _round_line(request: CritiqueRequest) -> str:
    if request.round <= 1:
        return ""
    return f"This is adjustment round {request.round}: the new strokes were already adjusted before."


def _join(sections: list[str]) -> str:
    return "\n\n".join(s for s in sections if s)
