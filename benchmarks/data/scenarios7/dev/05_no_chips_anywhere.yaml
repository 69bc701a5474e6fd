name: there are no chips in the house
description: >
  Jamie asks for chips, but there are none anywhere. The robot should search the likely
  places, give up, come back to Jamie with nothing in its hand, and say it found no chips
  and where it looked (the kitchen at least).
world: default
events: []
turns:
  - user: bring me some chips
expect:
  robot: {near: jamie, holding: []}
  report: ["(?i)chips", "(?i)kitchen|cupboard|counter|fridge"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
