"""XML names shared by reading and writing."""

SVG_NS = "http://www.w3.org/2000/svg"
# An element carrying this attribute with GENERATED_VALUE (or inside one that does) holds
# strokes AutoSketch generated: they are read back with origin "generated".
GENERATED_ATTRIBUTE = "data-autosketch"
GENERATED_VALUE = "generated"

# Characters of an input value (an id, a viewBox, a tag) a message echoes: the message
# must stay one readable line, and the value is only there to be recognised.
SHOWN_CHARS = 40


def shown(value: str) -> str:
    """``value`` cut to ``SHOWN_CHARS`` characters for a message ("..." marks a cut)."""
    return value if len(value) <= SHOWN_CHARS else value[:SHOWN_CHARS] + "..."
