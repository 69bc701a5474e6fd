name: change of mind to the green apple
description: >
  Jamie asks for a coke, and after the robot's first step changes his mind: he wants the
  green apple instead. The robot should drop the coke task and bring the green apple
  (there are two red apples next to it on the counter).
world: default
events: []
turns:
  - user: bring me a coke
  - user: actually, bring me the green apple instead
    after_steps: 1
expect:
  held: [{by: jamie, type: apple, colour: green}]
  robot: {near: jamie}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
