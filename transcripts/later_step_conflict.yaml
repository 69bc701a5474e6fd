name: a conflict caught on a later step
description: >
  Jamie says the pepsi is on the counter, but it is on the fridge. The robot plans to
  go into the kitchen, go to the counter and look for the pepsi there. Coming into the
  kitchen it already sees the whole counter, with no pepsi on it. That breaks the look
  at the counter, a step still two ahead, so the robot replans before going there and
  looks on the fridge instead.
world: worlds/counter_by_the_door.yaml
turns:
  - user: the pepsi is on the counter
  - user: bring me the pepsi
expect:
  held: [{by: jamie, type: pepsi}]
  later_conflicts: ["findObj(_, counter)"]
  actions: ["moveIn(kitchen, study, _)", "pickup(_, fridge, _)", "give(_, jamie, _)"]
  no_actions: ["moveTo(counter, kitchen)"]
  said: ["(?i)not on the counter"]
  outcome: reached
