name: the big cup
description: >
  Jamie asks for the big cup. The white cup on the kitchen table is medium and Alex's
  green cup is small; only the red cup on the dining table is big. The robot should bring
  the red one.
world: default
events: []
turns:
  - user: bring me the big cup
expect:
  held: [{by: jamie, type: cup, colour: red}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
