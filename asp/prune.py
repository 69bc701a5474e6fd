"""Leave out the parts of the house no shortest plan can use.

A shortest plan moves next to a piece of furniture only to do something there (pick
up, put down, look for something or someone assumed there): furniture with nothing
of the goal on or near it is never visited, unless the robot must put down what it
holds. When no door can change (none is closed), a shortest plan also goes from room
to room by shortest paths only, so a room on no shortest path between two rooms that
matter is never entered; and as the encoding follows one fixed shortest way between
two rooms (asp/routes.py), only the rooms on those ways stay. With doors to open, the
parts of the house off every way between two rooms that matter go (asp/blocks.py).
The cuts keep a shortest plan, and the one the encoding would find; they only save
grounding.
"""

from __future__ import annotations

from collections import defaultdict, deque
from collections.abc import Iterable, Mapping

from asp.actions import ROBOT, Assumed, Atom, Kind, fact_of
from asp.blocks import rooms_between
from kb.facts import Fact, Pred


def prune(
    init: frozenset[Atom],
    domains: Mapping[Kind, tuple[str, ...]],
    goal_rows: Iterable[Iterable[Atom]],
) -> tuple[frozenset[Atom], dict[Kind, tuple[str, ...]]]:
    """Return (init, domains) without the furniture, rooms and doors no plan needs;
    ``goal_rows``: the candidates of each goal row (and the places on the way)."""
    rows = [frozenset(row) for row in goal_rows]
    goal_atoms = frozenset().union(*rows)
    furniture = set(domains.get(Kind.FURNITURE, ()))
    wanted = frozenset().union(*(row for row in rows if not _met_where_it_is(init, row)))
    keep_f = _relevant_furniture(init, domains, wanted) & furniture
    drop_f = furniture - keep_f
    rooms = set(domains.get(Kind.ROOM, ()))
    keep_r = _rooms_on_shortest_paths(init, keep_f, furniture, goal_atoms, rooms)
    doors = {str(f.args[0]) for f in _facts(init, Pred.DOOR) if {f.args[1], f.args[2]} <= keep_r}
    drop_d = set(domains.get(Kind.DOOR, ())) - doors

    def kept(atom: Atom) -> bool:
        fact = fact_of(atom)
        subject = str(fact.args[0])
        if subject in drop_f or subject in drop_d:
            return False
        return not any(isinstance(a, str) and a in rooms - keep_r for a in fact.args)

    new_domains = dict(domains)
    new_domains[Kind.FURNITURE] = tuple(f for f in domains[Kind.FURNITURE] if f in keep_f)
    new_domains[Kind.PLACE] = tuple(p for p in domains[Kind.PLACE] if p not in drop_f)
    new_domains[Kind.ROOM] = tuple(r for r in domains[Kind.ROOM] if r in keep_r)
    new_domains[Kind.DOOR] = tuple(d for d in domains[Kind.DOOR] if d in doors)
    return frozenset(a for a in init if kept(a)), new_domains


def _facts(atoms: Iterable[Atom], pred: Pred) -> list[Fact]:
    return [a for a in atoms if isinstance(a, Fact) and a.pred is pred]


def _met_where_it_is(init: frozenset[Atom], row: frozenset[Atom]) -> bool:
    """Return whether ``row`` wants one thing on any of several places, among them every
    place it is, or is assumed, on at the start ("find the milk").

    A shortest plan meets such a row where the thing is (or is found): carrying it
    to another of the places is a pickup and a putdown that plan can do without,
    unless another row wants it moved, and that row's places stay. So the row's
    other places need not be visited for it.
    """
    facts = [fact_of(a) for a in row]
    subjects = {f.args[0] for f in facts}
    if len(facts) < 2 or len(subjects) != 1 or any(f.pred is not Pred.IS_PLACED for f in facts):
        return False
    (thing,) = subjects
    starts = {fact_of(a) for a in init
              if fact_of(a).pred is Pred.IS_PLACED and fact_of(a).args[0] == thing}
    return bool(starts) and starts <= set(facts)


def _relevant_furniture(
    init: frozenset[Atom], domains: Mapping[Kind, tuple[str, ...]], goal_atoms: frozenset[Atom]
) -> set[str]:
    if _facts(init, Pred.IN_HAND):
        # Holding something: any placement may be the best place to free the hand.
        return set(domains.get(Kind.FURNITURE, ()))
    keep: set[str] = set()
    humans = set(domains.get(Kind.HUMAN, ()))
    near_at_start = {fact_of(a).args for a in init if fact_of(a).pred is Pred.IS_NEAR}
    for atom in init | goal_atoms:
        fact = fact_of(atom)
        if fact.pred is Pred.IS_NEAR and str(fact.args[0]) in humans and (
            fact.args not in near_at_start
        ):
            # "Find Mary" may name every place; only findPerson puts a person next
            # to one, and only at a place they are (assumed to be) next to now.
            continue
        if fact.pred in (Pred.IS_PLACED, Pred.IS_NEAR):
            keep.add(str(fact.args[1]))
    goal_rooms = {
        str(fact_of(a).args[1])
        for a in goal_atoms
        if fact_of(a).pred is Pred.IN_ROOM and fact_of(a).args[0] != ROBOT
    }
    if goal_rooms:
        # "Take the cup to the kitchen": any placement there will do.
        for fact in _facts(init, Pred.IN_ROOM):
            if fact.args[1] in goal_rooms and Fact(Pred.PLACEMENT, (fact.args[0],)) in init:
                keep.add(str(fact.args[0]))
    return keep


def _rooms_on_shortest_paths(
    init: frozenset[Atom],
    furniture: set[str],
    all_furniture: set[str],
    goal_atoms: frozenset[Atom],
    rooms: set[str],
) -> set[str]:
    doors = _facts(init, Pred.DOOR)
    links: dict[str, set[str]] = defaultdict(set)
    for door in doors:
        links[str(door.args[1])].add(str(door.args[2]))
    marks = set()
    for fact in _facts(init | goal_atoms, Pred.IN_ROOM):
        thing, room = str(fact.args[0]), str(fact.args[1])
        if thing in furniture or thing not in all_furniture | rooms:
            marks.add(room)
    for atom in init:
        if isinstance(atom, Assumed) and atom.fact.pred is Pred.IN_ROOM:
            marks.add(str(atom.fact.args[1]))
    marks &= rooms
    if any(Fact(Pred.OPEN, (d.args[0],)) not in init for d in doors):
        # A door may be opened: distances can change, so any way between two rooms
        # that matter may be the shortest; only the parts of the house off every
        # such way go (asp/blocks.py).
        return rooms_between(links, marks)
    # The encoding sends the robot along one fixed shortest way between two rooms (the
    # nearer neighbour first by id, see asp/routes.py); only those ways are kept.
    to = {room: _bfs(links, room) for room in marks}
    keep = set(marks)
    for target in marks:
        distance = to[target]
        for start in marks:
            room = start
            while room in distance and distance[room] > 0:
                room = min(n for n in links[room] if distance.get(n) == distance[room] - 1)
                keep.add(room)
    return keep


def _bfs(links: Mapping[str, set[str]], start: str) -> dict[str, int]:
    distance = {start: 0}
    queue = deque([start])
    while queue:
        room = queue.popleft()
        for nxt in sorted(links.get(room, ())):
            if nxt not in distance:
                distance[nxt] = distance[room] + 1
                queue.append(nxt)
    return distance
