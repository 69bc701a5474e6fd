"""The generated command treebank: valid trees, EWT conventions, reproducible splits."""

from __future__ import annotations

from pathlib import Path

import pytest

from chatbot.nlu.training.conllu import (
    Row,
    TreeSentence,
    format_sentence,
    parse_conllu,
    tree_problems,
    write_conllu,
)
from chatbot.nlu.training.driver import tokenizer_paragraphs
from chatbot.nlu.training.treebank import generate

SAMPLE = generate(1500, seed=42)


def by_form(sentence: TreeSentence, form: str) -> Row:
    return next(r for r in sentence.rows if r.form.lower() == form)


def test_every_generated_tree_is_a_valid_projective_tree() -> None:
    problems = {s.text: tree_problems(s) for s in SAMPLE}
    assert {text: p for text, p in problems.items() if p} == {}


def test_the_same_seed_gives_the_same_treebank() -> None:
    assert [s.text for s in generate(50, seed=7)] == [s.text for s in generate(50, seed=7)]


def test_different_seeds_give_different_treebanks() -> None:
    assert [s.text for s in generate(50, seed=7)] != [s.text for s in generate(50, seed=8)]


def test_utterances_are_not_repeated() -> None:
    texts = [s.text.lower() for s in SAMPLE]
    assert len(texts) == len(set(texts))


def test_the_text_is_the_tokens_joined() -> None:
    for sentence in SAMPLE[:300]:
        joined = "".join(sentence.text.split())
        covered = {i for m in sentence.multiword for i in range(m.first, m.last + 1)}
        tokens = [m.form for m in sentence.multiword] + [
            r.form for r in sentence.rows if r.id not in covered]
        assert sorted("".join(tokens)) == sorted(joined)


def test_a_conllu_round_trip_keeps_the_sentence() -> None:
    for sentence in SAMPLE[:200]:
        assert list(parse_conllu(format_sentence(sentence).splitlines())) == [sentence]


def test_possessive_s_is_a_multiword_token_with_case() -> None:
    sentence = next(s for s in SAMPLE if any(m.form.endswith("'s") and m.form[0].isupper()
                                             for m in s.multiword))
    clitic = next(r for r in sentence.rows if r.form == "'s" and r.upos == "PART")
    owner = sentence.rows[clitic.id - 2]
    assert (clitic.deprel, clitic.head, owner.deprel) == ("case", owner.id, "nmod:poss")


def test_a_recipient_before_the_object_is_iobj() -> None:
    sentence = next(s for s in SAMPLE if s.rows[0].lemma == "give"
                    and any(r.deprel == "iobj" for r in s.rows))
    iobj = next(r for r in sentence.rows if r.deprel == "iobj")
    obj = next(r for r in sentence.rows if r.deprel == "obj" and r.head == iobj.head)
    assert iobj.id < obj.id


def test_a_vocative_hangs_on_the_root() -> None:
    sentence = next(s for s in SAMPLE if any(r.deprel == "vocative" for r in s.rows))
    vocative = next(r for r in sentence.rows if r.deprel == "vocative")
    assert sentence.rows[vocative.head - 1].deprel == "root"


def test_a_verb_particle_is_compound_prt() -> None:
    sentence = next(s for s in SAMPLE if any(r.form == "pick" for r in s.rows))
    up = next(r for r in sentence.rows if r.upos == "ADP" and r.xpos == "RP")
    assert up.deprel == "compound:prt"


def test_chained_clauses_are_conj_of_the_first_verb() -> None:
    sentence = next(s for s in SAMPLE if any(r.deprel == "conj" for r in s.rows))
    conj = next(r for r in sentence.rows if r.deprel == "conj")
    assert sentence.rows[conj.head - 1].upos == "VERB"


def test_a_location_statement_is_headed_by_the_place() -> None:
    sentence = next(s for s in SAMPLE if len(s.rows) > 3 and s.rows[1].form == "is"
                    and s.rows[1].deprel == "cop")
    head = sentence.rows[sentence.rows[1].head - 1]
    assert head.deprel == "root" and head.upos == "NOUN"


@pytest.mark.parametrize(
    ("rows", "problem"),
    [
        ([Row(1, "go", "go", "VERB", "VB", "_", 0, "root"),
          Row(2, "now", "now", "ADV", "RB", "_", 0, "root")], "2 roots"),
        ([Row(1, "go", "go", "VERB", "VB", "_", 2, "obj"),
          Row(2, "now", "now", "ADV", "RB", "_", 1, "advmod")], "0 roots"),
        ([Row(1, "a", "a", "X", "X", "_", 3, "dep"), Row(2, "b", "b", "X", "X", "_", 0, "root"),
          Row(3, "c", "c", "X", "X", "_", 2, "dep"), Row(4, "d", "d", "X", "X", "_", 2, "dep")],
         "cross"),
    ],
)
def test_the_validator_finds_broken_trees(rows: list[Row], problem: str) -> None:
    found = tree_problems(TreeSentence("t", "t", tuple(rows)))
    assert any(problem in p for p in found), found


def test_tokenizer_paragraphs_join_sentences_only_after_a_full_stop(tmp_path: Path) -> None:
    path = tmp_path / "commands.conllu"
    write_conllu(path, SAMPLE[:300])
    blocks = tokenizer_paragraphs(path).strip().split("\n\n")
    for previous, block in zip(blocks, blocks[1:], strict=False):
        if not block.startswith("# newpar"):
            text = next(line for line in previous.splitlines() if line.startswith("# text = "))
            assert text.endswith((".", "!", "?"))


def test_tokenizer_paragraphs_hold_several_sentences_sometimes(tmp_path: Path) -> None:
    path = tmp_path / "commands.conllu"
    write_conllu(path, SAMPLE[:300])
    blocks = tokenizer_paragraphs(path).strip().split("\n\n")
    assert 0 < sum(not b.startswith("# newpar") for b in blocks) < len(blocks) / 2
