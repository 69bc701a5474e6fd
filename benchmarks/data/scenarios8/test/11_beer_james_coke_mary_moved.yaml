name: a beer for James and a coke for Mary, who is in the dining room
description: >
  Two deliveries: a beer to James and a coke to Mary. The robot was told Mary is usually on
  the sofa, but she is at the dining table. A person expects it to find the sofa empty,
  look for Mary, and end with James holding the beer and Mary the coke.
world: default
events:
  - {do: move, object: mary, to: dining_table}
turns:
  - user: bring a beer to James and a coke to Mary
expect:
  held:
    - {by: james, type: beer}
    - {by: mary, type: coke}
  robot: {holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
