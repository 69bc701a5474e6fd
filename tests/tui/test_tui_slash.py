"""Reading a typed line: cleaning, /commands, answers to a question."""

from __future__ import annotations

import pytest

from chatbot.slash import (
    COMMANDS,
    EMPTY_REPLY,
    Command,
    Rejected,
    SlashCommand,
    Utterance,
    clean_text,
    help_lines,
    read_line,
    resolve_answer,
)


def test_control_characters_are_removed() -> None:
    assert clean_text("bring\x00 me\x07 a coke\x7f") == "bring me a coke"


def test_terminal_escape_sequences_are_removed_whole() -> None:
    assert clean_text("\x1b[1;31mbring me\x1b[0m a coke\x1b]0;title\x07") == "bring me a coke"


def test_invisible_bidi_overrides_are_removed() -> None:
    assert clean_text("give \u202emary\u202c an apple") == "give mary an apple"


def test_line_breaks_and_tabs_become_single_spaces() -> None:
    assert clean_text("  go to\n\tthe   kitchen \r\n") == "go to the kitchen"


def test_words_in_other_scripts_are_kept() -> None:
    assert clean_text("bring me a café crème ☕") == "bring me a café crème ☕"


@pytest.mark.parametrize("line", ["", "   ", "\x00\x1b[0m", "\n\n"])
def test_an_empty_line_gets_the_gentle_reply(line: str) -> None:
    assert read_line(line) == Rejected(EMPTY_REPLY)


def test_an_ordinary_line_is_an_utterance() -> None:
    assert read_line("bring me a coke") == Utterance("bring me a coke")


def test_a_long_line_is_cut_at_the_limit_with_a_note() -> None:
    line = read_line("a" * 50, limit=10)
    assert isinstance(line, Utterance)
    assert line.text == "a" * 10
    assert line.note == "That was long: I kept the first 10 characters."


def test_a_line_at_the_limit_is_kept_whole() -> None:
    assert read_line("a" * 10, limit=10) == Utterance("a" * 10)


def test_an_utterance_needs_words() -> None:
    with pytest.raises(ValueError):
        Utterance(" ")


@pytest.mark.parametrize("command", [c for c in Command if not COMMANDS[c].takes_file])
def test_each_plain_command_is_read(command: Command) -> None:
    assert read_line(f"/{command}") == SlashCommand(command)


def test_commands_ignore_case() -> None:
    assert read_line("/STOP") == SlashCommand(Command.STOP)


def test_save_takes_the_rest_of_the_line_as_its_file() -> None:
    assert read_line("/save my session.yaml") == SlashCommand(Command.SAVE, "my session.yaml")


def test_a_quoted_file_loses_its_quotes() -> None:
    assert read_line("/world 'flat two.yaml'") == SlashCommand(Command.WORLD, "flat two.yaml")


def test_save_without_a_file_says_what_it_needs() -> None:
    assert read_line("/save") == Rejected("/save needs a file: /save FILE")


def test_a_plain_command_with_an_argument_is_refused() -> None:
    assert read_line("/reset everything") == Rejected(
        "/reset takes nothing after it: type just /reset"
    )


def test_an_unknown_command_suggests_a_close_one() -> None:
    reply = read_line("/sav x")
    assert isinstance(reply, Rejected)
    assert "Did you mean /save?" in reply.reply


def test_an_unknown_command_far_from_any_points_to_help() -> None:
    assert read_line("/dance") == Rejected("I don't know /dance. Type /help for the commands.")


def test_a_long_unknown_command_is_shortened_in_the_reply() -> None:
    reply = read_line("/" + "x" * 200)
    assert isinstance(reply, Rejected)
    assert len(reply.reply) < 120


def test_a_command_past_the_limit_is_refused_whole() -> None:
    assert read_line("/save " + "x" * 50, limit=20) == Rejected(
        "That command is over 20 characters long; nothing was done."
    )


def test_a_lone_slash_says_where_the_command_goes() -> None:
    assert read_line("/") == Rejected("A command goes right after the slash, like /help.")


def test_a_command_needs_its_argument_rule_kept() -> None:
    with pytest.raises(ValueError):
        SlashCommand(Command.SAVE)


def test_a_number_picks_that_choice() -> None:
    assert resolve_answer("2", ("the white cup", "the red cup")) == "the red cup"


@pytest.mark.parametrize("text", ["0", "3", "the red one", "-1"])
def test_other_answers_pass_through_unchanged(text: str) -> None:
    assert resolve_answer(text, ("the white cup", "the red cup")) == text


def test_a_number_without_a_question_is_just_a_number() -> None:
    assert resolve_answer("1", ()) == "1"


def test_the_help_lists_every_command_and_the_keys_given() -> None:
    text = "\n".join(help_lines((("f1", "Help"),)))
    assert all(spec.usage in text for spec in COMMANDS.values())
    assert "f1  Help" in text
