name: the red book Mary has already is a goal met
description: >
  The red book is taken to Mary. Asked again to bring Mary the red book, the robot
  does nothing and says why at once: she has it already (the dialogue sees the goal
  holds, so no task starts). Before, the executive left the book she held out of the
  count, as it does for "a coke", and searched the house for another red book.
world: default
turns:
  - user: bring Mary the red book
    robot: "(?i)red book"
  - user: bring Mary the red book
expect:
  held: [{by: mary, type: book}]
  report: ["(?i)^done: bring the red book to Mary$"]
  said: ["(?i)^Mary already has the red book: there is nothing to do\\.$"]
  not_said: ["(?i)not on the", "(?i)I'll look"]
  outcome: reached
