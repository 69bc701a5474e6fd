name: someone's own cup
description: >-
  The robot knows no cup of Alex's. Told where to look, it finds a cup with Alex's
  name on it on the nightstand (perception reads whose a personal thing is; any other
  cup will not do) and brings that one.
turns:
  - user: bring me Alex's cup
    robot: "(?i)where should I look for"
  - user: on the nightstand
expect:
  held: [{by: jamie, type: cup}]
  actions: ["findObj(_, nightstand)", "pickup(_, nightstand, _)", "give(_, jamie, _)"]
  no_actions: ["pickup(_, kitchen_table, _)", "pickup(_, counter, _)"]
  outcome: reached
