name: a person who must be found
description: >-
  The robot does not know where James is: it asks nothing, says where it will look
  for him first, and sets off; told on the way that he is in the kitchen, it looks
  for him there and brings him the book.
turns:
  - user: bring the blue book to James
    robot: "(?i)I don't know where James is; I'll look near"
  - user: he is in the kitchen
    after_steps: 1
    robot: "(?i)I'll look for James in the kitchen first"
expect:
  held: [{by: james, type: book}]
  # told "in the kitchen", the robot assumes James at a place there; it sees him at
  # the counter as it comes in, so it goes straight to him
  actions: ["pickup(_, bookshelf, _)", "moveIn(kitchen, _, _)", "moveTo(james, kitchen)", "give(_, james, _)"]
  outcome: reached
