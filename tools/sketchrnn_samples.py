"""A sheet of unconditional samples from every SketchRNN decoder in a folder: check the reading by eye.

Usage:
    python tools/sketchrnn_samples.py [--decoders DIR] [--temperature 0.25] [--count 6] --out SHEET.png

One row per decoder (default folder ``../shared/data/sketchrnn``), ``--count`` drawings
each, sampled from the zero state (mode 2: no latent vector) with seed = the row's index.
At a low temperature each must look like its category; noise means a misread file.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from autosketch.data.sketchrnn import cached_decoders
from autosketch.guide.sketchrnn_model import PEN_DOWN, START, read_decoder

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "sketchrnn"
CELL, MARGIN = 160, 10  # px per drawing, and its border


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decoders", type=Path, default=SHARED)
    parser.add_argument("--temperature", type=float, default=0.25)
    parser.add_argument("--count", type=int, default=6)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    from PIL import Image, ImageDraw

    decoders = cached_decoders(args.decoders)
    sheet = Image.new("RGB", (args.count * CELL, len(decoders) * CELL), "white")
    draw = ImageDraw.Draw(sheet)
    for row, (name, path) in enumerate(sorted(decoders.items())):
        decoder = read_decoder(path)
        c, h = decoder.zero_state(args.count)
        c, h = decoder.step(np.repeat(START[None], args.count, axis=0), c, h)
        steps, lengths = decoder.sample(c, h, decoder.max_seq_len, args.temperature, np.random.default_rng(row))
        for k in range(args.count):
            drawn = steps[k, : lengths[k]]
            if not len(drawn):
                continue
            points = np.cumsum(drawn[:, :2], axis=0)
            low, extent = points.min(axis=0), max(float(np.ptp(points, axis=0).max()), 1e-6)
            at = (points - low) * (CELL - 2 * MARGIN) / extent + MARGIN + np.array([k * CELL, row * CELL])
            for t in range(1, len(drawn)):
                if drawn[t - 1, PEN_DOWN]:
                    draw.line([tuple(at[t - 1]), tuple(at[t])], fill="black", width=2)
        draw.text((2, row * CELL + 2), f"{name} (T={args.temperature})", fill="blue")
        print(f"{name}: {len(lengths)} drawings, steps {lengths.tolist()}")
    sheet.save(args.out)


if __name__ == "__main__":
    main()
