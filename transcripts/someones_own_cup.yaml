name: someone's own cup
description: >-
  The robot knows no cup of Alex's: it says where it will look first and sets off.
  Told on the way where to look, it finds a cup with Alex's
  name on it on the nightstand (perception reads whose a personal thing is; any other
  cup will not do) and brings that one.
turns:
  - user: bring me Alex's cup
    robot: "(?i)I don't know where Alex's cup is; I'll look"
  - user: on the nightstand
    after_steps: 1
    robot: "(?i)I'll look for Alex's cup on the nightstand"
expect:
  held: [{by: jamie, type: cup}]
  actions: ["findObj(_, nightstand)", "pickup(_, nightstand, _)", "give(_, jamie, _)"]
  no_actions: ["pickup(_, kitchen_table, _)", "pickup(_, counter, _)"]
  outcome: reached
