"""The SVG boundary: read untrusted SVG into a ``Sketch``, write a ``Sketch`` back.

``read_svg`` parses safely (``safe_xml``) within ``ReadLimits``; ``write_svg`` keeps the
original document byte for byte and adds one group marked ``data-autosketch="generated"``.
"""

from autosketch.svg.limits import ReadLimits
from autosketch.svg.names import GENERATED_ATTRIBUTE, GENERATED_VALUE
from autosketch.svg.parse import blank_svg, read_svg
from autosketch.svg.write import svg_bytes, svg_text, write_svg

__all__ = [
    "GENERATED_ATTRIBUTE",
    "GENERATED_VALUE",
    "ReadLimits",
    "blank_svg",
    "read_svg",
    "svg_bytes",
    "svg_text",
    "write_svg",
]
