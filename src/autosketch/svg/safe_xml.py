"""The hostile-input gate: every byte of an SVG document passes here before anything else.

``read_document`` checks the size before reading, decodes the bytes (keeping the text
exactly as in the file, so it can be written back byte for byte), and parses it with
defusedxml (no entities, no external references) while counting elements, depth and
the work of path data (``path_data``) against ``ReadLimits``. ``locate_root_end`` finds
where the root element closes, for the writer.
"""

from __future__ import annotations

import codecs
import os
import re
import stat
import xml.etree.ElementTree as ET
import xml.parsers.expat
from dataclasses import dataclass
from pathlib import Path

from defusedxml import DefusedXmlException, EntitiesForbidden
from defusedxml.ElementTree import DefusedXMLParser

from autosketch.errors import InputError, SVGLimitError, SVGParseError
from autosketch.svg.limits import ReadLimits
from autosketch.svg.names import SVG_NS, shown
from autosketch.svg.path_data import PathWorkCounter

# Accepted root tags: the SVG namespace, or a hand-written ``<svg>`` with no namespace.
ROOT_TAGS = (f"{{{SVG_NS}}}svg", "svg")
# How messages name a sketch's document when the writer has no file name for it.
SOURCE_NAME = "the sketch's source document"

_XML_DECLARATION = re.compile(r"""^\s*<\?xml[^>]*?encoding\s*=\s*["']([A-Za-z][A-Za-z0-9._-]*)["']""")
_POSITION_SUFFIX = re.compile(r": line \d+, column \d+$")
# Characters no XML document may contain that expat does not reject in a str: it stops at
# a NUL, and a lone surrogate cannot even be handed to it (UnicodeEncodeError).
_NOT_XML_CHARACTER = re.compile("[\x00\ud800-\udfff]")
# Bytes searched for the XML declaration: it must come first, and its longest legal form
# (version, a long encoding name, standalone, spaces) fits well within this.
_DECLARATION_BYTES = 512

# Byte-order marks, longest first; the BOM is kept in the text as U+FEFF.
_BOMS = (
    (codecs.BOM_UTF32_LE, "utf-32-le"),
    (codecs.BOM_UTF32_BE, "utf-32-be"),
    (codecs.BOM_UTF8, "utf-8"),
    (codecs.BOM_UTF16_LE, "utf-16-le"),
    (codecs.BOM_UTF16_BE, "utf-16-be"),
)
# Without a BOM, a document in these encodings shows itself by its first code unit
# (XML 1.0 Appendix F), which must be "<" or white space; UTF-32 first, as its "<" (3C 00 00
# 00 in little-endian) also starts like UTF-16-LE.
_WIDE_ENCODINGS = (("utf-32-le", 4), ("utf-32-be", 4), ("utf-16-le", 2), ("utf-16-be", 2))
_FIRST_CHARACTERS = frozenset("< \t\r\n")
# Python codecs that strip a BOM when decoding or add one when encoding -> BOM-free forms.
_BOM_FREE = {"utf-8-sig": "utf-8", "utf-16": "utf-16-be", "utf-32": "utf-32-be"}
# Magic numbers of files people pass by mistake: (prefix, what it is).
_NOT_SVG = (
    (b"\x89PNG", "a PNG image"),
    (b"\xff\xd8\xff", "a JPEG image"),
    (b"GIF8", "a GIF image"),
    (b"%PDF", "a PDF document"),
    (b"\x1f\x8b", "gzip data (a compressed .svgz? decompress it first)"),
    (b"PK\x03\x04", "a ZIP archive"),
)


@dataclass(frozen=True)
class Document:
    """A checked SVG document.

    Attributes:
        name: how messages name it (the path, or "the SVG text" / "the SVG data").
        text: the decoded text exactly as stored (a byte-order mark kept as U+FEFF).
        encoding: the Python codec that turns ``text`` back into the original bytes.
        root: the parsed element tree (a private copy; callers may change it).
    """

    name: str
    text: str
    encoding: str
    root: ET.Element


def _is_document_text(source: str) -> bool:
    """Whether a ``str`` source is document text (its first non-blank character is "<"), not a path."""
    return source.lstrip("\ufeff \t\r\n").startswith("<")


def source_path(source: object) -> Path | None:
    """The file ``read_document`` reads for ``source``: an ``os.PathLike``, or a ``str`` that is
    not document text; None for content (bytes, SVG text) and for anything else."""
    if isinstance(source, os.PathLike) or (isinstance(source, str) and not _is_document_text(source)):
        return Path(os.fsdecode(os.fspath(source)))
    return None


def read_document(source: str | os.PathLike | bytes, limits: ReadLimits) -> Document:
    """Read, decode and parse ``source`` within ``limits``.

    ``bytes`` are document content; a ``str`` whose first non-blank character is "<"
    is document text; any other ``str`` or ``os.PathLike`` is a file path.

    Raises:
        InputError: the file cannot be opened or is not a regular file.
        SVGLimitError: the document is over a size, element, depth or path-work limit.
        SVGParseError: it is empty, not text, not well-formed XML, hostile XML
            (entities, external references) or its root is not ``<svg>``.
    """
    if isinstance(source, (bytes, bytearray, memoryview)):
        data = bytes(source)
        name = "the SVG data"
        _check_size(len(data), limits, name)
        text, encoding = _decode(data, name)
    elif isinstance(source, str) and _is_document_text(source):
        name = "the SVG text"
        _check_size(len(source.encode("utf-8", "surrogatepass")), limits, name)
        text, encoding = source, _codec(_declared_encoding(source) or "utf-8", name)
        _check_characters(text, name)
        _check_encodable(text, encoding, name)
    elif isinstance(source, (str, os.PathLike)):
        name = os.fspath(source)
        if isinstance(name, bytes):
            name = os.fsdecode(name)
        text, encoding = _decode(_read_file(name, limits), name)
    else:
        raise InputError(f"read_svg needs a path, SVG text or bytes, got {type(source).__name__}")
    return Document(name, text, encoding, _parse(text, limits, name))


def _check_size(size: int, limits: ReadLimits, name: str) -> None:
    if size > limits.max_bytes:
        raise SVGLimitError(
            f"{name} is {size} bytes, over the limit of {limits.max_bytes} bytes "
            "(ReadLimits.max_bytes); simplify the drawing or raise the limit."
        )


def _read_file(path: str, limits: ReadLimits) -> bytes:
    """The file's bytes, refusing before reading if it is too large."""
    try:
        info = os.stat(path)
        if not stat.S_ISREG(info.st_mode):
            raise InputError(f"{path} is not a regular file; give the path of an .svg file.")
        _check_size(info.st_size, limits, path)
        with open(path, "rb") as handle:
            data = handle.read(limits.max_bytes + 1)  # the file may have grown since stat
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror or exc}.") from exc
    _check_size(len(data), limits, path)
    return data


def _declared_encoding(text: str) -> str | None:
    match = _XML_DECLARATION.match(text.lstrip("\ufeff"))
    return match.group(1) if match else None


def _decode(data: bytes, name: str) -> tuple[str, str]:
    """Bytes -> (text, codec) such that ``text.encode(codec) == data``.

    The encoding is the BOM's, else the one the first character reveals (XML 1.0
    Appendix F: UTF-16 and UTF-32 without a BOM), else the declared one, else UTF-8.
    """
    if not data.strip():
        raise SVGParseError(f"{name} is empty; expected an SVG document.")
    for magic, what in _NOT_SVG:
        if data.startswith(magic):
            raise SVGParseError(f"{name} is {what}, not an SVG document.")
    encoding = next((enc for bom, enc in _BOMS if data.startswith(bom)), None) or _sniff_wide(data)
    declared = None
    if encoding is None:
        declared = _declared_encoding(data[:_DECLARATION_BYTES].decode("latin-1"))
    codec = _codec(encoding or declared or "utf-8", name)
    text = _decode_with(data, codec, name)
    if declared is not None and _declared_encoding(text) != declared:
        raise SVGParseError(
            f"{name} declares encoding {declared!r}, but its bytes do not read as {declared} "
            "(the declaration itself comes out garbled); fix the declaration or save the file as UTF-8."
        )
    _check_characters(text, name)
    _check_round_trip(text, data, codec, name)
    return text, codec


def _sniff_wide(data: bytes) -> str | None:
    """UTF-32 or UTF-16 without a BOM, told by the first character ("<" or a space)."""
    for encoding, unit in _WIDE_ENCODINGS:
        head = data[:unit]
        if len(head) == unit and head.decode(encoding, "replace") in _FIRST_CHARACTERS:
            return encoding
    return None


def _decode_with(data: bytes, codec: str, name: str) -> str:
    """``data`` decoded with ``codec``; a codec that is not a character encoding is refused."""
    try:
        return data.decode(codec)
    except UnicodeDecodeError as exc:
        raise SVGParseError(
            f"{name} is not valid {codec} text (bad byte at offset {exc.start}); is it really an SVG file?"
        ) from exc
    except LookupError as exc:  # bytes-to-bytes or text-to-text codecs: base64, zlib, rot13...
        raise SVGParseError(
            f"{name} declares encoding {codec!r}, which is not a character encoding; save the file as UTF-8."
        ) from exc
    except ValueError as exc:  # UnicodeError from codecs such as punycode and idna
        raise SVGParseError(f"{name} is not valid {codec} text ({exc}); save the file as UTF-8.") from exc


def _check_round_trip(text: str, data: bytes, codec: str, name: str) -> None:
    """Refuse a codec that would not give back the file's own bytes (it could not be kept verbatim)."""
    try:
        same = text.encode(codec) == data
    except (LookupError, ValueError):
        same = False
    if not same:
        raise SVGParseError(
            f"{name}: encoding {codec!r} does not give back the file's own bytes from its text, so the "
            "drawing could not be written back unchanged; save the file as UTF-8."
        )


def _check_encodable(text: str, codec: str, name: str) -> None:
    """Refuse document text that its declared encoding cannot write (and read back) as it is."""
    try:
        same = text.encode(codec).decode(codec) == text
    except (LookupError, ValueError):
        same = False
    if not same:
        raise SVGParseError(
            f"{name} declares encoding {codec!r}, which cannot write this text back unchanged; declare UTF-8 instead."
        )


def _check_characters(text: str, name: str) -> None:
    """Refuse NUL and lone surrogates: not XML characters, and expat misreads them in a str."""
    match = _NOT_XML_CHARACTER.search(text)
    if match is None:
        return
    line = text.count("\n", 0, match.start()) + 1
    column = match.start() - (text.rfind("\n", 0, match.start()) + 1) + 1
    what = "a NUL character" if match.group() == "\x00" else f"a lone surrogate U+{ord(match.group()):04X}"
    hint = " (a binary file, or UTF-16 that is not marked as such?)" if match.group() == "\x00" else ""
    raise SVGParseError(
        f"{name} contains {what} at line {line}, column {column}, which XML does not allow{hint}; "
        "remove it or save the file as UTF-8."
    )


def _codec(encoding: str, name: str) -> str:
    """Python's name for ``encoding``; BOM-handling codecs become their BOM-free forms.

    The text keeps a BOM as U+FEFF, so the codec must neither strip nor add one: "UTF-8-SIG"
    reads as UTF-8, and a "UTF-16"/"UTF-32" declaration (whose bytes were not recognised by
    a BOM or by ``_sniff_wide``) as the big-endian form RFC 2781 assumes without a BOM.
    """
    try:
        codec = codecs.lookup(encoding).name
    except LookupError as exc:
        raise SVGParseError(f"{name} declares an unknown encoding {shown(encoding)!r}; save it as UTF-8.") from exc
    return _BOM_FREE.get(codec, codec)


class _CheckingTreeBuilder(ET.TreeBuilder):
    """A tree builder that enforces the root tag and the limits as elements arrive."""

    def __init__(self, limits: ReadLimits, name: str) -> None:
        super().__init__()
        self._limits = limits
        self._name = name
        self._elements = 0
        self._depth = 0
        self._paths = PathWorkCounter()

    def start(self, tag, attrs):
        self._elements += 1
        self._depth += 1
        if self._elements == 1 and tag not in ROOT_TAGS:
            raise SVGParseError(
                f"{self._name} is not an SVG document: its root element is <{shown(_local(tag))}>, not <svg>."
            )
        if self._elements > self._limits.max_elements:
            raise SVGLimitError(
                f"{self._name} has more than {self._limits.max_elements} elements "
                "(ReadLimits.max_elements); simplify the drawing or raise the limit."
            )
        if self._depth > self._limits.max_depth:
            raise SVGLimitError(
                f"{self._name} nests elements more than {self._limits.max_depth} deep "
                "(ReadLimits.max_depth); flatten its groups."
            )
        if "points" in attrs:
            self._paths.add_points(attrs["points"])
            self._check_path_work()
        if "d" in attrs and self._paths.add_path(attrs["d"]):
            self._check_path_work()
        return super().start(tag, attrs)

    def close(self):
        self._paths.flush()
        self._check_path_work()
        return super().close()

    def _check_path_work(self) -> None:
        """Refuse the document once its path data is over a work limit."""
        total = self._paths.total
        for count, limit, what in (
            (total.subpaths, "max_subpaths", "subpaths in its path data"),
            (total.segments, "max_segments", "segments in its path data (an arc counting as 12)"),
            (total.tokens, "max_path_tokens", "numbers and commands in its path data"),
        ):
            if count > getattr(self._limits, limit):
                raise SVGLimitError(
                    f"{self._name} has more than {getattr(self._limits, limit)} {what}, over "
                    f"ReadLimits.{limit}; simplify the paths or raise the limit."
                )

    def end(self, tag):
        self._depth -= 1
        return super().end(tag)


def _parse(text: str, limits: ReadLimits, name: str) -> ET.Element:
    body = text.lstrip("\ufeff")
    if not body.strip():
        raise SVGParseError(f"{name} is empty; expected an SVG document.")
    parser = DefusedXMLParser(
        target=_CheckingTreeBuilder(limits, name), forbid_dtd=False, forbid_entities=True, forbid_external=True
    )
    try:
        parser.feed(body)  # one feed: the builder's checks stop expat as soon as a limit is passed
        return parser.close()
    except EntitiesForbidden as exc:
        raise SVGParseError(
            f"{name} declares the XML entity {shown(exc.name)!r}; entities are refused because they can expand "
            "to huge or outside content (billion laughs, XXE), so remove the <!ENTITY> declarations."
        ) from exc
    except DefusedXmlException as exc:
        raise SVGParseError(
            f"{name} uses a forbidden XML feature ({type(exc).__name__}); remove its DOCTYPE declarations."
        ) from exc
    except ET.ParseError as exc:
        line, column = exc.position
        reason = _POSITION_SUFFIX.sub("", str(exc))
        hint = " (it looks like HTML, not SVG)" if _looks_like_html(body) else ""
        message = f"{name}: malformed XML at line {line}, column {column + 1}: {reason}{hint}."
        raise SVGParseError(message) from exc


def _looks_like_html(text: str) -> bool:
    head = text.lstrip()[:200].lower()
    return head.startswith("<!doctype html") or head.startswith("<html")


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def locate_root_end(text: str, name: str = SOURCE_NAME) -> tuple[int, bool, str]:
    """Where the root element of ``text`` closes: (offset, self_closing, qualified name).

    ``offset`` is the character index of the root's end tag ``</svg>``, or of the "/>"
    of a self-closing root. The text is parsed with entity declarations refused.

    Raises:
        SVGParseError: the text is not well-formed XML or declares entities (``name``
            says which document, in the message).
    """
    parser = xml.parsers.expat.ParserCreate()
    state: dict[str, int | str | None] = {"depth": 0, "end": None, "name": None}

    def on_start(name, _attrs):
        if state["depth"] == 0:
            state["name"] = name
        state["depth"] += 1

    def on_end(_name):
        state["depth"] -= 1
        if state["depth"] == 0:
            state["end"] = parser.CurrentByteIndex

    def refuse_entity(entity, *_args):
        raise SVGParseError(f"{name} declares the XML entity {shown(entity)!r}; refusing it.")

    parser.StartElementHandler = on_start
    parser.EndElementHandler = on_end
    parser.EntityDeclHandler = refuse_entity
    parser.UnparsedEntityDeclHandler = refuse_entity
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as exc:
        raise SVGParseError(f"{name} is malformed XML at line {exc.lineno}, column {exc.offset + 1}.") from exc
    raw = text.encode("utf-8", "surrogatepass")
    end, root_name = state["end"], state["name"]
    # a document that parsed has a root element, so both handlers have run
    assert isinstance(end, int) and isinstance(root_name, str)
    offset = len(raw[:end].decode("utf-8", "surrogatepass"))
    if raw.startswith(b"</", end):
        return offset, False, root_name
    if not text.startswith("/>", offset - 2):
        raise SVGParseError(f"cannot find where the root element of {name} ends, to insert the new strokes.")
    return offset - 2, True, root_name
