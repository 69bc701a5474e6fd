name: the blocked door is remembered for the next task
description: >
  The study-kitchen door is blocked. Jamie asks for a coke; the robot finds the door
  blocked and goes round through the living room. Then Jamie asks for a beer; the robot
  should plan the way round from the start rather than try the blocked door again. Jamie
  ends up with both.
world: default
events:
  - {do: block, door: door_study_kitchen}
turns:
  - user: bring me a coke
  - user: now bring me a beer
expect:
  held: [{by: jamie, type: coke}, {by: jamie, type: beer}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
