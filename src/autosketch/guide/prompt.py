"""Reading a prompt for the offline guides: the things to draw, where they go, and what is
already drawn.

Dependency-free and deliberately simple: the prompt is cut into words; articles,
pronouns, fillers and style words are dropped; what is left between them are candidate
noun phrases ("a man walking a dog under a tree" → man, dog, tree). Spatial words
("left of", "above", "on", "in", "between", "holding", "next to", "on the left", "in the
sky"...) become relations between the phrases around them; numbers ("two birds", "a row
of windows") become counts. Parsing stops at words that start a style description
("drawn in thin strokes", "in the style of").

The word tables (spatial phrases, verbs, numbers, stop words, ``PART_PLACES``,
``TYPICAL_HEIGHTS``...) are in ``guide/data/words.toml``, read and checked by
``autosketch.guide.words``: a word, a phrase or a part is added there.

Relations, "X under Y" meaning X's box goes below Y's:

- the *subjects* are the phrases since the start of the current clause (a comma, a verb,
  or an "and"/"with" after a completed relation, starts a new clause), so in "a man
  walking a dog under a tree" both the man and the dog go under the tree;
- the *anchor* is the next phrase, or the existing drawing when that phrase is "the
  drawing"/"the sketch"/"it"...; "on the left", "at the top", "in the sky"... (no "of")
  relate the subjects to the existing drawing; "between" takes a second anchor after
  "and" ("between the house and the tree"), or one plural anchor ("between her
  parents"); "X holding Y": X holds Y (Y goes next to X's upper half, overlapping it).

New or drawn (``Phrase.drawn``), and parts (``Phrase.part_of``):

- imperative verbs ("add", "put", "place", "give", "draw", "make"...) introduce new
  things; "complete", "finish", "connect" name what is drawn ("finish the cat"), and
  what comes after their "with" is new ("complete the house with a door");
- after "add"/"put"/"place"/"give", the anchor of a spatial relation is drawn ("add a
  tree to the left of the house": the house); after "draw"/"make", only a definite one
  ("draw a tree next to the house", not "draw a cat on a mat"); "X holding Y": Y is new;
- a whole: "give the cat four legs", "give a hat to the snowman", "the cat's legs", "a
  hat for the snowman", "add a handle to the cup", "the wheels of the car" (after a verb),
  "windows along the fuselage", "a tail attached to the body": the whole (cat, snowman,
  cup, car...) is drawn and the thing is new, ``part_of`` the whole;
- a need word ("the table needs its four legs", "the guitar is missing its neck"): the
  phrase before it is drawn, the part words after it are its parts;
- after a possessive pronoun ("its", "his"...) that follows a drawn whole, the phrases up to
  the clause's end are its parts, words the part tables lack included ("finish the guitar
  with its neck and headstock"), unless a word names a thing of its own height
  (``TYPICAL_HEIGHTS``: "a man walking his dog");
- "behind" puts a backdrop (``backdrops``: mountains, hills...) on its anchor, rising from
  its far edge; anything else stands beside it;
- a known part word (legs, tail, wheels, door, handle...: ``PART_PLACES``) with no such
  whole is part of what "with"/"wearing" follows ("a cat with four legs"), else of the
  whole named earlier in the sentence, else of the existing drawing (``DRAWING``);
- without any verb ("a house with a tree and the sun"), every phrase is new (a guide may
  still take one to be the drawing: a definite anchor of an indefinite subject, else the
  first, see ``ParsedPrompt.scene_subject``),
  except possessors and the wholes of "for"/"attached to".

Scale: ``typical_height`` and ``relative_scale`` give the usual height of a known thing
and the ratio between two (a tree next to a tent stands about five times taller).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from autosketch.guide.words import phrase_kinds, word_counts, word_heights, word_list, word_map, word_set

# Relation kinds (X kind Y): X's box is left of / right of / above / below / beside Y's;
# ON rests on top of Y; IN is inside Y's box; BETWEEN is between two anchors (or between
# the copies of one plural anchor); HOLDING: X holds Y (Y beside X's upper half).
LEFT_OF, RIGHT_OF, ABOVE, BELOW, NEXT_TO = "left_of", "right_of", "above", "below", "next_to"
ON, IN, BETWEEN, HOLDING = "on", "in", "between", "holding"
# A corner of the canvas (X in the top right corner): only ever of the drawing, the page.
TOP_LEFT, TOP_RIGHT, BOTTOM_LEFT, BOTTOM_RIGHT = "top_left", "top_right", "bottom_left", "bottom_right"
CORNERS = (TOP_LEFT, TOP_RIGHT, BOTTOM_LEFT, BOTTOM_RIGHT)
RELATION_KINDS = (LEFT_OF, RIGHT_OF, ABOVE, BELOW, NEXT_TO, ON, IN, BETWEEN, HOLDING, *CORNERS)
# Anchor index meaning "the existing drawing" (the input strokes' bounding box).
DRAWING = -1

# The word tables, from data/words.toml (``autosketch.guide.words``; each is described there).
# Spatial phrases followed by an anchor ("left of the house"), longest first within each kind.
_RELATIONAL = phrase_kinds("relational", RELATION_KINDS)
# Spatial phrases without an anchor ("on the left"): relative to the existing drawing.
_ABSOLUTE = phrase_kinds("absolute", RELATION_KINDS)
# Words that name the whole of the phrases before them: "a handle to the cup".
# "for" and "attached to" always; "to" and "along" after a verb; "of" after a part word.
_WHOLE_ALWAYS = word_list("whole_always")
_WHOLE_AFTER_VERB = word_list("whole_after_verb")
# Verbs: what they make of their objects.
_PLACE, _CREATE, _COMPLETE = "place", "create", "complete"
_VERBS = word_map("verbs", (_PLACE, _CREATE, _COMPLETE))
_CONNECT_VERBS = word_set("connect_verbs")
_FILL_VERBS = word_set("fill_verbs")  # "fill the wheelbarrow with logs": the logs go in it
# "X is just a Y", "is like a Y": a likeness, no Y to draw
_LIKENING = frozenset({"just", "only", "like", "basically", "simply", "merely"})
_OWNER_WORDS = word_set("owner_words")  # "a cat with four legs"
_HAVE_WORDS = word_set("have_words")  # "the car to have wheels": the car needs them
_NEED_WORDS = word_set("need_words")  # "the table needs its legs"
_EXISTENTIAL = word_list("existential_starts")  # "there should be a sun in the sky"
_DESCRIBING = word_list("describing_starts")  # "she's out in the rain": the rain is drawn
_MISSING_STARTS = word_list("missing_starts")  # "where's the top bun?": the bun is a missing part
_PARTITIVES = word_set("partitive_words")  # "two slices of toast": two toasts
_CONTAINERS = word_set("container_words")  # "a carton of milk": a milk carton
_PAIR_NOUNS = word_set("pair_nouns")  # "a pair of headphones": one headset
_VESSELS = word_set("vessels")  # "tulips in the vase": standing in it, rising out of its top
_PERSON_PRONOUNS = word_set("person_pronouns")  # "give her an umbrella": she holds it
_SUBJECT_PRONOUNS = word_set("subject_pronouns")  # "she needs an umbrella": the drawn figure
_SIZE_WORDS = word_heights("size_words")  # "a little mouse": 0.6 of a mouse's usual size
_COMPLETING = word_list("completing_phrases")  # "draw what's missing"
_OBJECT_STARTS = word_set("object_starts")  # "plant a tree": "plant" is a verb
_LOCATION_NOUNS = word_set("location_nouns")  # "to the front of the plane": the plane
_SHOWN = word_set("drawn_determiners")  # "this ladder", "my palm tree": drawn
_DISTRIBUTIVE = word_set("distributive_words")  # "at each end": a place, not a thing
_LENGTH_WORDS = frozenset(word_heights("length_words"))  # "give the bunny long ears": the gift starts there
_POSSESSIVES = word_set("possessive_pronouns")  # "its neck and headstock"
_HOLD_VERBS = word_set("hold_verbs")  # "give the girl balloons to hold"
_HELD_THINGS = word_set("held_things")  # "give the girl a balloon": she holds it
_GROWERS = word_set("growers")  # "the tree needs apples": they grow on it
BACKDROPS = word_set("backdrops")  # "mountains behind the lake": on its far edge
_DEFINITE = word_set("definite")  # "the house", "its tail"
_GIVEN = word_set("given_articles")  # "the house": a known thing
_GIVE_PRONOUNS = word_set("give_pronouns")  # "give it a hat"
_DRAWING_WORDS = word_set("drawing_words")  # "next to the drawing"
_STYLE_START = word_set("style_start")  # parsing stops there
_NUMBERS = word_counts("numbers")  # "two birds"
_QUANTITIES = word_counts("quantities")  # "a row of windows"
# Words that end a clause (a new clause resets the subjects of the next relation); the
# sentence ends also forget the whole named in it.
_CLAUSE_BREAKS = word_set("clause_breaks")
_SENTENCE_ENDS = word_set("sentence_ends")
_CONJUNCTIONS = word_set("conjunctions")
_STOP_WORDS = word_set("stop_words")
_COLOUR_WORDS = word_set("colour_words")
_ONE_WORDS = frozenset({"one", "ones"})  # after a thing's words: it stands for a thing named before
_CASUAL = word_map("casual_spellings")  # "doesnt": doesn't
_ASIDE = re.compile(r"\([^()]*\)")  # "(firewood)": a parenthetical aside, no thing to draw
_TOKEN = re.compile(r"[a-z0-9]+(?:['’-][a-z0-9]+)*|[,;.:!?&]|(?<![a-z0-9])[-–—]+(?![a-z0-9])")
_DASHES = re.compile(r"[-–—]+")
# A relation seen from its anchor ("the mug on a table": the table below the mug).
_INVERSE = {ON: BELOW, ABOVE: BELOW, BELOW: ABOVE, LEFT_OF: RIGHT_OF, RIGHT_OF: LEFT_OF, NEXT_TO: NEXT_TO}

# Parts of things, and where a part usually goes on its whole (a relation kind: legs go
# below the body, a hat on the head, a door in the house; NEXT_TO: at its side).
PART_PLACES: dict[str, str] = word_map("part_places", RELATION_KINDS)
# ... and where one kind of whole puts a part when that differs ("umbrella handle": below).
WHOLE_PART_PLACES: dict[str, str] = word_map("whole_part_places", RELATION_KINDS)
# Creatures whose legs splay out of their sides, not under them (a spider, an insect).
SPRAWLERS = word_set("sprawlers")
# Irregular plurals of the words in the tables here.
_IRREGULAR = word_map("irregular_plurals")
# Usual heights of things in metres (standing, as drawn): ``relative_scale`` divides two.
TYPICAL_HEIGHTS: dict[str, float] = word_heights("typical_heights")


@dataclass(frozen=True)
class Phrase:
    """A candidate noun phrase.

    Attributes:
        text: its words joined by spaces ("red car").
        words: the words; the last is the head noun ("car").
        count: how many the prompt asks for ("two birds" → 2), None if it doesn't say.
        action: an "-ing" word right after it ("man walking" → "walking"), or None.
        drawn: the prompt takes it to be in the sketch already ("add a tree left of the
            house": the house); False: it is to be drawn (see the module docstring).
        part_of: the index of the phrase it is a part of ("give the cat four legs": legs
            → the cat), ``DRAWING`` for a part of the existing drawing that the prompt
            does not name ("add the right wing"), or None.
        given: it has an article that marks a known thing ("the house", not "a house" nor
            "her parents").
        scale: how much its words of size scale its usual size ("a little mouse": 0.6;
            ``size_words``), 1.0 when they say nothing of it.
    """

    text: str
    words: tuple[str, ...]
    count: int | None = None
    action: str | None = None
    drawn: bool = False
    part_of: int | None = None
    given: bool = False
    scale: float = 1.0

    @property
    def head(self) -> str:
        return self.words[-1]

    @property
    def new(self) -> bool:
        """Whether the prompt asks for it to be drawn (``not drawn``)."""
        return not self.drawn


@dataclass(frozen=True)
class Relation:
    """``phrases[subject]`` goes ``kind`` (one of ``RELATION_KINDS``) of ``phrases[anchor]``,
    or of the existing drawing when ``anchor == DRAWING``; a BETWEEN relation may have a
    ``second_anchor`` ("between the house and the tree"). HOLDING: the subject holds the
    anchor ("a man holding an umbrella": man holding umbrella)."""

    subject: int
    kind: str
    anchor: int
    second_anchor: int | None = None

    @property
    def anchors(self) -> tuple[int, ...]:
        """The anchor, and the second one where there is one."""
        return (self.anchor,) if self.second_anchor is None else (self.anchor, self.second_anchor)


@dataclass(frozen=True)
class ParsedPrompt:
    """The phrases of a prompt, in order, and the relations between them.

    ``verb`` is the first imperative verb ("add", "give", "complete"...), None when the
    prompt only describes a scene.
    """

    phrases: tuple[Phrase, ...]
    relations: tuple[Relation, ...]
    verb: str | None = None

    @property
    def new(self) -> tuple[int, ...]:
        """Indices of the phrases to draw."""
        return tuple(i for i, p in enumerate(self.phrases) if not p.drawn)

    @property
    def drawn(self) -> tuple[int, ...]:
        """Indices of the phrases already in the sketch."""
        return tuple(i for i, p in enumerate(self.phrases) if p.drawn)

    @property
    def scene_subject(self) -> int:
        """Which phrase a verbless prompt takes the sketch to show: a given anchor (``the``)
        that a subject not given is related to ("a man standing to the left of *the house*":
        "the" marks what is already known, the drawing), else the first phrase ("*a house*
        with a tree and the sun")."""
        for relation in self.relations:
            anchor, subject = relation.anchor, self.phrases[relation.subject]
            if anchor >= 0 and self.phrases[anchor].given and not subject.given:
                return anchor
        return 0

    def shown_with(self, subject: int) -> set[int]:
        """The phrase ``subject`` the sketch shows and the known things (``given``) it is
        related to ("cones by the hole in the road": the hole and the road)."""
        return {subject} | {
            r.anchor for r in self.relations if r.subject == subject and r.anchor >= 0 and self.phrases[r.anchor].given
        }

    def with_subject_drawn(self) -> ParsedPrompt:
        """The scene reading of a verbless prompt: its ``scene_subject`` is what the sketch
        shows, with the known things it is related to. Unchanged when the prompt has a verb, marks something drawn, or that phrase
        is a part."""
        if self.verb is not None or self.drawn or not self.phrases:
            return self
        at = self.scene_subject
        if self.phrases[at].part_of is not None:
            return self
        known = self.shown_with(at)
        return replace(
            self, phrases=tuple(replace(p, drawn=True) if k in known else p for k, p in enumerate(self.phrases))
        )


def tokenize(prompt: str) -> list[str]:
    """Lower-case words (with inner apostrophes/hyphens) and clause punctuation, a dash
    standing alone as "-", casual spellings in their usual form ("doesnt": doesn't,
    ``casual_spellings``); a parenthetical aside ("(firewood)") is left out."""
    text = _ASIDE.sub(" ", prompt.lower().replace("’", "'"))
    tokens = [_DASHES.sub("-", t) if _DASHES.fullmatch(t) else t for t in _TOKEN.findall(text)]
    return [_CASUAL.get(t, t) for t in tokens]


def noun_phrases(prompt: str) -> list[str]:
    """The candidate noun phrases of ``prompt`` as text ("a man walking a dog" → man, dog)."""
    return [p.text for p in parse_prompt(prompt).phrases]


def singular(word: str) -> str:
    """A likely singular of ``word`` ("legs" → leg, "wheels" → wheel, "feet" → foot)."""
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes")):
        return word[:-2]
    if word.endswith("s") and not word.endswith(("ss", "us", "is")) and len(word) > 3:
        return word[:-1]
    return word


def _lookup(word: str, table: dict[str, str] | dict[str, float]) -> str | None:
    """The key of ``table`` that ``word`` (a phrase whole: "baseball bat", "finger holes" as
    singular, else its last word) or its singular is."""
    words = word.split()
    whole = " ".join(words)
    word = words[-1] if words else word
    for form in (whole, " ".join([*words[:-1], singular(word)]), word, singular(word)):
        if form in table:
            return form
    return None


def part_place(word: str, whole: str | None = None) -> str | None:
    """Where the part ``word`` usually goes on its whole (``PART_PLACES``), None if it is not
    a known part ("legs" → below, "hat" → on, "door" → in, "tail" → next_to); on the whole
    ``whole`` (a phrase's last word), where that whole puts it when it differs
    (``WHOLE_PART_PLACES``: an umbrella's handle below, a cup's beside; a sprawler's legs
    beside it, ``SPRAWLERS``)."""
    key = _lookup(word, PART_PLACES)
    if key is None and whole:  # a part only of this whole (a balance's pan, no frying pan)
        return WHOLE_PART_PLACES.get(f"{singular(whole.split()[-1])} {singular(word.split()[-1])}")
    if key is not None and whole:
        whole_word = singular(whole.split()[-1])
        place = WHOLE_PART_PLACES.get(f"{whole_word} {key}")
        if place is not None:
            return place
        if whole_word in SPRAWLERS and PART_PLACES[key] == BELOW:
            return NEXT_TO  # a spider's legs leave its sides
    return None if key is None else PART_PLACES[key]


def is_part(word: str) -> bool:
    """Whether ``word`` (or a phrase's last word) names a part of a thing (``PART_PLACES``)."""
    return _lookup(word, PART_PLACES) is not None


def typical_height(word: str) -> float | None:
    """The usual height in metres of the thing ``word`` (or a phrase's last word) names,
    None if unknown (``TYPICAL_HEIGHTS``)."""
    key = _lookup(word, TYPICAL_HEIGHTS)
    return None if key is None else TYPICAL_HEIGHTS[key]


def relative_scale(new_word: str, drawn_word: str) -> float | None:
    """How tall the new thing stands relative to the drawn one (ratio of their usual
    heights): ``relative_scale("tree", "tent")`` ≈ 5.3, ``("cat", "house")`` ≈ 0.04.
    None when either is unknown. Callers clamp it to what a drawing can show."""
    new, drawn = typical_height(new_word), typical_height(drawn_word)
    if new is None or drawn is None:
        return None
    return new / drawn


def content_text(prompt: str) -> str:
    """The prompt up to where a style description starts, the part ``parse_prompt`` reads
    ("a cat, drawn in thin lines" → "a cat")."""
    words = prompt.split()
    for i, word in enumerate(words):
        token = re.sub(r"[^\w'-]", "", word.lower())
        if token in _STYLE_START or (token == "in" and " ".join(words[i : i + 3]).lower() == "in the style"):
            return " ".join(words[:i]).rstrip(" ,;:")
    return prompt


def parse_prompt(prompt: str) -> ParsedPrompt:
    """Phrases, spatial relations and new/drawn marks of a prompt (see the module docstring)."""
    return _Parser(tokenize(prompt)).run()


class _Parser:
    """The state of one left-to-right pass over the tokens (``parse_prompt``)."""

    def __init__(self, tokens: list[str]) -> None:
        self.tokens = tokens
        self.phrases: list[Phrase] = []
        self.drawn: list[bool] = []
        self.part_of: list[int | None] = []
        self.relations: list[Relation] = []
        self.words: list[str] = []
        self.count: int | None = None
        self.definite = False  # the phrase being read has a definite determiner
        self.given = False  # ... an article that marks a known thing (``_GIVEN``)
        self.indefinite = False  # ... "a" or "an": a thing not yet named
        self.shown = False  # ... "this", "my": a thing the sketch shows
        self.describing = False  # the clause says what the sketch shows ("she's in the rain")
        self.describing_person = False  # ... of a figure ("he's fishing without a rod": he holds it)
        self.missing = False  # the clause asks where a thing is ("where's the top bun?"): a missing part
        self.scale = 1.0  # ... words of size before it ("a little mouse": ``_SIZE_WORDS``)
        self.distributive = False  # ... "each", "both": one for every place named
        self.clause_start = 0  # index into phrases where the current clause began
        self.pending: tuple[list[int], str] | None = None  # (subjects, kind) waiting for an anchor
        self.prefix: str | None = None  # "on the left, a tree": a kind waiting for its subject
        self.last_was_anchor = False
        self.verb: str | None = None  # the first verb of the prompt
        self.verb_kind: str | None = None  # the current clause's verb kind
        self.connecting: list[int] | None = None  # "connect A and B with C": A, B
        self.between_open: list[int] | None = None  # BETWEEN relations that may take a second anchor
        self.between_second: list[int] | None = None  # ... after "and": the next phrase is it
        self.whole_pending: tuple[list[int], bool] | None = None  # (parts, override) waiting for a whole
        self.whole_drawn = True  # the whole waited for is drawn
        self.give: str | None = None  # "want" after "give", "have" after its first object
        self.give_first: int | None = None
        self.possessor: int | None = None  # "the cat's": the next phrase is a part of it
        self.possessed_drawn = False  # "to the girl's hand": the hand is drawn too
        self.recipient: int | None = None  # "give the cat four legs and a tail": the cat
        self.person = False  # the recipient is the drawing named by "her", "him", "them": a figure
        self.owner: int | None = None  # "a cat with": part words that follow are its parts
        self.sentence_whole: int | None = None  # the last whole named in this sentence
        self.previous_whole: int | None = None  # ... in the sentences before it
        self.possessed_by: int | None = None  # "its neck and headstock": the whole they are parts of
        self.excluded = False  # "draw a cat with no tail": the next phrase is not to be drawn
        self.filling: int | None = None  # "fill the wheelbarrow with logs": the wheelbarrow
        self.labelled = False  # the count read follows no stop word ("the numbers 3, 6 and 9")
        self.container: list[str] = []  # "a carton of": the words of the phrase after "of" go before it

    # ------------------------------------------------------------------ phrases

    def flush(self, action: str | None = None) -> None:
        """End the phrase being read: add it, or use it as the anchor or whole waited for."""
        if self.container:
            self.words.extend(self.container)  # "a carton of milk": a milk carton
            self.container = []
        if not self.words:
            return
        phrase = Phrase(" ".join(self.words), tuple(self.words), self.count, action, given=self.given, scale=self.scale)
        definite, indefinite, shown, spread = self.definite, self.indefinite, self.shown, self.distributive
        self.words.clear()
        self.count = None
        self.definite = self.indefinite = self.shown = self.distributive = False
        self.given = False
        self.scale = 1.0
        if self.excluded:  # "draw a man without a hat": no hat
            self.excluded = False
            return
        if all(w in _COLOUR_WORDS for w in phrase.words):  # "black and white ones": a colour, no thing
            return
        on_drawing = phrase.head in _DRAWING_WORDS
        if self.between_second is not None:
            index = DRAWING if on_drawing else self.add(phrase)
            for r in self.between_second:
                self.relations[r] = replace(self.relations[r], second_anchor=index)
            if index != DRAWING and self.anchor_drawn(BETWEEN, definite):
                self.drawn[index] = True
            self.between_second = None
            self.last_was_anchor = True
            return
        self.between_open = None
        if on_drawing and (self.pending is not None or self.whole_pending is not None or self.possessor is not None):
            if self.pending is not None:
                subjects, kind = self.pending
                self.relate(subjects, kind, DRAWING)
                self.pending = None
            if self.whole_pending is not None:
                self.set_whole(DRAWING)
            self.possessor = None
            self.last_was_anchor = True
            return
        if spread and singular(phrase.head) in _LOCATION_NOUNS and len(phrase.words) == 1:
            return  # "one at each end", "on both sides": where, not a thing
        owner = self.possessed_by
        waiting = self.pending is not None or self.whole_pending is not None
        if owner is not None and waiting and len(phrase.words) == 1 and phrase.head in _LOCATION_NOUNS:
            # "the comb on his head", "plates along its back": a place on the whole the pronoun means
            if self.pending is not None:
                self.relate(self.pending[0], self.pending[1], owner)
                self.pending = None
            if self.whole_pending is not None:
                self.set_whole(owner)
            self.last_was_anchor = True
            return
        index = self.add(phrase)
        self.last_was_anchor = False
        if shown:  # "this ladder", "my palm tree": the one drawn
            self.drawn[index], self.part_of[index] = True, None
        if self.prefix is not None:
            self.relations.append(Relation(index, self.prefix, DRAWING))
            self.prefix = None
        if self.possessor is not None:
            self.set_part(index, self.possessor)
            self.possessor = None
        if self.possessed_drawn:
            self.drawn[index] = True
            self.part_of[index] = None
            self.possessed_drawn = False
        if self.pending is not None:
            subjects, kind = self.pending
            if self.given_onto_new(subjects, kind, indefinite):
                # "put the mug on a table": the mug is drawn, the table is new and goes under it
                for k in subjects:
                    self.drawn[k], self.part_of[k] = True, None
                self.relations.extend(Relation(index, _INVERSE[kind], k) for k in subjects)
                self.pending = None
                self.last_was_anchor = True
                return
            self.relate(subjects, kind, index)
            if self.anchor_drawn(kind, definite):
                self.drawn[index] = True
                for k in subjects:  # "the leaves on top of the pineapple": the pineapple's (no roof's)
                    if self.part_of[k] == DRAWING and not is_part(phrase.head):
                        self.part_of[k] = index
            self.pending = None
            self.last_was_anchor = True
        elif self.whole_pending is not None:
            self.drawn[index] = self.drawn[index] or self.whole_drawn
            self.set_whole(index)
            self.last_was_anchor = True
        elif self.give == "want":
            self.give, self.give_first = "have", index
        elif self.give == "have" and self.give_first is not None:
            # "give the cat four legs": the cat is drawn, the legs are its new parts
            self.drawn[self.give_first] = True
            self.part_of[self.give_first] = None
            if _held(phrase, self.phrases[self.give_first]):
                self.relations.append(Relation(self.give_first, HOLDING, index))  # "give the girl a balloon"
            else:
                self.set_part(index, self.give_first)
            self.sentence_whole = self.recipient = self.give_first
            self.give = None
        elif self.give in ("drawing", "person"):
            self.recipient, self.person = DRAWING, self.give == "person"
            self.give = None
            self.give_to_recipient(index, phrase)
        elif self.recipient is not None:
            self.give_to_recipient(index, phrase)
        if self.filling is not None and not self.drawn[index] and index != self.filling:
            self.relate([index], IN, self.filling)  # "fill the wheelbarrow with logs": in it
            self.filling = None
        if self.connecting is not None and not self.drawn[index] and self.connecting:
            first, *rest = self.connecting
            self.relations.append(Relation(index, BETWEEN, first, rest[0] if rest else None))
            self.connecting = None
        if self.missing and not self.drawn[index] and self.part_of[index] is None:
            self.part_of[index] = DRAWING  # "where's the top bun?": the drawing's, whatever its word
        if not self.drawn[index] and self.part_of[index] is None:
            known = is_part(phrase.text)  # "the finger holes": a part by its whole name
            if self.possessed_by is not None and (known or typical_height(phrase.head) is None):
                self.set_part(index, self.possessed_by)  # "its flame": the whole the pronoun means
            elif known:
                default = next((w for w in (self.owner, self.sentence_whole) if w is not None and w != index), DRAWING)
                self.set_part(index, default)

    def add(self, phrase: Phrase) -> int:
        self.phrases.append(phrase)
        completing = self.verb_kind == _COMPLETE
        self.drawn.append(completing or self.describing)
        self.part_of.append(None)
        if completing and self.connecting is None:
            self.sentence_whole = len(self.phrases) - 1  # "finish the house by adding a chimney"
        return len(self.phrases) - 1

    def set_part(self, index: int, whole: int) -> None:
        if index != whole and not self.drawn[index]:
            self.part_of[index] = whole

    def relate(self, subjects: list[int], kind: str, anchor: int) -> None:
        if kind == IN and anchor != DRAWING and singular(self.phrases[anchor].head) in _VESSELS:
            kind = ON  # "tulips in the vase": they stand in it and rise out of its top
        created = []
        for s in subjects:
            if kind == HOLDING and self.phrases[s].given and self.verb_kind != _COMPLETE:
                self.drawn[s], self.part_of[s] = True, None  # "make the girl hold a balloon": she is drawn
            created.append(len(self.relations))
            self.relations.append(Relation(s, kind, anchor))
        if kind == BETWEEN and anchor != DRAWING and self.single(anchor):
            self.between_open = created

    def single(self, index: int) -> bool:
        """Whether a phrase names one thing ("the house", not "her parents", "two trees")."""
        phrase = self.phrases[index]
        return (phrase.count or 1) == 1 and singular(phrase.head) == phrase.head

    def given_onto_new(self, subjects: list[int], kind: str, indefinite: bool) -> bool:
        """Whether "put" sets things already named ("the mug") on, under or by one not yet
        named ("a table"): then the named ones are drawn and the new one goes by them."""
        return (
            self.verb_kind == _PLACE
            and indefinite
            and kind in _INVERSE
            and bool(subjects)
            and all(self.phrases[k].given and self.part_of[k] is None for k in subjects)
        )

    def anchor_drawn(self, kind: str, definite: bool) -> bool:
        """Whether a relation's anchor is in the sketch: after "add"/"put"/"give", or after
        another verb when definite; never the thing held."""
        if kind == HOLDING or self.verb_kind is None:
            return False
        return self.verb_kind == _PLACE or definite

    def subjects(self) -> list[int]:
        """The phrases of the current clause that a relation or a whole applies to: the new
        ones if there are any."""
        clause = list(range(self.clause_start, len(self.phrases)))
        new = [i for i in clause if not self.drawn[i]]
        return new or clause

    def set_whole(self, whole: int) -> None:
        assert self.whole_pending is not None
        parts, override = self.whole_pending
        for p in parts:
            if override or self.part_of[p] in (None, DRAWING):
                self.set_part(p, whole)
        self.whole_pending = None
        if whole != DRAWING:
            self.sentence_whole = whole

    # ------------------------------------------------------------------ the pass

    def run(self) -> ParsedPrompt:
        tokens = self.tokens
        i = 0
        while i < len(tokens):
            token = tokens[i]
            if token in _STYLE_START or (token == "in" and _starts(tokens, i, "in the style")):
                break
            step = self.step(i)
            i += step
        self.flush()
        self.trailing_count()
        self.merge_repeated_parts()
        # "without his walking stick": a thing he holds, no part of him (glasses are one: worn)
        held = {r.anchor for r in self.relations if r.kind == HOLDING and not is_part(self.phrases[r.anchor].text)}
        phrases = tuple(
            replace(p, drawn=d, part_of=None if d or k in held else w)
            for k, (p, d, w) in enumerate(zip(self.phrases, self.drawn, self.part_of))
        )
        return ParsedPrompt(phrases, tuple(self.relations), self.verb)

    def merge_repeated_parts(self) -> None:
        """A new part named again ("the violin has no strings. add the four strings"; "the
        hourglass has no sand, draw the sand": as a thing, too) is the one named first, with
        the count either gives; the repeat stays only as drawn words."""
        for j, later in enumerate(self.phrases):
            if self.drawn[j]:
                continue
            first = next((i for i in range(j) if not self.drawn[i] and self.part_of[i] is not None
                          and self.phrases[i].text == later.text), None)  # fmt: skip
            if first is None:
                continue
            if self.phrases[first].count is None:
                self.phrases[first] = replace(self.phrases[first], count=later.count)
            self.drawn[j], self.part_of[j] = True, None

    def step(self, i: int) -> int:
        """Read the token(s) at ``i``; return how many were used."""
        tokens = self.tokens
        token = tokens[i]
        if tokens[i : i + 2] == ["at", "all"]:  # "isn't scary at all": a filler, no place
            return 2
        if token in _ONE_WORDS and self.words and self.count is None:
            self.words.clear()  # "the round one", "his round ones": what a thing named is like, no thing
            return 1
        opening = self.existential(i) or self.completing(i) or self.describing_start(i) or self.missing_start(i)
        if opening:
            return opening
        if self.describing and not self.words:
            if token in _NEED_WORDS:  # "it's missing a wheel": what the drawing needs
                self.describing = False
                self.needs(drawing=True)
                self.person = self.describing_person  # "he's fishing without a rod": he holds it
                return 1
            if token.endswith("ing") and token not in _VERBS:
                return 1  # "she's walking her dog": what she does, no thing
        absolute = _match(tokens, i, _ABSOLUTE)
        relational = _match(tokens, i, _RELATIONAL)
        if absolute and (
            relational is None or absolute[1] > relational[1] or not _anchor_follows(tokens, i + absolute[1])
        ):
            self.flush()
            kind, length = absolute
            subjects = self.subjects()
            self.relations.extend(Relation(s, kind, DRAWING) for s in subjects)
            if not subjects:
                self.prefix = kind
            return length
        if relational:
            self.flush()
            self.possessed_by = None
            kind, length = relational
            subjects = self.subjects()
            if not subjects and self.verb_kind == _PLACE and self.phrases and not self.drawn[-1]:
                subjects = [len(self.phrases) - 1]  # "put a butterfly up there, out of reach of her net"
            subjects = self.chained(subjects)
            if token == "behind" and any(singular(self.phrases[k].head) in BACKDROPS for k in subjects):
                kind = ON  # a backdrop behind a thing rises from its far edge
            self.pending = (subjects, kind) if subjects else None
            if self.pending is not None:
                self.clause_start = len(self.phrases)  # the anchor starts the next clause
            self.give = None
            self.owner = self.recipient = None
            return length
        if token == "to" and i + 1 < len(self.tokens) and self.tokens[i + 1] in _HOLD_VERBS and self.hold_given():
            return 2
        if self.at_location(i):
            return 2
        whole = self.whole_marker(i)
        if whole:
            return whole
        previous = self.tokens[i - 1] if i > 0 else None
        if token == "without" and self.verb_kind == _CREATE:  # "draw a man without a hat": no need
            self.flush()
            self.excluded = True
            return 1
        if token == "with" and self.verb_kind == _CREATE and i + 1 < len(tokens) and tokens[i + 1] == "no":
            self.flush()
            self.excluded = True  # "draw a cat with no tail": nor a tail
            return 2
        if token in _NEED_WORDS and not self.words and previous in _SUBJECT_PRONOUNS:
            self.needs(drawing=True)  # "she needs an umbrella": the drawn figure holds it
            self.person = True
            return 1
        if token in _NEED_WORDS and previous in ("is", "are") and self.ends_clause(i + 1):
            self.missing_itself()  # "the roof is missing": the roof is what to draw
            return 1
        if token in _NEED_WORDS and (self.words or previous in _DRAWING_WORDS
                                     or (self.phrases and previous in ("is", "are"))):  # fmt: skip
            self.needs(drawing=not self.words and previous in _DRAWING_WORDS)
            return 1
        if (
            token in ("is", "are")
            and self.words
            and (self.given or self.bare_start(i))
            and not self.ends_clause(i + 1)
            and self.tokens[i + 1] not in _NEED_WORDS
        ):
            self.flush()  # "the bridge is just floating there": the bridge is drawn
            self.drawn[-1], self.part_of[-1] = True, None
            self.describing = True
            return 1
        if token in _VERBS and self.is_verb(i):
            self.start_verb(token, _VERBS[token])
            return 1
        if self.give == "want" and self.words and (token in _LENGTH_WORDS or is_part(token)):
            self.flush()  # "give the bunny long ears", "give the car wheels": the bunny, then its ears
        if self.unknown_verb(i):
            self.start_verb(token, _PLACE)  # "plant a tree next to the house"
            return 1
        if token.endswith("'s"):
            stem = token[:-2]
            self.flush()
            if stem in _DRAWING_WORDS:  # "the drawing's": a part of the drawing follows
                self.possessor = DRAWING
            elif stem not in _STOP_WORDS and len(stem) > 1:
                # "the cat's legs": the cat is drawn, the legs are its parts
                self.words.append(stem)
                before = len(self.phrases)
                self.flush()
                if len(self.phrases) > before:
                    self.drawn[before] = True
                    self.part_of[before] = None
                    self.possessor = self.sentence_whole = before
                    # the anchor or whole named "the girl's hand": the hand is drawn as well
                    self.possessed_drawn = self.last_was_anchor
            return 1
        if self.give == "want" and not self.words and (token in _GIVE_PRONOUNS or self.object_pronoun(i)):
            self.give = "person" if token in _PERSON_PRONOUNS else "drawing"  # "give her a hat", "give it a hat"
            return 1
        if self.pending is not None and not self.words and token in _DRAWING_WORDS:
            # "above it", "next to this": the anchor is the existing drawing
            subjects, kind = self.pending
            self.relate(subjects, kind, DRAWING)
            self.pending = None
            self.last_was_anchor = True
        elif token in _CLAUSE_BREAKS:
            self.flush()
            self.trailing_count()
            self.possessed_by = None
            self.pending = None
            self.count = None
            self.clause_start = len(self.phrases)
            self.between_open = None
            self.give = None
            self.owner = None
            self.describing = self.describing_person = self.missing = False
            if token != ",":  # "give the snowman a hat, a face and arms": the list goes on
                self.recipient = None
            if token in _SENTENCE_ENDS:
                self.verb_kind = None
                if self.sentence_whole is not None:
                    self.previous_whole = self.sentence_whole
                self.sentence_whole = None
                self.connecting = None
        elif token == "with" and self.lacking(i):
            self.needs()  # "frying pan with no handle": the pan is drawn, the handle its new part
            return 2
        elif token in _CONJUNCTIONS:
            self.flush()
            if token in ("and", "&") and self.between_open is not None:
                self.between_second, self.between_open = self.between_open, None
                return 1
            if self.last_was_anchor:
                self.clause_start = len(self.phrases)
            if token == "with" and self.verb in _FILL_VERBS and len(self.phrases) > self.clause_start:
                self.filling = len(self.phrases) - 1  # what is filled is drawn; what fills it is new
                self.drawn[self.filling], self.part_of[self.filling] = True, None
            elif token == "with":
                self.with_word()
        elif token in _HAVE_WORDS and self.known_before():
            self.needs()  # "make the house have a chimney": as "the house needs a chimney"
        elif token in _OWNER_WORDS and self.lacking(i):
            self.needs()  # "this ladder has no rungs": what it lacks is its own, as after "needs"
            return 2
        elif token in _OWNER_WORDS:
            self.flush()
            self.with_word()
        elif token in _NUMBERS or token.isdigit():
            # "the numbers 3, 6 and 9": labels, no count; "give him two": after a pronoun, a count
            self.labelled = self.label_at(i)
            self.flush()
            self.count = int(token) if token.isdigit() else _NUMBERS[token]
            self.distributive = self.distributive or token in _DISTRIBUTIVE  # "on both sides": a place
            if (
                token == "pair"
                and _starts(tokens, i + 1, "of")
                and i + 2 < len(tokens)
                and tokens[i + 2] in _PAIR_NOUNS
            ):
                self.count = None  # "a pair of headphones": one headset
        elif _is_action(tokens, i, self.words):
            self.flush(action=token)
            last = self.phrases[-1] if self.phrases else None
            if last is not None and last.action is None and last.words:
                self.phrases[-1] = replace(last, action=token)
        elif token in _DRAWING_WORDS and self.words and token not in _SUBJECT_PRONOUNS | _GIVE_PRONOUNS:
            self.words.append(token)  # "a framed picture": a thing, not the drawing
        elif (
            token in ("is", "are")
            and i + 2 < len(tokens)
            and tokens[i + 1] in _LIKENING
            and tokens[i + 2] in ("a", "an")
        ):
            self.flush()  # "a unicorn without its horn is just a horse": no horse to draw
            self.excluded = True
            return 3
        elif token in _STOP_WORDS or len(token) < 2 or self.participle(i):
            self.flush()
            if token in _POSSESSIVES:
                self.possessed_by = self.possessive_whole()
            if token in _DEFINITE:
                self.definite = True
            self.indefinite = self.indefinite or token in ("a", "an")
            self.shown = self.shown or token in _SHOWN
            self.distributive = self.distributive or token in _DISTRIBUTIVE
            self.given = self.given or token in _GIVEN
            self.scale *= _SIZE_WORDS.get(token, 1.0)
        else:
            self.words.append(token)
        return 1

    def start_verb(self, token: str, kind: str) -> None:
        """A verb starts a clause: what it makes of its objects is ``kind``."""
        self.flush()
        self.possessed_by = None
        self.verb = self.verb or token
        self.verb_kind = kind
        self.describing = False
        self.clause_start = len(self.phrases)
        self.pending = None
        self.owner = None
        self.connecting = [] if token in _CONNECT_VERBS else None
        self.give = "want" if token in ("give", "giving") else None
        self.recipient = None

    def existential(self, i: int) -> int:
        """Tokens used by an opening that says what follows is new ("there should be a sun"),
        read as the verb "add"; 0 when none starts at ``i`` or a phrase is being read."""
        length = _opening(self.tokens, i, _EXISTENTIAL) if self.at_clause_start(i) else 0
        if length:
            self.start_verb("add", _PLACE)
        return length

    def describing_start(self, i: int) -> int:
        """Tokens used by an opening that says what the sketch shows ("she's out in the
        rain"): the clause's things are drawn; 0 when none starts a clause at ``i``."""
        length = _opening(self.tokens, i, _DESCRIBING) if self.at_clause_start(i) else 0
        if length:
            self.flush()
            self.describing = True
            self.describing_person = self.tokens[i].split("'")[0] in _SUBJECT_PRONOUNS
            self.clause_start = len(self.phrases)
        return length

    def missing_start(self, i: int) -> int:
        """Tokens used by an opening that asks where a thing is ("where's the top bun?"):
        what the clause names is a missing part of the drawing; 0 when none starts a clause at ``i``."""
        length = _opening(self.tokens, i, _MISSING_STARTS) if self.at_clause_start(i) else 0
        if length:
            self.flush()
            self.missing = True
            self.verb = self.verb or "need"
            self.clause_start = len(self.phrases)
        return length

    def at_clause_start(self, i: int) -> bool:
        """Whether the token at ``i`` begins a clause: no phrase is being read and it is the
        prompt's first token or follows a clause break or a conjunction."""
        previous = self.tokens[i - 1] if i > 0 else None
        return not self.words and (previous is None or previous in _CLAUSE_BREAKS or previous in _CONJUNCTIONS)

    def at_location(self, i: int) -> bool:
        """Whether ``tokens[i:i + 2]`` is a place on the anchor or whole being waited for
        ("to the *front of* the plane", "at the *end of* the tail"): they are skipped."""
        tokens = self.tokens
        waiting = self.pending is not None or self.whole_pending is not None
        return (
            waiting
            and not self.words
            and tokens[i] in _LOCATION_NOUNS
            and i + 1 < len(tokens)
            and tokens[i + 1] == "of"
            and i > 0
            and tokens[i - 1] in _DEFINITE
        )

    def object_pronoun(self, i: int) -> bool:
        """Whether a possessive pronoun at ``i`` is the one given to ("give *her* a hat"), not
        an owner ("give her dog a bone"): a word that starts an object follows it."""
        tokens = self.tokens
        return tokens[i] in _POSSESSIVES and i + 1 < len(tokens) and tokens[i + 1] in _OBJECT_STARTS

    def completing(self, i: int) -> int:
        """Tokens used by a phrase that asks for the rest of the drawing ("what's missing"),
        read as "finish"; 0 when none starts at ``i``."""
        length = _opening(self.tokens, i, _COMPLETING)
        if length:
            self.flush()
            if not self.phrases:
                self.verb = None  # "draw what's missing": the verb is "finish"
            self.start_verb("finish", _COMPLETE)
        return length

    def unknown_verb(self, i: int) -> bool:
        """Whether the token at ``i`` is an imperative verb the verb table lacks: the first
        word of a clause, no stop word, before a word that starts an object ("a", "the")."""
        tokens = self.tokens
        if not (self.at_clause_start(i) or self.after_asides(i)):
            return False
        if tokens[i] in _STOP_WORDS or tokens[i] in _VERBS or tokens[i] in _NUMBERS or i + 1 >= len(tokens):
            return False
        return tokens[i + 1] in _OBJECT_STARTS and not tokens[i].endswith("'s")

    def after_asides(self, i: int) -> bool:
        """Whether only stop words come before ``i`` in its clause ("how would you even *pick*
        that up", "can you *fill* them in"): no phrase is read or named in it yet."""
        if self.words or len(self.phrases) > self.clause_start:
            return False
        k = i - 1
        while k >= 0 and self.tokens[k] not in _CLAUSE_BREAKS and self.tokens[k] not in _CONJUNCTIONS:
            if self.tokens[k] not in _STOP_WORDS:
                return False
            k -= 1
        return k < i - 1

    def hold_given(self) -> bool:
        """ "give the girl three balloons *to hold*": the last thing given is held by whom it
        is given to, a new whole, not a part. False (nothing done) when nothing was given."""
        self.flush()
        giver = self.recipient
        if giver is None or not self.phrases or len(self.phrases) - 1 == giver:
            return False
        held = len(self.phrases) - 1
        self.part_of[held] = None
        if not any(r.kind == HOLDING and r.anchor == held for r in self.relations):
            self.relations.append(Relation(giver, HOLDING, held))
        return True

    def give_to_recipient(self, index: int, phrase: Phrase) -> None:
        """A thing given to the recipient: held by it when it is a held thing and the
        recipient holds things (a drawn figure, "her"; no grower, no "it"), else its part."""
        assert self.recipient is not None
        if self.recipient == DRAWING:
            holds = self.person and named_in(phrase.text, _HELD_THINGS)  # "give her an umbrella"
        else:
            holds = _held(phrase, self.phrases[self.recipient])  # "the girl needs a balloon"
        if holds:
            self.relations.append(Relation(self.recipient, HOLDING, index))
        else:
            self.set_part(index, self.recipient)

    def label_at(self, i: int) -> bool:
        """Whether the number at ``i`` labels rather than counts: right after a noun ("the
        numbers 3"), after another number in its clause ("ten past ten"), or after a comma or
        "and" that follows another number ("3, 6 and 9"); after a stop word or a comma it
        counts ("give him two", "the windows, four of them")."""
        previous = self.tokens[i - 1] if i > 0 else None
        if previous is None:
            return True
        k = i - 1
        while k >= 0 and self.tokens[k] not in _CLAUSE_BREAKS:  # "ten past ten": a time, no count
            if self.tokens[k] in _NUMBERS or self.tokens[k].isdigit():
                return True
            k -= 1
        if previous in _CLAUSE_BREAKS or previous in _CONJUNCTIONS:
            before = self.tokens[i - 2] if i > 1 else ""
            return before in _NUMBERS or before.isdigit()
        return previous not in _STOP_WORDS

    def trailing_count(self) -> None:
        """A number with no thing after it counts the last new thing named ("give him two",
        "draw the portholes, all three of them"; "one" is the thing itself, a lion's one mane
        of many rays), when that has no count of its own and the
        number follows a stop word ("him", "all"; after a noun, a comma or "and" it is a label:
        "the numbers 3, 6 and 9")."""
        if self.count is None or self.words or self.labelled or self.count == 1:
            self.labelled = False  # "please add one": the thing itself, no count of its parts
            return
        last = next((k for k in range(len(self.phrases) - 1, -1, -1) if not self.drawn[k]), None)
        if last is not None and self.phrases[last].count is None:
            self.phrases[last] = replace(self.phrases[last], count=self.count)
        self.count = None

    def chained(self, subjects: list[int]) -> list[int]:
        """The subjects of a relation that follows another's anchor ("a penguin on the ice
        *next to* the igloo"): when they are only that drawn anchor, the new things the
        anchor placed (the penguin is next to the igloo; where the ice is says nothing)."""
        if not (self.last_was_anchor and subjects and all(self.drawn[k] for k in subjects)):
            return subjects
        placed = [r.subject for r in self.relations if r.anchor in subjects and r.subject >= 0
                  and not self.drawn[r.subject]]  # fmt: skip
        return sorted(set(placed)) or subjects

    def participle(self, i: int) -> bool:
        """Whether an "-ing" word at ``i`` says what something does, not what it is ("my
        flamingo is just *hovering* there"): no phrase is being read, no article, number or
        other determiner comes right before it, no noun right after it (a *frying* pan, a
        *washing* line), and no word table knows it as a thing (a string, a building)."""
        token = self.tokens[i]
        previous = self.tokens[i - 1] if i > 0 else None
        return (
            token.endswith("ing")
            and len(token) > 4
            and not self.words
            and previous not in _OBJECT_STARTS
            and previous not in _NUMBERS
            and not self.names_next(i + 1)
            and not is_part(token)
            and typical_height(token) is None
            and not named_in(token, _HELD_THINGS)
        )

    def bare_start(self, i: int) -> bool:
        """Whether the phrase read before ``i`` opens its clause with no determiner ("top
        shelf is empty"): a thing named as known, as "the" would."""
        k = i - len(self.words) - 1
        while k >= 0 and self.tokens[k] in _STOP_WORDS and self.tokens[k] not in _OBJECT_STARTS:
            k -= 1  # "top shelf": a word of place before it, no determiner
        previous = self.tokens[k] if k >= 0 else None
        return not (self.definite or self.indefinite or self.shown or self.count is not None) and (
            previous is None or previous in _CLAUSE_BREAKS or previous in _CONJUNCTIONS
        )

    def names_next(self, i: int) -> bool:
        """Whether the token at ``i`` may be a noun: not the end, a clause break, a
        conjunction, a stop word or a spatial phrase."""
        tokens = self.tokens
        return not (
            i >= len(tokens)
            or tokens[i] in _STOP_WORDS
            or tokens[i] in _CLAUSE_BREAKS
            or tokens[i] in _CONJUNCTIONS
            or _match(tokens, i, _RELATIONAL) is not None
        )

    def lacking(self, i: int) -> bool:
        """Whether an owner word at ``i`` says what a named thing lacks ("this ladder has *no*
        rungs", "a frying pan with no handle"): "no" follows it, a thing was named before it,
        and no "draw" makes that thing new without it ("draw a cat with no tail")."""
        tokens = self.tokens
        return (
            i + 1 < len(tokens)
            and tokens[i + 1] == "no"
            and bool(self.words or self.phrases)
            and not (tokens[i] == "with" and self.verb_kind == _CREATE)
        )

    def ends_clause(self, i: int) -> bool:
        """Whether the clause ends at token ``i`` (the prompt's end or a clause break)."""
        return i >= len(self.tokens) or self.tokens[i] in _CLAUSE_BREAKS

    def missing_itself(self) -> None:
        """ "The roof is missing", "one wheel is gone": what the clause names is new, a
        part of the drawing when it is a part word, not the thing that lacks it."""
        self.flush()
        clause = range(self.clause_start, len(self.phrases))
        owners = set(self.part_of)  # "the door of the house", "the bike's wheel": drawn
        for k in clause:
            if k in owners:
                self.drawn[k] = True
                continue
            self.drawn[k] = False
            if self.part_of[k] is None and is_part(self.phrases[k].head):
                self.part_of[k] = DRAWING
        self.verb = self.verb or "need"

    def known_before(self) -> bool:
        """Whether the phrase just before is named as a known thing ("the car"), being read
        or the clause's last."""
        if self.words:
            return self.given
        return len(self.phrases) > self.clause_start and self.phrases[-1].given

    def needs(self, drawing: bool = False) -> None:
        """A need word ("the table needs its legs"): the phrase before it is drawn (the
        drawing, after "it"/"this": ``drawing``), and the part words after it are its new parts."""
        self.flush()
        if drawing:
            # "finish the light bulb, it needs its base": "it" is the bulb the sentence names,
            # else the one the sentence before named ("finish the swan - it needs a neck")
            named = self.sentence_whole if self.sentence_whole is not None else self.previous_whole
            whole = named if named is not None and named != DRAWING and self.drawn[named] else DRAWING
        elif not self.phrases:
            return
        else:
            # what the clause names before it is drawn, and what it needs is its subject's
            # ("both towers of the castle need roofs": the towers')
            clause = range(min(self.clause_start, len(self.phrases) - 1), len(self.phrases))
            for k in clause:
                self.drawn[k], self.part_of[k] = True, None
            whole = self.described_subject(clause[0])
        # every thing named after it is the whole's ("the lighthouse needs a light")
        self.sentence_whole = self.owner = self.recipient = whole
        self.person = self.describing = False  # "it's a zebra but it has no stripes": they are new
        self.verb = self.verb or "need"
        self.verb_kind = _PLACE
        self.clause_start = len(self.phrases)
        self.pending = None

    def described_subject(self, first: int) -> int:
        """The thing a statement describes by where it is, when the clause's ``first`` phrase
        is the anchor of its relation to a known thing named before it and no verb asks for
        that thing ("the toothbrush next to the toothpaste has no bristles": the toothbrush,
        drawn); else ``first``."""
        if self.verb is not None:
            return first
        for relation in self.relations:
            subject = relation.subject
            if relation.anchor == first and 0 <= subject < first and self.phrases[subject].given:
                self.drawn[subject], self.part_of[subject] = True, None
                return subject
        return first

    def possessive_whole(self) -> int | None:
        """The drawn whole a possessive pronoun refers to: the one the sentence names (given
        to, finished, needing), else the last drawn phrase; None when nothing drawn is named."""
        for whole in (self.recipient, self.owner, self.sentence_whole):
            if whole is not None and (whole == DRAWING or self.drawn[whole]):
                return whole
        return next((k for k in range(len(self.phrases) - 1, -1, -1) if self.drawn[k]), None)

    def with_word(self) -> None:
        """ "with"/"wearing"/"has": the part words after it belong to the phrase before it;
        after "complete X"/"connect X", what follows is new."""
        if self.verb_kind == _COMPLETE:
            if self.connecting is not None:
                self.connecting = [i for i in range(self.clause_start, len(self.phrases)) if self.drawn[i]]
            self.verb_kind = _CREATE
        if self.phrases and self.connecting is None:
            self.owner = len(self.phrases) - 1

    def whole_marker(self, i: int) -> int:
        """Tokens used by a word that names the whole of the phrases before it ("a handle
        *to* the cup", "the wheels *of* the car", "a row *of* windows"), else 0."""
        tokens = self.tokens
        token = tokens[i]
        if token == "of" and self.words and singular(self.words[-1]) in _CONTAINERS:
            self.container = list(self.words)  # "a carton of milk": the thing is a milk carton
            self.words.clear()
            return 1
        if (
            token == "of"
            and len(self.words) == 1
            and self.words[0] in _LOCATION_NOUNS
            and not is_part(self.words[0])
            and tokens[i - 2] in _DEFINITE
        ):
            self.words.clear()  # "the front of the dice should have dots": a place on the dice, no thing
            return 1
        if token == "of" and self.words and self.words[-1] in _PARTITIVES:
            self.words.clear()  # "two slices of toast": the toast is the thing, two of it
            return 1
        if token == "of" and self.words and self.words[-1] in _QUANTITIES:
            self.count = _QUANTITIES[self.words[-1]]
            self.words.clear()
            self.definite = self.given = False
            return 1
        if (
            token == "of"
            and not self.words
            and i >= 2
            and tokens[i - 1] in _LOCATION_NOUNS
            and tokens[i - 2] in _DEFINITE
        ):
            # "the windows down the side of the bus": the bus is the drawn whole of the new parts
            parts = [k for k in self.subjects() if not self.drawn[k] and is_part(self.phrases[k].head)]
            if parts and _anchor_follows(tokens, i + 1):
                self.whole_pending, self.whole_drawn = (parts, True), True
                self.clause_start = len(self.phrases)
                return 1
        length = 0
        override = True
        for text in _WHOLE_ALWAYS:
            if _starts(tokens, i, text):
                length, override = len(text.split()), text == "for"
        if not length and self.verb_kind is not None and token in _WHOLE_AFTER_VERB:
            length = 1
        part_of_word = token == "of" and bool(self.words) and is_part(self.words[-1])
        if not length and not part_of_word:
            return 0
        self.flush()
        clause = self.subjects()
        parts = [p for p in clause if not self.drawn[p] and (not part_of_word or is_part(self.phrases[p].head))]
        if not parts or not _anchor_follows(tokens, i + max(length, 1)):
            return max(length, 1) if length else 0
        self.whole_pending = (parts, override)
        self.whole_drawn = not part_of_word or self.verb_kind is not None
        self.clause_start = len(self.phrases)  # the whole starts the next clause
        self.give = None
        self.owner = self.recipient = None
        return max(length, 1)

    def is_verb(self, i: int) -> bool:
        """A verb word used as a verb: not after a determiner ("the finish line"), and
        "sketch" only at the start of a clause."""
        previous = self.tokens[i - 1] if i > 0 else None
        if self.words or previous in {"a", "an", "the", "this", "that", "my", "your", "its", "our", "their"}:
            return False
        if self.tokens[i] == "sketch":
            return previous is None or previous in _CLAUSE_BREAKS or previous in _CONJUNCTIONS
        return True


def named_in(text: str, words: frozenset[str]) -> bool:
    """Whether a phrase ``text`` ("three balloons") or its last word, singular, is in ``words``."""
    return text in words or singular(text.split()[-1]) in words


def _held(phrase: Phrase, holder: Phrase) -> bool:
    """Whether a thing given to ``holder`` is held by it ("a balloon"), not worn or grown."""
    return named_in(phrase.text, _HELD_THINGS) and singular(holder.head) not in _GROWERS


def _opening(tokens: list[str], i: int, phrases: list[str]) -> int:
    """Tokens of the longest of ``phrases`` that starts at ``tokens[i]``, 0 when none does."""
    return max((len(t.split()) for t in phrases if _starts(tokens, i, t)), default=0)


def _starts(tokens: list[str], i: int, text: str) -> bool:
    parts = text.split()
    return tokens[i : i + len(parts)] == parts


def _match(tokens: list[str], i: int, table: list[tuple[str, str]]) -> tuple[str, int] | None:
    """The longest phrase of ``table`` starting at ``tokens[i]``: (kind, length in tokens)."""
    best: tuple[str, int] | None = None
    for text, kind in table:
        n = len(text.split())
        if _starts(tokens, i, text) and (best is None or n > best[1]):
            best = (kind, n)
    return best


def _anchor_follows(tokens: list[str], i: int) -> bool:
    """Whether an anchor phrase starts at ``tokens[i]`` ("below" + "the tree")."""
    return i < len(tokens) and tokens[i] not in _CLAUSE_BREAKS and tokens[i] not in _CONJUNCTIONS


def _is_action(tokens: list[str], i: int, words: list[str]) -> bool:
    """An "-ing" word right after a noun, followed by a determiner, number, spatial word or
    the end: "man walking a dog", "dog sleeping under", "bird flying"."""
    token = tokens[i]
    if not (token.endswith("ing") and len(token) > 4 and words):
        return False
    following = tokens[i + 1] if i + 1 < len(tokens) else None
    return (
        following is None
        or following in _STOP_WORDS
        or following in _NUMBERS
        or following in _CLAUSE_BREAKS
        or following in _CONJUNCTIONS
        or _match(tokens, i + 1, _RELATIONAL) is not None
    )
