"""XML names shared by reading and writing."""

SVG_NS = "http://www.w3.org/2000/svg"
# The mark of the group AutoSketch writes its new strokes in.
GENERATED_ATTRIBUTE = "data-autosketch"
GENERATED_VALUE = "generated"
# That group's attributes, exactly and in the writer's order (``svg.write.GROUP_OPEN``). The
# strokes of a ``<g>`` child of the root with exactly these are read back with origin
# "generated"; every other element is the user's, whatever it carries (a user's path with
# the mark is never taken for ours, so restyle never rewrites or copies it).
GENERATED_GROUP_ATTRIBUTES = {
    GENERATED_ATTRIBUTE: GENERATED_VALUE,
    "fill": "none",
    "stroke-linecap": "round",
    "stroke-linejoin": "round",
}

# Characters of an input value (an id, a viewBox, a tag) a message echoes: the message
# must stay one readable line, and the value is only there to be recognised.
SHOWN_CHARS = 40


def shown(value: str) -> str:
    """``value`` cut to ``SHOWN_CHARS`` characters for a message ("..." marks a cut)."""
    return value if len(value) <= SHOWN_CHARS else value[:SHOWN_CHARS] + "..."
