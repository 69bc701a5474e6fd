name: a new errand mid-task replaces the old one without a stray stop line
description: >
  The robot is on its way to the kitchen table for the coke when Jamie asks for an
  apple instead. It says it leaves the coke errand for this one, and then says nothing
  more of the coke: an "I stopped." after the new errand was announced read as the end
  of the apple errand, which had only begun.
world: worlds/flat.yaml
turns:
  - user: bring me the coke
  - user: get me an apple
    after_steps: 1
    robot: "(?i)I'll leave what I was doing \\(bring you the coke\\) for this\\. OK, I will bring you an apple"
expect:
  held: [{by: jamie, type: apple}]
  robot: {room: study, near: jamie, holding: []}
  not_said: ["(?i)I stopped"]
  outcome: reached
