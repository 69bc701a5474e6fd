"""Dialogue acts the dialogue manager reads before a line is taken for a command.

Small talk ("thanks", "good morning"), interruptions ("stop, bring me a beer instead",
"wait, cancel that"), and fragments that edit the last task ("Mary too", "actually
three", "no, not James, Mary") are read word by word against the lexicon: a parser
trained on commands reads them badly, and none of them is a command of its own.
"""
