name: change of mind, a pepsi instead of a coke
description: >
  Jamie asks for a coke and, while the robot is on its way, changes his mind and asks for
  a pepsi instead. A person expects the pepsi in Jamie's hands, no coke delivered, and the
  robot back with empty hands (if it had already picked up a coke, it puts it down
  somewhere first).
world: default
events: []
turns:
  - user: bring me a coke
  - user: actually, bring me a pepsi instead
    after_steps: 2
expect:
  held: [{by: jamie, type: pepsi}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
