"""Writing SVG: the original document verbatim, one generated group, atomic files."""

from __future__ import annotations

import os

import numpy as np
import pytest

from autosketch.errors import InputError
from autosketch.sketch import FilledShape, Sketch, Stroke, SVGSource, ViewBox
from autosketch.svg import GENERATED_ATTRIBUTE, read_svg, svg_text, write_svg
from autosketch.svg.write import GROUP_OPEN

SVG_NS = "http://www.w3.org/2000/svg"
INPUT = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    "<!-- drawn by hand -->\n"
    f'<svg xmlns="{SVG_NS}" xmlns:xlink="http://www.w3.org/1999/xlink" viewBox="0 0 100 100">\n'
    "  <title>house</title>\n"
    '  <defs><linearGradient id="g"><stop offset="0"/></linearGradient></defs>\n'
    '  <path id="roof" d="M 10 50 L 50 10 L 90 50" stroke="#333" stroke-width="2" fill="none"/>\n'
    '  <text x="5" y="95">my   house</text>\n'
    '  <image xlink:href="data:image/png;base64,AAAA" width="1" height="1"/>\n'
    "</svg>\n"
    "<!-- trailing: </svg> -->\n"
)
NEW = [
    Stroke.from_polyline(
        np.array([[20.0, 90.0], [20.12345, 60.0], [80.0, 60.5]]), width=2.5, opacity=0.5, color=(1, 0.5, 0)
    ),
    Stroke(np.array([[[1, 2], [3, 4], [5, 6], [7, 8]]], float), width=1.0),
]


def completed(text: str = INPUT) -> tuple[Sketch, Sketch]:
    sketch = read_svg(text)
    return sketch, sketch.with_generated(NEW)


def test_original_text_is_kept_verbatim_with_one_group_before_the_root_end():
    _, done = completed()
    out = svg_text(done)
    cut = INPUT.index("</svg>\n<!-- trailing")
    assert out.startswith(INPUT[:cut]) and out.endswith(INPUT[cut:])
    group = out[cut : len(out) - (len(INPUT) - cut)]
    assert group.startswith(GROUP_OPEN) and group.count("<path ") == 2 and group.count("<g ") == 1
    for kept in ('<text x="5" y="95">my   house</text>', "<title>house</title>", "base64,AAAA", "<defs>"):
        assert out.count(kept) == 1


def test_group_and_path_attributes():
    _, done = completed()
    out = svg_text(done)
    assert (
        f'<g xmlns="{SVG_NS}" {GENERATED_ATTRIBUTE}="generated" fill="none" stroke-linecap="round" '
        'stroke-linejoin="round">' in out
    )
    assert 'stroke="#ff8000" stroke-width="2.5" stroke-opacity="0.5"/>' in out
    assert '<path d="M1 2 C3 4 5 6 7 8" stroke="#000000" stroke-width="1"/>' in out  # opacity 1: omitted


def test_no_new_strokes_writes_the_original_unchanged():
    sketch, _ = completed()
    assert svg_text(sketch) == INPUT


def test_round_trip_recognises_generated_strokes():
    sketch, done = completed()
    again = read_svg(svg_text(done))
    assert again.input_strokes == sketch.input_strokes
    generated = again.generated_strokes
    assert len(generated) == len(NEW)
    for got, want in zip(generated, NEW):
        np.testing.assert_allclose(got.segments, want.segments, atol=0.5e-3)
        assert got.width == pytest.approx(want.width, abs=0.5e-3)
        assert got.opacity == pytest.approx(want.opacity, abs=0.5e-3)
        assert got.color == pytest.approx(want.color, abs=0.5 / 255)
        assert got.element_index is not None


def test_completing_twice_appends_a_second_group_and_keeps_the_first():
    _, done = completed()
    first = svg_text(done)
    extra = Stroke.from_polyline(np.array([[0.0, 0.0], [5.0, 5.0]]))
    second = svg_text(read_svg(first).with_generated([extra]))
    cut = first.index("</svg>\n<!-- trailing")
    assert second.startswith(first[:cut]) and second.endswith(first[cut:])
    assert second.count(GROUP_OPEN) == 2
    assert len(read_svg(second).generated_strokes) == 3


def test_a_new_input_stroke_cannot_be_added_to_a_document():
    sketch, _ = completed()
    with pytest.raises(ValueError, match="only strokes with origin 'generated'"):
        svg_text(sketch.with_strokes(sketch.strokes + (NEW[0],)))


def test_prefixed_root():
    text = f'<svg:svg xmlns:svg="{SVG_NS}" viewBox="0 0 10 10">'
    text += '<svg:path d="M0 0 L1 1" stroke="#000"/></svg:svg >'
    out = svg_text(read_svg(text).with_generated(NEW))
    assert out.startswith(text[: text.index("</svg:svg >")]) and out.endswith("</svg:svg >")
    again = read_svg(out)
    assert [s.origin for s in again.strokes] == ["input", "generated", "generated"]


def test_self_closing_root():
    source = SVGSource(f'<svg xmlns="{SVG_NS}" viewBox="0 0 10 10" />')
    sketch = Sketch(ViewBox(0, 0, 10, 10), source=source).with_generated(NEW[:1])
    out = svg_text(sketch)
    assert out.startswith(f'<svg xmlns="{SVG_NS}" viewBox="0 0 10 10" >{GROUP_OPEN}') and out.endswith("</svg>")
    assert [s.origin for s in read_svg(out).strokes] == ["generated"]


def test_the_document_encoding_is_kept(tmp_path):
    text = '<?xml version="1.0" encoding="ISO-8859-1"?>\n' + (
        f'<svg xmlns="{SVG_NS}" viewBox="0 0 10 10"><!-- café --><path d="M0 0 L1 1" stroke="#000"/></svg>'
    )
    data = text.encode("latin-1")
    out = tmp_path / "out.svg"
    write_svg(read_svg(data).with_generated(NEW), out)
    written = out.read_bytes()
    cut = data.index(b"</svg>")
    assert written.startswith(data[:cut]) and written.endswith(data[cut:])
    assert read_svg(out).source.text.count("café") == 1


def test_fresh_document_without_source():
    triangle = np.array([[[0, 0], [1, 0], [2, 0], [3, 3]], [[3, 3], [2, 2], [1, 1], [0, 0]]], float)
    fill = FilledShape((triangle,), color=(0, 0, 1), opacity=0.5, even_odd=True)
    drawn = Stroke.from_polyline(np.array([[1.0, 1.0], [9.0, 9.0]]), width=2, color=(0, 1, 0), element_index=4)
    sketch = Sketch(ViewBox(-5, 0, 50, 20.5), strokes=(drawn,), fills=(fill,)).with_generated(NEW)
    text = svg_text(sketch)
    assert text.startswith(f'<svg xmlns="{SVG_NS}" viewBox="-5 0 50 20.5"')
    again = read_svg(text)
    assert again.viewbox == sketch.viewbox
    assert [s.origin for s in again.strokes] == ["input", "generated", "generated"]
    np.testing.assert_allclose(again.strokes[0].segments, drawn.segments, atol=0.5e-3)
    assert again.strokes[0].color == (0, 1, 0) and again.strokes[0].width == 2
    (fill_back,) = again.fills
    assert fill_back.even_odd and fill_back.color == (0, 0, 1) and fill_back.opacity == pytest.approx(0.5)
    np.testing.assert_allclose(fill_back.subpaths[0], triangle, atol=0.5e-3)


def test_writing_leaves_the_input_file_alone(tmp_path):
    source = tmp_path / "in.svg"
    source.write_text(INPUT, encoding="utf-8")
    os.utime(source, (1_000_000_000, 1_000_000_000))
    before = (source.read_bytes(), source.stat().st_mtime_ns)
    _, done = completed(source)
    write_svg(done, tmp_path / "out.svg", protect=source)
    assert (source.read_bytes(), source.stat().st_mtime_ns) == before
    assert (tmp_path / "out.svg").read_text(encoding="utf-8") == svg_text(done)


def test_refuses_to_overwrite_the_protected_input(tmp_path):
    source = tmp_path / "in.svg"
    source.write_text(INPUT, encoding="utf-8")
    (tmp_path / "link.svg").symlink_to(source)
    _, done = completed(source)
    for target in (source, tmp_path / "link.svg", tmp_path / "." / "in.svg"):
        with pytest.raises(InputError, match="refusing to overwrite the input file"):
            write_svg(done, target, protect=source)
    assert source.read_text(encoding="utf-8") == INPUT


def test_atomic_write_leaves_destination_untouched_on_failure(tmp_path, monkeypatch):
    destination = tmp_path / "out.svg"
    destination.write_text("previous", encoding="utf-8")
    _, done = completed()

    def failing_replace(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(InputError, match="cannot write .*out.svg: No space left on device"):
        write_svg(done, destination)
    assert destination.read_text(encoding="utf-8") == "previous"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.svg"]  # no temp file left


def test_real_replace_failure_onto_a_directory(tmp_path):
    destination = tmp_path / "out.svg"
    destination.mkdir()
    (destination / "keep.txt").write_text("keep", encoding="utf-8")
    with pytest.raises(InputError, match="cannot write"):
        write_svg(completed()[1], destination)
    assert (destination / "keep.txt").read_text(encoding="utf-8") == "keep"
    assert [p.name for p in tmp_path.iterdir()] == ["out.svg"]


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="needs a non-root POSIX user")
def test_read_only_directory(tmp_path):
    directory = tmp_path / "ro"
    directory.mkdir()
    directory.chmod(0o555)
    try:
        with pytest.raises(InputError, match="cannot write"):
            write_svg(completed()[1], directory / "out.svg")
        assert list(directory.iterdir()) == []
    finally:
        directory.chmod(0o755)


def test_write_success_leaves_no_temp_files_and_a_normal_mode(tmp_path):
    _, done = completed()
    write_svg(done, tmp_path / "out.svg")
    assert [p.name for p in tmp_path.iterdir()] == ["out.svg"]
    umask = os.umask(0)
    os.umask(umask)
    assert (tmp_path / "out.svg").stat().st_mode & 0o777 == 0o666 & ~umask


def test_missing_directory_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="cannot write"):
        write_svg(completed()[1], tmp_path / "nope" / "out.svg")


def test_the_insertion_split_is_where_the_writer_puts_its_group():
    from autosketch.svg.write import insertion_split

    text = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 9 9"><path d="M1 1 L8 8" stroke="#000"/></svg>\n<!-- end -->'
    before, after = insertion_split(text)
    assert before + after == text and after == "</svg>\n<!-- end -->"
    opened = insertion_split('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 9 9"/>')
    assert opened == ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 9 9">', "</svg>")
