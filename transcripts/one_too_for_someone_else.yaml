name: one too for someone else
description: >-
  "Jamie wants one too" after "give Mary a coke" adds a task like the last one for
  Jamie: a coke for each. Said after Mary's coke was given, only Jamie's is left to
  do, and the reply says only that.
turns:
  - user: Give Mary a coke.
    robot: "(?i)give Mary a coke"
  - user: Jamie wants one too
    robot: "(?i)give (Jamie|you) a coke"
expect:
  held: [{by: mary, type: coke}, {by: jamie, type: coke}]
  outcome: reached
