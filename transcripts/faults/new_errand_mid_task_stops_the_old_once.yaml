name: a new errand mid-task stops the old one once, before it is announced
description: >
  The robot is on its way to the kitchen table for the coke when Jamie asks for an
  apple. The coke errand stops (said once), and only then is the apple errand planned
  and announced, from where the robot stands: planned while the coke errand still ran,
  its first place to look could be one the new task would not look at first, and the
  old errand's "I stopped." came after it, as if the apple errand had ended.
world: worlds/flat.yaml
turns:
  - user: bring me the coke
  - user: get me an apple
    after_steps: 1
    # (whether it says where it will look depends on whether it has seen an apple on
    # the counter by then, in its first step into the kitchen)
    robot: "(?i)I'll leave what I was doing \\(bring you the coke\\) for this\\. OK, I will bring you an apple\\."
expect:
  held: [{by: jamie, type: apple}]
  robot: {room: study, near: jamie, holding: []}
  said_once: ["(?i)^I stopped"]
  no_actions: ["pickup(coke1, _, _)"]
  outcome: reached
