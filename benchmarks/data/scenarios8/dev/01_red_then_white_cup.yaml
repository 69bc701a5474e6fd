name: the red cup, then the white one
description: >
  Jamie asks for the red cup (the big red one on the dining table, not the white cup on
  the kitchen table), then, once it has been handed over, for the white cup too. A person
  expects both cups in Jamie's hands and no third trip: the red cup already given must not
  be mistaken for the white one or fetched again.
world: default
events: []
turns:
  - user: bring me the red cup
  - user: now bring me the white cup too
expect:
  held:
    - {by: jamie, type: cup, colour: red}
    - {by: jamie, type: cup, colour: white}
  robot: {near: jamie, holding: []}
  report: ["(?i)cup"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
