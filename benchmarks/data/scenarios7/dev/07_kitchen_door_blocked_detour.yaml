name: study-kitchen door blocked, go round
description: >
  Jamie asks for a coke. Something stands in the doorway between the study and the
  kitchen. The robot should go round through the living room, get a coke from the
  kitchen and bring it back to Jamie the same way.
world: default
events:
  - {do: block, door: door_study_kitchen}
turns:
  - user: bring me a coke
expect:
  held: [{by: jamie, type: coke}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
