"""Issue 15, the SVG side: every bad input gets one clear error, the input's bytes are kept,
and the work a document can cause is bounded before the expensive parse."""

from __future__ import annotations

import codecs
import time

import numpy as np
import pytest

from autosketch.errors import SVGLimitError, SVGParseError
from autosketch.progress import ProgressRecorder
from autosketch.sketch import Stroke
from autosketch.svg import ReadLimits, read_svg, svg_bytes, svg_text

SVG_OPEN = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">'
STROKE = '<path d="M0 0 L1 1" stroke="#000"/>'
BODY = f"{SVG_OPEN}\n{STROKE}\n</svg>\n"
NEW = Stroke(np.array([[[10.0, 10.0], [20.0, 20.0], [30.0, 20.0], [40.0, 10.0]]]), origin="generated")


def declared(encoding: str, body: str = BODY) -> str:
    return f'<?xml version="1.0" encoding="{encoding}"?>\n{body}'


def completed(data: bytes) -> bytes:
    """The bytes the writer gives for ``data`` with one new stroke."""
    return svg_bytes(read_svg(data).with_generated([NEW]))


def assert_kept_around_the_group(data: bytes, out: bytes, encoding: str) -> None:
    """Every byte of ``data`` is in ``out``, in order, with the group inserted at one place."""
    cut = data.rindex("</svg>".encode(encoding))
    assert out.startswith(data[:cut]) and out.endswith(data[cut:])
    assert len(out) > len(data)


# Finding 5: declared encodings that are not character encodings, or cannot write back.


@pytest.mark.parametrize(
    "encoding, message",
    [
        ("rot13", "which is not a character encoding"),
        ("hex", "which is not a character encoding"),
        ("base64", "which is not a character encoding"),
        ("uu", "which is not a character encoding"),
        ("zlib", "which is not a character encoding"),
        ("bz2", "which is not a character encoding"),
        ("quopri", "which is not a character encoding"),
        ("punycode", "is not valid punycode text"),
        ("no-such-encoding", "declares an unknown encoding"),
        ("idna", "does not give back the file's own bytes"),
        ("utf-16", "its bytes do not read as utf-16"),
        ("cp037", "its bytes do not read as cp037"),
    ],
)
def test_declared_encodings_that_cannot_round_trip_are_one_parse_error(encoding, message):
    with pytest.raises(SVGParseError, match=message) as info:
        read_svg(declared(encoding).encode("latin-1"))
    assert "\n" not in str(info.value)


def test_declared_encoding_in_text_input_must_encode_it():
    with pytest.raises(SVGParseError, match="'hex', which cannot write this text back unchanged"):
        read_svg(declared("hex"))


@pytest.mark.parametrize("encoding", ["ISO-8859-1", "windows-1252", "utf-7", "Shift_JIS", "UTF-8"])
def test_text_encodings_are_accepted_and_kept(encoding):
    data = declared(encoding).encode(encoding)
    out = completed(data)
    assert_kept_around_the_group(data, out, codecs.lookup(encoding).name)
    assert len(read_svg(out).generated_strokes) == 1


# Finding 15: encodings whose Python codec would not keep the input verbatim.


def test_utf_8_sig_without_a_bom_gets_no_bom():
    data = declared("utf_8_sig").encode("utf-8")
    out = completed(data)
    assert not out.startswith(codecs.BOM_UTF8)
    assert_kept_around_the_group(data, out, "utf-8")


def test_utf_8_sig_with_a_bom_keeps_exactly_one():
    data = codecs.BOM_UTF8 + declared("utf_8_sig").encode("utf-8")
    out = completed(data)
    assert out.startswith(codecs.BOM_UTF8) and not out[3:].startswith(codecs.BOM_UTF8)
    assert_kept_around_the_group(data, out, "utf-8")


def test_unicode_escape_with_newlines_is_refused_not_rewritten():
    with pytest.raises(SVGParseError, match="does not give back the file's own bytes"):
        read_svg(declared("unicode_escape").encode("latin-1"))


# Finding 10: UTF-16 (and UTF-32) without a BOM.


@pytest.mark.parametrize("encoding", ["utf-16-le", "utf-16-be", "utf-32-le", "utf-32-be"])
@pytest.mark.parametrize("text", [BODY, declared("UTF-16"), "\n" + BODY], ids=["bare", "declared", "newline"])
def test_wide_encodings_without_a_bom_are_read_and_written_back(encoding, text):
    if "UTF-16" in text and "32" in encoding:
        text = text.replace("UTF-16", "UTF-32")
    data = text.encode(encoding)
    sketch = read_svg(data)
    assert sketch.source.encoding == encoding and len(sketch.strokes) == 1
    out = completed(data)
    assert_kept_around_the_group(data, out, encoding)
    assert len(read_svg(out).strokes) == 2


def test_a_document_that_cannot_be_written_back_is_refused_at_read_time(monkeypatch):
    import autosketch.svg.write as write

    def no_end(text, name):
        raise SVGParseError(f"cannot find where the root element of {name} ends, to insert the new strokes.")

    monkeypatch.setattr(write, "locate_root_end", no_end)
    with pytest.raises(SVGParseError, match="cannot find where the root element of the SVG data ends"):
        read_svg(BODY.encode())


def test_nul_characters_are_refused_with_their_position():
    with pytest.raises(SVGParseError, match=r"contains a NUL character at line 2, column 4"):
        read_svg(f"{SVG_OPEN}\n<g>\x00</g>{STROKE}</svg>".encode())


# Finding 13 (SVG side): lone surrogates and numbers in messages.


def test_lone_surrogates_are_named_not_a_traceback():
    with pytest.raises(SVGParseError, match=r"lone surrogate U\+D800 at line 1, column 74"):
        read_svg(f'{SVG_OPEN}<path id="a\ud800" d="M0 0 L1 1" stroke="#000"/></svg>')
    with pytest.raises(SVGParseError, match="reference to invalid character number"):
        read_svg(f"{SVG_OPEN}<text>&#xD800;</text>{STROKE}</svg>".encode())
    raw = codecs.BOM_UTF16_LE + f"{SVG_OPEN}<text>".encode("utf-16-le") + b"\x00\xd8"
    with pytest.raises(SVGParseError, match="is not valid utf-16-le text"):
        read_svg(raw + f"</text>{STROKE}</svg>".encode("utf-16-le"))


def test_a_coordinate_just_past_the_limit_is_printed_exactly():
    with pytest.raises(SVGParseError, match=r"coordinate of 10000001, beyond ±10000000 user units"):
        read_svg(f'{SVG_OPEN}<path d="M0 0 L10000001 1" stroke="#000"/></svg>')


# Finding 8: progress frames in the document's own encoding.


def test_progress_frames_keep_the_documents_encoding(tmp_path):
    data = codecs.BOM_UTF16_LE + declared("UTF-16").encode("utf-16-le")
    sketch = read_svg(data).with_generated([NEW])
    ProgressRecorder(tmp_path).add(7, sketch)
    frame = (tmp_path / "frame_0007.svg").read_bytes()
    assert frame == svg_bytes(sketch) == svg_text(sketch).encode("utf-16-le")
    assert len(read_svg(frame).generated_strokes) == 1
