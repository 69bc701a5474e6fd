name: but first a coke
description: >-
  "But first bring me a coke" said while the robot works on Mary's apple puts the coke
  before the task: the robot brings Jamie the coke, then gives Mary the apple.
turns:
  - user: give Mary an apple
    robot: "(?i)give Mary an apple"
  - user: but first bring me a coke
    after_steps: 1
    robot: "(?i)bring you a coke, then give Mary an apple"
expect:
  held: [{by: jamie, type: coke}, {by: mary, type: apple}]
  outcome: reached
