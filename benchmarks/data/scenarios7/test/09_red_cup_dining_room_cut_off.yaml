name: the red cup is in a room that cannot be reached
description: >
  Jamie asks for the red cup, which is on the dining table. Both doors into the dining
  room are blocked. The robot must not bring the white cup from the kitchen table instead;
  it should come back to Jamie empty-handed and say it could not get the red cup.
world: default
events:
  - {do: block, door: door_kitchen_dining}
  - {do: block, door: door_dining_guest}
turns:
  - user: bring me the red cup
expect:
  robot: {near: jamie, holding: []}
  report: ["(?i)cup"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
