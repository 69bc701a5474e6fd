"""CoNLL-U sentences as plain data: read, write, and check that a tree is well formed."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Row:
    """One syntactic word (an integer-id line of CoNLL-U)."""

    id: int
    form: str
    lemma: str
    upos: str
    xpos: str
    feats: str
    head: int
    deprel: str
    misc: str = "_"


@dataclass(frozen=True)
class MultiwordToken:
    """A surface token that stands for several words, e.g. "Mary's" = Mary + 's."""

    first: int
    last: int
    form: str
    misc: str = "_"


@dataclass(frozen=True)
class TreeSentence:
    sent_id: str
    text: str
    rows: tuple[Row, ...]
    multiword: tuple[MultiwordToken, ...] = ()


def read_conllu(path: Path) -> list[TreeSentence]:
    """Return the sentences of a CoNLL-U file (empty nodes such as 8.1 are dropped)."""
    return list(parse_conllu(path.read_text(encoding="utf-8").splitlines()))


def parse_conllu(lines: Iterable[str]) -> Iterator[TreeSentence]:
    sent_id, text = "", ""
    rows: list[Row] = []
    multiword: list[MultiwordToken] = []
    for raw in [*lines, ""]:
        line = raw.rstrip("\n")
        if not line.strip():
            if rows:
                yield TreeSentence(sent_id, text, tuple(rows), tuple(multiword))
            sent_id, text, rows, multiword = "", "", [], []
        elif line.startswith("# sent_id = "):
            sent_id = line.removeprefix("# sent_id = ")
        elif line.startswith("# text = "):
            text = line.removeprefix("# text = ")
        elif not line.startswith("#"):
            cols = line.split("\t")
            if "-" in cols[0]:
                first, last = (int(x) for x in cols[0].split("-"))
                multiword.append(MultiwordToken(first, last, cols[1], cols[9]))
            elif "." not in cols[0]:
                rows.append(
                    Row(int(cols[0]), cols[1], cols[2], cols[3], cols[4], cols[5],
                        int(cols[6]) if cols[6] != "_" else 0, cols[7], cols[9])
                )


def format_sentence(sentence: TreeSentence) -> str:
    """Return a sentence as CoNLL-U text ending with the blank line."""
    lines = [f"# sent_id = {sentence.sent_id}", f"# text = {sentence.text}"]
    starts = {m.first: m for m in sentence.multiword}
    for row in sentence.rows:
        if row.id in starts:
            m = starts[row.id]
            lines.append(f"{m.first}-{m.last}\t{m.form}\t_\t_\t_\t_\t_\t_\t_\t{m.misc}")
        lines.append(
            "\t".join([str(row.id), row.form, row.lemma, row.upos, row.xpos, row.feats,
                       str(row.head), row.deprel, f"{row.head}:{row.deprel}", row.misc])
        )
    return "\n".join(lines) + "\n\n"


def write_conllu(path: Path, sentences: Iterable[TreeSentence]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("".join(format_sentence(s) for s in sentences), encoding="utf-8")


def tree_problems(sentence: TreeSentence, projective: bool = True) -> list[str]:
    """Return what is wrong with a sentence's tree; empty when it is a valid UD tree."""
    rows = sentence.rows
    problems: list[str] = []
    if [r.id for r in rows] != list(range(1, len(rows) + 1)):
        problems.append("word ids are not 1..n")
        return problems
    heads = {r.id: r.head for r in rows}
    roots = [r for r in rows if r.head == 0]
    if len(roots) != 1:
        problems.append(f"{len(roots)} roots")
    for r in rows:
        if not 0 <= r.head <= len(rows) or r.head == r.id:
            problems.append(f"word {r.id} has head {r.head}")
        if (r.head == 0) != (r.deprel == "root"):
            problems.append(f"word {r.id}: deprel {r.deprel} with head {r.head}")
        if not r.form or " " in r.form or not r.upos or r.deprel == "_":
            problems.append(f"word {r.id} is incomplete")
    if problems:
        return problems
    for r in rows:
        seen, node = set(), r.id
        while node != 0:
            if node in seen:
                problems.append(f"cycle through word {r.id}")
                break
            seen.add(node)
            node = heads[node]
    if projective and not problems:
        problems += _non_projective_arcs(heads)
    return problems


def _non_projective_arcs(heads: dict[int, int]) -> list[str]:
    # the arc from the artificial root 0 counts too: nothing may span the root word
    arcs = [(min(d, h), max(d, h)) for d, h in heads.items()]
    found = []
    for a1, b1 in arcs:
        for a2, b2 in arcs:
            if a1 < a2 < b1 < b2:
                found.append(f"arcs {a1}-{b1} and {a2}-{b2} cross")
    return found
