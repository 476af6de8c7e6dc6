"""The analytic critic: the embedded default, no network and no model.

It plays the VLM's three parts from measurements: the style description is
``describe_profile`` of the input strokes; the differences are ``compare_profiles`` of
the input strokes against the new ones; the adjustment program is written from a
template against the stroke API, with one block per significant difference:

- the discrete changes optimisation cannot make (the paper's point): cut strokes that
  fold back on themselves, drop new strokes that only repeat ink already drawn and cut
  the doubled ends of strokes that run along a longer one (two parallel strokes for one
  line), chain short strokes whose ends meet into longer ones when the input's strokes
  are longer, drop specks, and carry an end that stops just short of an input line,
  heading at it, on to touch it (stage 1 keeps new lines clear of the input's);
- quantile mapping of width and opacity (each new stroke keeps its rank among the new
  strokes and takes the input's value at that rank), and the input's colour;
- line texture, built in the first round (later ones only where it still differs): smooth
  stage 1's kinks and tremor away (keeping the corners a stroke may have, and never moving
  a line more than 1 % of the diagonal: smoothing is not allowed to change the shape), then
  give the strokes the input's corners (the simplify() tolerance whose cornerness comes
  closest to the input's) and its hand tremor (roughen()) when the input has them —
  each stroke only while it is clearly off, so that rounds converge.
"""

from __future__ import annotations

from string import Template
from typing import Any

from autosketch.critic.base import CritiqueRequest, Difference, StyleRequest
from autosketch.sketch import Sketch
from autosketch.style import StyleProfile, compare_profiles, describe_profile

# Each block of the program, keyed by the property whose difference asks for it.
_UNFOLD = '''
    # A stroke that turns right back on itself draws the same line twice: keep its
    # longer side.
    for stroke in sketch.new_strokes():
        at = fold_at(stroke)
        if at is not None:
            first, second = stroke.split(at)
            (second if first.length >= second.length else first).remove()
'''

_DEDUPLICATE = '''
    # Drop new strokes that only repeat ink the input or other new strokes already draw.
    reach = 1.5 * target_width
    drawn = []
    for stroke in sketch.input_strokes():
        drawn.extend(stroke.samples(max(16, int(stroke.length / reach) + 1)))
    kept = []
    for stroke in sorted(sketch.new_strokes(), key=stroke_length, reverse=True):
        samples = stroke.samples(8)
        covered = 0
        for point in samples:
            if near_any(point, drawn, reach):
                covered += 1
                continue
            for other in kept:
                if near_any(point, other.samples(16), reach):
                    covered += 1
                    break
        if covered >= REPEAT_SHARE * len(samples):
            stroke.remove()
        else:
            kept.append(stroke)
    # A kept stroke whose end runs along a longer one draws that stretch twice (two
    # parallel strokes for one line): cut the doubled end off, shortest strokes first.
    for index in range(len(kept) - 1, 0, -1):
        stroke = kept[index]
        if stroke.length < TRIM_MIN_WIDTHS * target_width:
            continue  # small shapes (a sun's ring, a window) overlap by design
        longer = []
        for other in kept[:index]:
            longer.extend(other.samples(max(16, int(other.length / reach) + 1)))
        doubled = [near_any(point, longer, reach) for point in stroke.samples(TRIM_SAMPLES)]
        head = run_length(doubled)
        tail = run_length(doubled[::-1])
        last = TRIM_SAMPLES - 1
        if head + tail >= last:
            continue
        keep_to = 1.0
        # An end that only touches a line (a T-junction) is not a doubled stretch.
        least = max(TRIM_SHARE * TRIM_SAMPLES, TRIM_WIDTHS * target_width / max(stroke.length, 1e-9) * last)
        if tail >= least:
            keep_to = (last - tail + 0.5) / last
            stroke, cut = stroke.split(keep_to)
            cut.remove()
        if head >= least:
            cut, stroke = stroke.split((head - 0.5) / last / keep_to)
            cut.remove()
        kept[index] = stroke
'''

_CHAIN = '''
    # Chain strokes whose ends meet, heading the same way, into longer strokes; then,
    # where the input draws corners inside its strokes, also strokes that meet at a corner.
    join = JOIN_WIDTHS * target_width
    passes = [False, True] if profile["cornerness"] > CORNER_FLOOR else [False]
    for at_corners in passes:
        merged = True
        while merged and len(sketch.new_strokes()) > 1:
            merged = False
            strokes = sketch.new_strokes()
            for a in strokes:
                for b in strokes:
                    if a is b or a.length > LONG_ENOUGH * target_length:
                        continue
                    if close(a.end, b.start, join) and continues(a.end_direction, b.start_direction, at_corners):
                        sketch.merge(a, b)
                        merged = True
                        break
                    if close(a.end, b.end, join) and continues(a.end_direction, reverse(b.end_direction), at_corners):
                        b.reverse()
                        sketch.merge(a, b)
                        merged = True
                        break
                if merged:
                    break
'''

_SPECKS = '''
    # Specks: strokes a few widths long read as dots, and the input draws none. A short
    # piece whose end meets another line is part of that line, not a dot.
    speck = min(SPECK_WIDTHS * target_width, SPECK_SHARE * profile["length_q25"])
    join = JOIN_WIDTHS * target_width
    for stroke in sketch.new_strokes():
        if stroke.length >= speck:
            continue
        others = []
        for other in sketch.new_strokes() + sketch.input_strokes():
            if other is not stroke:
                others.extend(other.samples(max(16, int(other.length / join) + 1)))
        if not (near_any(stroke.start, others, join) or near_any(stroke.end, others, join)):
            stroke.remove()
'''

_MEET = '''
    # Meet the input: stage 1 keeps new lines a little clear of the input's (the guide's
    # copy of the input is cut out with a margin), so a new stroke drawn up to an input
    # line stops just short of it. Carry such an end on, straight, until it touches.
    reach = MEET_REACH * diagonal + target_width
    lines = []
    for stroke in sketch.input_strokes():
        lines.extend(stroke.samples(max(16, int(stroke.length / target_width) + 1)))
    for stroke in sketch.new_strokes():
        if not lines or stroke.length < MEET_MIN_WIDTHS * target_width:
            continue
        for at_end in (False, True):
            tip = stroke.end if at_end else stroke.start
            heading = stroke.end_direction if at_end else reverse(stroke.start_direction)
            spot, gap = nearest(tip, lines)
            if gap <= target_width or gap > reach:
                continue  # already touching, or too far to be meant to touch
            if ((spot[0] - tip[0]) * heading[0] + (spot[1] - tip[1]) * heading[1]) / gap < MEET_HEADING:
                continue  # the line lies off to the side of where the stroke was going
            bridge = [(tip[0] + (spot[0] - tip[0]) * k / 3, tip[1] + (spot[1] - tip[1]) * k / 3) for k in (1, 2, 3)]
            points = stroke.points
            stroke.points = points + bridge if at_end else bridge[::-1] + points
'''

_WIDTH = '''
    # Width: quantile mapping onto the input's widths.
    strokes = sorted(sketch.new_strokes(), key=stroke_width)
    for rank, stroke in enumerate(strokes):
        stroke.width = input_quantile("width", (rank + 0.5) / len(strokes))
'''

_OPACITY = '''
    # Opacity: quantile mapping onto the input's opacities.
    strokes = sorted(sketch.new_strokes(), key=stroke_opacity)
    for rank, stroke in enumerate(strokes):
        stroke.opacity = min(1.0, max(0.0, input_quantile("opacity", (rank + 0.5) / len(strokes))))
'''

_COLOR = '''
    # Colour: the input's colour.
    for stroke in sketch.new_strokes():
        stroke.color = tuple(profile["color"])
'''

_SMOOTH = '''
    # Steadiness: smooth away stage 1's kinks and tremor down to a steady line (or the
    # input's own tremor, when lower); a trembling input's tremor is added back evenly.
    steady = MARGIN * min(profile["tremor"], STEADY_TREMOR) + TREMOR_FLOOR
    # Kinks go too, down to the cornerness each stroke takes from the input (the corner
    # block's quantile mapping, same ranks): corners in the input's range stay, so a
    # later round does not smooth away what the corner block gave.
    strokes = sorted(sketch.new_strokes(), key=turning)
    for rank, stroke in enumerate(strokes):
        angular = min(1.0, input_quantile("cornerness", (rank + 0.5) / len(strokes))) + CORNER_SLACK
        spread = SMOOTH_WIDTH
        drawn = stroke.samples(DRIFT_SAMPLES)
        for _ in range(SMOOTH_ROUNDS):
            sharp = stroke.cornerness > angular
            if stroke.tremor <= steady and not sharp:
                break
            # smooth() scales with the stroke's length; keep the smoothing width on the
            # canvas so that long strokes keep their bumps, widening it for stubborn kinks.
            # A stroke with no more corners than it takes from the input keeps them (a
            # leg's square foot, pieces chained at a corner): only the runs between are smoothed.
            before = stroke.points
            strength = min(1.0, spread * diagonal / max(stroke.length, 1e-9))
            stroke.smooth(strength, corners=None if sharp else KEEP_TURN)
            # Smoothing is for kinks and tremor, not for the shape: a wider Gaussian that
            # pulls the line off what was drawn (a wing's notch, a leg) is undone.
            if drift(drawn, stroke.samples(DRIFT_SAMPLES)) > DRIFT * diagonal:
                stroke.points = before
                break
            spread *= SMOOTH_GROWTH
'''

_CORNERS = '''
    # Corners: quantile mapping onto the input's cornerness. The strokes that turn the
    # most take the values of the input's most angular strokes; each takes the finest
    # simplify() tolerance that gives it that much (a stroke's cornerness comes in
    # steps: straight pieces meet at turns that are sharp or not), else the most it gets.
    strokes = sorted(sketch.new_strokes(), key=turning)
    for rank, stroke in enumerate(strokes):
        target = min(1.0, input_quantile("cornerness", (rank + 0.5) / len(strokes)))
        if target <= CORNER_SLACK or stroke.cornerness >= target - CORNER_SLACK:
            continue
        original = stroke.points
        best, most = None, stroke.cornerness + CORNER_SLACK
        tolerance = FIRST_TOLERANCE * diagonal
        while tolerance <= LAST_TOLERANCE * diagonal:
            stroke.simplify(tolerance)
            angular = stroke.cornerness if stroke.num_segments > 1 else 0.0
            stroke.points = original
            if angular > most:
                best, most = tolerance, angular
            if most >= target - CORNER_SLACK:
                break
            tolerance *= TOLERANCE_STEP
        if best is not None:
            stroke.simplify(best)
'''

_ROUGHEN = '''
    # Tremor: the input's lines tremble; give the steadier new ones the same tremor.
    tremor = profile["tremor"] * diagonal / 100.0
    for stroke in sketch.new_strokes():
        if stroke.tremor * MARGIN < profile["tremor"]:
            # Seeded by where the stroke starts, so a later round repeats the same tremor.
            stroke.roughen(tremor, seed=int(abs(stroke.start[0] * 7919 + stroke.start[1] * 104729)) % 2**32)
'''

_PROGRAM = Template('''"""Written by the analytic critic for round $round: $summary."""

REPEAT_SHARE = 0.9  # a stroke whose samples are this much on other new strokes' ink is a repeat
TRIM_SAMPLES = 32  # points along a stroke checked for a doubled end
TRIM_SHARE = 0.25  # a doubled end this share of a stroke long is cut off ...
TRIM_WIDTHS = 4.0  # ... when it is also this many input widths long
TRIM_MIN_WIDTHS = 10.0  # strokes shorter than this many widths are not trimmed
FOLD_TURN = 0.9  # a turn whose direction cosine is below minus this is a fold (over 154 degrees)
FOLD_SAMPLES = 48  # points along a stroke where folds are looked for
JOIN_WIDTHS = 4.0  # stroke ends closer than this many input widths are joined
LONG_ENOUGH = 1.5  # strokes this many input median lengths long are not extended further
CORNER_FLOOR = 0.1  # input cornerness above this: the input's strokes turn corners, and new ones are chained at corners
SPECK_WIDTHS = 3.0  # a stroke shorter than this many widths is a speck ...
SPECK_SHARE = 0.5  # ... unless the input has strokes as short (this share of its lower quartile)
MEET_REACH = 0.03  # a new stroke's end this fraction of the diagonal (plus a width) short of an input line ...
MEET_HEADING = 0.9  # ... heading at it (direction cosine; a turn gentler than a corner) is carried on to touch it
MEET_MIN_WIDTHS = 4.0  # strokes shorter than this many widths (a speck and a bit) are not carried on
SMOOTH_ROUNDS = 6  # smoothing passes at most, each a Gaussian of a width on the canvas ...
SMOOTH_GROWTH = 1.5  # ... this factor wider than the last
SMOOTH_WIDTH = 0.05  # smoothing Gaussian ~ a tenth of this fraction of the diagonal
DRIFT = 0.01  # smoothing may move no part of a line further than this fraction of the diagonal
DRIFT_SAMPLES = 64  # points along a stroke where that is checked
KEEP_TURN = 0.6  # radians: a corner turning more than this survives smoothing (unless the stroke has too many)
ROUGH_TREMOR = $rough_tremor  # % of the diagonal: input tremor above this is the hand's, and is copied
MARGIN = 1.3  # a stroke is changed only when it is this far off the input (so rounds converge)
TREMOR_FLOOR = 0.005  # % of the diagonal: tremor below this is steady whatever the input
STEADY_TREMOR = 0.01  # % of the diagonal: a trembling input's new strokes are first smoothed to this
CORNER_SLACK = 0.05  # cornerness this close to the input's is left as it is
FIRST_TOLERANCE = 0.001  # simplify() tolerances tried, from this fraction of the diagonal ...
LAST_TOLERANCE = 0.01  # ... to this one (the bench's straight variants; coarser turns a tree crown into a box),
TOLERANCE_STEP = 1.35  # ... each this factor coarser

def adjust_sketch(sketch):
    profile = sketch.input_profile
    x0, y0, width, height = sketch.canvas
    diagonal = (width * width + height * height) ** 0.5
    target_width = profile["width"]
    target_length = profile["length"]

    def stroke_length(stroke):
        return stroke.length

    def stroke_width(stroke):
        return stroke.width

    def stroke_opacity(stroke):
        return stroke.opacity

    def close(p, q, limit):
        return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 <= limit * limit

    def near_any(point, points, limit):
        for other in points:
            if close(point, other, limit):
                return True
        return False

    def run_length(flags):
        count = 0
        for flag in flags:
            if not flag:
                break
            count += 1
        return count

    def reverse(direction):
        return (-direction[0], -direction[1])

    def heading_agrees(d1, d2):
        return d1[0] * d2[0] + d1[1] * d2[1] > 0.5

    def continues(d1, d2, at_corners):
        # The same way on, or (at_corners) any turn short of folding back.
        return heading_agrees(d1, d2) or (at_corners and d1[0] * d2[0] + d1[1] * d2[1] > -FOLD_TURN)

    def fold_at(stroke):
        points = stroke.samples(FOLD_SAMPLES)
        worst, where = -FOLD_TURN, None
        for i in range(2, len(points) - 2):
            ax, ay = points[i][0] - points[i - 2][0], points[i][1] - points[i - 2][1]
            bx, by = points[i + 2][0] - points[i][0], points[i + 2][1] - points[i][1]
            norm = ((ax * ax + ay * ay) * (bx * bx + by * by)) ** 0.5
            if norm > 0 and (ax * bx + ay * by) / norm < worst:
                worst, where = (ax * bx + ay * by) / norm, i / (len(points) - 1)
        return where

    def nearest(point, points):
        best, spot = None, None
        for other in points:
            gap = (point[0] - other[0]) ** 2 + (point[1] - other[1]) ** 2
            if best is None or gap < best:
                best, spot = gap, other
        return spot, best ** 0.5

    def drift(points, line):
        # How far the furthest of points lies from the polyline through line.
        worst = 0.0
        for px, py in points:
            best = None
            for (ax, ay), (bx, by) in zip(line, line[1:]):
                dx, dy = bx - ax, by - ay
                t = ((px - ax) * dx + (py - ay) * dy) / max(dx * dx + dy * dy, 1e-12)
                t = min(1.0, max(0.0, t))
                gap = (px - ax - t * dx) ** 2 + (py - ay - t * dy) ** 2
                if best is None or gap < best:
                    best = gap
            worst = max(worst, best)
        return worst ** 0.5

    def turning(stroke):
        return stroke.curvature * stroke.length / diagonal

    def input_quantile(name, u):
        low, mid, high = profile[name + "_q25"], profile[name], profile[name + "_q75"]
        if u <= 0.5:
            return max(0.0, mid + (u - 0.5) / 0.25 * (mid - low))
        return mid + (u - 0.5) / 0.25 * (high - mid)
$blocks''')

# Which blocks a significant difference in each property asks for (in program order).
_ORDER = ("unfold", "dedupe", "chain", "specks", "meet", "smooth", "corners", "roughen", "width", "opacity", "color")
_CODE = {"unfold": _UNFOLD, "dedupe": _DEDUPLICATE, "chain": _CHAIN, "specks": _SPECKS, "meet": _MEET, "smooth": _SMOOTH,
         "corners": _CORNERS, "roughen": _ROUGHEN, "width": _WIDTH, "opacity": _OPACITY, "color": _COLOR}

# Input tremor (% of the diagonal) above this is visible hand tremor (the bench's plain
# partials: 0.005-0.019, its jittery variants 0.035-0.038). The new strokes are roughened
# towards such an input whether or not the medians differ: stage 1's strokes are often too
# short to measure, and the block touches only the strokes that are clearly off.
ROUGH_TREMOR = 0.025


def _blocks_for(differences: list[Difference], reference: dict[str, Any] | None = None, round_: int = 1) -> list[str]:
    wanted: set[str] = set()
    for d in differences:
        if d.property in ("length", "stroke_count", "density", "detail"):
            wanted |= {"unfold", "dedupe", "chain", "specks"}
        elif d.property == "width":
            wanted.add("width")
        elif d.property in ("opacity", "darkness"):
            wanted.add("opacity")
        elif d.property == "color":
            wanted.add("color")
        # Curvature and wobble are not matched: they follow the content too (a tree's
        # crown next to a house's straight walls; wobble sees small curves), and
        # smoothing them away erases what was drawn. Tremor is the hand's part of wobble.
    # Line texture is built in the first round (stage 1's folds and kinks smoothed to a
    # steady line, then the input's corners and tremor), and rebuilt later only where
    # it still differs: rebuilding it every round wears curves down to straight lines.
    textured = any(d.property in ("tremor", "cornerness") for d in differences)
    if round_ == 1 or textured:
        wanted |= {"unfold", "smooth", "corners"}
    # Ends that stop just short of the input are carried on to touch it in the first round
    # (a carried end touches, so later rounds would find nothing to do).
    if round_ == 1:
        wanted.add("meet")
    # Width, opacity and colour are mapped onto the input's in the first round even when
    # the medians agree: one faint stroke among opaque ones does not move a median. The
    # mapping is idempotent, so later rounds need it only where a median still differs.
    if round_ == 1:
        wanted |= {"width", "opacity", "color"}
    if reference is not None and float(reference.get("tremor", 0.0)) > ROUGH_TREMOR:
        wanted.add("roughen")
    return [_CODE[name] for name in _ORDER if name in wanted]


def _profiles(sketch: Sketch) -> tuple[StyleProfile, StyleProfile]:
    return (
        StyleProfile.measure(sketch.input_strokes, sketch.viewbox),
        StyleProfile.measure(sketch.generated_strokes, sketch.viewbox),
    )


class AnalyticCritic:
    """Measures both stroke sets and writes the same kind of answer a VLM would."""

    name = "analytic"

    def __init__(self) -> None:
        self.transcript: list[dict[str, Any]] = []

    def describe_style(self, request: StyleRequest) -> str:
        description = describe_profile(StyleProfile.measure(request.sketch.input_strokes, request.sketch.viewbox))
        self.transcript.append({"step": "describe_style", "response": description})
        return description

    def find_differences(self, request: CritiqueRequest) -> list[Difference]:
        reference, new = _profiles(request.sketch)
        differences = [
            Difference(d.property, d.description, d.reference, d.other, d.severity)
            for d in compare_profiles(reference, new)
            if d.significant
        ]
        self.transcript.append({"step": "find_differences", "round": request.round,
                                "response": [d.as_dict() for d in differences]})
        return differences

    def write_adjustment(self, request: CritiqueRequest, differences: list[Difference]) -> str:
        reference = StyleProfile.measure(request.sketch.input_strokes, request.sketch.viewbox).summary()
        blocks = _blocks_for(differences, reference, request.round)
        summary = ", ".join(d.property for d in differences) or "no differences"
        code = _PROGRAM.substitute(
            round=request.round, summary=summary, blocks="".join(blocks) or "    pass\n", rough_tremor=ROUGH_TREMOR,
        )
        self.transcript.append({"step": "write_adjustment", "round": request.round, "response": code})
        return code
