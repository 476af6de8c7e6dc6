"""SketchRNN decoders (Magenta): the published file format, the cache folder, the fetch.

Magenta published unconditional SketchRNN decoders for about 118 Quick, Draw! categories
as ``DECODER_URL/<category>.gen.json`` (the sketch-rnn-js ``large_models`` folder of
Google's public ``quickdraw-models`` bucket; the name in lower case with ``_`` for
spaces: ``palm_tree.gen.json``). Models Apache-2.0, trained on the Quick, Draw! dataset
(CC BY 4.0, Google).

They are cached in ``cache_root()/sketchrnn`` (``$AUTOSKETCH_CACHE``, else the user cache
folder, as the Quick, Draw! doodles); the sketchrnn guide reads every ``<name>.gen.json``
and ``<name>.gen.json.gz`` there. A fetch downloads into a temporary file in that folder,
checks that it is a decoder (``read_weights``) and renames it into place, so the cache
never holds a half-written one; offline, it fails at once in one line.

The format, as read from the files: a JSON list ``[info, shapes, weights]``; ``info`` has
``name``, ``scale_factor`` (training divided the offsets by it) and ``max_seq_len``;
``shapes`` is ``[[H, 6M + 3], [6M + 3], [5, 4H], [H, 4H], [4H]]`` (output weight and bias,
the LSTM's input weight, recurrent weight and bias); ``weights`` one base64 string per
shape of little-endian int16 codes, a weight being ``WEIGHT_RANGE * code / INT16_MAX``.
"""

from __future__ import annotations

import base64
import binascii
import gzip
import io
import json
import math
import os
import urllib.error
import urllib.parse
import urllib.request
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from autosketch import __version__
from autosketch.data.cache import cache_root, made_folder
from autosketch.data.categories import CATEGORIES
from autosketch.data.download import TIMEOUT_S, check_base_url
from autosketch.data.quickdraw import category_name
from autosketch.errors import BackendUnavailableError, InputError, one_line
from autosketch.fileio import OutputWriter

DECODER_URL = "https://storage.googleapis.com/quickdraw-models/sketchRNN/large_models"
CREDIT = "SketchRNN decoders by Google Magenta (Apache-2.0), trained on the Quick, Draw! dataset (CC BY 4.0)"
# The suffixes of a decoder file in the cache (a plain one is read before a gzipped one).
SUFFIXES = (".gen.json", ".gen.json.gz")
# The published weights are int16 codes of values in [-WEIGHT_RANGE, WEIGHT_RANGE].
WEIGHT_RANGE = 10.0
INT16_MAX = 32767
# Outputs per mixture component (pi, mu x, mu y, sigma x, sigma y, rho) and the pen logits.
PARAMS_PER_COMPONENT, PEN_STATES = 6, 3
# A large decoder is about 9 MB of JSON (3.4 M int16 weights in base64); a file (or what
# it unpacks to) past this is no decoder and is refused, and a download stops there.
MAX_DECODER_BYTES = 64 * 1024 * 1024
CHUNK = 1 << 16


@dataclass(frozen=True, eq=False)
class DecoderWeights:
    """A decoder file's contents.

    Attributes:
        name: the category it was trained on (the file's, else its file name's).
        scale_factor: training offsets over model units; max_seq_len: the longest training drawing.
        output_w: (H, 6M + 3) float32; output_b: (6M + 3,); w_x: (5, 4H); w_h: (H, 4H); bias: (4H,).
        source: the file (None when parsed from memory).
    """

    name: str
    scale_factor: float
    max_seq_len: int
    output_w: np.ndarray
    output_b: np.ndarray
    w_x: np.ndarray
    w_h: np.ndarray
    bias: np.ndarray
    source: Path | None = None


@dataclass(frozen=True)
class FetchedDecoder:
    """What ``fetch_decoders`` left in the cache: ``status`` is ``downloaded`` or ``cached``."""

    category: str
    path: Path
    size: int
    status: str


# ---------------------------------------------------------------------- names and places


def sketchrnn_folder(cache: str | os.PathLike[str] | None = None) -> Path:
    """Where decoders are cached (under ``cache``, default ``cache_root()``)."""
    return (cache_root() if cache is None else Path(cache)) / "sketchrnn"


def decoder_stem(category: str) -> str:
    """The published file name of ``category``'s decoder, without suffix ("palm tree" -> "palm_tree")."""
    return category_name(category).lower().replace(" ", "_")


def decoder_url(category: str, base_url: str = DECODER_URL) -> str:
    return f"{base_url.rstrip('/')}/{urllib.parse.quote(decoder_stem(category))}{SUFFIXES[0]}"


def cached_decoders(folder: str | os.PathLike[str] | None = None) -> dict[str, Path]:
    """Category (the Quick, Draw! spelling when it is one: "palm tree") -> its decoder file
    in ``folder`` (default ``sketchrnn_folder()``), for every ``*.gen.json(.gz)`` there."""
    where = sketchrnn_folder() if folder is None else Path(folder)
    if not where.is_dir():
        return {}
    by_stem = {c.lower().replace(" ", "_"): c for c in CATEGORIES}
    found: dict[str, Path] = {}
    for suffix in SUFFIXES:
        for path in sorted(where.glob(f"*{suffix}")):
            stem = path.name[: -len(suffix)]
            if stem and path.is_file():
                found.setdefault(by_stem.get(stem.lower(), stem.replace("_", " ")), path)
    return found


# ---------------------------------------------------------------------- reading


def read_weights(path: str | os.PathLike[str]) -> DecoderWeights:
    """The decoder in ``path`` (``.gen.json``, or gzipped when its name ends in ``.gz``).

    Raises:
        InputError: the file cannot be read, is too big or is not a decoder in the
            published format (the message names the file and what is wrong).
    """
    path = Path(path)
    try:
        if path.stat().st_size > MAX_DECODER_BYTES:
            raise InputError(f"{path} is over {MAX_DECODER_BYTES >> 20} MB: not a SketchRNN decoder")
        data = path.read_bytes()
        if path.name.endswith(".gz"):
            with gzip.GzipFile(fileobj=io.BytesIO(data)) as unzipped:
                data = unzipped.read(MAX_DECODER_BYTES + 1)
            if len(data) > MAX_DECODER_BYTES:
                raise InputError(f"{path} unpacks to over {MAX_DECODER_BYTES >> 20} MB: not a SketchRNN decoder")
        document = json.loads(data)
    except OSError as exc:
        raise InputError(f"cannot read the SketchRNN decoder {path}: {exc.strerror or exc}") from None
    except (ValueError, EOFError, RecursionError) as exc:  # JSON, UTF-8 or gzip
        raise InputError(f"{path} is not a SketchRNN decoder (not JSON: {one_line(exc)})") from None
    return parse_weights(document, source=path)


def parse_weights(document: Any, source: Path | None = None) -> DecoderWeights:
    """The decoder of a parsed ``[info, shapes, weights]`` list (``read_weights``)."""
    where = str(source) if source is not None else "the decoder"

    def bad(why: str) -> InputError:
        return InputError(f"{where} is not a SketchRNN decoder: {why}")

    if not (isinstance(document, list) and len(document) == 3):
        raise bad("expected a JSON list [info, shapes, weights]")
    info, shapes, weights = document
    if not isinstance(info, dict):
        raise bad("its info is not an object")
    scale = info.get("scale_factor")
    if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not math.isfinite(scale) or scale <= 0:
        raise bad(f"scale_factor must be a positive number, got {one_line(repr(scale))}")
    max_len = info.get("max_seq_len")
    if isinstance(max_len, bool) or not isinstance(max_len, int) or max_len < 1:
        raise bad(f"max_seq_len must be a positive integer, got {one_line(repr(max_len))}")
    if not (isinstance(shapes, list) and isinstance(weights, list) and len(shapes) == len(weights) == 5):
        raise bad("expected 5 shapes and 5 weight strings (output weight and bias, LSTM input, recurrent, bias)")
    arrays = [_weights(s, w, k, bad) for k, (s, w) in enumerate(zip(shapes, weights))]
    output_w, output_b, w_x, w_h, bias = arrays
    hidden = w_h.shape[0] if w_h.ndim == 2 else 0
    outputs = output_w.shape[1] if output_w.ndim == 2 else 0
    components, extra = divmod(outputs - PEN_STATES, PARAMS_PER_COMPONENT)
    if not (
        hidden > 0
        and output_w.shape == (hidden, outputs)
        and output_b.shape == (outputs,)
        and w_x.shape == (5, 4 * hidden)
        and w_h.shape == (hidden, 4 * hidden)
        and bias.shape == (4 * hidden,)
        and components > 0
        and not extra
    ):
        raise bad(f"the shapes {[list(a.shape) for a in arrays]} are not [[H, 6M+3], [6M+3], [5, 4H], [H, 4H], [4H]]")
    name = info.get("name")
    fallback = source.name.split(".")[0] if source is not None else "decoder"
    return DecoderWeights(
        name=name if isinstance(name, str) and name.strip() else fallback,
        scale_factor=float(scale),
        max_seq_len=max_len,
        output_w=output_w,
        output_b=output_b,
        w_x=w_x,
        w_h=w_h,
        bias=bias,
        source=source,
    )


def _weights(shape: Any, text: Any, index: int, bad: Any) -> np.ndarray:
    if not (isinstance(shape, list) and shape and all(type(n) is int and n > 0 for n in shape)):
        raise bad(f"shape {index + 1} is not a list of positive integers: {one_line(repr(shape))[:80]}")
    if not isinstance(text, str):
        raise bad(f"weights {index + 1} is not a base64 string")
    try:
        raw = base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError):
        raise bad(f"weights {index + 1} is not base64") from None
    if len(raw) % 2 or len(raw) // 2 != math.prod(shape):
        raise bad(f"weights {index + 1} hold {len(raw) / 2:g} values, not the {math.prod(shape)} of shape {shape}")
    codes = np.frombuffer(raw, dtype="<i2")
    return (codes.astype(np.float32) * np.float32(WEIGHT_RANGE / INT16_MAX)).reshape(shape)


def encode_weights(values: np.ndarray) -> str:
    """The published encoding of float weights in [-WEIGHT_RANGE, WEIGHT_RANGE] (base64 of
    little-endian int16 codes); for building decoders in tests."""
    codes = np.clip(np.round(np.asarray(values, np.float64) * INT16_MAX / WEIGHT_RANGE), -INT16_MAX, INT16_MAX)
    return base64.b64encode(codes.astype("<i2").tobytes()).decode("ascii")


def tiny_decoder_json(
    name: str, hidden: int = 8, components: int = 20, seed: int = 0, max_seq_len: int = 80, ends: bool = True
) -> list:
    """A decoder in the published format with ``hidden`` units and small random weights:
    the code path of a real one, on a machine that has none (tests, ``autosketch bench``).
    ``ends=False`` makes the end-of-drawing state all but impossible (its bias at the
    bottom of the range): every drawing runs to its last step."""
    rng = np.random.default_rng(seed)
    outputs = PARAMS_PER_COMPONENT * components + PEN_STATES
    shapes = [[hidden, outputs], [outputs], [5, 4 * hidden], [hidden, 4 * hidden], [4 * hidden]]
    # Weights of about this spread keep a random LSTM's gates off saturation.
    spread = 0.3
    values = [rng.normal(0.0, spread, size=s) for s in shapes]
    if not ends:
        values[1][PEN_STATES - 1] = -WEIGHT_RANGE
    # A real decoder's scale factor is 60-90 (the published ones).
    info = {"mode": 2, "version": 6, "name": name, "max_seq_len": max_seq_len, "scale_factor": 70.0}
    return [info, shapes, [encode_weights(v) for v in values]]


# ---------------------------------------------------------------------- fetching


def fetch_decoders(
    categories: list[str],
    *,
    base_url: str = DECODER_URL,
    cache: str | os.PathLike[str] | None = None,
    timeout_s: float = TIMEOUT_S,
    max_bytes: int = MAX_DECODER_BYTES,
) -> list[FetchedDecoder]:
    """Download the decoders of ``categories`` into ``sketchrnn_folder(cache)``, in order;
    one already there is not fetched again.

    Raises:
        InputError: an unknown category (all are checked first), a base URL that is not
            http(s), an unwritable cache, or an address that answers 404 (no decoder).
        BackendUnavailableError: the server cannot be reached or sends what is not a
            decoder. Decoders fetched before it stay cached.
    """
    names = list(dict.fromkeys(category_name(c) for c in categories))
    if not names:
        raise InputError("no categories given")
    check_base_url(base_url)
    folder = made_folder(sketchrnn_folder(cache))
    cached = cached_decoders(folder)
    results = []
    for name in names:
        if name in cached:
            results.append(FetchedDecoder(name, cached[name], cached[name].stat().st_size, "cached"))
            continue
        url = decoder_url(name, base_url)
        data = _download(name, url, timeout_s, max_bytes)
        final = folder / f"{decoder_stem(name)}{SUFFIXES[0]}"
        _install(final, data, name, url)
        results.append(FetchedDecoder(name, final, len(data), "downloaded"))
    return results


def _download(name: str, url: str, timeout_s: float, max_bytes: int) -> bytes:
    """The body at ``url`` (at most ``max_bytes``), or a one-line error that says what to do."""
    request = urllib.request.Request(url, headers={"User-Agent": f"autosketch/{__version__}"})
    host = urllib.parse.urlsplit(url).netloc
    try:
        with urllib.request.urlopen(request, timeout=timeout_s) as response:
            chunks, size = [], 0
            while chunk := response.read(CHUNK):
                size += len(chunk)
                if size > max_bytes:
                    raise BackendUnavailableError(
                        f"refused the decoder of {name!r} from {url}: more than {max_bytes:,} bytes, "
                        "no SketchRNN decoder is that big; it was not kept"
                    )
                chunks.append(chunk)
            return b"".join(chunks)
    except urllib.error.HTTPError as exc:
        exc.close()
        if exc.code in (404, 410):
            raise InputError(
                f"{url} answered HTTP {exc.code}: there is no SketchRNN decoder of {name!r} there (Magenta published "
                "about 118 categories); check the name, or the mirror's address (--base-url)"
            ) from None
        raise BackendUnavailableError(
            f"{url} answered HTTP {exc.code} {one_line(exc.reason)}; try again later, or fetch from a mirror (--base-url)"
        ) from None
    except urllib.error.URLError as exc:  # offline, no such host, refused, timed out
        reason = exc.reason
        why = "timed out" if isinstance(reason, TimeoutError) else one_line(getattr(reason, "strerror", None) or reason)
        raise BackendUnavailableError(
            f"cannot reach {host} to fetch the decoder of {name!r} ({why}): check the internet connection and run "
            "the command again, or fetch from a mirror (--base-url)"
        ) from None
    except (TimeoutError, OSError) as exc:  # the connection broke mid-body
        why = "timed out" if isinstance(exc, TimeoutError) else one_line(exc.strerror or exc)
        raise BackendUnavailableError(
            f"the download of the decoder of {name!r} from {host} broke off ({why}); nothing was kept, "
            "run the command again"
        ) from None


def _install(final: Path, data: bytes, name: str, url: str) -> None:
    """Check ``data`` is a decoder, then write it to ``final`` atomically (``OutputWriter``:
    a temporary file in the same folder, renamed into place; nothing is left on a failure)."""
    try:
        parse_weights(json.loads(data))
    except (ValueError, RecursionError, InputError) as exc:
        why = str(exc).partition(": ")[2] if isinstance(exc, InputError) else "not JSON"
        raise BackendUnavailableError(
            f"refused the decoder of {name!r} from {url}: {why or 'not a decoder'}; it was not kept"
        ) from None
    OutputWriter().write(final, data, what="cache file")
