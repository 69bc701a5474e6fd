"""The GPSR template pieces for benchmarks/gpsr_set.py: vocabulary, verbs, generators.

Each method samples the words of one GPSR template (RoboCupAtHome/CommandGenerator's
gpsr_commands.py, kyordhel/GPSRCmdGen's Category1Grammar.txt) and composes the gold
frames of those words; gpsr_set.py says which templates make a set and writes it.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

# GPSR verb lists (the generator's verb_dict), the ones our templates use.
TAKE_VERBS = ("take", "get", "grasp", "fetch")
PLACE_VERBS = ("put", "place")
DELIVER_VERBS = ("bring", "give", "deliver")
BRING_VERBS = ("bring", "give")
GO_VERBS = ("go", "navigate")
FIND_VERBS = ("find", "locate", "look for")
TALK_VERBS = ("tell", "say")
GREET_VERBS = ("greet", "salute", "say hello to", "introduce yourself to")
GUIDE_VERBS = ("guide", "escort", "take", "lead")
VERB_ACTION = {
    "take": "get", "get": "get", "grasp": "get", "fetch": "get",
    "put": "put", "place": "put",
    "bring": "bring", "give": "give", "deliver": "give",
    "go": "move", "navigate": "move",
    "find": "find", "locate": "find", "look for": "find",
}

# (words, KB name, generic): a generic place is a type, not one entity, so its
# determiner is a modifier of its own (as "the table in the kitchen" is).
ROOMS = (("kitchen", "kitchen"), ("living room", "living_room"), ("bedroom", "bedroom"),
         ("dining room", "dining_room"), ("study", "study"), ("guest bedroom", "guest_bedroom"))
PLACEMENTS = (
    ("kitchen table", "kitchen_table", False), ("dining table", "dining_table", False),
    ("desk", "desk", False), ("bookshelf", "bookshelf", False), ("counter", "counter", False),
    ("cupboard", "cupboard", False), ("fridge", "fridge", False), ("sofa", "sofa", False),
    ("nightstand", "nightstand", False), ("living table", "living_table", False),
    # GPSR's words for the same furniture
    ("refrigerator", "fridge", False), ("cabinet", "cupboard", False),
    ("bedside table", "nightstand", False), ("couch", "sofa", False),
    ("bookcase", "bookshelf", False), ("shelf", "shelf", True),
)
# (words, type): our objects, GPSR objects and GPSR categories (singular)
OBJECTS = (
    ("coke", "coke"), ("beer", "beer"), ("water", "water"), ("pepsi", "pepsi"),
    ("apple", "apple"), ("orange", "orange"), ("banana", "banana"), ("cup", "cup"),
    ("bowl", "bowl"), ("plate", "plate"), ("mug", "mug"), ("book", "book"),
    ("remote", "remote"), ("sponge", "sponge"), ("cookie", "cookie"), ("juice", "juice"),
    ("cola", "coke"), ("milk", "milk"), ("orange juice", "juice"), ("pear", "pear"),
    ("lemon", "lemon"), ("peach", "peach"), ("strawberry", "strawberry"), ("plum", "plum"),
    ("spoon", "spoon"), ("fork", "fork"), ("knife", "knife"), ("soap", "soap"),
    ("cleanser", "cleanser"), ("tennis ball", "ball"), ("red wine", "wine"),
    ("drink", "drink"), ("fruit", "fruit"), ("snack", "snack"), ("food", "food"),
    ("dish", "container"), ("toy", "toy"), ("cleaning supply", "cleaning_supply"),
)
PLURAL_CATEGORIES = ("drinks", "fruits", "snacks", "foods", "dishes", "toys",
                     "cleaning supplies")
KNOWN_PEOPLE = (("Mary", "mary"), ("James", "james"), ("Alex", "alex"))
GPSR_NAMES = ("Adel", "Angel", "Axel", "Charlie", "Jane", "Jules", "Morgan", "Paris",
              "Robin", "Simone")
PERSON_DESCRIPTIONS = (
    "waving person", "person raising their left arm", "person raising their right arm",
    "person pointing to the left", "person pointing to the right",
    "sitting person", "standing person", "lying person",
)
PERSON_INFO = ("name", "pose", "gesture")
OBJECT_COMPARISONS = ("biggest", "largest", "smallest", "heaviest", "lightest", "thinnest")
TALK = ("something about yourself", "the time", "what day is today", "what day is tomorrow",
        "your teams name", "your teams country", "the day of the week")
CLOTHES = tuple(f"{c} {k}" for c in ("blue", "yellow", "black", "white", "red", "gray")
                for k in ("t shirt", "shirt", "blouse", "sweater", "coat", "jacket"))

Frame = dict[str, Any]


@dataclass
class Piece:
    """Words of part of a command and what they mean."""

    text: str
    frames: list[Frame] = field(default_factory=list)
    unsupported: bool = False
    unknown_person: bool = False

    def then(self, joiner: str, other: Piece) -> Piece:
        return Piece(f"{self.text} {joiner} {other.text}", self.frames + other.frames,
                     self.unsupported or other.unsupported,
                     self.unknown_person or other.unknown_person)


def frame(action: str, obj: str | None = None, source: str | None = None,
          goal: str | None = None, modifiers: Sequence[tuple[str, str, Any]] = ()) -> Frame:
    return {"action": action, "actor": "robot", "object": obj, "source": source,
            "goal": goal, "modifiers": [{"attr": a, "of": o, "value": v} for a, o, v in modifiers]}


def article(words: str) -> str:
    return "an" if words[0] in "aeiou" else "a"


class Generator:
    """Samples GPSR-style commands and composes their labels from one seeded RNG."""

    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)

    def pick(self, options: Sequence[Any]) -> Any:
        return self.rng.choice(options)

    # -- slots -------------------------------------------------------------------
    def placement(self, avoid: str | None = None) -> tuple[str, str, list[tuple[str, str, Any]]]:
        words, name, generic = self.pick([p for p in PLACEMENTS if p[1] != avoid])
        return words, name, [("determiner", name, "definite")] if generic else []

    def obj(self) -> tuple[str, str]:
        words, name = self.pick(OBJECTS)
        return f"{article(words)} {words}", name

    def person(self) -> tuple[str, str | None]:
        """Return a name and its KB id, None for a name the KB does not know."""
        if self.rng.random() < 0.6:
            words, pid = self.pick(KNOWN_PEOPLE)
            return words, pid
        return self.pick(GPSR_NAMES), None

    # -- follow-ups about an object the robot holds ("it") ------------------------
    def has_obj(self, thing: str, source_name: str | None) -> Piece:
        kind = self.pick(("place", "place", "trash", "me", "me", "person", "name", "name"))
        if kind == "place":
            verb = self.pick(PLACE_VERBS)
            words, name, mods = self.placement(avoid=source_name)
            return Piece(f"{verb} it on the {words}",
                         [frame("put", thing, goal=name, modifiers=mods)])
        if kind == "trash":
            return Piece("throw it in the trash", unsupported=True)
        verb = self.pick(DELIVER_VERBS)
        if kind == "me":
            return Piece(f"{verb} it to me", [frame(VERB_ACTION[verb], thing, goal="speaker")])
        room, _ = self.pick(ROOMS)
        if kind == "person":
            who = self.pick(PERSON_DESCRIPTIONS)
            return Piece(f"{verb} it to the {who} in the {room}",
                         [frame(VERB_ACTION[verb], thing, goal="human",
                                modifiers=[("determiner", "human", "definite")])])
        name_words, pid = self.person()
        return Piece(f"{verb} it to {name_words} in the {room}",
                     [frame(VERB_ACTION[verb], thing, goal=pid)], unknown_person=pid is None)

    def take_it(self, thing: str) -> Piece:
        verb = self.pick(TAKE_VERBS)
        return Piece(f"{verb} it", [frame("get", thing)]).then("and", self.has_obj(thing, None))

    def found_person(self) -> Piece:
        kind = self.pick(("talk", "follow", "follow_to", "guide"))
        if kind == "talk":
            return Piece(f"{self.pick(TALK_VERBS)} {self.pick(TALK)}", unsupported=True)
        if kind == "follow":
            return Piece("follow them", unsupported=True)
        room, _ = self.pick(ROOMS)
        verb = "follow" if kind == "follow_to" else self.pick(GUIDE_VERBS)
        return Piece(f"{verb} them to the {room}", unsupported=True)

    # -- main templates -----------------------------------------------------------
    def go_to_loc(self) -> Piece:
        verb = self.pick(GO_VERBS)
        room, room_id = self.pick(ROOMS)
        start = Piece(f"{verb} to the {room}", [frame("move", goal=room_id)])
        if self.rng.random() < 0.6:
            find = self.pick(FIND_VERBS)
            words, thing = self.obj()
            follow = Piece(f"{find} {words}", [frame("find", thing, modifiers=[
                ("determiner", thing, "indefinite")])]).then("and", self.take_it(thing))
        elif self.rng.random() < 0.5:
            follow = Piece(f"{self.pick(FIND_VERBS)} the {self.pick(PERSON_DESCRIPTIONS)}",
                           unsupported=True).then("and", self.found_person())
        else:
            name, pid = self.person()
            follow = Piece(f"meet {name}", unsupported=True,
                           unknown_person=pid is None).then("and", self.found_person())
        return start.then("then", follow)

    def take_obj_from_plcmt(self) -> Piece:
        verb = self.pick(TAKE_VERBS)
        words, thing = self.obj()
        place, name, mods = self.placement()
        first = Piece(f"{verb} {words} from the {place}", [frame(
            "get", thing, source=name, modifiers=[("determiner", thing, "indefinite"), *mods])])
        return first.then("and", self.has_obj(thing, name))

    def find_obj_in_room(self) -> Piece:
        verb = self.pick(FIND_VERBS)
        words, thing = self.obj()
        room, room_id = self.pick(ROOMS)
        first = Piece(f"{verb} {words} in the {room}", [frame(
            "find", thing, source=room_id, modifiers=[("determiner", thing, "indefinite")])])
        return first.then("then", self.take_it(thing))

    def bring_me_obj_from_plcmt(self) -> Piece:
        verb = self.pick(BRING_VERBS)
        words, thing = self.obj()
        place, name, mods = self.placement()
        return Piece(f"{verb} me {words} from the {place}", [frame(
            verb, thing, source=name, goal="speaker",
            modifiers=[("determiner", thing, "indefinite"), *mods])])

    def find_prs_in_room(self) -> Piece:
        room, _ = self.pick(ROOMS)
        who = self.pick(PERSON_DESCRIPTIONS)
        return Piece(f"{self.pick(FIND_VERBS)} a {who} in the {room}",
                     unsupported=True).then("and", self.found_person())

    def meet_prs_at_beac(self) -> Piece:
        name, pid = self.person()
        room, _ = self.pick(ROOMS)
        return Piece(f"meet {name} in the {room}", unsupported=True,
                     unknown_person=pid is None).then("and", self.found_person())

    def count_obj_on_plcmt(self) -> Piece:
        place, _, _ = self.placement()
        return Piece(f"tell me how many {self.pick(PLURAL_CATEGORIES)} there are on the {place}",
                     unsupported=True)

    def count_prs_in_room(self) -> Piece:
        room, _ = self.pick(ROOMS)
        who = self.pick(("waving persons", "sitting persons", "standing persons",
                         "persons pointing to the left"))
        return Piece(f"tell me how many {who} are in the {room}", unsupported=True)

    def tell_prs_info_in_loc(self) -> Piece:
        room, _ = self.pick(ROOMS)
        return Piece(f"tell me the {self.pick(PERSON_INFO)} of the person in the {room}",
                     unsupported=True)

    def tell_obj_prop_on_plcmt(self) -> Piece:
        place, _, _ = self.placement()
        return Piece(f"tell me what is the {self.pick(OBJECT_COMPARISONS)} object on the {place}",
                     unsupported=True)

    def talk_info_to_gest_prs_in_room(self) -> Piece:
        room, _ = self.pick(ROOMS)
        who = self.pick(PERSON_DESCRIPTIONS[:5])
        return Piece(f"{self.pick(TALK_VERBS)} {self.pick(TALK)} to the {who} in the {room}",
                     unsupported=True)

    def guide_name_from_beac_to_beac(self) -> Piece:
        name, pid = self.person()
        here, _, _ = self.placement()
        room, _ = self.pick(ROOMS)
        return Piece(f"{self.pick(GUIDE_VERBS)} {name} from the {here} to the {room}",
                     unsupported=True, unknown_person=pid is None)

    def follow_name_from_beac_to_room(self) -> Piece:
        name, pid = self.person()
        here, _, _ = self.placement()
        room, _ = self.pick(ROOMS)
        return Piece(f"follow {name} from the {here} to the {room}", unsupported=True,
                     unknown_person=pid is None)

    def greet_cloth_dsc_in_rm(self) -> Piece:
        room, _ = self.pick(ROOMS)
        clothe = self.pick(CLOTHES)
        return Piece(f"{self.pick(GREET_VERBS)} the person wearing {article(clothe)} {clothe} "
                     f"in the {room}", unsupported=True).then("and", self.found_person())

    def greet_name_in_rm(self) -> Piece:
        name, pid = self.person()
        room, _ = self.pick(ROOMS)
        return Piece(f"{self.pick(GREET_VERBS)} {name} in the {room}", unsupported=True,
                     unknown_person=pid is None).then("and", self.found_person())

    def tell_cat_prop_on_plcmt(self) -> Piece:
        place, _, _ = self.placement()
        category = self.pick(("drink", "fruit", "snack", "food", "dish", "toy"))
        return Piece(f"tell me what is the {self.pick(OBJECT_COMPARISONS)} {category} on the "
                     f"{place}", unsupported=True)

    def follow_prs_at_loc(self) -> Piece:
        room, _ = self.pick(ROOMS)
        return Piece(f"follow the {self.pick(PERSON_DESCRIPTIONS)} in the {room}",
                     unsupported=True)


class Category1(Generator):
    """GPSRCmdGen's Category I grammar (definite objects, beacons, comma-chained)."""

    TAKE = ("get", "grasp", "take", "pick up")
    DELIVER = ("bring", "give", "deliver")
    SPEAK = ("tell", "say")

    def the_obj(self) -> tuple[str, str, list[tuple[str, str, Any]]]:
        words, name = self.pick(OBJECTS)
        return f"the {words}", name, [("determiner", name, "definite")]

    def someone(self) -> tuple[str, str | None]:
        """Return "{name} in the {beacon}" and the KB id (None: a stranger)."""
        name, pid = self.person()
        place, _, _ = self.placement()
        return f"{name} in the {place}", pid

    def deliver_it(self, thing: str) -> Piece:
        verb = self.pick(self.DELIVER)
        if self.rng.random() < 0.5:
            return Piece(f"{verb} it to me", [frame(VERB_ACTION[verb], thing, goal="speaker")])
        who, pid = self.someone()
        return Piece(f"{verb} it to {who}", [frame(VERB_ACTION[verb], thing, goal=pid)],
                     unknown_person=pid is None)

    def place_it(self, thing: str, avoid: str | None) -> Piece:
        words, name, mods = self.placement(avoid=avoid)
        return Piece(f"{self.pick(PLACE_VERBS)} it on the {words}",
                     [frame("put", thing, goal=name, modifiers=mods)])

    def deliver_to_placement(self) -> Piece:
        verb = self.pick(self.DELIVER)
        words, thing, det = self.the_obj()
        place, name, mods = self.placement()
        return Piece(f"{verb} {words} to the {place}",
                     [frame("bring", thing, goal=name, modifiers=[*det, *mods])])

    def place_on_placement(self) -> Piece:
        words, thing, det = self.the_obj()
        place, name, mods = self.placement()
        return Piece(f"{self.pick(PLACE_VERBS)} {words} on the {place}",
                     [frame("put", thing, goal=name, modifiers=[*det, *mods])])

    def deliver_to_someone(self) -> Piece:
        verb = self.pick(self.DELIVER)
        words, thing, det = self.the_obj()
        if self.rng.random() < 0.4:
            return Piece(f"{verb} {words} to me",
                         [frame(VERB_ACTION[verb], thing, goal="speaker", modifiers=det)])
        who, pid = self.someone()
        return Piece(f"{verb} {words} to {who}",
                     [frame(VERB_ACTION[verb], thing, goal=pid, modifiers=det)],
                     unknown_person=pid is None)

    def take_from_to(self) -> Piece:
        verb = self.pick(("bring", "take"))
        words, thing, det = self.the_obj()
        here, source, here_mods = self.placement()
        there, goal, there_mods = self.placement(avoid=source)
        action = "bring" if verb == "bring" else "put"
        return Piece(f"{verb} {words} from the {here} to the {there}", [frame(
            action, thing, source=source, goal=goal, modifiers=[*det, *here_mods, *there_mods])])

    def bring_me(self) -> Piece:
        verb = self.pick(BRING_VERBS)
        words, thing, det = self.the_obj()
        return Piece(f"{verb} me {words}", [frame(verb, thing, goal="speaker", modifiers=det)])

    def bring_from_placement(self) -> Piece:
        verb = self.pick(BRING_VERBS)
        words, thing, det = self.the_obj()
        place, source, mods = self.placement()
        return Piece(f"{verb} me {words} from the {place}", [frame(
            verb, thing, source=source, goal="speaker", modifiers=[*det, *mods])])

    def take_from_and_deliver(self) -> Piece:
        words, thing, det = self.the_obj()
        place, source, mods = self.placement()
        first = Piece(f"{self.pick(self.TAKE)} {words} from the {place}",
                      [frame("get", thing, source=source, modifiers=[*det, *mods])])
        if self.rng.random() < 0.5:
            return first.then("and", self.deliver_it(thing))
        return first.then("and", self.place_it(thing, source))

    def go_find_and_deliver(self) -> Piece:
        place, name, mods = self.placement()
        words, thing, det = self.the_obj()
        start = Piece(f"{self.pick(GO_VERBS)} to the {place}, {self.pick(FIND_VERBS)} {words},",
                      [frame("move", goal=name, modifiers=mods),
                       frame("find", thing, modifiers=det)])
        if self.rng.random() < 0.5:
            return start.then("and", self.deliver_it(thing))
        return start.then("and", self.place_it(thing, name))

    def find_in_room(self) -> Piece:
        words, thing, det = self.the_obj()
        room, room_id = self.pick(ROOMS)
        return Piece(f"{self.pick(FIND_VERBS)} {words} in the {room}",
                     [frame("find", thing, source=room_id, modifiers=det)])

    def talk_to_someone(self) -> Piece:
        who, pid = self.someone()
        return Piece(f"{self.pick(self.SPEAK)} {self.pick(TALK)} to {who}", unsupported=True,
                     unknown_person=pid is None)

    def find_person_and_talk(self) -> Piece:
        room, _ = self.pick(ROOMS)
        who = self.pick(("a person", "someone", *(n for n, _ in KNOWN_PEOPLE)))
        talk = self.pick(("answer a question", f"{self.pick(self.SPEAK)} {self.pick(TALK)}"))
        return Piece(f"find {who} in the {room} and {talk}", unsupported=True)

    def tell_name_of_person(self) -> Piece:
        room, _ = self.pick(ROOMS)
        return Piece(f"tell me the {self.pick(('name', 'gender'))} of the person in the {room}",
                     unsupported=True)

    def count_objects(self) -> Piece:
        place, _, _ = self.placement()
        return Piece(f"tell me how many {self.pick(PLURAL_CATEGORIES)} there are in the {place}",
                     unsupported=True)
