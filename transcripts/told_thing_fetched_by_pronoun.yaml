name: a thing the user told about, fetched by pronoun
description: >
  The user says where a pepsi is and asks for "it" in the next sentence: the told
  pepsi and its place are referents, so "there" is the fridge and "it" the pepsi.
turns:
  - user: The pepsi is on the fridge. Go there and bring it to me.
    robot: "(?i)remember.*pepsi.*fridge.*bring you"
expect:
  held: [{by: jamie, type: pepsi}]
  actions: ["moveTo(fridge, kitchen)", "findObj(_, fridge)", "pickup(_, fridge, _)", "give(_, jamie, _)"]
  no_actions: ["findObj(_, kitchen_table)", "findObj(_, cupboard)", "findObj(_, counter)"]
  outcome: reached
