name: a coke for Mary and an apple for James, who walks away
description: >
  Jamie asks the robot to give a coke to Mary and an apple to James. When the robot
  reaches the counter, James walks over to the dining table. The robot should find him
  there; in the end Mary holds a coke and James an apple.
world: default
events:
  - {when: {arrive: counter}, do: move, object: james, to: dining_table}
turns:
  - user: give a coke to Mary and an apple to James
expect:
  held: [{by: mary, type: coke}, {by: james, type: apple}]
  robot: {holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
