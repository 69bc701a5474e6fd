name: the green apple slips once
description: >
  Jamie asks for the green apple. The counter holds two red apples and one green one; the
  first grasp of the green apple slips. The robot should try again and bring the green
  apple, not fall back to a red one.
world: default
events:
  - {do: fail_grasp, object: apple3, times: 1}
turns:
  - user: bring me the green apple
expect:
  held: [{by: jamie, type: apple, colour: green}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
