"""The words chatbot.dialogue_acts.remarks reads the shape of a clause by: plain data.

Closed classes of English (pronouns, auxiliaries, determiners, interjections) and the
few open lists a shape needs (verbs of wanting, verbs a question to the robot about
itself uses). A clause is read by where these stand, not by its content words, so a
statement with a verb no list has ("the remote fell behind the sofa") is still one.
"""

from __future__ import annotations

from kb.lexicon_words import wishing_phrases

SUBJECT_PRONOUNS = frozenset(
    {"i", "you", "u", "we", "he", "she", "it", "they", "that", "this", "there", "everything",
     "nothing", "nobody", "noone", "everyone", "everybody", "someone", "somebody", "something",
     "these", "those", "which", "who", "mine", "yours", "his", "hers", "ours", "theirs",
     "all", "both", "none", "today", "tonight", "tomorrow", "yesterday"}
)
DETERMINERS = frozenset(
    {"the", "a", "an", "my", "your", "his", "her", "our", "their", "its", "some", "this",
     "that", "these", "those", "no", "every", "each", "all", "both", "any", "another", "one",
     "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "many", "few"}
)
# Auxiliaries, copulas and modals (contractions are cut off their word: "she's" -> "she",
# "'s"); a subject before one of these is a finite clause: a statement or a question.
AUXILIARIES = frozenset(
    {"is", "are", "was", "were", "am", "be", "been", "being", "'s", "'re", "'m", "'ve", "'d",
     "'ll", "has", "have", "had", "do", "does", "did", "will", "would", "can", "could",
     "should", "shall", "may", "might", "must", "isn't", "aren't", "wasn't", "weren't",
     "don't", "doesn't", "didn't", "won't", "wouldn't", "can't", "cannot", "couldn't",
     "shouldn't", "haven't", "hasn't", "hadn't", "mustn't", "ain't", "dont", "doesnt",
     "didnt", "cant", "wont", "isnt", "havent", "gonna", "wanna", "gotta", "used"}
)
MODALS_OF_REQUEST = frozenset(
    {"can", "could", "would", "will", "wo", "won't", "wouldn't", "can't", "couldn't", "cant"}
)
# Adverbs a subject and its verb may have between them ("Mary just went to bed").
MID_ADVERBS = frozenset(
    {"just", "still", "already", "also", "probably", "usually", "always", "often", "never",
     "really", "actually", "definitely", "maybe", "sometimes", "normally", "only", "even",
     "finally", "recently", "now", "then", "all", "both", "not", "too", "kinda", "sort",
     "kind", "of", "totally", "so", "very", "quite", "pretty", "apparently", "clearly"}
)
# Irregular past tenses (the regular ones end in -ed): a subject before one of these
# tells what happened.
IRREGULAR_PAST = frozenset(
    {"went", "gone", "came", "fell", "took", "taken", "got", "gotten", "ate", "eaten", "left",
     "sat", "ran", "put", "made", "said", "told", "saw", "seen", "knew", "known", "thought",
     "brought", "bought", "caught", "drank", "drunk", "drove", "flew", "forgot", "gave",
     "given", "grew", "hid", "hidden", "held", "kept", "lay", "lost", "met", "paid", "read",
     "rode", "rang", "rose", "sent", "set", "shook", "slept", "spoke", "spent", "stood",
     "stole", "swam", "threw", "thrown", "woke", "wore", "won", "wrote", "broke", "broken",
     "chose", "began", "begun", "did", "done", "found", "heard", "hung", "led", "meant",
     "sold", "shut", "stuck", "felt", "fed", "built", "bent", "became", "popped"}
)
# Past tenses that are base forms too ("put the cup on the desk" is a command).
BASE_FORMS = frozenset({"put", "set", "read", "let", "shut", "hit", "cut", "come", "run"})
PREPOSITIONS = frozenset(
    {"about", "for", "with", "in", "on", "at", "of", "from", "to", "by", "after", "before",
     "over", "under", "like", "as", "than", "since", "until", "into", "onto", "without"}
)
# Verbs of a question to the robot about itself ("can you hear me", "do you like music"):
# it is asked, not told, to do them.
ABOUT_YOURSELF = frozenset(
    {"hear", "understand", "speak", "talk", "think", "feel", "sleep", "dream", "remember",
     "believe", "like", "love", "hate", "know", "enjoy", "read", "swim", "sing", "eat",
     "drink", "see", "tell", "count", "learn", "play", "cook"}
)
# Words said for themselves: a clause of these alone asks and tells nothing.
INTERJECTIONS = frozenset(
    {"hmm", "hm", "hmmm", "mm", "mmm", "um", "umm", "uh", "uhh", "er", "erm", "ah", "ahh",
     "aah", "oh", "ooh", "oo", "wow", "whoa", "woah", "ugh", "urgh", "argh", "meh", "yay",
     "woohoo", "hooray", "omg", "lol", "lmao", "rofl", "haha", "hahaha", "hehe", "heh",
     "brb", "kk", "k", "ok", "okay", "okey", "dokey", "alright", "aha", "oops",
     "whoops", "yikes", "phew", "aw", "aww", "huh", "eh", "gosh", "jeez", "damn", "dang",
     "darn", "nope", "yep", "yup", "yeah", "yes", "no", "nah", "sure", "fine", "right",
     "well", "so", "anyway", "anyways", "whatever", "hey", "hi", "hello", "bye", "goodbye",
     "cya", "night", "gn", "ttyl", "then", "sorry", "thanks", "thank", "thx", "please", "cheers",
     "great", "cool", "nice", "neat", "sweet", "awesome", "perfect", "lovely", "excellent",
     "interesting", "indeed", "exactly", "true", "fair", "enough", "worries", "problem",
     "bad", "good", "job", "done", "robot", "mate", "buddy", "pal", "dude", "man", "again",
     "you", "too", "very", "much", "lot", "wait", "sec", "moment", "minute", "ha", "see",
     "later", "soon", "morning", "evening", "afternoon", "goodnight", "bless", "oi", "psst"}
)
# Phrases of chat whose words alone would read as asking ("take your time" is no
# command to take anything).
CHAT_PHRASES = frozenset(
    {"take your time", "no hurry", "no rush", "take it easy", "never mind", "no need",
     "go ahead", "go for it", "hang in there", "keep it up", "keep up the good work",
     "get well soon", "have a good day", "have a nice day", "see you", "see ya",
     "mind your step", "good luck", "look who's here", "look at you", "sleep well",
     "no hurry at all", "there's no rush", "whenever you're ready", "when you're ready"}
)
# Words that start the object of an imperative verb ("switch *off* the lights", "tell
# *me* a joke"): an unknown word before one of these is a verb said to the robot.
OBJECT_STARTS = frozenset(
    {"the", "a", "an", "me", "us", "him", "her", "them", "it", "my", "your", "his", "our",
     "their", "some", "this", "that", "these", "those", "all", "off", "on", "up", "down",
     "out", "for", "to", "in", "into", "over", "around", "away", "with", "everything"}
)
QUESTION_WORDS = frozenset({"what", "what's", "whats", "who", "who's", "whose", "why", "how",
                            "how's", "when", "which", "whom"})
# Phrases that want a thing ("I could do with a drink", "Mary fancies a beer"): the
# thing after them is asked for, as after "I want" (one table with the parser's idioms).
WANTING = tuple(tuple(phrase.split()) for phrase in wishing_phrases())
# "A drink would be nice": the thing said first is wanted.
WELCOME = frozenset({"nice", "great", "good", "lovely", "perfect", "welcome", "amazing",
                     "wonderful", "brilliant", "fab", "fantastic", "ideal", "handy"})
# Needs in other words than the needs themselves ("my throat is dry"): the need word
# the understander reads (kb.lexicon_words.NEED_WORDS), and the words that say it.
NEEDS_SAID_OTHERWISE: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("thirsty", ("throat", "dry")),
    ("thirsty", ("mouth", "dry")),
    ("thirsty", ("dying", "thirst")),
    ("thirsty", ("need", "drink")),
    ("hungry", ("stomach", "growling")),
    ("hungry", ("stomach", "rumbling")),
    ("hungry", ("tummy", "rumbling")),
    ("hungry", ("tummy", "growling")),
    ("hungry", ("eat", "horse")),
    ("hungry", ("haven't", "eaten")),
    ("hungry", ("havent", "eaten")),
    ("hungry", ("not", "eaten")),
    ("hungry", ("didn't", "eat")),
    ("hungry", ("skipped", "lunch")),
    ("hungry", ("skipped", "breakfast")),
    ("hungry", ("skipped", "dinner")),
)
