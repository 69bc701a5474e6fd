name: the green apple, then the small red one
description: >
  Three apples lie on the kitchen counter: a small red, a medium red and a small green
  one. Jamie asks for the green apple, then for the small red one. A person expects exactly
  those two in Jamie's hands: the green one first, then the small red one (not the medium
  red one, and not the green one again).
world: default
events: []
turns:
  - user: bring me the green apple
  - user: now bring me the small red apple
expect:
  held:
    - {by: jamie, type: apple, colour: green}
    - {by: jamie, type: apple, colour: red, size: small}
  robot: {near: jamie, holding: []}
  report: ["(?i)apple"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
