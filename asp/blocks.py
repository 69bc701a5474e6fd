"""The rooms a plan may pass between the rooms that matter, whichever doors it opens.

A walk that leaves the rooms on every simple path between the rooms that matter
(where the robot is, where things and people are, where it must go) goes into a
part of the house that hangs off one room, and must come back through that room: the
steps in between only move and open doors there, and a plan without them is shorter.
A room lies on a simple path between two rooms that matter exactly when its block
(a biconnected component of the door graph) lies on the way between theirs in the
block-cut tree, and the block has two rooms that matter or lead on to them: in a
biconnected block, every room is on a simple path between any two others.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping


def rooms_between(links: Mapping[str, Iterable[str]], marks: Iterable[str]) -> set[str]:
    """Return the rooms on some simple path (through any door) between two of ``marks``,
    the marks included."""
    marks = set(marks)
    undirected: dict[str, set[str]] = {}
    for room, others in links.items():
        for other in others:
            undirected.setdefault(room, set()).add(other)
            undirected.setdefault(other, set()).add(room)
    neighbours = {room: sorted(others) for room, others in undirected.items()}
    blocks = _blocks(neighbours)
    cuts = {room for room in neighbours if sum(room in b for b in blocks) > 1}
    # Strip the block-cut tree of blocks with fewer than two ends (a mark, or a cut
    # room that leads on to a block still kept) until none is left to strip.
    alive = set(range(len(blocks)))
    changed = True
    while changed:
        changed = False
        for index in sorted(alive):
            block = blocks[index]
            ends = block & marks | {c for c in block & cuts if _leads_on(c, index, blocks, alive)}
            if len(ends) < 2:
                alive.discard(index)
                changed = True
    keep = set(marks)
    for index in alive:
        keep |= blocks[index]
    return keep


def _leads_on(cut: str, index: int, blocks: list[set[str]], alive: set[int]) -> bool:
    """Return whether ``cut`` joins block ``index`` to another block still kept."""
    return any(cut in blocks[other] for other in alive if other != index)


def _blocks(neighbours: Mapping[str, list[str]]) -> list[set[str]]:
    """Return the biconnected components (as room sets) of the door graph (Tarjan's,
    without recursion: a house may have hundreds of rooms)."""
    order: dict[str, int] = {}
    low: dict[str, int] = {}
    blocks: list[set[str]] = []
    for root in sorted(neighbours):
        if root in order:
            continue
        order[root] = low[root] = len(order)
        edges: list[tuple[str, str]] = []
        stack: list[tuple[str, str | None, int]] = [(root, None, 0)]
        while stack:
            room, parent, next_index = stack.pop()
            others = neighbours.get(room, [])
            if next_index < len(others):
                stack.append((room, parent, next_index + 1))
                other = others[next_index]
                if other == parent:
                    continue
                if other not in order:
                    edges.append((room, other))
                    order[other] = low[other] = len(order)
                    stack.append((other, room, 0))
                elif order[other] < order[room]:
                    edges.append((room, other))
                    low[room] = min(low[room], order[other])
                continue
            if parent is None:
                continue
            low[parent] = min(low[parent], low[room])
            if low[room] >= order[parent]:
                block: set[str] = set()
                while edges:
                    edge = edges.pop()
                    block.update(edge)
                    if edge == (parent, room):
                        break
                blocks.append(block)
        if not neighbours.get(root):
            blocks.append({root})
    return blocks
