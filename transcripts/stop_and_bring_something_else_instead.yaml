name: stop, and bring something else instead
description: >-
  "Stop, bring me a coke instead" said while the robot fetches a beer stops the beer
  task between two steps and runs the coke task in its place (the line used to stop
  and drop the coke, and "instead" was read into the noun).
turns:
  - user: bring me a beer from the cupboard
  - user: Stop, bring me a coke instead
    after_steps: 1
    robot: "(?i)OK, I'll stop\\. OK, I will bring you a coke"
expect:
  held: [{by: jamie, type: coke}]
  outcome: reached
