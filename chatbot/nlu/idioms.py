"""Set phrases the parser was never shown, put in words it reads well before parsing.

The shipped models learnt from EWT and generated commands, where "something" is rare:
"bring me something to drink" came out with "something" as a verb. Each idiom here
says the same thing in a phrase the models parse right ("bring me a drink").
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from types import MappingProxyType

from chatbot.nlu.dislocation import with_topic_in_place
from chatbot.nlu.fillers import without_fillers
from chatbot.nlu.run_ons import with_commands_parted
from kb.lexicon_words import NEED_WORDS, VERBS, WISHING_MODALS, WISHING_STATES, WISHING_VERBS

# Verbs of moving quickly that say "go" before a word of motion ("swing by", "pop over").
_QUICK_MOVES = "swing|stop|drop|pop|nip|hop|duck|run|dash|zip|scoot|hurry|rush|race|zoom|wander"

# A word that is no preposition (lookahead): "a cup *on* each table" is not "a cup each".
_NOT_CASE = r"(?!(?:on|in|to|at|for|from|by|with|into|onto|of|near|under)\b)"

_NEEDS = "|".join(NEED_WORDS)

# "something", as chat spells it too ("sumthing", "somethin", "smth")
_SOMETHING = r"(?:(?:some|any|sum|ne)th(?:ing|in)|smth|sth)"

# What follows a verb of wishing for a thing (lookahead): "could use *an* apple".
_BEFORE_A_THING = r"(?=\s+(?:a|an|some|the|another|one|two|three|\d+|my|his|her|their|our)\b)"

# Who wishes, and the wishes the models read as other verbs ("Mary fancies a beer", "I'm
# dying for a coke"); "want" and "need" they read right. The table is kb's, shared with
# the dialogue's reader of clause shapes.
_WISHER = r"I|we|you|he|she|they|(?-i:[A-Z][a-z]+)"
_WISHING_VERBS = "|".join(
    r"\s+".join(phrase.split())
    for verb, third_person in WISHING_VERBS.items() if verb not in ("want", "need")
    for phrase in (verb, third_person)
)
# "I'd kill for", "could murder", read as those verbs; not "I'll take", which also takes
# things places, nor "'d like / love / prefer", which the models read right
_WISHING_MODALS = "|".join(
    r"\s+".join(modal.split()) for modal in WISHING_MODALS
    if not any(verb in modal for verb in ("take", "like", "love", "prefer"))
)
_WISHING_STATES = "|".join(r"\s+".join(state.split()) for state in WISHING_STATES)

# Conditions and times said around a request that change nothing about the task.
_SOFTENERS = "|".join((
    r"if\s+(?:it'?s|it\s+is|that'?s|that\s+is)\s+(?:not|n't)\s+too\s+much\s+(?:trouble|bother)",
    r"if\s+it\s+(?:isn'?t|is\s+not)\s+too\s+much\s+(?:trouble|bother)",
    r"if\s+you\s+(?:don'?t|do\s+not)\s+mind",
    r"if\s+you\s+(?:please|would\s+be\s+so\s+kind|will)",
    r"if\s+(?:you\s+)?(?:can|could|would|may|please|possible)",
    r"if\s+you\s+(?:have|get)\s+(?:the\s+)?(?:time|a\s+(?:moment|minute|second|chance))",
    r"(?:when|whenever)\s+you\s+(?:can|get\s+(?:a|the)\s+(?:chance|minute|moment|second|sec)|"
    r"have\s+(?:a\s+)?(?:moment|minute|second|sec|chance|time))",
    r"(?:when|whenever)\s+(?:it'?s|it\s+is)\s+convenient",
    r"at\s+your\s+(?:convenience|leisure|earliest\s+convenience)",
))

_SOFTENING = (
    # a condition or a time that only softens the request, said whole before a comma
    # or at the end ("..., if it's not too much trouble", "when you get a chance, ...");
    # "if you could bring me a coke" is the request itself and stays
    (re.compile(rf"^\s*(?:{_SOFTENERS})\s*,\s*", re.IGNORECASE), ""),
    (re.compile(rf"(?:,\s*|\s+)(?:{_SOFTENERS})\s*(?=[,.!?]|$)", re.IGNORECASE), ""),
    # said first, with no comma, before the request: "when you get a minute could you ..."
    (re.compile(rf"^\s*(?:{_SOFTENERS})\s+(?=(?:could|can|would|will)\s+you\b|please\b|pls\b)",
                re.IGNORECASE), ""),
    # when to do it, which changes nothing of what is done: "after lunch", "tonight"
    (re.compile(r",?\s*\b(?:after|before|at|by|around|for|in\s+time\s+for)\s+(?:lunch|dinner|"
                r"breakfast|tea|supper|brunch|work|school|noon|midnight|bedtime|teatime)"
                r"(?:\s+time)?\b,?", re.IGNORECASE), ""),
    (re.compile(r",?\s*\b(?:later\s+on|tonight|this\s+(?:morning|afternoon|evening)|"
                r"tomorrow(?:\s+morning)?|in\s+(?:a\s+(?:bit|minute|moment|while|sec|second|mo)|"
                r"\w+\s+minutes?|an?\s+hour))\b(?=\s*(?:[,.!?]|$))", re.IGNORECASE), ""),
    # how to carry things one gripper carries one at a time anyway, and when to keep
    # them ("for later"): nothing to act on
    (re.compile(r",?\s*\b(?:one|two|three)\s+(?:at\s+a\s+time|by\s+one|after\s+(?:another|the"
                r"\s+other))(?:\s+(?:is|'s)\s+(?:fine|ok|okay|good|alright)|\s+will\s+do)?\b",
                re.IGNORECASE), ""),
    (re.compile(r",?\s*\bfor\s+(?:later(?:\s+on)?|now|tonight|tomorrow|the\s+moment)\b",
                re.IGNORECASE), ""),
    # where the robot will be anyway when it does this: "take him a pepsi while you're
    # there", "grab me an apple on your way back", "since you're in there"
    (re.compile(r",?\s*\b(?:while|since|when|as|if|now\s+that)\s+you(?:'re|\s+are|re)\s+"
                r"(?:(?:in|over|up|down|out|back)\s+)?(?:there|at\s+it|passing(?:\s+(?:by\s+)?the"
                r"\s+[a-z]+(?:\s+room)?)?|that\s+way|going\s+(?:that\s+way|there|past))\b,?",
                re.IGNORECASE), ""),
    (re.compile(r",?\s*\b(?:on|along)\s+(?:your|the)\s+way(?:\s+(?:back|there|past|over))?\b"
                r"(?=\s*(?:[,.!?]|$))", re.IGNORECASE), ""),
    (re.compile(r",?\s*\bwhen\s+you\s+get\s+(?:there|back)\b", re.IGNORECASE), ""),
)
"""Softeners and manners of carrying that ask nothing (also read off a dialogue's turns,
chatbot/dialogue_acts/rephrase.py)."""

_IDIOMS = (
    # "go meet James", "come see me": a verb straight after "go" is read as a name by
    # the parser ("Who is meet?"); "go and meet James" it reads as two verbs
    (re.compile(r"\b(go|come)\s+(?=(?:meet|visit|see|check on|fetch|get|grab|find|bring|take|"
                r"put|pick up|look for|help)\b)", re.IGNORECASE), r"\1 and "),
    # coming with a thing is bringing it: "come here with some water", "come back with a
    # coke" ("come with me" is following, no thing: a pronoun stays as it was)
    (re.compile(r"\bcome\s+(?:back\s+|over\s+)?(?:here\s+)?with\s+(?!(?:me|us|him|her|them)\b)",
                re.IGNORECASE), "bring me "),
    # what a person lost is to be found: "I lost my phone", "I've lost the remote"
    (re.compile(r"\b(?:i|we)(?:'ve|\s+have)?\s+(?:lost|misplaced|mislaid)\s+(?=(?:my|our|the|a|an)\b)",
                re.IGNORECASE), "find "),
    # leaving a thing with someone is handing it over: "drop the coke off with Mary"
    (re.compile(r"\b(?:drop|leave)\s+(it|them|(?:the|a|an|my|his|her|that|this)\s+[a-z]+)\s+off\s+"
                r"with\b", re.IGNORECASE), r"give \1 to"),
    (re.compile(r"\bdrop\s+off\s+((?:the|a|an|my|his|her|that|this)\s+[a-z]+)\s+with\b",
                re.IGNORECASE), r"give \1 to"),
    # why the person asks, a clause that asks nothing more: "go next to the sofa so I can
    # find you", "bring the cup so that I can drink"
    (re.compile(r",?\s+so\s+(?:that\s+)?(?:i|we|you|he|she|they)\s+(?:can|could|may|might|'ll|will)\b"
                r"[^.!?;]*", re.IGNORECASE), ""),
    # a thing picked out by where it is: "the book that's on the desk" is the book from
    # the desk (read as a place to put it, it clashed with where it goes)
    (re.compile(r"\b(?:that|which)(?:'s|\s+is|\s+are|'re|\s+was)\s+(?:sitting\s+|lying\s+)?"
                r"(?:on|in)\s+(?=(?:the|my|his|her)\s)", re.IGNORECASE), "from "),
    # "bring me the keys first then the mug": the order said with no comma before "then"
    (re.compile(r"(?<=\w)\s+first\s+then\s+", re.IGNORECASE), " first, then "),
    # moving a thing somewhere is taking it there: the models read "move the red book to
    # the desk and the blue one to the nightstand" as one book both red and blue
    (re.compile(r"\bmove\s+(?=(?:the|a|an|my|his|her|their|our|your|that|this|both|those|"
                r"these|one|two|three)\s+(?!way\b)\w+[^.!?]*?\b(?:to|into|onto|on|in)\s+the\b)",
                re.IGNORECASE), "take "),
    # "an orange for each of us - me, Mary and Alex": the list says who each is
    (re.compile(r"\b(for|to)\s+(?:each|every\s*one|all)\s+of\s+(?:us|them|you)\s*[:,\u2013\u2014-]+\s*",
                re.IGNORECASE), r"\1 "),
    # "she's gone and left her book": the act itself ("she's left her book")
    (re.compile(r"\b(has|have|'s|'ve)\s+(?:gone|been)\s+and\s+(?=\w+ed\b|left\b|lost\b|put\b|"
                r"taken\b|eaten\b|drunk\b|broken\b|forgotten\b)", re.IGNORECASE), r"\1 "),
    # "the apples, all three of them": the count said after the things, put before them
    (re.compile(r"\bthe\s+([a-z]+s)\b(?P<rest>[^,.!?]*),\s*(?:all\s+)?(?P<n>two|three|four|five|six)"
                r"\s+of\s+them\b", re.IGNORECASE), r"the \g<n> \1\g<rest>"),
    # "the usual" names what only the person knows: asked about as "something" is
    (re.compile(r"\b(?:the|my|his|her|their)\s+usual\b(?!\s+(?:place|spot|one|cup|mug|glass))",
                re.IGNORECASE), "something"),
    # "to whoever is in the living room": someone there, asked about unless the robot
    # knows who (the dialogue names the one person it knows there first)
    (re.compile(r"\b(to|for)\s+whoever(?:'s|\s+is)\s+(?=(?:in|at)\s+the\b)", re.IGNORECASE),
     r"\1 someone "),
    # "find out where James is": find him
    (re.compile(r"\bfind\s+out\s+where\s+(.+?)\s+(?:is|are|went|has\s+gone)\b", re.IGNORECASE),
     r"find \1"),
    # "no wait, ...", "oh wait": a word of correction, not the robot told to wait
    (re.compile(r"\b(no|oh|hmm|sorry|actually|erm|um)[\s,]+wait\b[\s,]*", re.IGNORECASE),
     r"\1, "),
    # chat spellings of small words: "bring da remote 2 me", "get sth 4 mary"
    (re.compile(r"\b2\s+(?=me\b|us\b|him\b|her\b|them\b|the\b|(?-i:[A-Z]))", re.IGNORECASE),
     "to "),
    (re.compile(r"\b4\s+(?=me\b|us\b|him\b|her\b|them\b|(?-i:[A-Z]))", re.IGNORECASE), "for "),
    (re.compile(r"\bda\b(?=\s+[a-z])", re.IGNORECASE), "the"),
    # throwing a thing to someone is handing it: "chuck me an apple", "toss Mary the remote"
    (re.compile(r"\b(?:chuck|toss|throw|bung|sling|lob)\s+(me|us|him|her|them|(?-i:[A-Z][a-z]+))"
                r"\s+(?=(?:a|an|the|my|his|her|some|that|this|one|two|three)\b)", re.IGNORECASE),
     r"give \1 "),
    # putting in order is putting: "tidy the book onto the shelf", "tidy away the cups"
    (re.compile(r"\btidy(?:\s+up)?(?:\s+away)?\s+(?=.+?\b(?:onto|into|on|in|away)\b)",
                re.IGNORECASE), "put "),
    # what a thing must not be, said of a kind: "a drink that isn't beer" is a drink
    (re.compile(r"\s+(?:that|which)\s+(?:isn't|is\s+not|isnt|aren't|are\s+not)\s+(?:a\s+|an\s+)?"
                r"[a-z]+(?=\s*(?:[,.!?]|$|\s+(?:to|for|please)\b))", re.IGNORECASE), ""),
    # the robot called by name as a sentence of its own: "robot. water. now."
    (re.compile(r"^\s*(?:(?:hey|hi|ok|okay|oi|yo)\s+)?robot\s*[.!:]+\s+", re.IGNORECASE), ""),
    (re.compile(rf"\b{_SOMETHING}\s+to\s+drink\b", re.IGNORECASE), "a drink"),
    (re.compile(rf"\b{_SOMETHING}\s+to\s+eat\b", re.IGNORECASE), "some food"),
    (re.compile(rf"\b{_SOMETHING}\s+to\s+read\b", re.IGNORECASE), "a book"),
    # "Sarah's in the kitchen": the "'s" of "is", not of an owner, before a place
    (re.compile(r"\b((?-i:[A-Z][a-z]+))'s\s+(?=(?:in|on|at|by|near|next|upstairs|downstairs|"
                r"outside|inside|sitting|standing|lying|waiting)\b)", re.IGNORECASE), r"\1 is "),
    # "Mary's thirsty": the "'s" of "is" before a need
    (re.compile(rf"\b((?-i:[A-Z][a-z]+))'s\s+(?=(?:so\s+|very\s+|really\s+)?(?:{_NEEDS})\b)",
                re.IGNORECASE), r"\1 is "),
    # a wish someone said, told on: "Alex says he wants a coke"
    (re.compile(r"\b((?-i:[A-Z][a-z]+))\s+(?:says|said|told\s+me|mentioned)\s+(?:that\s+)?"
                r"(?:he|she|they)(?=\s+(?:wants|needs|would\s+like|'d\s+like)\b)", re.IGNORECASE),
     r"\1"),
    # where a thing should be: "my cup should go back to the cupboard" is a put
    (re.compile(r"^\s*(?P<thing>(?:the|my|your|his|her|our|their|this|that)\s+[a-z]+(?:\s+[a-z]+)?)"
                r"\s+(?:should|needs\s+to|has\s+to|must)\s+go\s+(?:back\s+)?(?:to|on|onto|in|into)\s+"
                r"(?P<place>(?:the|my|your|his|her)\s+.+?)\s*[.!]?\s*$", re.IGNORECASE),
     r"put \g<thing> on \g<place>"),
    # a task said of nobody in particular is the robot's: "someone should take the pepsi"
    (re.compile(r"^\s*(?:someone|somebody)\s+(?:should|needs\s+to|has\s+to|must|ought\s+to|"
                r"could)\s+", re.IGNORECASE), ""),
    # a word of afterthought closing a sentence: "the red book is Alex's actually."
    (re.compile(r",?\s+(?:actually|though|anyway)(?=\s*[.!?]|\s*$)", re.IGNORECASE), ""),
    # whose a thing is, said with "belongs to": "the red book belongs to Alex" is Alex's
    (re.compile(r"\b(belongs|belong)\s+to\s+((?-i:[A-Z][a-z]+))\b", re.IGNORECASE), r"is \2's"),
    (re.compile(r"\b(belongs|belong)\s+to\s+(me|us)\b", re.IGNORECASE), "is mine"),
    # where a thing belongs, then "take it there": the thing taken to where it belongs
    (re.compile(r"^(?P<thing>.+?)\s+(?:belongs|belong|goes|go)\s+(?P<at>(?:in|on|into|onto)\s+"
                r"the\s+[a-z]+(?:\s+[a-z]+)?)\s*[,;.]\s*(?:so\s+)?(?:please\s+)?(?:take|put|bring|"
                r"move)\s+(?:it|them)\s+(?:there|back(?:\s+there)?)(?:\s+please)?\s*[.!]?\s*$",
                re.IGNORECASE), r"put \g<thing> \g<at>"),
    # the first of several steps said at length: "before anything else, find James"
    (re.compile(r"\b(?:before\s+anything\s+else|first\s+of\s+all|first\s+things\s+first|"
                r"to\s+(?:start|begin)\s+with)\b", re.IGNORECASE), "first"),
    # meeting a person in words the models were never shown (RoboCup@Home GPSR's "meet",
    # "join"): "meet", which they read as a verb before a name, says the same
    (re.compile(r"\bkeep\s+((?:\w+\s+)?\w+)\s+company\b", re.IGNORECASE), r"meet \1"),
    (re.compile(r"\b(?:track|hunt)\s+down\b", re.IGNORECASE), "find"),
    (re.compile(r"\b(?:track|hunt)\s+(\w+)\s+down\b", re.IGNORECASE), r"find \1"),
    (re.compile(r"\bjoin\b", re.IGNORECASE), "meet"),
    # moving in words the models read as other verbs ("make your way to the kitchen")
    (re.compile(r"\bmake\s+(?:your|its)\s+way\b", re.IGNORECASE), "go"),
    # a quick visit: "swing by the kitchen", "pop over to the study", "nip into the
    # bedroom"; only right before the word of motion, as "pop the apple on the counter"
    # puts it there
    # a thing sent quickly: "pop a cup over to Alex", "run this up to James", "whip the
    # remote across to me": bring it (the quick verb before the thing, not a visit)
    (re.compile(rf"\b(?:{_QUICK_MOVES}|whip|shoot|send)\s+(?!(?:over|by|past|round|around|into"
                r"|across|down|up|back|to|in|off)\b)((?:[\w']+\s+){1,4}?)(?:over|across|round"
                r"|along|down|up)\s+to\b", re.IGNORECASE), r"bring \1to"),
    (re.compile(rf"\b(?:{_QUICK_MOVES})\s+(?:by|past|round|around)\b", re.IGNORECASE), "go to"),
    (re.compile(rf"\b(?:{_QUICK_MOVES})(?=\s+(?:over|into|in\s+to|across|down|up|back|to)\b)",
                re.IGNORECASE), "go"),
    # "go stand by the fridge", read with "stand" a thing: where to wait
    # and "go wait at the table", read with "go wait" one unknown verb: with its "and"
    (re.compile(r"\b(go(?:\s+over)?)(?:\s+and)?\s+(?:stand|hang\s+around|hang\s+out|wait|stay)\b",
                re.IGNORECASE), r"\1 and wait"),
    # "come (and) stand next to me": coming is being there already
    (re.compile(r"\bcome(?:\s+over)?(?:\s+and)?\s+(?:stand|wait|stay|hang\s+around)\b",
                re.IGNORECASE), "come"),
    (re.compile(r"\bcome\s+over\s+(?=(?:by|to|near|next|beside|here)\b)", re.IGNORECASE),
     "come "),
    (re.compile(r"\b(?:stop|drop|pop)\s+(?:off|in)\s+(?=(?:at|in)\b)", re.IGNORECASE), "go "),
    # "drop off the coke at the sofa", "drop the coke off on the sofa": put there
    (re.compile(r"\bdrop\s+off\s+(?=(?:a|an|the|some|my|your|his|her|this|that|these|those"
                r"|\d+|two|three|four)\b)", re.IGNORECASE), "drop "),
    (re.compile(r"\bdrop\s+((?:\w+\s+){1,3}?)off\s+(?=(?:at|on|in|onto|into|by|near)\b)",
                re.IGNORECASE), r"drop \1"),
    # a courtesy word closing a sentence is read as the noun before it ("the remote plz"
    # with "remote" a compound of "plz"); after a comma it is read apart
    # ("..., if you please" is a softener whole)
    (re.compile(r"(?<=\w)(?<!\bif you)\s+(please|pls|plz|thanks|thx|ty|cheers|thank you)"
                r"(?=\s*(?:[.!?]|$))",
                re.IGNORECASE), r", \1"),
    (re.compile(r"\bgimme\b", re.IGNORECASE), "give me"),
    # a request put as a question of whether the robot is able: "are you able to bring
    # me a coke?", "any chance you could grab me an apple?", "do you think you could ..."
    (re.compile(r"^\s*(?:(?:are|would|will)\s+you\s+(?:be\s+)?able\s+to|(?:is\s+there\s+)?any\s+"
                r"chance\s+(?:you\s+(?:could|can|would)|of\s+you)|do\s+you\s+think\s+you\s+"
                r"(?:could|can|would))\s+", re.IGNORECASE), "could you "),
    # "would you mind fetching Alex's cup": the verb of the request in its -ing form
    (re.compile(r"\b(?:would|do|could)\s+you\s+mind\s+(\w+ing)\b", re.IGNORECASE),
     lambda m: f"please {_base_form(m.group(1))}"),
    # looking in on someone is going to see them: "check on Mary", "look in on James"
    (re.compile(r"\b(?:check\s+(?:up\s+)?on|look\s+in\s+on|see\s+how)\b(?=\s+(?-i:[A-Z])|\s+(?:him|her))",
                re.IGNORECASE), "find"),
    # going somewhere in other words: "park yourself next to the nightstand", "position
    # yourself by the sofa", "get yourself over to the kitchen"
    (re.compile(r"\b(?:park|position|place|plant|station|get)\s+yourself\b(?:\s+over)?",
                re.IGNORECASE), "go"),
    # "have a look in the dining room for an orange", "take a look around the kitchen for"
    (re.compile(r"\b(?:have|take)\s+a\s+(?:quick\s+|good\s+|little\s+)?(?:look|peek|peep|"
                r"gander|search|poke|nose|rummage|scout|hunt|dig)(?:\s+(?:around|about|round))?\b",
                re.IGNORECASE), "look"),
    (re.compile(r"\b(?:poke|nose|rummage|root|scout|dig)\s+(?:around|about|round|through)\b",
                re.IGNORECASE), "look in"),
    # "collect three cups from wherever they are": where to look is left to the robot
    (re.compile(r",?\s*\b(?:from\s+)?wherever\s+(?:they|it|he|she|you\s+(?:find|see))"
                r"(?:\s+(?:are|is|might\s+be|may\s+be|could\s+be|happen\s+to\s+be|them|it))?\b",
                re.IGNORECASE), ""),
    # "search the house for James", "check the whole flat for my keys": the house is
    # where the robot looks anyway
    (re.compile(r"\b(search|check|scour|comb|go\s+through|look\s+around|look\s+round)\s+"
                r"the\s+(?:whole\s+|entire\s+)?(?:house|flat|home|apartment|place)\s+for\b",
                re.IGNORECASE), "search for"),
    # everywhere / all over the house: where to look is left to the robot
    (re.compile(r"\s+(?:everywhere|all\s+over(?:\s+the\s+(?:house|place|flat|home))?|"
                r"around\s+the\s+(?:house|flat|home)|high\s+and\s+low)(?=\s*(?:[,.!?]|$))",
                re.IGNORECASE), ""),
    # sizes as compounds: "the medium-sized bowl", "a large-ish cup"
    (re.compile(r"\b(small|medium|big|large|little)(?:-|\s)(?:sized|size|ish)\b", re.IGNORECASE),
     r"\1"),
    (re.compile(r"\bhalf\s+a\s+dozen\b", re.IGNORECASE), "six"),
    # checking whether a thing or a person is there is looking for them: "look if there
    # is a cup", "see if there are any apples on the counter", "check if Mary is in the
    # bedroom"
    # asking where a thing went is asking where it is: "where'd the charger go", "where
    # has my phone got to", "where did I leave my keys" (the models read "go" as the task)
    (re.compile(r"\bwhere(?:'d|\s+did|'s|\s+has|\s+have|'ve)\s+(.+?)\s+(?:go|gone|got\s+to|"
                r"gotten\s+to|get\s+to|disappear(?:ed)?(?:\s+to)?|vanish(?:ed)?(?:\s+to)?)"
                r"(?=[?.!]*\s*$)", re.IGNORECASE), r"where is \1"),
    (re.compile(r"\bwhere\s+(?:did|have|'ve)\s+(?:I|we)\s+(?:leave|left|put|drop|dropped)\s+"
                r"(.+?)(?=[?.!]*\s*$)", re.IGNORECASE), r"where is \1"),
    # a need seen rather than said: "Alex looks thirsty", "the kids seem hungry", "I
    # feel peckish": the same need as "Alex is thirsty" (verbless.py meets it)
    (re.compile(rf"\b(?P<who>I|we|you|he|she|they|(?-i:[A-Z][a-z]+)|the\s+\w+)\s+"
                r"(?:looks?|seems?|appears?|sounds?|feels?|(?:is|are|'s|'re)\s+getting|"
                r"(?:must|might|may)\s+be|(?:is|are)\s+looking)\s+(?:(?:a\s+bit|a\s+little|"
                rf"really|very|so|quite|pretty|rather|kind\s+of|kinda)\s+)?(?=(?:{_NEEDS})\b)",
                re.IGNORECASE), lambda m: f"{m['who']} {_copula(m['who'])} "),
    # trying is doing: "see if you can find a bowl", "try to find Mary", "try and get
    # the remote" (the models read "see" or "try" as the task)
    (re.compile(r"\b(?:see|check)\s+(?:if|whether)\s+you\s+(?:can|could)\s+(?=[a-z]+\b)",
                re.IGNORECASE), ""),
    (re.compile(r"\btry\s+(?:to|and)\s+(?=[a-z]+\b)", re.IGNORECASE), ""),
    (re.compile(r"\b(?:look|see|check|find\s+out)(?:\s+and\s+see)?\s+(?:if|whether)\s+"
                r"there(?:'s|\s+is|\s+are)\s+(?:(an?|some|any)\s+)?", re.IGNORECASE),
     lambda m: f"look for {m.group(1) or 'a'} "),
    (re.compile(r"\b(?:look|see|check|find\s+out)(?:\s+and\s+see)?\s+(?:if|whether)\s+"
                r"((?-i:[A-Z][a-z]+))(?:'s|\s+is)\s+(?=(?:in|on|at|by|near|next)\b)",
                re.IGNORECASE), r"look for \1 "),
    # "give Mary and James a coke each": a thing to several people is one for each
    # already; the models read "coke each" as one noun
    (re.compile(rf"\b((?:a|an|one|two|three|four|\d+)\s+(?:{_NOT_CASE}\w+\s+)?{_NOT_CASE}\w+)"
                r"\s+each\b(?!\s+(?:of|other))", re.IGNORECASE), r"\1"),
    # keeping a thing in hand: "hold on to it", "hang on to the cup", "keep it in your
    # hand": hold it (the models read "on to" as a place to put it)
    (re.compile(r"\b(?:hold|hang)\s+on(?:\s+to|to)\b", re.IGNORECASE), "hold"),
    (re.compile(r"\bkeep\s+(it|them|(?:the|a|an|that|this)\s+\w+)\s+(?:in\s+(?:your|one)\s+"
                r"(?:hand|hands|gripper|grip)|with\s+you)(?:\s+(?:till|until)\s+I\s+say(?:\s+so)?)?",
                re.IGNORECASE), r"hold \1"),
    # a way of going to someone that names no place of its own: "take it over to Mary",
    # "carry the bowl through to the dining room", "run it across to James"
    (re.compile(r"\b(?:over|through|across|round|around|along|down|up)\s+(?=to\b)",
                re.IGNORECASE), ""),
    # order in words the models read as a noun phrase ("after that give Mary a coke" made
    # "give" a noun): "then" says the same (chatbot/nlu/sequence.py)
    (re.compile(r"\bafter\s+(?:that|this|both(?:\s+of\s+(?:them|those))?|all\s+that|those|"
                r"everything)\b", re.IGNORECASE), "then"),
    # a tag question closing a request ("fetch me the remote, would you?"): the models
    # read its "you" as the thing to fetch
    (re.compile(r",?\s*\b(?:would|will|could|can|won't|wouldn't)\s+you(?:\s+please)?\s*"
                r"(?=[?.!]*\s*$)", re.IGNORECASE), ""),
    (re.compile(r"\b(?:once|when)\s+(?:you(?:'re|\s+are)\s+(?:done|finished)"
                r"|you(?:'ve|\s+have)\s+(?:done|finished)\s+(?:that|this|it)"
                r"|(?:that|this|it)(?:'s|\s+is)\s+(?:done|finished))(?:\s+with\s+(?:that|this|it))?",
                re.IGNORECASE), "then"),
    # courtesy that asks nothing: "would you be so kind as to", "be a dear and"; the
    # models read "kind" and "dear" as things to act on
    (re.compile(r"\b(?:(?:would|could|will|can)\s+you\s+)?be\s+(?:so\s+(?:kind|good|nice)"
                r"\s+as|(?:kind|good|nice)\s+enough)\s+(?:as\s+)?to\b", re.IGNORECASE), "please"),
    (re.compile(r"\bbe\s+(?:a|an)\s+(?:dear|love|darling|sweetheart|angel|star|doll|pal)"
                r"\s+and\b", re.IGNORECASE), "please"),
    # reminders and greetings around a request: "don't forget to", "remember to",
    # "make sure to", "what's up", "you're the best"
    (re.compile(r"\b(?:(?:don't|do\s+not)\s+forget|remember|make\s+sure)\s+to\b",
                re.IGNORECASE), "please"),
    (re.compile(r"\b(?:what's\s+up|how\s+are\s+you(?:\s+doing)?|how's\s+it\s+going|you're\s+"
                r"(?:the\s+best|a\s+star|awesome|amazing|great|a\s+lifesaver))\s*[,.!?]\s*"
                r"(?=\w)", re.IGNORECASE), ""),
    # a request asked as a negative question ("can't you bring me a beer?", "why don't
    # you find Mary"): no "not" to obey
    (re.compile(r"\b(?:why\s+(?:don't|do\s+not|not)\s+you|how\s+about\s+you)\b",
                re.IGNORECASE), "please"),
    (re.compile(r"\b(?:can't|cannot|couldn't|won't|wouldn't)\s+you\b(?!\s+not\b)",
                re.IGNORECASE), "could you"),
    # "I can't find my keys": what the speaker cannot do is what they ask for
    (re.compile(r"\b(?:I|we)\s+(?:can't|cannot|can\s+not|couldn't)\s+(?=(?:find|locate)\b)",
                re.IGNORECASE), "please "),
    # "I don't want you to go to the kitchen": don't go there
    (re.compile(r"\b(?:I|we)\s+(?:don't|do\s+not)\s+(?:want|need)\s+you\s+to\b",
                re.IGNORECASE), "don't"),
    # "I don't want a coke (, bring me a beer)": a thing not to bring, as "don't bring
    # me a coke" says; before a phrase of a thing only ("I don't want you to go" stays)
    (re.compile(r"\b(?:I|we)\s+(?:don't|do\s+not)\s+(?:want|need)\s+(?=(?:a|an|the|any|this|"
                r"that|these|those|my|\d+|two|three)\b)", re.IGNORECASE), "don't bring me "),
    # wishes in words the models read as other verbs: "James could use an apple", "I
    # could do with a coke", "Mary fancies a beer", "I'm dying for a drink"
    (re.compile(r"\b(?:could|can)\s+(?:really\s+|definitely\s+|sure\s+)?(?:use|do\s+with|go\s+for)\b"
                rf"{_BEFORE_A_THING}", re.IGNORECASE), "would like"),
    (re.compile(rf"(?:\s+|(?<=\w))(?:{_WISHING_MODALS})\b{_BEFORE_A_THING}", re.IGNORECASE),
     " would like"),
    (re.compile(rf"\b({_WISHER})\s+(?:really\s+)?(?:{_WISHING_VERBS})\b{_BEFORE_A_THING}",
                re.IGNORECASE), r"\1 would like"),
    (re.compile(rf"\b({_WISHER})(?:'m|'s|'re|\s+am|\s+is|\s+are)\s+(?:really\s+|so\s+)?"
                rf"(?:{_WISHING_STATES})\b{_BEFORE_A_THING}", re.IGNORECASE), r"\1 would like"),
    (re.compile(r"\b(?:is|are|'s|'re|was|were|has\s+been|have\s+been|'s\s+been|'ve\s+been|"
                r"keeps?|kept)\s+(?:asking|begging|looking|hoping)\s+(?:me\s+|you\s+)?for\b"
                rf"{_BEFORE_A_THING}", re.IGNORECASE), " would like"),
    (re.compile(rf"\b((?-i:[A-Z][a-z]+)|he|she|they)\s+(?:asked|begged)\s+(?:me\s+|you\s+)?for\b"
                rf"{_BEFORE_A_THING}", re.IGNORECASE), r"\1 would like"),
    (re.compile(r"\b((?-i:[A-Z][a-z]+)|he|she|they|we|I)\s+(?:should|must|needs\s+to|has\s+to|"
                rf"have\s+to|ought\s+to)\s+(?:get|have|receive)\b{_BEFORE_A_THING}",
                re.IGNORECASE), r"\1 would like"),
    (re.compile(r"\bit(?:'d|\s+would|'s|\s+is)\s+be\s+(?:nice|great|lovely|good|handy|helpful)\s+"
                r"to\s+have\b", re.IGNORECASE), "I'd like"),
    # "I'd like an orange brought over here": bring me one
    (re.compile(r"\b(?:I'd|I\s+would)\s+(?:like|love)\s+((?:\w+\s+){1,4}?)(?:brought|fetched|"
                r"delivered|carried)(?:\s+(?:over|round|up|in))?(?:\s+(?:here|to\s+me))?\b",
                re.IGNORECASE), r"please bring me \1"),
    (re.compile(r"\b(?:get|take|grab|catch)\s+(?:a\s+)?hold\s+of\b", re.IGNORECASE), "get"),
    # a title before a name: "Mister James", "Mrs. Mary", "auntie Lisa" (the robot knows
    # people by their names)
    (re.compile(r"\b(?:mister|mr|mrs|ms|miss|missus|dr|doctor|sir|madam|master|auntie|aunty|"
                r"aunt|uncle|grandma|grandpa|granny|nana)\.?\s+(?=(?-i:[A-Z][a-z]+)\b)",
                re.IGNORECASE), ""),
    # who is to get what, said of them: "Mary gets the red book", "can Alex have an
    # orange", "James should get a beer" (handing, as "give Mary the red book" says)
    (re.compile(r"(?:^|(?<=[,;.]\s)|(?<=\band\s))((?-i:[A-Z][a-z]+))\s+(?:gets|receives)\b"
                rf"{_BEFORE_A_THING}"), r"give \1"),
    (re.compile(r"\b(?:can|could|may)\s+((?-i:[A-Z][a-z]+))\s+(?:please\s+)?(?:have|get)\b"
                rf"{_BEFORE_A_THING}", re.IGNORECASE), r"please give \1"),
    # "an apple in each hand": two of them, held at once
    (re.compile(r"\b(?:a|an|one)\s+([a-z]+?)(e?s)?\s+in\s+each\s+hand\b", re.IGNORECASE),
     r"two \1s at once"),
    # things carried at once are held together, which one hand cannot ("pick up two cups at
    # the same time", "carry them both at once"): said so, not planned one by one
    (re.compile(r"\b(?:pick\s+up|grab|hold|carry|take)\b(?P<what>(?:\s+(?!(?:me|us|to|for|on|onto|into|in)\b)[\w']+){1,5}?)"
                r"\s+(?:at\s+once|at\s+the\s+same\s+time|simultaneously|in\s+one\s+go|"
                r"(?:one\s+)?in\s+each\s+hand|together)\b", re.IGNORECASE), r"hold\g<what>"),
    # "could I trouble you for a glass of water", "can I bother you for the remote"
    (re.compile(r"\b(?:(?:could|can|may|might)\s+I\s+)?(?:trouble|bother)\s+you\s+for\b",
                re.IGNORECASE), "please bring me"),
    *_SOFTENING,
    # a hedge around where something is ("I think he's in the bedroom") still says where
    # to look first; the models read "think" as the task
    (re.compile(r"\b(?:I|we)(?:\s+(?:do\s+)?(?:think|guess|believe|suppose|reckon|bet|imagine|"
                r"assume|expect|figure)|(?:'m|'re|\s+am|\s+are)\s+(?:pretty\s+|fairly\s+|"
                r"quite\s+)?(?:sure|certain))(?:\s+that)?\s+(?=(?:he|she|they|it|the|a|an|my|your|his|her|"
                r"their|our|I|we|you|(?-i:[A-Z][a-z]+))\b)", re.IGNORECASE), ""),
    (re.compile(r"\b(?:as\s+far\s+as\s+I\s+know|if\s+I\s+(?:remember|recall)(?:\s+"
                r"(?:correctly|right))?|last\s+(?:time\s+)?I\s+(?:saw|checked|looked)),?\s*",
                re.IGNORECASE), ""),
    # "he might be in the bedroom": where to look first, as "he is in the bedroom" says
    (re.compile(r"\b(he|she|it|they)\s+(?:might|may|could|should|must|would)\s+(?:still\s+)?"
                r"be(?=\s+(?:in|on|at|near|by|inside|upstairs|downstairs)\b)", re.IGNORECASE),
     r"\1 is"),
    # "somewhere in the kitchen" says no more than "in the kitchen"
    (re.compile(r"\b(?:somewhere|someplace|anywhere)\s+(?=(?:in|on|at|near|by|around|inside|"
                r"under|behind|next)\b)", re.IGNORECASE), ""),
    # "a beer n a cup": chat shorthand for "and"
    (re.compile(r"(?<=\s)n(?=\s)"), "and"),
    # the tokenizer leaves "pepsi;" one word in "an orange; a pepsi; a bowl"
    (re.compile(r"(?<=\w);"), " ;"),
)


# Contractions typed without their apostrophe, as people chat ("im at my desk", "dont").
# Only those that are no other word: "its", "hell", "well", "were", "shell", "ill", "wed"
# and "id" alone are words too ("id like" is kept apart below).
_CONTRACTIONS: Mapping[str, str] = MappingProxyType({
    "im": "I'm", "ive": "I've", "youre": "you're", "youve": "you've", "youll": "you'll",
    "youd": "you'd", "hes": "he's", "shes": "she's", "theyre": "they're",
    "theyve": "they've", "theyll": "they'll", "weve": "we've", "dont": "don't",
    "doesnt": "doesn't", "didnt": "didn't", "cant": "can't", "couldnt": "couldn't",
    "wouldnt": "wouldn't", "shouldnt": "shouldn't", "wont": "won't", "isnt": "isn't",
    "arent": "aren't", "wasnt": "wasn't", "werent": "weren't", "havent": "haven't",
    "hasnt": "hasn't", "thats": "that's", "whats": "what's", "wheres": "where's",
    "theres": "there's", "mustnt": "mustn't", "neednt": "needn't",
})
_BARE_CONTRACTION = re.compile(rf"\b(?:{'|'.join(_CONTRACTIONS)})\b", re.IGNORECASE)
# "id" is a contraction only before what one would do ("id like a coke", "id love one")
_ID_BEFORE_VERB = re.compile(
    r"\bid(?=\s+(?:like|love|prefer|rather|want|appreciate|be|need|also|really|quite)\b)",
    re.IGNORECASE)


def is_bare_contraction(word: str) -> bool:
    """Return True for a contraction typed without its apostrophe ("youre", "dont")."""
    return word.lower() in _CONTRACTIONS


def _with_apostrophe(match: re.Match[str]) -> str:
    typed = match.group(0)
    plain = _CONTRACTIONS[typed.lower()]
    return plain[0].upper() + plain[1:] if typed[0].isupper() else plain


# A capitalised verb that opens a sentence before a name ("Approach Mary", "Visit Alex")
# is read with the name as one proper noun; in lower case the models read the verb.
_VERB_BEFORE_NAME = re.compile(r"(?:^|(?<=[.!?]\s))([A-Z][a-z]+)(?=\s+[A-Z][a-z])")


def in_plain_words(text: str) -> str:
    """Return ``text`` with each idiom in its plain phrasing."""
    plain = with_commands_parted(with_topic_in_place(without_fillers(text)))
    plain = _BARE_CONTRACTION.sub(_with_apostrophe, plain)
    plain = _ID_BEFORE_VERB.sub("I'd", plain)
    for pattern, phrasing in _IDIOMS:
        plain = pattern.sub(phrasing, plain)
    if not any(ch.isalpha() for ch in plain):
        plain = text  # it was all courtesy ("you're the best"): the parser reads it whole
    return _VERB_BEFORE_NAME.sub(_lower_verb, plain)


def _copula(subject: str) -> str:
    """Return "am", "are" or "is" as ``subject`` takes it ("the kids": are)."""
    word = subject.split()[-1].lower()
    if word == "i":
        return "am"
    plural = word in ("we", "you", "they") or (" " in subject and word.endswith("s"))
    return "are" if plural else "is"


def _base_form(gerund: str) -> str:
    """Return the verb of "fetching", "getting", "taking" (as typed, if none is known)."""
    stem = gerund[:-3]
    for verb in (stem, stem + "e", stem[:-1]):
        if verb.lower() in VERBS:
            return verb
    return gerund


def _lower_verb(match: re.Match[str]) -> str:
    word = match.group(1)
    return word.lower() if word.lower() in VERBS else word


def without_softening(text: str) -> str:
    """Return ``text`` without the softeners and manners of carrying (_SOFTENING)."""
    for pattern, plain in _SOFTENING:
        text = pattern.sub(plain, text)
    return text
