"""A SketchRNN decoder (Ha & Eck 2017) in numpy: primed with strokes, sampled in batches.

The weights come from a published decoder file (``data.sketchrnn``: ``read_weights``). The
LSTM is TensorFlow's basic cell: its kernel is the input weight stacked over the
recurrent weight, its gates come in the order input, candidate, forget, output, and the
forget gate gets ``FORGET_BIAS``. Each output row is 3 pen logits, then M mixture weights,
M x-means, M y-means, M log x-sigmas, M log y-sigmas and M raw correlations (blocks, as
sketch-rnn-js splits it). A step is stroke-5: (dx, dy, pen down, pen up, end), the
offsets in model units (training-data units over ``scale_factor``); a drawing starts
with ``START``, and a step's pen state says whether the move to the next point is drawn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from autosketch.data.sketchrnn import PARAMS_PER_COMPONENT, PEN_STATES, DecoderWeights, read_weights

# TensorFlow's BasicLSTMCell adds 1 to the forget gate (sketch-rnn-js does too).
FORGET_BIAS = 1.0
# Pen states of a stroke-5 step, by column.
PEN_DOWN, PEN_UP, PEN_END = 2, 3, 4
# The first input of every drawing: no offset, pen down.
START = np.array([0.0, 0.0, 1.0, 0.0, 0.0], dtype=np.float32)
# |rho| is kept below 1 so sqrt(1 - rho^2) and the density stay finite.
RHO_LIMIT = 1.0 - 1e-6
# Keeps log() off zero in the mixture's density.
LOG_FLOOR = 1e-12


@dataclass(frozen=True, eq=False)
class Mixture:
    """The next step's distribution for a batch of B states.

    Attributes:
        pen: (B, 3) probabilities of pen down, pen up, end.
        pi: (B, M) mixture weights; mu_x, mu_y, sigma_x, sigma_y, rho: (B, M) each, model units.
    """

    pen: np.ndarray
    pi: np.ndarray
    mu_x: np.ndarray
    mu_y: np.ndarray
    sigma_x: np.ndarray
    sigma_y: np.ndarray
    rho: np.ndarray


@dataclass(frozen=True, eq=False)
class Decoder:
    """A SketchRNN decoder: an LSTM of H units and a mixture of M bivariate normals.

    Attributes:
        name: the Quick, Draw! category it was trained on ("bird").
        scale_factor: training offsets (Quick, Draw!'s 256-unit grid) over model units.
        max_seq_len: the longest drawing (steps) it was trained on.
        output_w: (H, 6M + 3) float32; output_b: (6M + 3,).
        kernel: (5 + H, 4H) float32, input weight over recurrent weight; bias: (4H,).
        source: the file it was read from (None when built in memory).
    """

    name: str
    scale_factor: float
    max_seq_len: int
    output_w: np.ndarray
    output_b: np.ndarray
    kernel: np.ndarray
    bias: np.ndarray
    source: Path | None = None

    @classmethod
    def from_weights(cls, weights: DecoderWeights) -> Decoder:
        """The decoder of a file's weights (the kernel stacked as TensorFlow's)."""
        return cls(
            name=weights.name,
            scale_factor=weights.scale_factor,
            max_seq_len=weights.max_seq_len,
            output_w=weights.output_w,
            output_b=weights.output_b,
            kernel=np.ascontiguousarray(np.concatenate([weights.w_x, weights.w_h], axis=0)),
            bias=weights.bias,
            source=weights.source,
        )

    @property
    def hidden(self) -> int:
        return int(self.kernel.shape[1] // 4)

    @property
    def components(self) -> int:
        return int((self.output_w.shape[1] - PEN_STATES) // PARAMS_PER_COMPONENT)

    def zero_state(self, batch: int) -> tuple[np.ndarray, np.ndarray]:
        """(c, h): (B, H) float32 zeros each (mode 2 has no latent vector to start from)."""
        return np.zeros((batch, self.hidden), np.float32), np.zeros((batch, self.hidden), np.float32)

    def step(self, x: np.ndarray, c: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """One LSTM step. x: (B, 5) stroke-5 inputs (model units); c, h: (B, H). Returns (c, h)."""
        gates = np.concatenate([x, h], axis=1).astype(np.float32, copy=False) @ self.kernel + self.bias
        i, j, f, o = np.split(gates, 4, axis=1)
        c = c * _sigmoid(f + FORGET_BIAS) + _sigmoid(i) * np.tanh(j)
        return c, np.tanh(c) * _sigmoid(o)

    def mixture(self, h: np.ndarray, temperature: float = 1.0) -> Mixture:
        """The next step's distribution from h ((B, H)). ``temperature`` scales the sigmas by
        its square root and divides the pen and mixture logits by 0.5 + temperature / 2
        (sketch-rnn-js's discrete temperature: sharper choices, never a frozen argmax)."""
        z = h @ self.output_w + self.output_b
        pen_logits, rest = z[:, :PEN_STATES], z[:, PEN_STATES:]
        raw_pi, mu_x, mu_y, log_sx, log_sy, raw_rho = np.split(rest, PARAMS_PER_COMPONENT, axis=1)
        discrete = 0.5 + 0.5 * temperature
        spread = math.sqrt(temperature)
        return Mixture(
            pen=_softmax(pen_logits / discrete),
            pi=_softmax(raw_pi / discrete),
            mu_x=mu_x,
            mu_y=mu_y,
            sigma_x=np.exp(log_sx) * spread,
            sigma_y=np.exp(log_sy) * spread,
            rho=np.clip(np.tanh(raw_rho), -RHO_LIMIT, RHO_LIMIT),
        )

    def prime(self, steps: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Feed drawings to the LSTM, one batch: START, then each drawing's steps.

        Args:
            steps: (B, T, 5) stroke-5 steps in model units (T >= 1).

        Returns:
            (c, h) after the last step, (B, H) each, and the log-likelihood (B,) of steps
            2..T under the model at temperature 1 (offsets as model-unit densities, plus
            the pen states); the first step is where the drawing starts, which the model
            does not predict.
        """
        steps = np.asarray(steps, dtype=np.float32)
        batch = steps.shape[0]
        c, h = self.zero_state(batch)
        c, h = self.step(np.repeat(START[None], batch, axis=0), c, h)
        loglik = np.zeros(batch, np.float64)
        for t in range(steps.shape[1]):
            if t:
                loglik += self.log_density(self.mixture(h), steps[:, t])
            c, h = self.step(steps[:, t], c, h)
        return c, h, loglik

    def log_density(self, mix: Mixture, x: np.ndarray) -> np.ndarray:
        """log p(x) (B,) of stroke-5 steps x ((B, 5)) under ``mix``: the offset's mixture
        density (model units) plus the log-probability of its pen state."""
        dx = (x[:, :1] - mix.mu_x) / mix.sigma_x
        dy = (x[:, 1:2] - mix.mu_y) / mix.sigma_y
        one_minus = 1.0 - mix.rho**2
        exponent = -(dx**2 + dy**2 - 2.0 * mix.rho * dx * dy) / (2.0 * one_minus)
        log_norm = -np.log(2.0 * np.pi * mix.sigma_x * mix.sigma_y * np.sqrt(one_minus))
        terms = np.log(mix.pi + LOG_FLOOR) + log_norm + exponent
        top = terms.max(axis=1, keepdims=True)
        offset = (top + np.log(np.exp(terms - top).sum(axis=1, keepdims=True)))[:, 0]
        pen = np.log((mix.pen * x[:, PEN_DOWN:]).sum(axis=1) + LOG_FLOOR)
        return offset + pen

    def sample(
        self,
        c: np.ndarray,
        h: np.ndarray,
        max_steps: int,
        temperature: float,
        rng: np.random.Generator,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Continue B drawings from their state, one batch through the LSTM.

        Args:
            c, h: (B, H) states (``prime``'s, after the last step fed); max_steps: most
                steps drawn each.
            temperature: > 0; lower is tidier and more typical.
            rng: the only source of randomness.

        Returns:
            steps (B, max_steps, 5) in model units and lengths (B,): steps past a
            drawing's length (its end step included) are not part of it.
        """
        batch = c.shape[0]
        out = np.zeros((batch, max_steps, 5), np.float32)
        lengths = np.full(batch, max_steps, dtype=np.int64)
        done = np.zeros(batch, dtype=bool)
        rows = np.arange(batch)
        for t in range(max_steps):
            mix = self.mixture(h, temperature)
            k = _categorical(mix.pi, rng)
            pen = _categorical(mix.pen, rng)
            n1, n2 = rng.standard_normal(batch), rng.standard_normal(batch)
            rho = mix.rho[rows, k]
            x = mix.mu_x[rows, k] + mix.sigma_x[rows, k] * n1
            y = mix.mu_y[rows, k] + mix.sigma_y[rows, k] * (rho * n1 + np.sqrt(1.0 - rho**2) * n2)
            step = np.zeros((batch, 5), np.float32)
            step[:, 0], step[:, 1] = x, y
            step[rows, PEN_DOWN + pen] = 1.0
            step[done] = 0.0  # a drawing that has ended draws nothing more
            ended = (pen == PEN_END - PEN_DOWN) & ~done
            lengths[ended] = t
            done |= ended
            out[:, t] = step
            if done.all():
                return out[:, : t + 1], lengths
            c, h = self.step(step, c, h)
        return out, lengths


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (np.tanh(0.5 * x) + 1.0)


def _softmax(x: np.ndarray) -> np.ndarray:
    e = np.exp(x - x.max(axis=1, keepdims=True))
    return e / e.sum(axis=1, keepdims=True)


def _categorical(p: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """One index per row of p ((B, N) probabilities)."""
    cumulative = np.cumsum(p, axis=1)
    u = np.asarray(rng.random(p.shape[0]))[:, None] * cumulative[:, -1:]
    return np.minimum((cumulative < u).sum(axis=1), p.shape[1] - 1)


# ---------------------------------------------------------------------- reading


def read_decoder(path: str | Path) -> Decoder:
    """The decoder in ``path`` (``.gen.json`` or ``.gen.json.gz``; ``data.sketchrnn.read_weights``).

    Raises:
        InputError: the file cannot be read or is not a decoder (the message says why).
    """
    return Decoder.from_weights(read_weights(path))
