name: Mary leaves the sofa as the robot gets there
description: >
  Mary walks off to the kitchen table just as the robot reaches the sofa with her
  book. The robot looks for her, finds her in the kitchen and gives her the book.
events:
  - {when: {arrive: sofa}, do: move, person: mary, to: kitchen_table}
turns:
  - user: give Mary the blue book
expect:
  actions: ["moveTo(sofa, living_room)", "give(_, mary, _)"]
  held: [{by: mary, type: book}]
  robot: {room: kitchen, near: mary, holding: []}
  outcome: reached
