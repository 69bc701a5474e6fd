name: Mary is not on the sofa
description: >
  Jamie asks the robot to give Mary her book, which lies on the desk. The robot was told
  Mary is usually by the sofa, but she is at the dining table now. It should find her
  there and hand her the green book.
world: default
events:
  - {do: move, object: mary, to: dining_table}
turns:
  - user: give Mary her book
expect:
  held: [{by: mary, type: book, colour: green}]
  robot: {holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
