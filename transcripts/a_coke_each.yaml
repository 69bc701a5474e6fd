name: a coke each
description: >-
  One thing said for two people is one each: "a coke to Mary and James" is two
  cokes, one for Mary and one for James (James was once read as a vocative and
  dropped). Asked where James is, the user says the kitchen.
turns:
  - user: bring a coke to Mary and James
    robot: "(?i)where can I find James"
  - user: in the kitchen
    robot: "(?i)Mary a coke.*James a coke"
expect:
  held: [{by: mary, type: coke}, {by: james, type: coke}]
  outcome: reached
