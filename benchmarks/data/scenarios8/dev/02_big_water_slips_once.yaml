name: the big bottle of water, which slips once
description: >
  There are two bottles of water: a medium one on the kitchen table and a big one in the
  fridge. Jamie asks for the big one; the first grasp of it slips. The robot should try
  again, bring the big bottle (not settle for the medium one it may see first) and end
  next to Jamie with empty hands.
world: default
events:
  - {do: fail_grasp, object: water2, times: 1}
turns:
  - user: bring me the big bottle of water
expect:
  held: [{by: jamie, type: water, size: big}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
