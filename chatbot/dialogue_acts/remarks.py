"""Remarks: what a person says that asks the robot to do nothing.

"Mary's gone to bed", "you're doing great", "hmm", "I had a long day", "is it
raining", "she prefers pepsi": a parser trained on commands reads these as commands
with verbs it cannot do ("Sorry, I can't raining yet"). A clause is read here by its
shape, not its words: a subject and a finite verb is a statement ("the remote *fell*
behind the sofa", whatever the verb), a question to the robot is asked of it, not
told to it, and a clause of words said for themselves ("lol", "no worries") tells
nothing. Only an imperative ("switch off the lights"), a request ("could you ...",
"I could do with a drink"), a need ("my throat is dry") or a where-question asks for
an act; a clause with no verb at all ("the red one", "a coke please") is a fragment,
read with what it is said with. Needs and wants said in other words are put in the
words the understander reads ("I want a drink", "I'm thirsty").
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from enum import StrEnum

from chatbot.dialogue_acts.clause_grammar import (
    SOFT,
    asks_you_to,
    imperative,
    said_for_itself,
    subject_and_verb,
    subjectless,
)
from chatbot.dialogue_acts.insertion import before_step
from chatbot.dialogue_acts.reassign import reassigns
from chatbot.dialogue_acts.remark_words import (
    ABOUT_YOURSELF,
    AUXILIARIES,
    CHAT_PHRASES,
    DETERMINERS,
    MODALS_OF_REQUEST,
    PREPOSITIONS,
    QUESTION_WORDS,
    SUBJECT_PRONOUNS,
)
from chatbot.dialogue_acts.wants import announces_tasks, is_need, request_of, wants
from chatbot.nlu.answers import longest_at
from chatbot.nlu.checks import go_on_lead, only_going_on, only_leading_first
from chatbot.nlu.sequence import FIRST_LEADS, LATER_LEADS, done_lead
from kb.lexicon import Lexicon, verb_action


class Shape(StrEnum):
    """What a clause does."""

    COMMAND = "command"
    """Asks the robot to act: an imperative, a request, a need, a where-question."""
    STATEMENT = "statement"
    """Says how things are or what happened ("Mary went to bed", "I see")."""
    QUESTION = "question"
    """Asks the robot something it answers in words ("is it raining", "who are you")."""
    CHAT = "chat"
    """Words said for themselves ("hmm", "no worries", "makes sense", "quietly")."""
    FRAGMENT = "fragment"
    """No verb, but names things ("the red one", "a coke please"): read with the rest."""


ASKS = frozenset({Shape.COMMAND, Shape.FRAGMENT})


@dataclass(frozen=True)
class Piece:
    """One clause of a line, as said, and what it does."""

    text: str
    shape: Shape
    request: str | None = None
    """A want or need in other words, in the understander's ("I want a drink")."""
    after: str = ""
    """What separates it from the next clause, as said (", ", " and ", ". ")."""


_CUT = re.compile(
    # a dash between clauses cuts as a comma does ("I'd like to read it \u2014 could you ...")
    r"((?<=[.!?;])\s+|[.!?;]+\s*$|\s*[,:\u2013\u2014]\s*|\s+--?\s+|"
    # "go and see her" is one act: no cut after a bare "go" or "come"
    r"(?<!\bgo)(?<!\bcome)\s+(?:and|but|because|cause|coz)\s+|"
    r"\s+(?=if\s))",
    re.IGNORECASE,
)
_TOKEN = re.compile(r"[a-z0-9]+(?:'[a-z]+)?")
_CONTRACTED = {"im": ["i", "'m"], "ive": ["i", "'ve"], "youre": ["you", "'re"],
               "thats": ["that", "'s"], "shes": ["she", "'s"], "hes": ["he", "'s"],
               "theres": ["there", "'s"], "whats": ["what", "'s"], "wheres": ["where", "'s"],
               "theyre": ["they", "'re"], "itll": ["it", "'ll"], "ill": ["i", "'ll"],
               "youll": ["you", "'ll"], "r": ["are"], "u": ["you"], "ya": ["you"],
               "dont": ["don't"], "wont": ["won't"], "cant": ["can't"]}
_LEADS = tuple(
    tuple(p.split())
    for p in ("i think", "i guess", "i believe", "i suppose", "i reckon", "by the way", "btw",
              "fyi", "actually", "and", "but", "so", "oh", "ah", "well", "ok", "okay", "also",
              "then", "please", "pls", "plz", "kindly", "just", "hey", "robot", "um", "uh",
              "erm", "now", "yes", "yeah", "no", "alright", "right", "sorry", "look",
              "listen", "anyway", "hmm", "wow", "ugh", "haha", "lol")
) + (*FIRST_LEADS, *LATER_LEADS)  # "after that put it on the desk" is a command
_TAILS = frozenset({"please", "pls", "plz", "robot", "thanks", "mate", "buddy", "now", "then",
                    "too", "though", "again", "anyway", "lol", "haha", "ok", "okay", "btw"})
_WHERE = frozenset({"where", "where's", "wheres"})


def words_of(text: str) -> list[str]:
    """Return a clause's lower-case words with contractions cut ("she's" -> she, 's)."""
    out: list[str] = []
    for token in _TOKEN.findall(text.lower().replace("\u2019", "'")):
        if token in _CONTRACTED:
            out.extend(_CONTRACTED[token])
            continue
        stem, _, suffix = token.partition("'")
        if suffix in ("s", "re", "m", "ll", "ve", "d") and stem and token != "let's":
            out.extend((stem, "'" + suffix))
        else:
            out.append(token)
    return out


def pieces_of(text: str, lexicon: Lexicon) -> tuple[Piece, ...]:
    """Return the clauses of a line with what each does."""
    parts = _CUT.split(text)
    out: list[Piece] = []
    for clause, after in zip(parts[::2], [*parts[1::2], ""], strict=True):
        words = words_of(clause)
        if words:
            out.append(replace(_piece(clause.strip(), words, lexicon), after=after))
        elif out:
            out[-1] = replace(out[-1], after=out[-1].after + clause + after)
    return _joined(out, lexicon)


def _joined(pieces: list[Piece], lexicon: Lexicon) -> tuple[Piece, ...]:
    """ "James and Mary are tired": the names before "and" are the statement's subject;
    "it's me, Jamie": a name alone after a remark is said to or of whom it names."""
    out = list(pieces)
    for index in range(len(out) - 2, -1, -1):
        here, after = out[index], out[index + 1]
        if (
            here.shape is Shape.FRAGMENT
            and here.after.strip().lower() == "and"
            and after.shape is Shape.STATEMENT
            and len(words_of(here.text)) <= 3
        ):
            out[index] = replace(here, shape=Shape.STATEMENT)
    for index in range(len(out) - 1):  # "the remote, please": please asks for it
        here, after = out[index], out[index + 1]
        if here.shape is Shape.FRAGMENT and words_of(after.text) in (["please"], ["pls"]) and (
            _a_thing(words_of(here.text), lexicon)
        ):
            out[index] = replace(here, shape=Shape.COMMAND, request=f"I want {here.text}")
    for index, here in enumerate(out):
        after_remark = index > 0 and out[index - 1].shape not in ASKS
        said_of = _only_a_person(here.text, lexicon)
        if here.shape is Shape.FRAGMENT and said_of is not None and (after_remark or said_of):
            out[index] = replace(here, shape=Shape.CHAT)
    return tuple(out)


def _only_a_person(text: str, lexicon: Lexicon) -> bool | None:
    """Return whether a phrase is only who a remark is said of or to: True for "poor
    guy", "lucky you" (chat wherever said), False for a name ("Jamie": chat only after a
    remark, else perhaps an answer), None for anything else."""
    words = words_of(text)
    if 1 < len(words) <= 3 and words[-1] in ("you", "u", "him", "her", "them"):
        return True
    for start in range(min(2, len(words))):
        match = longest_at(words, start, lexicon)
        if match is None or start + match[0] != len(words) or match[1].top != "human":
            continue
        if start == 0:
            return not match[1].is_entity and len(words) > 1
        return not match[1].is_entity and words[0] not in DETERMINERS or None
    return None


def asks_nothing(pieces: tuple[Piece, ...]) -> bool:
    """Return True for a line none of whose clauses asks for an act or names a thing."""
    return bool(pieces) and not any(p.shape in ASKS for p in pieces)


def command_text(text: str, pieces: tuple[Piece, ...]) -> str:
    """Return the line without its remarks ("I think Mary was watching TV, so try the
    lounge": "try the lounge"), wants in the understander's words; the line itself
    when it has neither."""
    if all(p.shape in ASKS and p.request is None for p in pieces):
        return text
    kept, joining = "", ""
    for piece in pieces:
        if piece.shape not in ASKS:
            # "yes and an apple": the "and" stays with what it joins; so does "after
            # that, go to ...": the words that make it more of the task
            if only_going_on(piece.text):
                joining = " ".join(go_on_lead(piece.text))
            elif only_leading_first(piece.text):
                joining = piece.text.strip(" ,;:")  # "before that, bring me a coke"
            elif _JOINING.fullmatch(piece.after):
                joining = piece.after.strip(" ,;:")
            else:
                joining = ""
            continue
        asked = piece.text
        if piece.request is not None:  # "and she'd like a water": "and give her a water"
            lead = " ".join(go_on_lead(piece.text))
            # the sentence's end stays: "where is the remote? bring it" is two sentences
            end = piece.text.rstrip()[-1:] if piece.text.rstrip()[-1:] in ("?", "!", ".") else ""
            asked = f"{lead} {piece.request}".strip() + end
        kept += f"{joining} " * bool(joining) + asked + piece.after
        joining = ""
    return kept.strip(" ,;:")


_JOINING = re.compile(r"\s+(?:and|but)\s+", re.IGNORECASE)


def only_chat(pieces: tuple[Piece, ...]) -> bool:
    """Return True for a line of chat and questions alone, naming nothing that could
    answer a question ("hmm, let me think", "is it raining"; not "any", "she's my sister")."""
    return bool(pieces) and all(
        p.shape in (Shape.CHAT, Shape.QUESTION)
        and not any(w in DETERMINERS or w in _ANSWERING for w in words_of(p.text))
        for p in pieces
    )


_ANSWERING = frozenset({"either", "whichever", "any", "anything", "whatever", "both", "none",
                        "neither", "nobody", "someone", "it", "that", "this"})


def telling(pieces: tuple[Piece, ...]) -> tuple[Piece, ...]:
    """Return the statements and questions: what they name is a referent ("James looks
    tired": him); chat names none ("poor guy" is no one to refer to)."""
    return tuple(p for p in pieces if p.shape in (Shape.STATEMENT, Shape.QUESTION))


def remarks_in(pieces: tuple[Piece, ...]) -> tuple[Piece, ...]:
    """Return the clauses that ask nothing (their names are still referents)."""
    return tuple(p for p in pieces if p.shape not in ASKS)


def _piece(text: str, words: list[str], lexicon: Lexicon) -> Piece:
    if " ".join(words).strip() in CHAT_PHRASES:  # "no hurry" before "no" is taken off
        return Piece(text, Shape.CHAT)
    core = _without_leads(words)
    if announces_tasks(core):  # "I need two things done": the commands come next
        return Piece(text, Shape.CHAT)
    if before_step(text) is not None or reassigns(text):
        return Piece(text, Shape.COMMAND)  # "before coming back put ...", "the apple goes to Alex"
    request = request_of(core, lexicon) or _where_asked(core)
    if request is not None:
        return Piece(text, Shape.COMMAND, request)
    shape = shape_of(core, lexicon)
    if shape is Shape.FRAGMENT and words[-1] in ("please", "pls", "plz") and _a_thing(
        core, lexicon
    ):
        return Piece(text, Shape.COMMAND, f"I want {' '.join(core)}")  # "the remote please"
    return Piece(text, shape)


def _a_thing(words: list[str], lexicon: Lexicon) -> bool:
    """Return True for a phrase that is one thing the robot knows ("the red cup")."""
    index = 0
    while index < len(words) and words[index] in DETERMINERS:
        index += 1
    match = longest_at(words, index, lexicon) if index < len(words) else None
    return match is not None and match[1].top == "object" and index + match[0] == len(words)


def _without_leads(words: list[str]) -> list[str]:
    changed = True
    while changed and words:
        changed = False
        done = done_lead(tuple(words))  # "once you've done that, ..."
        if done and len(words) > len(done):
            words, changed = words[len(done):], True
            continue
        for lead in _LEADS:
            if tuple(words[: len(lead)]) == lead and len(words) > len(lead):
                words, changed = words[len(lead):], True
                break
    while len(words) > 1 and words[-1] in _TAILS:
        words = words[:-1]
    if words[-2:] == ["thank", "you"] and len(words) > 2:
        words = words[:-2]
    return words


def shape_of(words: list[str], lexicon: Lexicon) -> Shape:
    """Return what a clause does (its words as ``words_of`` gives them, lead-ins off)."""
    if not words:
        return Shape.CHAT
    if " ".join(words) in CHAT_PHRASES or _left_alone(words):
        return Shape.CHAT
    first = words[0]
    if _WHERE & set(words):
        return _where(words)
    if first in MODALS_OF_REQUEST and words[1:2] in (["you"], ["u"]):
        verb = next((w for w in words[2:] if w not in SOFT), "")
        asked_of_it = verb in ABOUT_YOURSELF and verb_action(verb) is None
        return Shape.QUESTION if asked_of_it else Shape.COMMAND
    if first in ("can", "could", "may") and words[1:2] in (["i"], ["we"]):
        return Shape.COMMAND  # "could I get some water"
    if first in ("let's", "lets") or words[:2] == ["let", "us"]:
        return Shape.COMMAND
    if words[:2] == ["let", "me"]:
        return Shape.CHAT  # "let me think"
    if first == "not" and not any(verb_action(w) for w in words):
        return Shape.CHAT  # "not bad", "(the book is on the desk,) not the bookshelf"
    if first in ("don't", "dont", "do") and len(words) > 1 and words[1] not in SUBJECT_PRONOUNS:
        return Shape.CHAT if words[-1] in ("worry", "mind") else Shape.COMMAND
    if verb_action(first) is not None:
        return Shape.COMMAND
    if is_need(words) or wants(words, lexicon):
        return Shape.COMMAND
    if first in QUESTION_WORDS or first in AUXILIARIES and len(words) > 1:
        return Shape.QUESTION
    if asks_you_to(words):
        return Shape.COMMAND  # "it would be great if you could bring me an apple"
    if imperative(words, lexicon):  # before a statement: "switch the lights off"
        return Shape.COMMAND
    if subject_and_verb(words, lexicon):
        return statement_or_command(words)
    if subjectless(first, lexicon) or all(said_for_itself(w) for w in words):
        return Shape.CHAT
    if "one" not in words and "ones" not in words and all(
        w in DETERMINERS or w in PREPOSITIONS or w in SUBJECT_PRONOUNS or said_for_itself(w)
        for w in words
    ):
        return Shape.CHAT  # "my bad", "(sorry) about that"
    return Shape.FRAGMENT




_ASKING_WHERE = tuple(
    tuple(p.split())
    for p in ("do you know", "you know", "can you tell me", "could you tell me",
              "any idea", "have you any idea", "do you have any idea", "tell me",
              "i wonder", "i'm wondering", "i was wondering")
)


def _where_asked(words: list[str]) -> str | None:
    """ "do you know where the remote is" -> "where is the remote": the where-question
    the understander reads as a find, without the words that ask it."""
    for lead in _ASKING_WHERE:
        size = len(lead)
        if tuple(words[:size]) == lead and words[size:size + 1] == ["where"]:
            rest = words[size + 1:]
            if len(rest) >= 2 and rest[-1] in ("is", "are", "went", "'s"):
                return "where is " + " ".join(rest[:-1])
            return "where " + " ".join(rest)
    return None


def _left_alone(words: list[str]) -> bool:
    """ "leave the bowl where it is", "leave it alone": nothing to do with it."""
    said = " ".join(words)
    if said.endswith(("stays where it is", "stay where they are", "stays put", "stay put",
                      "stays there", "stays here", "can stay where it is", "stays as it is")):
        return True  # "Mary's stays where it is": that one is not part of the task
    return words[0] in ("leave", "let") and said.endswith(
        ("where it is", "where they are", "alone", "be", "where it was")
    )


def _where(words: list[str]) -> Shape:
    """ "where's Mary" asks to find her; "where are you" asks the robot about itself."""
    at = next(i for i, w in enumerate(words) if w in _WHERE)
    after = [w for w in words[at + 1:] if w not in AUXILIARIES]
    return Shape.QUESTION if after[:1] in (["you"], ["we"], ["u"]) else Shape.COMMAND


def statement_or_command(words: list[str]) -> Shape:
    """ "you should go to the kitchen" tells the robot to; "you're doing great" does not."""
    if words[0] in ("you", "u") and verb_action(words[1]) is not None:
        return Shape.COMMAND  # "you bring one orange for me"
    if words[0] in ("you", "u") and len(words) > 2:
        modal = words[1] in ("can", "could", "should", "must", "'ll", "will", "may", "might")
        verb = next((w for w in words[2:] if w not in SOFT), "")
        if modal and verb_action(verb) is not None:
            return Shape.COMMAND
        if words[1:3] in (["need", "to"], ["have", "to"], ["got", "to"]):
            return Shape.COMMAND
    return Shape.STATEMENT
