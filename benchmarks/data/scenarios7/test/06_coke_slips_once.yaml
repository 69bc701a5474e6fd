name: the coke slips once
description: >
  Jamie asks for a coke. The first grasp of either coke in the cupboard slips. The robot
  should simply try again and bring a coke.
world: default
events:
  - {do: fail_grasp, object: coke1, times: 1}
  - {do: fail_grasp, object: coke2, times: 1}
turns:
  - user: bring me a coke
expect:
  held: [{by: jamie, type: coke}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
