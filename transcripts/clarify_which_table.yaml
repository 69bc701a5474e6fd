name: clarification, which table
description: A vague place ("the table") makes the robot ask which one; the answer rewrites the goal.
turns:
  - user: bring me the cup from the table
    robot: "(?i)which table"
  - user: the dining table
expect:
  held: [{by: jamie, type: cup}]
  actions: ["findObj(_, dining_table)", "pickup(_, dining_table, _)"]
  outcome: reached
