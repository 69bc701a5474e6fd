name: Alex's cup, round a blocked door
description: >
  Jamie asks for Alex's cup, the small green one on the nightstand in the bedroom; the
  white cup in the kitchen and the red cup in the dining room are not his. The doorway from
  the study to the living room is blocked, so the robot goes round through the kitchen.
  A person expects Alex's cup in Jamie's hands, not another cup.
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
