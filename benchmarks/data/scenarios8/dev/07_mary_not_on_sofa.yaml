name: Mary is not on the sofa any more
description: >
  Jamie asks the robot to give Mary her book, which lies on the desk. The robot was told
  Mary is usually on the sofa, but she has gone to the bedroom and sits by the bed. A
  person expects it to take the book, find Mary is not at the sofa, look for her and hand
  her the book.
world: default
events:
  - {when: {step: 1}, do: move, object: mary, to: bed}
turns:
  - user: give Mary her book
expect:
  held: [{by: mary, type: book, colour: green}]
  robot: {holding: []}
  report: ["(?i)mary"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
