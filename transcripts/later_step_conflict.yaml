name: a conflict on a later step, caught on the way
description: >
  Jamie asks for a coke from the cupboard and a water from the kitchen table, but the
  water is gone from the kitchen table. Driving to the cupboard for the coke, the robot
  pans its head over the kitchen table and sees its whole top without the water: a
  later step (looking for the water there) cannot work, so it replans before it ever
  goes to the kitchen table, and finds a water elsewhere.
events:
  - {do: remove, object: water1}
turns:
  - user: bring me a coke from the cupboard and bring me a water from the kitchen table
    robot: ["(?i)coke", "(?i)water"]
expect:
  held: [{by: jamie, type: coke}, {by: jamie, type: water}]
  said: ["(?i)a later step \\(look for the water on the kitchen table\\) cannot work"]
  no_actions: ["moveTo(kitchen_table, kitchen)", "findObj(_, kitchen_table)"]
  outcome: reached
