name: no coke in the dining room
description: >
  Jamie asks for a coke from the dining room. The only furniture there is the dining
  table, which has a cup and a bowl but no coke (the cokes are in the kitchen cupboard).
  The robot should look on the dining table, come back to Jamie, and say there is no coke
  in the dining room rather than bring one from elsewhere.
world: default
events: []
turns:
  - user: bring me a coke from the dining room
expect:
  robot: {near: jamie, holding: []}
  searched: [dining_table]
  report: ["(?i)dining"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
