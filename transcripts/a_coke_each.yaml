name: a coke each
description: >-
  One thing said for two people is one each: "a coke to Mary and James" is two
  cokes, one for Mary and one for James (James was once read as a vocative and
  dropped). The robot knows nowhere James is and says where it will look for him;
  on its way the user says he is in the kitchen, and it looks for him there.
turns:
  - user: bring a coke to Mary and James
    robot: "(?i)Mary a coke.*James a coke.*I don't know where James is"
  - user: James is in the kitchen
    after_steps: 1
    robot: "(?i)I'll look for James in the kitchen first"
expect:
  held: [{by: mary, type: coke}, {by: james, type: coke}]
  outcome: reached
