name: Alex's cup, with the study-living room door blocked
description: >
  Jamie asks for Alex's cup (the small green one on the nightstand; other cups are white
  and red). The door from the study to the living room is blocked, so the robot should go
  through the kitchen into the living room and on to the bedroom, and bring back Alex's
  cup, not another one.
world: default
events:
  - {do: block, door: door_study_living}
turns:
  - user: bring me Alex's cup
expect:
  held: [{by: jamie, type: cup, colour: green}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
