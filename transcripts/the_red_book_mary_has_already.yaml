name: the red book Mary has already is a goal met
description: >
  The red book is taken to Mary. Asked again to bring Mary the red book, the robot
  does nothing and says why at once: she has it already (the dialogue sees the goal
  holds before any step, as the executive would on its first look). Before, the
  executive left the book she held out of the count, as it does for "a coke", and
  searched the house for another red book; later, the dialogue said "OK, I will bring
  Mary the red book" and only the executive said there was nothing to do.
world: default
turns:
  - user: bring Mary the red book
    robot: "(?i)red book"
  - user: bring Mary the red book
    robot: "(?i)^Mary already has the red book: there is nothing to do\\.$"
expect:
  held: [{by: mary, type: book}]
  report: ["(?i)^done: bring the red book to Mary$"]
  not_said: ["(?i)not on the", "(?i)I'll look"]
  outcome: reached
