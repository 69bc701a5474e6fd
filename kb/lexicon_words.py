"""The word tables of the lexicon: synonyms, verbs, numbers, colours and sizes.

Plain data, edited by hand; kb.lexicon combines them with a world's type hierarchy
and entities.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from types import MappingProxyType

from kb.frames import Action

# Synonyms of type names (singular); plurals are derived.
TYPE_SYNONYMS: Mapping[str, str] = MappingProxyType(
    {
        "refrigerator": "fridge",
        "icebox": "fridge",
        "couch": "sofa",
        "settee": "sofa",
        "soda": "coke",
        "cola": "coke",
        "coca cola": "coke",
        "coca-cola": "coke",
        "bookcase": "bookshelf",
        "book shelf": "bookshelf",
        "night stand": "nightstand",
        "bedside table": "nightstand",
        "closet": "wardrobe",
        "cabinet": "cupboard",
        "kitchen cabinet": "cupboard",
        "worktop": "counter",
        "remote control": "remote",
        "tv remote": "remote",
        "controller": "remote",
        "clicker": "remote",
        "zapper": "remote",
        "water bottle": "water",
        "crisps": "chips",
        "biscuit": "cookie",
        "glass": "cup",
        "beverage": "drink",
        "soft drink": "drink",
        "something to drink": "drink",
        "something to eat": "food",
        "fruits": "fruit",
        "person": "human",
        "people": "human",
        "somebody": "human",
        "someone": "human",
        "woman": "female",
        "girl": "female",
        "lady": "female",
        "man": "male",
        "guy": "male",
        "boy": "male",
        "gentleman": "male",
        "thing": "object",
        "item": "object",
        "stuff": "object",
        "piece of furniture": "furniture",
        # GPSR (RoboCup@Home) object and furniture words
        "dish": "container",
        "tableware": "container",
        "cleaning product": "cleaning_supply",
        "detergent": "cleanser",
        "orange juice": "juice",
        "apple juice": "juice",
        "tropical juice": "juice",
        "juice pack": "juice",
        "red wine": "wine",
        "iced tea": "tea",
        "pringles": "chips",
        "cornflakes": "cereal",
        "corn flakes": "cereal",
        "tomato soup": "soup",
        "tennis ball": "ball",
        "soccer ball": "ball",
        "football": "ball",
        "baseball": "ball",
        "dice": "toy",
        "armchair": "chair",
        "side table": "table",
        "coffee table": "table",
        "kitchen counter": "counter",
        "kitchen sink": "sink",
        "trash": "trash_bin",
        "trash can": "trash_bin",
        "trashbin": "trash_bin",
        "garbage can": "trash_bin",
        "waste basket": "trash_bin",
        "wastebasket": "trash_bin",
        "bin": "trash_bin",
        "energy drink": "drink",
        "choco flakes": "cereal",
        "freezer": "fridge",
        "tea spoon": "spoon",
        "teaspoon": "spoon",
        "pasta": "food",
        # furniture as people name it
        "night table": "nightstand",
        "bedside cabinet": "nightstand",
        "bedside": "nightstand",
        "book case": "bookshelf",
        "countertop": "counter",
        "kitchen bench": "counter",
        "benchtop": "counter",
        "kitchen cupboard": "cupboard",
        "writing desk": "desk",
        "armoire": "wardrobe",
        "dresser": "wardrobe",
    }
)

# Other names of furniture a house names by id ("dining_table"); used where it exists.
ENTITY_SYNONYMS: Mapping[str, str] = MappingProxyType(
    {
        "dining room table": "dining_table",
        "coffee table": "living_table",
        "dinner table": "dining_table",
        "living room table": "living_table",
        # rooms as people name them; a house whose room has another id ignores the word
        "guest room": "guest_bedroom",
        "guestroom": "guest_bedroom",
        "spare room": "guest_bedroom",
        "spare bedroom": "guest_bedroom",
        "guest bed room": "guest_bedroom",
        "second bedroom": "guest_bedroom",
        "spare bed": "guest_bed",
        "lounge": "living_room",
        "lounge room": "living_room",
        "sitting room": "living_room",
        "family room": "living_room",
        "tv room": "living_room",
        "front room": "living_room",
        "living area": "living_room",
        "master bedroom": "bedroom",
        "main bedroom": "bedroom",
        "office": "study",
        "home office": "study",
        "dining area": "dining_room",
        "tv table": "living_table",
        # "the shelf" of a house whose only shelves are a bookshelf's; a house with a
        # piece of furniture called "shelf" keeps the word for it
        "shelf": "bookshelf",
    }
)

# Nouns that only wrap the noun after "of": "a can of coke", "a couple of apples".
CONTAINER_WORDS = frozenset(
    {"can", "bottle", "bag", "box", "packet", "pack", "carton", "tin", "piece", "jar", "bar",
     "glass", "cup", "mug", "bowl", "plate", "slice", "handful"}
)
QUANTITY_WORDS: Mapping[str, int | None] = MappingProxyType(
    {"couple": 2, "pair": 2, "dozen": 12, "few": None, "lot": None, "bunch": None}
)
# Things that come as a pair and are one thing so: "a pair of socks" is one, "a pair of
# apples" two (lemmas as the parser gives them, singular and plural).
PAIRED_THINGS = frozenset(
    {"sock", "socks", "shoe", "shoes", "glove", "gloves", "boot", "boots", "slipper",
     "slippers", "glasses", "spectacles", "sunglasses", "scissors", "trousers", "jeans",
     "pants", "shorts", "tights", "pyjamas", "headphones", "earphones", "earring", "earrings",
     "chopsticks", "tongs", "pliers", "binoculars", "sandal", "sandals", "trainer",
     "trainers", "sneaker", "sneakers", "mitten", "mittens"}
)

# verb lemma -> primitive; (verb, particle) pairs override the plain verb.
VERBS: Mapping[str, Action] = MappingProxyType(
    {
        "get": Action.GET,
        "take": Action.GET,
        "grasp": Action.GET,
        "grab": Action.GET,
        "pick": Action.GET,
        "collect": Action.GET,
        "retrieve": Action.GET,
        "obtain": Action.GET,
        "seize": Action.GET,
        "hold": Action.GET,
        "give": Action.GIVE,
        "hand": Action.GIVE,
        "deliver": Action.GIVE,
        "pass": Action.GIVE,
        "offer": Action.GIVE,
        "serve": Action.GIVE,
        "bring": Action.BRING,
        "fetch": Action.BRING,
        "carry": Action.BRING,
        "transport": Action.BRING,
        "go": Action.MOVE,
        "move": Action.MOVE,
        "navigate": Action.MOVE,
        "enter": Action.MOVE,
        "come": Action.MOVE,
        "walk": Action.MOVE,
        "drive": Action.MOVE,
        "head": Action.MOVE,
        "proceed": Action.MOVE,
        "visit": Action.MOVE,
        "approach": Action.MOVE,
        "reach": Action.MOVE,
        "return": Action.MOVE,
        "find": Action.FIND,
        "locate": Action.FIND,
        "search": Action.FIND,
        "seek": Action.FIND,
        "spot": Action.FIND,
        "detect": Action.FIND,
        "look": Action.FIND,
        # meeting a person is finding them and going to them (RoboCup@Home GPSR)
        "meet": Action.FIND,
        "join": Action.FIND,
        "put": Action.PUT,
        "place": Action.PUT,
        "leave": Action.PUT,
        "set": Action.PUT,
        "drop": Action.PUT,
        "deposit": Action.PUT,
        "lay": Action.PUT,
        "store": Action.PUT,
        # putting in the words of the house ("stick a beer in the fridge", "pop the
        # apple on the counter", "plonk it on the table")
        "stick": Action.PUT,
        "pop": Action.PUT,
        "plonk": Action.PUT,
        "plop": Action.PUT,
        "shove": Action.PUT,
        "stash": Action.PUT,
        "tuck": Action.PUT,
        "chuck": Action.PUT,
        "toss": Action.PUT,
        "bung": Action.PUT,
        "sling": Action.PUT,
    }
)
PHRASAL_VERBS: Mapping[tuple[str, str], Action] = MappingProxyType(
    {
        ("pick", "up"): Action.GET,
        ("take", "out"): Action.GET,
        ("hand", "over"): Action.GIVE,
        ("look", "for"): Action.FIND,
        ("search", "for"): Action.FIND,
        ("put", "down"): Action.PUT,
        ("set", "down"): Action.PUT,
        ("go", "back"): Action.MOVE,
        ("come", "back"): Action.MOVE,
        ("put", "away"): Action.PUT,
    }
)

# Verbs that are a task only after "go" / "come": "go see Mary", "come and see me"
# (see alone is mostly a statement: "I see the cup").
AFTER_GO_VERBS: Mapping[str, Action] = MappingProxyType({"see": Action.FIND})
LIGHT_VERBS = frozenset({"go", "come"})
# Verbs of staying: "wait in the kitchen" goes there; "wait there" after a move is no
# new task (the robot stays where the move left it).
STAY_VERBS = frozenset({"wait", "stay", "stand", "remain", "hang"})

# Needs said of oneself, and the kind of thing that meets each: "I'm thirsty" alone
# asks for a drink; beside a command ("I'm thirsty. Bring me a coke") it only explains it.
NEED_WORDS: Mapping[str, str] = MappingProxyType(
    {"thirsty": "drink", "parched": "drink", "dehydrated": "drink", "hungry": "food",
     "starving": "food", "starved": "food", "famished": "food", "peckish": "snack"}
)
# Nouns people need or want that are no thing to carry ("I need a break", "Mary could
# use a hand"): never a new kind to search the house for, nor a slip of one ("hug" is
# no "mug"). Kept short and plain: words of rest, care, company and time.
NOT_THINGS: frozenset[str] = frozenset({
    "break", "rest", "nap", "sleep", "hug", "cuddle", "kiss", "hand", "word", "chat",
    "talk", "minute", "moment", "second", "holiday", "vacation", "help", "favour", "favor",
    "walk", "shower", "bath", "massage", "laugh", "lift", "ride", "breather", "lie-down",
    "quiet", "peace", "company", "friend", "doctor", "miracle", "clue", "idea", "answer",
    "change", "life", "job", "raise", "day", "night", "weekend", "time", "hobby", "hint",
})
# Wishes for a thing in words other than "want": the parser and the dialogue's reader
# of clause shapes both take the thing after one as asked for ("James fancies an
# orange" = give James an orange). Each wish is written once here, in every form a
# person types it in.
# Verbs of wishing with their third person ("I fancy", "Mary fancies").
WISHING_VERBS: Mapping[str, str] = MappingProxyType(
    {"want": "wants", "need": "needs", "fancy": "fancies", "crave": "craves",
     "wish for": "wishes for", "feel like": "feels like"}
)
# Wishes said after a copula ("I'm dying for", "she's after").
WISHING_STATES = ("dying for", "craving", "in the mood for", "after", "gagging for",
                  "desperate for", "gasping for", "longing for", "hankering for")
# Wishes said after a modal ("could do with", "'d love").
WISHING_MODALS = ("could do with", "could use", "could really use", "could go for",
                  "would kill for", "'d kill for", "could murder", "'d love", "would love",
                  "'d like", "would like", "'d prefer", "would prefer", "'ll have",
                  "will have", "'ll take", "will take", "wouldn't say no to", "wouldn't mind",
                  "would not mind", "'d not mind",
                  "would not say no to")
COPULAS = ("'m", "am", "'s", "is", "'re", "are")


def wishing_phrases() -> tuple[str, ...]:
    """Return every wishing phrase in each form it is typed in, longest first."""
    phrases = {*WISHING_VERBS, *WISHING_VERBS.values(), *WISHING_MODALS}
    phrases |= {f"{copula} {state}" for copula in COPULAS for state in WISHING_STATES}
    return tuple(sorted(phrases, key=lambda phrase: (-len(phrase.split()), phrase)))


# Verbs of meeting a person ("meet up with Mary": the person after "with" is sought).
MEETING_VERBS = frozenset({"meet", "join"})
# Verbs of handing a thing to someone: only a person takes it ("give the apple to the
# sofa" is no command); "deliver"/"serve" may also take it to a place.
HANDING_VERBS = frozenset({"give", "hand", "pass", "offer"})
# Words that stand for a thing not named: "bring Alex something" leaves what to bring open.
PLACEHOLDER_WORDS = frozenset({"something", "anything"})
# Nouns that name no kind ("bring me a thing"): the thing is not said either.
UNNAMED_THINGS = frozenset({"thing", "things", "stuff", "object", "objects", "item", "items"})
# Courtesy words said around a command; they name nothing to act on.
COURTESY_WORDS = frozenset(
    {"please", "pls", "plz", "thanks", "thank", "thx", "ty", "cheers", "sorry", "hi", "hello",
     "hey", "alright", "possible", "bother", "excuse", "pardon", "appreciate", "appreciated",
     "grateful", "kindly", "much", "very", "trouble", "wonder", "wondering", "good",
     "afternoon", "yo", "hiya", "howdy", "evening", "morning"}
)

# What a thing is for, said after "for" ("chips for the movie", "a beer for dinner"):
# occasions, not people, so nothing the robot must deliver to.
PURPOSE_WORDS = frozenset(
    {"breakfast", "lunch", "dinner", "supper", "brunch", "dessert", "movie", "film", "game",
     "match", "party", "picnic", "trip", "journey", "meeting", "show", "road", "weekend"}
)

NUMBER_WORDS: Mapping[str, int] = MappingProxyType(
    {
        "zero": 0,
        "one": 1,
        "two": 2,
        "three": 3,
        "four": 4,
        "five": 5,
        "six": 6,
        "seven": 7,
        "eight": 8,
        "nine": 9,
        "ten": 10,
        "eleven": 11,
        "twelve": 12,
        "thirteen": 13,
        "fourteen": 14,
        "fifteen": 15,
        "sixteen": 16,
        "seventeen": 17,
        "eighteen": 18,
        "nineteen": 19,
        "twenty": 20,
        "thirty": 30,
        "forty": 40,
        "fifty": 50,
        "sixty": 60,
        "seventy": 70,
        "eighty": 80,
        "ninety": 90,
        "couple": 2,
        "pair": 2,
        "single": 1,
        "both": 2,
    }
)
MULTIPLIERS: Mapping[str, int] = MappingProxyType(
    {
        "dozen": 12,
        "hundred": 100,
        "thousand": 1_000,
        "million": 1_000_000,
        "billion": 1_000_000_000,
        "trillion": 1_000_000_000_000,
    }
)
COLOURS: Mapping[str, str] = MappingProxyType(
    {
        "red": "red",
        "green": "green",
        "blue": "blue",
        "yellow": "yellow",
        "white": "white",
        "black": "black",
        "brown": "brown",
        "orange": "orange",
        "purple": "purple",
        "pink": "pink",
        "grey": "grey",
        "gray": "grey",
        "violet": "purple",
        "silver": "grey",
    }
)
SIZES: Mapping[str, str] = MappingProxyType(
    {
        "big": "big",
        "large": "big",
        "huge": "big",
        "bigger": "big",
        "biggest": "big",
        "largest": "big",
        "larger": "big",
        "great": "big",
        "small": "small",
        "little": "small",
        "tiny": "small",
        "smaller": "small",
        "smallest": "small",
        "mini": "small",
        "medium": "medium",
        "mid-sized": "medium",
        "medium-sized": "medium",
    }
)

DIGITS = re.compile(r"^\d{1,15}$")
IRREGULAR_PLURALS: Mapping[str, str] = MappingProxyType(
    {
        "knives": "knife",
        "shelves": "shelf",
        "people": "person",
        "women": "woman",
        "men": "man",
        "children": "child",
        "loaves": "loaf",
    }
)
# Plurals that name a thing of their own, not more of the singular ("Mary's glasses"
# are spectacles, not cups); read as a word the lexicon may not know.
PLURALS_OF_THEIR_OWN = frozenset({"glasses"})
