name: an unknown thing is searched for at once
description: >
  Jamie asks for a pepsi; the robot knows no pepsi. It asks nothing: it assumes there
  is one (Algorithm 1), says where it will look first (the likeliest place, the plan's
  own guess), searches the likely places one after the other, finds the pepsi in the
  fridge and brings it to Jamie.
world: default
turns:
  - user: bring me a pepsi
    robot: "(?i)I don't know where a pepsi is; I'll look on the kitchen table first"
expect:
  not_said: ["(?i)where should I look"]
  held: [{by: jamie, type: pepsi}]
  actions: ["moveTo(kitchen_table, kitchen)", "pickup(_, fridge, _)", "give(_, jamie, _)"]
  outcome: reached
