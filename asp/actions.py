"""Action models as data (paper Table III) and the ground operators made from them.

An ActionModel is lifted: typed parameters, and atom patterns over those parameters for
its preconditions, absent facts (negative preconditions), add and delete effects, and
conditional effects ("not isNear(robot, L1) if isNear(robot, L1)"). Grounding one gives
an Operator in the style of pyperplan: frozensets of atoms and a pure ``apply``, so the
executive can check every step of a plan against what it believes without a solver.
The clingo encoding and the PDDL domain are both generated from these models.

Pattern arguments that start with an upper-case letter are variables; the rest are
constants (``robot``). Assumptions are state too: ``Assumed(isPlaced(coke_a1, fridge))``
holds until findObj turns it into the belief ``isPlaced(coke_a1, fridge)``.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field

from asp.atoms import (
    RIGID_PREDS,
    ActionModelError,
    Assumed,
    Atom,
    Kind,
    Pattern,
    State,
    When,
    fact_of,
    is_rigid,
    is_variable,
    pat,
)
from kb.facts import FactArg
from kb.frames import ROBOT

__all__ = [
    "ACTIONS",
    "RIGID_PREDS",
    "ROBOT",
    "ActionModel",
    "ActionModelError",
    "Assumed",
    "Atom",
    "Kind",
    "Operator",
    "Param",
    "Pattern",
    "State",
    "When",
    "fact_of",
    "is_rigid",
    "is_variable",
    "pat",
    "select_actions",
]



@dataclass(frozen=True)
class Param:
    name: str
    kind: Kind

    def __post_init__(self) -> None:
        if not is_variable(self.name):
            raise ActionModelError(f"parameter {self.name!r} must start with a capital")


@dataclass(frozen=True)
class ActionModel:
    """A lifted action: name(params) with its preconditions and effects.

    Variables that are not parameters may appear only in rigid preconditions (they are
    bound when the action is grounded) and in conditional effects (bound by the state).
    """

    name: str
    params: tuple[Param, ...]
    pre: tuple[Pattern, ...] = ()
    absent: tuple[Pattern, ...] = ()
    add: tuple[Pattern, ...] = ()
    delete: tuple[Pattern, ...] = ()
    when: tuple[When, ...] = ()
    doc: str = ""

    def __post_init__(self) -> None:
        names = [p.name for p in self.params]
        if len(set(names)) != len(names):
            raise ActionModelError(f"{self.name}: a parameter name is used twice")
        bound = set(names)
        exist = set().union(*(p.variables for p in self.pre if p.rigid)) - bound
        for group in (self.pre, self.absent, self.add, self.delete):
            for pattern in group:
                free = pattern.variables - bound - (exist if pattern.rigid else set())
                if free:
                    raise ActionModelError(f"{self.name}: {pattern} uses unbound {sorted(free)}")
        for cond in self.when:
            free = cond.effect.variables - bound - cond.condition.variables
            if free:
                raise ActionModelError(f"{self.name}: {cond} uses unbound {sorted(free)}")

    @property
    def signature(self) -> str:
        return f"{self.name}({','.join(p.name for p in self.params)})"

    @property
    def existential(self) -> tuple[str, ...]:
        """Return the variables of rigid preconditions that are not parameters."""
        names = {p.name for p in self.params}
        found: list[str] = []
        for pattern in self.pre:
            found += [v for v in pattern.args if is_variable(v) and v not in names]
        return tuple(dict.fromkeys(found))

    def ground(self, args: tuple[str, ...], rigid: Iterable[Atom] = ()) -> Operator:
        """Return the operator name(args); rigid facts bind existential variables.

        Raises ActionModelError if the arity is wrong or no rigid fact fits.
        """
        if len(args) != len(self.params):
            raise ActionModelError(f"{self.signature} takes {len(self.params)} arguments")
        binding: dict[str, FactArg] = {p.name: a for p, a in zip(self.params, args, strict=True)}
        if self.existential:
            binding = _bind_existential(self, binding, frozenset(rigid))
        return Operator(
            name=self.name,
            args=args,
            preconditions=frozenset(p.ground(binding) for p in self.pre),
            absent=frozenset(p.ground(binding) for p in self.absent),
            add_effects=frozenset(p.ground(binding) for p in self.add),
            del_effects=frozenset(p.ground(binding) for p in self.delete),
            conditional=tuple(_bind_when(w, binding) for w in self.when),
        )


def _bind_existential(
    model: ActionModel, binding: dict[str, FactArg], rigid: frozenset[Atom]
) -> dict[str, FactArg]:
    for extended in _matches([p for p in model.pre if p.rigid], rigid, binding):
        return extended
    raise ActionModelError(f"{model.name}: no known fact fits {model.existential}")


def _matches(
    patterns: list[Pattern], atoms: frozenset[Atom], binding: dict[str, FactArg]
) -> Iterator[dict[str, FactArg]]:
    if not patterns:
        yield binding
        return
    first, rest = patterns[0], patterns[1:]
    for atom in sorted(atoms, key=str):
        extended = first.match(atom, binding)
        if extended is not None:
            yield from _matches(rest, atoms, extended)


def _bind_when(cond: When, binding: Mapping[str, FactArg]) -> When:
    def bind(p: Pattern) -> Pattern:
        args = tuple(str(binding[a]) if a in binding else a for a in p.args)
        return Pattern(p.pred, args, p.assumed)

    return When(bind(cond.condition), bind(cond.effect), cond.delete)


@dataclass(frozen=True)
class Operator:
    """A ground action: what must hold, what must not, and what it changes."""

    name: str
    args: tuple[str, ...]
    preconditions: frozenset[Atom] = frozenset()
    absent: frozenset[Atom] = frozenset()
    add_effects: frozenset[Atom] = frozenset()
    del_effects: frozenset[Atom] = frozenset()
    conditional: tuple[When, ...] = field(default_factory=tuple)

    def __str__(self) -> str:
        return f"{self.name}({','.join(self.args)})"

    def applicable(self, state: State) -> bool:
        """Return True if every precondition holds and no absent fact does."""
        return self.preconditions <= state and not (self.absent & state)

    def missing(self, state: State) -> frozenset[Atom]:
        """Return the preconditions that do not hold and the absent facts that do."""
        return (self.preconditions - state) | (self.absent & state)

    def effects(self, state: State) -> tuple[frozenset[Atom], frozenset[Atom]]:
        """Return (added, deleted) in ``state``, conditional effects included."""
        add, delete = set(self.add_effects), set(self.del_effects)
        for cond in self.conditional:
            pred, assumed = cond.condition.pred, cond.condition.assumed
            for atom in state:
                # (the cheap tests first: a plan's check calls this for every step
                # tried, over every atom of the state)
                if isinstance(atom, Assumed) != assumed or fact_of(atom).pred is not pred:
                    continue
                binding = cond.condition.match(atom, {})
                if binding is not None:
                    (delete if cond.delete else add).add(cond.effect.ground(binding))
        return frozenset(add), frozenset(delete & state)

    def apply(self, state: State) -> State:
        """Return the state after the action: (state - deleted) | added.

        It does not check preconditions (see ``applicable``); an add wins over a
        delete of the same atom, as in PDDL.
        """
        add, delete = self.effects(state)
        return (state - delete) | add


def _model(
    name: str, params: str, doc: str, **parts: tuple[Pattern, ...] | tuple[When, ...]
) -> ActionModel:
    def param(text: str) -> Param:
        var, kind = text.split(":")
        return Param(var, Kind(kind))

    return ActionModel(
        name=name,
        params=tuple(param(p) for p in params.split()),
        doc=doc,
        **parts,  # type: ignore[arg-type]
    )


MOVE_TO = _model(
    "moveTo",
    "L:place R:room",
    "Navigate to place L (furniture or a person) in room R.",
    pre=(pat("inRoom", "robot", "R"), pat("inRoom", "L", "R")),
    absent=(pat("isNear", "robot", "L"),),
    add=(pat("isNear", "robot", "L"),),
    when=(When(pat("isNear", "robot", "L1"), pat("isNear", "robot", "L1"), delete=True),),
)
MOVE_IN = _model(
    "moveIn",
    "R2:room R1:room D:door",
    "Go from room R1 into room R2 through the open door D.",
    pre=(pat("door", "D", "R1", "R2"), pat("open", "D"), pat("inRoom", "robot", "R1")),
    add=(pat("inRoom", "robot", "R2"),),
    delete=(pat("inRoom", "robot", "R1"),),
    when=(When(pat("isNear", "robot", "L"), pat("isNear", "robot", "L"), delete=True),),
)
PICKUP = _model(
    "pickup",
    "O:object L:furniture G:gripper",
    "Pick up object O from furniture L with gripper G.",
    pre=(
        pat("empty", "G"),
        pat("graspable", "O"),
        pat("isNear", "robot", "L"),
        pat("isPlaced", "O", "L"),
    ),
    add=(pat("isHeld", "O", "robot"), pat("inHand", "O", "G")),
    delete=(pat("empty", "G"), pat("isPlaced", "O", "L")),
    when=(When(pat("inRoom", "robot", "R"), pat("inRoom", "O", "R"), delete=True),),
)
PUTDOWN = _model(
    "putdown",
    "O:object L:furniture G:gripper",
    "Put object O held in gripper G down on furniture L.",
    pre=(pat("inHand", "O", "G"), pat("isNear", "robot", "L"), pat("placement", "L")),
    add=(pat("isPlaced", "O", "L"), pat("empty", "G")),
    delete=(pat("inHand", "O", "G"), pat("isHeld", "O", "robot")),
    when=(When(pat("inRoom", "robot", "R"), pat("inRoom", "O", "R")),),
)
FIND_PERSON = _model(
    "findPerson",
    "H:human L:furniture",
    "Look for person H, assumed to be near L, while standing at L.",
    pre=(pat("isNear", "H", "L", assumed=True), pat("isNear", "robot", "L")),
    add=(pat("isNear", "H", "L"),),
    delete=(pat("isNear", "H", "L", assumed=True),),
    when=(When(pat("inRoom", "robot", "R"), pat("inRoom", "H", "R")),),
)
FIND_OBJ = _model(
    "findObj",
    "O:object L:furniture",
    "Look for object O, assumed to be on L, while standing at L.",
    pre=(pat("isPlaced", "O", "L", assumed=True), pat("isNear", "robot", "L")),
    add=(pat("isPlaced", "O", "L"),),
    delete=(pat("isPlaced", "O", "L", assumed=True),),
    when=(When(pat("inRoom", "robot", "R"), pat("inRoom", "O", "R")),),
)
GIVE = _model(
    "give",
    "O:object H:human G:gripper",
    "Hand object O in gripper G to person H.",
    pre=(pat("inHand", "O", "G"), pat("isNear", "robot", "H")),
    add=(pat("isHeld", "O", "H"), pat("empty", "G")),
    delete=(pat("inHand", "O", "G"), pat("isHeld", "O", "robot")),
)
OPEN_DOOR = _model(
    "openDoor",
    "D:door R:room",
    "Open the closed door D of room R, the room the robot is in.",
    pre=(pat("door", "D", "R", "R2"), pat("inRoom", "robot", "R")),
    absent=(pat("open", "D"),),
    add=(pat("open", "D"),),
)

ACTIONS: Mapping[str, ActionModel] = {
    m.name: m for m in (MOVE_TO, MOVE_IN, PICKUP, PUTDOWN, FIND_PERSON, FIND_OBJ, GIVE, OPEN_DOOR)
}
"""Every action the planner knows, by name, in Table III order (openDoor added)."""


def select_actions(names: Iterable[str] | None = None) -> tuple[ActionModel, ...]:
    """Return the models named (all when None); ActionModelError for an unknown name."""
    if names is None:
        return tuple(ACTIONS.values())
    chosen = []
    for name in names:
        if name not in ACTIONS:
            raise ActionModelError(f"unknown action {name!r} (one of {', '.join(ACTIONS)})")
        chosen.append(ACTIONS[name])
    return tuple(chosen)
