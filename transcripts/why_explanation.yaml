name: asking why mid-task
description: '"why?" gets the current step, the goal it serves and its assumptions.'
turns:
  - user: bring me an apple from the counter
  - user: why?
    after_steps: 2
    robot: "(?i)apple"
expect:
  held: [{by: jamie, type: apple}]
  outcome: reached
