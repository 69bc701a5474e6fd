name: blocked kitchen door, remembered for the next errand
description: >
  Something stands in the doorway between the study and the kitchen. Asked for a coke, the
  robot finds the way blocked, goes round through the living room and brings one. Asked
  next for an apple, it should plan through the living room from the start, since it knows
  the study door is blocked, and bring an apple.
world: default
events:
  - {do: block, door: door_study_kitchen}
turns:
  - user: bring me a coke
  - user: thanks. now bring me an apple
expect:
  held:
    - {by: jamie, type: coke}
    - {by: jamie, type: apple}
  robot: {near: jamie, holding: []}
  said: ["(?i)blocked|in the way|obstruct|can't get through|cannot get through|couldn't get through"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
