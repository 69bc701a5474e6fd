name: a hint where to look, taken mid-task
description: >
  Jamie asks for a pepsi; the robot knows no pepsi and sets off for the likeliest
  place (the kitchen table). Once it is in the kitchen Jamie says "I think it's in the
  fridge": the hint is a told assumption that outranks the guess, the task is
  replanned from where the robot is (the way to the kitchen table is cut short), and
  it goes straight to the fridge: it never searches the kitchen table.
world: default
turns:
  - user: bring me a pepsi
    robot: "(?i)I'll look on the kitchen table first"
  - user: I think it's in the fridge
    after_steps: 1
    robot: "(?i)I'll look for a pepsi in the fridge in the kitchen first"
expect:
  not_said: ["(?i)where should I look", "(?i)I stopped", "(?i)didn't work"]
  held: [{by: jamie, type: pepsi}]
  actions: ["moveTo(fridge, kitchen)", "pickup(_, fridge, _)", "give(_, jamie, _)"]
  no_actions: ["findObj(_, kitchen_table)", "pickup(_, kitchen_table, _)"]
  outcome: reached
