name: a thing moved is the same thing, found again
description: >
  The robot knows the coke on the kitchen table; as it gets there someone puts the
  coke on the counter. The table is empty, so the robot looks further; the coke it
  then finds on the counter is the coke it knew, moved, not a second coke to weigh
  against the first one, and it takes it from there.
world: worlds/flat.yaml
events:
  - {when: {arrive: kitchen_table}, do: move, object: coke1, to: counter}
turns:
  - user: bring me the coke
expect:
  actions: ["moveTo(kitchen_table, kitchen)", "pickup(_, counter, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: coke}]
  said: ["(?i)the coke is not on the kitchen table; next I'll look"]
  not_said: ["(?i)better way", "(?i)I see a coke"]
  outcome: reached
