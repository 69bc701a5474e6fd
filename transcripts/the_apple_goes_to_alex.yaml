name: the apple goes to Alex
description: >-
  "The apple is for Alex" while the robot brings Jamie a coke and an apple gives that
  part of the task to Alex; the coke still comes to Jamie.
turns:
  - user: bring me a coke and an apple
    robot: "(?i)bring you a coke and bring you an apple"
  - user: the apple is for Alex
    after_steps: 1
    robot: "(?i)bring you a coke and bring Alex an apple"
expect:
  held: [{by: jamie, type: coke}, {by: alex, type: apple}]
  outcome: reached
