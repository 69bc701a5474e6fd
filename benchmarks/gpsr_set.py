"""Write held-out GPSR-style commands with gold labels (dev and test sets, JSON lines).

    python benchmarks/gpsr_set.py [--dev-seed N] [--test-seed N] [--size N] [--out DIR]

The command templates, verb lists and preposition lists follow two RoboCup@Home GPSR
command generators: github.com/RoboCupAtHome/CommandGenerator
(src/robocupathome_generator/gpsr_commands.py, 2024 rules: goToLoc, takeObjFromPlcmt,
findObjInRoom, bringMeObjFromPlcmt, countObjOnPlcmt, tellPrsInfoInLoc, ... and their
follow-ups takeObj, placeObjOnPlcmt, deliverObjToMe, deliverObjToPrsInRoom, ...) and
github.com/kyordhel/GPSRCmdGen (GPSRCmdGen/Resources/Category1Grammar.txt and
CommonRules.txt, 2016-2019 rules: $deliver, $fndppl, $fndobj with $takefrom, $delivme,
$delivat, $place, $goplace; categories named "cat1_..." here). This is our own
rewrite: each template piece yields its words AND its gold frames, so a label is the
composition of hand-checked rules, never written per sentence:

- supported actions (get, give, bring, move, find, put) get frames in the conventions
  of benchmarks/data/commands.jsonl ("me" -> speaker, "it" -> the object before, a
  person's room after their name is dropped, "the person ..." -> human);
- a person the KB does not know (GPSR names like Charlie) makes a question (clarify),
  as "give Lisa the apple" does;
- "bring/give/deliver the X to the <furniture>" is a delivery to a place: bring; "take
  the X to/from ... to the <furniture>" is put, as in commands.jsonl;
- a task the robot has no skill for (tell, say, follow, guide, greet, meet, count,
  throw away), alone or chained with supported parts, is an error.

Vocabulary: the default house's rooms, furniture, objects and people, and GPSR's own
words where the lexicon should cope (refrigerator, cabinet, bedside table, shelf,
snacks, dishes, pear, spoon, ...). Dev and test use different seeds and share no text.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
DATA = HERE / "data"
sys.path.insert(0, str(HERE))

from gpsr_templates import Category1, Generator, Piece  # noqa: E402

# (template name, weight): GPSR's command groups, the supported ones weighted up so
# that a set measures the frames as well as the refusals.
TEMPLATES: tuple[tuple[str, Callable[[Any], Piece], int], ...] = (
    ("goToLoc", Generator.go_to_loc, 6),
    ("takeObjFromPlcmt", Generator.take_obj_from_plcmt, 7),
    ("findObjInRoom", Generator.find_obj_in_room, 5),
    ("bringMeObjFromPlcmt", Generator.bring_me_obj_from_plcmt, 5),
    ("findPrsInRoom", Generator.find_prs_in_room, 1),
    ("meetPrsAtBeac", Generator.meet_prs_at_beac, 1),
    ("countObjOnPlcmt", Generator.count_obj_on_plcmt, 1),
    ("countPrsInRoom", Generator.count_prs_in_room, 1),
    ("tellPrsInfoInLoc", Generator.tell_prs_info_in_loc, 1),
    ("tellObjPropOnPlcmt", Generator.tell_obj_prop_on_plcmt, 1),
    ("talkInfoToGestPrsInRoom", Generator.talk_info_to_gest_prs_in_room, 1),
    ("guideNameFromBeacToBeac", Generator.guide_name_from_beac_to_beac, 1),
    ("followNameFromBeacToRoom", Generator.follow_name_from_beac_to_room, 1),
    ("greetClothDscInRm", Generator.greet_cloth_dsc_in_rm, 1),
    ("greetNameInRm", Generator.greet_name_in_rm, 1),
    ("tellCatPropOnPlcmt", Generator.tell_cat_prop_on_plcmt, 1),
    ("followPrsAtLoc", Generator.follow_prs_at_loc, 1),
    ("cat1_deliverToPlacement", Category1.deliver_to_placement, 2),
    ("cat1_placeOnPlacement", Category1.place_on_placement, 2),
    ("cat1_deliverToSomeone", Category1.deliver_to_someone, 3),
    ("cat1_takeFromTo", Category1.take_from_to, 3),
    ("cat1_bringMe", Category1.bring_me, 2),
    ("cat1_bringFromPlacement", Category1.bring_from_placement, 2),
    ("cat1_takeFromAndDeliver", Category1.take_from_and_deliver, 4),
    ("cat1_goFindAndDeliver", Category1.go_find_and_deliver, 4),
    ("cat1_findInRoom", Category1.find_in_room, 2),
    ("cat1_talkToSomeone", Category1.talk_to_someone, 1),
    ("cat1_findPersonAndTalk", Category1.find_person_and_talk, 1),
    ("cat1_tellNameOfPerson", Category1.tell_name_of_person, 1),
    ("cat1_countObjects", Category1.count_objects, 1),
)


def label(category: str, piece: Piece) -> dict[str, Any]:
    """Return one row: unsupported beats an unknown person, which beats frames."""
    text = piece.text[0].upper() + piece.text[1:]
    if piece.unsupported:
        return {"category": category, "text": text, "outcome": "error", "frames": []}
    if piece.unknown_person:
        return {"category": category, "text": text, "outcome": "clarify", "frames": []}
    return {"category": category, "text": text, "outcome": "frames", "frames": piece.frames}


def generate(seed: int, size: int, exclude: set[str], prefix: str) -> list[dict[str, Any]]:
    """Return ``size`` labelled commands with texts not in ``exclude`` (seeded)."""
    generator = Category1(seed)
    names = [t[0] for t in TEMPLATES]
    weights = [t[2] for t in TEMPLATES]
    rows: list[dict[str, Any]] = []
    seen = set(exclude)
    while len(rows) < size:
        index = names.index(generator.rng.choices(names, weights=weights)[0])
        row = label(names[index], TEMPLATES[index][1](generator))
        if row["text"].lower() in seen:
            continue
        seen.add(row["text"].lower())
        rows.append({"id": f"{prefix}{len(rows) + 1:03d}", **row})
    return rows


def write(path: Path, rows: list[dict[str, Any]]) -> None:
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")


def main(argv: Sequence[str] | None = None) -> int:
    options = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_argument("--dev-seed", type=int, default=2024)
    options.add_argument("--test-seed", type=int, default=4202)
    options.add_argument("--size", type=int, default=80)
    options.add_argument("--out", type=Path, default=DATA)
    args = options.parse_args(argv)
    dev = generate(args.dev_seed, args.size, set(), "gd")
    test = generate(args.test_seed, args.size, {r["text"].lower() for r in dev}, "gt")
    write(args.out / "gpsr_dev.jsonl", dev)
    write(args.out / "gpsr_test.jsonl", test)
    print(json.dumps({"dev": len(dev), "test": len(test),
                      "dev_outcomes": _count(dev), "test_outcomes": _count(test)}))
    return 0


def _count(rows: list[dict[str, Any]]) -> dict[str, int]:
    out: dict[str, int] = {}
    for row in rows:
        out[row["outcome"]] = out.get(row["outcome"], 0) + 1
    return out


if __name__ == "__main__":
    sys.exit(main())
