"""The analytic critic's adjustment program: restyle the new strokes, never redraw them.

This module's text is the program: ``AnalyticCritic.write_adjustment`` sends it into the
sandbox as it is, with one line appended that sets ``STEPS`` (the steps the round's
differences ask for). So it keeps the sandbox's rules (``adjust.validate``): no import,
one ``def adjust_sketch(sketch):`` with its helpers inside, literal constants at the top,
only the stroke API (``adjust.api``). Tests import it and run ``adjust_sketch`` on an
``AdjustableSketch`` directly.

It works on consolidated strokes (``adjust.consolidate``: clean centre lines, already
one stroke per drawn line), so it has nothing to chain, cut or drop. Its steps, in
order, each only for strokes that are clearly off (so that rounds converge), and each
under the shape guard (``adjust.guard``: no line moves more than 1 % of the diagonal):

- ``smooth``: tremor is smoothed down to the input's steadiness, keeping every corner;
  where the input strokes of a stroke's kind draw no corners, its corners are rounded
  (``round_corners``);
- ``corners``: an angular input's corners (the finest ``simplify()`` tolerance, its
  pieces centred on the line, that gives a stroke the cornerness it takes from the input
  strokes of its kind: closed or open); a stroke drawn round, along one circle, has no
  bend to sharpen and keeps its shape;
- ``meet``: after those (a straight bridge, not simplified again), an end that stops
  just short of an input line, heading at it, is carried on straight to touch it (stage
  1 keeps new ink clear of the input's lines);
- ``roughen``: a trembling input's hand tremor;
- ``width``, ``opacity``: quantile mapping onto the input's (each new stroke keeps its
  rank among the new strokes and takes the input's value at that rank);
- ``color``: the input's colour.

No step moves any part of a line more than ``DRIFT`` of the diagonal (``moved_from``,
measured both ways as the guard does), so the guard has nothing to roll back.
"""

# Which steps run (the critic appends its own ``STEPS = (...)`` line for each round).
STEPS = ("smooth", "corners", "meet", "roughen", "width", "opacity", "color")

DRIFT = 0.00875  # no step moves any part of a line further than this fraction of the diagonal: the guard's
# tolerance (1 %) less its sampling error (an eighth of it)
MEET_REACH = 0.0175  # an end this fraction of the diagonal (plus a width) short of an input line's centre:
# twice DRIFT, the longest bridge whose ink stays within DRIFT of the end or of the input's ink (half a
# width either side of each centre line), and more than stage 1's guide clearance (1.5 % of the canvas
# side, about 1.06 % of the diagonal) ...
MEET_HEADING = 0.9  # ... heading at it (direction cosine; a turn gentler than a corner) is carried on to it
MEET_MIN_WIDTHS = 4.0  # strokes shorter than this many widths (a speck and a bit) are not carried on
SMOOTH_ROUNDS = 6  # smoothing passes at most, each a Gaussian of a width on the canvas ...
SMOOTH_GROWTH = 1.5  # ... this factor wider than the last
SMOOTH_WIDTH = 0.05  # smoothing Gaussian ~ a tenth of this fraction of the diagonal
MAX_DRIFT_SAMPLES = 2000  # points along a stroke where that is checked, at most
KEEP_TURN = 0.6  # radians: a corner turning more than this survives smoothing
ROUND_RADIUS = 0.0144  # fraction of the diagonal: bends of the input's kind are rounded to this radius where
# it draws none, MARGIN times 0.005 / 0.45, the tightest bend the bench's shape step (0.5 % of the diagonal)
# sees turning less than its corner turn (0.45 rad)
ROUGH_TREMOR = 0.025  # % of the diagonal: input tremor above this is the hand's, and is copied
MARGIN = 1.3  # a stroke is changed only when it is this far off the input (so rounds converge)
TREMOR_FLOOR = 0.005  # % of the diagonal: tremor below this is steady whatever the input
STEADY_TREMOR = 0.01  # % of the diagonal: a trembling input's new strokes are first smoothed to this
SHAPE_MIN_LENGTH = 0.045  # input strokes this fraction of the diagonal long are measured for corners: 9 samples
# 0.5 % of the diagonal apart, the fewest the bench's shape statistics take
CORNER_SLACK = 0.05  # cornerness this close to the input's is left as it is (the bench's noise floor)
ARC_SAMPLES = 48  # points along a stroke where its fit to one circle is read (a wheel's rim every 7.5 degrees)
ARC_SWEEP = 1.5707963  # radians: a stroke that runs along one circle for a quarter turn or more is drawn
# round (a wheel, a handle, a smile; a bent straight line sweeps less): it has no bend for the corners step
# to sharpen, and simplifying it would draw a polygon ...
ARC_PIECES = (4, 2)  # ... or a stretch of a quarter or a half of it does (a hook's bend under its
# straight shaft; a shackle's or an arch's crown between its two legs) ...
ARC_PIECE_WOBBLE = 0.5  # ... within this many line widths of one circle (inside the line; a rounded square's
# corner strays 0.65 widths off its circle, a smoothed hook's bend 0.27)
ARC_WOBBLE = 0.12  # ... along one circle: within half a line width of it, or this share of its radius (an
# oval up to 5:4, a sun or a face, strays 0.11 of its radius off its circle; a square's corners 0.17)
FIRST_TOLERANCE = 0.001  # simplify() tolerances tried, from this fraction of the diagonal ...
LAST_TOLERANCE = 0.02  # ... to twice DRIFT (the pieces are then centred on the line, moving it half that) ...
TOLERANCE_STEP = 1.35  # ... each this factor coarser; the coarsest whose centred pieces stay within DRIFT
STRADDLE_PARALLEL = 0.05  # two pieces turning less than this (sine of the turn) meet at their corner moved across
SEED_PRIMES = (7919, 104729)  # roughen() is seeded from where a stroke starts (a later round repeats it)


def adjust_sketch(sketch):
    profile = sketch.input_profile
    _, _, width, height = sketch.canvas
    diagonal = (width * width + height * height) ** 0.5
    target_width = profile["width"]

    def reverse(direction):
        return (-direction[0], -direction[1])

    def nearest(point, points):
        best, spot = None, None
        for other in points:
            gap = (point[0] - other[0]) ** 2 + (point[1] - other[1]) ** 2
            if best is None or gap < best:
                best, spot = gap, other
        return spot, best**0.5

    def drawn_samples(stroke):
        # Samples half the drift limit apart: no corner slips between two of them.
        return stroke.samples(min(MAX_DRIFT_SAMPLES, max(16, int(stroke.length / (0.5 * DRIFT * diagonal)) + 2)))

    def turning(stroke):
        return stroke.curvature * stroke.length / diagonal

    def closed(stroke):
        return ((stroke.start[0] - stroke.end[0]) ** 2 + (stroke.start[1] - stroke.end[1]) ** 2) ** 0.5 <= target_width

    def quantile(values, u):
        ordered = sorted(values)
        at = u * (len(ordered) - 1)
        low = int(at)
        high = min(low + 1, len(ordered) - 1)
        return ordered[low] + (at - low) * (ordered[high] - ordered[low])

    def measured(stroke):
        return stroke.length >= SHAPE_MIN_LENGTH * diagonal

    def corner_targets():
        # Each new stroke long enough to measure takes corners from the input strokes of
        # its kind that are, closed from closed and open from open (an input of smooth
        # rings and angled lines gives a new ring no corners), by its rank in turning
        # among those new strokes. None where the input has no stroke of that kind long
        # enough to measure; shorter new strokes are left out (their corners are not
        # measured, on either side).
        theirs_all = [s for s in sketch.input_strokes() if measured(s)]
        targets = {}
        for kind in (False, True):
            mine = sorted([s for s in sketch.new_strokes() if closed(s) == kind and measured(s)], key=turning)
            theirs = [s.cornerness for s in theirs_all if closed(s) == kind]
            for rank, stroke in enumerate(mine):
                targets[stroke] = min(1.0, quantile(theirs, (rank + 0.5) / len(mine))) if theirs else None
        return targets

    def round_arc(stroke):
        # Whether the stroke, or a stretch of a quarter or a half of it (a hook's bend below
        # a straight shaft, an arch's crown between its legs), runs along one circle
        # sweeping at least ARC_SWEEP.
        points = stroke.samples(ARC_SAMPLES)
        if along_circle(points, stroke.length, False):
            return True
        for pieces in ARC_PIECES:
            size = ARC_SAMPLES // pieces + 1
            starts = list(range(0, ARC_SAMPLES - size + 1, max(1, size // 2))) + [ARC_SAMPLES - size]  # to its end
            stretch = stroke.length * (size - 1) / (ARC_SAMPLES - 1)
            if any(along_circle(points[start : start + size], stretch, True) for start in starts):
                return True
        return False

    def along_circle(points, length, piece):
        # Whether points [(x, y), ...] along a line ``length`` long lie on one circle (an
        # algebraic least-squares fit: x^2 + y^2 + d x + e y + f = 0) within ARC_WOBBLE,
        # sweeping at least ARC_SWEEP; a ``piece`` of a stroke within ARC_PIECE_WOBBLE and
        # no tighter than a line is wide (a corner's bend is not a drawn curve).
        n = float(len(points))
        mx, my = sum(p[0] for p in points) / n, sum(p[1] for p in points) / n
        xs, ys = [p[0] - mx for p in points], [p[1] - my for p in points]
        zs = [x * x + y * y for x, y in zip(xs, ys)]
        sxx, syy, sxy = sum(x * x for x in xs), sum(y * y for y in ys), sum(x * y for x, y in zip(xs, ys))
        sxz, syz = sum(x * z for x, z in zip(xs, zs)), sum(y * z for y, z in zip(ys, zs))
        det = sxx * syy - sxy * sxy
        if abs(det) <= 1e-12 * max(1.0, sxx * syy):
            return False  # the samples lie on a line
        cx = 0.5 * (sxz * syy - syz * sxy) / det  # centre, relative to the samples' mean
        cy = 0.5 * (syz * sxx - sxz * sxy) / det
        radii = [((x - cx) ** 2 + (y - cy) ** 2) ** 0.5 for x, y in zip(xs, ys)]
        radius = sum(radii) / n
        wobble = ARC_PIECE_WOBBLE * target_width if piece else max(0.5 * target_width, ARC_WOBBLE * radius)
        if (piece and radius < target_width) or max(abs(r - radius) for r in radii) > wobble:
            return False
        # Along the circle, the sweep is the length over the radius.
        return length >= ARC_SWEEP * radius

    def input_quantile(name, u):
        low, mid, high = profile[name + "_q25"], profile[name], profile[name + "_q75"]
        if u <= 0.5:
            return max(0.0, mid + (u - 0.5) / 0.25 * (mid - low))
        return mid + (u - 0.5) / 0.25 * (high - mid)

    def meet():
        # Stage 1 keeps new lines a little clear of the input's (the guide's copy of the
        # input is cut out with a margin), so a new stroke drawn up to an input line
        # stops just short of it. Carry such an end on, straight, until it touches.
        reach = MEET_REACH * diagonal + target_width
        lines = []
        for stroke in sketch.input_strokes():
            lines.extend(stroke.samples(max(16, int(stroke.length / target_width) + 1)))
        if not lines:
            return
        for stroke in sketch.new_strokes():
            if stroke.length < MEET_MIN_WIDTHS * target_width:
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

    def smooth():
        # Steadiness: smooth away tremor down to a steady line (or the input's own tremor,
        # when lower); a trembling input's tremor is added back by roughen(). Corners stay
        # where and as sharp as they are (consolidated strokes' corners are drawn ones),
        # unless the input strokes of a stroke's kind draw none: then they are rounded too.
        steady = MARGIN * min(profile["tremor"], STEADY_TREMOR) + TREMOR_FLOOR
        targets = corner_targets()
        everyone = sorted([s for s in sketch.new_strokes() if measured(s)], key=turning)
        ranks = {stroke: rank for rank, stroke in enumerate(everyone)}
        for stroke in sketch.new_strokes():
            target = targets.get(stroke)
            if target is None and stroke in ranks:
                target = min(1.0, input_quantile("cornerness", (ranks[stroke] + 0.5) / len(everyone)))
            spread = SMOOTH_WIDTH
            drawn = drawn_samples(stroke)
            for attempt in range(SMOOTH_ROUNDS):  # noqa: B007 - the sandbox allows no "_" names
                if stroke.tremor <= steady:
                    break
                # smooth() scales with the stroke's length; keep the Gaussian's width on
                # the canvas, widening it for stubborn tremor. Every pass keeps the
                # corners (tremor makes none at their scale).
                before, shaky = stroke.points, stroke.tremor
                strength = min(1.0, spread * diagonal / max(stroke.length, 1e-9))
                stroke.smooth(strength, corners=KEEP_TURN)
                # Smoothing is for tremor and kinks, not for the shape: a pass that pulls
                # the line off what was drawn is undone, and so is one that leaves it no
                # steadier: what reads as tremor there is the line's own bend (a small
                # ring's, at the measure's sampling), and more smoothing only shrinks it.
                if stroke.moved_from(drawn) > DRIFT * diagonal or stroke.tremor >= shaky:
                    stroke.points = before
                    break
                spread *= SMOOTH_GROWTH
            if target is not None and target <= CORNER_SLACK and stroke.cornerness > CORNER_SLACK:
                # Where the input draws no corners, round this stroke's: each bend opens to
                # a radius the bench's sampling sees no corner in, as far as what smoothing
                # left of the drift allows.
                left = DRIFT * diagonal - stroke.moved_from(drawn)
                if left > 0.0:
                    stroke.round_corners(ROUND_RADIUS * diagonal, left)

    def corners():
        # The strokes that turn the most take the values of the input's most angular
        # strokes of their kind; each takes the finest simplify() tolerance that gives it
        # that much (a stroke's cornerness comes in steps), else the most it gets.
        for stroke, target in corner_targets().items():
            if target is None or target <= CORNER_SLACK or stroke.cornerness >= target - CORNER_SLACK:
                continue
            if round_arc(stroke):
                continue
            original = stroke.points
            drawn = drawn_samples(stroke)
            best, most = None, stroke.cornerness + CORNER_SLACK
            tolerance = FIRST_TOLERANCE * diagonal
            while tolerance <= LAST_TOLERANCE * diagonal:
                stroke.simplify(tolerance)
                straddle(stroke, drawn)
                angular = stroke.cornerness if stroke.num_segments > 1 else 0.0
                if stroke.moved_from(drawn) > DRIFT * diagonal:
                    stroke.points = original
                    break  # coarser pieces only move further
                if angular > most:
                    best, most = stroke.points, angular
                stroke.points = original
                if most >= target - CORNER_SLACK:
                    break
                tolerance *= TOLERANCE_STEP
            if best is not None:
                stroke.points = best

    def straddle(stroke, drawn):
        # simplify() keeps its corners on the line and lays its straight pieces inside the
        # curves (chords): each piece moves across by half the gap between it and the line
        # it replaced, so that line runs through the pieces, no part of it more than half
        # the tolerance away, and the corners turn as much as before.
        points = stroke.points
        corners = [points[k] for k in range(0, len(points), 3)]
        if len(corners) < 3:
            return
        pieces = []  # [start, unit direction, unit normal, length, lowest side, highest side]
        for a, b in zip(corners, corners[1:]):
            dx, dy = b[0] - a[0], b[1] - a[1]
            norm = max((dx * dx + dy * dy) ** 0.5, 1e-12)
            pieces.append([a, (dx / norm, dy / norm), (-dy / norm, dx / norm), norm, 0.0, 0.0])
        for px, py in drawn:
            best, owner = None, pieces[0]
            for piece in pieces:
                (ax, ay), (ux, uy), length = piece[0], piece[1], piece[3]
                along = min(length, max(0.0, (px - ax) * ux + (py - ay) * uy))
                gap = (px - ax - along * ux) ** 2 + (py - ay - along * uy) ** 2
                if best is None or gap < best:
                    best, owner = gap, piece
            side = (px - owner[0][0]) * owner[2][0] + (py - owner[0][1]) * owner[2][1]
            owner[4], owner[5] = min(owner[4], side), max(owner[5], side)
        offsets = [0.5 * (piece[4] + piece[5]) for piece in pieces]
        moved = [corners[0]]
        for k in range(1, len(corners) - 1):
            moved.append(meeting(pieces[k - 1], offsets[k - 1], pieces[k], offsets[k], corners[k]))
        if closed(stroke):
            moved[0] = meeting(pieces[-1], offsets[-1], pieces[0], offsets[0], corners[0])
            moved.append(moved[0])
        else:
            moved.append(corners[-1])
        line = [moved[0]]
        for a, b in zip(moved, moved[1:]):
            line.extend(
                [
                    (a[0] + (b[0] - a[0]) / 3, a[1] + (b[1] - a[1]) / 3),
                    (a[0] + 2 * (b[0] - a[0]) / 3, a[1] + 2 * (b[1] - a[1]) / 3),
                    b,
                ]
            )
        stroke.points = line

    def meeting(first, first_offset, second, second_offset, corner):
        # Where the two pieces, each moved across by its offset, cross (near ``corner``).
        (n1x, n1y), (n2x, n2y) = first[2], second[2]
        c1 = (first[0][0] * n1x + first[0][1] * n1y) + first_offset
        c2 = (second[0][0] * n2x + second[0][1] * n2y) + second_offset
        det = n1x * n2y - n1y * n2x
        if abs(det) < STRADDLE_PARALLEL:
            shift = 0.5 * (first_offset + second_offset)
            return (corner[0] + shift * 0.5 * (n1x + n2x), corner[1] + shift * 0.5 * (n1y + n2y))
        return ((c1 * n2y - c2 * n1y) / det, (n1x * c2 - n2x * c1) / det)

    def roughen():
        # Tremor: the input's lines tremble; give the steadier new ones the same tremor.
        if profile["tremor"] <= ROUGH_TREMOR:
            return
        tremor = profile["tremor"] * diagonal / 100.0
        for stroke in sketch.new_strokes():
            if stroke.tremor * MARGIN < profile["tremor"]:
                seed = int(abs(stroke.start[0] * SEED_PRIMES[0] + stroke.start[1] * SEED_PRIMES[1])) % 2**32
                stroke.roughen(tremor, seed=seed)

    def map_width():
        strokes = sorted(sketch.new_strokes(), key=lambda stroke: stroke.width)
        for rank, stroke in enumerate(strokes):
            stroke.width = input_quantile("width", (rank + 0.5) / len(strokes))

    def map_opacity():
        strokes = sorted(sketch.new_strokes(), key=lambda stroke: stroke.opacity)
        for rank, stroke in enumerate(strokes):
            stroke.opacity = min(1.0, max(0.0, input_quantile("opacity", (rank + 0.5) / len(strokes))))

    def take_color():
        for stroke in sketch.new_strokes():
            stroke.color = tuple(profile["color"])

    steps = {"meet": meet, "smooth": smooth, "corners": corners, "roughen": roughen, "width": map_width,
             "opacity": map_opacity, "color": take_color}  # fmt: skip
    for name in STEPS:
        steps[name]()
