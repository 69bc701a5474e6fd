name: the red cup, not the white one
description: >
  Jamie asks for the red cup. There are three cups in the house: a white one on the
  kitchen table, a big red one on the dining table and Alex's small green one. The robot
  should search, pass over the white cup, and hand Jamie the red cup.
world: default
events: []
turns:
  - user: bring me the red cup
expect:
  held: [{by: jamie, type: cup, colour: red}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
