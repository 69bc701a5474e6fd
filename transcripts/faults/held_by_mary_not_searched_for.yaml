name: a thing held by someone is not searched for
description: >
  Mary gets the only coke the robot knows of. Asked for that very coke again ("it",
  "the coke"), the robot says at once that Mary has it, and searches nowhere; asked
  where the coke is, it says who has it.
world: worlds/flat.yaml
turns:
  - user: bring Mary the coke
  - user: give it to me instead
    robot: "(?i)^Mary has the coke, and I can't take things out of people's hands"
  - user: bring me the coke
    robot: "(?i)^Mary has the coke\\b"
  - user: where is the coke
    robot: "(?i)^Mary has the coke\\.$"
expect:
  actions: ["pickup(_, kitchen_table, _)", "give(_, mary, _)"]
  no_actions: ["findObj(_, living_table)", "findObj(_, counter)", "findObj(_, desk)", "findObj(_, sofa)", "give(_, jamie, _)"]
  held: [{by: mary, type: coke}]
  not_said: ["(?i)I'll look on", "(?i)I don't know where"]
  outcome: reached
