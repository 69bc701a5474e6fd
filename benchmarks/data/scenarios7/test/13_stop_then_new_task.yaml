name: stop, then a different request
description: >
  Jamie asks for the red cup, says stop after two steps, and once the robot has stopped
  asks for a coke instead. The first task is stopped; the second brings Jamie a coke.
world: default
events: []
turns:
  - user: bring me the red cup
  - user: stop
    after_steps: 2
  - user: bring me a coke
expect:
  held: [{by: jamie, type: coke}]
  robot: {near: jamie}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
