name: a person who must be found
description: The robot does not know where James is; it looks for him and brings him a book.
turns:
  - user: bring the blue book to James
    robot: "(?i)where"
  - user: he is in the kitchen
expect:
  held: [{by: james, type: book}]
  actions: ["pickup(_, bookshelf, _)", "findPerson(james, _)", "give(_, james, _)"]
  outcome: reached
