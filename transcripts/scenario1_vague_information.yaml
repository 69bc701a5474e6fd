name: scenario 1, vague information
description: >
  Jamie asks for a coke; the robot knows no coke. It asks nothing: it assumes there is
  one and says where it looks first. Told "in the kitchen" on the way, it assumes the
  coke is on the kitchen table, finds a cup, a bottle and a bowl there but no coke,
  assumes the cupboard next, finds two cokes and a beer, and brings Jamie one coke.
world: default
turns:
  - user: bring me a coke
    robot: "(?i)I don't know where a coke is; I'll look on the kitchen table first"
  - user: in the kitchen
    after_steps: 1
    robot: "(?i)I'll look for a coke in the kitchen first"
expect:
  held: [{by: jamie, type: coke}]
  searched: [desk, kitchen_table, cupboard, counter]
  # perception runs while the robot moves: it sees there is no coke on the kitchen
  # table as it arrives, so the plan changes before the look at the table is needed
  actions: ["moveTo(kitchen_table, kitchen)", "moveTo(cupboard, kitchen)", "pickup(_, cupboard, _)", "give(_, jamie, _)"]
  outcome: reached
