name: a book moved to the desk
description: >
  The red book is moved from the bookshelf to the desk once the robot has set out.
  Not on the bookshelf, it is looked for where books usually are and found on the desk.
events:
  - {when: {step: 1}, do: move, object: book2, to: desk}
turns:
  - user: bring me the red book
expect:
  actions: ["moveTo(bookshelf, study)", "pickup(_, desk, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: book}]
  robot: {near: jamie, holding: []}
  outcome: reached
