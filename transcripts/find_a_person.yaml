name: a person who must be found
description: The robot does not know where James is; it looks for him and brings him a book.
turns:
  - user: bring the blue book to James
    robot: "(?i)where"
  - user: he is in the kitchen
expect:
  held: [{by: james, type: book}]
  # told "in the kitchen", the robot assumes James at a place there; it sees him at
  # the counter as it comes in, so it goes straight to him
  actions: ["pickup(_, bookshelf, _)", "moveIn(kitchen, _, _)", "moveTo(james, kitchen)", "give(_, james, _)"]
  outcome: reached
