"""Words people type around a request that ask nothing: hesitations ("um", "erm"),
discourse markers at the start ("so", "well", "ok", "right"), calling the robot
("hey robot,"), thanks said ahead ("thank you in advance -") and afterthoughts at the
end ("I guess", "if that's ok").

The models learnt from EWT and generated commands, where such words are rare at the
head of a command: "um, so, could you bring me an apple?" came out with "um" as the
verb, and a word read as nothing is named back as not understood. Taken out before
parsing, the request is read as if typed plainly. Only whole words go, and only where
they cannot be part of the request: a hesitation sound anywhere (it is never a word of a
task), a marker only at the start of a sentence or between commas ("like" in "grab,
like, the remote"; "well" in "put it on the shelf as well" stays).
"""

from __future__ import annotations

import re

# Sounds of hesitation: um, umm, uh, uhh, er, erm, hm, hmm, mm, ah, eh, uhm (any length).
_HESITATION = r"(?:u+h*m+|u+h+|e+r+m*|h+m+|m{2,}|a+h+|e+h+|uhm+|huh)"

# Markers that open a sentence and ask nothing; several may follow each other
# ("ok so basically", "right, well,"). "actually", "no", "wait" and "yes" stay: in a
# conversation they correct, refuse or answer.
_MARKERS = (
    r"so+|ok(?:ay)?|k|alright|all\s+right|yeah|yep|yo|hey(?:\s+there)?|hi|hello|oh|"
    r"(?:right|now|well|okay|ok)\s+then|good\s+(?:morning|afternoon|evening)|morning|"
    r"anyway(?:s)?|basically|now|okey\s+dokey|hey\s+(?:robot|buddy|pal|you)|(?:dear\s+)?robot|"
    r"thanks?\s+in\s+advance|thank\s+you\s+in\s+advance|"
    # apologies for asking: "excuse me, ...", "sorry to bother you, ..."
    r"(?:excuse|pardon)\s+me|sorry\s+to\s+(?:bother|trouble|disturb)\s+you"
)
# Markers that are words of a task too ("look for the keys", "like the red one", "the
# right one"): only with a comma, a dash or dots after them.
_PUNCTUATED_MARKERS = (
    r"well|right|like|listen|look|cool|great|buddy|mate|quick\s+question|"
    r"one\s+(?:more\s+)?thing|here'?s\s+the\s+thing|let\s+(?:me|'?s)\s+(?:think|see)"
)
_PUNCTUATION = r"(?:\s*[,;:\-\u2013\u2014]+|\s*\.{2,}|\s*!+)"
_OPENER = (rf"(?:(?:{_MARKERS}|{_HESITATION})\b{_PUNCTUATION}?\s*"
           rf"|(?:{_PUNCTUATED_MARKERS})\b{_PUNCTUATION}\s*)")

_LEADING = re.compile(rf"^{_OPENER}+", re.IGNORECASE)
# a new sentence inside the text opens the same way ("Thanks. Um, bring me a coke")
_SENTENCE_OPENING = re.compile(rf"(?<=[.!?]\s){_OPENER}+", re.IGNORECASE)
_HESITATION_ANYWHERE = re.compile(
    rf"(?:(?<=\s)|^),?\s*\b{_HESITATION}\b(?:\s*[,.]+)?(?=\s|$)", re.IGNORECASE)
# ", like," and ", you know," between commas
_BETWEEN_COMMAS = re.compile(r",\s*(?:like|you\s+know|I\s+mean|kind\s+of|sort\s+of)\s*,",
                             re.IGNORECASE)
# afterthoughts closing a request: "bring Mary a coke I guess", "..., if that's ok"
_CLOSING = re.compile(
    r"(?:,?\s+|,\s*)(?:I\s+(?:guess|suppose|think)|I\s+reckon|(?:if\s+)?(?:that'?s|that\s+is|"
    r"it'?s|it\s+is)\s+(?:ok(?:ay)?|alright|fine|cool)|thanks?\s+in\s+advance|"
    r"thank\s+you\s+in\s+advance|you\s+know|or\s+something|or\s+whatever|or\s+what|lol|haha+|thx|"
    r"cheers|ta|thanks(?:\s+a\s+lot|\s+so\s+much)?|thank\s+you(?:\s+so\s+much)?|"
    r"(?:dear|love|mate|buddy|pal|sweetie|darling)|(?:there'?s\s+)?no\s+(?:rush|hurry)|"
    r"(?:take\s+)?your\s+time|whenever|(?:real\s+|really\s+)?quick(?:ly)?|asap|"
    r"right\s+(?:away|now)|straight\s+away|when\s+you\s+can|"
    # "when you've got a sec", "whenever you have a minute", "if you get a chance"
    r"(?:when(?:ever)?|if|once)\s+you(?:'ve|\s+have)?\s+(?:got|get|have|find)\s+(?:a\s+)?"
    r"(?:sec|second|minute|moment|mo|min|tick|chance|spare\s+(?:minute|moment|second))|"
    # the choice left open: "a cup, any cup will do", "..., it doesn't matter which"
    r"any(?:\s+(?:one|old))?(?:\s+\w+)?\s+(?:is\s+fine|will\s+do|is\s+ok(?:ay)?|works)|"
    r"(?:it\s+)?(?:doesn'?t|does\s+not)\s+matter(?:\s+which(?:\s+one)?)?|"
    r"whichever(?:\s+one)?(?:\s+you\s+(?:like|want|find))?)"
    r"\s*(?=[.!?]*\s*$)", re.IGNORECASE)


# a last sentence that only eases the request: "Bring me a coke. No rush."
_LAST_SENTENCE = re.compile(
    r"(?<=[.!?])\s+(?:(?:there'?s\s+)?no\s+(?:rush|hurry)|(?:take\s+)?your\s+time|"
    r"thanks?(?:\s+(?:you|so\s+much|a\s+lot|in\s+advance))?|cheers|ta)\s*[.!]*\s*$",
    re.IGNORECASE)


# hedges inside a request asked as a question: "could you maybe bring me an apple",
# "can you possibly find Mary", "would you kindly ..." (the request stays)
_HEDGE = re.compile(
    r"\b((?:could|can|would|will)\s+you)\s+(?:maybe|perhaps|possibly|kindly|just|please)"
    r"(?:\s+(?:maybe|perhaps|possibly|kindly|just|please))*\b", re.IGNORECASE)
# faces typed in chat: ":)", ":-(", ";)", ":D", "<3", "xD"
_EMOTICON = re.compile(
    r"(?<![:;=])(?:[:;=][\-o']?[()\[\]DPp/\\|*]+|(?<!\w)(?:<3+|xD+|XD+))(?=\s|$)")
# well-wishing said as a sentence of its own: "Hope you're well!", "I hope you are having
# a good day.", "Hope all is well :)", "Nice to see you."
_WELL_WISHING = re.compile(
    r"(?:^|(?<=[.!?]\s))(?:I\s+)?hope\s+(?:you(?:'re|\s+are)|you\s+(?:had|have|slept|enjoyed|got)|all(?:'s|\s+is)|"
    r"your\s+(?:day|morning|evening)|it(?:'s|\s+is)|everything(?:'s|\s+is))\b[^.!?,]*"
    r"(?:[.!?,]+\s*|$)|(?:^|(?<=[.!?]\s))(?:nice|good|great)\s+to\s+see\s+you[^.!?,]*"
    r"(?:[.!?,]+\s*|$)", re.IGNORECASE)


def without_fillers(text: str) -> str:
    """Return ``text`` without the words that ask nothing; ``text`` itself where nothing
    would be left ("ok", "thanks in advance" said alone are the whole turn)."""
    plain = _EMOTICON.sub(_end_of_face, text)
    plain = _HESITATION_ANYWHERE.sub(" ", plain)
    plain = _HEDGE.sub(r"\1", plain)
    plain = _BETWEEN_COMMAS.sub(",", plain)
    plain = _LEADING.sub("", plain.strip())
    plain = _SENTENCE_OPENING.sub("", plain)
    plain = _WELL_WISHING.sub("", plain)
    plain = _LEADING.sub("", plain.strip())  # "Hi! Hope you're well. Could you ..."
    plain = _CLOSING.sub("", _LAST_SENTENCE.sub("", plain))
    plain = " ".join(plain.split()).lstrip(",;:-.! ")
    if not any(ch.isalpha() for ch in plain):
        return text
    return plain[0].upper() + plain[1:] if text[:1].isupper() else plain


def _end_of_face(match: re.Match[str]) -> str:
    """Return what a face stands for: the end of a sentence where a new one starts
    after it ("Hope you're well :) Could you ..."), else a space."""
    rest = match.string[match.end():].lstrip()
    return ". " if rest[:1].isupper() else " "
