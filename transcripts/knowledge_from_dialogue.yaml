name: knowledge given in dialogue
description: The user says where the pepsi is; the robot goes straight there.
turns:
  - user: the pepsi is in the fridge
    robot: "(?i)(ok|thanks|noted|got it|i will remember)"
  - user: bring me a pepsi
expect:
  held: [{by: jamie, type: pepsi}]
  actions: ["findObj(_, fridge)", "pickup(_, fridge, _)", "give(_, jamie, _)"]
  no_actions: ["findObj(_, kitchen_table)", "findObj(_, cupboard)", "findObj(_, counter)"]
  outcome: reached
