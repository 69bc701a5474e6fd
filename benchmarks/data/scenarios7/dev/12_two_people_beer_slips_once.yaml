name: a coke for Mary and a beer for James, the beer slips once
description: >
  Jamie asks the robot to bring a coke to Mary and a beer to James. The first grasp of the
  beer slips. The robot should retry, and in the end Mary holds a coke and James a beer.
world: default
events:
  - {do: fail_grasp, object: beer1, times: 1}
turns:
  - user: bring a coke to Mary and a beer to James
expect:
  held: [{by: mary, type: coke}, {by: james, type: beer}]
  robot: {holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
