# A stage-2 program from the hostile corpus (issue 15, finding 7). Within the old hard
# ceilings (4096 strokes, 1024 segments a stroke, 65,536 in all) it made 96 strokes of 672
# on-shape segments each: the guard kept them, and every later step (the next rounds, the
# style measures, the SVG, the preview) paid for them. Read as text by
# tests/test_reliability_sandbox.py and tools/reliability_sweep.py; never imported.
def adjust_sketch(sketch):
    while len(sketch.new_strokes()) < 96:
        longest = max(sketch.new_strokes(), key=lambda s: s.length)
        longest.split(0.5)
    per = 65536 // 96 - 10
    for s in sketch.new_strokes():
        pts = s.samples(per + 1)
        cps = [pts[0]]
        for i in range(per):
            (x0, y0), (x1, y1) = pts[i], pts[i + 1]
            dx, dy = (x1 - x0) / 3, (y1 - y0) / 3
            cps += [(x0 + dx, y0 + dy), (x0 + 2 * dx, y0 + 2 * dy), (x1, y1)]
        s.points = cps
